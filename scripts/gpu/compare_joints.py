# Mean joint distance (mm) between two `handview analyze --json` results over the frames both estimated:
# prints LABEL (mean, worst frame, frames). Used by the device scripts (speed.sh, fused.sh).
import json, math, sys


def load(path):
    return {f["frame"]: f for f in json.load(open(path))["frames"] if "xyz_mm" in f}


label, a, b = sys.argv[1], load(sys.argv[2]), load(sys.argv[3])
d = [sum(math.dist(p, q) for p, q in zip(a[k]["xyz_mm"], b[k]["xyz_mm"])) / len(a[k]["xyz_mm"]) for k in a if k in b]
print(label, "(mean, worst frame, frames):", sum(d) / len(d), max(d), len(d))
