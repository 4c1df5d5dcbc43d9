# Where a frame's GPU time goes, from an Nsight Compute CSV (ncu --csv --metrics gpu__time_duration.sum) of
# `handview bench --graphs off`: the kernels are cut into batches at the renderer's scatter kernel; batches
# with the same kernel count and a GPU time within 1.4x of each other are taken to be one bench cell (a
# column at one batch size), and each cell's median batch is summed by kind of kernel, with its longest
# kernels and its longest ones that are not convolutions. Usage: kernel_profile.py NCU.csv
import collections, csv, re, sys

rows = []
with open(sys.argv[1], newline="") as f:
    lines = [line for line in f if line.startswith('"')]
for r in csv.DictReader(lines):
    if r.get("Metric Name") == "gpu__time_duration.sum":
        scale = {"ns": 1e-3, "nsecond": 1e-3, "us": 1.0, "usecond": 1.0, "ms": 1e3, "msecond": 1e3}[r["Metric Unit"]]
        rows.append((r["Kernel Name"], float(r["Metric Value"].replace(",", "")) * scale))

KINDS = [("render", re.compile(r"scatterViews|emptyToBackground")),
         # cuDNN hands some 1x1 convolutions to cuBLASLt (nvjet kernels): they count as convolutions here
         ("convolution", re.compile(r"conv|xmma|implicit|cudnn|fprop|nvjet|sm90_|sm80_", re.I)),
         ("matrix product", re.compile(r"gemm|gemv", re.I)),
         ("reduction, softmax, top-k", re.compile(r"reduce|softmax|topk|sort|radix|scan", re.I))]


def kind(name):
    return next((k for k, pattern in KINDS if pattern.search(name)), "other (elementwise, copies, pooling)")


frames, current = [], None
for name, us in rows:
    if re.search(r"\bscatterViews\(", name):
        current = []
        frames.append(current)
    if current is not None:
        current.append((name, us))
by_count = collections.defaultdict(list)
for frame in frames[:-1]:  # the last one runs into whatever came after
    by_count[len(frame)].append(frame)
cells = []
for count, group in by_count.items():
    group.sort(key=lambda fr: sum(us for _, us in fr))
    cells.append([group[0]])
    for fr in group[1:]:
        if sum(us for _, us in fr) > 1.4 * sum(us for _, us in cells[-1][-1]):
            cells.append([])
        cells[-1].append(fr)
print(f"{len(rows)} kernels, {len(frames)} batches")
for group in sorted(cells, key=lambda g: (len(g[0]), sum(us for _, us in g[0]))):
    median = group[len(group) // 2]
    count, total = len(median), sum(us for _, us in median)
    by_kind = collections.Counter()
    kernels = collections.Counter()
    for name, us in median:
        by_kind[kind(name)] += us
        kernels[kind(name)] += 1
    parts = ", ".join(f"{k} {us:.0f} us ({kernels[k]})" for k, us in by_kind.most_common())
    print(f"batches of {count} kernels (x{len(group)}): GPU {total:.0f} us a batch, mean {total / count:.1f} us a kernel: {parts}")
    for name, us in sorted(median, key=lambda x: -x[1])[:6]:
        print(f"    {us:9.1f} us  {name[:110]}")
    print("    not convolutions:")
    for name, us in sorted((k for k in median if kind(k[0]) != "convolution"), key=lambda x: -x[1])[:8]:
        print(f"    {us:9.1f} us  {name[:110]}")
