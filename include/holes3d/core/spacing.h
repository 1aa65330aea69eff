// How densely a cloud is sampled: the measures every stage and tool takes its scale from.
#ifndef HOLES3D_CORE_SPACING_H
#define HOLES3D_CORE_SPACING_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/types.h>

namespace holes3d {

/// The median over points of the distance to the nearest other point (0 with duplicates): the
/// scorer's spacing (its tolerance is 2 x this).
/// \throws std::invalid_argument if there are fewer than 2 points.
double median_nearest_neighbor_spacing(const Point_coordinates& points);

/// How irregular the sampling is, whatever its density does across the cloud: the coefficient
/// of variation, over the points with neighbours in `graph`, of the distance to the nearest one
/// divided by the mean of the same distance over the point's neighbours. About 0.5 for uniform
/// random sampling, 0.35 for a jittered grid, 0.08-0.1 for range scans and a mesh's vertices,
/// 0 for a regular grid; a spacing that grows across the cloud (a grazing view, a density
/// gradient) leaves it unchanged. 0 when no point has a neighbour at a distance.
/// \throws std::invalid_argument if the graph is not on `points`.
double sampling_irregularity(const Point_coordinates& points, const Neighborhood_graph& graph,
                             Execution execution = Execution::sequential);

} // namespace holes3d

#endif // HOLES3D_CORE_SPACING_H
