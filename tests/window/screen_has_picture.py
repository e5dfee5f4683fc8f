#!/usr/bin/env python3
"""screen_has_picture.py XWD MIN_PIXELS: exits 0 when the xwd screenshot (TrueColor, 24 or
32 bits a pixel, as Xvfb's) has at least MIN_PIXELS pixels with red and green above 16/255 and more red than blue:
the Lights tutorial's yellow cylinder, lit or dim, which neither a black window nor the
tutorial's blue clear colour has."""
import struct
import sys

data = open(sys.argv[1], "rb").read()
fields = struct.unpack(">25I", data[:100])
header_size, width, height = fields[0], fields[4], fields[5]
byte_order, bits_per_pixel, bytes_per_line, ncolors = fields[7], fields[11], fields[12], fields[19]
if bits_per_pixel not in (24, 32):
    sys.exit(f"screen_has_picture: {bits_per_pixel} bits per pixel, expected 24 or 32")
n = bits_per_pixel // 8
pixels = data[header_size + 12 * ncolors:]
lit = 0
for y in range(height):
    row = pixels[y * bytes_per_line:y * bytes_per_line + width * n]
    for x in range(width):
        p = row[n * x:n * x + n]
        b, g, r = (p[0], p[1], p[2]) if byte_order == 0 else (p[n - 1], p[n - 2], p[n - 3])
        lit += r > 16 and g > 16 and r > b
print(f"screen_has_picture: {lit} yellow pixels on the {width}x{height} screen")
sys.exit(0 if lit >= int(sys.argv[2]) else 1)
