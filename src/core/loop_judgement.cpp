#include "loop_judgement.h"

#include "hole_axis.h"
#include "parallel_for.h"

#include <holes3d/internal/disjoint_sets.h>
#include <holes3d/internal/vector_3.h>

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace holes3d::internal {

namespace {

std::vector<Point_id> rotate_to_shortest_closing_step(std::vector<Point_id> loop,
                                                      const Point_coordinates& points)
{
  const std::size_t m = loop.size();
  std::size_t best = 0;
  double shortest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m; ++i) {
    const double d = squared_distance(points[loop[i]], points[loop[(i + 1) % m]]);
    if (d < shortest) {
      shortest = d;
      best = (i + 1) % m;
    }
  }
  std::rotate(loop.begin(), loop.begin() + static_cast<std::ptrdiff_t>(best), loop.end());
  return loop;
}

} // namespace

Loop_judge::Loop_judge(const Point_coordinates& points, const Neighborhood_graph& graph,
                       const std::vector<Boundary_criteria>& criteria,
                       const Normal_vectors& normals, double spacing, double epsilon,
                       double irregularity, const Detection_options& options, Execution execution)
    : points_(points), graph_(graph), criteria_(criteria), normals_(normals), spacing_(spacing),
      epsilon_(epsilon), irregularity_(irregularity), options_(options), execution_(execution),
      marks_([n = points.size()] { return Point_marks(n); })
{
  probabilities_.reserve(criteria.size());
  for (const Boundary_criteria& c : criteria)
    probabilities_.push_back(c.probability);
}

Loop_boundary Loop_judge::measure(const std::vector<Point_id>& loop)
{
  return measure(loop, options_.patch_rule);
}

Loop_boundary Loop_judge::measure(const std::vector<Point_id>& loop, Patch_rule rule)
{
  return std::move(measure(std::vector<std::vector<Point_id>>{loop}, rule).front());
}

std::vector<Loop_boundary> Loop_judge::measure(const std::vector<std::vector<Point_id>>& loops)
{
  return measure(loops, options_.patch_rule);
}

std::vector<Loop_boundary> Loop_judge::measure(const std::vector<std::vector<Point_id>>& loops,
                                               Patch_rule rule)
{
  // A sequence not measured before gets its slots here, one thread fills them below.
  struct Unmeasured
  {
    const std::vector<Point_id>* loop;
    Loop_metrics* metrics;
    std::optional<Vector_3>* sight; // null: known, or not needed
    const std::optional<Vector_3>* known_sight;
  };
  std::vector<std::vector<Point_id>> rotated;
  std::vector<const Loop_metrics*> metrics_of;
  std::vector<Unmeasured> unmeasured;
  std::vector<decltype(metrics_)::iterator> new_metrics;
  std::vector<decltype(sights_)::iterator> new_sights;
  for (const std::vector<Point_id>& loop : loops)
    for (Point_id p : loop)
      if (p >= points_.size())
        throw std::invalid_argument("Loop_judge::measure: loop vertex " + std::to_string(p) +
                                    " is not a point id (" + std::to_string(points_.size()) +
                                    " points)");
  for (const std::vector<Point_id>& loop : loops) {
    rotated.push_back(rotate_to_shortest_closing_step(loop, points_));
    const auto [metrics, is_new] = metrics_.try_emplace({rotated.back(), rule});
    metrics_of.push_back(&metrics->second);
    if (!is_new)
      continue;
    new_metrics.push_back(metrics);
    Unmeasured u{&metrics->first.first, &metrics->second, nullptr, nullptr};
    if (rule == Patch_rule::facing && rotated.back().size() >= 3) {
      const auto [sight, sight_is_new] = sights_.try_emplace(rotated.back());
      if (sight_is_new) {
        new_sights.push_back(sight);
        u.sight = &sight->second;
      }
      u.known_sight = &sight->second;
    }
    unmeasured.push_back(u);
  }
  // The longest first: a surface's outer border walks all of it while the rest run beside it.
  std::stable_sort(
      unmeasured.begin(), unmeasured.end(),
      [](const Unmeasured& a, const Unmeasured& b) { return a.loop->size() > b.loop->size(); });
  try {
    parallel_for(
        unmeasured.size(), execution_,
        [&](std::size_t i) {
          const Unmeasured& u = unmeasured[i];
          Point_marks& marks = marks_.local();
          Patch_limits limits;
          if (rule == Patch_rule::facing) {
            limits.normals = &normals_;
            if (u.sight)
              *u.sight = hole_axis(points_, graph_, normals_, *u.loop,
                                   options_.hole_classification.angle_degrees, marks);
            if (u.known_sight)
              limits.facing_axis = *u.known_sight;
          }
          *u.metrics = measure_loop(points_, graph_, probabilities_, *u.loop, spacing_,
                                    2 * epsilon_, marks, limits);
        },
        Body_lengths::uneven);
  } catch (...) {
    // Nothing half measured is kept.
    for (auto metrics : new_metrics)
      metrics_.erase(metrics);
    for (auto sight : new_sights)
      sights_.erase(sight);
    throw;
  }

  std::vector<Loop_boundary> measured;
  measured.reserve(loops.size());
  for (std::size_t i = 0; i < loops.size(); ++i)
    measured.push_back(Loop_boundary{std::move(rotated[i]), *metrics_of[i]});
  return measured;
}

std::optional<Vector_3> Loop_judge::sight(const std::vector<Point_id>& loop)
{
  const auto [known, is_new] = sights_.try_emplace(loop);
  if (is_new)
    known->second = hole_axis(points_, graph_, normals_, loop,
                              options_.hole_classification.angle_degrees, marks_.local());
  return known->second;
}

void Loop_judge::judge_sole_borders(std::vector<Detected_loop>& loops)
{
  if (options_.patch_rule != Patch_rule::facing)
    return;
  // The boundary each loop was judged by: the boundary-graph loop, else its minimal 1-cycle.
  const auto judged = [](Detected_loop& loop) -> Loop_boundary& {
    return loop.search ? *loop.search : *loop.minimal;
  };
  Disjoint_sets<Point_id> surfaces(points_.size());
  for (std::size_t p = 0; p < points_.size(); ++p)
    for (Point_id q : graph_.neighbors(static_cast<Point_id>(p)))
      surfaces.unite(static_cast<Point_id>(p), q);
  std::vector<Point_id> surface_of(loops.size());
  std::vector<std::size_t> borders(points_.size(), 0);
  for (std::size_t i = 0; i < loops.size(); ++i) {
    surface_of[i] = surfaces.find(judged(loops[i]).vertices.front());
    if (!loops[i].rimless)
      ++borders[surface_of[i]];
  }
  for (std::size_t i = 0; i < loops.size(); ++i) {
    Detected_loop& loop = loops[i];
    if (!loop.is_hole() || loop.rimless || borders[surface_of[i]] != 1)
      continue;
    Loop_boundary projected = measure(judged(loop).vertices, Patch_rule::projection);
    if (judge(projected.metrics, local_spacing(projected.vertices)) != Loop_verdict::outer)
      continue;
    loop.type = Loop_type::outer;
    judged(loop) = std::move(projected);
  }
}

double Loop_judge::local_spacing(const std::vector<Point_id>& loop) const
{
  double sum = 0;
  for (Point_id p : loop)
    sum += criteria_[p].mean_distance;
  return loop.empty() ? 0.0 : sum / double(loop.size());
}

Loop_verdict Loop_judge::judge(const Loop_metrics& metrics, double spacing_here) const
{
  // A border around data encloses at least a strip of data half a spacing wide (its length x
  // spacing / 4: thinner than the sampling resolves); a zigzag across a rim band or a noise
  // cycle encloses next to nothing, and its one or two interior points fill that.
  const bool encloses_area = 4 * metrics.area >= metrics.length * spacing_here;
  if (encloses_area &&
      (metrics.interior_occupancy > options_.outer_occupancy || metrics.data_side > 0.5))
    return Loop_verdict::outer;
  // A sliver, or a gap of the sampling itself: random sampling leaves empty circles of about
  // one r_p, a mesh's vertices none; how wide they get grows with the irregularity.
  if (metrics.empty_radius < options_.min_hole_radius_factor * irregularity_ * spacing_here)
    return Loop_verdict::no_gap;
  return Loop_verdict::hole;
}

} // namespace holes3d::internal
