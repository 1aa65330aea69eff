// The whole method in one call (ALGORITHMS.md sections 0-7) in the CGAL idiom: a point range
// read through property maps, a concurrency tag, named parameters; a report value back.
#ifndef HOLES3D_DETECT_HOLES_H
#define HOLES3D_DETECT_HOLES_H

#include <holes3d/core/hole_detection.h>
#include <holes3d/internal/point_coordinates.h>
#include <holes3d/internal/user_normals.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <optional>
#include <type_traits>

namespace holes3d {

namespace internal_np {
/// The tag of holes3d::parameters::boundary_probability_map.
enum boundary_probability_map_t { boundary_probability_map };
} // namespace internal_np

namespace parameters {

/// Named parameter: a writable property map, keyed by the range's value type, that receives the
/// boundary probability Pi of every point.
template <class ProbabilityMap>
CGAL::Named_function_parameters<ProbabilityMap, internal_np::boundary_probability_map_t>
boundary_probability_map(const ProbabilityMap& map)
{
  return {map};
}

/// The same, appended to other named parameters: CGAL's own parameters have no member for it
/// (`boundary_probability_map(map, CGAL::parameters::normal_map(normals))`).
template <class ProbabilityMap, class T, class Tag, class Base>
CGAL::Named_function_parameters<ProbabilityMap, internal_np::boundary_probability_map_t,
                                CGAL::Named_function_parameters<T, Tag, Base>>
boundary_probability_map(const ProbabilityMap& map,
                         const CGAL::Named_function_parameters<T, Tag, Base>& others)
{
  return {map, others};
}

} // namespace parameters

/// What detect_holes found, and with what.
struct Hole_report
{
  /// Every parameter used: the caller's, with the radius and k the data gave
  /// (neighborhood.epsilon and neighborhood.k as in detection.scale).
  Detection_options parameters;
  /// Whether the normals came from the user (a normal map) or were estimated.
  bool user_normals = false;
  /// The holes (types, boundaries, metrics, classification details), beta's, per-point results,
  /// timings and warnings.
  Detection detection;
};

/// Finds the holes of `points`, their boundaries, and whether each is a surface hole, a
/// physical hole or the outer border of the scan.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
///         `CGAL::Parallel_if_available_tag`; every tag gives the same result.
/// \param points a random-access range; ids in the report are positions in it.
/// \param parameters the method's options; the defaults are the measured ones (doc/design.md).
/// \param np optional named parameters:
///   - `point_map`: the position of an element; default the identity on the value type (and
///     the point map of a `CGAL::Point_set_3`).
///   - `normal_map`: the user's normals (any non-zero length, orientation ignored), used
///     instead of estimated ones. Default: none — a `CGAL::Point_set_3` uses its own normal map
///     when it has one (`has_normal_map()`), other ranges get PCA normals.
///   - `holes3d::parameters::boundary_probability_map`: receives Pi per point.
/// Any kernel whose coordinates convert with `CGAL::to_double` works.
/// \throws std::invalid_argument for fewer than 2 points, invalid options, or a user normal that
///         is zero or not finite.
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Hole_report detect_holes(const PointRange& points, const Detection_options& parameters = {},
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  constexpr Execution execution = internal::execution_of<ConcurrencyTag>();
  const Point_coordinates coordinates = internal::copy_point_coordinates(points, np);
  const std::optional<Normal_vectors> normals = internal::copy_user_normals(points, np);

  Hole_report report;
  report.detection = detect_holes_in_coordinates(coordinates, parameters,
                                                 normals ? &*normals : nullptr, execution);
  report.user_normals = normals.has_value();
  report.parameters = parameters;
  report.parameters.neighborhood.epsilon = report.detection.scale.epsilon;
  report.parameters.neighborhood.k = report.detection.scale.k;

  if constexpr (!CGAL::parameters::is_default_parameter<
                    NamedParameters, internal_np::boundary_probability_map_t>::value) {
    auto probability_map =
        CGAL::parameters::get_parameter(np, internal_np::boundary_probability_map);
    using Value = typename boost::property_traits<decltype(probability_map)>::value_type;
    static_assert(std::is_floating_point<Value>::value,
                  "detect_holes: boundary_probability_map must have a floating-point value");
    std::size_t id = 0;
    for (const auto& item : points)
      put(probability_map, item, static_cast<Value>(report.detection.criteria[id++].probability));
  }
  return report;
}

} // namespace holes3d

#endif // HOLES3D_DETECT_HOLES_H
