#include <holes3d/core/spatial_order.h>

#include "parallel_for.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace holes3d {

Spatial_order::Spatial_order(const Point_coordinates& points, Execution execution)
{
  if (points.size() > std::size_t(std::numeric_limits<Point_id>::max()))
    throw std::invalid_argument("Spatial_order: too many points for 32-bit ids");
  // Sorting by position needs an order among the positions: NaN has none.
  for (std::size_t p = 0; p < points.size(); ++p)
    for (double c : points[p])
      if (!std::isfinite(c))
        throw std::invalid_argument("Spatial_order: point " + std::to_string(p) +
                                    " has a coordinate that is NaN or infinite");
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_3 = Kernel::Point_3;
  using Point_map = CGAL::Pointer_property_map<Point_3>::const_type;
  std::vector<Point_3> copies;
  copies.reserve(points.size());
  for (const auto& p : points)
    copies.emplace_back(p[0], p[1], p[2]);
  std::vector<std::size_t> order(points.size()); // the adapter's key type
  std::iota(order.begin(), order.end(), std::size_t(0));
  // hilbert_sort leaves the points of a cell that all fall in one of its octants in the order
  // it got them: sorted by position first, the order is the same whatever the caller's.
  internal::parallel_sort(
      order.begin(), order.end(),
      [&points](std::size_t a, std::size_t b) {
        return std::tie(points[a], a) < std::tie(points[b], b);
      },
      execution);
  // CGAL's sort reads the first point of the range: an empty one has none.
  if (points.size() > 1)
    CGAL::hilbert_sort(
        order.begin(), order.end(),
        CGAL::Spatial_sort_traits_adapter_3<Kernel, Point_map>(Point_map(copies.data())),
        CGAL::Hilbert_sort_middle_policy());
  original_.assign(order.begin(), order.end());
}

} // namespace holes3d
