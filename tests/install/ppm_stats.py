#!/usr/bin/python3
"""ppm_stats.py IMAGE.ppm: the fractions of a binary PPM (P6, as povray-qmap +FP writes it)
that are ink (grey < 0.1), paper (grey > 0.9), mid-grey (|grey - 0.5| < 0.02) and marked
(grey < 0.8: filtered marks thinner than a pixel are grey, not black), on one line:
"ink 0.123 paper 0.456 grey 0.321 marked 0.2". POV-Ray writes a comment line in the header."""
import sys


def read_ppm(path: str) -> tuple[int, int, int, bytes]:
    data = open(path, "rb").read()
    fields: list[bytes] = []
    i = 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            i = data.index(b"\n", i) + 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    if fields[0] != b"P6":
        sys.exit(f"{path}: not a binary PPM (P6)")
    w, h, top = (int(f) for f in fields[1:])
    return w, h, top, data[i + 1:i + 1 + w * h * 3]


w, h, top, px = read_ppm(sys.argv[1])
grey = [sum(px[k:k + 3]) / (3.0 * top) for k in range(0, len(px), 3)]
n = len(grey)
print(f"ink {sum(v < 0.1 for v in grey) / n:.3f} paper {sum(v > 0.9 for v in grey) / n:.3f} "
      f"grey {sum(abs(v - 0.5) < 0.02 for v in grey) / n:.3f} "
      f"marked {sum(v < 0.8 for v in grey) / n:.3f}")
