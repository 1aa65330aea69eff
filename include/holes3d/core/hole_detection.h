// The detection pipeline on point coordinates: neighbourhoods, normals, boundary criteria,
// boundary graph and loops, the topological cycles that seed and check them, constriction and
// metrics (ALGORITHMS.md sections 0-6). The front ends and the CLI call this.
#ifndef HOLES3D_CORE_HOLE_DETECTION_H
#define HOLES3D_CORE_HOLE_DETECTION_H

#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/boundary_graph.h>
#include <holes3d/core/hole_classification.h>
#include <holes3d/core/loop_metrics.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/types.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace holes3d {

/// Which evidence makes the loops.
enum class Detection_method {
  /// Boundary-graph loops seeded by the minimal 1-cycles, plus unseeded loops where the
  /// topology sees no class (outer borders, the one hole of a closed scan).
  combined,
  /// Boundary-graph loops from every vertex, no topology.
  feature,
  /// Minimal 1-cycles (and their constriction) only.
  topological
};

inline Neighborhood_options default_detection_neighborhood()
{
  Neighborhood_options options;
  options.k = 24;
  return options;
}

inline Boundary_criteria_options default_detection_criteria()
{
  Boundary_criteria_options options;
  options.gaussian_width_factor = 1;
  return options;
}

/// The three boundaries of a hole (thesis chapter 3), and the default choice among them.
enum class Boundary_kind {
  /// The tightest closed loop on the rim among those the hole has.
  tightest,
  minimal,
  search,
  constricted
};

/// Whose least-squares plane is a hole's plane in the classification (section 7).
enum class Hole_plane {
  /// The reported boundary's own (ALGORITHMS.md, the thesis).
  boundary,
  /// The hole's opening: its constricted (else minimal) 1-cycle when that is closed and winds
  /// around the reported boundary's axis, else the boundary's own. Where a scan sees into a
  /// through-hole, the boundary follows the data down the wall on the far side and its own
  /// plane tilts towards the wall; the tightest loop around the hole runs round its mouth.
  opening
};

const char* to_string(Detection_method method);
const char* to_string(Boundary_kind kind);
const char* to_string(Hole_plane plane);

/// Defaults differ from ALGORITHMS.md sections 0 and 4 where the data say so (doc/design.md,
/// figures in doc/benchmarks.md): k = 24 (k = 12 leaves the criteria too noisy on random
/// sampling) and Gaussian width r_p (r_p / 3 weighs one or two neighbours only).
struct Detection_options
{
  Neighborhood_options neighborhood = default_detection_neighborhood();
  Boundary_criteria_options criteria = default_detection_criteria();
  /// tau of the point classification.
  double threshold = 0.3;
  Boundary_graph_options graph;
  Detection_method method = Detection_method::combined;
  Boundary_kind boundary = Boundary_kind::tightest;
  Reduction reduction = Reduction::optimised;
  /// Surface or physical from the dot array of each hole's reported boundary (section 7).
  Classification_options classification;
  Hole_plane hole_plane = Hole_plane::opening;
  /// A loop is outer when its interior occupancy exceeds this (or the data lie inside it).
  double outer_occupancy = 0.5;
  /// Any other loop is a hole when its empty radius is at least this factor x the sampling
  /// irregularity x the local spacing (the mean r_p of its vertices); below, it surrounds no
  /// gap wider than the sampling's own, or it is a sliver. Random sampling (irregularity about
  /// 0.5) leaves empty circles of about one r_p, a mesh's vertices (about 0.15) much smaller.
  double min_hole_radius_factor = 2.5;
  /// `combined`: a minimal 1-cycle no boundary loop is near is a hole without a rim (a fully
  /// sampled handle) when its empty radius is at least this many local spacings; narrower ones
  /// are gaps of the sampling that the features do not confirm.
  double rimless_min_radius_factor = 2;
  /// A boundary-graph component that closes no loop still gives boundary points when its
  /// longest path has at least this many times the loop-length rule's minimum of vertices
  /// (a scan border broken on a grazing stretch); noise clusters are bushy, not long.
  double open_chain_factor = 8;
  /// Called with the name of each stage as it starts (the library never prints).
  std::function<void(const std::string& stage)> progress;
};

/// One boundary of a hole: vertex ids in loop order, and its metrics.
struct Hole_boundary
{
  std::vector<Point_id> vertices;
  Loop_metrics metrics;
};

struct Detected_hole
{
  /// `outer` for a border around data, `physical` for a rimless hole; otherwise the
  /// classification's type.
  Loop_type type = Loop_type::unknown;
  /// The dot array and chains of the reported boundary (also computed for outer borders).
  Hole_classification classification;
  /// The minimal 1-cycle and its constriction, when the topology sees the hole.
  std::optional<Hole_boundary> minimal;
  std::optional<Hole_boundary> constricted;
  /// The boundary-graph loop (breadth-first search), when the features see the hole.
  std::optional<Hole_boundary> search;
  /// A hole with no rim in the cloud (a fully sampled handle): its loop runs over the surface
  /// around the hole, not on a boundary, so its vertices are not boundary points.
  bool rimless = false;
  /// The one reported (never `tightest`).
  Boundary_kind chosen = Boundary_kind::search;
  const Hole_boundary& boundary() const;
};

struct Detection
{
  Neighborhood_scale scale;
  std::size_t graph_edges = 0;
  /// Coefficient of variation of the nearest-neighbour distances: about 0.15 for a mesh's
  /// vertices, 0.3 for a jittered grid, 0.5 for uniform random sampling.
  double sampling_irregularity = 0;
  /// Betti numbers at epsilon (methods using the topology only).
  std::optional<std::size_t> beta_0;
  std::optional<std::size_t> beta_1;
  Normal_vectors normals;
  std::vector<Boundary_criteria> criteria;
  Boundary_classification classification;
  std::size_t boundary_graph_edges = 0;
  /// Open boundary chains (see open_chain_factor): boundary points, not loops.
  std::vector<std::vector<Point_id>> open_chains;
  /// Breadth-first searches run by the loop extraction.
  std::size_t searches = 0;
  /// Holes and outer borders, in a deterministic order (by smallest vertex of the chosen loop).
  std::vector<Detected_hole> holes;
  /// The boundary points, ascending: every vertex of a reported boundary (rimless holes
  /// excepted), of its hole's search loop and of the open chains, and the rim band (boundary points
  /// within 2 spacings of such a vertex).
  std::vector<Point_id> boundary_points;
  /// Per point: the index in `holes` of the loop it is on, or -1.
  std::vector<std::int32_t> loop_of_point;
  /// Stage name and seconds, in run order.
  std::vector<std::pair<std::string, double>> seconds;
  /// What the user should know about this result, one sentence each: points without
  /// neighbours, a cloud in several pieces, borders that close no loop, holes whose boundary is
  /// open or whose type is unknown.
  std::vector<std::string> warnings;
};

/// Runs the pipeline. `normals`, when given (one per point), are used instead of estimated ones.
/// \throws std::invalid_argument for bad options or inputs (as the stages do).
Detection detect_holes_in_coordinates(const Point_coordinates& points,
                                      const Detection_options& options = {},
                                      const Normal_vectors* normals = nullptr,
                                      Execution execution = Execution::sequential);

} // namespace holes3d

#endif // HOLES3D_CORE_HOLE_DETECTION_H
