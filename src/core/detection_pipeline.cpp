// The detection pipeline (ALGORITHMS.md sections 0-7) as a list of stages; each stage is a
// function of its own file. Loops come from the boundary graph (features); the minimal
// 1-cycles (topology) seed the search and give each hole they see its minimal and constricted
// boundaries. A loop is an outer border when data fill it, a hole when it surrounds a gap wider
// than the sampling's own; otherwise it is dropped.
#include <holes3d/core/detection.h>

#include <holes3d/core/spacing.h>
#include <holes3d/core/spatial_order.h>

#include "boundary_loops.h"
#include "boundary_points.h"
#include "cycle_attachment.h"
#include "detection_warnings.h"
#include "loop_classification.h"
#include "loop_grouping.h"
#include "loop_judgement.h"
#include "open_borders.h"
#include "topological_holes.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace holes3d {

namespace {

/// What a cancelled run returns: its options and the stages' times up to the cancellation.
Detection cancelled(const Detection& detection, Stage_clock& clock)
{
  clock.stop();
  Detection result;
  result.options = detection.options;
  result.user_normals = detection.user_normals;
  result.interrupted = true;
  result.diagnostics.seconds = detection.diagnostics.seconds;
  return result;
}

void record_scale(Detection& detection, const Neighborhood& neighborhood,
                  const Point_coordinates& points, Execution execution)
{
  detection.diagnostics.scale = neighborhood.scale;
  detection.options.neighborhood.epsilon = neighborhood.scale.epsilon;
  detection.options.neighborhood.k = neighborhood.scale.k;
  detection.diagnostics.graph_edges = neighborhood.graph.number_of_edges();
  detection.diagnostics.sampling_irregularity =
      sampling_irregularity(points, neighborhood.graph, execution);
}

/// A detection of `points` with its options, once they and the normals are known to be usable;
/// errors name the caller's point ids when the points run in `order`.
Detection checked_start(const Point_coordinates& points, const Detection_options& options,
                        const Normal_vectors* normals, const Spatial_order* order)
{
  check_detection_options(options, "detect_holes");
  if (points.size() < 2)
    throw std::invalid_argument("detect_holes: needs at least 2 points, got " +
                                std::to_string(points.size()));
  if (normals && normals->size() != points.size())
    throw std::invalid_argument("detect_holes: " + std::to_string(normals->size()) +
                                " normals for " + std::to_string(points.size()) + " points");
  if (order && order->size() != points.size())
    throw std::invalid_argument("detect_holes: an order of " + std::to_string(order->size()) +
                                " points for " + std::to_string(points.size()) + " points");
  if (normals)
    for (std::size_t p = 0; p < normals->size(); ++p) {
      const std::array<double, 3>& n = (*normals)[p];
      const double length2 = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
      if (!(length2 > 0) || !std::isfinite(length2))
        throw std::invalid_argument(
            "detect_holes: the normal of point " +
            std::to_string(order ? order->original(static_cast<Point_id>(p)) : p) +
            " is zero or not finite");
    }
  Detection detection;
  detection.options = options;
  detection.user_normals = normals != nullptr;
  return detection;
}

/// The sampling's spacing; where every point coincides with its neighbours, ε's share of it.
double sampling_spacing(const Neighborhood_scale& scale, const Detection_options& options)
{
  return scale.average_spacing > 0 ? scale.average_spacing
                                   : scale.epsilon / options.neighborhood.epsilon_factor;
}

/// The loop judgement's floor for a hole's empty radius (judge()) with a margin, per unit of
/// r_p: the topology drops the classes around narrower gaps, gaps of the sampling.
double sampling_gap_factor(const Detection_options& options, double irregularity)
{
  return 0.9 * options.min_hole_radius_factor * irregularity;
}

/// On structured sampling, the points that link to the reported boundary: the candidates at
/// the lower of the two thresholds (hysteresis); none otherwise.
std::vector<std::uint8_t> linkable_points(const Detection& detection,
                                          const Detection_options& options)
{
  if (!(detection.diagnostics.sampling_irregularity < options.structured_sampling_irregularity))
    return {};
  return select_boundary_candidates(detection.per_point.criteria,
                                    std::min(options.threshold, options.structured_link_threshold))
      .is_candidate;
}

/// The detection of points run in `order`, renamed to the caller's ids.
void restore_caller_ids(Detection& detection, const Spatial_order& order)
{
  for (Detected_loop& loop : detection.loops)
    for (std::optional<Loop_boundary>* boundary : {&loop.minimal, &loop.constricted, &loop.search})
      if (*boundary)
        order.rename((*boundary)->vertices);
  for (auto* chains : {&detection.open_chains, &detection.open_outer_borders})
    for (std::vector<Point_id>& chain : *chains)
      order.rename(chain);
  Point_results& per_point = detection.per_point;
  per_point.normals = order.restore(per_point.normals);
  for (Boundary_criteria& criteria : per_point.criteria)
    for (Point_id& vertex : criteria.max_angle_vertices)
      vertex = order.original(vertex);
  per_point.criteria = order.restore(per_point.criteria);
  per_point.candidates.is_candidate = order.restore(per_point.candidates.is_candidate);
  for (std::vector<Point_id>* ascending : {&per_point.candidates.ids, &per_point.boundary_points}) {
    order.rename(*ascending);
    std::sort(ascending->begin(), ascending->end());
  }
  per_point.loop_of_point = order.restore(per_point.loop_of_point);
}

/// The pipeline on `points`, which are in a spatial order, from their scale pass when one is
/// given (else it runs first, querying them as given); when the points are the caller's
/// arranged in `order`, the result is in the caller's ids.
Detection detect(const Point_coordinates& points, Nearest_neighbors* nearest,
                 const Detection_options& options, const Normal_vectors* normals,
                 Execution execution, const Progress_callback& progress, const Spatial_order* order)
{
  // Each stage: announced (and maybe cancelled), run, its results stored.
  Detection detection = checked_start(points, options, normals, order);
  Detection_diagnostics& diagnostics = detection.diagnostics;
  Point_results& per_point = detection.per_point;
  Stage_clock clock(diagnostics.seconds, progress);

  if (!clock.start("neighborhood", 0))
    return cancelled(detection, clock);
  const Neighborhood neighborhood =
      nearest ? build_neighborhood(std::move(*nearest), options.neighborhood, execution)
              : build_neighborhood(points, options.neighborhood, execution, Point_order::spatial);
  record_scale(detection, neighborhood, points, execution);
  const double epsilon = neighborhood.scale.epsilon;
  const double spacing = sampling_spacing(neighborhood.scale, options);

  if (!clock.start("normals", 0.21))
    return cancelled(detection, clock);
  per_point.normals = normals ? *normals : estimate_normals(points, neighborhood.graph, execution);

  if (!clock.start("criteria", 0.23))
    return cancelled(detection, clock);
  per_point.criteria = compute_boundary_criteria(points, neighborhood.graph, per_point.normals,
                                                 options.criteria, execution);
  per_point.candidates = select_boundary_candidates(per_point.criteria, options.threshold);

  internal::Topological_holes topology;
  if (options.method != Detection_method::feature) {
    topology = internal::find_topological_holes(
        points, neighborhood, per_point.criteria, per_point.normals,
        sampling_gap_factor(options, diagnostics.sampling_irregularity), options.reduction,
        execution, clock, 0.30, 0.55);
    if (!topology.completed)
      return cancelled(detection, clock);
    diagnostics.betti_0 = topology.betti_0;
    diagnostics.betti_1 = topology.betti_1;
  }

  internal::Loop_judge judge(points, neighborhood.graph, per_point.criteria, per_point.normals,
                             spacing, epsilon, diagnostics.sampling_irregularity, options,
                             execution);
  std::size_t broken_chains = 0;
  std::vector<std::vector<Point_id>> border_paths;
  Boundary_components border_components;
  std::size_t border_minimum = 0;
  if (options.method == Detection_method::topological) {
    if (!clock.start("metrics", 0.85))
      return cancelled(detection, clock);
    detection.loops = internal::loops_from_cycles(topology.cycles, judge);
  } else {
    internal::Boundary_loops found = internal::find_boundary_loops(
        points, per_point.criteria, per_point.candidates, epsilon,
        diagnostics.sampling_irregularity, topology.cycles, options, clock, 0.85, 0.06);
    if (!found.completed || !clock.start("metrics", 0.91))
      return cancelled(detection, clock);
    diagnostics.boundary_graph_edges = found.graph_edges;
    diagnostics.searches = found.searches;
    detection.open_chains = std::move(found.open_chains);
    // The notches the grouping and the attachment append below are loops' slivers, not borders.
    border_paths = detection.open_chains;
    border_minimum = found.open_border_minimum;
    detection.loops =
        internal::group_boundary_loops(found.loops, judge, points.size(), found.components,
                                       options.notch_fraction, detection.open_chains);
    internal::attach_cycles(detection.loops, topology.cycles, points, neighborhood.graph,
                            per_point.candidates, options, judge, found.components,
                            detection.open_chains);
    broken_chains =
        internal::count_broken_chains(detection.open_chains, detection.loops, found.components);
    border_components = std::move(found.components);
  }

  if (!detection.loops.empty() && !clock.start("classification", 0.97))
    return cancelled(detection, clock);
  judge.judge_sole_borders(detection.loops);
  internal::classify_loops(detection.loops, points, per_point.normals, normals == nullptr,
                           per_point.candidates, options, judge);
  internal::order_loops(detection.loops, order);
  detection.open_outer_borders =
      internal::open_outer_borders(border_paths, detection.loops, points, neighborhood.graph,
                                   per_point.normals, epsilon, border_components, border_minimum);
  per_point.loop_of_point = internal::loop_of_each_point(detection.loops, points.size());
  per_point.boundary_points = internal::reported_boundary_points(
      detection.loops, detection.open_chains, points, neighborhood.graph, per_point.candidates,
      options.rim_band_factor * spacing, linkable_points(detection, options), epsilon);
  diagnostics.warnings =
      internal::detection_warnings(detection, points, neighborhood.graph, broken_chains);
  clock.stop();
  if (order)
    restore_caller_ids(detection, *order);
  return detection;
}

} // namespace

Detection detect_holes_in_coordinates(const Point_coordinates& points,
                                      const Detection_options& options,
                                      const Normal_vectors* normals, Execution execution,
                                      const Progress_callback& progress)
{
  checked_start(points, options, normals, nullptr); // bad input named in the caller's ids
  const Spatial_order order(points, execution);
  const Point_coordinates arranged = order.arrange(points);
  std::optional<Normal_vectors> arranged_normals;
  if (normals)
    arranged_normals = order.arrange(*normals);
  return detect(arranged, nullptr, options, arranged_normals ? &*arranged_normals : nullptr,
                execution, progress, &order);
}

Detection detect_holes_in_coordinates(Nearest_neighbors&& nearest, const Detection_options& options,
                                      const Normal_vectors* normals, Execution execution,
                                      const Progress_callback& progress, const Spatial_order* order)
{
  return detect(nearest.points(), &nearest, options, normals, execution, progress, order);
}

} // namespace holes3d
