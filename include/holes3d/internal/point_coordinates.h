// Reading the user's points once, through the point property map, into contiguous doubles.
#ifndef HOLES3D_INTERNAL_POINT_COORDINATES_H
#define HOLES3D_INTERNAL_POINT_COORDINATES_H

#include <holes3d/core/types.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <iterator>
#include <type_traits>

namespace holes3d::internal {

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

/// Sequential_tag -> sequential; Parallel_tag (and Parallel_if_available_tag when TBB is linked)
/// -> parallel.
template <class ConcurrencyTag>
constexpr Execution execution_of()
{
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value ? Execution::parallel
                                                                        : Execution::sequential;
}

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_POINT_COORDINATES_H
