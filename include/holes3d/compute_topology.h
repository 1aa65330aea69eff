// The topological half of the method in one call (ALGORITHMS.md sections 0-3), in the CGAL
// idiom: a point range read through a point map, a concurrency tag, named parameters.
#ifndef HOLES3D_COMPUTE_TOPOLOGY_H
#define HOLES3D_COMPUTE_TOPOLOGY_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/topological_boundary.h>
#include <holes3d/internal/named_parameters.h>
#include <holes3d/parameters.h>

#include <CGAL/tags.h>

#include <vector>

namespace holes3d {

/// What compute_topology gives.
struct Topology
{
  /// The graph and the scale values actually used (spacing, epsilon, k).
  Neighborhood neighborhood;
  /// The Rips 2-skeleton at epsilon.
  Rips_complex_2 complex;
  /// Its Betti numbers, pairs and essential edges.
  Persistence persistence;
  /// One per essential edge, in the order of persistence.essential_edges.
  std::vector<Topological_boundary> boundaries;
};

/// \ingroup PkgHoles3dFunctions
/// Neighbourhood graph, Rips 2-skeleton, Betti numbers and the minimal 1-cycles of `points`,
/// with the defaults of detect_holes.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; every tag gives the same result.
/// \param points a random-access range; ids in the result are positions in it.
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{a property map associating points to the elements of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{neighbor_radius}
///     \cgalParamDescription{epsilon}
///     \cgalParamType{a floating-point type; 0 means the default}
///     \cgalParamDefault{2.5 x the average spacing}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_neighbors}
///     \cgalParamDescription{k}
///     \cgalParamType{an integer type, at least 1}
///     \cgalParamDefault{24}
///   \cgalParamNEnd
///   \cgalParamNBegin{detection_options}
///     \cgalParamDescription{its `neighborhood` and `reduction` are used (the plain reduction is
///                           the thesis' algorithm, the oracle of the optimised one)}
///     \cgalParamType{`holes3d::Detection_options`}
///     \cgalParamDefault{`Detection_options()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \throws std::invalid_argument for fewer than 2 points or invalid parameters.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Topology compute_topology(const PointRange& points,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  HOLES3D_CHECK_NAMED_PARAMETERS(NamedParameters, "compute_topology", CGAL::internal_np::point_t,
                                 CGAL::internal_np::neighbor_radius_t,
                                 internal_np::number_of_neighbors_t,
                                 internal_np::detection_options_t);
  constexpr Execution execution = internal::execution_of<ConcurrencyTag>();
  const Point_coordinates coordinates = internal::copy_point_coordinates(points, np);
  const Detection_options options = internal::detection_options_from(np, {}, "compute_topology");
  Topology topology;
  topology.neighborhood = build_neighborhood(coordinates, options.neighborhood, execution);
  topology.complex = build_rips_complex_2(coordinates, topology.neighborhood.graph,
                                          topology.neighborhood.scale.epsilon, execution);
  topology.persistence = compute_persistence(topology.complex, options.reduction, execution);
  topology.boundaries = extract_topological_boundaries(coordinates, topology.complex,
                                                       topology.persistence, execution);
  return topology;
}

} // namespace holes3d

#endif // HOLES3D_COMPUTE_TOPOLOGY_H
