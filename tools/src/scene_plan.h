// What a scene is made of before it is sampled: surface patches, which samples the cloud keeps,
// the sensor of a scan, and the holes with their true rim curves.
#ifndef HOLES3D_TOOLS_SCENE_PLAN_H
#define HOLES3D_TOOLS_SCENE_PLAN_H

#include "scene_curves.h"
#include "scene_patches.h"

#include <holes3d/tools/synthetic_scenes.h>

#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace holes3d::tools::scenes {

/// The sensor of a one-sided scan: orthographic (parallel rays along -direction) or a pinhole
/// at `position`.
struct Sensor
{
  /// Unit vector from the object towards the sensor.
  Vector_3 direction{0, 0, 1};
  std::optional<Vector_3> position;
  /// What it looks at, and the radius of a ball about it that holds the object.
  Vector_3 center{0, 0, 0};
  double reach = 1;
  /// Surfaces more oblique than this to the ray are not seen.
  double grazing_cos = std::cos(degrees(85));

  /// Unit vector from p towards the sensor.
  Vector_3 towards(const Vector_3& p) const
  {
    return position ? normalized(*position - p) : direction;
  }
  /// Whether the sample's surface faces the sensor within the grazing limit.
  bool faces(const Sample& s) const { return dot(s.normal, towards(s.position)) > grazing_cos; }
};

/// A hole while the scene is built: metadata, and its rim curve as a function of the spacing.
struct Hole_plan
{
  Scene_hole hole;
  /// Dense samples of the rim curve, at most `step` apart.
  std::function<Point_coordinates(double step)> curve;
  /// Outer borders: the centre is the mean of the rim points.
  bool center_from_rim = false;
};

struct Scene_plan
{
  std::vector<Patch> patches;
  /// Whether a drawn sample is part of the cloud (not in a removed region, seen by the sensor).
  std::function<bool(const Sample&)> keep = [](const Sample&) { return true; };
  /// Scans: whether the surface is there to stop a ray (seen or not, recorded or not).
  Surface_test exists = [](const Sample&) { return true; };
  std::vector<Hole_plan> holes;
  std::optional<Sensor> sensor;
  bool posed = false;
  std::string note;
};

Hole_plan circle_hole(Loop_type type, std::string shape, const Vector_3& center,
                      const Vector_3& axis, double radius);
Hole_plan outer_border(std::string shape, const Vector_3& axis,
                       std::function<Point_coordinates(double)> curve);
Hole_plan axis_only_hole(std::string shape, const Vector_3& center, const Vector_3& axis,
                         double radius, double max_radius, double max_axial, std::string note);

/// "%g" of a value, for notes.
std::string number_text(double value);

// The plans of the kinds take the options with the kind's defaults filled in (points too); the
// holes of plate_drilled_scan, spheroid_holes and blob_holes are sized by sqrt(area / points)
// and placed at random.

/// Plans of the scans and their fully sampled variants (scene_scans.cpp).
Scene_plan plate_drilled_scan(const Scene_options& options, Random& random);
Scene_plan plate_drilled_full(const Scene_options& options);
Scene_plan torus_scan(const Scene_options& options);
Scene_plan torus_full();

/// Plans of the other objects (scene_objects.cpp).
Scene_plan plane_holes();
Scene_plan sphere_caps();
Scene_plan pipe();
Scene_plan mug();
Scene_plan bent_pipe(const Scene_options& options);
Scene_plan spheroid_holes(const Scene_options& options, Random& random);
Scene_plan blob_holes(const Scene_options& options, Random& random);
Scene_plan thick_pipe(const Scene_options& options);

} // namespace holes3d::tools::scenes

#endif // HOLES3D_TOOLS_SCENE_PLAN_H
