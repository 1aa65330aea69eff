// Scores of a detection against ground truth (the holebench definitions, ../shared/eval/README.md).
#include <holes3d/tools/evaluation.h>

#include <holes3d/core/spacing.h>
#include <holes3d/internal/median.h>
#include <holes3d/internal/vector_3.h>
#include <holes3d/internal/winding.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace holes3d::tools {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point_3 = Kernel::Point_3;
using Search_traits = CGAL::Search_traits_3<Kernel>;
using Neighbor_search = CGAL::Orthogonal_k_neighbor_search<Search_traits>;
using Search_tree = Neighbor_search::Tree;
using Coordinates = std::array<double, 3>;
using internal::distance;
using internal::dot;
using internal::median;

constexpr double infinity = std::numeric_limits<double>::infinity();

Point_3 to_point(const Coordinates& p)
{
  return Point_3(p[0], p[1], p[2]);
}

/// A subset of the cloud, searched for the nearest point.
class Point_subset
{
public:
  Point_subset(const Point_coordinates& points, const std::vector<Point_id>& ids)
  {
    std::vector<Point_3> subset;
    subset.reserve(ids.size());
    for (Point_id id : ids)
      subset.push_back(to_point(points[id]));
    // CGAL's kd-tree dereferences the range even when it is empty.
    if (subset.empty())
      return;
    tree_.insert(subset.begin(), subset.end());
    tree_.build();
  }

  bool empty() const { return tree_.empty(); }

  /// Squared distance from `q` to the nearest point of the subset; infinite when empty.
  double squared_distance(const Coordinates& q) const
  {
    if (tree_.empty())
      return infinity;
    const Neighbor_search search(tree_, to_point(q), 1);
    return search.begin()->second;
  }

private:
  Search_tree tree_;
};

/// "Near" is strictly closer than the tolerance, widened by a relative 1e-9 so that points at
/// exactly the tolerance (grids) do not depend on rounding.
class Nearness
{
public:
  explicit Nearness(double tolerance)
      : squared_bound_(tolerance * (1 + 1e-9) * tolerance * (1 + 1e-9))
  {
  }
  bool near(double squared_distance) const { return squared_distance < squared_bound_; }

  /// Fraction of `queries` (point ids) near a point of `subset`; 0 for no queries.
  double fraction_near(const Point_coordinates& points, const std::vector<Point_id>& queries,
                       const Point_subset& subset) const
  {
    if (queries.empty())
      return 0;
    std::size_t count = 0;
    for (Point_id id : queries)
      count += near(subset.squared_distance(points[id])) ? 1 : 0;
    return static_cast<double>(count) / static_cast<double>(queries.size());
  }

private:
  double squared_bound_;
};

std::optional<double> ratio(std::size_t numerator, std::size_t denominator)
{
  if (denominator == 0)
    return std::nullopt;
  return static_cast<double>(numerator) / static_cast<double>(denominator);
}

std::optional<double> f1_score(const std::optional<double>& precision,
                               const std::optional<double>& recall)
{
  if (!precision || !recall)
    return std::nullopt;
  const double sum = *precision + *recall;
  return sum == 0 ? 0.0 : 2 * *precision * *recall / sum;
}

std::vector<Point_id> sorted_unique(std::vector<Point_id> ids)
{
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

/// How a loop winds around an axis: its winding number, the median distance of its points from
/// the axis and their median absolute offset along it.
struct Winding
{
  double turns = 0;
  double median_radius = 0;
  double median_axial = 0;
};

Winding winding_around(const std::vector<Coordinates>& loop, const Winding_match& match)
{
  const Coordinates axis = internal::normalized(match.axis);
  std::vector<double> radii, axials;
  for (const Coordinates& p : loop) {
    const Coordinates offset = {p[0] - match.center[0], p[1] - match.center[1],
                                p[2] - match.center[2]};
    const double axial = dot(offset, axis);
    const Coordinates radial = {offset[0] - axial * axis[0], offset[1] - axial * axis[1],
                                offset[2] - axial * axis[2]};
    radii.push_back(std::sqrt(dot(radial, radial)));
    axials.push_back(std::abs(axial));
  }
  const double turns = internal::turns_around_axis(
      loop.size(), [&](std::size_t i) -> const Coordinates& { return loop[i]; }, match.center,
      axis);
  return {turns, median(radii), median(axials)};
}

bool accepts(const Ground_truth_hole& hole, Loop_type predicted)
{
  if (hole.accept_types.empty())
    return predicted == hole.type;
  return std::find(hole.accept_types.begin(), hole.accept_types.end(), predicted) !=
         hole.accept_types.end();
}

bool is_hole(const Ground_truth_hole& hole)
{
  return (hole.type == Loop_type::surface || hole.type == Loop_type::physical) && !hole.optional;
}

void check_ids(const std::vector<Point_id>& ids, std::size_t count, const std::string& what)
{
  for (Point_id id : ids)
    if (id >= count)
      throw std::invalid_argument("evaluate_detection: " + what + " has point id " +
                                  std::to_string(id) + ", the cloud has " + std::to_string(count) +
                                  " points");
}

void check_inputs(const Point_coordinates& points, const Ground_truth& ground_truth,
                  const std::optional<std::vector<Point_id>>& boundary,
                  const std::optional<std::vector<Scored_loop>>& loops,
                  const Evaluation_options& options)
{
  if (!boundary && !loops)
    throw std::invalid_argument("evaluate_detection: neither a boundary set nor loops given");
  if (!(std::isfinite(options.tolerance) && options.tolerance >= 0))
    throw std::invalid_argument("evaluate_detection: options.tolerance must be finite and >= 0");
  if (!(std::isfinite(options.tolerance_factor) && options.tolerance_factor > 0))
    throw std::invalid_argument("evaluate_detection: options.tolerance_factor must be > 0");
  if (!(options.match_fraction > 0 && options.match_fraction <= 1))
    throw std::invalid_argument("evaluate_detection: options.match_fraction must be in (0, 1]");
  if (!(std::isfinite(options.adjacency_factor) && options.adjacency_factor > 0))
    throw std::invalid_argument("evaluate_detection: options.adjacency_factor must be > 0");
  for (const Ground_truth_hole& hole : ground_truth.holes) {
    check_ids(hole.rim, points.size(), "the rim of hole " + std::to_string(hole.id));
    if (hole.match_by_winding) {
      const Winding_match& match = *hole.match_by_winding;
      const double length = std::sqrt(dot(match.axis, match.axis));
      if (!(std::isfinite(length) && length > 0))
        throw std::invalid_argument("evaluate_detection: hole " + std::to_string(hole.id) +
                                    " has a zero or non-finite winding axis");
    }
  }
  if (boundary)
    check_ids(*boundary, points.size(), "the boundary set");
  if (loops)
    for (std::size_t i = 0; i < loops->size(); ++i) {
      if ((*loops)[i].vertices.empty())
        throw std::invalid_argument("evaluate_detection: loop " + std::to_string(i) + " is empty");
      check_ids((*loops)[i].vertices, points.size(), "loop " + std::to_string(i));
    }
}

/// Everything the scores of one scene share: the cloud, the tolerance and one search
/// structure per rim.
struct Scene
{
  const Point_coordinates& points;
  const Ground_truth& ground_truth;
  Nearness nearness;
  std::vector<std::unique_ptr<Point_subset>> rims;

  double fraction_near(const std::vector<Point_id>& queries, const Point_subset& subset) const
  {
    return nearness.fraction_near(points, queries, subset);
  }
};

Boundary_evaluation evaluate_boundary(const Scene& scene, const std::vector<Point_id>& detected)
{
  const std::vector<Ground_truth_hole>& holes = scene.ground_truth.holes;
  std::vector<Point_id> required, optional;
  for (const Ground_truth_hole& hole : holes) {
    std::vector<Point_id>& target = hole.rim_role == Rim_role::boundary ? required : optional;
    if (hole.rim_role != Rim_role::none)
      target.insert(target.end(), hole.rim.begin(), hole.rim.end());
  }
  required = sorted_unique(std::move(required));
  optional = sorted_unique(std::move(optional));
  const Point_subset required_points(scene.points, required);
  const Point_subset optional_points(scene.points, optional);
  const Point_subset detected_points(scene.points, detected);

  Boundary_evaluation result;
  result.detected = detected.size();
  result.ground_truth = required.size();
  result.optional = optional.size();
  for (Point_id id : detected) {
    const Coordinates& p = scene.points[id];
    if (scene.nearness.near(required_points.squared_distance(p)))
      ++result.true_positives;
    else if (scene.nearness.near(optional_points.squared_distance(p)))
      ++result.neutral;
    else
      ++result.false_positives;
  }
  result.precision = ratio(result.true_positives, result.true_positives + result.false_positives);
  if (!required.empty())
    result.recall = scene.fraction_near(required, detected_points);
  result.f1 = f1_score(result.precision, result.recall);
  result.false_positive_rate =
      static_cast<double>(result.false_positives) / static_cast<double>(scene.points.size());
  std::vector<Point_id> exact;
  std::set_intersection(detected.begin(), detected.end(), required.begin(), required.end(),
                        std::back_inserter(exact));
  result.exact_precision = ratio(exact.size(), detected.size());
  result.exact_recall = ratio(exact.size(), required.size());
  for (const Ground_truth_hole& hole : holes)
    if (!hole.rim.empty() && hole.rim_role == Rim_role::boundary)
      result.recall_per_hole.emplace_back(hole.id, scene.fraction_near(hole.rim, detected_points));
  return result;
}

/// The matching, merging and closure of one loop.
Loop_evaluation evaluate_loop(const Scene& scene, const Scored_loop& loop, double spacing,
                              double adjacency_distance, double match_fraction)
{
  const std::vector<Ground_truth_hole>& holes = scene.ground_truth.holes;
  std::vector<Coordinates> positions;
  for (Point_id id : loop.vertices)
    positions.push_back(scene.points[id]);

  Loop_evaluation row;
  row.type = loop.type;
  row.size = positions.size();

  // Rim fractions, per hole matched by rim.
  std::vector<std::pair<std::size_t, double>> fractions;
  for (std::size_t h = 0; h < holes.size(); ++h)
    if (holes[h].match_by_rim && !scene.rims[h]->empty())
      fractions.emplace_back(h, scene.fraction_near(loop.vertices, *scene.rims[h]));

  std::size_t adjacent_steps = 0;
  double closing = infinity;
  for (std::size_t i = 0; i + 1 < positions.size(); ++i) {
    const double step = distance(positions[i], positions[i + 1]);
    adjacent_steps += step <= adjacency_distance ? 1 : 0;
    row.max_step = std::max(row.max_step, step);
  }
  if (positions.size() >= 2) {
    closing = distance(positions.back(), positions.front());
    row.continuity =
        static_cast<double>(adjacent_steps) / static_cast<double>(positions.size() - 1);
  }
  row.closed = positions.size() >= 3 && closing <= adjacency_distance;
  row.closing_gap = closing / spacing;
  row.max_step /= spacing;

  // The best rim fraction wins (the larger id on ties); else the first hole it winds around.
  for (const auto& [h, fraction] : fractions) {
    if (!row.best_fraction || fraction > *row.best_fraction)
      row.best_fraction = fraction;
    if (fraction >= match_fraction &&
        (!row.fraction || fraction > *row.fraction ||
         (fraction == *row.fraction && holes[h].id > holes[*row.match].id))) {
      row.match = h;
      row.fraction = fraction;
    }
  }
  if (!row.match && positions.size() >= 3)
    for (std::size_t h = 0; h < holes.size() && !row.match; ++h) {
      if (!holes[h].match_by_winding)
        continue;
      const Winding_match& match = *holes[h].match_by_winding;
      const Winding winding = winding_around(positions, match);
      if (std::abs(winding.turns) >= 0.75 && std::abs(winding.turns) <= 1.25 &&
          winding.median_radius <= match.max_radius && winding.median_axial <= match.max_axial &&
          row.continuity >= 0.5) {
        row.match = h;
        row.matched_by_winding = true;
      }
    }

  // A false loop that lies on rims, its points shared (each to its nearest rim) by two or more
  // of them with at least 15 % each, merges those holes.
  if (!row.match && !fractions.empty()) {
    std::vector<std::size_t> shares(fractions.size(), 0);
    std::size_t on_rims = 0;
    for (const Coordinates& p : positions) {
      std::optional<std::size_t> nearest;
      double nearest_distance = infinity;
      for (std::size_t f = 0; f < fractions.size(); ++f) {
        const double d = scene.rims[fractions[f].first]->squared_distance(p);
        if (scene.nearness.near(d) && d < nearest_distance) {
          nearest = f;
          nearest_distance = d;
        }
      }
      if (nearest) {
        ++shares[*nearest];
        ++on_rims;
      }
    }
    const double size = static_cast<double>(positions.size());
    std::vector<std::int64_t> big;
    for (std::size_t f = 0; f < fractions.size(); ++f)
      if (static_cast<double>(shares[f]) / size >= 0.15)
        big.push_back(holes[fractions[f].first].id);
    if (static_cast<double>(on_rims) / size >= match_fraction && big.size() >= 2) {
      std::sort(big.begin(), big.end());
      row.merged = big;
    }
  }
  return row;
}

Hole_evaluation evaluate_hole(const Scene& scene, std::size_t h,
                              const std::vector<Loop_evaluation>& rows,
                              const std::vector<Scored_loop>& loops)
{
  const Ground_truth_hole& hole = scene.ground_truth.holes[h];
  Hole_evaluation result;
  std::vector<Point_id> matched_points;
  // Type votes weighted by loop size, in order of first appearance (the first wins ties).
  std::vector<std::pair<Loop_type, std::size_t>> votes;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].match != h)
      continue;
    if (result.loops == 0)
      result.matched_by_winding = rows[i].matched_by_winding;
    ++result.loops;
    matched_points.insert(matched_points.end(), loops[i].vertices.begin(), loops[i].vertices.end());
    auto vote = std::find_if(votes.begin(), votes.end(),
                             [&](const auto& entry) { return entry.first == rows[i].type; });
    if (vote == votes.end())
      votes.emplace_back(rows[i].type, rows[i].size);
    else
      vote->second += rows[i].size;
  }
  if (result.loops == 0)
    return result;
  if (!hole.rim.empty())
    result.coverage = scene.fraction_near(hole.rim, Point_subset(scene.points, matched_points));
  auto winner = votes.begin();
  for (auto vote = votes.begin(); vote != votes.end(); ++vote)
    if (vote->second > winner->second)
      winner = vote;
  result.predicted = winner->first;
  result.correct = accepts(hole, winner->first);
  result.strict_correct = winner->first == hole.type;
  return result;
}

void evaluate_loops(const Scene& scene, const std::vector<Scored_loop>& loops, Evaluation& result)
{
  const std::vector<Ground_truth_hole>& holes = scene.ground_truth.holes;
  result.has_loops = true;
  for (const Scored_loop& loop : loops)
    result.loops.push_back(evaluate_loop(scene, loop, result.spacing, result.adjacency_distance,
                                         result.match_fraction));
  for (std::size_t h = 0; h < holes.size(); ++h)
    result.holes.push_back(evaluate_hole(scene, h, result.loops, loops));

  std::size_t outer_correct = 0, strict = 0;
  double coverage_sum = 0;
  std::size_t coverage_count = 0;
  std::map<std::string, std::size_t> confusion;
  for (std::size_t h = 0; h < holes.size(); ++h) {
    const Ground_truth_hole& hole = holes[h];
    const Hole_evaluation& row = result.holes[h];
    if (is_hole(hole))
      ++result.ground_truth_holes;
    if (hole.type == Loop_type::outer)
      ++result.outer_boundaries;
    if (hole.type != Loop_type::outer && !hole.optional && row.loops > 1)
      result.duplicate_loops += row.loops - 1;
    if (!row.matched())
      continue;
    ++confusion[std::string(to_string(hole.type)) + "->" + to_string(*row.predicted)];
    if (hole.type == Loop_type::outer) {
      ++result.outer_matched;
      outer_correct += *row.correct ? 1 : 0;
    }
    if (!is_hole(hole))
      continue;
    ++result.matched_holes;
    if (!row.coverage || *row.coverage >= 0.5)
      ++result.matched_covered;
    if (row.coverage) {
      coverage_sum += *row.coverage;
      ++coverage_count;
    }
    result.correct += *row.correct ? 1 : 0;
    strict += *row.strict_correct ? 1 : 0;
  }
  result.confusion.assign(confusion.begin(), confusion.end());

  std::size_t matched_closed = 0;
  double continuity_sum = 0;
  for (const Loop_evaluation& row : result.loops) {
    if (row.match)
      ++result.matched_loops;
    else
      ++result.false_loops;
    if (!row.merged.empty())
      ++result.merged_loops;
    if (row.closed)
      ++result.closed_loops;
    if (row.closed && row.match)
      ++matched_closed;
    continuity_sum += row.continuity;
  }
  const std::size_t n_loops = result.loops.size();
  result.hole_recall = ratio(result.matched_holes, result.ground_truth_holes);
  result.hole_recall_covered = ratio(result.matched_covered, result.ground_truth_holes);
  result.loop_precision = ratio(result.matched_loops, n_loops);
  if (result.ground_truth_holes > 0)
    result.hole_f1 = n_loops == 0 ? 0.0 : *f1_score(result.loop_precision, result.hole_recall);
  if (coverage_count > 0)
    result.mean_coverage = coverage_sum / static_cast<double>(coverage_count);
  result.classified = result.matched_holes;
  result.class_accuracy = ratio(result.correct, result.classified);
  result.strict_accuracy = ratio(strict, result.classified);
  result.outer_label_accuracy = ratio(outer_correct, result.outer_matched);
  result.closed_fraction = ratio(result.closed_loops, n_loops);
  if (n_loops > 0)
    result.mean_continuity = continuity_sum / static_cast<double>(n_loops);
  result.matched_closed_fraction = ratio(matched_closed, result.matched_loops);
}

} // namespace

const char* to_string(Rim_role role)
{
  switch (role) {
  case Rim_role::boundary:
    return "boundary";
  case Rim_role::crease:
    return "crease";
  case Rim_role::optional:
    return "optional";
  case Rim_role::none:
    return "none";
  }
  return "?";
}

Evaluation evaluate_detection(const Point_coordinates& points, const Ground_truth& ground_truth,
                              const std::optional<std::vector<Point_id>>& boundary,
                              const std::optional<std::vector<Scored_loop>>& loops,
                              const Evaluation_options& options)
{
  check_inputs(points, ground_truth, boundary, loops, options);
  Evaluation result;
  result.points = points.size();
  result.spacing = median_nearest_neighbor_spacing(points);
  result.tolerance =
      options.tolerance > 0 ? options.tolerance : options.tolerance_factor * result.spacing;
  result.adjacency_distance = options.adjacency_factor * result.spacing;
  result.match_fraction = options.match_fraction;

  Scene scene{points, ground_truth, Nearness(result.tolerance), {}};
  for (const Ground_truth_hole& hole : ground_truth.holes)
    scene.rims.push_back(std::make_unique<Point_subset>(points, hole.rim));

  std::vector<Point_id> detected;
  if (boundary) {
    detected = sorted_unique(*boundary);
  } else {
    result.boundary_from_loops = true;
    for (const Scored_loop& loop : *loops)
      detected.insert(detected.end(), loop.vertices.begin(), loop.vertices.end());
    detected = sorted_unique(std::move(detected));
  }
  result.boundary = evaluate_boundary(scene, detected);
  if (loops)
    evaluate_loops(scene, *loops, result);

  std::vector<double> parts;
  for (const std::optional<double>& part :
       {result.boundary.f1, result.hole_f1, result.class_accuracy})
    if (part)
      parts.push_back(*part);
  if (!parts.empty()) {
    double sum = 0;
    for (double part : parts)
      sum += part;
    result.combined = sum / static_cast<double>(parts.size());
  }
  return result;
}

} // namespace holes3d::tools
