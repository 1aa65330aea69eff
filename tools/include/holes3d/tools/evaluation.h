// Scoring a detection against ground truth: boundary points, holes matched by their loops,
// classification and closure, with the definitions of the holebench scorer
// (../shared/eval/README.md): tolerance 2 x the median nearest-neighbour spacing, a loop matches a
// hole when 60 % of its points lie near the hole's rim (or when it winds once around the axis
// of a hole given by an axis only).
#ifndef HOLES3D_TOOLS_EVALUATION_H
#define HOLES3D_TOOLS_EVALUATION_H

#include <holes3d/core/hole_classification.h>
#include <holes3d/core/types.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace holes3d::tools {

/// What a ground-truth rim is for the boundary-point scores.
enum class Rim_role {
  /// Required: detected points near it are true positives, and it must be recalled.
  boundary,
  /// Edge circles of a watertight through-hole: detected points near it are neutral.
  crease,
  /// A tiny mesh loop: neutral, like a crease.
  optional,
  /// An axis-only hole: no rim points.
  none
};

const char* to_string(Rim_role role);

/// A hole matched by winding: a chain that winds once around `axis` through `center`, with a
/// median distance from the axis of at most max_radius and a median axial offset of at most
/// max_axial.
struct Winding_match
{
  std::array<double, 3> center{};
  std::array<double, 3> axis{};
  double max_radius = 0;
  double max_axial = 0;
};

struct Ground_truth_hole
{
  std::int64_t id = 0;
  /// surface, physical or outer.
  Loop_type type = Loop_type::surface;
  /// The predicted types counted as correct; empty: `type` only.
  std::vector<Loop_type> accept_types;
  /// Point ids of the rim (any order).
  std::vector<Point_id> rim;
  Rim_role rim_role = Rim_role::boundary;
  /// Loops match by their fraction of points near the rim (needs a non-empty rim).
  bool match_by_rim = true;
  std::optional<Winding_match> match_by_winding;
  /// Excluded from the hole counts (still matched, so its loops are not false).
  bool optional = false;
  /// Free text for reports.
  std::string shape;
};

struct Ground_truth
{
  std::string name;
  std::vector<Ground_truth_hole> holes;
};

struct Scored_loop
{
  Loop_type type = Loop_type::unknown;
  /// Point ids in loop order, the first not repeated at the end.
  std::vector<Point_id> vertices;
};

struct Evaluation_options
{
  /// The distance tolerance; 0: tolerance_factor x the median nearest-neighbour spacing.
  double tolerance = 0;
  double tolerance_factor = 2;
  /// A loop matches a hole when at least this fraction of its points lie near the hole's rim.
  double match_fraction = 0.6;
  /// Consecutive loop points are adjacent within this factor x the spacing (closure, continuity).
  double adjacency_factor = 4;
};

/// Undefined ratios (nothing to divide by) are empty.
struct Boundary_evaluation
{
  std::size_t detected = 0;
  /// Points of required (rim_role boundary) rims, and of crease / optional rims.
  std::size_t ground_truth = 0;
  std::size_t optional = 0;
  std::size_t true_positives = 0;
  std::size_t false_positives = 0;
  std::size_t neutral = 0;
  std::optional<double> precision;
  std::optional<double> recall;
  std::optional<double> f1;
  /// False positives over all points.
  double false_positive_rate = 0;
  /// With identical indices instead of the tolerance.
  std::optional<double> exact_precision;
  std::optional<double> exact_recall;
  /// Per hole with a required rim, in ground-truth order: (id, recall of its rim).
  std::vector<std::pair<std::int64_t, double>> recall_per_hole;
};

struct Loop_evaluation
{
  Loop_type type = Loop_type::unknown;
  std::size_t size = 0;
  /// The matched hole's position in Ground_truth::holes.
  std::optional<std::size_t> match;
  bool matched_by_winding = false;
  /// The matched hole's rim fraction (rim matches only), and the best over all rims.
  std::optional<double> fraction;
  std::optional<double> best_fraction;
  /// For a false loop lying on two or more rims: their ids, ascending.
  std::vector<std::int64_t> merged;
  bool closed = false;
  /// Distance from the last point to the first, in spacings (infinite for a single point).
  double closing_gap = 0;
  /// Fraction of consecutive steps (the closing one excluded) within the adjacency distance.
  double continuity = 0;
  /// Longest consecutive step, in spacings.
  double max_step = 0;
};

struct Hole_evaluation
{
  std::size_t loops = 0;
  /// The size-weighted vote of the matched loops' types.
  std::optional<Loop_type> predicted;
  /// predicted in accept_types / equal to type (empty when not matched).
  std::optional<bool> correct;
  std::optional<bool> strict_correct;
  /// Fraction of the rim near the matched loops' points.
  std::optional<double> coverage;
  /// How its first matched loop matched.
  bool matched_by_winding = false;
  bool matched() const { return loops > 0; }
};

struct Evaluation
{
  std::size_t points = 0;
  double spacing = 0;
  double tolerance = 0;
  double adjacency_distance = 0;
  double match_fraction = 0;
  /// Without a boundary set, the union of the loops is scored.
  bool boundary_from_loops = false;
  Boundary_evaluation boundary;

  /// Hole scores: present when loops were given.
  bool has_loops = false;
  /// Per ground-truth hole and per detected loop, in input order.
  std::vector<Hole_evaluation> holes;
  std::vector<Loop_evaluation> loops;
  /// Surface and physical holes that are not optional.
  std::size_t ground_truth_holes = 0;
  std::size_t matched_holes = 0;
  std::optional<double> hole_recall;
  /// Matched with at least half of the rim covered (or no rim to cover).
  std::size_t matched_covered = 0;
  std::optional<double> hole_recall_covered;
  std::size_t outer_boundaries = 0;
  std::size_t outer_matched = 0;
  std::size_t matched_loops = 0;
  std::size_t false_loops = 0;
  std::size_t merged_loops = 0;
  /// Loops beyond the first on each non-outer, non-optional hole.
  std::size_t duplicate_loops = 0;
  std::optional<double> loop_precision;
  std::optional<double> hole_f1;
  std::optional<double> mean_coverage;

  /// Classification of the matched surface / physical holes, and of matched outer borders.
  std::size_t classified = 0;
  std::size_t correct = 0;
  std::optional<double> class_accuracy;
  std::optional<double> strict_accuracy;
  std::optional<double> outer_label_accuracy;
  /// "type->predicted" of every matched hole (outer and optional ones included), ascending.
  std::vector<std::pair<std::string, std::size_t>> confusion;

  std::size_t closed_loops = 0;
  std::optional<double> closed_fraction;
  std::optional<double> mean_continuity;
  /// Closed loops among the matched ones.
  std::optional<double> matched_closed_fraction;

  /// Mean of boundary F1, hole F1 and class accuracy, those defined.
  std::optional<double> combined;
};

/// Scores `boundary` (point ids, any order, duplicates ignored) and `loops` against
/// `ground_truth`. Without `boundary` the union of the loops is the boundary set; without
/// `loops` the hole, classification and closure scores are left out.
/// \throws std::invalid_argument if neither is given, a point id (rim, boundary or loop vertex)
///         is out of range, a loop is empty, a winding axis is zero or an option is out of range.
Evaluation evaluate_detection(const Point_coordinates& points, const Ground_truth& ground_truth,
                              const std::optional<std::vector<Point_id>>& boundary,
                              const std::optional<std::vector<Scored_loop>>& loops,
                              const Evaluation_options& options = {});

} // namespace holes3d::tools

#endif // HOLES3D_TOOLS_EVALUATION_H
