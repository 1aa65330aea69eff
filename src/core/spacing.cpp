#include <holes3d/core/spacing.h>

#include <holes3d/internal/median.h>
#include <holes3d/internal/vector_3.h>

#include "parallel_for.h"

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace holes3d {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point_3 = Kernel::Point_3;

std::vector<Point_3> to_cgal_points(const Point_coordinates& points, const char* function)
{
  if (points.size() < 2)
    throw std::invalid_argument(std::string(function) + ": needs at least 2 points, got " +
                                std::to_string(points.size()));
  std::vector<Point_3> cgal_points;
  cgal_points.reserve(points.size());
  for (const auto& p : points)
    cgal_points.emplace_back(p[0], p[1], p[2]);
  return cgal_points;
}

} // namespace

double median_nearest_neighbor_spacing(const Point_coordinates& points)
{
  using Neighbor_search = CGAL::Orthogonal_k_neighbor_search<CGAL::Search_traits_3<Kernel>>;
  const std::vector<Point_3> cloud = to_cgal_points(points, "median_nearest_neighbor_spacing");
  const Neighbor_search::Tree tree(cloud.begin(), cloud.end());
  std::vector<double> nearest;
  nearest.reserve(points.size());
  // The two nearest are the point itself and its nearest other point (either order when
  // duplicates tie at 0): the farther of the two is the distance sought.
  for (const Point_3& p : cloud) {
    const Neighbor_search search(tree, p, 2);
    double farthest = 0;
    for (const auto& neighbor : search)
      farthest = std::max(farthest, neighbor.second);
    nearest.push_back(std::sqrt(farthest));
  }
  return internal::median(std::move(nearest));
}

double sampling_irregularity(const Point_coordinates& points, const Neighborhood_graph& graph,
                             Execution execution)
{
  if (graph.number_of_points() != points.size())
    throw std::invalid_argument("sampling_irregularity: a graph on " +
                                std::to_string(graph.number_of_points()) + " points for " +
                                std::to_string(points.size()));
  const std::size_t n = points.size();
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  internal::parallel_for(n, execution, [&](std::size_t p) {
    for (Point_id q : graph.neighbors(static_cast<Point_id>(p)))
      nearest[p] = std::min(nearest[p], internal::distance(points[p], points[q]));
  });
  // Each nearest distance against the mean of its neighbours' own: a density that changes
  // across the cloud (a grazing view, a gradient) is no irregularity of the sampling.
  std::vector<double> ratio(n, -1);
  internal::parallel_for(n, execution, [&](std::size_t p) {
    if (!std::isfinite(nearest[p]))
      return;
    const Id_range<Point_id> row = graph.neighbors(static_cast<Point_id>(p));
    double around = 0;
    for (Point_id q : row)
      around += nearest[q];
    if (around > 0)
      ratio[p] = nearest[p] * double(row.size()) / around;
  });
  double sum = 0, squares = 0;
  std::size_t count = 0;
  for (double r : ratio)
    if (r >= 0) {
      sum += r;
      squares += r * r;
      ++count;
    }
  if (count == 0 || sum == 0)
    return 0;
  const double mean = sum / double(count);
  return std::sqrt(std::max(0.0, squares / double(count) - mean * mean)) / mean;
}

} // namespace holes3d
