# Two candidate speed-ups of a UNIFORM-25 frame, timed alone before any goes into HandView. No part of HandView.
# Usage: frame_parts.py [--teacher] [--large] (the teacher's part; A2J at 1 600 views too).
# 1. A2J's three heads as parallel branches of one CUDA graph (the classification head needs only layer 3, so
#    it can run beside layer 4; the regression and depth heads beside each other), and the regression and
#    depth heads' first convolutions (both 2048 -> 256 over layer 4's output) as one 2048 -> 512 convolution.
#    Random A2J-R50, BN folded, fp16, channels-last, as scripts/gpu/a2j_latency.py's Folded.
# 2. The teacher's encoder (method.md 5.2: conv-BN-ReLU-pool twice, then a 2x2 conv, over B*N*J maps of
#    64 x 11 x 11) as its modules in fp32 against BN folded into cuDNN's fused conv-bias-ReLU, fp32 and fp16.
import sys, torch, torch.nn as nn, torch.nn.functional as F
sys.path.insert(0, __file__.rsplit("/", 1)[0])
from a2j_latency import Folded, random_a2j, crelu, fold
from frames_in_flight import graphs, fps
from conv_alternatives import graph_ms
torch.backends.cudnn.benchmark = True
cl = lambda t: t.contiguous(memory_format=torch.channels_last)


class Branched(Folded):
    """The same network; forward on three streams, and optionally the two 2048-channel first convolutions merged."""
    def __init__(s, m, dtype, merge):
        super().__init__(m, dtype)
        s.merge = merge
        (r0, d0) = s.heads[1][0][0], s.heads[2][0][0]
        s.rd0 = (cl(torch.cat([r0[0], d0[0]])), torch.cat([r0[1], d0[1]]), r0[2])
        s.side = [torch.cuda.Stream(), torch.cuda.Stream()]

    def tail(s, x, h):  # a head after its first convolution
        for f in h[0][1:]: x = crelu(x, f)
        c = h[1]; return F.conv2d(x, c.weight.to(s.dtype), c.bias.to(s.dtype), padding=1)

    def __call__(s, x):
        main = torch.cuda.current_stream()
        x = F.max_pool2d(crelu(x.to(s.dtype), s.stem), 3, 2, 1)
        for b in s.blocks[:13]: x = s.block(x, b)
        x3 = x
        s.side[0].wait_stream(main)
        with torch.cuda.stream(s.side[0]):
            cls = s.head(x3, s.heads[0])
        x3.record_stream(s.side[0])
        for b in s.blocks[13:]: x = s.block(x, b)
        if s.merge:
            both = crelu(x, s.rd0)
            r, d = cl(both[:, :256]), cl(both[:, 256:])
        else:
            r, d = crelu(x, s.heads[1][0][0]), crelu(x, s.heads[2][0][0])
        s.side[1].wait_stream(main)
        with torch.cuda.stream(s.side[1]):
            reg = s.tail(r, s.heads[1])
        r.record_stream(s.side[1])
        dep = s.tail(d, s.heads[2])
        main.wait_stream(s.side[0]); main.wait_stream(s.side[1])
        return cls, reg, dep


def a2j_part():
    torch.manual_seed(0)
    m = random_a2j()
    variants = [("sequential", Folded(m, torch.float16)), ("branches", Branched(m, torch.float16, False)),
                ("branches, reg0+dep0 merged", Branched(m, torch.float16, True))]
    x = cl(torch.randn(4, 3, 176, 176, device="cuda"))
    ref = variants[0][1](x)
    for name, fn in variants[1:]:
        out = fn(x); torch.cuda.synchronize()
        diffs = [((a.float() - b.float()).abs().max() / b.float().abs().max()).item() for a, b in zip(out, ref)]
        print(f"{name} vs sequential, max |diff| / max |ref| per head: {[round(d, 5) for d in diffs]}")
    print(torch.cuda.get_device_name(), "A2J-R50 folded fp16 graphs, 25-view frames/s (views/s at 1 600 views):")
    for name, fn in variants:
        slots = graphs(fn, 25, 3)
        row = [f"{k} in flight {fps(slots[:k]):6.0f}" for k in (1, 2, 3)]
        if "--large" in sys.argv: row.append(f"1 600 views {fps(graphs(fn, 1600, 1), 10) * 1600:7.0f}")
        print(f"  {name:28s} " + "; ".join(row), flush=True)


def teacher_part():
    torch.manual_seed(0)
    enc = nn.Sequential(nn.Conv2d(64, 64, 3, padding=1), nn.BatchNorm2d(64), nn.ReLU(), nn.MaxPool2d(3, 2),
                        nn.Conv2d(64, 128, 3, padding=1), nn.BatchNorm2d(128), nn.ReLU(), nn.MaxPool2d(3, 2),
                        nn.Conv2d(128, 256, 2)).cuda().eval()
    for mod in enc.modules():
        if isinstance(mod, nn.BatchNorm2d):
            mod.running_var.uniform_(0.5, 1.5); mod.running_mean.normal_(0, 0.1)

    def folded(dtype):
        f1, f2 = fold(enc[0], enc[1], dtype), fold(enc[4], enc[5], dtype)
        w3, b3 = cl(enc[8].weight.to(dtype)), enc[8].bias.to(dtype)
        def run(x):
            y = F.max_pool2d(crelu(x.to(dtype), f1), 3, 2)
            y = F.max_pool2d(crelu(y, f2), 3, 2)
            return F.conv2d(y, w3, b3).float()
        return run

    variants = [("modules fp32", lambda x: enc(x)), ("folded fp32", folded(torch.float32)),
                ("folded fp16", folded(torch.float16))]
    print("teacher encoder, channels-last input (TF32 allowed in cuDNN:", torch.backends.cudnn.allow_tf32, ")")
    for frames in (1, 64):
        maps = frames * 25 * 14
        x = cl(torch.randn(maps, 64, 11, 11, device="cuda"))
        ref = enc(x)
        row = []
        for name, fn in variants:
            err = ((fn(x) - ref).abs().max() / ref.abs().max()).item()
            ms = graph_ms(lambda: fn(x))
            row.append(f"{name} {ms:.3f} ms ({ms / frames * 1e3:.1f} us a frame, diff {err:.1e})")
        print(f"  {frames} frame(s), {maps} maps: " + "; ".join(row), flush=True)


if __name__ == "__main__":
    with torch.inference_mode():
        if "--teacher" in sys.argv: teacher_part()
        a2j_part()
