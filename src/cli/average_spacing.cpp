#include "average_spacing.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/tags.h>

#include <vector>

namespace holes3d::cli {

double average_spacing(const Point_coordinates& points, Execution execution)
{
  using Point_3 = CGAL::Simple_cartesian<double>::Point_3;
  std::vector<Point_3> cgal_points;
  cgal_points.reserve(points.size());
  for (const auto& p : points)
    cgal_points.emplace_back(p[0], p[1], p[2]);
  constexpr unsigned int neighbors = 6;
  if (execution == Execution::parallel)
    return CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(cgal_points, neighbors);
  return CGAL::compute_average_spacing<CGAL::Sequential_tag>(cgal_points, neighbors);
}

} // namespace holes3d::cli
