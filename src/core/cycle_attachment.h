// Where the topology meets the features: each minimal 1-cycle gives its boundaries to the loop
// it lies on, or becomes a hole of its own when the boundary graph has no loop there (a rim too
// small for the loop-length rule, a fully sampled handle without a rim).
#ifndef HOLES3D_SRC_CORE_CYCLE_ATTACHMENT_H
#define HOLES3D_SRC_CORE_CYCLE_ATTACHMENT_H

#include "loop_judgement.h"

#include <holes3d/core/border_chains.h>
#include <holes3d/core/detection.h>
#include <holes3d/core/topological_boundary.h>

#include <vector>

namespace holes3d::internal {

/// Each cycle joins the loop most of its minimal cycle lies on or next to (over half of its
/// vertices), or else the hole (not outer) whose axis it winds once around within its radius
/// (the same through-hole further along, down a bore's wall): the first cycle to join a hole
/// gives it its minimal and constricted boundaries, a cycle beside an outer border is a gap at
/// the border and gives nothing. A cycle no loop takes is a hole when it surrounds a gap (the
/// judge) and either most of its constricted cycle's vertices are candidates (a rim the graph
/// did not close) or, rimless, its empty radius reaches rimless_min_radius_factor local
/// spacings (thesis Fig. 3-6) and it winds around no hole (whose empty circle it would be). A hole
/// with a rim that is a notch of a longer border (is_border_notch) is none: its constricted cycle
/// is appended to `notches`.
void attach_cycles(std::vector<Detected_loop>& loops,
                   const std::vector<Topological_boundary>& cycles, const Point_coordinates& points,
                   const Neighborhood_graph& graph, const Boundary_candidates& candidates,
                   const Detection_options& options, Loop_judge& judge,
                   const Boundary_components& components,
                   std::vector<std::vector<Point_id>>& notches);

/// Detection_method::topological: one loop per cycle that the judge does not drop, with its
/// minimal and constricted boundaries; `outer` or `unknown`.
std::vector<Detected_loop> loops_from_cycles(const std::vector<Topological_boundary>& cycles,
                                             Loop_judge& judge);

/// Whether `cycle` winds once around the axis of `loop` (the normal of its least-squares plane
/// through its centroid) without leaving its radius (plus `margin`): the same through-hole
/// further along its axis, not a hole of its own.
bool winds_around_axis(const std::vector<Point_id>& cycle, const std::vector<Point_id>& loop,
                       const Point_coordinates& points, double margin);

/// How many of `loop`'s vertices are candidates.
std::size_t count_candidates(const std::vector<Point_id>& loop,
                             const Boundary_candidates& candidates);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_CYCLE_ATTACHMENT_H
