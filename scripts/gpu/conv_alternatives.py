# Are cuDNN's convolutions the limit? Every convolution of A2J-R50 (176x176, channels-last, fp16, BN folded)
# timed alone as cuDNN's fused conv-bias-ReLU, and each 1x1 one also as a cuBLASLt GEMM with a bias-ReLU
# epilogue (a 1x1 convolution over NHWC data is a [views*H*W, Cin] x [Cin, Cout] product); then the whole
# backbone with the 1x1s on cuBLASLt, with the downsample merged into conv3's GEMM (one product over
# [conv2's output | strided input]). No part of HandView: it says whether a GEMM back end would pay.
import sys, time, torch, torch.nn.functional as F
sys.path.insert(0, __file__.rsplit("/", 1)[0])
torch.backends.cudnn.benchmark = True
torch.backends.cuda.matmul.allow_fp16_reduced_precision_reduction = True
dev, dt = "cuda", torch.float16

def shapes():
    # (name, cin, cout, k, stride, dilation, input side) for every convolution of the backbone and the heads
    out, inp, side = [("stem", 3, 64, 7, 2, 1, 176)], 64, 44
    for li, (planes, blocks, stride, dil) in enumerate([(64, 3, 1, 0), (128, 4, 2, 0), (256, 6, 2, 0), (512, 3, 1, 1)]):
        for b in range(blocks):
            s = stride if b == 0 else 1
            d = 2 if dil and b > 0 else 1
            out += [(f"l{li+1}b{b}c1", inp, planes, 1, 1, 1, side), (f"l{li+1}b{b}c2", planes, planes, 3, s, d, side)]
            if b == 0 and (s != 1 or inp != planes * 4): out.append((f"l{li+1}b{b}down", inp, planes * 4, 1, s, 1, side))
            side //= s
            out.append((f"l{li+1}b{b}c3", planes, planes * 4, 1, 1, 1, side))
            inp = planes * 4
    for h, cin, cout in [("cls", 1024, 224), ("reg", 2048, 448), ("dep", 2048, 224)]:
        out += [(f"{h}{k}", cin if k == 0 else 256, 256 if k < 4 else cout, 3, 1, 1, 11) for k in range(5)]
    return out

def graph_ms(fn, reps=50):
    s = torch.cuda.Stream(); s.wait_stream(torch.cuda.current_stream())
    with torch.cuda.stream(s):
        for _ in range(3): fn()
    torch.cuda.current_stream().wait_stream(s); torch.cuda.synchronize()
    g = torch.cuda.CUDAGraph()
    with torch.cuda.graph(g):
        for _ in range(10): fn()
    for _ in range(3): g.replay()
    torch.cuda.synchronize(); t = time.perf_counter()
    for _ in range(reps): g.replay()
    torch.cuda.synchronize()
    return (time.perf_counter() - t) / reps / 10 * 1e3

def conv_case(views, cin, cout, k, stride, dil, side):
    x = torch.randn(views, cin, side, side, device=dev, dtype=dt).contiguous(memory_format=torch.channels_last)
    w = (torch.randn(cout, cin, k, k, device=dev) / (cin * k * k) ** 0.5).to(dt).contiguous(memory_format=torch.channels_last)
    b = torch.randn(cout, device=dev, dtype=dt)
    pad = dil * (k // 2)
    cudnn = lambda: torch.ops.aten.cudnn_convolution_relu(x, w, b, [stride] * 2, [pad] * 2, [dil] * 2, 1)
    gemm = None
    if k == 1:
        w2 = w.view(cout, cin).t()
        def gemm():
            xs = x if stride == 1 else x[:, :, ::stride, ::stride]
            a = xs.permute(0, 2, 3, 1).reshape(-1, cin)  # a view for stride 1 (NHWC storage), a copy otherwise
            return torch._addmm_activation(b, a, w2)
        ref = cudnn().permute(0, 2, 3, 1).reshape(-1, cout).float()
        err = (gemm().float() - ref).abs().max().item() / max(ref.abs().max().item(), 1e-6)
        assert err < 1e-2, f"GEMM disagrees with cuDNN by {err}"
    return cudnn, gemm

def per_conv(views):
    tot = {"cudnn": 0.0, "best": 0.0}
    print(f"-- {views} views: ms (TFLOPS) cuDNN fused | cuBLASLt GEMM+bias+ReLU")
    for name, cin, cout, k, stride, dil, side in shapes():
        osd = side // stride
        flops = 2 * views * osd * osd * cout * cin * k * k
        cudnn, gemm = conv_case(views, cin, cout, k, stride, dil, side)
        c = graph_ms(cudnn)
        line = f"{name:10s} {cin:4d}->{cout:4d} k{k} s{stride} {osd:3d}^2  {c:7.4f} ({flops / c / 1e9:5.0f})"
        best = c
        if gemm:
            g = graph_ms(gemm)
            line += f" | {g:7.4f} ({flops / g / 1e9:5.0f})"
            best = min(best, g)
        tot["cudnn"] += c; tot["best"] += best
        print(line, flush=True)
    print(f"sum: cuDNN {tot['cudnn']:.3f} ms, best of both {tot['best']:.3f} ms ({views / tot['best'] * 1e3:.0f} views/s)")

def stem_variants(views):
    # A2J's three input channels are one depth crop copied (spec 1.4), so the stem is a one-channel 7x7/2
    # convolution in disguise; as a 2x2 space-to-depth of that channel it is a stride-1 convolution over four
    # channels (a tap ky = 2*ty + dy - 1 of the 7x7 kernel lands on tap ty of phase dy of a 5x5 one, pad 2).
    x1 = torch.rand(views, 1, 176, 176, device=dev, dtype=dt).contiguous(memory_format=torch.channels_last)
    w = (torch.randn(64, 3, 7, 7, device=dev) / 12).to(dt)
    b = torch.randn(64, device=dev, dtype=dt)
    cl = lambda t: t.contiguous(memory_format=torch.channels_last)
    x3 = cl(x1.expand(-1, 3, -1, -1))
    x4 = cl(torch.cat([x3, torch.zeros_like(x1)], 1))
    w1 = w.float().sum(1, keepdim=True)
    w4 = torch.cat([w, torch.zeros_like(w[:, :1])], 1)
    w5 = torch.zeros(64, 2, 2, 5, 5, device=dev)  # [co, dy, dx, ty, tx]
    for ty in range(5):
        for dy in range(2):
            ky = 2 * ty + dy - 1
            for tx in range(5):
                for dx in range(2):
                    kx = 2 * tx + dx - 1
                    if 0 <= ky < 7 and 0 <= kx < 7: w5[:, dy, dx, ty, tx] = w1[:, 0, ky, kx]
    w5 = w5.reshape(64, 4, 5, 5)
    w44 = w5[:, :, :4, :4]
    xs = cl(F.pixel_unshuffle(x1, 2))
    xs8 = cl(torch.cat([xs, torch.zeros_like(xs)], 1))
    w48 = torch.cat([w44, torch.zeros_like(w44)], 1)
    run = lambda x, w_, s, p: (lambda: torch.ops.aten.cudnn_convolution_relu(x, cl(w_.to(dt)), b, [s] * 2, [p] * 2, [1] * 2, 1))
    ref = run(x3, w, 2, 3)().float()
    cases = [("3 ch 7x7/2 (today)", run(x3, w, 2, 3), ref), ("1 ch 7x7/2", run(x1, w1, 2, 3), None),
             ("4 ch 7x7/2, one zero", run(x4, w4, 2, 3), None), ("s2d 4 ch 5x5/1", run(xs, w5, 1, 2), None),
             ("s2d 4 ch 4x4/1 (89^2 out)", run(xs, w44, 1, 2), None), ("s2d 8 ch 4x4/1 (89^2 out)", run(xs8, w48, 1, 2), None),
             ("space-to-depth copy alone", lambda: cl(F.pixel_unshuffle(x1, 2)), None)]
    print(f"-- stem, {views} views: ms, max |diff| / max |today|")
    for name, fn, _ in cases:
        out = fn()
        diff = ""
        if out.shape == ref.shape and "copy" not in name:
            diff = f"{((out.float() - ref).abs().max() / ref.abs().max()).item():.4f}"
        print(f"  {name:28s} {graph_ms(fn):8.4f}  {diff}", flush=True)

if __name__ == "__main__":
    sizes = [int(a) for a in sys.argv[1:] if not a.startswith("--")] or [25, 75, 1600]
    with torch.inference_mode():
        for v in sizes: stem_variants(v)
        if "--stem-only" not in sys.argv:
            for v in sizes: per_conv(v)
