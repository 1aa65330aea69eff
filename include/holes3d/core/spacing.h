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

/// The coefficient of variation of the distance from each point to its nearest neighbour in
/// `graph` (points without neighbours skipped; 0 when none has one): about 0.15 for a mesh's
/// vertices, 0.3 for a jittered grid, 0.5 for uniform random sampling.
/// \throws std::invalid_argument if the graph is not on `points`.
double sampling_irregularity(const Point_coordinates& points, const Neighborhood_graph& graph);

} // namespace holes3d

#endif // HOLES3D_CORE_SPACING_H
