#!/usr/bin/env bash
# Formats our C++ and CUDA sources with clang-format 14 and the repository's .clang-format.
#   scripts/format.sh           rewrites the files that differ, in place
#   scripts/format.sh --check   changes nothing; lists the files that differ and fails if there are any
# Files: every *.h, *.cpp, *.cu and *.cuh that git tracks or would track (untracked but not ignored).
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
for arg in "$@"; do
  case "$arg" in
    --check) check=1 ;;
    *) echo "usage: scripts/format.sh [--check]" >&2; exit 2 ;;
  esac
done

# Another major version formats some constructs differently, so only 14 is accepted.
tool=""
for candidate in clang-format-14 clang-format; do
  if command -v "$candidate" >/dev/null && "$candidate" --version | grep -q "version 14\."; then
    tool=$candidate
    break
  fi
done
if [ -z "$tool" ]; then
  echo "format.sh: clang-format 14 not found (Debian 12: apt-get install clang-format-14)" >&2
  exit 2
fi

mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.h' '*.cpp' '*.cu' '*.cuh' |
                     while read -r f; do [ -f "$f" ] && echo "$f"; done)
differ=()
for f in "${files[@]}"; do
  if ! "$tool" --style=file --dry-run -Werror "$f" >/dev/null 2>&1; then differ+=("$f"); fi
done
if [ $check -eq 1 ]; then
  if [ ${#differ[@]} -gt 0 ]; then
    printf '%s\n' "${differ[@]}" >&2
    echo "format.sh: ${#differ[@]} of ${#files[@]} files are not formatted; run scripts/format.sh" >&2
    exit 1
  fi
  echo "format.sh: ${#files[@]} files formatted"
  exit 0
fi
if [ ${#differ[@]} -gt 0 ]; then "$tool" --style=file -i "${differ[@]}"; fi
echo "format.sh: formatted ${#differ[@]} of ${#files[@]} files"
