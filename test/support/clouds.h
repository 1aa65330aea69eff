// Analytic point clouds with known topology, deterministic for a given seed. Used by the tests
// and the benchmarks.
#ifndef HOLES3D_TEST_SUPPORT_CLOUDS_H
#define HOLES3D_TEST_SUPPORT_CLOUDS_H

#include <holes3d/core/types.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace holes3d::test {

/// A small, portable generator (splitmix64): the same numbers on every platform, unlike the
/// standard library's distributions.
class Random
{
public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next()
  {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }

private:
  std::uint64_t state_;
};

constexpr double pi = 3.14159265358979323846;

inline Point_coordinates circle(std::size_t n, double radius, double x0 = 0, double y0 = 0)
{
  Point_coordinates points;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 2 * pi * static_cast<double>(i) / static_cast<double>(n);
    points.push_back({x0 + radius * std::cos(t), y0 + radius * std::sin(t), 0.0});
  }
  return points;
}

struct Disc
{
  double x, y, radius;
};

/// A jittered grid on [0, side]^2 (z = 0) with spacing h, without the points inside the discs.
inline Point_coordinates plane_with_holes(double side, double h, const std::vector<Disc>& holes,
                                          std::uint64_t seed = 1, double jitter = 0.2)
{
  Random random(seed);
  Point_coordinates points;
  const auto steps = static_cast<std::size_t>(side / h) + 1;
  for (std::size_t i = 0; i < steps; ++i)
    for (std::size_t j = 0; j < steps; ++j) {
      const double x = static_cast<double>(i) * h + jitter * h * random.uniform(-1, 1);
      const double y = static_cast<double>(j) * h + jitter * h * random.uniform(-1, 1);
      bool inside = false;
      for (const Disc& d : holes)
        inside = inside || (x - d.x) * (x - d.x) + (y - d.y) * (y - d.y) < d.radius * d.radius;
      if (!inside)
        points.push_back({x, y, 0.0});
    }
  return points;
}

/// A near-uniform sphere (Fibonacci lattice) of n points; points with direction d such that
/// d . cap_axis > cos(cap_angle) are removed for each cap.
struct Cap
{
  std::array<double, 3> axis;
  double angle;
};
inline Point_coordinates sphere(std::size_t n, double radius, const std::vector<Cap>& caps = {})
{
  Point_coordinates points;
  const double golden = pi * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(n);
    const double r = std::sqrt(1.0 - z * z);
    const double t = golden * static_cast<double>(i);
    const std::array<double, 3> d = {r * std::cos(t), r * std::sin(t), z};
    bool removed = false;
    for (const Cap& c : caps) {
      const double norm =
          std::sqrt(c.axis[0] * c.axis[0] + c.axis[1] * c.axis[1] + c.axis[2] * c.axis[2]);
      const double dot = (d[0] * c.axis[0] + d[1] * c.axis[1] + d[2] * c.axis[2]) / norm;
      removed = removed || dot > std::cos(c.angle);
    }
    if (!removed)
      points.push_back({radius * d[0], radius * d[1], radius * d[2]});
  }
  return points;
}

/// A torus around the z axis sampled on a grid of (major x minor) angles, spaced so that
/// neighbouring samples are about equally far apart along both directions on the outer side.
inline Point_coordinates torus(std::size_t major_steps, std::size_t minor_steps,
                               double major_radius, double minor_radius)
{
  Point_coordinates points;
  for (std::size_t i = 0; i < major_steps; ++i) {
    const double u = 2 * pi * static_cast<double>(i) / static_cast<double>(major_steps);
    for (std::size_t j = 0; j < minor_steps; ++j) {
      const double v = 2 * pi * static_cast<double>(j) / static_cast<double>(minor_steps);
      const double w = major_radius + minor_radius * std::cos(v);
      points.push_back({w * std::cos(u), w * std::sin(u), minor_radius * std::sin(v)});
    }
  }
  return points;
}

/// Points with their exact unit normals.
struct Oriented_cloud
{
  Point_coordinates points;
  std::vector<std::array<double, 3>> normals;
};

/// The top face of a plate (plane_with_holes, normals +z) with a bore of radius bore.radius
/// drilled through it, seen from above: the bore's wall (rings spaced h, radial normals) down
/// to `depth`, where the scan loses it. `dropouts` are discs of missing data on the face.
/// `far_wall_only`: the view is tilted towards +x, so only the wall's far half (x < bore.x,
/// facing the sensor) is seen; the boundary then runs round the top of the near half and the
/// bottom of the far half.
inline Oriented_cloud drilled_plate_scan(double side, double h, const Disc& bore, double depth,
                                         const std::vector<Disc>& dropouts, std::uint64_t seed = 1,
                                         bool far_wall_only = false)
{
  std::vector<Disc> removed = dropouts;
  removed.push_back(bore);
  Oriented_cloud cloud;
  cloud.points = plane_with_holes(side, h, removed, seed);
  cloud.normals.assign(cloud.points.size(), {0.0, 0.0, 1.0});
  const auto ring = static_cast<std::size_t>(std::round(2 * pi * bore.radius / h));
  const auto rings = static_cast<std::size_t>(std::round(depth / h));
  for (std::size_t j = 1; j <= rings; ++j)
    for (std::size_t i = 0; i < ring; ++i) {
      // Alternate rings are offset by half a step, as a scan's rows would be.
      const double t =
          2 * pi * (static_cast<double>(i) + 0.5 * static_cast<double>(j % 2)) / double(ring);
      if (far_wall_only && std::cos(t) > 0)
        continue;
      cloud.points.push_back({bore.x + bore.radius * std::cos(t),
                              bore.y + bore.radius * std::sin(t), -static_cast<double>(j) * h});
      cloud.normals.push_back({std::cos(t), std::sin(t), 0.0});
    }
  return cloud;
}

} // namespace holes3d::test

#endif // HOLES3D_TEST_SUPPORT_CLOUDS_H
