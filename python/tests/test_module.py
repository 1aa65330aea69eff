"""The module as a user meets it: help(), the installed copy, the Open3D example without Open3D."""
import os
import re
import subprocess
import sys

import pytest

import holes3d
from conftest import data_path

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "examples", "open3d_interop.py")


def test_help_of_detect_says_what_each_field_means():
    doc = holes3d.detect.__doc__
    for cls in (holes3d.Detection, holes3d.Detected_loop, holes3d.Loop_boundary,
                holes3d.Loop_metrics, holes3d.Hole_classification, holes3d.Dot_chain):
        fields = [name for name, member in vars(cls).items()
                  if isinstance(member, property) and not name.startswith("_")]
        assert fields, cls
        for name in fields:
            assert member_doc(cls, name), f"{cls.__name__}.{name} has no docstring"
            assert f"  {name}: {member_doc(cls, name).split()[0]}" in doc, name
    for parameter in ("points", "normals", "radius", "k", "threshold", "method", "threads",
                      "progress"):
        assert f"  {parameter} " in doc
    for function in (holes3d.betti, holes3d.read_point_cloud, holes3d.evaluate):
        assert len(function.__doc__) > 300


def test_detect_and_betti_have_the_signatures_of_issue_14(plane):
    first = holes3d.detect.__doc__.splitlines()[0]
    assert re.match(r"detect\(points: object, normals: object = None, \*, radius: Optional\[float\] "
                    r"= None, k: Optional\[int\] = None, threshold: Optional\[float\] = None, "
                    r"method: str = 'combined', .*threads: Optional\[int\] = None", first), first
    assert holes3d.betti.__doc__.startswith(
        "betti(points: object, radius: Optional[float] = None, k: Optional[int] = None, *")
    # normals by position; the options only by name.
    assert holes3d.detect(plane, None, k=24).k == 24
    with pytest.raises(TypeError):
        holes3d.detect(plane, None, 0.03)
    assert holes3d.betti(plane, None, 24).k == 24


def member_doc(cls, name):
    return vars(cls)[name].__doc__


def test_the_installed_module_is_the_built_one(tmp_path):
    build, cmake = os.environ.get("HOLES3D_BUILD_DIR"), os.environ.get("HOLES3D_CMAKE", "cmake")
    assert build, "HOLES3D_BUILD_DIR is not set (ctest sets it)"
    subprocess.run([cmake, "--install", build, "--prefix", str(tmp_path)], check=True,
                   capture_output=True)
    version = f"python{sys.version_info.major}.{sys.version_info.minor}"
    site = tmp_path / "lib" / version / "dist-packages"
    code = ("import holes3d; p, _ = holes3d.read_point_cloud(%r); "
            "print(holes3d.__file__); print(holes3d.betti(p).betti_1)" % data_path("plane_holes.ply"))
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                          env=dict(os.environ, PYTHONPATH=str(site)))
    where, betti_1 = done.stdout.split()
    assert where.startswith(str(site))
    assert int(betti_1) == holes3d.betti(holes3d.read_point_cloud(data_path("plane_holes.ply"))[0]).betti_1


def test_the_open3d_example_reports_a_skip_without_open3d():
    # As on a machine without python3-open3d, whether or not this one has it.
    blocked = "import sys, runpy; sys.modules['open3d'] = None; sys.argv = [%r, %r]; " \
              "runpy.run_path(%r, run_name='__main__')" % (EXAMPLE, data_path("plane_holes.ply"),
                                                            EXAMPLE)
    done = subprocess.run([sys.executable, "-c", blocked], capture_output=True, text=True)
    assert done.returncode == 77, done.stdout + done.stderr
    assert "SKIPPED: python3-open3d is not installed" in done.stdout + done.stderr
