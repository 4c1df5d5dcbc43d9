# Where batch-1 time goes: A2J-R50 alone (random weights, 176x176, bf16, channels-last) in PyTorch on the
# GPU machine, eager and as a CUDA graph, with the modules' batch norms and with them folded into cuDNN's
# fused conv-bias-ReLU kernels. No part of HandView: a yardstick for `handview bench`'s batch-1 figures.
import time, torch, torch.nn as nn, torch.nn.functional as F
torch.backends.cudnn.benchmark = True
dev = "cuda"

class Bottleneck(nn.Module):
    def __init__(s, inp, planes, stride, dil):
        super().__init__()
        s.c1, s.b1 = nn.Conv2d(inp, planes, 1, bias=False), nn.BatchNorm2d(planes)
        s.c2, s.b2 = nn.Conv2d(planes, planes, 3, stride, dil, dil, bias=False), nn.BatchNorm2d(planes)
        s.c3, s.b3 = nn.Conv2d(planes, planes * 4, 1, bias=False), nn.BatchNorm2d(planes * 4)
        s.down = None
        if stride != 1 or inp != planes * 4:
            s.down = nn.Sequential(nn.Conv2d(inp, planes * 4, 1, stride, bias=False), nn.BatchNorm2d(planes * 4))
    def forward(s, x):
        i = s.down(x) if s.down is not None else x
        o = F.relu(s.b1(s.c1(x))); o = F.relu(s.b2(s.c2(o)))
        return F.relu(s.b3(s.c3(o)) + i)

def head(inp, out):
    layers = []
    for k in range(4):
        layers += [nn.Conv2d(inp if k == 0 else 256, 256, 3, padding=1), nn.BatchNorm2d(256), nn.ReLU()]
    return nn.Sequential(*layers, nn.Conv2d(256, out, 3, padding=1))

class A2J(nn.Module):
    def __init__(s, joints=14):
        super().__init__()
        s.stem = nn.Sequential(nn.Conv2d(3, 64, 7, 2, 3, bias=False), nn.BatchNorm2d(64), nn.ReLU(), nn.MaxPool2d(3, 2, 1))
        inp, layers = 64, []
        for planes, blocks, stride, dil in [(64, 3, 1, False), (128, 4, 2, False), (256, 6, 2, False), (512, 3, 1, True)]:
            for b in range(blocks):
                layers.append(Bottleneck(inp, planes, stride if b == 0 else 1, 2 if dil and b > 0 else 1)); inp = planes * 4
        s.l123, s.l4 = nn.Sequential(*layers[:13]), nn.Sequential(*layers[13:])
        s.cls, s.reg, s.dep = head(1024, 16 * joints), head(2048, 32 * joints), head(2048, 16 * joints)
    def forward(s, x):
        x3 = s.l123(s.stem(x)); x4 = s.l4(x3)
        return s.cls(x3), s.reg(x4), s.dep(x4)

def fold(conv, bn, dtype):
    scale = bn.weight / torch.sqrt(bn.running_var + bn.eps)
    w = (conv.weight * scale.view(-1, 1, 1, 1)).to(dtype).contiguous(memory_format=torch.channels_last)
    b = conv.bias if conv.bias is not None else torch.zeros_like(bn.running_mean)
    return w, ((b - bn.running_mean) * scale + bn.bias).to(dtype), conv
def crelu(x, f): return torch.ops.aten.cudnn_convolution_relu(x, f[0], f[1], f[2].stride, f[2].padding, f[2].dilation, 1)
def caddrelu(x, f, z): return torch.ops.aten.cudnn_convolution_add_relu(x, f[0], z, 1.0, f[1], f[2].stride, f[2].padding, f[2].dilation, 1)
def cplain(x, f): return F.conv2d(x, f[0], f[1], f[2].stride, f[2].padding, f[2].dilation)

class Folded:
    def __init__(s, m, dtype):
        s.stem = fold(m.stem[0], m.stem[1], dtype)
        s.blocks = [(fold(b.c1, b.b1, dtype), fold(b.c2, b.b2, dtype), fold(b.c3, b.b3, dtype),
                     fold(b.down[0], b.down[1], dtype) if b.down is not None else None) for b in list(m.l123) + list(m.l4)]
        s.heads = [([fold(h[3 * k], h[3 * k + 1], dtype) for k in range(4)], h[12]) for h in (m.cls, m.reg, m.dep)]
        s.dtype = dtype
    def block(s, x, b):
        i = cplain(x, b[3]) if b[3] is not None else x
        return caddrelu(crelu(crelu(x, b[0]), b[1]), b[2], i)
    def head(s, x, h):
        for f in h[0]: x = crelu(x, f)
        c = h[1]; return F.conv2d(x, c.weight.to(s.dtype), c.bias.to(s.dtype), padding=1)
    def __call__(s, x):
        x = F.max_pool2d(crelu(x.to(s.dtype), s.stem), 3, 2, 1)
        for b in s.blocks[:13]: x = s.block(x, b)
        x3 = x
        for b in s.blocks[13:]: x = s.block(x, b)
        return s.head(x3, s.heads[0]), s.head(x, s.heads[1]), s.head(x, s.heads[2])

def timed(fn, x, graph, reps=200):
    with torch.inference_mode():
        s = torch.cuda.Stream(); s.wait_stream(torch.cuda.current_stream())
        with torch.cuda.stream(s):
            for _ in range(3): fn(x)
        torch.cuda.current_stream().wait_stream(s); torch.cuda.synchronize()
        if graph:
            g = torch.cuda.CUDAGraph()
            with torch.cuda.graph(g): fn(x)
            run = g.replay
        else:
            run = lambda: fn(x)
        for _ in range(5): run()
        torch.cuda.synchronize(); t = time.perf_counter()
        for _ in range(reps): run()
        torch.cuda.synchronize()
        return (time.perf_counter() - t) / reps * 1e3

def random_a2j():
    m = A2J().to(dev).eval().to(memory_format=torch.channels_last)
    for mod in m.modules():
        if isinstance(mod, nn.BatchNorm2d):
            mod.running_var.uniform_(0.5, 1.5); mod.running_mean.normal_(0, 0.1)
    return m

if __name__ == "__main__":
    torch.manual_seed(0)
    m = random_a2j()
    with torch.inference_mode():
        folded = Folded(m, torch.bfloat16)
        x = torch.randn(2, 3, 176, 176, device=dev).contiguous(memory_format=torch.channels_last)
        with torch.autocast("cuda", torch.bfloat16):
            ref = m(x)
        ours = folded(x)
        print("folded vs modules (bf16), max |diff| / max |ref| per head:",
              [round(((a.float() - b.float()).abs().max() / b.float().abs().max()).item(), 4) for a, b in zip(ours, ref)])
    def modules(x):
        with torch.autocast("cuda", torch.bfloat16): return m(x)
    print("A2J-R50 176x176 bf16 channels-last, ms per batch (views/s):")
    for batch in [1, 3, 8, 25, 200, 1600]:
        x = torch.randn(batch, 3, 176, 176, device=dev).contiguous(memory_format=torch.channels_last)
        row = []
        for name, fn, graph in [("modules eager", modules, False), ("modules graph", modules, True),
                                ("folded eager", folded, False), ("folded graph", folded, True)]:
            ms = timed(fn, x, graph, reps=200 if batch <= 25 else 20)
            row.append(f"{name} {ms:.3f} ({batch / ms * 1e3:.0f})")
        print(f"  batch {batch}: " + "; ".join(row), flush=True)
