#!/usr/bin/env python3
"""`holes3d evaluate --gt` must give the numbers of the holebench scorer (score.py).

    evaluate_agreement.py HOLES3D_BINARY DATA_DIR SCORE_PY [--scenes NAME,NAME,...]

For every scene (NAME.gt.json under DATA_DIR, or the named ones): runs `holes3d detect` with
default options, then scores its output with both `holes3d evaluate` and score.py, and compares
every number of score.py's summary line (to 3 decimals), every flag, type name and count.
The same for adversarial detector outputs made here from the ground truth: nothing detected,
every point detected, each hole's rim shifted by 4 tolerances, two rims merged into one loop,
every rim twice with the wrong type, and the loops without a boundary file; on the scenes of
ADVERSARIAL_SCENES (one of each kind, to keep the runtime small) or on all named ones.
Prints the largest difference per metric; exits 1 on any disagreement.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from scipy.spatial import cKDTree

TOLERANCE = 5e-4
# A plane with holes, a sphere with caps, a drilled plate (physical), a mug (axis-only handle),
# a real scan (outer borders, optional tiny holes).
ADVERSARIAL_SCENES = {"d01_plane_holes", "d05_sphere_caps", "d07_plate_drilled_scan", "d10_mug",
                      "r02_bun000_scan"}


def last_json_line(text, what):
    lines = [line for line in text.splitlines() if line.strip()]
    if not lines:
        raise RuntimeError(f"{what}: no output")
    return json.loads(lines[-1])


def run(command, what):
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{what}: exit code {done.returncode}\n{done.stderr[-2000:]}")
    return last_json_line(done.stdout, what)


def compare(expected, actual, path, differences, failures):
    """Everything in score.py's summary must be in evaluate's, equal (numbers within TOLERANCE)."""
    if isinstance(expected, dict):
        if not isinstance(actual, dict):
            failures.append(f"{path}: expected an object, got {actual!r}")
            return
        for key, value in expected.items():
            if key == "warnings":
                continue  # wording differs; the count of warnings is not a metric
            if key not in actual:
                failures.append(f"{path}.{key}: missing")
                continue
            compare(value, actual[key], f"{path}.{key}", differences, failures)
        return
    if isinstance(expected, list):
        if not isinstance(actual, list) or len(actual) != len(expected):
            failures.append(f"{path}: expected {len(expected)} entries, got {actual!r:.200}")
            return
        for i, (e, a) in enumerate(zip(expected, actual)):
            compare(e, a, f"{path}[{i}]", differences, failures)
        return
    if isinstance(expected, bool) or expected is None or isinstance(expected, str):
        if expected != actual:
            failures.append(f"{path}: score.py {expected!r}, evaluate {actual!r}")
        return
    if not isinstance(actual, (int, float)) or isinstance(actual, bool):
        failures.append(f"{path}: score.py {expected!r}, evaluate {actual!r}")
        return
    difference = abs(float(expected) - float(actual))
    parts = [part.split("[")[0] for part in path.split(".")[1:]]
    metric = ".".join("*" if part.isdigit() else part for part in parts)
    differences[metric] = max(differences.get(metric, 0.0), difference)
    if difference > TOLERANCE:
        failures.append(f"{path}: score.py {expected}, evaluate {actual}")


def write_detection(directory, boundary, loops):
    """loops: list of (type, ids); boundary None: no boundary file."""
    os.makedirs(directory, exist_ok=True)
    if boundary is not None:
        with open(os.path.join(directory, "boundary.txt"), "w") as f:
            f.writelines(f"{i}\n" for i in boundary)
    with open(os.path.join(directory, "loops.txt"), "w") as f:
        for kind, ids in loops:
            f.write(kind + "".join(f" {i}" for i in ids) + "\n")


def adversarial_cases(gt, points, detected_dir):
    """(name, boundary ids or None, loops) made from the ground truth and the detector's loops."""
    n = len(points)
    tree = cKDTree(points)
    spacing = float(np.median(tree.query(points, k=2)[0][:, 1]))
    rims = [(h["type"], list(h["rim"])) for h in gt["holes"] if len(h["rim"]) >= 3]
    cases = [("empty", [], []), ("all_points", list(range(n)), [("unknown", list(range(n)))])]
    shifted = []
    for kind, rim in rims:
        moved = points[rim] + np.array([4 * 2 * spacing, 0.0, 0.0])
        shifted.append((kind, [int(i) for i in tree.query(moved, k=1)[1]]))
    cases.append(("shifted", sorted({i for _, ids in shifted for i in ids}), shifted))
    if len(rims) >= 2:
        # Equal parts of two rims: neither reaches the match fraction, so the loop merges them.
        size = min(len(rims[-1][1]), len(rims[-2][1]))
        merged = [("surface", rims[-1][1][:size] + rims[-2][1][:size])]
        cases.append(("merged", sorted(set(merged[0][1])), merged))
    wrong = {"surface": "physical", "physical": "outer", "outer": "surface"}
    twice = [(wrong.get(kind, "unknown"), rim) for kind, rim in rims] * 2
    cases.append(("twice_wrong_type", sorted({i for _, r in rims for i in r}), twice))
    with open(os.path.join(detected_dir, "loops.txt")) as f:
        detected = [(line.split()[0], line.split()[1:]) for line in f if line.strip()]
    cases.append(("loops_only", None, detected))
    return cases


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("binary")
    parser.add_argument("data")
    parser.add_argument("score")
    parser.add_argument("--scenes", help="comma-separated scene names (default: all)")
    args = parser.parse_args()
    sys.path.insert(0, os.path.dirname(os.path.abspath(args.score)))
    import hbio  # the scorer's own reader, so that the cloud is the one it scores

    gts = sorted(glob.glob(os.path.join(args.data, "**", "*.gt.json"), recursive=True))
    if args.scenes:
        wanted = set(args.scenes.split(","))
        gts = [g for g in gts if os.path.basename(g)[: -len(".gt.json")] in wanted]
        if len(gts) != len(wanted):
            print(f"FAIL: not all of {sorted(wanted)} found under {args.data}")
            return 1
    if not gts:
        print(f"FAIL: no *.gt.json under {args.data}")
        return 1

    differences, failures, compared = {}, [], 0
    with tempfile.TemporaryDirectory() as tmp:
        for gt_path in gts:
            name = os.path.basename(gt_path)[: -len(".gt.json")]
            with open(gt_path) as f:
                gt = json.load(f)
            cloud = os.path.join(os.path.dirname(gt_path), gt["cloud"])
            detected = os.path.join(tmp, name + ".detect")
            run([args.binary, "detect", cloud, "-q", "--out", detected], f"{name}: detect")
            cases = [("detect", None, None)]
            if args.scenes or name in ADVERSARIAL_SCENES:
                cases += adversarial_cases(gt, hbio.read_points(cloud), detected)
            for case, boundary, loops in cases:
                directory = detected if loops is None else os.path.join(tmp, f"{name}.{case}")
                if loops is not None:
                    write_detection(directory, boundary, loops)
                what = f"{name} [{case}]"
                try:
                    mine = run([args.binary, "evaluate", "--gt", gt_path, "--detected", directory,
                                "-q"], f"{what}: evaluate")
                    score = [sys.executable, args.score, "--gt", gt_path, "--json-only",
                             "--loops", os.path.join(directory, "loops.txt")]
                    if os.path.exists(os.path.join(directory, "boundary.txt")):
                        score += ["--boundary", os.path.join(directory, "boundary.txt")]
                    theirs = run(score, f"{what}: score.py")
                except RuntimeError as error:
                    failures.append(str(error))
                    continue
                before = len(failures)
                compare(theirs, mine, what, differences, failures)
                compared += 1
                print(("PASS " if len(failures) == before else "FAIL ") + what)

    print("largest difference per metric over all cases:")
    for metric in sorted(differences):
        print(f"  {metric:40s} {differences[metric]:.2e}")
    for failure in failures:
        print("FAIL", failure)
    print(f"{compared} cases compared, {len(failures)} disagreements")
    return 1 if failures or compared == 0 else 0


if __name__ == "__main__":
    sys.exit(main())
