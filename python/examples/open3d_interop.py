#!/usr/bin/env python3
"""holes3d with Open3D, without copies: Open3D reads the cloud, np.asarray(pcd.points) is a view
of Open3D's own memory (float64, (n, 3), C-contiguous), and holes3d.detect takes that view as it
is; the result colours the cloud (boundary points orange, loops by type) for Open3D to show or
write.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/open3d_interop.py CLOUD.ply \
        [--out COLOURED.ply] [--show]

Needs python3-open3d; without it, says so and exits 77 (what ctest reports as skipped).
"""
import argparse
import sys

import numpy as np

try:
    import open3d as o3d
except ImportError:
    print("SKIPPED: python3-open3d is not installed (apt-get install python3-open3d)")
    sys.exit(77)

import holes3d

TYPE_COLOURS = {"surface": (0.0, 0.45, 0.85), "physical": (0.85, 0.1, 0.3),
                "outer": (0.2, 0.65, 0.25), "unknown": (0.55, 0.2, 0.7)}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("cloud")
    parser.add_argument("--out", help="write the coloured cloud (any format Open3D writes)")
    parser.add_argument("--show", action="store_true", help="open Open3D's viewer")
    args = parser.parse_args()

    pcd = o3d.io.read_point_cloud(args.cloud)
    points = np.asarray(pcd.points)
    # A view, not a copy: the same memory each time, owned by Open3D.
    assert not points.flags.owndata
    assert np.asarray(pcd.points).ctypes.data == points.ctypes.data
    normals = np.asarray(pcd.normals) if pcd.has_normals() else None
    detection = holes3d.detect(points, normals)

    # The same loops as from holes3d's own reader (Open3D reads the same coordinates).
    ours, our_normals = holes3d.read_point_cloud(args.cloud)
    same = holes3d.detect(ours, our_normals if normals is not None else None)
    if [list(loop.vertices) for loop in same.loops] != [list(l.vertices) for l in detection.loops]:
        print("error: Open3D's coordinates gave other loops than holes3d.read_point_cloud's")
        return 1

    colours = np.full((len(points), 3), 0.75)
    colours[detection.boundary_points] = (1.0, 0.6, 0.0)
    for loop in detection.loops:
        colours[loop.vertices] = TYPE_COLOURS[loop.type]
    pcd.colors = o3d.utility.Vector3dVector(colours)
    print(f"{args.cloud}: {len(points)} points, {detection}")
    for loop in detection.loops:
        print(f"  {loop.type:9} {len(loop.vertices):5} vertices, length {loop.metrics.length:.4g}, "
              f"centre {np.round(loop.centre, 4).tolist()}")
    if args.out:
        o3d.io.write_point_cloud(args.out, pcd)
    if args.show:
        o3d.visualization.draw_geometries([pcd])
    return 0


if __name__ == "__main__":
    sys.exit(main())
