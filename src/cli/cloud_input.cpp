#include "cloud_input.h"

#include "average_spacing.h"
#include "budget.h"
#include "graph_estimate.h"

#include "arguments.h"

#include <holes3d/io/read_point_cloud.h>

#include <cmath>
#include <cstdio>
#include <iostream>

namespace holes3d::cli {

namespace {

std::string number(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

void require_three_points(const Point_coordinates& points, const std::string& path)
{
  if (points.size() < 3)
    throw Input_error(path, "only " + std::to_string(points.size()) +
                                (points.size() == 1 ? " point" : " points") +
                                "; at least 3 are needed");
}

} // namespace

Point_coordinates read_cloud(const std::string& path)
{
  Point_coordinates points = read_points(path);
  require_three_points(points, path);
  return points;
}

Point_cloud read_cloud_with_normals(const std::string& path)
{
  Point_cloud cloud = read_point_cloud(path);
  require_three_points(cloud.points, path);
  return cloud;
}

void check_graph_size(const Point_coordinates& points, const std::string& path,
                      const Neighborhood_options& options, Execution execution)
{
  const auto default_radius = [&] {
    return options.epsilon_factor * average_spacing(points, execution);
  };
  const double used = options.epsilon > 0 ? options.epsilon : default_radius();
  if (!(used > 0))
    throw Input_error(path, "the average spacing is 0 (each point coincides with its 6 nearest "
                            "neighbours); pass --radius");
  const Graph_sampler sampler(points, options.k, used, execution);
  const double n = static_cast<double>(points.size());
  Budget budget = default_budget();
  budget.used = resident_bytes();
  check_budget(sampler, n, used, options.epsilon == 0, options.k, budget, default_radius);
  guard_memory(budget);

  // The scale's other end: a radius below the nearest-neighbour distances is a slip of units,
  // and the loops built on a complex without edges would be noise.
  const Size_estimate estimate = sampler.at(used);
  const std::string what = options.epsilon > 0 ? "--radius " + number(used)
                                               : "the default radius (about " + number(used) + ")";
  const auto default_advice = [&] {
    const double radius = options.epsilon > 0 ? default_radius() : 0;
    return radius > 0 ? "; the default radius would be about " + number(radius) : std::string();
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
}

} // namespace holes3d::cli
