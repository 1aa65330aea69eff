// Initial boundaries and minimal 1-cycles of the essential edges (ALGORITHMS.md 3.5-3.6).
#ifndef HOLES3D_CORE_TOPOLOGICAL_BOUNDARY_H
#define HOLES3D_CORE_TOPOLOGICAL_BOUNDARY_H

#include <holes3d/core/normals.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/types.h>

#include <array>
#include <functional>
#include <vector>

namespace holes3d {

/// The boundaries the topology gives for one essential edge.
struct Topological_boundary
{
  /// The essential edge (u, v) the cycle comes from.
  Edge_id essential_edge;
  /// B_initial: the forest path u -> v, closed by the edge (u, v); vertices in loop order.
  std::vector<Point_id> initial;
  /// Points whose projection on the fitted plane lies inside the projected B_initial (even-odd
  /// rule, boundary included), reached from B_initial through such points: the surface patch
  /// B_initial bounds. Sorted; B_initial excluded. Empty for a class that is no hole when the
  /// classes were screened (normals given).
  std::vector<Point_id> interior;
  /// B_min: the shortest cycle of the region graph (complex edges among initial + interior)
  /// winding once around the hole centre; vertices in loop order. Empty when not a hole.
  std::vector<Point_id> minimal;
  /// The constricted boundary (ALGORITHMS.md section 5): the shortest winding cycle once the
  /// shortcut edges from B_min to its max-angle vertices are added; never longer than B_min.
  /// Equal to B_min without shortcut vertices; empty when not a hole.
  std::vector<Point_id> constricted;
  /// Least-squares plane of B_initial: a point on it and its unit normal.
  std::array<double, 3> plane_point{};
  /// See plane_point.
  std::array<double, 3> plane_normal{};
  /// The hole centre (largest empty circle of the hole inside the polygon), in 3D on the
  /// plane; plane_point when not a hole.
  std::array<double, 3> centre{};
  /// Radius of that empty circle (> epsilon / 2); 0 when not a hole.
  double empty_radius = 0;
  /// False when no empty circle wider than epsilon / 2 exists inside the polygon, or the holes
  /// inside are all reported by other essential edges (each hole is reported once): a handle or
  /// tunnel loop (section 6).
  bool is_hole = false;
};

/// B_initial, P_interior and B_min for every essential edge of `persistence`, in the order of
/// persistence.essential_edges. Geometric decisions (point in polygon, ray crossings) use
/// CGAL's exact predicates on the projected coordinates. `shortcut_vertices`, when not empty
/// (one pair per point: its max-angle vertices), constrict each B_min (section 5); a point's
/// own id in its pair means no vertex. `min_hole_radius`, when not empty (one radius per
/// point), rejects the gaps narrower than its mean over their rim before the holes are shared
/// out: gaps of the sampling, which no Dijkstra search then visits. `normals`, when given with
/// `min_hole_radius` (one per point), screen the classes first: a class grows its patch only
/// while the points that may border a kept gap (an empty disc in their tangent plane) inside
/// its polygon are not all accounted for by smaller classes' patches, and takes the gaps those
/// found otherwise; a class that is no hole then keeps no interior. `progress`, when given, is
/// called on the calling thread after each tenth of the work with the fraction done, in (0, 1];
/// returning false stops the extraction, which then returns no boundaries.
/// \throws std::invalid_argument if the cloud is not the complex's, or `persistence` names edges
///         the complex does not have or an essential edge whose ends the forest does not join,
///         or shortcut_vertices is neither empty nor one pair of point ids per point, or
///         min_hole_radius or normals neither empty nor one per point.
std::vector<Topological_boundary> extract_topological_boundaries(
    const Point_coordinates& points, const Rips_complex_2& complex, const Persistence& persistence,
    Execution execution = Execution::sequential,
    const std::vector<std::array<Point_id, 2>>& shortcut_vertices = {},
    const std::vector<double>& min_hole_radius = {}, const Normal_vectors& normals = {},
    const std::function<bool(double)>& progress = {});

/// The boundaries extract_topological_boundaries gives that surround a hole (is_hole), in the
/// same order, with the same errors: the detection's call. The other classes' B_initial are
/// never traced twice nor returned (on a 10M-point plane 521 000 classes, 2.2 GB of paths).
std::vector<Topological_boundary>
extract_hole_boundaries(const Point_coordinates& points, const Rips_complex_2& complex,
                        const Persistence& persistence, Execution execution = Execution::sequential,
                        const std::vector<std::array<Point_id, 2>>& shortcut_vertices = {},
                        const std::vector<double>& min_hole_radius = {},
                        const Normal_vectors& normals = {},
                        const std::function<bool(double)>& progress = {});

} // namespace holes3d

#endif // HOLES3D_CORE_TOPOLOGICAL_BOUNDARY_H
