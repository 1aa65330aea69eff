// The boundary probability of every point (ALGORITHMS.md sections 2 and 4) in the CGAL idiom:
// a point range read through property maps, a concurrency tag, named parameters.
#ifndef HOLES3D_ESTIMATE_BOUNDARY_PROBABILITIES_H
#define HOLES3D_ESTIMATE_BOUNDARY_PROBABILITIES_H

#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/internal/point_coordinates.h>
#include <holes3d/internal/user_normals.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace holes3d {

/// Computes the boundary criteria of every point and writes its boundary probability Pi to
/// `probability_map`.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; every tag gives the same result.
/// \tparam ProbabilityMap a writable property map keyed by the range's value type (a
///         `CGAL::Point_set_3` index, or the element of a vector) with a floating-point value.
/// \param points a random-access range; ids are positions in it.
/// \param graph the symmetric k-epsilon-NN graph of the same points (build_neighborhood).
/// \param options criterion weights and the shape kernel width.
/// \param np optional named parameters:
///   - `point_map`: the position of an element; default the identity on the value type (and
///     the point map of a `CGAL::Point_set_3`).
///   - `normal_map`: the user's normals (any non-zero length, orientation ignored); they replace
///     the estimation. Default: none, so PCA normals of `graph` are used — a `CGAL::Point_set_3`
///     uses its own normal map when it has one (`has_normal_map()`).
/// \return the criteria of every point, in id order (parts, max-angle vertices, r_p), which the
///         later stages (classify_boundary_points, edge weights) read.
/// \throws std::invalid_argument if `graph` does not have one row per point, a user normal is
///         zero or not finite, or the weights are invalid.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class ProbabilityMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Boundary_criteria>
estimate_boundary_probabilities(const PointRange& points, const Neighborhood_graph& graph,
                                ProbabilityMap probability_map,
                                const Boundary_criteria_options& options = {},
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  static_assert(
      std::is_floating_point<typename boost::property_traits<ProbabilityMap>::value_type>::value,
      "estimate_boundary_probabilities: ProbabilityMap must have a floating-point value");
  constexpr Execution execution = internal::execution_of<ConcurrencyTag>();
  const Point_coordinates coordinates = internal::copy_point_coordinates(points, np);
  if (graph.number_of_points() != coordinates.size())
    throw std::invalid_argument("estimate_boundary_probabilities: graph has " +
                                std::to_string(graph.number_of_points()) + " points, range has " +
                                std::to_string(coordinates.size()));
  const Normal_vectors normals =
      internal::user_or_estimated_normals(points, coordinates, graph, np, execution);
  std::vector<Boundary_criteria> criteria =
      compute_boundary_criteria(coordinates, graph, normals, options, execution);
  std::size_t id = 0;
  for (const auto& item : points)
    put(probability_map, item,
        static_cast<typename boost::property_traits<ProbabilityMap>::value_type>(
            criteria[id++].probability));
  return criteria;
}

} // namespace holes3d

#endif // HOLES3D_ESTIMATE_BOUNDARY_PROBABILITIES_H
