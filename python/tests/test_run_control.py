"""How a call runs: threads do not change results, the GIL is released, progress is reported
and an exception from it cancels the run, Ctrl-C stops a large run at its next stage."""
import os
import subprocess
import sys
import textwrap
import threading
import time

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
    # No Python code runs between two progress calls (at stage starts, and as the minimal
    # cycles advance), so this thread's Python loop can tick in the middle of such a stretch
    # only if the core does not hold the GIL.
    points = jittered_grid(150_000)
    starts = []  # (stage, when it started), and the end of the run

    def work():
        holes3d.detect(points, threads=1, progress=lambda stage, fraction: starts.append(
            (stage, time.perf_counter())))
        starts.append(("end", time.perf_counter()))

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    (stage, start), (_, end) = max(zip(starts, starts[1:]), key=lambda p: p[1][1] - p[0][1])
    assert end - start > 0.05, starts  # long enough to see
    quarter = (end - start) / 4  # more than the interpreter's switch interval (5 ms)
    ticks = np.array(ticks)
    inside = np.count_nonzero((ticks > start + quarter) & (ticks < end - quarter))
    assert inside > 0, f"no Python ran during the middle half of stage {stage}"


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
