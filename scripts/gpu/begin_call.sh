# Sourced by the device scripts (speed.sh, fused.sh, profile.sh, memory.sh) after they export HV_TARGETS:
# the report (stdout and stderr, also into $OUT/${REPORT:-report}.txt, so that two scripts of one call keep
# both), `stamp`, the card, and the build of HV_TARGETS (skipped with SKIP_BUILD=1, for a warm machine that
# has it). Leaves H naming the CLI.
set -u
exec > >(tee "$OUT/${REPORT:-report}.txt") 2>&1
T0=$(date +%s)
stamp() { echo "== $1 at $(( $(date +%s) - T0 )) s"; }
nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv,noheader
[ -n "${SKIP_BUILD:-}" ] || bash scripts/gpu/build.sh || exit 1
stamp "built"
H=build/gpu/app/cli/handview
