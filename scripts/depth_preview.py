#!/usr/bin/env python3
"""A small colour picture of a 16-bit depth PNG (mm) for the docs, with no dependencies beyond Python.

    scripts/depth_preview.py IN.png OUT.png [--near MM] [--far MM] [--scale N]

Near is warm, far is cool, no depth is dark grey; every N-th pixel (default 2) is kept.
"""
import argparse
import struct
import zlib


def read_png16(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise SystemExit(f"{path}: not a PNG")
    pos, idat, width = 8, b"", 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 16 or colour != 0 or interlace:
                raise SystemExit(f"{path}: expected a 16-bit grey PNG without interlacing")
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, bpp = zlib.decompress(idat), width * 2, 2
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b, c = prev[i], prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([line[2 * x] << 8 | line[2 * x + 1] for x in range(width)])
        prev = line
    return width, height, rows


def colour(d, near, far):
    if d == 0:
        return (40, 40, 40)
    t = min(1.0, max(0.0, (d - near) / (far - near)))
    stops = [(0.0, (255, 80, 30)), (0.35, (250, 220, 60)), (0.7, (60, 170, 200)), (1.0, (40, 60, 150))]
    for (t0, c0), (t1, c1) in zip(stops, stops[1:]):
        if t <= t1:
            s = (t - t0) / (t1 - t0)
            return tuple(int(c0[k] + s * (c1[k] - c0[k])) for k in range(3))
    return stops[-1][1]


def write_png_rgb(path, width, height, pixels):
    raw = b"".join(b"\x00" + bytes(v for p in row for v in p) for row in pixels)
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("input")
    ap.add_argument("output")
    ap.add_argument("--near", type=float, default=300)
    ap.add_argument("--far", type=float, default=1100)
    ap.add_argument("--scale", type=int, default=2)
    a = ap.parse_args()
    width, height, rows = read_png16(a.input)
    out = [[colour(rows[y][x], a.near, a.far) for x in range(0, width, a.scale)] for y in range(0, height, a.scale)]
    write_png_rgb(a.output, len(out[0]), len(out), out)


if __name__ == "__main__":
    main()
