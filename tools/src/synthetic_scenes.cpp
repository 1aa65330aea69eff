#include <holes3d/tools/synthetic_scenes.h>

#include "scene_plan.h"
#include "scene_rims.h"
#include "scene_sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace holes3d::tools {

namespace {

using namespace scenes;

Scene_plan plan_of(Scene_kind kind, const Scene_options& options, Random& random)
{
  switch (kind) {
  case Scene_kind::plane_holes:
    return plane_holes();
  case Scene_kind::sphere_caps:
    return sphere_caps();
  case Scene_kind::plate_drilled_scan:
    return plate_drilled_scan(options, random);
  case Scene_kind::plate_drilled_full:
    return plate_drilled_full(options);
  case Scene_kind::torus_scan:
    return torus_scan(options);
  case Scene_kind::torus_full:
    return torus_full();
  case Scene_kind::pipe:
    return pipe();
  case Scene_kind::mug:
    return mug();
  case Scene_kind::bent_pipe:
    return bent_pipe(options);
  case Scene_kind::spheroid_holes:
    return spheroid_holes(options, random);
  case Scene_kind::blob_holes:
    return blob_holes(options, random);
  case Scene_kind::thick_pipe:
    return thick_pipe(options);
  }
  throw std::invalid_argument("generate_scene: unknown kind");
}

/// "NAME: must be between LOW and HIGH[ UNIT][ for KIND], got VALUE" unless low <= value <= high.
void check_range(const char* name, double value, double low, double high, const std::string& unit,
                 const std::string& kind = "")
{
  if (value >= low && value <= high)
    return;
  throw std::invalid_argument(std::string(name) + ": must be between " + number_text(low) +
                              " and " + number_text(high) + (unit.empty() ? "" : " " + unit) +
                              (kind.empty() ? "" : " for " + kind) + ", got " + number_text(value));
}

/// "NAME: WHAT applies to KINDS only" when the option is given for another kind.
void check_applies(const char* name, bool given, bool applies, const std::string& kinds,
                   const std::string& what = "")
{
  if (given && !applies)
    throw std::invalid_argument(std::string(name) + ": " + (what.empty() ? "" : what + " ") +
                                "applies to " + kinds + " only");
}

/// The options with the kind's defaults in place of the empty ones.
Scene_options resolved(Scene_kind kind, const Scene_options& given)
{
  const Scene_options defaults = default_scene_options(kind);
  Scene_options options = given;
  if (options.points == 0)
    options.points = defaults.points;
  for (auto member : {&Scene_options::view_angle, &Scene_options::thickness, &Scene_options::bend})
    if (!(options.*member))
      options.*member = defaults.*member;
  if (!options.holes)
    options.holes = defaults.holes;
  return options;
}

/// To 6 decimals, as the nearest double to the decimal (so that it prints short).
double rounded(double value)
{
  return std::round(value * 1e6) / 1e6;
}

Vector_3 rounded(const Vector_3& v)
{
  return {rounded(v[0]), rounded(v[1]), rounded(v[2])};
}

} // namespace

const char* to_string(Scene_kind kind)
{
  switch (kind) {
  case Scene_kind::plane_holes:
    return "plane_holes";
  case Scene_kind::sphere_caps:
    return "sphere_caps";
  case Scene_kind::plate_drilled_scan:
    return "plate_drilled_scan";
  case Scene_kind::plate_drilled_full:
    return "plate_drilled_full";
  case Scene_kind::torus_scan:
    return "torus_scan";
  case Scene_kind::torus_full:
    return "torus_full";
  case Scene_kind::pipe:
    return "pipe";
  case Scene_kind::mug:
    return "mug";
  case Scene_kind::bent_pipe:
    return "bent_pipe";
  case Scene_kind::spheroid_holes:
    return "spheroid_holes";
  case Scene_kind::blob_holes:
    return "blob_holes";
  case Scene_kind::thick_pipe:
    return "thick_pipe";
  }
  return "unknown";
}

const std::vector<Scene_kind>& scene_kinds()
{
  static const std::vector<Scene_kind> kinds = {Scene_kind::plane_holes,
                                                Scene_kind::sphere_caps,
                                                Scene_kind::plate_drilled_scan,
                                                Scene_kind::plate_drilled_full,
                                                Scene_kind::torus_scan,
                                                Scene_kind::torus_full,
                                                Scene_kind::pipe,
                                                Scene_kind::mug,
                                                Scene_kind::bent_pipe,
                                                Scene_kind::spheroid_holes,
                                                Scene_kind::blob_holes,
                                                Scene_kind::thick_pipe};
  return kinds;
}

const char* to_string(Scene_sampling sampling)
{
  switch (sampling) {
  case Scene_sampling::uniform:
    return "uniform";
  case Scene_sampling::grid:
    return "grid";
  case Scene_sampling::scanlines:
    return "scanlines";
  }
  return "unknown";
}

const std::vector<Scene_sampling>& scene_samplings()
{
  static const std::vector<Scene_sampling> samplings = {
      Scene_sampling::uniform, Scene_sampling::grid, Scene_sampling::scanlines};
  return samplings;
}

bool is_scan(Scene_kind kind)
{
  return kind == Scene_kind::plate_drilled_scan || kind == Scene_kind::torus_scan;
}

std::size_t default_scene_points(Scene_kind kind)
{
  switch (kind) {
  case Scene_kind::pipe:
    return 3000;
  case Scene_kind::bent_pipe:
    return 5000;
  case Scene_kind::plane_holes:
  case Scene_kind::sphere_caps:
  case Scene_kind::plate_drilled_full:
    return 16000;
  case Scene_kind::spheroid_holes:
    return 20000;
  case Scene_kind::blob_holes:
    return 25000;
  default:
    return 12000;
  }
}

Scene_options default_scene_options(Scene_kind kind)
{
  Scene_options options;
  options.points = default_scene_points(kind);
  switch (kind) {
  case Scene_kind::plate_drilled_scan:
    options.view_angle = 35;
    options.thickness = 0.15;
    options.holes = 0;
    break;
  case Scene_kind::plate_drilled_full:
    options.thickness = 0.15;
    break;
  case Scene_kind::torus_scan:
    options.view_angle = 20;
    break;
  case Scene_kind::bent_pipe:
    options.bend = 120;
    break;
  case Scene_kind::spheroid_holes:
  case Scene_kind::blob_holes:
    options.holes = 30;
    break;
  case Scene_kind::thick_pipe:
    options.thickness = 0.15;
    break;
  default:
    break;
  }
  return options;
}

void check_scene_options(Scene_kind kind, const Scene_options& options)
{
  const std::string name = to_string(kind);
  if (options.points != 0)
    check_range("points", static_cast<double>(options.points),
                static_cast<double>(minimum_scene_points),
                static_cast<double>(maximum_scene_points), "");
  check_range("noise", options.noise, 0, maximum_scene_noise, "(a fraction of the spacing)");
  const std::string scans = "the scans (plate_drilled_scan, torus_scan)";
  check_applies("sampling", options.sampling == Scene_sampling::scanlines, is_scan(kind), scans,
                "scanlines");
  if (kind == Scene_kind::blob_holes && options.sampling == Scene_sampling::grid)
    throw std::invalid_argument("sampling: grid does not apply to blob_holes (its surface has "
                                "no area-preserving map)");
  check_applies("view-angle", options.view_angle.has_value(), is_scan(kind), scans);
  check_applies("perspective", options.perspective.has_value(), is_scan(kind), scans);
  if (options.view_angle)
    // The torus's hole stays open to the sensor up to about 58 degrees, and up to 55 the torus
    // does not occlude itself; the plate's top stays within the 85 degree grazing limit.
    check_range("view-angle", *options.view_angle, 0, kind == Scene_kind::torus_scan ? 55 : 80,
                "degrees", name);
  if (options.perspective)
    check_range("perspective", *options.perspective, 2, 1000, "(the sensor's distance)", name);
  const bool plate =
      kind == Scene_kind::plate_drilled_scan || kind == Scene_kind::plate_drilled_full;
  check_applies("thickness", options.thickness.has_value(), plate || kind == Scene_kind::thick_pipe,
                "plate_drilled_scan, plate_drilled_full and thick_pipe");
  if (options.thickness)
    check_range("thickness", *options.thickness, plate ? 0.05 : 0.04, plate ? 0.6 : 0.3, "", name);
  check_applies("bend", options.bend.has_value(), kind == Scene_kind::bent_pipe, "bent_pipe");
  if (options.bend)
    check_range("bend", *options.bend, 0, 180, "degrees", name);
  const bool closed = kind == Scene_kind::spheroid_holes || kind == Scene_kind::blob_holes;
  check_applies("holes", options.holes.has_value(),
                closed || kind == Scene_kind::plate_drilled_scan,
                "spheroid_holes, blob_holes and plate_drilled_scan");
  if (options.holes)
    check_range("holes", static_cast<double>(*options.holes), closed ? 1 : 0, closed ? 60 : 40, "",
                name);
}

Scene generate_scene(Scene_kind kind, const Scene_options& given)
{
  check_scene_options(kind, given);
  const Scene_options options = resolved(kind, given);
  Random random(options.seed);
  Scene_plan plan = plan_of(kind, options, random);
  const Sampled_surface sampled = sample_surface(plan, options.sampling, options.points, random);
  const std::vector<Sample>& samples = sampled.samples;
  const std::size_t n = samples.size();

  Scene scene;
  scene.kind = kind;
  scene.seed = options.seed;
  scene.options = options;
  scene.spacing = std::sqrt(sampled.area / static_cast<double>(n));
  scene.noise_sigma_relative = options.noise;
  scene.noise_sigma = options.noise * scene.spacing;
  if (plan.sensor) {
    scene.view_direction = plan.sensor->direction;
    scene.sensor_position = plan.sensor->position;
    scene.sensor_center = plan.sensor->center;
  }
  scene.jitter = options.sampling == Scene_sampling::grid ? grid_jitter : 0;
  scene.anisotropy = options.sampling == Scene_sampling::scanlines ? scanline_anisotropy : 1;
  scene.ray_step = sampled.ray_step;
  scene.posed = plan.posed;
  scene.note = plan.note;

  // Rims from the noise-free positions: each point within the band goes to its nearest curve;
  // for scan lines both measured in the sensor's grid of rays.
  Point_coordinates clean(n);
  for (std::size_t i = 0; i < n; ++i)
    clean[i] = samples[i].position;
  scene.rim_band_in_rays = static_cast<bool>(sampled.sensor_grid);
  if (scene.rim_band_in_rays)
    scene.rim_band = 1;
  std::vector<Point_coordinates> curves;
  for (Hole_plan& hole : plan.holes) {
    hole.hole.curve = hole.curve(scene.spacing / 10);
    curves.push_back(hole.hole.curve);
  }
  std::vector<std::int64_t> nearest_hole;
  if (scene.rim_band_in_rays) {
    Point_coordinates grid_points(n);
    for (std::size_t i = 0; i < n; ++i)
      grid_points[i] = sampled.sensor_grid(clean[i]);
    for (Point_coordinates& curve : curves)
      for (Vector_3& c : curve)
        c = sampled.sensor_grid(c);
    nearest_hole = nearest_curves(grid_points, curves, scene.rim_band);
  } else {
    nearest_hole = nearest_curves(clean, curves, scene.rim_band * scene.spacing);
  }

  // Noise along the normal (along the ray for scan lines), then a shuffle (the rims follow
  // through `position_of`).
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  for (std::size_t i = n - 1; i > 0; --i)
    std::swap(order[i], order[random.below(i + 1)]);
  std::vector<std::size_t> position_of(n);
  for (std::size_t i = 0; i < n; ++i)
    position_of[order[i]] = i;
  scene.points.resize(n);
  scene.normals.resize(n);
  scene.boundary_labels.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const Sample& s = samples[order[i]];
    const Vector_3& direction = sampled.rays.empty() ? s.normal : sampled.rays[order[i]];
    scene.points[i] = s.position + (scene.noise_sigma * random.normal()) * direction;
    scene.normals[i] = s.normal;
  }

  std::vector<std::vector<std::size_t>> members(plan.holes.size());
  for (std::size_t i = 0; i < n; ++i)
    if (nearest_hole[i] >= 0)
      members[static_cast<std::size_t>(nearest_hole[i])].push_back(i);
  for (std::size_t h = 0; h < plan.holes.size(); ++h) {
    Scene_hole& hole = plan.holes[h].hole;
    hole.id = static_cast<std::int64_t>(h);
    if (plan.holes[h].center_from_rim && !members[h].empty()) {
      Vector_3 sum{0, 0, 0};
      for (std::size_t i : members[h])
        sum = sum + clean[i];
      hole.center = (1.0 / static_cast<double>(members[h].size())) * sum;
    }
    hole.center = rounded(hole.center);
    hole.axis = rounded(hole.axis);
    if (hole.radius)
      hole.radius = rounded(*hole.radius);
    if (hole.match_by_winding) {
      hole.match_by_winding->center = hole.center;
      hole.match_by_winding->axis = hole.axis;
    }
    const auto [e1, e2] = frame(normalized(hole.axis));
    std::vector<std::pair<double, Point_id>> by_angle;
    for (std::size_t i : members[h]) {
      const Vector_3 d = clean[i] - hole.center;
      by_angle.emplace_back(std::atan2(dot(d, e2), dot(d, e1)),
                            static_cast<Point_id>(position_of[i]));
    }
    std::sort(by_angle.begin(), by_angle.end());
    for (const auto& [angle, id] : by_angle) {
      hole.rim.push_back(id);
      if (hole.rim_role == Rim_role::boundary)
        scene.boundary_labels[id] = hole.id;
    }
    scene.holes.push_back(std::move(hole));
  }
  // Cells of two spacings: almost every nearest neighbour is in the next cells.
  scene.spacing_median_nn = median_nearest_distance(scene.points, 2 * scene.spacing);
  return scene;
}

} // namespace holes3d::tools
