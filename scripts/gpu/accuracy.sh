# Sourced by device scripts after begin_call.sh: issue 9's accuracy bound. UNIFORM-25 and teacher-3 on 1 000
# synthetic frames with the trained model, fp16 fused against fp32 modules (mean and worst frame, ≤ 0.05 mm).
analyze() { timeout 40 $H analyze synth:1000003:1000 --model .carry/model-teacher --device cuda --batch 64 --graphs on --json --quiet "$@" | grep -E '"mean_error_mm"'; }
for sel in "uniform 25" "teacher 3"; do
  set -- $sel
  analyze --selector $1 --views $2 --precision fp32 --fused-conv off --out $1$2_fp32.json
  analyze --selector $1 --views $2 --precision fp16 --fused-conv on --out $1$2_fp16.json
  python3 scripts/gpu/compare_joints.py "$1-$2 fp16 fused vs fp32 modules" $1$2_fp32.json $1$2_fp16.json
done
stamp "accuracy"
