// The last judgement on each loop (ALGORITHMS.md section 7): which of its boundaries to report,
// and its type from the dot array of that boundary's normals against the hole's plane.
#ifndef HOLES3D_SRC_CORE_LOOP_CLASSIFICATION_H
#define HOLES3D_SRC_CORE_LOOP_CLASSIFICATION_H

#include "loop_judgement.h"

#include <holes3d/core/detection.h>

#include <vector>

namespace holes3d::internal {

/// Sets each loop's `chosen` boundary (Detection_options::boundary; `tightest`: the shortest
/// closed boundary with at least 90 % of its vertices candidates and at least half as many
/// vertices as the fullest such boundary (a coarser one cuts across rim points: the
/// constriction's shortcuts make a small hole a triangle), else the shortest such boundary,
/// else the shortest such boundary not closed (a rim loop with one long step is the hole's
/// border; a closed cycle through data is not), else the first closed one of search, minimal and
/// constricted, else the first it has), its classification and, unless it is an outer border,
/// its type: physical for a rimless hole (surrounded by surface by definition), else the
/// classification's, its dots taken against the normals given, or with estimated normals
/// (`normals_estimated`) and Rim_normals::quadric against the quadric's at the boundary's
/// vertices. `judge` gives the axis a hole is seen through (Hole_plane::sight) and how far
/// an opening may stray from the boundary's axis (Hole_plane::opening).
void classify_loops(std::vector<Detected_loop>& loops, const Point_coordinates& points,
                    const Normal_vectors& normals, bool normals_estimated,
                    const Boundary_candidates& candidates, const Detection_options& options,
                    Loop_judge& judge);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_LOOP_CLASSIFICATION_H
