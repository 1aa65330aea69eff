#!/usr/bin/env python3
"""End-to-end tests of `holes3d evaluate`: bad input exits 2 with a message naming the file and
the problem; a hand-made scene scores as expected; --reference derives the truth from a mesh.

    evaluate_cli.py HOLES3D_BINARY

Only the standard library: the inputs are written here.
"""
import json
import math
import os
import subprocess
import sys
import tempfile

FAILURES = []


def check(name, condition, detail=""):
    print(("PASS " if condition else "FAIL ") + name + ("" if condition else f": {detail}"))
    if not condition:
        FAILURES.append(name)


def run(binary, *args):
    done = subprocess.run([binary, "evaluate", *args], capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def expect_error(binary, name, words, *args):
    code, out, err = run(binary, *args)
    ok = code == 2 and err.startswith("holes3d: error: ") and all(w in err for w in words)
    check(name, ok, f"exit {code}, stderr {err[:300]!r}")


def expect_json(binary, name, *args):
    code, out, err = run(binary, *args)
    lines = out.strip().splitlines()
    if code != 0 or not lines:
        check(name, False, f"exit {code}, stderr {err[:300]!r}")
        return None
    return json.loads(lines[-1])


def write(path, text):
    with open(path, "w") as f:
        f.write(text)
    return path


def grid_with_hole(width, height, hole):
    """Vertices of a unit grid and its triangles, without the faces of the cells in `hole`
    (x0, y0, x1, y1 in cell coordinates, inclusive)."""
    vertices = [(x, y, 0.0) for y in range(height) for x in range(width)]
    faces = []
    for y in range(height - 1):
        for x in range(width - 1):
            if hole[0] <= x <= hole[2] and hole[1] <= y <= hole[3]:
                continue
            a, b, c, d = y * width + x, y * width + x + 1, (y + 1) * width + x + 1, (y + 1) * width + x
            faces += [(a, b, c), (a, c, d)]
    return vertices, faces


def open_cylinder(segments, rings, radius, height):
    vertices = [(radius * math.cos(2 * math.pi * s / segments), radius * math.sin(2 * math.pi * s / segments),
                 height * r / (rings - 1)) for r in range(rings) for s in range(segments)]
    faces = []
    for r in range(rings - 1):
        for s in range(segments):
            a, b = r * segments + s, r * segments + (s + 1) % segments
            c, d = b + segments, a + segments
            faces += [(a, b, c), (a, c, d)]
    return vertices, faces


def write_off(path, vertices, faces):
    lines = ["OFF", f"{len(vertices)} {len(faces)} 0"]
    lines += [f"{x} {y} {z}" for x, y, z in vertices]
    lines += [f"{len(f)} " + " ".join(str(i) for i in f) for f in faces]
    return write(path, "\n".join(lines) + "\n")


def ring(width, box):
    """Grid ids on the perimeter of box (x0, y0, x1, y1), counter-clockwise."""
    x0, y0, x1, y1 = box
    path = [(x, y0) for x in range(x0, x1)] + [(x1, y) for y in range(y0, y1)]
    path += [(x, y1) for x in range(x1, x0, -1)] + [(x0, y) for y in range(y1, y0, -1)]
    return [y * width + x for x, y in path]


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        # A 20 x 20 grid without the points of (8..11, 8..11): the rim is the ring (7..12).
        width = 20
        hole_box = (8, 8, 11, 11)
        points = [(x, y) for y in range(width) for x in range(width)
                  if not (hole_box[0] <= x <= hole_box[2] and hole_box[1] <= y <= hole_box[3])]
        index = {p: i for i, p in enumerate(points)}
        rim = [index[(i % width, i // width)] for i in ring(width, (7, 7, 12, 12))]
        outer = [index[(i % width, i // width)] for i in ring(width, (0, 0, width - 1, width - 1))]
        cloud = write(os.path.join(tmp, "grid.xyz"), "".join(f"{x} {y} 0\n" for x, y in points))
        truth = {"format": "holebench-gt/1", "name": "grid", "cloud": "grid.xyz",
                 "n_points": len(points),
                 "holes": [{"id": 0, "type": "outer", "rim": outer},
                           {"id": 1, "type": "surface", "accept_types": ["surface"], "rim": rim,
                            "rim_role": "boundary", "match": {"by_rim": True, "by_winding": False}}]}
        gt = write(os.path.join(tmp, "grid.gt.json"), json.dumps(truth))
        perfect = os.path.join(tmp, "perfect")
        os.mkdir(perfect)
        write(os.path.join(perfect, "boundary.txt"), "".join(f"{i}\n" for i in sorted(rim + outer)))
        write(os.path.join(perfect, "loops.txt"),
              "outer " + " ".join(map(str, outer)) + "\nsurface " + " ".join(map(str, rim)) + "\n")

        result = expect_json(binary, "perfect detection", "--gt", gt, "--detected", perfect)
        if result:
            check("perfect detection: F1 1, holes 1/1, class accuracy 1, closed",
                  result["boundary"]["f1"] == 1 and result["holes"]["n_matched"] == 1
                  and result["classification"]["accuracy"] == 1
                  and result["closure"]["closed_frac"] == 1 and result["ok"] is True,
                  json.dumps(result)[:400])
        # Loops only: the union of the loops is scored.
        loops_only = os.path.join(tmp, "loops_only")
        os.mkdir(loops_only)
        write(os.path.join(loops_only, "loops.txt"), "SURFACE " + " ".join(map(str, rim + rim[:1])) + "\n")
        result = expect_json(binary, "loops only", "--gt", gt, "--detected", loops_only, "-q")
        if result:
            check("loops only: boundary from the loops, precision 1, hole matched",
                  result.get("boundary_source") == "union of loops"
                  and result["boundary"]["precision"] == 1 and result["holes"]["recall"] == 1,
                  json.dumps(result)[:400])

        # Bad input: exit 2, the file and the problem named.
        expect_error(binary, "missing ground truth", ["nope.gt.json", "no such file"],
                     "--gt", os.path.join(tmp, "nope.gt.json"), "--detected", perfect)
        bad = write(os.path.join(tmp, "bad.gt.json"), "{\"format\": \"holebench-gt/1\", ")
        expect_error(binary, "malformed JSON", ["bad.gt.json", "not valid JSON"],
                     "--gt", bad, "--detected", perfect)
        tag = write(os.path.join(tmp, "tag.gt.json"), json.dumps(dict(truth, format="other/2")))
        expect_error(binary, "wrong format tag", ["tag.gt.json", "format", "holebench-gt/1"],
                     "--gt", tag, "--detected", perfect)
        far = dict(truth, holes=[dict(truth["holes"][1], rim=rim + [len(points)])])
        far_gt = write(os.path.join(tmp, "far.gt.json"), json.dumps(far))
        expect_error(binary, "rim index out of range", ["far.gt.json", "hole 1", "out of range"],
                     "--gt", far_gt, "--detected", perfect)
        typo = write(os.path.join(tmp, "typo.gt.json"),
                     json.dumps(dict(truth, holes=[dict(truth["holes"][1], type="hole")])))
        expect_error(binary, "unknown hole type", ["typo.gt.json", "'hole'"],
                     "--gt", typo, "--detected", perfect)
        twice = write(os.path.join(tmp, "twice.gt.json"),
                      json.dumps(dict(truth, holes=[truth["holes"][1], truth["holes"][1]])))
        expect_error(binary, "duplicate hole id", ["twice.gt.json", "twice"],
                     "--gt", twice, "--detected", perfect)
        fewer = write(os.path.join(tmp, "fewer.gt.json"), json.dumps(dict(truth, n_points=len(points) + 1)))
        expect_error(binary, "point count differs from the cloud", ["grid.xyz", "ground truth"],
                     "--gt", fewer, "--detected", perfect)
        expect_error(binary, "missing detection directory", ["none: not a directory"],
                     "--gt", gt, "--detected", os.path.join(tmp, "none"))
        empty_dir = os.path.join(tmp, "empty_dir")
        os.mkdir(empty_dir)
        expect_error(binary, "detection directory without files", ["boundary.txt", "loops.txt"],
                     "--gt", gt, "--detected", empty_dir)
        for case, boundary, loops, words in [
            ("boundary index out of range", f"0\n{len(points)}\n", None,
             ["boundary.txt", "line 2", "out of range"]),
            ("boundary token not an index", "0\n1.5\n", None, ["boundary.txt", "line 2", "'1.5'"]),
            ("loop type unknown", None, "surface 1 2 3\nhole 1 2 3\n", ["loops.txt", "line 2", "'hole'"]),
            ("loop without indices", None, "surface\n", ["loops.txt", "line 1", "no point indices"]),
            ("negative loop index", None, "outer 1 -2 3\n", ["loops.txt", "line 1", "-2"]),
        ]:
            directory = os.path.join(tmp, case.replace(" ", "_"))
            os.mkdir(directory)
            if boundary is not None:
                write(os.path.join(directory, "boundary.txt"), boundary)
            if loops is not None:
                write(os.path.join(directory, "loops.txt"), loops)
            expect_error(binary, case, words, "--gt", gt, "--detected", directory)
        expect_error(binary, "--gt without --detected", ["--detected"], "--gt", gt)
        expect_error(binary, "neither --gt nor --reference", ["--gt", "--reference"])
        expect_error(binary, "detect option with --gt", ["--samples", "--reference"],
                     "--gt", gt, "--detected", perfect, "--samples", "10")
        expect_error(binary, "bad --match-frac", ["--match-frac"],
                     "--gt", gt, "--detected", perfect, "--match-frac", "1.5")

        # --reference: a 40 x 40 grid mesh without the cells (14..24, 14..24): 1 outer + 1
        # surface; the 100 vertices inside the hole belong to no face and are dropped.
        vertices, faces = grid_with_hole(40, 40, (14, 14, 24, 24))
        plate = write_off(os.path.join(tmp, "plate.off"), vertices, faces)
        result = expect_json(binary, "reference mesh, vertices", "--reference", plate, "-q")
        if result:
            types = sorted(h["type"] for h in result["per_hole"])
            check("reference mesh, vertices: outer + surface truth, both found and typed",
                  types == ["outer", "surface"] and result["n_points"] == 1600 - 100
                  and result["holes"]["n_gt"] == 1 and result["holes"]["recall"] == 1
                  and result["holes"]["outer_matched"] == 1
                  and result["classification"]["accuracy"] == 1,
                  json.dumps(result)[:600])
        result = expect_json(binary, "reference mesh, samples", "--reference", plate, "--samples",
                             "4000", "-q")
        if result:
            check("reference mesh, samples: 4000 points, rims from the border band, hole found",
                  result["n_points"] == 4000 and result["boundary"]["n_gt"] > 0
                  and result["holes"]["n_gt"] == 1 and result["holes"]["recall"] == 1,
                  json.dumps(result)[:600])
            again = expect_json(binary, "reference mesh, samples again", "--reference", plate,
                                "--samples", "4000", "-q")
            check("reference mesh, samples: same result on a second run",
                  again is not None and again["boundary"] == result["boundary"])
        # An open tube: both ends are physical holes (the wall is orthogonal to the opening).
        vertices, faces = open_cylinder(40, 16, 1.0, 2.0)
        tube = write_off(os.path.join(tmp, "tube.off"), vertices, faces)
        result = expect_json(binary, "reference tube", "--reference", tube, "-q")
        if result:
            check("reference tube: two physical ends",
                  [h["type"] for h in result["per_hole"]] == ["physical", "physical"],
                  json.dumps(result["per_hole"]))
        quads = write(os.path.join(tmp, "quads.off"),
                      "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n")
        expect_error(binary, "reference not a triangle mesh", ["quads.off", "triangle"],
                     "--reference", quads)
        no_faces = write(os.path.join(tmp, "points.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n")
        expect_error(binary, "reference without faces", ["points.off", "no faces"],
                     "--reference", no_faces)
        expect_error(binary, "reference missing", ["missing.ply", "no such file"],
                     "--reference", os.path.join(tmp, "missing.ply"))
        garbage = write(os.path.join(tmp, "garbage.obj"), "this is not a mesh\n")
        expect_error(binary, "reference unreadable", ["garbage.obj"], "--reference", garbage)
        expect_error(binary, "--reference with --cloud", ["--cloud"],
                     "--reference", plate, "--cloud", cloud)

    print(f"{len(FAILURES)} failures")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())
