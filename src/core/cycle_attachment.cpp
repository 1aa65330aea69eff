#include "cycle_attachment.h"

#include <holes3d/internal/plane_projection.h>
#include <holes3d/internal/winding.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace holes3d::internal {

namespace {

constexpr std::int32_t no_loop = -1;

/// The fraction of `cycle`'s vertices on `loop_at == index` or next to such a point.
double fraction_near(const std::vector<Point_id>& cycle, const Neighborhood_graph& graph,
                     const std::vector<std::int32_t>& loop_at, std::int32_t index)
{
  std::size_t near = 0;
  for (Point_id p : cycle) {
    bool found = loop_at[p] == index;
    for (Point_id q : graph.neighbors(p))
      found = found || loop_at[q] == index;
    near += found;
  }
  return cycle.empty() ? 0 : double(near) / double(cycle.size());
}

/// Whether `loop` is a hole with a boundary-graph loop whose axis `cycle` winds once around
/// without leaving its radius plus `margin` (winds_around_axis).
bool winds_around_hole(const std::vector<Point_id>& cycle, const Detected_loop& loop,
                       const Point_coordinates& points, double margin)
{
  return loop.is_hole() && loop.search &&
         winds_around_axis(cycle, loop.search->vertices, points, margin);
}

/// The loop `cycle` belongs to, or no_loop.
std::int32_t loop_of_cycle(const Topological_boundary& cycle,
                           const std::vector<Detected_loop>& loops,
                           const std::vector<std::int32_t>& loop_at,
                           const Point_coordinates& points, const Neighborhood_graph& graph,
                           double margin)
{
  double best_fraction = 0.5;
  std::int32_t match = no_loop;
  for (std::size_t h = 0; h < loops.size(); ++h) {
    const double fraction =
        fraction_near(cycle.minimal, graph, loop_at, static_cast<std::int32_t>(h));
    if (fraction > best_fraction) {
      best_fraction = fraction;
      match = static_cast<std::int32_t>(h);
    }
  }
  for (std::size_t h = 0; h < loops.size() && match == no_loop; ++h)
    if (winds_around_hole(cycle.minimal, loops[h], points, margin))
      match = static_cast<std::int32_t>(h);
  return match;
}

/// Whether `cycle` winds once around the axis of one of the holes, however far out it runs: a
/// rimless cycle that does takes its empty circle from that hole (the shortest way round a
/// tilted torus's hole runs over its top, outside the rim), it is no hole of its own.
bool winds_around_a_hole(const std::vector<Point_id>& cycle,
                         const std::vector<Detected_loop>& loops, const Point_coordinates& points)
{
  return std::any_of(loops.begin(), loops.end(), [&](const Detected_loop& loop) {
    return winds_around_hole(cycle, loop, points, std::numeric_limits<double>::infinity());
  });
}

} // namespace

bool winds_around_axis(const std::vector<Point_id>& cycle, const std::vector<Point_id>& loop,
                       const Point_coordinates& points, double margin)
{
  const Plane_frame frame = fit_plane(points, loop);
  double radius = 0;
  for (Point_id p : loop) {
    const Point_2 q = frame.project(points[p]);
    radius = std::max(radius, std::hypot(q.x(), q.y()));
  }
  for (Point_id p : cycle) {
    const Point_2 a = frame.project(points[p]);
    if (std::hypot(a.x(), a.y()) > radius + margin)
      return false;
  }
  const double turns = turns_around_axis(
      cycle.size(), [&](std::size_t i) -> const Vector_3& { return points[cycle[i]]; },
      frame.origin, frame.normal);
  return std::lround(std::abs(turns)) == 1;
}

std::size_t count_candidates(const std::vector<Point_id>& loop,
                             const Boundary_candidates& candidates)
{
  std::size_t count = 0;
  for (Point_id p : loop)
    count += candidates.is_candidate[p];
  return count;
}

void attach_cycles(std::vector<Detected_loop>& loops,
                   const std::vector<Topological_boundary>& cycles, const Point_coordinates& points,
                   const Neighborhood_graph& graph, const Boundary_candidates& candidates,
                   const Detection_options& options, Loop_judge& judge,
                   const Boundary_components& components,
                   std::vector<std::vector<Point_id>>& notches)
{
  // Measured together, in parallel (the judge keeps the results): a cycle on an outer border,
  // or on a loop that has its 1-cycles already, is measured for nothing.
  std::vector<std::vector<Point_id>> boundaries;
  for (const Topological_boundary& cycle : cycles) {
    boundaries.push_back(cycle.minimal);
    boundaries.push_back(cycle.constricted);
  }
  judge.measure(boundaries);
  std::vector<std::int32_t> loop_at(points.size(), no_loop);
  for (std::size_t h = 0; h < loops.size(); ++h)
    for (Point_id p : loops[h].search->vertices)
      loop_at[p] = static_cast<std::int32_t>(h);
  for (const Topological_boundary& cycle : cycles) {
    const std::int32_t match =
        loop_of_cycle(cycle, loops, loop_at, points, graph, judge.axis_margin());
    if (match != no_loop) {
      Detected_loop& loop = loops[static_cast<std::size_t>(match)];
      if (!loop.minimal && loop.is_hole()) {
        loop.minimal = judge.measure(cycle.minimal);
        loop.constricted = judge.measure(cycle.constricted);
      }
      continue;
    }
    Detected_loop hole;
    hole.minimal = judge.measure(cycle.minimal);
    hole.constricted = judge.measure(cycle.constricted);
    const double spacing_here = judge.local_spacing(cycle.minimal);
    if (judge.judge(hole.minimal->metrics, spacing_here) != Loop_verdict::hole)
      continue;
    hole.rimless = 2 * count_candidates(cycle.constricted, candidates) < cycle.constricted.size();
    if (hole.rimless &&
        (hole.minimal->metrics.empty_radius < options.rimless_min_radius_factor * spacing_here ||
         winds_around_a_hole(cycle.minimal, loops, points)))
      continue;
    if (!hole.rimless && is_border_notch(cycle.constricted, components, options.notch_fraction)) {
      notches.push_back(cycle.constricted);
      continue;
    }
    for (Point_id p : cycle.minimal)
      loop_at[p] = static_cast<std::int32_t>(loops.size());
    loops.push_back(std::move(hole));
  }
}

std::vector<Detected_loop> loops_from_cycles(const std::vector<Topological_boundary>& cycles,
                                             Loop_judge& judge)
{
  std::vector<Detected_loop> loops;
  for (const Topological_boundary& cycle : cycles) {
    Detected_loop loop;
    loop.minimal = judge.measure(cycle.minimal);
    loop.constricted = judge.measure(cycle.constricted);
    const Loop_verdict verdict =
        judge.judge(loop.minimal->metrics, judge.local_spacing(cycle.minimal));
    if (verdict == Loop_verdict::no_gap)
      continue;
    loop.type = verdict == Loop_verdict::outer ? Loop_type::outer : Loop_type::unknown;
    loops.push_back(std::move(loop));
  }
  return loops;
}

} // namespace holes3d::internal
