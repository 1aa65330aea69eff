// The user's normals, read once through the normal property map, when the user gives some.
#ifndef HOLES3D_INTERNAL_USER_NORMALS_H
#define HOLES3D_INTERNAL_USER_NORMALS_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/core/types.h>
#include <holes3d/internal/named_parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <optional>
#include <type_traits>
#include <utility>

namespace holes3d::internal {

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

/// The user's normals in range order (see has_user_normals), or nothing.
template <class PointRange, class NamedParameters>
std::optional<Normal_vectors> copy_user_normals(const PointRange& points, const NamedParameters& np)
{
  if (!has_user_normals(points, np))
    return std::nullopt;
  using Helper = CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters>;
  const auto normal_map = Helper::get_normal_map(points, np);
  Normal_vectors normals;
  for (const auto& item : points) {
    const auto& n = get(normal_map, item);
    normals.push_back({CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())});
  }
  return normals;
}

/// The user's normals when there are some, else PCA normals of `graph`.
template <class PointRange, class NamedParameters>
Normal_vectors user_or_estimated_normals(const PointRange& points,
                                         const Point_coordinates& coordinates,
                                         const Neighborhood_graph& graph, const NamedParameters& np,
                                         Execution execution)
{
  std::optional<Normal_vectors> normals = copy_user_normals(points, np);
  return normals ? std::move(*normals) : estimate_normals(coordinates, graph, execution);
}

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_USER_NORMALS_H
