#include "cloud_input.h"
#include "short_number.h"

#include "arguments.h"
#include "budget.h"
#include "graph_estimate.h"

#include <holes3d/core/spatial_order.h>
#include <holes3d/io/read_point_cloud.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>

namespace holes3d::cli {

namespace {

// Distances come from squared coordinate differences: beyond about 1e154 they overflow, below
// about 1e-154 they vanish, and every radius, normal and loop built on them would be garbage.
void require_usable_cloud(const Point_coordinates& points, const std::string& path)
{
  if (points.size() < 3)
    throw Input_error(path, "only " + std::to_string(points.size()) +
                                (points.size() == 1 ? " point" : " points") +
                                "; at least 3 are needed");
  double extent = 0;
  for (std::size_t c = 0; c < 3; ++c) {
    const auto [low, high] =
        std::minmax_element(points.begin(), points.end(),
                            [c](const std::array<double, 3>& a, const std::array<double, 3>& b) {
                              return a[c] < b[c];
                            });
    extent = std::max(extent, (*high)[c] - (*low)[c]);
  }
  constexpr double largest = 1e150, smallest = 1e-150;
  if (!(extent <= largest))
    throw Input_error(path, "the coordinates span " + short_number(extent) +
                                ", more than 1e150: squared distances would overflow; scale the "
                                "cloud");
  if (extent > 0 && extent < smallest)
    throw Input_error(path, "the coordinates span only " + short_number(extent) +
                                ", less than 1e-150: squared distances would vanish; scale the "
                                "cloud");
}

} // namespace

Point_coordinates read_cloud(const std::string& path)
{
  Point_coordinates points = read_points(path);
  require_usable_cloud(points, path);
  return points;
}

Point_cloud read_cloud_with_normals(const std::string& path)
{
  Point_cloud cloud = read_point_cloud(path);
  require_usable_cloud(cloud.points, path);
  return cloud;
}

Nearest_neighbors checked_nearest_neighbors(const Point_coordinates& points,
                                            const std::string& path,
                                            const Neighborhood_options& options,
                                            Execution execution, Stage_clock& clock)
{
  clock.start("nearest", 0);
  const double n = static_cast<double>(points.size());
  const Budget budget = nearest_neighbors_budget(n, options.k);
  Nearest_neighbors nearest(points, options.k, execution, Point_order::spatial);
  clock.start("estimate", 0);
  const double default_radius = options.epsilon_factor * nearest.average_spacing();
  const double used = options.epsilon > 0 ? options.epsilon : default_radius;
  if (!(used > 0))
    throw Input_error(path, "the average spacing is 0 (each point coincides with its 6 nearest "
                            "neighbours); pass --radius");
  const Graph_sampler sampler(nearest, used, execution);
  check_budget(sampler, n, used, options.epsilon == 0, budget, default_radius);
  guard_memory(budget);

  // The scale's other end: a radius below the nearest-neighbour distances is a slip of units,
  // and the loops built on a complex without edges would be noise.
  const Size_estimate estimate = sampler.at(used);
  const std::string what = options.epsilon > 0
                               ? "--radius " + short_number(used)
                               : "the default radius (about " + short_number(used) + ")";
  const auto default_advice = [&] {
    return options.epsilon > 0 && default_radius > 0
               ? "; the default radius would be about " + short_number(default_radius)
               : std::string();
  };
  if (estimate.rips_edges < 0.5 * n)
    throw Usage_error(what + ": most points have no other point within it (an estimated " +
                      std::to_string(std::llround(estimate.rips_edges)) + " pairs for " +
                      std::to_string(points.size()) +
                      " points), so the complex would be isolated points" + default_advice());
  if (estimate.rips_edges >= 0.99 * n * (n - 1) / 2)
    std::cerr << "holes3d: warning: " << what
              << " spans the whole cloud: every pair of points is joined, so no hole can be "
                 "seen at this scale"
              << default_advice() << std::endl;
  clock.stop();
  return nearest;
}

Detection checked_detection(Point_coordinates& points, Normal_vectors* normals,
                            const std::string& path, const Detection_options& options,
                            Execution execution, Stage_clock& clock,
                            const Progress_callback& progress)
{
  clock.start("order", 0);
  const Spatial_order order(points, execution);
  points = order.arrange(points);
  if (normals)
    *normals = order.arrange(*normals);
  Detection detection = detect_holes_in_coordinates(
      checked_nearest_neighbors(points, path, options.neighborhood, execution, clock), options,
      normals, execution, progress, &order);
  points = order.restore(points);
  if (normals)
    *normals = order.restore(*normals);
  return detection;
}

} // namespace holes3d::cli
