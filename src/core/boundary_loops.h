// The feature stages of the detection (ALGORITHMS.md section 4): the boundary graph over the
// candidates, its loops (seeded by the minimal 1-cycles or from every vertex) and the chains
// that close none (border_chains.h).
#ifndef HOLES3D_SRC_CORE_BOUNDARY_LOOPS_H
#define HOLES3D_SRC_CORE_BOUNDARY_LOOPS_H

#include <holes3d/core/border_chains.h>
#include <holes3d/core/detection.h>
#include <holes3d/core/topological_boundary.h>

#include <cstddef>
#include <vector>

namespace holes3d::internal {

struct Boundary_loops
{
  /// Every loop found: the searches' loops, then one per loop-closing edge (duplicates of each
  /// other; the grouping merges them).
  std::vector<std::vector<Point_id>> loops;
  /// The paths that close no loop (Detection_options::chain_rule).
  std::vector<std::vector<Point_id>> open_chains;
  /// The boundary graph's components (which border a loop or chain lies on).
  Boundary_components components;
  std::size_t graph_edges = 0;
  /// The fewest vertices of an open chain reported as an outer border
  /// (Detection_options::open_chain_factor x the loop-length rule's minimum).
  std::size_t open_border_minimum = 0;
  std::size_t searches = 0;
  /// False when the clock's callback cancelled the run.
  bool completed = false;
};

/// Times the stages "boundary_graph" and "loops". Seeds (the cycles' vertices on the graph)
/// are searched first, then every vertex not on a loop found so far; without cycles and with
/// Detection_method::feature, every vertex (the thesis' unseeded search). `irregularity`: of
/// the sampling (the chain cover's minimum grows with it).
Boundary_loops find_boundary_loops(const Point_coordinates& points,
                                   const std::vector<Boundary_criteria>& criteria,
                                   const Boundary_candidates& candidates, double epsilon,
                                   double irregularity,
                                   const std::vector<Topological_boundary>& cycles,
                                   const Detection_options& options, Stage_clock& clock,
                                   double fraction, double share);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_BOUNDARY_LOOPS_H
