// Synthetic scenes with exact ground truth: analytic surfaces sampled uniformly at random (area
// proportional), one-sided scans, noise along the normal, shuffled point order, and per hole its
// rim points (the samples near the true rim curve), centre, axis and type. The ground truth
// follows the holebench format (../shared/eval/README.md, "holebench-gt/1").
#ifndef HOLES3D_TOOLS_SYNTHETIC_SCENES_H
#define HOLES3D_TOOLS_SYNTHETIC_SCENES_H

#include <holes3d/core/hole_classification.h>
#include <holes3d/core/types.h>
#include <holes3d/tools/evaluation.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace holes3d::tools {

enum class Scene_kind {
  /// A 2 x 2 square with four missing-data holes (three circles, one square).
  plane_holes,
  /// A unit sphere with three caps removed.
  sphere_caps,
  /// A 1.6 x 1 x 0.15 plate with a drilled through-hole and a missing-data hole, scanned from
  /// one side at 35 degrees.
  plate_drilled_scan,
  /// The same plate, watertight (every face sampled, no missing data).
  plate_drilled_full,
  /// A torus (radii 0.65 and 0.25) scanned from one side, 20 degrees off its axis.
  torus_scan,
  /// The same torus, fully sampled.
  torus_full,
  /// A one-layer open tube (radius 0.3, length 1.5) in a general pose.
  pipe,
  /// A one-layer mug: open cup (radius 0.4, height 0.9) with a handle.
  mug
};

/// The kind's name as the command line spells it ("plane_holes", ...).
const char* to_string(Scene_kind kind);

/// Every kind, in declaration order.
const std::vector<Scene_kind>& scene_kinds();

/// The point count of a kind when Scene_options::points is 0 (3000 to 16000).
std::size_t default_scene_points(Scene_kind kind);

/// Point counts generate_scene accepts.
constexpr std::size_t minimum_scene_points = 500;
constexpr std::size_t maximum_scene_points = 2000000;
/// Largest Scene_options::noise (one spacing: beyond it the rims lose their meaning).
constexpr double maximum_scene_noise = 1;

struct Scene_options
{
  /// Points in the cloud; 0: default_scene_points(kind).
  std::size_t points = 0;
  /// Gaussian noise along the true normal, sigma as a fraction of the nominal spacing.
  double noise = 0.1;
  std::uint64_t seed = 1;
};

struct Scene_hole
{
  std::int64_t id = 0;
  /// surface, physical or outer.
  Loop_type type = Loop_type::surface;
  /// The predicted types counted as correct (type first).
  std::vector<Loop_type> accept_types;
  /// Free text: "circle", "pipe-end", "scan-silhouette", ...
  std::string shape;
  /// Hole centre and unit axis (the through-axis or the hole plane's normal). For outer
  /// borders the centre is the mean of the rim points and the axis the view direction (or the
  /// surface normal).
  std::array<double, 3> center{};
  std::array<double, 3> axis{};
  /// Characteristic size (the radius of a circular hole); empty for outer borders.
  std::optional<double> radius;
  Rim_role rim_role = Rim_role::boundary;
  /// Point ids within rim_band x spacing of the true rim curve (noise-free positions), sorted by
  /// angle around the axis, ties by id. Empty for axis-only holes.
  std::vector<Point_id> rim;
  bool match_by_rim = true;
  /// Axis-only holes (fully sampled torus, mug handle, watertight plate): how a loop around them
  /// is recognised.
  std::optional<Winding_match> match_by_winding;
  /// Dense samples of the true rim curve (spacing / 10 apart); its pieces one after the other.
  Point_coordinates curve;
  std::string note;
};

struct Scene
{
  Scene_kind kind = Scene_kind::plane_holes;
  std::uint64_t seed = 0;
  /// Noisy positions (the detector input) and the true unit normals, in the same shuffled order.
  /// Normals of scans face the sensor; of closed and one-layer surfaces, outwards.
  Point_coordinates points;
  Point_coordinates normals;
  /// Nominal sample spacing h = sqrt(sampled area / points), and the median distance from a
  /// point to its nearest other point.
  double spacing = 0;
  double spacing_median_nn = 0;
  /// Rim points lie within rim_band x spacing of the true rim curve.
  double rim_band = 1.5;
  /// Noise sigma, absolute and as a fraction of the spacing.
  double noise_sigma = 0;
  double noise_sigma_relative = 0;
  /// One-sided scans: direction towards the sensor (orthographic); points whose normal makes
  /// more than grazing_limit_degrees with it, or that the surface occludes, are not seen.
  std::optional<std::array<double, 3>> view_direction;
  double grazing_limit_degrees = 85;
  /// Whether the object is in a general pose (not aligned with the coordinate axes).
  bool posed = false;
  std::string note;
  /// Holes and outer borders; ids are their positions.
  std::vector<Scene_hole> holes;
  /// Per point: the id of the hole whose rim (rim_role boundary) it belongs to, else -1.
  std::vector<std::int64_t> boundary_labels;
};

/// The scene of `kind`: the same options give the same scene, bit for bit (own random generator
/// and distributions, so no standard-library dependence; only the math library's sin, cos, log
/// could differ between platforms).
/// \throws std::invalid_argument if options.points is outside [minimum_scene_points,
///         maximum_scene_points] (and not 0) or options.noise is not in [0, maximum_scene_noise].
Scene generate_scene(Scene_kind kind, const Scene_options& options = {});

} // namespace holes3d::tools

#endif // HOLES3D_TOOLS_SYNTHETIC_SCENES_H
