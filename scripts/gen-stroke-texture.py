#!/usr/bin/env python3
"""Writes include_files/qmap_strokes.png, the stroke texture of QMap_Tonal_Art_Map
(include_files/qmap_styles.inc; docs/qmap-reference.md, section 15).

A prioritised stroke texture (Winkenbach and Salesin 1994; a tonal art map, Praun et al.
2001) as one threshold image: strokes are drawn one after another, in three layers of
directions (hatching, then cross-hatching, then a third direction for the darkest tones),
and each pixel keeps the rank of the first stroke that covers it. The ranks are then
replaced by their share of the tile (the empirical CDF, each stroke's pixels at the
midpoint of its step), so that thresholding the image at t inks a fraction t of the tile:
    ink where value < t      (qmap { pattern { image_pattern { png "qmap_strokes.png" } ... } })
A darker tone (a larger t) keeps every stroke of a lighter one and adds strokes: the
textures are nested by construction. Pixels no stroke covers are 1 (never in for t <= 1).
The tile wraps around, so it repeats without seams. 16-bit grey PNG, deterministic
(fixed seed; pure Python, no third-party modules).

Usage: scripts/gen-stroke-texture.py [--size N] [--strokes N] [--check] [OUT]
  --check  exit 1 unless OUT (default include_files/qmap_strokes.png) is what this writes
"""
import argparse
import math
import os
import random
import struct
import sys
import zlib

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (coverage of the tile the layer ends at, direction in degrees, its spread), lightest first:
# hatching up to 40% ink, cross-hatching up to 72%, a third direction up to 96%.
LAYERS = [(0.40, -12.0, 6.0), (0.72, 62.0, 6.0), (0.96, -58.0, 6.0)]


def draw(size, strokes, seed=20):
    """Strokes, layer by layer, each layer until it reaches its coverage (at most `strokes`
    in all); returns each pixel's first stroke (k = none) and the number k drawn."""
    rng = random.Random(seed)
    rank = [strokes] * (size * size)  # strokes = covered by none
    k, covered = 0, 0
    for target, angle, spread in LAYERS:
        while covered < target * size * size and k < strokes:
            a = math.radians(angle + rng.uniform(-spread, spread))
            length = rng.uniform(0.08, 0.3) * size
            width = rng.uniform(1.1, 2.2)
            bend = rng.uniform(-0.08, 0.08) * length  # a slight arc
            x0, y0 = rng.uniform(0, size), rng.uniform(0, size)
            dx, dy = math.cos(a), math.sin(a)
            steps = int(length * 2) + 1
            for i in range(steps + 1):
                s = i / steps
                taper = min(1.0, 4.0 * s, 4.0 * (1.0 - s)) * 0.5 + 0.5  # thinner ends
                r = 0.5 * width * taper
                off = bend * 4.0 * s * (1.0 - s)
                cx = x0 + dx * length * s - dy * off
                cy = y0 + dy * length * s + dx * off
                for py in range(int(math.floor(cy - r)), int(math.ceil(cy + r)) + 1):
                    for px in range(int(math.floor(cx - r)), int(math.ceil(cx + r)) + 1):
                        if (px + 0.5 - cx) ** 2 + (py + 0.5 - cy) ** 2 <= r * r:
                            j = (py % size) * size + (px % size)
                            if rank[j] > k:
                                covered += rank[j] == strokes
                                rank[j] = k
            k += 1
    for j, r in enumerate(rank):
        if r == strokes:
            rank[j] = k  # none: after the last stroke
    return rank, k


def threshold_image(rank, strokes, size):
    """Each rank -> its share of the tile (midpoint of its step of the CDF); none -> 1."""
    n = size * size
    count = [0] * (strokes + 1)
    for r in rank:
        count[r] += 1
    value, below = [0.0] * (strokes + 1), 0
    for r in range(strokes):
        value[r] = (below + 0.5 * count[r]) / n
        below += count[r]
    value[strokes] = 1.0
    return [value[r] for r in rank]


def png16(values, size):
    raw = bytearray()
    for y in range(size):
        raw.append(0)
        for x in range(size):
            raw += struct.pack(">H", int(round(values[y * size + x] * 65535)))
    def chunk(t, d):
        c = t + d
        return struct.pack(">I", len(d)) + c + struct.pack(">I", zlib.crc32(c) & 0xFFFFFFFF)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 16, 0, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b""))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--size", type=int, default=256)
    ap.add_argument("--strokes", type=int, default=4000)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("out", nargs="?", default=os.path.join(ROOT, "include_files", "qmap_strokes.png"))
    a = ap.parse_args()
    rank, strokes = draw(a.size, a.strokes)
    data = png16(threshold_image(rank, strokes, a.size), a.size)
    if a.check:
        with open(a.out, "rb") as f:
            same = f.read() == data
        print("gen-stroke-texture: %s is %s" % (a.out, "up to date" if same else "out of date"))
        return 0 if same else 1
    with open(a.out, "wb") as f:
        f.write(data)
    covered = sum(1 for r in rank if r < strokes) / float(len(rank))
    print("gen-stroke-texture: wrote %s (%dx%d, %d strokes, %.1f%% covered)" % (a.out, a.size, a.size, strokes, 100 * covered))
    return 0


if __name__ == "__main__":
    sys.exit(main())
