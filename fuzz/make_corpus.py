#!/usr/bin/env python3
"""Writes the seed corpora of the fuzz targets: DIR/ply, DIR/xyz, DIR/off (tiny valid files that
take the readers' branches: every encoding, normals, lists and other elements before and after
the vertices, comments, blank lines, CRLF) and DIR/detect (small clouds in fuzz_detect.cpp's
byte layout: a plane with a hole, a circle, a line, a flat grid, identical points, a long thin
strip).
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

# The reader's branches: elements before and after the vertices, lists in the vertex element
# (counts of every width), comments and obj_info anywhere, big-endian, mixed and integer types.
mixed = [("double", "x"), ("float", "y"), ("int", "z"), ("uchar", "red"), ("short", "nx"),
         ("ushort", "ny"), ("char", "nz")]
write("ply", "mixed_be.ply",
      ply_header("binary_big_endian", mixed, extra="obj_info made by make_corpus\n").encode() +
      b"".join(struct.pack(">dfiBhHb", p[0], p[1], round(2 * p[2]), 7, 0, 0, 1) for p in square))
write("ply", "mixed_ascii.ply",
      ply_header("ascii", mixed) +
      "".join("%g %g %d 7 0 0 1\n" % (p[0], p[1], round(2 * p[2])) for p in square))
for count_type, code in (("uchar", "B"), ("char", "b"), ("ushort", "H"), ("short", "h"),
                         ("uint", "I"), ("int", "i")):
    extra = "comment list\nproperty list %s int vertex__indices\n" % count_type
    write("ply", "vertex_list_%s.ply" % count_type,
          ply_header("binary_little_endian", xyz + normals, extra=extra).encode() +
          b"".join(struct.pack("<6f" + code + "2i", *p, 0, 0, 1, 2, 0, 1) for p in square))
faces_first = ("ply\nformat binary_little_endian 1.0\nelement face 2\n"
               "property list uchar uint vertex_indices\nproperty float quality\n"
               "element vertex %d\nproperty float x\nproperty float y\nproperty float z\n"
               "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n" %
               len(square))
write("ply", "faces_first.ply", faces_first.encode() +
      struct.pack("<B3If", 3, 0, 1, 2, 0.5) + struct.pack("<Bf", 0, 1.0) +
      b"".join(struct.pack("<3f", *p) for p in square) + struct.pack("<2i", 0, 1))
write("ply", "faces_first_ascii.ply",
      faces_first.replace("binary_little_endian", "ascii") + "3 0 1 2 0.5\n0 1\n\n" +
      "".join("%g %g %g\n" % p for p in square) + "0 1\n")
write("ply", "crlf_ascii.ply", (ply_header("ascii", xyz) +
                                "".join("%g %g %g\n" % p for p in square)).replace("\n", "\r\n"))

write("xyz", "plain.xyz", "".join("%g %g %g\n" % p for p in square))
write("xyz", "normals.xyz", "# comment\n" + "".join("%g %g %g 0 0 1\n" % p for p in square))
write("xyz", "count.xyz", "%d\n" % len(square) + "".join("%g\t%g\t%g\n" % p for p in square))

write("xyz", "blank_crlf.xyz", "\r\n# c\r\n" + "".join("%g %g %g 0 0 1\r\n\r\n" % p for p in square))
write("xyz", "exponents.xyz", "".join("%e\t%+.3e  %.17g\n" % p for p in square))

write("off", "plain.off", "OFF\n%d 1 0\n" % len(square) + "".join("%g %g %g\n" % p for p in square) +
      "3 0 1 2\n")
write("off", "normals.off", "NOFF %d 0 0\n" % len(square) +
      "".join("%g %g %g 0 0 1\n" % p for p in square))
write("off", "colour.off", "COFF\n# c\n%d 0 0\n" % len(square) +
      "".join("%g %g %g 1 0 0 1\n" % p for p in square))

write("off", "faces_comments.off", "# head\nOFF # counts follow\n\n%d 2 0\n" % len(square) +
      "".join("%g %g %g # v\n" % p for p in square) + "3 0 1 2\n3 1 2 3 255 0 0\n")
write("off", "cnoff.off", "CNOFF\n%d 0 0\n" % len(square) +
      "".join("%g %g %g 0 0 1 0.5 0.5 0.5 1\n" % p for p in square))
write("off", "stoff.off", "STOFF %d 0 0\n" % len(square) +
      "".join("%g %g %g 0.1 0.2\n" % p for p in square))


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
# Long thin shapes (issue 15: a loop 1e22 long once asked the occupancy grid for 1e22 cells):
# a dense patch beside a strip of points 1e22 apart on one axis, 1e-3 on the other.
patch = [(0.5 * i, 0.5 * j, 0.0) for i in range(6) for j in range(6)]
strip = [(x, y, 0.0) for y in (0.0, 1e-3) for x in (1e22, 2e22, 3e22)]
write("detect", "long_thin_strip", cloud([0, 3, 72, 77], patch + strip))
write("detect", "identical", cloud([0, 11, 72, 77], [(1.0, 2.0, 3.0)] * 20))
