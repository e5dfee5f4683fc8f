#!/usr/bin/env python3
"""Draws sky_cube.dds, the cube map env_teapot reflects: a blue sky growing pale towards the
horizon, a sun, and a checkered tan ground, as seen from the cube's centre. Six 32x32 faces
of A8R8G8B8 in D3DCUBEMAP_FACES order (+X, -X, +Y, -Y, +Z, -Z), one level, in a DDS file
with the cube map caps. Made for this project (free to ship); run it again to remake it."""
import math
import struct
import sys

N = 32
SUN = (0.45, 0.5, 0.74)


def direction(face, x, y):
    """The direction through texel (x, y) of a face, by D3D9's cube map face table."""
    s, t = 2 * (x + 0.5) / N - 1, 2 * (y + 0.5) / N - 1
    return [(1, -t, -s), (-1, -t, s), (s, 1, t), (s, -1, -t), (s, -t, 1), (-s, -t, -1)][face]


def color(d):
    length = math.sqrt(sum(c * c for c in d))
    x, y, z = (c / length for c in d)
    if y < 0:  # the ground: a checkerboard on the plane y = -1
        u, v = x / -y, z / -y
        light = (int(math.floor(u * 2)) + int(math.floor(v * 2))) % 2
        fade = min(1.0, -y * 3)  # into haze at the horizon
        r, g, b = (150, 120, 80) if light else (95, 70, 45)
        return tuple(int(c * fade + 200 * (1 - fade)) for c in (r, g, b))
    sun = sum(a * b for a, b in zip((x, y, z), SUN)) / math.sqrt(sum(c * c for c in SUN))
    if sun > 0.985:
        return 255, 240, 170
    h = y ** 0.6
    return int(200 - 150 * h), int(215 - 110 * h), int(235 - 25 * h)


def main(path):
    header = bytearray(128)
    header[0:4] = b"DDS "
    struct.pack_into("<7I", header, 4, 124, 0x1 | 0x2 | 0x4 | 0x1000 | 0x8, N, N, N * 4, 0, 1)
    struct.pack_into("<8I", header, 76, 32, 0x41, 0, 32, 0xFF0000, 0xFF00, 0xFF, 0xFF000000)
    struct.pack_into("<2I", header, 108, 0x1000 | 0x8, 0x200 | 0xFC00)
    texels = bytearray()
    for face in range(6):
        for y in range(N):
            for x in range(N):
                r, g, b = color(direction(face, x, y))
                texels += struct.pack("<I", 0xFF000000 | r << 16 | g << 8 | b)
    with open(path, "wb") as f:
        f.write(bytes(header) + bytes(texels))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "sky_cube.dds")
