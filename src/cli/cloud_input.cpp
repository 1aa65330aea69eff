#include "cloud_input.h"

#include "average_spacing.h"
#include "budget.h"
#include "graph_estimate.h"

#include <holes3d/io.h>

namespace holes3d::cli {

Point_coordinates read_cloud(const std::string& path)
{
  Point_coordinates points = read_points(path);
  if (points.size() < 3)
    throw Input_error(path, "only " + std::to_string(points.size()) +
                                (points.size() == 1 ? " point" : " points") +
                                "; at least 3 are needed");
  return points;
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
  check_budget(sampler, static_cast<double>(points.size()), used, options.epsilon == 0, options.k,
               default_budget(), default_radius);
}

} // namespace holes3d::cli
