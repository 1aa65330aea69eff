// What the detection finds (ALGORITHMS.md sections 0-7) and the pipeline on point coordinates
// that finds it. detect_holes (holes3d/detect_holes.h) is the same on any point range.
#ifndef HOLES3D_CORE_DETECTION_H
#define HOLES3D_CORE_DETECTION_H

#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/detection_options.h>
#include <holes3d/core/hole_classification.h>
#include <holes3d/core/loop_metrics.h>
#include <holes3d/core/nearest_neighbors.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/core/spatial_order.h>
#include <holes3d/core/stage_clock.h>
#include <holes3d/core/types.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace holes3d {

/// One boundary of a loop: point ids in loop order (the first not repeated at the end), and its
/// metrics. A closed loop starts after its shortest step.
struct Loop_boundary
{
  std::vector<Point_id> vertices; ///< point ids in loop order
  Loop_metrics metrics;           ///< its measures (section 6)
};

/// A loop the detection reports: a hole (surface, physical or unknown) or an outer border of
/// the scan (outer). Every loop has at least one of its three boundaries.
struct Detected_loop
{
  /// `outer` for a border around data; `physical` for a rimless hole; otherwise the
  /// classification's type.
  Loop_type type = Loop_type::unknown;
  /// A hole, not an outer border.
  bool is_hole() const { return type != Loop_type::outer; }
  /// The dot array and chains of the reported boundary (computed for outer borders too).
  Hole_classification classification;
  /// The minimal 1-cycle, when the topology sees the loop.
  std::optional<Loop_boundary> minimal;
  /// Its constriction by the max-angle vertices (ALGORITHMS.md section 5), with `minimal`.
  std::optional<Loop_boundary> constricted;
  /// The boundary-graph loop (breadth-first search), when the features see the loop.
  std::optional<Loop_boundary> search;
  /// A hole with no rim in the cloud (a fully sampled handle): its loop runs over the surface
  /// around the hole, not on a boundary, so its vertices are not boundary points.
  bool rimless = false;
  /// The reported boundary among the three (never `tightest`).
  Boundary_kind chosen = Boundary_kind::search;
  /// The reported boundary. \pre the loop has the `chosen` boundary.
  const Loop_boundary& boundary() const;
};

/// The per-point results, indexed by point id.
struct Point_results
{
  /// The normals used: the user's, or PCA estimates.
  Normal_vectors normals;
  /// The boundary probability Pi and its parts.
  std::vector<Boundary_criteria> criteria;
  /// The thesis' point classification (Pi > tau with both max-angle vertices): the vertices of
  /// the boundary graph.
  Boundary_candidates candidates;
  /// The reported boundary points, ascending: every vertex of a reported boundary (rimless
  /// holes excepted), of its loop's search boundary and of the open chains, and the rim band
  /// (candidates within Detection_options::rim_band_factor spacings of such a vertex).
  std::vector<Point_id> boundary_points;
  /// The index in Detection::loops of the loop a point is on (its reported boundary), or -1.
  std::vector<std::int32_t> loop_of_point;
};

/// How the run went: scales, counts, timings and what the user should know.
struct Detection_diagnostics
{
  /// The average spacing, the radius epsilon and k used.
  Neighborhood_scale scale;
  /// Coefficient of variation of the nearest-neighbour distances (core/spacing.h).
  double sampling_irregularity = 0;
  /// Betti numbers at epsilon (methods using the topology only).
  std::optional<std::size_t> betti_0;
  /// See betti_0.
  std::optional<std::size_t> betti_1;
  /// Edges of the neighbourhood graph.
  std::size_t graph_edges = 0;
  /// Edges of the boundary graph.
  std::size_t boundary_graph_edges = 0;
  /// Breadth-first searches run by the loop extraction.
  std::size_t searches = 0;
  /// Seconds per stage, in run order.
  Stage_seconds seconds;
  /// One sentence each: points without neighbours, a cloud in several pieces, borders that
  /// close no loop, holes whose boundary is open or whose type is unknown.
  std::vector<std::string> warnings;
};

/// Everything the detection found, and with what.
struct Detection
{
  /// The options used: the caller's, with the radius and k the data gave
  /// (neighborhood.epsilon and neighborhood.k as in diagnostics.scale).
  Detection_options options;
  /// Whether the normals came from the caller (else they were estimated).
  bool user_normals = false;
  /// True when the progress callback cancelled the run: then only `options` and
  /// `diagnostics.seconds` are filled.
  bool interrupted = false;
  /// Holes and outer borders, in a deterministic order (by smallest vertex of the reported
  /// boundary).
  std::vector<Detected_loop> loops;
  /// Boundary chains that close no loop (see Detection_options::chain_rule) and notches of
  /// longer borders (see notch_fraction): their vertices are boundary points, not loops.
  std::vector<std::vector<Point_id>> open_chains;
  /// The open chains that are outer borders no loop closes (a scan's silhouette broken along a
  /// grazing or folded stretch; see doc/design.md "Open outer borders"), in open_chains' order:
  /// reported as open borders of type outer. loops.txt lists them after the loops.
  std::vector<std::vector<Point_id>> open_outer_borders;
  /// Normals, probabilities, candidates, boundary points, loop of each point.
  Point_results per_point;
  /// Scale, Betti numbers, counts, seconds, warnings.
  Detection_diagnostics diagnostics;
};

/// The number of loops of `detection` that are holes (not outer borders).
std::size_t count_holes(const Detection& detection);

/// Runs the pipeline (ALGORITHMS.md sections 0-7). `normals`, when given (one per point, any
/// non-zero length), are used instead of estimated ones. `progress` is called as each stage
/// starts; when it returns false the run stops there and the result is `interrupted`. The
/// stages run on the points in their Hilbert order (Spatial_order); the result names the
/// caller's ids.
/// \throws std::invalid_argument for bad options or inputs (fewer than 2 points, a coordinate
///         or a normal that is not finite, a zero normal, the wrong number of normals).
Detection detect_holes_in_coordinates(const Point_coordinates& points,
                                      const Detection_options& options = {},
                                      const Normal_vectors* normals = nullptr,
                                      Execution execution = Execution::sequential,
                                      const Progress_callback& progress = {});

/// The same from the scale pass of the points (nearest.points()), found for
/// options.neighborhood.k: its tree and searches make the graph (and are used up). The points
/// run in the order given; when they are the caller's arranged in `order`
/// (Spatial_order::arrange, the normals too), the result is in the caller's ids.
Detection detect_holes_in_coordinates(Nearest_neighbors&& nearest,
                                      const Detection_options& options = {},
                                      const Normal_vectors* normals = nullptr,
                                      Execution execution = Execution::sequential,
                                      const Progress_callback& progress = {},
                                      const Spatial_order* order = nullptr);

} // namespace holes3d

#endif // HOLES3D_CORE_DETECTION_H
