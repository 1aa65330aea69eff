// Which open boundary chains are outer borders: a scan's silhouette that breaks along a grazing
// or folded stretch closes no loop, yet it is a border and is reported as one, open
// (doc/design.md "Open outer borders").
#ifndef HOLES3D_SRC_CORE_OPEN_BORDERS_H
#define HOLES3D_SRC_CORE_OPEN_BORDERS_H

#include <holes3d/core/border_chains.h>
#include <holes3d/core/detection.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/core/types.h>

#include <vector>

namespace holes3d::internal {

/// The `chains` (paths of the boundary graph that close no loop) that are pieces of an outer
/// border no loop stands for, in the order given: a chain qualifies when
/// - it has at least `minimum_vertices` vertices,
/// - at most a fifth of its vertices lie within `epsilon` of a vertex of a reported loop (a
///   chain that runs along a loop for longer is a strand of that loop's rim band), and
/// - more than half of its vertices see an empty sector of at least 60 degrees, in their
///   tangent plane, among the points two graph steps away and within 2 `epsilon`: beyond a
///   border there is no data. A strand of noise inside a surface, or along a crease, is
///   surrounded at that scale; a border's band is not, and
/// - it is the longest qualifying chain on its component of the boundary graph (the first of
///   them on ties): a band's other branches run beside it.
std::vector<std::vector<Point_id>>
open_outer_borders(const std::vector<std::vector<Point_id>>& chains,
                   const std::vector<Detected_loop>& loops, const Point_coordinates& points,
                   const Neighborhood_graph& graph, const Normal_vectors& normals, double epsilon,
                   const Boundary_components& components, std::size_t minimum_vertices);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_OPEN_BORDERS_H
