// Synthetic scenes with exact ground truth: analytic surfaces sampled uniformly at random, on a
// jittered grid or, for one-sided scans, along the scan lines of a sensor (orthographic or
// pinhole); noise, shuffled point order, and per hole its rim points (the samples near the true
// rim curve), centre, axis and type. The ground truth follows the holebench format
// (../shared/eval/README.md, "holebench-gt/1").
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
  mug,
  /// A one-layer tube (radius 0.3, centre line 1.5 long) bent by an angle, in a general pose:
  /// two end openings.
  bent_pipe,
  /// A closed spheroid (semi-axes 0.75, 0.75, 1.1) in a general pose with many small circular
  /// missing-data holes (radii 3 to 8 spacings).
  spheroid_holes,
  /// A closed non-convex blob (a peanut 2.8 long with bumps) in a general pose with many small
  /// circular missing-data holes (radii 3 to 8 spacings); uniform sampling only.
  blob_holes,
  /// A fully sampled thick-walled pipe (outer radius 0.4, length 1.2) in a general pose: the bore
  /// has crease rims only.
  thick_pipe
};

/// How the surface is sampled.
enum class Scene_sampling {
  /// Uniform random over the surface area.
  uniform,
  /// One point per cell of a grid on each surface patch (cells of equal area), placed at random
  /// in the middle half of its cell per direction.
  grid,
  /// Scans only: the first surface point on each ray of the sensor's grid of rays, spaced twice
  /// as far across the scan lines as along them; the density on the surface falls with the
  /// grazing angle, the noise is along the ray.
  scanlines
};

/// The kind's name as the command line spells it ("plane_holes", ...).
const char* to_string(Scene_kind kind);

/// Every kind, in declaration order.
const std::vector<Scene_kind>& scene_kinds();

/// "uniform", "grid", "scanlines".
const char* to_string(Scene_sampling sampling);
const std::vector<Scene_sampling>& scene_samplings();

/// Whether the kind is a one-sided scan (it has a sensor: view angle, perspective, scan lines).
bool is_scan(Scene_kind kind);

/// The point count of a kind when Scene_options::points is 0 (3000 to 25000).
std::size_t default_scene_points(Scene_kind kind);

/// Point counts generate_scene accepts.
constexpr std::size_t minimum_scene_points = 500;
constexpr std::size_t maximum_scene_points = 10000000;
/// Largest Scene_options::noise (one spacing: beyond it the rims lose their meaning).
constexpr double maximum_scene_noise = 1;

/// The shape and sensor options are empty for "the kind's default"; each applies to some kinds
/// only (check_scene_options says which).
struct Scene_options
{
  /// Points in the cloud (grid and scan lines: within 1 %, their spacing is fitted to it); 0:
  /// default_scene_points(kind).
  std::size_t points = 0;
  /// Gaussian noise, sigma as a fraction of the nominal spacing: along the true normal, or along
  /// the sensor ray for scan lines.
  double noise = 0.1;
  std::uint64_t seed = 1;
  Scene_sampling sampling = Scene_sampling::uniform;
  /// Scans: degrees between the view direction and the object's axis (the plate's normal, the
  /// torus axis), tilted in the xz plane.
  std::optional<double> view_angle;
  /// Scans: a pinhole sensor at this distance from the object's centre (scene units; the plate
  /// is 1.6 long, the torus 1.8 across); empty: orthographic.
  std::optional<double> perspective;
  /// Drilled plates: the plate's thickness; thick_pipe: the wall's.
  std::optional<double> thickness;
  /// bent_pipe: the angle between the two end axes, in degrees.
  std::optional<double> bend;
  /// spheroid_holes, blob_holes: the number of holes; plate_drilled_scan: small missing-data
  /// holes on the top (radii 1.5 to 3 spacings) besides the drilled one and the large dropout.
  std::optional<std::size_t> holes;
};

/// The options of `kind` with its defaults filled in: points, and every shape and sensor option
/// that applies to the kind (perspective stays empty: orthographic); the others stay empty.
Scene_options default_scene_options(Scene_kind kind);

/// Checks the options against the kind.
/// \throws std::invalid_argument whose message starts with the option's name as the command
///         line spells it, without the dashes ("view-angle: ..."), when an option does not apply
///         to the kind or is out of its range.
void check_scene_options(Scene_kind kind, const Scene_options& options);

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
  /// The options it was made with, defaults filled in (default_scene_options).
  Scene_options options;
  /// Noisy positions (the detector input) and the true unit normals, in the same shuffled order.
  /// Normals of scans face the sensor; of closed and one-layer surfaces, outwards.
  Point_coordinates points;
  Point_coordinates normals;
  /// Nominal sample spacing h = sqrt(sampled area / points), and the median distance from a
  /// point to its nearest other point.
  double spacing = 0;
  double spacing_median_nn = 0;
  /// Rim points lie within rim_band x spacing of the true rim curve (1.5); for scan lines
  /// within rim_band = 1 ray of it, measured in the sensor's grid of rays: the border pixels of
  /// the range image (at a grazing border the rows lie many spacings apart on the surface).
  double rim_band = 1.5;
  bool rim_band_in_rays = false;
  /// Grid sampling: the jitter, as a fraction of a cell; scan lines: the spacing of the lines
  /// over the spacing of the points along them.
  double jitter = 0;
  double anisotropy = 1;
  /// Scan lines: the spacing of the rays along a line, a length on the plane through the
  /// object's centre across the view (orthographic) or a tangent of an angle (pinhole). The
  /// lines run along the y axis projected on that plane (x when the view is near y), the rays
  /// of a line through the grid point (i, j) cross it at i ray_step along and j ray_step
  /// anisotropy across (the view direction crossed with "along"), about the centre.
  double ray_step = 0;
  /// Scans: the point the sensor looks at (the object's centre).
  std::array<double, 3> sensor_center{};
  /// Noise sigma, absolute and as a fraction of the spacing.
  double noise_sigma = 0;
  double noise_sigma_relative = 0;
  /// One-sided scans: direction from the object's centre towards the sensor, and the pinhole's
  /// position (empty: orthographic); points whose normal makes more than grazing_limit_degrees
  /// with the ray, or that the surface occludes, are not seen.
  std::optional<std::array<double, 3>> view_direction;
  std::optional<std::array<double, 3>> sensor_position;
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
/// \throws std::invalid_argument as check_scene_options, and when the kind's holes do not fit
///         (too many for the surface).
Scene generate_scene(Scene_kind kind, const Scene_options& options = {});

} // namespace holes3d::tools

#endif // HOLES3D_TOOLS_SYNTHETIC_SCENES_H
