// The topological half of the method in one call (ALGORITHMS.md sections 0-3), in the
// CGAL idiom: a point range read through a point map, a concurrency tag, named parameters.
#ifndef HOLES3D_COMPUTE_TOPOLOGY_H
#define HOLES3D_COMPUTE_TOPOLOGY_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/topological_boundary.h>
#include <holes3d/internal/point_coordinates.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>

#include <vector>

namespace holes3d {

struct Topology_options
{
  /// Neighbour count of the k-epsilon-NN graph.
  std::size_t k = 12;
  /// Rips and neighbourhood radius; 0 means epsilon_factor x average spacing.
  double epsilon = 0;
  double epsilon_factor = 2.5;
  Reduction reduction = Reduction::optimised;
};

struct Topology
{
  /// The graph and the scale values actually used (spacing, epsilon, k).
  Neighborhood neighborhood;
  Rips_complex_2 complex;
  Persistence persistence;
  /// One per essential edge, in the order of persistence.essential_edges.
  std::vector<Topological_boundary> boundaries;
};

/// Neighbourhood graph, Rips 2-skeleton, Betti numbers and the minimal 1-cycles of `points`.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; every tag gives the same result.
/// \param points a random-access range; ids in the result are positions in it.
/// \param np optional `point_map` (default: identity on the value type) — the `CGAL::Point_set_3`
///        and `std::vector<Point_3>` cases need none.
/// \throws std::invalid_argument for fewer than 2 points or invalid options.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Topology compute_topology(const PointRange& points, const Topology_options& options = {},
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  constexpr Execution execution = internal::execution_of<ConcurrencyTag>();
  const Point_coordinates coordinates = internal::copy_point_coordinates(points, np);
  Topology topology;
  topology.neighborhood = build_neighborhood(
      coordinates, Neighborhood_options{options.k, options.epsilon, options.epsilon_factor},
      execution);
  topology.complex = build_rips_complex_2(coordinates, topology.neighborhood.graph,
                                          topology.neighborhood.scale.epsilon, execution);
  topology.persistence = compute_persistence(topology.complex, options.reduction, execution);
  topology.boundaries = extract_topological_boundaries(coordinates, topology.complex,
                                                       topology.persistence, execution);
  return topology;
}

} // namespace holes3d

#endif // HOLES3D_COMPUTE_TOPOLOGY_H
