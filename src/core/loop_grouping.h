// From the boundary graph's many loops to one loop per boundary: measured, judged, grouped.
#ifndef HOLES3D_SRC_CORE_LOOP_GROUPING_H
#define HOLES3D_SRC_CORE_LOOP_GROUPING_H

#include "loop_judgement.h"

#include <holes3d/core/detection.h>

#include <vector>

namespace holes3d::internal {

/// The loops judged outer borders or holes (the others are dropped), grouped when they share at
/// least half the vertices of the smaller: one Detected_loop per group, in the order of the
/// groups' first loops, whose `search` boundary is the group's closed loop around the widest
/// gap (of outer borders: the largest area), so a loop cutting across part of the rim never
/// stands for the hole. Its type is `outer` or, for a hole, `unknown` (not classified yet).
std::vector<Detected_loop> group_boundary_loops(const std::vector<std::vector<Point_id>>& loops,
                                                Loop_judge& judge, std::size_t number_of_points);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_LOOP_GROUPING_H
