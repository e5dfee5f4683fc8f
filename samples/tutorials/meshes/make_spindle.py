#!/usr/bin/env python3
"""Writes spindle.x: a lathe-turned spindle as a text .x file, the mesh the Meshes tutorial
loads in place of the SDK's tiger. A profile revolved about the y axis in 24 segments, quads
with smooth normals and texture coordinates (u round, v down the profile), two materials: the
turned body with banana.bmp, and the two end caps in plain red. Ours to ship."""
import math
import sys

PROFILE = [(0.0, -1.0), (0.55, -1.0), (0.62, -0.85), (0.35, -0.45), (0.42, -0.05), (0.7, 0.45),
           (0.62, 0.85), (0.5, 1.0), (0.0, 1.0)]
SEGMENTS = 24


def main(path):
    rings = len(PROFILE)
    vertices, normals, coords = [], [], []
    for i, (r, y) in enumerate(PROFILE):
        # The profile's normal: perpendicular to the chord through the neighbours, outwards.
        (r0, y0), (r1, y1) = PROFILE[max(i - 1, 0)], PROFILE[min(i + 1, rings - 1)]
        nr, ny = (y1 - y0), -(r1 - r0)
        length = math.hypot(nr, ny) or 1.0
        nr, ny = nr / length, ny / length
        for s in range(SEGMENTS + 1):  # the seam repeated, for the texture's wrap
            a = 2 * math.pi * s / SEGMENTS
            vertices.append((r * math.cos(a), y, r * math.sin(a)))
            normals.append((nr * math.cos(a), ny, nr * math.sin(a)))
            coords.append((s / SEGMENTS, i / (rings - 1)))
    faces, materials = [], []
    for i in range(rings - 1):
        for s in range(SEGMENTS):
            a, b = i * (SEGMENTS + 1) + s, i * (SEGMENTS + 1) + s + 1
            c, d = b + SEGMENTS + 1, a + SEGMENTS + 1
            faces.append((a, d, c, b))
            materials.append(1 if i in (0, rings - 2) else 0)

    def vectors(items):
        return ",\n".join("  %.6f; %.6f; %.6f;" % v for v in items) + ";\n"

    with open(path, "w") as out:
        out.write("xof 0303txt 0032\n// spindle.x: made by make_spindle.py\n\n")
        out.write("Material Body {\n  1.0; 1.0; 1.0; 1.0;;\n  12.0;\n  0.3; 0.3; 0.3;;\n  0.0; 0.0; 0.0;;\n")
        out.write("  TextureFilename { \"banana.bmp\"; }\n}\n\n")
        out.write("Frame Spindle {\n  FrameTransformMatrix {\n")
        out.write("    1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0;;\n  }\n")
        out.write("  Mesh {\n  %d;\n" % len(vertices) + vectors(vertices))
        out.write("  %d;\n" % len(faces) + ",\n".join("  4; %d, %d, %d, %d;" % f for f in faces) + ";\n")
        out.write("  MeshNormals {\n  %d;\n" % len(normals) + vectors(normals))
        out.write("  %d;\n" % len(faces) + ",\n".join("  4; %d, %d, %d, %d;" % f for f in faces) + ";\n  }\n")
        out.write("  MeshTextureCoords {\n  %d;\n" % len(coords))
        out.write(",\n".join("  %.6f; %.6f;" % c for c in coords) + ";\n  }\n")
        out.write("  MeshMaterialList {\n  2;\n  %d;\n" % len(faces))
        out.write(",\n".join("  %d" % m for m in materials) + ";\n")
        out.write("  { Body }\n  Material Caps {\n    0.8; 0.15; 0.1; 1.0;;\n    20.0;\n    0.6; 0.6; 0.6;;\n")
        out.write("    0.0; 0.0; 0.0;;\n  }\n  }\n  }\n}\n")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "spindle.x")
