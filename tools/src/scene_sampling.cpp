#include "scene_sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>

namespace holes3d::tools::scenes {

namespace {

/// Area-proportional draws over all patches, kept until `points` are in the cloud.
Sampled_surface uniform_samples(const Scene_plan& plan, std::size_t points, Random& random)
{
  std::vector<double> cumulative;
  double total_area = 0;
  for (const Patch& patch : plan.patches)
    cumulative.push_back(total_area += patch.area);
  Sampled_surface result;
  result.samples.reserve(points);
  std::size_t draws = 0;
  while (result.samples.size() < points) {
    const double at = random.uniform() * total_area;
    const std::size_t which = static_cast<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end() - 1, at) - cumulative.begin());
    Sample sample = plan.patches[which].draw(random);
    sample.patch = which;
    ++draws;
    if (plan.keep(sample))
      result.samples.push_back(sample);
    if (draws > 1000 * points && result.samples.size() < points / 100)
      throw std::logic_error("generate_scene: the scene keeps almost no sample");
  }
  result.area = total_area * static_cast<double>(points) / static_cast<double>(draws);
  return result;
}

/// Repeats `pass(step)` (a sampling whose count falls about as step^-2) with the step scaled
/// until the count is within 1 % of `points`, starting from a coarse pass at three times
/// `step`; steps known to give too many or too few points bound the next ones.
template <class Pass>
Sampled_surface fitted_to_count(std::size_t points, double step, Pass pass)
{
  const auto target = static_cast<double>(points);
  const double tolerance = std::max(1.0, target / 100);
  Sampled_surface coarse = pass(3 * step);
  if (coarse.samples.empty())
    throw std::logic_error("generate_scene: the scene keeps no sample");
  step = 3 * step * std::sqrt(static_cast<double>(coarse.samples.size()) / target);
  double too_many = 0, too_few = std::numeric_limits<double>::infinity();
  Sampled_surface result;
  for (int round = 0; round < 30; ++round) {
    result = pass(step);
    const auto count = static_cast<double>(result.samples.size());
    if (std::abs(count - target) <= tolerance)
      break;
    (count > target ? too_many : too_few) = step;
    const double next = step * std::sqrt(count / target);
    step = next > too_many && next < too_few ? next
           : std::isfinite(too_few)          ? (too_many + too_few) / 2
                                             : 2 * step;
  }
  return result;
}

/// One point per square cell of side `step` on each patch's area-preserving square (scaled to
/// lengths on the surface), at a random place in the middle `grid_jitter` of the cell per
/// direction; the cells of the last row and column reach past the patch, their points are kept
/// when they fall on it (so that the count follows the step smoothly).
Sampled_surface grid_samples(const Scene_plan& plan, std::size_t points, Random& random)
{
  double total_area = 0;
  for (const Patch& patch : plan.patches)
    total_area += patch.area;
  const auto pass = [&](double step) {
    Sampled_surface result;
    for (std::size_t p = 0; p < plan.patches.size(); ++p) {
      const Patch& patch = plan.patches[p];
      for (const Patch& piece :
           patch.grid_pieces.empty() ? std::vector<Patch>{patch} : patch.grid_pieces) {
        const double width = std::sqrt(piece.area / piece.aspect);
        const double height = std::sqrt(piece.area * piece.aspect);
        const auto na = static_cast<std::int64_t>(std::ceil(width / step));
        const auto nb = static_cast<std::int64_t>(std::ceil(height / step));
        for (std::int64_t i = 0; i < na; ++i)
          for (std::int64_t j = 0; j < nb; ++j) {
            const auto at = [&](std::int64_t cell, double length) {
              return (static_cast<double>(cell) + 0.5 + grid_jitter * (random.uniform() - 0.5)) *
                     step / length;
            };
            const double a = at(i, width);
            const double b = at(j, height);
            if (a >= 1 || b >= 1)
              continue;
            Sample sample = piece.map(a, b);
            sample.patch = p;
            if (plan.keep(sample)) {
              result.samples.push_back(sample);
              result.area += step * step;
            }
          }
      }
    }
    return result;
  };
  return fitted_to_count(points, std::sqrt(total_area / static_cast<double>(points)), pass);
}

/// The sensor's rays on a grid: scan lines along `along`, `scanline_anisotropy` times as far
/// apart as the rays on them. Orthographic rays start on a plane before the object; a pinhole's
/// pass through a grid on the image plane at unit distance. Each keeps its first surface point
/// when the sensor records it (Scene_plan::keep: facing, not in missing data).
Sampled_surface scanline_samples(const Scene_plan& plan, std::size_t points)
{
  if (!plan.sensor)
    throw std::invalid_argument("sampling: scan lines need a sensor (a scan kind)");
  for (const Patch& patch : plan.patches)
    if (!patch.intersect)
      throw std::logic_error("scanline_samples: a patch of the scan cannot be ray traced");
  const Sensor sensor = *plan.sensor;
  const Vector_3 d = sensor.direction;
  const Vector_3 helper = std::abs(d[1]) < 0.9 ? Vector_3{0, 1, 0} : Vector_3{1, 0, 0};
  const Vector_3 along = normalized(helper - dot(helper, d) * d);
  const Vector_3 across = cross(d, along);
  // Half the image's width: lengths (orthographic) or tangents of angles (pinhole).
  double half = sensor.reach;
  if (sensor.position) {
    const double distance = std::sqrt(squared_distance(*sensor.position, sensor.center));
    half = sensor.reach / std::sqrt(distance * distance - sensor.reach * sensor.reach);
  }
  const auto ray_at = [&](double x, double y) {
    if (sensor.position)
      return Ray{*sensor.position, normalized(x * along + y * across - d)};
    return Ray{sensor.center + (sensor.reach + 1) * d + x * along + y * across, -1.0 * d};
  };
  double last_step = 0;
  const auto pass = [&](double step) {
    last_step = step;
    const double step_across = scanline_anisotropy * step;
    const auto rows = static_cast<std::int64_t>(std::ceil(half / step_across));
    const auto columns = static_cast<std::int64_t>(std::ceil(half / step));
    Sampled_surface result;
    for (std::int64_t j = -rows; j <= rows; ++j)
      for (std::int64_t i = -columns; i <= columns; ++i) {
        const Ray ray = ray_at(static_cast<double>(i) * step, static_cast<double>(j) * step_across);
        std::optional<Ray_hit> first;
        for (std::size_t p = 0; p < plan.patches.size(); ++p) {
          const std::optional<Ray_hit> hit = plan.patches[p].intersect(ray, 0, p, plan.exists);
          if (hit && (!first || hit->t < first->t))
            first = hit;
        }
        if (!first || !plan.keep(first->sample))
          continue;
        // The area of the ray's footprint on the surface.
        const double incidence = std::abs(dot(first->sample.normal, ray.direction));
        double footprint = step * step_across / incidence;
        if (sensor.position) {
          const double off_axis = -dot(ray.direction, d);
          footprint *= first->t * first->t * off_axis * off_axis * off_axis;
        }
        result.samples.push_back(first->sample);
        result.rays.push_back(ray.direction);
        result.area += footprint;
      }
    return result;
  };
  const double image = 2 * half;
  Sampled_surface result = fitted_to_count(
      points, image / std::sqrt(static_cast<double>(points) * scanline_anisotropy), pass);
  const double step = last_step, step_across = scanline_anisotropy * last_step;
  result.ray_step = step;
  result.sensor_grid = [=](const Vector_3& p) {
    if (!sensor.position) {
      const Vector_3 v = p - sensor.center;
      return Vector_3{dot(v, along) / step, dot(v, across) / step_across, 0};
    }
    const Vector_3 v = p - *sensor.position;
    const double depth = -dot(v, d);
    return Vector_3{dot(v, along) / (depth * step), dot(v, across) / (depth * step_across), 0};
  };
  return result;
}

} // namespace

Sampled_surface sample_surface(const Scene_plan& plan, Scene_sampling sampling, std::size_t points,
                               Random& random)
{
  switch (sampling) {
  case Scene_sampling::uniform:
    return uniform_samples(plan, points, random);
  case Scene_sampling::grid:
    return grid_samples(plan, points, random);
  case Scene_sampling::scanlines:
    return scanline_samples(plan, points);
  }
  throw std::invalid_argument("sample_surface: unknown sampling");
}

} // namespace holes3d::tools::scenes
