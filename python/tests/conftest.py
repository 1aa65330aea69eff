"""What the tests share: the command line (HOLES3D_CLI), the bundled data (HOLES3D_DATA), both
set by ctest, and clouds made here."""
import json
import os
import subprocess

import numpy as np
import pytest

import holes3d

CLI = os.environ.get("HOLES3D_CLI", "")
DATA = os.environ.get("HOLES3D_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
CLOUDS = sorted(name for name in os.listdir(DATA) if name.endswith(".ply"))


@pytest.fixture(scope="session")
def cli():
    if not os.access(CLI, os.X_OK):
        pytest.fail(f"HOLES3D_CLI={CLI!r} is not the holes3d program (ctest sets it)")
    return CLI


def data_path(name):
    return os.path.join(DATA, name)


def run_cli(cli, *args, expect=0):
    """stdout's last line as JSON (expect 0) or stderr (expect 2)."""
    done = subprocess.run([cli, *args], capture_output=True, text=True)
    assert done.returncode == expect, f"{args}: exit {done.returncode}, stderr {done.stderr}"
    return json.loads(done.stdout.strip().splitlines()[-1]) if expect == 0 else done.stderr


def cli_error(cli, *args):
    """The message `holes3d` prints for bad input (after "holes3d: error: ")."""
    stderr = run_cli(cli, *args, expect=2).strip()
    prefix = "holes3d: error: "
    assert stderr.startswith(prefix), stderr
    return stderr[len(prefix):]


def read_lines(path):
    with open(path) as f:
        return f.read().splitlines()


def loops_lines(detection):
    """loops.txt as holes3d detect writes it: the loops, then the open outer borders."""
    return ([" ".join([loop.type] + [str(p) for p in loop.vertices]) for loop in detection.loops]
            + [" ".join(["outer"] + [str(p) for p in border])
               for border in detection.open_outer_borders])


def jittered_grid(n, seed=1):
    """About n points of a unit-step grid jittered in the plane, with a round hole."""
    side = int(np.sqrt(n * 1.05))
    x, y = np.meshgrid(np.arange(side, dtype=np.float64), np.arange(side, dtype=np.float64))
    rng = np.random.default_rng(seed)
    points = np.column_stack([x.ravel(), y.ravel(), np.zeros(x.size)])
    points[:, :2] += rng.uniform(-0.2, 0.2, size=(x.size, 2))
    centre = side / 2
    keep = np.hypot(points[:, 0] - centre, points[:, 1] - centre) > side / 8
    return np.ascontiguousarray(points[keep])


@pytest.fixture(scope="session")
def plane():
    points, normals = holes3d.read_point_cloud(data_path("plane_holes.ply"))
    assert normals is None
    return points
