// The direction a hole is seen through (Hole_plane::sight), from its rim's normals and the
// surface around it rather than from how its loop lies in space.
#ifndef HOLES3D_SRC_CORE_HOLE_AXIS_H
#define HOLES3D_SRC_CORE_HOLE_AXIS_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/internal/surface_patch.h>
#include <holes3d/internal/vector_3.h>

#include <optional>
#include <vector>

namespace holes3d::internal {

/// The unit axis of the hole `loop` (point ids in loop order, at least 3) goes round, or null
/// when neither rule below finds one:
/// 1. the direction h the loop's normals are all nearly orthogonal to (the least eigenvector
///    of their scatter, mean (n . h)^2 at most sin^2 of `orthogonal_angle`, the dot array's
///    test of orthogonality) and turn round it (the next eigenvalue holds 25 % of the scatter:
///    a small hole's nearly equal normals are orthogonal to any direction in its plane), when
///    the loop encloses area seen along h (|A . h| >= 0.15 |A|, A its vector area, h not in
///    the loop's own plane): an oblique scan's hole has its rim on the
///    silhouettes, whose normals are orthogonal to the sensor's rays; a tube's end and a
///    fully sampled bore have their rims on a wall along the axis. A flat hole's rim normals
///    are orthogonal to every direction in its plane, along which it encloses nothing.
/// 2. else the normal of the surface around the loop (the points within 2 loop radii of its
///    centroid, reached through `graph`), when their normals concentrate on one direction
///    (its eigenvalue holds 60 % of their scatter; a tube's wall, 50 %), or when they are a
///    face and a wall along its normal (at least 90 % of them within `orthogonal_angle` of
///    that direction or of its orthogonal plane, at least half of the direction): a bore seen
///    at an angle has its rim round the top on the near side and down the far wall, whose own
///    plane tilts towards the wall; down a bore 4 radii deep the wall is 40 % of the surround.
/// `marks` (clear) is left clear.
std::optional<Vector_3> hole_axis(const Point_coordinates& points, const Neighborhood_graph& graph,
                                  const Normal_vectors& normals, const std::vector<Point_id>& loop,
                                  double orthogonal_angle, Point_marks& marks);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_HOLE_AXIS_H
