#include "detection_warnings.h"

#include <holes3d/internal/vector_3.h>

#include <algorithm>
#include <iomanip>
#include <optional>
#include <sstream>

namespace holes3d::internal {

namespace {

std::string fixed(double value, int digits)
{
  std::ostringstream text;
  text << std::fixed << std::setprecision(digits) << value;
  return text.str();
}

std::string count_of(std::size_t count, const char* singular, const char* plural)
{
  return std::to_string(count) + " " + (count == 1 ? singular : plural);
}

} // namespace

std::vector<std::string> detection_warnings(const Detection& detection,
                                            const Point_coordinates& points,
                                            const Neighborhood_graph& graph,
                                            std::size_t broken_chains)
{
  const Detection_diagnostics& diagnostics = detection.diagnostics;
  std::vector<std::string> warnings;
  // The k nearest are always neighbours; a point none of them is within epsilon of has no
  // edge in the complex and no boundary criteria worth the name.
  std::size_t isolated = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const auto row = graph.neighbors(static_cast<Point_id>(p));
    isolated += std::none_of(row.begin(), row.end(), [&](Point_id q) {
      return distance(points[p], points[q]) <= diagnostics.scale.epsilon;
    });
  }
  if (isolated > 0)
    warnings.push_back(count_of(isolated, "point has", "points have") +
                       " no neighbour within the radius: isolated points lie on no loop");
  if (diagnostics.betti_0 && *diagnostics.betti_0 > 1)
    warnings.push_back("the cloud falls into " + std::to_string(*diagnostics.betti_0) +
                       " pieces at the radius: holes are found in each piece, none between them");
  if (broken_chains > 0)
    warnings.push_back(count_of(broken_chains, "boundary chain closes", "boundary chains close") +
                       " no loop (a broken border): reported as boundary points, not as holes");
  if (!detection.open_outer_borders.empty())
    warnings.push_back(count_of(detection.open_outer_borders.size(),
                                "open chain is reported as an outer border",
                                "open chains are reported as outer borders") +
                       " (a border that closes no loop; loops.txt lists them, type outer, after "
                       "the loops)");
  for (std::size_t h = 0; h < detection.loops.size(); ++h) {
    const Detected_loop& loop = detection.loops[h];
    if (!loop.boundary().metrics.closed)
      warnings.push_back("loop " + std::to_string(h) + ": its boundary is open (a step of " +
                         fixed(loop.boundary().metrics.longest_step, 4) +
                         " is longer than twice the radius)");
    if (loop.type == Loop_type::unknown)
      warnings.push_back("hole " + std::to_string(h) +
                         ": type unknown (its longest orthogonal and parallel chains hold " +
                         fixed(loop.classification.orthogonal_fraction, 2) + " and " +
                         fixed(loop.classification.parallel_fraction, 2) + " of its points)");
  }
  return warnings;
}

std::size_t count_broken_chains(const std::vector<std::vector<Point_id>>& open_chains,
                                const std::vector<Detected_loop>& loops,
                                const Boundary_components& components)
{
  std::vector<char> carries_loop(components.none() + 1, 0);
  for (const Detected_loop& loop : loops)
    for (const std::optional<Loop_boundary>* boundary : {&loop.search, &loop.minimal})
      if (*boundary)
        carries_loop[components.main_component((*boundary)->vertices)] = 1;
  std::size_t broken = 0;
  for (const std::vector<Point_id>& chain : open_chains)
    broken += !carries_loop[components.main_component(chain)];
  return broken;
}

} // namespace holes3d::internal
