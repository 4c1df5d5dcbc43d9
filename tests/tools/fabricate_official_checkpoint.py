#!/usr/bin/env python3
"""Test helper: writes .pth checkpoints with the official key names, shapes and containers (random values),
plus expected.json with a checksum of some tensors for the C++ side to compare after conversion."""
import json
import sys

import torch

listing, out = sys.argv[1], sys.argv[2]
sections, current = {"teacher": {}, "student": {}}, None
for line in open(listing):
    if line.startswith("# MultiviewA2J"):
        current = "teacher"
    elif line.startswith("# ConfNet student"):
        current = "student"
    elif line.startswith("#") or not line.strip():
        if current and sections[current]:
            current = None
    elif current:
        key, shape, dtype = line.rstrip("\n").split("\t")
        dims = [int(d) for d in shape.strip("()").split(",") if d.strip()]
        sections[current][key] = (dims, dtype)

torch.manual_seed(0)
expected = {}
for which, keys in sections.items():
    state = {}
    for key, (dims, dtype) in keys.items():
        state[key] = torch.randint(0, 1000, dims, dtype=torch.int64) if dtype == "int64" else torch.randn(dims)
    for key in list(keys)[:: max(1, len(keys) // 12)]:
        t = state[key].double()
        expected[key] = {"sum": float(t.sum()), "first": float(t.flatten()[0]) if t.numel() else 0.0}
    checkpoint = {"epoch": 3, "global_step": 1000, "scheduler": {"last_epoch": 3},
                  "model_state_dict": state, "optimizer_state_dict": {"state": {}, "param_groups": []}}
    checkpoint["error" if which == "teacher" else "error_3d"] = 12.3
    torch.save(checkpoint, f"{out}/{which}.pth")
json.dump(expected, open(f"{out}/expected.json", "w"))
print(f"fabricated {len(sections['teacher'])} teacher and {len(sections['student'])} student tensors")
