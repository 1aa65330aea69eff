#!/usr/bin/env python3
"""The time holes3d.detect adds to the core's call on the same cloud (issue 14: under 5 % for a
million points): the module call, from the NumPy array to the Detection, against
python_overhead_driver, a C++ program timing detect_holes_in_coordinates alone on the same
coordinates. Runs alternate (driver, module) so that a busy machine slows both alike.

    PYTHONPATH=build/python /usr/bin/python3 python/benchmarks/overhead.py --build build \
        [--points 1000000] [--repeat 3] [--threads N]

The build needs -DHOLES3D_BUILD_PYTHON=ON -DHOLES3D_BUILD_BENCHMARKS=ON. The cloud is
`holes3d generate plane_holes --points N --sampling grid` (a jittered grid; uniform random
sampling at a million points is much heavier for the core itself).
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import holes3d


def driver_seconds(driver, raw, threads):
    command = [driver, raw] + (["--threads", str(threads)] if threads else [])
    line = subprocess.run(command, check=True, capture_output=True, text=True).stdout.split()
    fields = dict(item.split("=") for item in line)
    return float(fields["seconds"]), int(fields["loops"]), int(fields["boundary_points"])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", required=True, help="the build directory")
    parser.add_argument("--points", type=int, default=1_000_000)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--threads", type=int, default=None)
    args = parser.parse_args()
    cli = os.path.join(args.build, "holes3d")
    driver = os.path.join(args.build, "python", "benchmarks", "python_overhead_driver")
    if not os.path.exists(driver):
        sys.exit(f"{driver} not found: configure with -DHOLES3D_BUILD_BENCHMARKS=ON")

    with tempfile.TemporaryDirectory() as tmp:
        ply = os.path.join(tmp, "plane.ply")
        subprocess.run([cli, "generate", "plane_holes", "--points", str(args.points),
                        "--sampling", "grid", "--quiet", "--out", ply], check=True,
                       stdout=subprocess.DEVNULL)
        points, _ = holes3d.read_point_cloud(ply)
        raw = os.path.join(tmp, "plane.f64")
        points.tofile(raw)
        del points
        # The module reads the same doubles the driver reads.
        points = np.fromfile(raw, dtype=np.float64).reshape(-1, 3)

        core, module, inside = [], [], []
        for run in range(args.repeat):
            seconds, loops, boundary = driver_seconds(driver, raw, args.threads)
            core.append(seconds)
            start = time.perf_counter()
            detection = holes3d.detect(points, threads=args.threads)
            module.append(time.perf_counter() - start)
            # In the same process, so that the machine's load cancels: the call minus the
            # core's stages (check_detection_options alone runs outside them).
            stages = sum(t for stage, t in detection.seconds.items() if stage != "total")
            inside.append(module[-1] - stages)
            same = (len(detection.loops), len(detection.boundary_points)) == (loops, boundary)
            print(f"run {run + 1}: core {core[-1]:.3f} s, module {module[-1]:.3f} s, "
                  f"{len(detection.loops)} loops, {len(detection.boundary_points)} boundary "
                  f"points{'' if same else ' (DIFFERENT from the core run)'}", flush=True)
            del detection

    # What the module adds before the core starts: checking and copying the array. A call the
    # core refuses at its first check (the threshold) does only that.
    conversions = []
    for _ in range(5):
        start = time.perf_counter()
        try:
            holes3d.detect(points, threshold=2.0)
        except ValueError:
            conversions.append(time.perf_counter() - start)
    core_median, module_median = statistics.median(core), statistics.median(module)
    print(f"points {len(points)}, threads {args.threads or 'all'}, {args.repeat} runs each")
    print(f"core   median {core_median:.3f} s, min {min(core):.3f} s")
    print(f"module median {module_median:.3f} s, min {min(module):.3f} s")
    print(f"overhead: medians {100 * (module_median / core_median - 1):+.2f} %, "
          f"minima {100 * (min(module) / min(core) - 1):+.2f} %")
    print(f"the call minus the core's stages, same process: median {1000 * statistics.median(inside):.1f} ms "
          f"({100 * statistics.median(inside) / module_median:.2f} % of the call), "
          f"max {1000 * max(inside):.1f} ms")
    print(f"the array's check and copy into the core: {1000 * min(conversions):.1f} ms "
          f"({100 * min(conversions) / core_median:.2f} % of the core's median)")


if __name__ == "__main__":
    main()
