"""The module gives what `holes3d detect`, `betti` and `evaluate` give on the bundled data: the
same core on the same coordinates and normals."""
import json
import os

import numpy as np
import pytest

import holes3d
from conftest import (CLOUDS, data_path, loops_lines, read_lines, run_cli)


def cli_detect(cli, cloud, out, *options):
    summary = run_cli(cli, "detect", cloud, "--out", str(out), "--quiet", *options)
    with open(os.path.join(out, "report.json")) as f:
        report = json.load(f)
    return (summary, report, read_lines(os.path.join(out, "loops.txt")),
            read_lines(os.path.join(out, "boundary.txt")))


@pytest.mark.parametrize("name", CLOUDS)
def test_detect_gives_the_command_lines_files(cli, tmp_path, name):
    cloud = data_path(name)
    summary, report, loops, boundary = cli_detect(cli, cloud, tmp_path)
    points, normals = holes3d.read_point_cloud(cloud)
    detection = holes3d.detect(points, normals)

    assert loops_lines(detection) == loops
    assert [str(p) for p in detection.boundary_points] == boundary
    assert detection.user_normals == (normals is not None) == (report["normals"] == "file")
    assert (detection.betti_0, detection.betti_1) == (summary["betti_0"], summary["betti_1"])
    assert (detection.beta0, detection.beta1) == (detection.betti_0, detection.betti_1)
    assert detection.options == report["options"]
    assert detection.parameters == detection.options
    assert detection.warnings == report["diagnostics"]["warnings"]
    assert len(detection.holes) == summary["holes"]
    assert [loop.type for loop in detection.holes] == [
        loop.type for loop in detection.loops if loop.type != "outer"]
    assert len(detection.probabilities) == len(points)
    # Every loop field against report.json (doubles round-trip exactly through its JSON).
    assert len(report["loops"]) == len(detection.loops)
    for loop, written in zip(detection.loops, report["loops"]):
        assert (loop.type, loop.chosen, loop.rimless) == (
            written["type"], written["chosen"], written["rimless"])
        assert loop.classification.type == written["classification"]["type"]
        assert list(loop.classification.dots) == written["classification"]["dots"]
        assert list(loop.classification.hole_normal) == written["classification"]["hole_normal"]
        chain = written["classification"]["orthogonal_chain"]
        assert (loop.classification.orthogonal.first, loop.classification.orthogonal.length,
                loop.classification.orthogonal_fraction) == (
                    chain["first"], chain["length"], chain["fraction"])
        for kind in ("minimal", "search", "constricted"):
            boundary_ = getattr(loop, kind)
            assert (boundary_ is None) == (kind not in written)
            if boundary_ is None:
                continue
            assert list(boundary_.vertices) == written[kind]["vertices"]
            for field, value in written[kind]["metrics"].items():
                got = getattr(boundary_.metrics, field)
                assert (list(got) if isinstance(value, list) else got) == value, (kind, field)
        assert loop.boundary.vertices is not None
        assert np.array_equal(loop.vertices, getattr(loop, loop.chosen).vertices)
        assert np.array_equal(loop.centre, loop.metrics.centre)


@pytest.mark.parametrize("options, keywords", [
    (["--method", "feature"], dict(method="feature")),
    (["--method", "topological", "--boundary", "minimal"],
     dict(method="topological", boundary="minimal")),
    (["--radius", "0.03", "--k", "16", "--threshold", "0.25"],
     dict(radius=0.03, k=16, threshold=0.25)),
    (["--surface-rule", "parallel_chain", "--hole-plane", "boundary", "--rim-normals", "plane"],
     dict(surface_rule="parallel_chain", hole_plane="boundary", rim_normals="plane")),
    (["--patch-rule", "facing", "--chain-rule", "longest_path", "--notch-fraction", "0"],
     dict(patch_rule="facing", chain_rule="longest_path", notch_fraction=0.0)),
    (["--rim-band", "0"], dict(rim_band_factor=0.0)),
    (["--rim-band", "3"], dict(rim_band_factor=3.0)),
    (["--structured-irregularity", "0.4", "--link-threshold", "0.2"],
     dict(structured_sampling_irregularity=0.4, structured_link_threshold=0.2)),
])
def test_options_mean_what_the_command_lines_mean(cli, tmp_path, plane, options, keywords):
    summary, report, loops, boundary = cli_detect(cli, data_path("plane_holes.ply"), tmp_path,
                                                  *options)
    detection = holes3d.detect(plane, **keywords)
    assert loops_lines(detection) == loops
    assert [str(p) for p in detection.boundary_points] == boundary
    assert detection.options == report["options"]
    assert (detection.betti_0, detection.betti_1) == (summary["betti_0"], summary["betti_1"])


def test_feature_method_has_no_betti_numbers(plane):
    detection = holes3d.detect(plane, method="feature")
    assert detection.betti_0 is None and detection.betti_1 is None


@pytest.mark.parametrize("name", ["plane_holes.ply", "torus_full.ply"])
def test_betti_gives_the_command_lines_numbers(cli, name):
    summary = run_cli(cli, "betti", data_path(name), "--quiet")
    points, _ = holes3d.read_point_cloud(data_path(name))
    betti = holes3d.betti(points)
    assert (betti.betti_0, betti.betti_1) == (summary["betti_0"], summary["betti_1"])
    assert (betti.beta0, betti.beta1) == (betti.betti_0, betti.betti_1)
    assert (betti.epsilon, betti.k, betti.average_spacing) == (
        summary["radius"], summary["k"], summary["spacing"])
    assert (betti.graph_edges, betti.edges, betti.triangles) == (
        summary["graph_edges"], summary["edges"], summary["triangles"])
    assert betti.essential_edges.tolist() == summary["essential_edges"]
    assert betti.essential_edges.shape == (betti.betti_1, 2)
    assert list(betti.seconds) == ["order", "neighborhood", "rips", "persistence", "total"]


def test_open_outer_borders_as_the_command_line_writes_and_scores_them(cli, tmp_path):
    # A plate whose silhouette grazes the view: its border breaks and closes no loop there.
    cloud = tmp_path / "grazing.ply"
    run_cli(cli, "generate", "plate_drilled_scan", "--seed", "11", "--view-angle", "25",
            "--out", str(cloud), "--quiet")
    summary, report, loops, _ = cli_detect(cli, str(cloud), tmp_path / "detected")
    points, _ = holes3d.read_point_cloud(str(cloud))
    detection = holes3d.detect(points)

    assert len(detection.open_outer_borders) == summary["open_outer_borders"] >= 1
    assert [b.tolist() for b in detection.open_outer_borders] == report["open_outer_borders"]
    assert loops_lines(detection) == loops
    gt = str(tmp_path / "grazing.gt.json")
    from_files = holes3d.evaluate(gt, str(tmp_path / "detected"))
    from_detection = holes3d.evaluate(gt, detection)
    assert from_detection["holes"] == from_files["holes"]
    assert from_detection["closure"] == from_files["closure"]


def test_betti_of_the_plane_with_three_holes(plane):
    # data/README.md: one sheet, one 1-cycle per hole.
    betti = holes3d.betti(plane)
    assert (betti.betti_0, betti.betti_1) == (1, 3)
    assert (holes3d.betti(plane, radius=betti.epsilon, k=betti.k).betti_1) == 3


@pytest.mark.parametrize("scene", ["plate_drilled_scan", "torus_full"])
def test_evaluate_gives_the_command_lines_summary(cli, tmp_path, scene):
    gt, cloud = data_path(scene + ".gt.json"), data_path(scene + ".ply")
    out = tmp_path / "detected"
    run_cli(cli, "detect", cloud, "--out", str(out), "--quiet")
    expected = run_cli(cli, "evaluate", "--gt", gt, "--detected", str(out), "--quiet")

    assert holes3d.evaluate(gt, str(out)) == expected
    assert holes3d.evaluate(gt, out, cloud=cloud) == expected  # os.PathLike, cloud given
    points, _ = holes3d.read_point_cloud(cloud)
    from_detection = holes3d.evaluate(gt, holes3d.detect(points))
    # The same scores; only the reading of files (detected, its warnings) differs.
    assert "detected" not in from_detection and from_detection["warnings"] == []
    assert from_detection == {key: value for key, value in expected.items()
                              if key != "detected"} | {"warnings": []}
    loose = holes3d.evaluate(gt, out, tolerance_factor=4, match_fraction=0.5, adjacency_factor=6)
    assert loose == run_cli(cli, "evaluate", "--gt", gt, "--detected", str(out), "--quiet",
                            "--tol-factor", "4", "--match-frac", "0.5", "--adj-factor", "6")
