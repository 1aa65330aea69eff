// The per-point view of the loops: their order, which loop each point is on, and the reported
// boundary points (the loops, the open chains and the rim band around them).
#ifndef HOLES3D_SRC_CORE_BOUNDARY_POINTS_H
#define HOLES3D_SRC_CORE_BOUNDARY_POINTS_H

#include <holes3d/core/detection.h>
#include <holes3d/core/spatial_order.h>

#include <vector>

namespace holes3d::internal {

/// Orders the loops by the smallest vertex of their reported boundary, in the caller's ids when
/// the points run in `order`.
void order_loops(std::vector<Detected_loop>& loops, const Spatial_order* order = nullptr);

/// Per point, the index of the first loop whose reported boundary holds it, or -1.
std::vector<std::int32_t> loop_of_each_point(const std::vector<Detected_loop>& loops,
                                             std::size_t number_of_points);

/// The reported boundary points, ascending: the vertices of the reported boundaries (rimless
/// holes excepted: their loops run over the surface), of the search boundaries and of the open
/// chains, and the rim band, the candidates within `band_width` of such a vertex: a loop threads
/// one row of a rim that is often two points wide; farther candidates are interior noise. When
/// `linkable` is not empty (structured sampling, whose candidates are missing data rather than
/// chance gaps), also the points marked in it linked to those points through marked points by
/// graph edges at most `link` long: a scan border or a small hole that closes no loop.
std::vector<Point_id>
reported_boundary_points(const std::vector<Detected_loop>& loops,
                         const std::vector<std::vector<Point_id>>& open_chains,
                         const Point_coordinates& points, const Neighborhood_graph& graph,
                         const Boundary_candidates& candidates, double band_width,
                         const std::vector<std::uint8_t>& linkable, double link);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_BOUNDARY_POINTS_H
