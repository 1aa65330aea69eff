#include "topological_holes.h"

#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>

#include "release_memory.h"

#include <array>

namespace holes3d::internal {

Topological_holes find_topological_holes(const Point_coordinates& points,
                                         const Neighborhood& neighborhood,
                                         const std::vector<Boundary_criteria>& criteria,
                                         const Normal_vectors& normals,
                                         double min_hole_radius_factor, Reduction reduction,
                                         Execution execution, Stage_clock& clock, double fraction,
                                         double share)
{
  Topological_holes result;
  // Shares of the three stages in the topology's time (measured at 1M points).
  if (!clock.start("rips", fraction))
    return result;
  const Rips_complex_2 complex =
      build_rips_complex_2(points, neighborhood.graph, neighborhood.scale.epsilon, execution);
  if (!clock.start("persistence", fraction + 0.25 * share))
    return result;
  Persistence persistence = compute_persistence(complex, reduction, execution);
  result.betti_0 = persistence.betti_0;
  result.betti_1 = persistence.betti_1;
  // The cycles need the forest and the essential edges, not the pairs: 12 bytes per edge
  // (720 MB at 10M points).
  internal::release_memory(persistence.pairs);
  if (!clock.start("cycles", fraction + 0.55 * share))
    return result;
  std::vector<std::array<Point_id, 2>> shortcuts(points.size());
  std::vector<double> min_hole_radius(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    shortcuts[p] = criteria[p].max_angle_vertices;
    min_hole_radius[p] = min_hole_radius_factor * criteria[p].mean_distance;
  }
  // The screening of the classes by gap sites costs a pass over the cloud and its batches'
  // barriers; it pays where the classes are many (a 100k-point uniform plane, 5022 classes:
  // cycles 3.2 -> 1.0 s), not on scenes of a few hundred to 1500 (5-14 % slower).
  constexpr std::size_t min_classes_to_screen = 2000;
  const Normal_vectors no_normals;
  const Normal_vectors& screen_normals =
      persistence.essential_edges.size() >= min_classes_to_screen ? normals : no_normals;
  bool cancelled = false;
  const auto progress = [&](double done) {
    // Short of the share's end, which the next stage announces.
    cancelled = !clock.advance(fraction + (0.55 + 0.44 * done) * share);
    return !cancelled;
  };
  result.cycles = extract_hole_boundaries(points, complex, persistence, execution, shortcuts,
                                          min_hole_radius, screen_normals, progress);
  if (cancelled)
    return result;
  result.completed = true;
  return result;
}

} // namespace holes3d::internal
