"""Arrays in and out: what detect accepts, what it refuses (ValueError, the command line's words
where it has words for the same problem), and what it hands back."""
import re

import numpy as np
import pytest

import holes3d
from conftest import cli_error, data_path, loops_lines


def refused(match, *args, **keywords):
    with pytest.raises(ValueError, match=match):
        holes3d.detect(*args, **keywords)


@pytest.mark.parametrize("array, match", [
    (np.zeros((10, 2)), r"points: expected shape \(n, 3\), got \(10, 2\)"),
    (np.zeros((10, 3, 1)), r"points: expected shape \(n, 3\), got \(10, 3, 1\)"),
    (np.zeros(30), r"points: expected shape \(n, 3\), got \(30,\)"),
    (np.float64(1.0), r"points: expected shape \(n, 3\), got \(\)"),
    (np.zeros((10, 3), dtype=np.int64), "points: dtype int64; expected float32 or float64"),
    (np.zeros((10, 3), dtype=np.float16), "points: dtype float16; expected float32 or float64"),
    (np.zeros((10, 3), dtype=">f8"), "points: dtype >f8; expected float32 or float64"),
    (np.zeros((10, 3), dtype=np.complex128), "dtype complex128"),
    ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], "points: dtype int64"),
    ("a cloud", "points: expected shape"),
])
def test_arrays_of_another_shape_or_type_are_refused(array, match):
    refused(match, array)


def test_non_contiguous_arrays_are_refused(plane):
    refused("points: not C-contiguous; pass np.ascontiguousarray", plane[::2])
    refused("points: not C-contiguous", np.asfortranarray(plane))
    refused("normals: not C-contiguous", plane, np.ones((2 * len(plane), 3))[::2])


def file_words(cli, tmp_path, rows):
    """What `holes3d detect` says of an .xyz file of `rows`, without the file's name and line."""
    path = tmp_path / "cloud.xyz"
    path.write_text("".join(" ".join(str(v) for v in row) + "\n" for row in rows))
    words = cli_error(cli, "detect", str(path), "--out", str(tmp_path / "out"))
    assert words.startswith(f"{path}: "), words
    return re.sub(r" \(line \d+\)", "", words[len(f"{path}: "):])


@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_points_that_are_not_finite_are_refused_with_the_command_lines_words(cli, tmp_path,
                                                                            plane, value):
    points = plane[:40].copy()
    points[17, 1] = value
    words = file_words(cli, tmp_path, points)
    assert words == f"point 17: coordinate y is {'NaN' if np.isnan(value) else 'infinite'}"
    refused("^points: " + re.escape(words) + "$", points)
    refused("^points: " + re.escape(words) + "$", points.astype(np.float32))
    with pytest.raises(ValueError, match="^points: " + re.escape(words) + "$"):
        holes3d.betti(points)


@pytest.mark.parametrize("value, where", [(np.nan, 2), (np.inf, 0), (0.0, None)])
def test_normals_that_give_no_direction_are_refused_with_the_command_lines_words(
        cli, tmp_path, plane, value, where):
    points = plane[:40]
    normals = np.tile([0.0, 0.0, 1.0], (len(points), 1))
    if where is None:
        normals[5] = value
    else:
        normals[5, where] = value
    words = file_words(cli, tmp_path, np.hstack([points, normals]))
    assert words.startswith("point 5: "), words
    refused("^normals: " + re.escape(words) + "$", points, normals)


@pytest.mark.parametrize("count", [0, 1, 2])
def test_too_few_points_are_refused_with_the_command_lines_words(cli, tmp_path, count):
    points = np.arange(3.0 * count).reshape(count, 3)
    path = tmp_path / "few.xyz"
    path.write_text("".join(f"{x} {y} {z}\n" for x, y, z in points))
    words = cli_error(cli, "detect", str(path), "--out", str(tmp_path / "out"))
    if count == 0:  # the reader refuses a file without points before detect counts them
        refused("points: only 0 points; at least 3 are needed", points)
        return
    assert words.startswith(f"{path}: ")
    refused("^points: " + words[len(f"{path}: "):] + "$", points)
    with pytest.raises(ValueError, match="points: only"):
        holes3d.betti(points)


def test_normals_are_checked(plane):
    refused("normals: 10 rows for 7445 points", plane, np.ones((10, 3)))
    refused(r"normals: expected shape \(n, 3\)", plane, np.ones(len(plane)))
    refused("normals: dtype int64", plane, np.ones((len(plane), 3), dtype=np.int64))


@pytest.mark.parametrize("keywords, match", [
    (dict(radius=0), "radius: must be positive and finite, got 0"),
    (dict(radius=-1.5), "radius: must be positive and finite, got -1.5"),
    (dict(radius=np.nan), "radius: must be positive and finite, got nan"),
    (dict(k=0), "k: must be at least 1, got 0"),
    (dict(threshold=1.5), "threshold must be in \\[0, 1\\]"),
    (dict(method="magic"), "method: must be one of combined, feature, topological; got 'magic'"),
    (dict(boundary="best"), "boundary: must be one of tightest, minimal, search, constricted"),
    (dict(surface_rule="x"), "surface_rule: must be one of not_physical, parallel_chain"),
    (dict(hole_plane="x"), "hole_plane: must be one of sight, opening, boundary"),
    (dict(rim_normals="x"), "rim_normals: must be one of quadric, plane"),
    (dict(patch_rule="x"), "patch_rule: must be one of facing, projection"),
    (dict(chain_rule="x"), "chain_rule: must be one of chain_cover, longest_path"),
    (dict(notch_fraction=2.0), "notch_fraction must be in \\[0, 1\\]"),
    (dict(rim_band_factor=-1.0), "rim_band_factor must be finite and >= 0"),
    (dict(structured_link_threshold=-0.1), "structured_link_threshold must be in \\[0, 1\\]"),
    (dict(threads=0), "threads: must be at least 1, got 0"),
    (dict(progress=3), "progress: must be callable"),
])
def test_bad_options_are_refused(plane, keywords, match):
    refused(match, plane, **keywords)


def test_float32_points_are_the_float64_points_they_hold(plane):
    single = plane.astype(np.float32)
    a = holes3d.detect(single)
    b = holes3d.detect(single.astype(np.float64))
    assert loops_lines(a) == loops_lines(b)
    assert np.array_equal(a.probabilities, b.probabilities)


def test_the_input_is_left_alone_and_results_are_read_only_views(plane):
    before = plane.copy()
    detection = holes3d.detect(plane)
    assert np.array_equal(plane, before)
    loop = detection.loops[0]
    for array, dtype in [(detection.boundary_points, np.uint32), (detection.candidates, np.uint32),
                         (detection.probabilities, np.float64), (detection.loop_of_point, np.int32),
                         (detection.normals, np.float64), (loop.vertices, np.uint32),
                         (loop.centre, np.float64), (loop.classification.dots, np.float64)]:
        assert array.dtype == dtype
        assert not array.flags.writeable and not array.flags.owndata
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 0
    assert detection.normals.shape == (len(plane), 3)
    assert detection.loop_of_point.shape == (len(plane),)
    # Views keep their result alive.
    vertices = loop.vertices
    expected = vertices.copy()
    del detection, loop
    assert np.array_equal(vertices, expected)


def test_read_point_cloud_hands_over_its_arrays():
    points, normals = holes3d.read_point_cloud(data_path("plate_drilled_scan.normals.ply"))
    bare, none = holes3d.read_point_cloud(data_path("plate_drilled_scan.ply"))
    assert none is None
    assert points.shape == normals.shape == bare.shape and points.dtype == np.float64
    assert np.array_equal(points, bare)  # the same scene, with and without its normals
    assert np.allclose(np.linalg.norm(normals, axis=1), 1, atol=1e-6)
    assert points.flags.writeable and points.flags.c_contiguous


def test_file_errors_are_the_command_lines(cli, tmp_path):
    missing = str(tmp_path / "missing.ply")
    broken = tmp_path / "broken.ply"
    broken.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n")
    for path in [missing, str(broken)]:
        words = cli_error(cli, "detect", path, "--out", str(tmp_path / "out"))
        with pytest.raises(holes3d.InputError) as error:
            holes3d.read_point_cloud(path)
        assert str(error.value) == words
        assert isinstance(error.value, ValueError)
