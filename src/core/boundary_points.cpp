#include "boundary_points.h"

#include <holes3d/internal/vector_3.h>

#include <algorithm>
#include <limits>

namespace holes3d::internal {

void order_loops(std::vector<Detected_loop>& loops, const Spatial_order* order)
{
  const auto smallest_id = [order](const Detected_loop& loop) {
    Point_id smallest = std::numeric_limits<Point_id>::max();
    for (Point_id p : loop.boundary().vertices)
      smallest = std::min(smallest, order ? order->original(p) : p);
    return smallest;
  };
  std::sort(loops.begin(), loops.end(), [&](const Detected_loop& a, const Detected_loop& b) {
    return smallest_id(a) < smallest_id(b);
  });
}

std::vector<std::int32_t> loop_of_each_point(const std::vector<Detected_loop>& loops,
                                             std::size_t number_of_points)
{
  std::vector<std::int32_t> loop_of_point(number_of_points, -1);
  for (std::size_t h = 0; h < loops.size(); ++h)
    for (Point_id p : loops[h].boundary().vertices)
      if (loop_of_point[p] == -1)
        loop_of_point[p] = static_cast<std::int32_t>(h);
  return loop_of_point;
}

std::vector<Point_id>
reported_boundary_points(const std::vector<Detected_loop>& loops,
                         const std::vector<std::vector<Point_id>>& open_chains,
                         const Point_coordinates& points, const Neighborhood_graph& graph,
                         const Boundary_candidates& candidates, double band_width,
                         const std::vector<std::uint8_t>& linkable, double link)
{
  const std::size_t n = points.size();
  std::vector<char> on_loop(n, 0);
  for (const Detected_loop& loop : loops) {
    if (!loop.rimless)
      for (Point_id p : loop.boundary().vertices)
        on_loop[p] = 1;
    if (loop.search)
      for (Point_id p : loop.search->vertices)
        on_loop[p] = 1;
  }
  for (const std::vector<Point_id>& chain : open_chains)
    for (Point_id p : chain)
      on_loop[p] = 1;
  std::vector<char> band = on_loop;
  for (std::size_t p = 0; p < n; ++p)
    if (on_loop[p])
      for (Point_id q : graph.neighbors(static_cast<Point_id>(p)))
        if (candidates.is_candidate[q] && distance(points[p], points[q]) <= band_width)
          band[q] = 1;
  if (!linkable.empty()) {
    std::vector<Point_id> queue;
    for (std::size_t p = 0; p < n; ++p)
      if (band[p])
        queue.push_back(static_cast<Point_id>(p));
    for (std::size_t head = 0; head < queue.size(); ++head)
      for (Point_id q : graph.neighbors(queue[head]))
        if (!band[q] && linkable[q] && distance(points[queue[head]], points[q]) <= link) {
          band[q] = 1;
          queue.push_back(q);
        }
  }
  std::vector<Point_id> result;
  for (std::size_t p = 0; p < n; ++p)
    if (band[p])
      result.push_back(static_cast<Point_id>(p));
  return result;
}

} // namespace holes3d::internal
