#include "scene_patches.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace holes3d::tools::scenes {

namespace {

/// The patch whose uniform draw is the map of two uniforms (a first, then b).
Patch mapped_patch(double area, double aspect, std::function<Sample(double, double)> map)
{
  Patch patch;
  patch.area = area;
  patch.aspect = aspect;
  patch.draw = [map](Random& random) {
    const double a = random.uniform();
    const double b = random.uniform();
    return map(a, b);
  };
  patch.map = std::move(map);
  return patch;
}

/// The x in [low, high] with F(x) = target, F increasing with derivative dF > 0: Newton steps
/// kept inside a shrinking bracket (bisection when a step leaves it).
double invert_increasing(const std::function<double(double)>& F,
                         const std::function<double(double)>& dF, double target, double low,
                         double high)
{
  double x = (low + high) / 2;
  for (int i = 0; i < 100; ++i) {
    const double value = F(x) - target;
    if (value == 0)
      return x;
    (value < 0 ? low : high) = x;
    double next = x - value / dF(x);
    if (!(next > low && next < high))
      next = (low + high) / 2;
    if (std::abs(next - x) <= 1e-15 * (1 + std::abs(x)))
      return next;
    x = next;
  }
  return x;
}

/// The angle v in [0, 2 pi) at which the fraction b of a tube circle's area lies below, when
/// the area element is (1 + beta cos v), |beta| < 1 (tori and bent tubes).
double tube_angle(double b, double beta)
{
  return invert_increasing([beta](double v) { return (v + beta * std::sin(v)) / (2 * pi); },
                           [beta](double v) { return (1 + beta * std::cos(v)) / (2 * pi); }, b, 0,
                           2 * pi);
}

/// sin(x) / x, also near 0.
double sinc(double x)
{
  return std::abs(x) < 1e-6 ? 1 - x * x / 6 : std::sin(x) / x;
}

/// Shirley and Chiu's concentric map of [0, 1)^2 onto the unit disc: area-preserving, and
/// cells stay near square (no singular centre).
std::pair<double, double> concentric_disc(double a, double b)
{
  const double u = 2 * a - 1, v = 2 * b - 1;
  if (u == 0 && v == 0)
    return {0, 0};
  const double r = std::abs(u) > std::abs(v) ? u : v;
  const double angle = std::abs(u) > std::abs(v) ? pi / 4 * (v / u) : pi / 2 - pi / 4 * (u / v);
  return {r * std::cos(angle), r * std::sin(angle)};
}

/// Grid pieces of a surface of revolution about z over [bottom, top]: two caps mapped from the
/// concentric disc and the band between `low` and `high`. `point(z, angle)` is on the surface,
/// `area_below(z)` the area below height z, `height(area)` its inverse; `band_aspect` the band's
/// circumference over its meridian length.
std::vector<Patch> revolution_grid_pieces(const std::function<Sample(double, double)>& point,
                                          const std::function<double(double)>& area_below,
                                          const std::function<double(double)>& height, double low,
                                          double high, double top, double band_aspect)
{
  const double below = area_below(low), band = area_below(high), total = area_below(top);
  const auto cap = [=](bool north) {
    Patch piece;
    piece.area = north ? total - band : below;
    piece.map = [=](double a, double b) {
      const auto [x, y] = concentric_disc(a, b);
      const double share = x * x + y * y;
      return point(north ? height(total - share * (total - band)) : height(share * below),
                   std::atan2(y, x));
    };
    return piece;
  };
  Patch middle;
  middle.area = band - below;
  middle.aspect = band_aspect;
  middle.map = [=](double a, double b) {
    return point(height(lerp(below, band, a)), lerp(0, 2 * pi, b));
  };
  return {cap(false), middle, cap(true)};
}

/// The plane through `point` with unit `normal`: where the ray meets it after t_min.
std::optional<double> plane_crossing(const Ray& ray, const Vector_3& point, const Vector_3& normal,
                                     double t_min)
{
  const double along = dot(ray.direction, normal);
  if (along == 0)
    return std::nullopt;
  const double t = dot(point - ray.origin, normal) / along;
  if (!(t > t_min))
    return std::nullopt;
  return t;
}

} // namespace

Patch rectangle_patch(double x0, double x1, double y0, double y1, double z, double up)
{
  Patch patch = mapped_patch((x1 - x0) * (y1 - y0), (y1 - y0) / (x1 - x0), [=](double a, double b) {
    return Sample{{lerp(x0, x1, a), lerp(y0, y1, b), z}, {0, 0, up}};
  });
  patch.intersect = [=](const Ray& ray, double t_min, std::size_t index,
                        const Surface_test& exists) -> std::optional<Ray_hit> {
    const std::optional<double> t = plane_crossing(ray, {0, 0, z}, {0, 0, 1}, t_min);
    if (!t)
      return std::nullopt;
    const Vector_3 p = ray.origin + *t * ray.direction;
    if (p[0] < x0 || p[0] > x1 || p[1] < y0 || p[1] > y1)
      return std::nullopt;
    const Sample sample{{p[0], p[1], z}, {0, 0, up}, index};
    if (!exists(sample))
      return std::nullopt;
    return Ray_hit{*t, sample};
  };
  return patch;
}

Patch box_side_patch(const std::array<double, 6>& box, int axis, bool high)
{
  const double x0 = box[0], x1 = box[1], y0 = box[2], y1 = box[3], z0 = box[4], z1 = box[5];
  const double width = axis == 0 ? y1 - y0 : x1 - x0;
  const double sign = high ? 1 : -1;
  const auto at = [=](double along, double z) {
    if (axis == 0)
      return Sample{{high ? x1 : x0, y0 + along * (y1 - y0), z}, {sign, 0, 0}};
    return Sample{{x0 + along * (x1 - x0), high ? y1 : y0, z}, {0, sign, 0}};
  };
  Patch patch = mapped_patch(width * (z1 - z0), (z1 - z0) / width, [=](double a, double b) {
    return at(lerp(0, 1, a), lerp(z0, z1, b));
  });
  patch.intersect = [=](const Ray& ray, double t_min, std::size_t index,
                        const Surface_test& exists) -> std::optional<Ray_hit> {
    const Vector_3 normal = axis == 0 ? Vector_3{1, 0, 0} : Vector_3{0, 1, 0};
    const Vector_3 point =
        axis == 0 ? Vector_3{high ? x1 : x0, 0, 0} : Vector_3{0, high ? y1 : y0, 0};
    const std::optional<double> t = plane_crossing(ray, point, normal, t_min);
    if (!t)
      return std::nullopt;
    const Vector_3 p = ray.origin + *t * ray.direction;
    const double low = axis == 0 ? y0 : x0, extent = width;
    const double along = (p[axis == 0 ? 1 : 0] - low) / extent;
    if (along < 0 || along > 1 || p[2] < z0 || p[2] > z1)
      return std::nullopt;
    Sample sample = at(along, p[2]);
    sample.patch = index;
    if (!exists(sample))
      return std::nullopt;
    return Ray_hit{*t, sample};
  };
  return patch;
}

Patch cylinder_patch(const Vector_3& center, const Vector_3& axis, double radius, double length,
                     bool inwards)
{
  const Vector_3 a = normalized(axis);
  const std::pair<Vector_3, Vector_3> e = frame(a);
  const Vector_3 e1 = e.first, e2 = e.second;
  const auto at = [=](double angle, double along) {
    const Vector_3 radial = std::cos(angle) * e1 + std::sin(angle) * e2;
    return Sample{center + along * a + radius * radial, inwards ? -1.0 * radial : radial};
  };
  Patch patch =
      mapped_patch(2 * pi * radius * length, length / (2 * pi * radius), [=](double u, double v) {
        return at(lerp(0, 2 * pi, u), lerp(-length / 2, length / 2, v));
      });
  patch.intersect = [=](const Ray& ray, double t_min, std::size_t index,
                        const Surface_test& exists) -> std::optional<Ray_hit> {
    const Vector_3 w = ray.origin - center;
    const Vector_3 wp = w - dot(w, a) * a, dp = ray.direction - dot(ray.direction, a) * a;
    const double A = dot(dp, dp), B = dot(wp, dp), C = dot(wp, wp) - radius * radius;
    const double discriminant = B * B - A * C;
    if (A == 0 || discriminant < 0)
      return std::nullopt;
    for (double sign : {-1.0, 1.0}) {
      const double t = (-B + sign * std::sqrt(discriminant)) / A;
      if (!(t > t_min))
        continue;
      const Vector_3 q = w + t * ray.direction;
      const double along = dot(q, a);
      if (along < -length / 2 || along > length / 2)
        continue;
      Sample sample = at(std::atan2(dot(q, e2), dot(q, e1)), along);
      sample.patch = index;
      if (exists(sample))
        return Ray_hit{t, sample};
    }
    return std::nullopt;
  };
  return patch;
}

Patch disc_patch(double radius)
{
  Patch patch = mapped_patch(pi * radius * radius, 2 * pi * 0.7, [=](double a, double b) {
    const double rho = radius * std::sqrt(a);
    const double angle = lerp(0, 2 * pi, b);
    return Sample{{rho * std::cos(angle), rho * std::sin(angle), 0}, {0, 0, -1}};
  });
  Patch piece;
  piece.area = patch.area;
  piece.map = [=](double a, double b) {
    const auto [x, y] = concentric_disc(a, b);
    return Sample{{radius * x, radius * y, 0}, {0, 0, -1}};
  };
  patch.grid_pieces = {piece};
  return patch;
}

Patch annulus_patch(const Pose& pose, double inner, double outer)
{
  return mapped_patch(
      pi * (outer * outer - inner * inner), pi * (inner + outer) / (outer - inner),
      [=](double a, double b) {
        const double rho = std::sqrt(lerp(inner * inner, outer * outer, a));
        const double angle = lerp(0, 2 * pi, b);
        return Sample{pose.point({rho * std::cos(angle), rho * std::sin(angle), 0}), pose.z};
      });
}

Patch sphere_patch()
{
  const auto point = [](double z, double angle) {
    const double rho = std::sqrt(std::max(0.0, 1 - z * z));
    const Vector_3 p{rho * std::cos(angle), rho * std::sin(angle), z};
    return Sample{p, p};
  };
  Patch patch = mapped_patch(
      4 * pi, pi, [=](double a, double b) { return point(lerp(-1, 1, a), lerp(0, 2 * pi, b)); });
  // Caps beyond 40 degrees from the equator (Lambert's azimuthal map, cells within 10 % of
  // square); the band's meridian is 80 degrees long.
  const double edge = std::sin(degrees(40));
  patch.grid_pieces = revolution_grid_pieces(
      point, [](double z) { return 2 * pi * (z + 1); },
      [](double area) { return area / (2 * pi) - 1; }, -edge, edge, 1,
      2 * pi * std::cos(degrees(20)) / degrees(80));
  return patch;
}

Patch torus_patch(const Vector_3& center, const Vector_3& axis, double major, double minor)
{
  const Vector_3 a = normalized(axis);
  const std::pair<Vector_3, Vector_3> e = frame(a);
  const Vector_3 e1 = e.first, e2 = e.second;
  const auto at = [=](double u, double v) {
    const Vector_3 radial = std::cos(u) * e1 + std::sin(u) * e2;
    const Vector_3 normal = std::cos(v) * radial + std::sin(v) * a;
    return Sample{center + major * radial + minor * normal, normal};
  };
  Patch patch;
  patch.area = 4 * pi * pi * major * minor;
  patch.aspect = minor / major;
  patch.map = [=](double u, double v) {
    return at(lerp(0, 2 * pi, u), tube_angle(v, minor / major));
  };
  // The area element (major + minor cos v), met by rejection.
  patch.draw = [=](Random& random) {
    const double u = random.uniform(0, 2 * pi);
    double v = random.uniform(0, 2 * pi);
    while (random.uniform() * (major + minor) > major + minor * std::cos(v))
      v = random.uniform(0, 2 * pi);
    return at(u, v);
  };
  // Sphere tracing on the exact distance (it never steps over the surface), from where the ray
  // enters the bounding sphere until it leaves it; the hit is projected onto the torus.
  patch.intersect = [=](const Ray& ray, double t_min, std::size_t index,
                        const Surface_test& exists) -> std::optional<Ray_hit> {
    const double reach = major + minor;
    const Vector_3 w = ray.origin - center;
    const double B = dot(w, ray.direction), C = dot(w, w) - reach * reach;
    if (B * B - C < 0)
      return std::nullopt;
    const double t_far = -B + std::sqrt(B * B - C);
    double t = std::max(t_min, -B - std::sqrt(B * B - C));
    for (int step = 0; step < 100000 && t <= t_far; ++step) {
      const Vector_3 p = ray.origin + t * ray.direction;
      const double d = torus_distance(p, center, a, major, minor);
      if (d < 1e-12) {
        const Vector_3 q = p - center;
        Sample sample = at(std::atan2(dot(q, e2), dot(q, e1)),
                           std::atan2(dot(q, a), std::hypot(dot(q, e1), dot(q, e2)) - major));
        sample.patch = index;
        if (!exists(sample))
          return std::nullopt; // tori in scans are whole: nothing to trace beyond
        return Ray_hit{t, sample};
      }
      t += d;
    }
    return std::nullopt;
  };
  return patch;
}

double torus_distance(const Vector_3& p, const Vector_3& center, const Vector_3& axis, double major,
                      double minor)
{
  const Vector_3 d = p - center;
  const double axial = dot(d, axis);
  const double radial = std::sqrt(std::max(0.0, dot(d, d) - axial * axial));
  return std::hypot(radial - major, axial) - minor;
}

Vector_3 tube_center_line(double curvature, double s)
{
  const double half = curvature * s / 2;
  return {s * sinc(2 * half), s * std::sin(half) * sinc(half), 0};
}

Vector_3 tube_tangent(double curvature, double s)
{
  return {std::cos(curvature * s), std::sin(curvature * s), 0};
}

Patch tube_patch(const Pose& pose, double curvature, double length, double radius)
{
  // Around the centre line: outwards from the bend (-y at the start) and the binormal z; the
  // area element is (1 + curvature radius cos v).
  return mapped_patch(2 * pi * radius * length, 2 * pi * radius / length, [=](double a, double b) {
    const double s = lerp(0, length, a);
    const double v = tube_angle(b, curvature * radius);
    const double angle = curvature * s;
    const Vector_3 outwards{std::sin(angle), -std::cos(angle), 0};
    const Vector_3 normal = std::cos(v) * outwards + Vector_3{0, 0, std::sin(v)};
    return Sample{pose.point(tube_center_line(curvature, s) + radius * normal),
                  pose.direction(normal)};
  });
}

Patch spheroid_patch(const Pose& pose, double equatorial, double polar)
{
  // Area per unit height: 2 pi e sqrt(1 - k z^2), k = (1 - e^2 / p^2) / p^2; its integral
  // from 0 (odd in z) has a closed form for k > 0, k < 0 and k = 0.
  const double k = (1 - equatorial * equatorial / (polar * polar)) / (polar * polar);
  const auto integral = [k](double z) {
    const double root = std::sqrt(std::max(0.0, 1 - k * z * z));
    const double arc = k > 0   ? std::asin(std::sqrt(k) * z) / std::sqrt(k)
                       : k < 0 ? std::asinh(std::sqrt(-k) * z) / std::sqrt(-k)
                               : z;
    return (z * root + arc) / 2;
  };
  const double half = integral(polar);
  const auto area_below = [=](double z) { return 2 * pi * equatorial * (integral(z) + half); };
  const auto height = [=](double area) {
    return invert_increasing(
        [&](double z) { return area_below(z); },
        [=](double z) { return 2 * pi * equatorial * std::sqrt(std::max(0.0, 1 - k * z * z)); },
        area, -polar, polar);
  };
  const auto point = [=](double z, double angle) {
    const double rho = equatorial * std::sqrt(std::max(0.0, 1 - z * z / (polar * polar)));
    const Vector_3 local{rho * std::cos(angle), rho * std::sin(angle), z};
    const Vector_3 gradient{local[0] / (equatorial * equatorial),
                            local[1] / (equatorial * equatorial), z / (polar * polar)};
    return Sample{pose.point(local), pose.direction(normalized(gradient))};
  };
  const double meridian = pi * std::sqrt((equatorial * equatorial + polar * polar) / 2);
  Patch patch =
      mapped_patch(area_below(polar), 2 * pi * equatorial / meridian, [=](double a, double b) {
        return point(height(lerp(0, area_below(polar), a)), lerp(0, 2 * pi, b));
      });
  // Caps beyond 0.6 of the polar semi-axis, where the parallels shrink.
  const double edge = 0.6 * polar;
  const double band_radius = equatorial * std::sqrt(1 - 0.3 * 0.3);
  patch.grid_pieces = revolution_grid_pieces(point, area_below, height, -edge, edge, polar,
                                             2 * pi * band_radius / (0.45 * meridian));
  return patch;
}

double blob_radius(const Vector_3& u)
{
  return 1 + 0.4 * (2 * u[2] * u[2] - 1) + 0.15 * std::sin(3 * u[0] + 1) * std::cos(2 * u[1]);
}

Patch blob_patch(const Pose& pose)
{
  // At direction u: the point R(u) u, its normal R u - g and its area over the unit sphere's
  // R sqrt(R^2 + |g|^2), g the tangential part of R's gradient.
  const auto at = [pose](const Vector_3& u, double& area_factor) {
    const double r = blob_radius(u);
    const Vector_3 gradient{0.45 * std::cos(3 * u[0] + 1) * std::cos(2 * u[1]),
                            -0.3 * std::sin(3 * u[0] + 1) * std::sin(2 * u[1]), 1.6 * u[2]};
    const Vector_3 tangential = gradient - dot(gradient, u) * u;
    area_factor = r * std::sqrt(r * r + dot(tangential, tangential));
    return Sample{pose.point(r * u), pose.direction(normalized(r * u - tangential))};
  };
  const auto direction = [](double a, double b) {
    const double z = lerp(-1, 1, a), angle = lerp(0, 2 * pi, b);
    const double rho = std::sqrt(std::max(0.0, 1 - z * z));
    return Vector_3{rho * std::cos(angle), rho * std::sin(angle), z};
  };
  // The area and the largest area factor, on a Fibonacci lattice of the sphere (the factor is
  // smooth: its maximum is within a fraction of a percent of the lattice's).
  constexpr int lattice = 20000;
  double sum = 0, largest = 0;
  for (int i = 0; i < lattice; ++i) {
    double factor = 0;
    at(direction((i + 0.5) / lattice, std::fmod(i * 0.6180339887498949, 1.0)), factor);
    sum += factor;
    largest = std::max(largest, factor);
  }
  Patch patch;
  patch.area = 4 * pi * sum / lattice;
  const double bound = 1.05 * largest;
  patch.draw = [=](Random& random) {
    for (;;) {
      const double a = random.uniform();
      const double b = random.uniform();
      double factor = 0;
      const Sample sample = at(direction(a, b), factor);
      if (random.uniform() * bound < factor)
        return sample;
    }
  };
  return patch;
}

} // namespace holes3d::tools::scenes
