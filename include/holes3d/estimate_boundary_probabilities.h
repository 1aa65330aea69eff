// The boundary probability of every point (ALGORITHMS.md sections 2 and 4) in the CGAL idiom:
// a point range read through property maps, a concurrency tag, named parameters.
#ifndef HOLES3D_ESTIMATE_BOUNDARY_PROBABILITIES_H
#define HOLES3D_ESTIMATE_BOUNDARY_PROBABILITIES_H

#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/internal/point_coordinates.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace holes3d {

namespace internal {

template <class Range, class = void>
struct Has_normal_map_member : std::false_type
{
};
template <class Range>
struct Has_normal_map_member<Range,
                             std::void_t<decltype(std::declval<const Range&>().has_normal_map())>>
    : std::true_type
{
};

/// Whether the user gives normals: an explicit `normal_map` parameter, or a range that holds a
/// normal map it can vouch for. CGAL's helper for CGAL::Point_set_3 claims a normal map always
/// exists, but without add_normal_map() it is invalid: ask the point set at run time.
template <class PointRange, class NamedParameters>
bool has_user_normals(const PointRange& points, const NamedParameters&)
{
  if constexpr (!CGAL::parameters::is_default_parameter<NamedParameters,
                                                        CGAL::internal_np::normal_t>::value)
    return true;
  else if constexpr (Has_normal_map_member<PointRange>::value)
    return points.has_normal_map();
  else
    return false;
}

/// The user's normals when there are some (see has_user_normals), else PCA normals of `graph`.
template <class PointRange, class NamedParameters>
Normal_vectors user_or_estimated_normals(const PointRange& points,
                                         const Point_coordinates& coordinates,
                                         const Neighborhood_graph& graph, const NamedParameters& np,
                                         Execution execution)
{
  if (!has_user_normals(points, np))
    return estimate_normals(coordinates, graph, execution);
  using Helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  const auto normal_map = Helper::get_normal_map(points, np);
  Normal_vectors normals;
  normals.reserve(coordinates.size());
  for (const auto& item : points) {
    const auto& n = get(normal_map, item);
    normals.push_back({CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())});
  }
  return normals;
}

} // namespace internal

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
