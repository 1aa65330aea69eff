// The topological stages of the detection (ALGORITHMS.md section 3): the Rips 2-skeleton, its
// Betti numbers and the minimal 1-cycles of the classes that surround holes.
#ifndef HOLES3D_SRC_CORE_TOPOLOGICAL_HOLES_H
#define HOLES3D_SRC_CORE_TOPOLOGICAL_HOLES_H

#include <holes3d/core/detection.h>
#include <holes3d/core/topological_boundary.h>

#include <cstddef>
#include <vector>

namespace holes3d::internal {

struct Topological_holes
{
  std::size_t betti_0 = 0;
  std::size_t betti_1 = 0;
  /// The classes that surround a hole (is_hole), each with its minimal and constricted cycle
  /// (constricted by the max-angle vertices of the boundary criteria).
  std::vector<Topological_boundary> cycles;
  /// False when the clock's callback cancelled the run.
  bool completed = false;
};

/// Times the stages "rips", "persistence" and "cycles" on `clock`, starting at `fraction` of
/// the run and taking `share` of it. Gaps narrower than `min_hole_radius_factor` x the mean
/// r_p of their rim are sampling gaps: no class is a hole for them.
Topological_holes find_topological_holes(const Point_coordinates& points,
                                         const Neighborhood& neighborhood,
                                         const std::vector<Boundary_criteria>& criteria,
                                         const Normal_vectors& normals,
                                         double min_hole_radius_factor, Reduction reduction,
                                         Execution execution, Stage_clock& clock, double fraction,
                                         double share);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_TOPOLOGICAL_HOLES_H
