// The boundary probability of every point (ALGORITHMS.md sections 2 and 4) in the CGAL idiom:
// a point range read through property maps, a concurrency tag, named parameters.
#ifndef HOLES3D_ESTIMATE_BOUNDARY_PROBABILITIES_H
#define HOLES3D_ESTIMATE_BOUNDARY_PROBABILITIES_H

#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/internal/named_parameters.h>
#include <holes3d/internal/user_normals.h>
#include <holes3d/parameters.h>

#include <CGAL/tags.h>

#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace holes3d {

/// \ingroup PkgHoles3dFunctions
/// Computes the boundary criteria of every point (the boundary probability Pi and its parts)
/// with the defaults of detect_holes.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; every tag gives the same result.
/// \param points a random-access range; ids are positions in it.
/// \param graph the neighbourhood graph of the same points (build_neighborhood).
/// \param np optional named parameters:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{point_map}
///     \cgalParamDescription{a property map associating points to the elements of `points`}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Point_3`}
///     \cgalParamDefault{`CGAL::Identity_property_map`, or the point map of a `CGAL::Point_set_3`}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_map}
///     \cgalParamDescription{the user's normals (any non-zero length, orientation ignored),
///                           used instead of estimated ones}
///     \cgalParamType{a model of `ReadablePropertyMap` whose value type is a `Vector_3`}
///     \cgalParamDefault{none: PCA normals of `graph`; a `CGAL::Point_set_3` uses its own
///                       normal map when `has_normal_map()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{boundary_probability_map}
///     \cgalParamDescription{receives Pi per point}
///     \cgalParamType{a model of `WritablePropertyMap` keyed by the range's value type (a
///                    `Point_set_3` index) with a floating-point value}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{detection_options}
///     \cgalParamDescription{its `criteria` (weights and kernel widths) are used}
///     \cgalParamType{`holes3d::Detection_options`}
///     \cgalParamDefault{`Detection_options()`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the criteria of every point, in id order (Pi, its parts, max-angle vertices, r_p),
///         which the later stages (select_boundary_candidates, the boundary graph) read.
/// \throws std::invalid_argument if `graph` does not have one row per point, a user normal is
///         zero or not finite, or the options are invalid.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Boundary_criteria>
estimate_boundary_probabilities(const PointRange& points, const Neighborhood_graph& graph,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  HOLES3D_CHECK_NAMED_PARAMETERS(NamedParameters, "estimate_boundary_probabilities",
                                 CGAL::internal_np::point_t, CGAL::internal_np::normal_t,
                                 internal_np::boundary_probability_map_t,
                                 internal_np::detection_options_t);
  constexpr Execution execution = internal::execution_of<ConcurrencyTag>();
  const Point_coordinates coordinates = internal::copy_point_coordinates(points, np);
  if (graph.number_of_points() != coordinates.size())
    throw std::invalid_argument("estimate_boundary_probabilities: graph has " +
                                std::to_string(graph.number_of_points()) + " points, range has " +
                                std::to_string(coordinates.size()));
  const Normal_vectors normals =
      internal::user_or_estimated_normals(points, coordinates, graph, np, execution);
  const Detection_options options =
      internal::detection_options_from(np, {}, "estimate_boundary_probabilities");
  std::vector<Boundary_criteria> criteria =
      compute_boundary_criteria(coordinates, graph, normals, options.criteria, execution);
  internal::put_probabilities(points, criteria, np);
  return criteria;
}

} // namespace holes3d

#endif // HOLES3D_ESTIMATE_BOUNDARY_PROBABILITIES_H
