// Sampling a planned scene: uniform random draws, a jittered grid on the patches, or the scan
// lines of its sensor.
#ifndef HOLES3D_TOOLS_SCENE_SAMPLING_H
#define HOLES3D_TOOLS_SCENE_SAMPLING_H

#include "scene_plan.h"

#include <cstddef>
#include <functional>
#include <vector>

namespace holes3d::tools::scenes {

/// Grid sampling: each point is moved from its cell's centre by up to this fraction of the cell
/// (uniformly, per direction).
constexpr double grid_jitter = 0.5;
/// Scan lines: the spacing of the lines over the spacing of the rays along a line.
constexpr double scanline_anisotropy = 2;

struct Sampled_surface
{
  /// The kept samples, exactly the points asked for when uniform, within 1 % of them for the
  /// grid and the scan lines (whose spacing is adjusted to the count).
  std::vector<Sample> samples;
  /// Scan lines: per sample, the unit ray direction (the noise goes along it); else empty.
  std::vector<Vector_3> rays;
  /// The surface area the samples stand for.
  double area = 0;
  /// Scan lines: the spacing of the rays along a line (Scene::ray_step), and a position's
  /// coordinates in the sensor's grid of rays (one unit per ray, 0 in z); else 0 and empty.
  double ray_step = 0;
  std::function<Vector_3(const Vector_3&)> sensor_grid;
};

/// \throws std::invalid_argument for scan lines without a sensor.
Sampled_surface sample_surface(const Scene_plan& plan, Scene_sampling sampling, std::size_t points,
                               Random& random);

} // namespace holes3d::tools::scenes

#endif // HOLES3D_TOOLS_SCENE_SAMPLING_H
