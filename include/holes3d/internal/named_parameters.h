// Reading named parameters: which ones a function takes (checked at compile time), the
// options they set, the user's points, normals and callback.
#ifndef HOLES3D_INTERNAL_NAMED_PARAMETERS_H
#define HOLES3D_INTERNAL_NAMED_PARAMETERS_H

#include <holes3d/core/detection_options.h>
#include <holes3d/core/stage_clock.h>
#include <holes3d/core/types.h>
#include <holes3d/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace holes3d::internal {

/// Whether every parameter of the chain `Impl` has one of the tags `Accepted` (the empty
/// chain, CGAL's all_default, always does).
template <class Impl, class... Accepted>
struct Takes_only;
template <class T, class Tag, class... Accepted>
struct Takes_only<CGAL::internal_np::Named_params_impl<T, Tag, CGAL::internal_np::No_property>,
                  Accepted...>
    : std::bool_constant<std::is_same_v<Tag, CGAL::internal_np::all_default_t> ||
                         (std::is_same_v<Tag, Accepted> || ...)>
{
};
template <class T, class Tag, class Base, class... Accepted>
struct Takes_only<CGAL::internal_np::Named_params_impl<T, Tag, Base>, Accepted...>
    : std::bool_constant<(std::is_same_v<Tag, Accepted> || ...) &&
                         Takes_only<typename Base::base, Accepted...>::value>
{
};

template <class NamedParameters, class... Accepted>
constexpr bool takes_only = Takes_only<typename NamedParameters::base, Accepted...>::value;

template <class NamedParameters, class Tag>
constexpr bool has_parameter = !CGAL::parameters::is_default_parameter<NamedParameters, Tag>::value;

/// The rule every entry point states with its own list of tags.
#define HOLES3D_CHECK_NAMED_PARAMETERS(NamedParameters, function, ...)                             \
  static_assert(                                                                                   \
      !::holes3d::internal::has_parameter<NamedParameters, CGAL::internal_np::geom_traits_t>,      \
      function ": geom_traits is not taken: holes3d decides with CGAL's exact "                    \
               "predicates (Epick) on the coordinates as doubles, whatever the kernel, "           \
               "and gives its results in the point type's kernel");                                \
  static_assert(::holes3d::internal::takes_only<NamedParameters, __VA_ARGS__>,                     \
                function ": a named parameter it does not take (see the named-parameter table "    \
                         "in its documentation); it would be ignored")

/// A count (k) given as any integer type, checked.
template <class Value>
std::size_t positive_count(const Value& value, const char* function, const char* name)
{
  static_assert(std::is_integral_v<Value>, "number_of_neighbors must be an integer");
  if (value < 1)
    throw std::invalid_argument(std::string(function) + ": " + name + " must be at least 1, got " +
                                std::to_string(value));
  return static_cast<std::size_t>(value);
}

/// `base` (or the detection_options parameter) with what neighbor_radius,
/// number_of_neighbors, boundary_threshold and detection_method set.
template <class NamedParameters>
Detection_options detection_options_from(const NamedParameters& np, const Detection_options& base,
                                         const char* function)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Detection_options options =
      choose_parameter(get_parameter(np, holes3d::internal_np::detection_options), base);
  options.neighborhood.epsilon = static_cast<double>(choose_parameter(
      get_parameter(np, CGAL::internal_np::neighbor_radius), options.neighborhood.epsilon));
  options.neighborhood.k =
      positive_count(choose_parameter(get_parameter(np, holes3d::internal_np::number_of_neighbors),
                                      options.neighborhood.k),
                     function, "number_of_neighbors");
  options.threshold = static_cast<double>(choose_parameter(
      get_parameter(np, holes3d::internal_np::boundary_threshold), options.threshold));
  options.method =
      choose_parameter(get_parameter(np, holes3d::internal_np::detection_method), options.method);
  return options;
}

/// The `callback` parameter (CGAL's convention: `bool(double fraction)`, false to cancel) as
/// the pipeline's progress callback; none when it is not given.
template <class NamedParameters>
Progress_callback progress_from(const NamedParameters& np)
{
  const std::function<bool(double)> callback = CGAL::parameters::choose_parameter(
      CGAL::parameters::get_parameter(np, CGAL::internal_np::callback),
      std::function<bool(double)>());
  if (!callback)
    return {};
  return [callback](const std::string&, double fraction) { return callback(fraction); };
}

/// The points read once through the point map into contiguous doubles.
template <class PointRange, class NamedParameters>
Point_coordinates copy_point_coordinates(const PointRange& points, const NamedParameters& np)
{
  using Helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  const auto point_map = Helper::get_const_point_map(points, np);
  Point_coordinates coordinates;
  coordinates.reserve(static_cast<std::size_t>(std::distance(points.begin(), points.end())));
  for (const auto& item : points) {
    const auto& p = get(point_map, item);
    coordinates.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  return coordinates;
}

/// Writes Pi of `criteria` (one per element of `points`) into the boundary_probability_map
/// parameter, when there is one.
template <class PointRange, class Criteria, class NamedParameters>
void put_probabilities(const PointRange& points, const Criteria& criteria,
                       const NamedParameters& np)
{
  if constexpr (has_parameter<NamedParameters, holes3d::internal_np::boundary_probability_map_t>) {
    auto map = CGAL::parameters::get_parameter(np, holes3d::internal_np::boundary_probability_map);
    using Value = typename boost::property_traits<decltype(map)>::value_type;
    static_assert(std::is_floating_point<Value>::value,
                  "boundary_probability_map must have a floating-point value");
    std::size_t id = 0;
    for (const auto& item : points)
      put(map, item, static_cast<Value>(criteria[id++].probability));
  }
}

/// Sequential_tag -> sequential; Parallel_tag (and Parallel_if_available_tag when TBB is linked)
/// -> parallel.
template <class ConcurrencyTag>
constexpr Execution execution_of()
{
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value ? Execution::parallel
                                                                        : Execution::sequential;
}

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_NAMED_PARAMETERS_H
