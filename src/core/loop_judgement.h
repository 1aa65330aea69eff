// Measuring a candidate loop and judging what it bounds: an outer border (data inside), a hole
// (a gap wider than the sampling's own) or nothing worth reporting (a sliver between two
// strands of one rim band, a gap of random sampling).
#ifndef HOLES3D_SRC_CORE_LOOP_JUDGEMENT_H
#define HOLES3D_SRC_CORE_LOOP_JUDGEMENT_H

#include "parallel_for.h"

#include <holes3d/core/detection.h>
#include <holes3d/internal/surface_patch.h>
#include <holes3d/internal/vector_3.h>

#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace holes3d::internal {

enum class Loop_verdict { hole, outer, no_gap };

/// What measuring and judging a loop needs from the earlier stages.
class Loop_judge
{
public:
  /// `spacing`: the cloud's average spacing (occupancy cells); `irregularity`: of the sampling;
  /// `normals`: one per point (the facing patch rule); `execution`: how a batch is measured.
  Loop_judge(const Point_coordinates& points, const Neighborhood_graph& graph,
             const std::vector<Boundary_criteria>& criteria, const Normal_vectors& normals,
             double spacing, double epsilon, double irregularity, const Detection_options& options,
             Execution execution);

  /// The loop started after its shortest step (a reader that checks only the closing step
  /// sees the tightest one) and its metrics, its patch covered by Detection_options::patch_rule;
  /// a step longer than 2 epsilon opens it.
  Loop_boundary measure(const std::vector<Point_id>& loop);
  /// The same with the patch covered by `rule`.
  Loop_boundary measure(const std::vector<Point_id>& loop, Patch_rule rule);
  /// `measure` of each loop, in parallel: the same results in the same order.
  std::vector<Loop_boundary> measure(const std::vector<std::vector<Point_id>>& loops);
  /// The same with the patch covered by `rule`.
  std::vector<Loop_boundary> measure(const std::vector<std::vector<Point_id>>& loops,
                                     Patch_rule rule);
  /// The axis the hole `loop` (at least 3 ids, in order) is seen through (hole_axis), or null.
  std::optional<Vector_3> sight(const std::vector<Point_id>& loop);
  /// The mean r_p of the loop's vertices.
  double local_spacing(const std::vector<Point_id>& loop) const;
  /// `local_spacing` of the loop's vertices.
  Loop_verdict judge(const Loop_metrics& metrics, double local_spacing) const;

  /// Under Patch_rule::facing, each hole with a rim that is the only loop with a rim on its
  /// connected component of the neighbourhood graph is judged again by the projection rule,
  /// and becomes an outer border (its judged boundary measured so) when data fill it then. A
  /// passage's far wall covers an opening only where the passage leads on to another border (a
  /// bent tube's other end, a bore's other mouth); the only border of a surface bounds all of
  /// it, so what covers its projection is the surface's own cap (a cup's bottom, however deep).
  void judge_sole_borders(std::vector<Detected_loop>& loops);

  /// The neighbourhood graph the loops are measured in.
  const Neighborhood_graph& graph() const { return graph_; }

  /// 2 x the average spacing: how far a through-hole's 1-cycles may stray from its loop's axis.
  double axis_margin() const { return 2 * spacing_; }

private:
  const Point_coordinates& points_;
  const Neighborhood_graph& graph_;
  const std::vector<Boundary_criteria>& criteria_;
  const Normal_vectors& normals_;
  std::vector<double> probabilities_;
  double spacing_;
  double epsilon_;
  double irregularity_;
  const Detection_options& options_;
  Execution execution_;
  Per_thread<Point_marks> marks_;
  // Each vertex sequence is measured once: a 1-cycle is often its own constriction, and a
  // boundary's axis is asked for again when it is classified (a surface's outer border walks
  // all of the surface for it).
  std::map<std::pair<std::vector<Point_id>, Patch_rule>, Loop_metrics> metrics_;
  std::map<std::vector<Point_id>, std::optional<Vector_3>> sights_;
};

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_LOOP_JUDGEMENT_H
