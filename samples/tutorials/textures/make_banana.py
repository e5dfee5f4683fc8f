#!/usr/bin/env python3
"""Draws banana.bmp, the image the Textures tutorial maps onto its cylinder: a yellow
banana with a brown tip on a green ground, 128x128, 24-bit BMP. Made for this project
(free to ship); run it again to remake the file."""
import math
import struct
import sys

W = H = 128


def pixel(x, y):
    u, v = (x + 0.5) / W, (y + 0.5) / H
    # Ground: green with a faint diagonal weave, so texture filtering has detail to show.
    weave = 0.5 + 0.5 * math.sin((u + v) * 40.0) * math.sin((u - v) * 40.0)
    r, g, b = 40 + 30 * weave, 110 + 50 * weave, 40
    # The banana: a band along an arc around (0.5, 1.25).
    d = math.hypot(u - 0.5, v - 1.25)
    angle = math.atan2(u - 0.5, 1.25 - v)
    thickness = 0.11 * math.cos(angle * 1.6)
    if abs(angle) < 0.85 and abs(d - 0.8) < thickness:
        shade = 1.0 - 0.35 * ((d - 0.8) / max(thickness, 1e-6)) ** 2
        r, g, b = 250 * shade, 215 * shade, 40 * shade
        if abs(angle) > 0.72:  # the brown tips
            r, g, b = 110, 70, 20
    return int(r), int(g), int(b)


def main(path):
    row_bytes = W * 3
    pixels = bytearray()
    for y in range(H - 1, -1, -1):  # BMP rows bottom-up
        for x in range(W):
            r, g, b = pixel(x, y)
            pixels += bytes((b, g, r))
    header = b"BM" + struct.pack("<IHHI", 54 + len(pixels), 0, 0, 54)
    info = struct.pack("<IiiHHIIiiII", 40, W, H, 1, 24, 0, len(pixels), 2835, 2835, 0, 0)
    with open(path, "wb") as f:
        f.write(header + info + pixels)
    assert row_bytes % 4 == 0


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "banana.bmp")
