// Every knob of the detection, with the defaults every entry point shares (the library's
// stages, detect_holes, the command line and the Python module).
#ifndef HOLES3D_CORE_DETECTION_OPTIONS_H
#define HOLES3D_CORE_DETECTION_OPTIONS_H

#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/boundary_graph.h>
#include <holes3d/core/hole_classification.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>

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

/// The three boundaries of a hole (thesis chapter 3), and the default choice among them.
enum class Boundary_kind {
  /// The tightest closed loop on the rim among those the hole has, passing over loops with
  /// less than half the vertices of the fullest (they cut across the rim).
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
  opening,
  /// The direction the hole is seen through when its boundary has one, else as `opening`: the
  /// boundary's normals are all nearly orthogonal to one direction h (a scan's occlusion
  /// contour, or a wall along the hole's axis) and the loop encloses area seen along h. An
  /// oblique scan of a through-hole has its rim on the silhouettes, whose normals are
  /// orthogonal to the sensor's rays, not to the loop's own plane.
  sight
};

/// Which points cover a loop when the judgement tells an outer border from a hole.
enum class Patch_rule {
  /// Every point reached from the loop through points projecting inside it on its plane.
  projection,
  /// Those of them near the loop (Patch_limits) whose normal faces along the loop's normal: a
  /// bent tube's far part or a bore's wall seen through the hole projects inside the opening,
  /// but does not span it. A hole that is the only border of its surface (no passage leads on
  /// from it) gets the projection rule's verdict when that says outer: a cup's deep bottom.
  facing
};

/// Which boundary-graph paths give boundary points besides the loops (open chains).
enum class Chain_rule {
  /// A greedy cover of each component by long paths: every long branch of a broken border
  /// (extract_chain_cover).
  chain_cover,
  /// The longest path of each long enough component (before issue 12; extract_open_chains).
  longest_path
};

/// Which normals the classification's dot array takes at a loop's vertices, when the normals
/// are estimated (a caller's normals are taken as they are).
enum class Rim_normals {
  /// The normal at the point of a least-squares quadric over its neighbourhood
  /// (refine_normals_by_quadric) where the quadric fits significantly better than a plane: at a
  /// border on a curved silhouette the plane of the one-sided neighbourhood tilts towards the
  /// surface inside (a torus's hole seen along its axis: 70 degrees from the axis, not 90).
  quadric,
  /// The estimated (PCA) normals, as in the thesis.
  plane
};

/// The option's name, as the command line and report.json spell it ("combined", ...).
const char* to_string(Detection_method method);
/// The option's name ("tightest", "minimal", "search", "constricted").
const char* to_string(Boundary_kind kind);
/// The option's name ("boundary", "opening", "sight").
const char* to_string(Hole_plane plane);
/// The option's name ("chain_cover", "longest_path").
const char* to_string(Chain_rule rule);
/// The option's name ("projection", "facing").
const char* to_string(Patch_rule rule);
/// The option's name ("quadric", "plane").
const char* to_string(Rim_normals normals);

/// The options of the whole detection. Defaults differ from ALGORITHMS.md sections 0 and 4
/// where the data say so (doc/design.md, figures in doc/benchmarks.md): k = 24 and Gaussian
/// width r_p (see Neighborhood_options and Boundary_criteria_options).
struct Detection_options
{
  /// k and the radius epsilon (0: epsilon_factor x the average spacing).
  Neighborhood_options neighborhood;
  /// The boundary probability's weights and kernels.
  Boundary_criteria_options criteria;
  /// tau: a point whose Pi and whose max-angle vertices' Pi exceed it is a boundary candidate.
  double threshold = 0.3;
  /// The boundary graph's thresholds.
  Boundary_graph_options graph;
  /// Which evidence makes the loops.
  Detection_method method = Detection_method::combined;
  /// Which boundary of each loop loops.txt and Detected_loop::boundary() give.
  Boundary_kind boundary = Boundary_kind::tightest;
  /// The persistence reduction (the plain one is the thesis', the oracle of the optimised one).
  Reduction reduction = Reduction::optimised;
  /// Surface or physical from the dot array of each hole's reported boundary (section 7).
  Hole_classification_options hole_classification;
  /// Whose plane is a hole's plane in the classification.
  Hole_plane hole_plane = Hole_plane::sight;
  /// Which normals the classification takes at the loops' vertices.
  Rim_normals rim_normals = Rim_normals::quadric;
  /// Which points of the patch a loop bounds count in its occupancy and empty circle. `facing`
  /// (bent tubes and thick plates seen at an angle); a loop that is the only border of its
  /// surface is judged by `projection` as well (Loop_judge::judge_sole_borders: a cup's rim).
  Patch_rule patch_rule = Patch_rule::facing;
  /// A loop is an outer border when its interior occupancy exceeds this (or the data lie
  /// inside it).
  double outer_occupancy = 0.5;
  /// Any other loop is a hole when its empty radius is at least this factor x the sampling
  /// irregularity x the local spacing (the mean r_p of its vertices); below, it surrounds no
  /// gap wider than the sampling's own, or it is a sliver. Random sampling (irregularity about
  /// 0.5) leaves empty circles of about one r_p, a mesh's vertices (about 0.1) much smaller.
  double min_hole_radius_factor = 2.5;
  /// `combined`: a minimal 1-cycle no boundary loop is near is a hole without a rim (a fully
  /// sampled handle) when its empty radius is at least this many local spacings; narrower ones
  /// are gaps of the sampling that the features do not confirm.
  double rimless_min_radius_factor = 2;
  /// Which boundary-graph paths that close no loop still give boundary points (a scan border
  /// broken on grazing stretches); noise clusters are bushy, not long.
  Chain_rule chain_rule = Chain_rule::chain_cover;
  /// `chain_cover`: every path of the greedy cover with at least this factor x the sampling
  /// irregularity (at least 1) x the loop-length rule's minimum of vertices. Noise strands grow
  /// with the irregularity (uniform random sampling about 0.5: 2.5 x the minimum; range scans
  /// about 0.08: 1 x).
  double chain_cover_factor = 5;
  /// `longest_path`: a component's longest path, when it has at least this many times the
  /// loop-length rule's minimum of vertices. Under either rule, the shortest open chain that
  /// is reported as an outer border (Detection::open_outer_borders): shorter pieces of a
  /// broken border stay boundary points.
  double open_chain_factor = 8;
  /// A candidate hole lying mostly on a boundary-graph component with more than 1 /
  /// notch_fraction times its vertices is a notch of a longer border (is_border_notch): no
  /// hole, its vertices are boundary points. 0: off (before issue 12).
  double notch_fraction = 0.1;
  /// The rim band: the candidates within this factor x the average spacing of a loop or open
  /// chain vertex are boundary points too (a loop threads one row of a rim that is often two
  /// points wide). 1.75 chosen on issue 12's choose half (2 before: the farther candidates of
  /// random sampling are mostly chance gaps inside the surface). 0: the vertices alone.
  double rim_band_factor = 1.75;
  /// Below this sampling irregularity the sampling is structured (range scans and scan lines
  /// 0.02-0.16, a mesh's vertices 0.1; a jittered grid 0.35, uniform random 0.5): a candidate
  /// is missing data, not a chance gap, and every candidate at structured_link_threshold linked
  /// to the reported boundary through such candidates within epsilon is a boundary point too
  /// (a scan border on a grazing stretch, a small hole that closes no loop). 0: off (before
  /// issue 12's stop 19).
  double structured_sampling_irregularity = 0.25;
  /// On structured sampling, the lower threshold of a hysteresis (Canny's edge linking): a
  /// point that passes the candidate test at it (its probability and its two max-angle
  /// vertices' above it) links to the reported boundary; at `threshold` or above only the
  /// candidates do. In [0, 1].
  double structured_link_threshold = 0.25;
};

/// \throws std::invalid_argument naming `function` and the option when a value is out of range
///         (the stages check their own options as they run).
void check_detection_options(const Detection_options& options, const char* function);

} // namespace holes3d

#endif // HOLES3D_CORE_DETECTION_OPTIONS_H
