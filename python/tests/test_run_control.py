"""How a call runs: threads do not change results, the GIL is released, progress is reported
and an exception from it cancels the run, Ctrl-C stops a large run at its next stage."""
import os
import subprocess
import sys
import textwrap
import threading

import numpy as np
import pytest

import holes3d
from conftest import jittered_grid, loops_lines


def test_threads_do_not_change_results(plane):
    runs = [holes3d.detect(plane, threads=threads) for threads in (1, 2, None)]
    for other in runs[1:]:
        assert loops_lines(other) == loops_lines(runs[0])
        assert np.array_equal(other.boundary_points, runs[0].boundary_points)
        assert np.array_equal(other.probabilities, runs[0].probabilities)
        assert np.array_equal(other.normals, runs[0].normals)
    one, two = (holes3d.betti(plane, threads=t) for t in (1, 2))
    assert np.array_equal(one.essential_edges, two.essential_edges)


def test_progress_is_reported_as_each_stage_starts(plane):
    stages = []
    detection = holes3d.detect(plane, progress=lambda stage, fraction: stages.append(
        (stage, fraction)))
    names = [stage for stage, _ in stages]
    assert names[0] == "neighborhood"
    fractions = [fraction for _, fraction in stages]
    assert fractions == sorted(fractions) and 0 <= fractions[0] and fractions[-1] <= 1
    assert set(names) <= set(detection.seconds)
    assert list(detection.seconds)[-1] == "total"
    assert detection.seconds["total"] >= sum(
        seconds for stage, seconds in detection.seconds.items() if stage != "total")


class Stop(Exception):
    pass


def test_an_exception_from_progress_cancels_the_run(plane):
    stages = []

    def progress(stage, fraction):
        stages.append(stage)
        if stage == "criteria":
            raise Stop("enough")

    with pytest.raises(Stop, match="enough"):
        holes3d.detect(plane, progress=progress)
    assert stages[-1] == "criteria"  # no stage started after it
    with pytest.raises(Stop):
        holes3d.betti(plane, progress=lambda stage, fraction: (_ for _ in ()).throw(Stop()))
    assert len(holes3d.detect(plane).loops) > 0  # the module is still usable


def test_the_gil_is_released_while_the_core_runs():
    points = jittered_grid(150_000)
    done = threading.Event()
    worker = threading.Thread(target=lambda: (holes3d.detect(points, method="feature"),
                                              done.set()))
    worker.start()
    # Pure Python work: it runs only while the other thread does not hold the GIL.
    steps = 0
    while not done.is_set():
        steps += 1
        sum(range(100))
    worker.join()
    assert steps > 1000


CTRL_C = textwrap.dedent("""
    import os, signal, sys, threading
    sys.path.insert(0, {tests!r})
    import holes3d
    from conftest import jittered_grid
    points = jittered_grid({n})
    # A builtin records the stages: no Python code runs between them, so only the module's own
    # check can see the signal.
    stages = {{}}
    threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT)).start()  # Ctrl-C, in 0.3 s
    try:
        holes3d.detect(points, progress=stages.__setitem__)
    except KeyboardInterrupt:
        print("interrupted after", " ".join(stages))
        # The call left nothing behind: the next one runs.
        print("then", len(holes3d.detect(points[:5000]).probabilities))
        sys.exit(0)
    print("finished", " ".join(stages))
    sys.exit(1)
""")


def test_ctrl_c_stops_a_large_run_at_its_next_stage():
    # In a child process, so that the KeyboardInterrupt can reach no one else.
    script = CTRL_C.format(tests=os.path.dirname(__file__), n=300_000)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    interrupted, then = done.stdout.splitlines()
    stages = interrupted.split()[2:]
    assert stages[0] == "neighborhood" and "classification" not in stages, interrupted
    assert then == "then 5000"
