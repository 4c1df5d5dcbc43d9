# Does a second frame in flight fill the GPU's idle time? A2J-R50 (random weights, BN folded into cuDNN's
# fused kernels, fp16, channels-last) on one frame's 25 (or 3) views, captured as CUDA graphs: frames/s with
# one graph replayed back to back on one stream, against K graphs (own inputs, outputs and memory pools)
# replayed round-robin on K streams, so that up to K frames run at once. No part of HandView: it says whether
# `Pipeline` should keep more than one batch in flight.
import sys, time, torch
sys.path.insert(0, __file__.rsplit("/", 1)[0])
from a2j_latency import Folded, random_a2j
torch.backends.cudnn.benchmark = True

def graphs(fn, views, k):
    out = []
    for _ in range(k):
        s = torch.cuda.Stream()
        x = torch.randn(views, 3, 176, 176, device="cuda").contiguous(memory_format=torch.channels_last)
        s.wait_stream(torch.cuda.current_stream())
        with torch.cuda.stream(s):
            for _ in range(3): fn(x)
        torch.cuda.synchronize()
        g = torch.cuda.CUDAGraph()
        with torch.cuda.graph(g, stream=s): y = fn(x)
        out.append((g, s, x, y))
    return out

def fps(slots, frames=600):
    for g, s, *_ in slots:
        with torch.cuda.stream(s): g.replay()
    torch.cuda.synchronize(); t = time.perf_counter()
    for i in range(frames):
        g, s, *_ = slots[i % len(slots)]
        with torch.cuda.stream(s): g.replay()
    torch.cuda.synchronize()
    return frames / (time.perf_counter() - t)

if __name__ == "__main__":
    torch.manual_seed(0)
    with torch.inference_mode():
        folded = Folded(random_a2j(), torch.float16)
        print(torch.cuda.get_device_name(), "A2J-R50 folded fp16 graphs, frames/s (one frame = V views):")
        for views in [25, 3, 200]:
            slots = graphs(folded, views, 4)
            row = [f"{k} in flight {fps(slots[:k]):7.0f}" for k in (1, 2, 3, 4)]
            print(f"  {views:3d} views: " + "; ".join(row), flush=True)
