// Per-loop metrics (ALGORITHMS.md section 6, thesis "Accuracy Metrics", extended) and the
// interior test that tells a scan's outer border from a hole.
#ifndef HOLES3D_CORE_LOOP_METRICS_H
#define HOLES3D_CORE_LOOP_METRICS_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/core/types.h>
#include <holes3d/internal/surface_patch.h>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace holes3d {

/// The measures of one loop on its least-squares plane.
struct Loop_metrics
{
  /// Its number of vertices.
  std::size_t vertex_count = 0;
  /// Mean boundary probability Pi over the loop's vertices.
  double mean_probability = 0;
  /// Points whose projection on the loop's plane lies inside the projected loop (even-odd
  /// rule), reached from the loop through neighbourhood edges between such points: the surface
  /// patch the loop bounds, not other sheets that happen to project inside (see Patch_limits:
  /// only those that cover the polygon).
  std::size_t interior_points = 0;
  /// Fraction of the projected polygon's area covered by those points: cells of side
  /// 2 x spacing inside the polygon that hold one. Near 1 for a border around data, near 0 for
  /// a hole.
  double interior_occupancy = 0;
  /// Which side of the loop the data lie on, from each vertex' offset to the mean of its
  /// neighbours, projected on the loop's plane: its component along the polygon's inward normal
  /// over its length, s in [-1, 1]. `data_side` is the mean of s: near -1 around a hole (data
  /// outside), near +1 along an outer border (data inside), near 0 where the surface leaves the
  /// loop along its axis (a tube's end). `data_side_spread` is the mean of |s|: a sliver
  /// between two strands of one rim band has data on both sides, mean near 0 and spread high.
  double data_side = 0;
  /// See data_side.
  double data_side_spread = 0;
  /// Radius of the largest empty circle centred inside the projected loop: the distance from
  /// the best Voronoi vertex inside to the nearest projected loop vertex or interior point. The
  /// size of the gap the loop surrounds: a hole's radius, about the sampling spacing for a gap of
  /// random sampling or a sliver. Computed only when interior_occupancy <= 1/2 (0 otherwise: an
  /// outer border has no gap of its own).
  double empty_radius = 0;
  /// The centre of that circle on the loop's plane: the middle of the hole. plane_point when
  /// empty_radius is 0.
  std::array<double, 3> centre{};
  /// Sum of the edge lengths, the closing edge included.
  double length = 0;
  /// Area of the projected polygon (shoelace formula, absolute value).
  double area = 0;
  /// Root mean square distance of the loop's vertices to its least-squares plane.
  double plane_rms = 0;
  /// Longest step between consecutive vertices, the closing step included.
  double longest_step = 0;
  /// At least 3 vertices and every step (the closing one included) at most the closure distance.
  bool closed = false;
  /// The least-squares plane of the loop's vertices: a point on it and its unit normal.
  std::array<double, 3> plane_point{};
  /// See plane_point.
  std::array<double, 3> plane_normal{};
};

/// Which points of the patch a loop bounds cover its polygon (Detection_options::patch_rule).
/// Without normals, every point reached through points projecting inside (the projection rule).
/// With them, the patch grows only within `ball_factor` x the loop's radius (its vertices'
/// farthest distance from their centroid) of the centroid, and only points whose unit normal n
/// has |n . loop normal| >= `min_facing` cover the polygon (occupancy and empty circle): a surface
/// spanning the loop faces along the loop's normal, while a tube or a bore wall leaving the loop
/// runs along it and covers nothing, however it projects.
struct Patch_limits
{
  /// One unit normal per point; null: the projection rule.
  const Normal_vectors* normals = nullptr;
  /// The direction covering points face along instead of the loop's normal (unit length): the
  /// hole's axis when it has one (a loop's own plane tilts towards a wall it runs down).
  std::optional<std::array<double, 3>> facing_axis;
  /// The patch's ball around the loop's centroid, in loop radii.
  double ball_factor = 1.5;
  /// Least |n . axis| of a covering point (0.5: within 60 degrees of the axis).
  double min_facing = 0.5;
};

/// The metrics of `loop` (vertex ids in loop order, the first not repeated at the end).
/// `probabilities` has one Pi per point; `spacing` sets the occupancy cells; a step longer than
/// `closure_distance` opens the loop.
/// \throws std::invalid_argument if the sizes of points, graph and probabilities differ, a
///         vertex is not a point id, or spacing or closure_distance is not finite and > 0.
Loop_metrics measure_loop(const Point_coordinates& points, const Neighborhood_graph& graph,
                          const std::vector<double>& probabilities,
                          const std::vector<Point_id>& loop, double spacing,
                          double closure_distance);

/// The same with `marks` (one per point, clear) reused across calls instead of allocated, and
/// the patch limited by `limits`.
/// \throws std::invalid_argument also if limits.normals has not one normal per point.
Loop_metrics measure_loop(const Point_coordinates& points, const Neighborhood_graph& graph,
                          const std::vector<double>& probabilities,
                          const std::vector<Point_id>& loop, double spacing,
                          double closure_distance, internal::Point_marks& marks,
                          const Patch_limits& limits = Patch_limits{});

} // namespace holes3d

#endif // HOLES3D_CORE_LOOP_METRICS_H
