#!/usr/bin/env python3
"""Writes the inputs of run_cli_tests.sh into a directory: one small cloud (a plane with one
hole, every coordinate a float32 value so that all formats hold the same doubles) in every
supported encoding, and broken files for the error cases."""
import math
import os
import random
import struct
import sys

out = sys.argv[1]
rng = random.Random(3)


def f32(x):
    return struct.unpack("<f", struct.pack("<f", x))[0]


# A 40 x 40 jittered grid of step 1 with a hole of radius 8 in the middle: betti_0 = 1, betti_1 = 1.
points = []
for i in range(40):
    for j in range(40):
        x = i + 0.2 * rng.uniform(-1, 1)
        y = j + 0.2 * rng.uniform(-1, 1)
        if math.hypot(x - 19.5, y - 19.5) < 8:
            continue
        points.append((f32(x), f32(y), f32(0.02 * rng.uniform(-1, 1))))
n = len(points)


def path(name):
    return os.path.join(out, name)


def write(name, data):
    with open(path(name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode("ascii"))


def ply_header(fmt, count, properties, extra_elements=""):
    text = "ply\nformat %s 1.0\ncomment holes3d cli test\nelement vertex %d\n" % (fmt, count)
    text += "".join("property %s %s\n" % p for p in properties)
    return text + extra_elements + "end_header\n"


xyz_float = [("float", "x"), ("float", "y"), ("float", "z")]
xyz_double = [("double", "x"), ("double", "y"), ("double", "z")]


def ascii_ply(pts, count=None, props=xyz_float, line=lambda p: "%r %r %r" % p):
    body = "".join(line(p) + "\n" for p in pts)
    return ply_header("ascii", len(pts) if count is None else count, props) + body


def binary_ply(pts, endian="<", kind="f", count=None):
    fmt = "binary_little_endian" if endian == "<" else "binary_big_endian"
    props = xyz_float if kind == "f" else xyz_double
    head = ply_header(fmt, len(pts) if count is None else count, props).encode("ascii")
    return head + b"".join(struct.pack(endian + "3" + kind, *p) for p in pts)


# ---------------------------------------------------------------- good inputs, same points
write("good_ascii.ply", ascii_ply(points))
write("good_le.ply", binary_ply(points, "<", "f"))
write("good_be_double.ply", binary_ply(points, ">", "d"))
# Extra vertex properties (normals, colour) and a face element after the vertices.
props = xyz_float + [("float", "nx"), ("float", "ny"), ("float", "nz"), ("uchar", "red")]
faces = "element face 2\nproperty list uchar int vertex_indices\n"
head = ply_header("binary_little_endian", n, props, faces).encode("ascii")
body = b"".join(struct.pack("<6fB", *p, 0.0, 0.0, 1.0, 200) for p in points)
body += struct.pack("<B3i", 3, 0, 1, 2) + struct.pack("<B3i", 3, 1, 2, 3)
write("good_faces.PLY", head + body)
write("good_normals.xyz", "# x y z nx ny nz\n" +
      "".join("%r %r %r 0 0 1\n" % p for p in points))
write("good_count.xyz", "%d\n" % n + "".join("%r\t%r\t%r\n" % p for p in points))
write("good.off", "OFF\n# comment\n%d 1 0\n" % n + "".join("%r %r %r\n" % p for p in points) +
      "3 0 1 2\n")
write("good_noff.off", "NOFF %d 0 0\n" % n + "".join("%r %r %r 0 0 1\n" % p for p in points))
# Every tenth point twice: duplicates are valid input.
write("duplicates.xyz", "".join("%r %r %r\n" % p * (2 if i % 10 == 0 else 1)
                                for i, p in enumerate(points)))

# ---------------------------------------------------------------- bad inputs
write("empty.ply", "")
write("cloud.txt", "0 0 0\n1 0 0\n0 1 0\n")
write("noextension", "0 0 0\n1 0 0\n0 1 0\n")
write("bad_type.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
      "property floot y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n")
write("no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\n")
write("no_z.ply", ascii_ply(points[:3], props=xyz_float[:2], line=lambda p: "%r %r" % p[:2]))
write("list_x.ply", ascii_ply(points[:3], props=[("list uchar float", "x"), ("float", "y"),
                                                  ("float", "z")],
                              line=lambda p: "1 %r %r %r" % p))
write("bad_format.ply", "ply\nformat binary_middle_endian 1.0\nelement vertex 3\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n")
write("property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n")
full = binary_ply(points, "<", "f")
write("truncated.ply", full[:len(full) - 7])
write("more_declared_binary.ply", binary_ply(points, "<", "f", count=n + 100))
write("more_declared_ascii.ply", ascii_ply(points, count=n + 100))
write("fewer_declared_ascii.ply", ascii_ply(points, count=n - 5))
write("trailing_bytes.ply", full + b"\0\0\0\0")
write("two_per_line.ply", ply_header("ascii", 4, xyz_float) + "0 0 0 1 0 0\n0 1 0 1 1 0\n")
write("float_overflow.ply", ply_header("ascii", 3, xyz_float) + "0 0 0\n1e39 0 0\n0 1 0\n")
write("short_line.ply", ply_header("ascii", 3, xyz_float) + "0 0 0\n1.5 0.5\n0 1 0\n")
garbage = bytes(rng.randrange(256) for _ in range(4096))
write("garbage.ply", b"\x7fELF" + garbage)
write("garbage.xyz", b"\x7fELF" + garbage)
nan_ascii = ascii_ply(points[:3] + [(1.0, float("nan"), 2.0)] + points[3:10])
write("nan_ascii.ply", nan_ascii)
write("nan_binary.ply", binary_ply(points[:5] + [(1.0, float("nan"), 2.0)] + points[5:20]))
write("inf_binary.ply", binary_ply(points[:7] + [(float("inf"), 0.0, 2.0)] + points[7:20]))
write("nan.xyz", "0 0 0\n1 nan 0\n0 1 0\n1 1 0\n")
write("inf.xyz", "0 0 0\n1 0 0\n0 1 -inf\n1 1 0\n")
write("word.xyz", "0 0 0\n1 0 0\n0 abc 0\n")
write("four_values.xyz", "0 0 0\n1 0 0\n0 1 0 7\n")
write("count_mismatch.xyz", "5\n0 0 0\n1 0 0\n0 1 0\n")
write("two_points.xyz", "0 0 0\n1 0 0\n")
write("two_points.ply", binary_ply(points[:2]))
# One point far away inflates the average spacing, hence the default radius, to the whole cloud.
write("outlier.ply", binary_ply(points + [(1e6, 0.0, 0.0)]))
write("comments_only.xyz", "# nothing here\n\n")
write("bad_header.off", "PLY\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
write("short.off", "OFF\n5 0 0\n0.25 0.25 0.25\n1.25 0 0\n0 1.25 0\n")
# Counts the bytes cannot hold are refused before anything is allocated (issue 15).
write("huge.off", "OFF\n4000000000 0 0\n0 0 0\n1 0 0\n0 1 0\n")
# The fuzz finding: a vertex element with a list of short count, one count negative.
write("negative_list.ply",
      ply_header("binary_little_endian", 8, xyz_float + [("float", a) for a in ("nx", "ny", "nz")] +
                 [("uchar", "r.0"), ("list short int", "vertex__indices")]).encode("ascii") +
      b"".join(struct.pack("<6fBh2i", v, 0, 1, 0, 0, 1, 7, -3 if v == 5 else 2, 0, 1)
               for v in range(8)))
# Three vertices, each with a list of 2e9 ints, in 200 bytes.
write("huge_list.ply", ply_header("binary_little_endian", 3, xyz_float + [("list int int", "l")])
      .encode("ascii") + b"".join(struct.pack("<3fi", v, 0, 0, 2000000000) for v in range(3)))
write("nan.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 nan 0\n")
write("not_a_dir", "plain file\n")

# ---------------------------------------------------------------- degenerate geometry
# The cloud moved by 1e9 (doubles: float32 would round it to a 64-unit grid).
write("offset_1e9.ply", binary_ply([(x + 1e9, y + 1e9, z) for x, y, z in points], "<", "d"))
write("identical.xyz", "1.5 -2 3\n" * 100)
# Finite coordinates whose squared differences overflow or vanish.
write("huge_span.xyz", "".join("%r %r 0\n" % (i * 6e306 - 9e307, j * 6e306 - 9e307)
                               for i in range(10) for j in range(10)))
write("tiny_span.xyz", "".join("%r %r 0\n" % (i * 1e-300, j * 1e-300)
                               for i in range(10) for j in range(10)))
write("collinear.xyz", "".join("%d 0 0\n" % i for i in range(100)))
# An exact grid: every spacing ties, every neighbourhood is symmetric.
write("flat_grid.xyz", "".join("%d %d 0\n" % (i, j) for i in range(30) for j in range(30)))
# Two copies of the cloud 10000 units apart.
write("two_clusters.ply", binary_ply(points + [(x + 1e4, y, z) for x, y, z in points], "<", "d"))
# A 100 x 100 jittered grid with three holes (about 8600 points), for the thread-count
# comparison: every parallel loop gets several chunks.
medium = [(i + 0.2 * rng.uniform(-1, 1), j + 0.2 * rng.uniform(-1, 1), 0.02 * rng.uniform(-1, 1))
          for i in range(100) for j in range(100)]
medium = [p for p in medium if all(math.hypot(p[0] - cx, p[1] - cy) >= r
                                   for cx, cy, r in ((25, 25, 8), (70, 30, 10), (45, 72, 14)))]
write("medium.ply", binary_ply(medium, "<", "d"))
# A 40-point circle: small enough for a radius spanning it (the complete graph).
write("small_circle.xyz", "".join("%r %r 0\n" % (10 * math.cos(t * math.pi / 20),
                                                  10 * math.sin(t * math.pi / 20))
                                  for t in range(40)))
os.mkdir(path("dir.ply"))
print(n)
