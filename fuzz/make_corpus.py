#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets: DIR/ply, DIR/xyz, DIR/off (tiny valid files in
each encoding, with and without normals) and DIR/detect (small clouds in fuzz_detect.cpp's
byte layout: a plane with a hole, a circle, a line, a flat grid, identical points).
    make_corpus.py DIR"""
import math
import os
import struct
import sys

out = sys.argv[1]


def write(kind, name, data):
    os.makedirs(os.path.join(out, kind), exist_ok=True)
    with open(os.path.join(out, kind, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("ascii"))


square = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (1.0, 1.0, 0.5)]


def ply_header(fmt, props, count=len(square), extra=""):
    return ("ply\nformat %s 1.0\ncomment seed\nelement vertex %d\n" % (fmt, count) +
            "".join("property %s %s\n" % p for p in props) + extra + "end_header\n")


xyz = [("float", "x"), ("float", "y"), ("float", "z")]
normals = [("float", "nx"), ("float", "ny"), ("float", "nz")]
write("ply", "ascii.ply", ply_header("ascii", xyz) + "".join("%g %g %g\n" % p for p in square))
write("ply", "ascii_normals.ply", ply_header("ascii", xyz + normals) +
      "".join("%g %g %g 0 0 1\n" % p for p in square))
write("ply", "binary_le.ply", ply_header("binary_little_endian", xyz).encode() +
      b"".join(struct.pack("<3f", *p) for p in square))
write("ply", "binary_be_double.ply",
      ply_header("binary_big_endian", [("double", a) for a in "xyz"]).encode() +
      b"".join(struct.pack(">3d", *p) for p in square))
faces = "element face 1\nproperty list uchar int vertex_indices\n"
write("ply", "normals_faces.ply",
      ply_header("binary_little_endian", xyz + normals + [("uchar", "red")], extra=faces).encode() +
      b"".join(struct.pack("<6fB", *p, 0, 0, 1, 9) for p in square) + struct.pack("<B3i", 3, 0, 1, 2))

write("xyz", "plain.xyz", "".join("%g %g %g\n" % p for p in square))
write("xyz", "normals.xyz", "# comment\n" + "".join("%g %g %g 0 0 1\n" % p for p in square))
write("xyz", "count.xyz", "%d\n" % len(square) + "".join("%g\t%g\t%g\n" % p for p in square))

write("off", "plain.off", "OFF\n%d 1 0\n" % len(square) + "".join("%g %g %g\n" % p for p in square) +
      "3 0 1 2\n")
write("off", "normals.off", "NOFF %d 0 0\n" % len(square) +
      "".join("%g %g %g 0 0 1\n" % p for p in square))
write("off", "colour.off", "COFF\n# c\n%d 0 0\n" % len(square) +
      "".join("%g %g %g 1 0 0 1\n" % p for p in square))


def cloud(options, points):
    return bytes(options) + b"".join(struct.pack("<3f", *p) for p in points)


plane = [(i + 0.1 * ((i * 7 + j * 3) % 5 - 2), j + 0.1 * ((i * 3 + j * 5) % 5 - 2), 0.0)
         for i in range(13) for j in range(13) if math.hypot(i - 6, j - 6) >= 3]
circle = [(math.cos(t * 2 * math.pi / 40), math.sin(t * 2 * math.pi / 40), 0.0) for t in range(40)]
write("detect", "plane_hole", cloud([0, 23, 72, 77], plane))
write("detect", "plane_hole_feature", cloud([1, 11, 72, 77], plane))
write("detect", "plane_hole_topological", cloud([2, 11, 40, 120], plane))
write("detect", "circle", cloud([3, 5, 72, 77], circle))
write("detect", "line", cloud([0, 11, 72, 77], [(i, 0.0, 0.0) for i in range(30)]))
write("detect", "flat_grid", cloud([0, 11, 72, 77], [(i, j, 0.0) for i in range(10) for j in range(10)]))
write("detect", "identical", cloud([0, 11, 72, 77], [(1.0, 2.0, 3.0)] * 20))
