#include <holes3d/tools/synthetic_scenes.h>

#include <holes3d/internal/vector_3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace holes3d::tools {

namespace {

using internal::cross;
using internal::dot;
using internal::normalized;
using internal::squared_distance;
using internal::Vector_3;

constexpr double pi = 3.14159265358979323846;

Vector_3 operator+(const Vector_3& a, const Vector_3& b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

Vector_3 operator-(const Vector_3& a, const Vector_3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Vector_3 operator*(double s, const Vector_3& a)
{
  return {s * a[0], s * a[1], s * a[2]};
}

double degrees(double angle)
{
  return angle * pi / 180;
}

/// xoshiro256** seeded through splitmix64, with our own uniform and normal transforms: the
/// standard distributions differ between standard libraries.
class Random
{
public:
  explicit Random(std::uint64_t seed)
  {
    for (std::uint64_t& word : state_) {
      std::uint64_t z = (seed += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      word = z ^ (z >> 31);
    }
  }
  std::uint64_t next()
  {
    const std::uint64_t result = rotate(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotate(state_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * uniform(); }
  /// Uniform in [0, n), without modulo bias.
  std::uint64_t below(std::uint64_t n)
  {
    const std::uint64_t limit =
        std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
    std::uint64_t x = next();
    while (x >= limit)
      x = next();
    return x % n;
  }
  /// Standard normal (Box-Muller; the second value is dropped to keep the stream simple).
  double normal()
  {
    const double u = 1 - uniform(); // (0, 1]: log is finite
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * pi * uniform());
  }

private:
  static std::uint64_t rotate(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

struct Sample
{
  Vector_3 position;
  Vector_3 normal;
  /// The position of the patch it was drawn on.
  std::size_t patch = 0;
};

/// A piece of surface sampled uniformly: its area and a draw of one point.
struct Patch
{
  double area;
  std::function<Sample(Random&)> draw;
};

/// Two unit vectors completing `axis` to an orthonormal frame.
std::pair<Vector_3, Vector_3> frame(const Vector_3& axis)
{
  const Vector_3 helper = std::abs(axis[0]) < 0.9 ? Vector_3{1, 0, 0} : Vector_3{0, 1, 0};
  const Vector_3 e1 = normalized(cross(axis, helper));
  return {e1, cross(axis, e1)};
}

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
  std::vector<Hole_plan> holes;
  std::optional<Vector_3> view;
  bool posed = false;
  std::string note;
};

// ---------------------------------------------------------------- curves

/// `f` on [t0, t1] at points at most `step` apart (the length estimated on 1000 chords).
Point_coordinates parametric_curve(const std::function<Vector_3(double)>& f, double t0, double t1,
                                   double step)
{
  double length = 0;
  for (int i = 0; i < 1000; ++i)
    length += std::sqrt(
        squared_distance(f(t0 + (t1 - t0) * i / 1000.0), f(t0 + (t1 - t0) * (i + 1) / 1000.0)));
  const std::size_t pieces =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(1.01 * length / step)));
  Point_coordinates curve;
  curve.reserve(pieces + 1);
  for (std::size_t i = 0; i <= pieces; ++i)
    curve.push_back(f(t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(pieces)));
  return curve;
}

Point_coordinates circle_curve(const Vector_3& center, const Vector_3& axis, double radius,
                               double step)
{
  const std::pair<Vector_3, Vector_3> e = frame(axis);
  const Vector_3 e1 = e.first, e2 = e.second;
  Point_coordinates curve = parametric_curve(
      [&](double t) { return center + (radius * std::cos(t)) * e1 + (radius * std::sin(t)) * e2; },
      0, 2 * pi, step);
  curve.pop_back(); // the closing point repeats the first
  return curve;
}

/// The closed polygon through `corners`.
Point_coordinates polygon_curve(const std::vector<Vector_3>& corners, double step)
{
  Point_coordinates curve;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vector_3 a = corners[i], b = corners[(i + 1) % corners.size()];
    Point_coordinates side =
        parametric_curve([&](double t) { return (1 - t) * a + t * b; }, 0, 1, step);
    curve.insert(curve.end(), side.begin(), side.end() - 1);
  }
  return curve;
}

void append(Point_coordinates& curve, const Point_coordinates& piece)
{
  curve.insert(curve.end(), piece.begin(), piece.end());
}

// ---------------------------------------------------------------- holes

Hole_plan circle_hole(Loop_type type, std::string shape, const Vector_3& center,
                      const Vector_3& axis, double radius)
{
  Hole_plan plan;
  plan.hole.type = type;
  plan.hole.accept_types = {type};
  plan.hole.shape = std::move(shape);
  plan.hole.center = center;
  plan.hole.axis = normalized(axis);
  plan.hole.radius = radius;
  const Vector_3 unit_axis = plan.hole.axis;
  plan.curve = [=](double step) { return circle_curve(center, unit_axis, radius, step); };
  return plan;
}

Hole_plan outer_border(std::string shape, const Vector_3& axis,
                       std::function<Point_coordinates(double)> curve)
{
  Hole_plan plan;
  plan.hole.type = Loop_type::outer;
  plan.hole.accept_types = {Loop_type::outer};
  plan.hole.shape = std::move(shape);
  plan.hole.axis = normalized(axis);
  plan.curve = std::move(curve);
  plan.center_from_rim = true;
  return plan;
}

Hole_plan axis_only_hole(std::string shape, const Vector_3& center, const Vector_3& axis,
                         double radius, double max_radius, double max_axial, std::string note)
{
  Hole_plan plan;
  plan.hole.type = Loop_type::physical;
  plan.hole.accept_types = {Loop_type::physical};
  plan.hole.shape = std::move(shape);
  plan.hole.center = center;
  plan.hole.axis = normalized(axis);
  plan.hole.radius = radius;
  plan.hole.rim_role = Rim_role::none;
  plan.hole.match_by_rim = false;
  plan.hole.match_by_winding = Winding_match{center, plan.hole.axis, max_radius, max_axial};
  plan.hole.note = std::move(note);
  plan.curve = [](double) { return Point_coordinates(); };
  return plan;
}

// ---------------------------------------------------------------- surfaces

/// The rectangle [x0, x1] x [y0, y1] of the plane z = `z`, facing `up` (+1) or down (-1).
Patch rectangle_patch(double x0, double x1, double y0, double y1, double z, double up)
{
  return {(x1 - x0) * (y1 - y0), [=](Random& random) {
            const double x = random.uniform(x0, x1);
            const double y = random.uniform(y0, y1);
            return Sample{{x, y, z}, {0, 0, up}};
          }};
}

/// A side of the box [x0, x1] x [y0, y1] x [z0, z1]: `axis` 0 or 1, at its low or high end.
Patch box_side_patch(const std::array<double, 6>& box, int axis, bool high)
{
  const double x0 = box[0], x1 = box[1], y0 = box[2], y1 = box[3], z0 = box[4], z1 = box[5];
  const double width = axis == 0 ? y1 - y0 : x1 - x0;
  return {width * (z1 - z0), [=](Random& random) {
            const double along = random.uniform(0, 1);
            const double z = random.uniform(z0, z1);
            const double sign = high ? 1 : -1;
            if (axis == 0)
              return Sample{{high ? x1 : x0, y0 + along * (y1 - y0), z}, {sign, 0, 0}};
            return Sample{{x0 + along * (x1 - x0), high ? y1 : y0, z}, {0, sign, 0}};
          }};
}

/// The side of a cylinder (one layer, normals outwards or `inwards`).
Patch cylinder_patch(const Vector_3& center, const Vector_3& axis, double radius, double length,
                     bool inwards)
{
  const Vector_3 a = normalized(axis);
  const std::pair<Vector_3, Vector_3> e = frame(a);
  const Vector_3 e1 = e.first, e2 = e.second;
  return {2 * pi * radius * length, [=](Random& random) {
            const double angle = random.uniform(0, 2 * pi);
            const double along = random.uniform(-length / 2, length / 2);
            const Vector_3 radial = std::cos(angle) * e1 + std::sin(angle) * e2;
            return Sample{center + along * a + radius * radial, inwards ? -1.0 * radial : radial};
          }};
}

/// A torus around `axis` through `center`: tube centre line radius `major`, tube radius
/// `minor`. The area element (major + minor cos v) is met by rejection.
Patch torus_patch(const Vector_3& center, const Vector_3& axis, double major, double minor)
{
  const Vector_3 a = normalized(axis);
  const std::pair<Vector_3, Vector_3> e = frame(a);
  const Vector_3 e1 = e.first, e2 = e.second;
  return {4 * pi * pi * major * minor, [=](Random& random) {
            const double u = random.uniform(0, 2 * pi);
            double v = random.uniform(0, 2 * pi);
            while (random.uniform() * (major + minor) > major + minor * std::cos(v))
              v = random.uniform(0, 2 * pi);
            const Vector_3 radial = std::cos(u) * e1 + std::sin(u) * e2;
            const Vector_3 normal = std::cos(v) * radial + std::sin(v) * a;
            return Sample{center + major * radial + minor * normal, normal};
          }};
}

/// Signed distance to that torus (negative inside the tube).
double torus_distance(const Vector_3& p, const Vector_3& center, const Vector_3& axis, double major,
                      double minor)
{
  const Vector_3 d = p - center;
  const double axial = dot(d, axis);
  const double radial = std::sqrt(std::max(0.0, dot(d, d) - axial * axial));
  return std::hypot(radial - major, axial) - minor;
}

// ---------------------------------------------------------------- scenes

bool outside_disc(const Vector_3& p, double cx, double cy, double radius)
{
  return (p[0] - cx) * (p[0] - cx) + (p[1] - cy) * (p[1] - cy) > radius * radius;
}

Scene_plan plane_holes()
{
  Scene_plan plan;
  plan.note = "2 x 2 square, uniform random samples, with 4 missing-data holes (circles of "
              "radius 0.2, 0.15, 0.06 and a 0.3 x 0.3 square)";
  plan.patches.push_back(rectangle_patch(0, 2, 0, 2, 0, 1));
  struct Circle
  {
    double x, y, r;
  };
  const std::vector<Circle> circles = {{0.5, 1.5, 0.2}, {1.45, 1.45, 0.15}, {1.5, 0.5, 0.06}};
  const double sx0 = 0.45, sx1 = 0.75, sy0 = 0.4, sy1 = 0.7;
  plan.keep = [=](const Sample& s) {
    for (const Circle& c : circles)
      if (!outside_disc(s.position, c.x, c.y, c.r))
        return false;
    const Vector_3& p = s.position;
    return !(p[0] > sx0 && p[0] < sx1 && p[1] > sy0 && p[1] < sy1);
  };
  plan.holes.push_back(outer_border("rectangle-border", {0, 0, 1}, [](double step) {
    return polygon_curve({{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}, step);
  }));
  for (const Circle& c : circles)
    plan.holes.push_back(circle_hole(Loop_type::surface, "circle", {c.x, c.y, 0}, {0, 0, 1}, c.r));
  Hole_plan square;
  square.hole.type = Loop_type::surface;
  square.hole.accept_types = {Loop_type::surface};
  square.hole.shape = "square";
  square.hole.center = {(sx0 + sx1) / 2, (sy0 + sy1) / 2, 0};
  square.hole.axis = {0, 0, 1};
  square.hole.radius = (sx1 - sx0) / 2;
  square.curve = [=](double step) {
    return polygon_curve({{sx0, sy0, 0}, {sx1, sy0, 0}, {sx1, sy1, 0}, {sx0, sy1, 0}}, step);
  };
  plan.holes.push_back(std::move(square));
  return plan;
}

Scene_plan sphere_caps()
{
  Scene_plan plan;
  plan.note = "unit sphere with three caps removed (missing data; half-angles 25, 35, 20 deg)";
  plan.patches.push_back({4 * pi, [](Random& random) {
                            const double z = random.uniform(-1, 1);
                            const double angle = random.uniform(0, 2 * pi);
                            const double rho = std::sqrt(std::max(0.0, 1 - z * z));
                            const Vector_3 p{rho * std::cos(angle), rho * std::sin(angle), z};
                            return Sample{p, p};
                          }});
  const std::vector<std::pair<Vector_3, double>> caps = {
      {{0, 0, 1}, degrees(25)},
      {normalized({0.940721, 0.188144, -0.282216}), degrees(35)},
      {normalized({-0.440225, -0.880451, -0.17609}), degrees(20)}};
  plan.keep = [=](const Sample& s) {
    for (const auto& [axis, angle] : caps)
      if (dot(s.position, axis) >= std::cos(angle))
        return false;
    return true;
  };
  for (const auto& [axis, angle] : caps)
    plan.holes.push_back(circle_hole(Loop_type::surface, "spherical-cap", std::cos(angle) * axis,
                                     axis, std::sin(angle)));
  return plan;
}

// The drilled plate: [-0.8, 0.8] x [-0.5, 0.5] x [-0.15, 0], a bore of radius 0.14 along z.
constexpr std::array<double, 6> plate_box = {-0.8, 0.8, -0.5, 0.5, -0.15, 0};
constexpr double plate_thickness = 0.15;
constexpr double bore_x = -0.35, bore_y = 0.05, bore_radius = 0.14;

// The plate's patches: top, bottom, four sides, bore wall.
constexpr std::size_t plate_wall_patch = 6;

std::vector<Patch> plate_patches()
{
  const auto [x0, x1, y0, y1, z0, z1] = plate_box;
  std::vector<Patch> patches = {rectangle_patch(x0, x1, y0, y1, z1, 1),
                                rectangle_patch(x0, x1, y0, y1, z0, -1)};
  for (int axis = 0; axis < 2; ++axis)
    for (bool high : {false, true})
      patches.push_back(box_side_patch(plate_box, axis, high));
  patches.push_back(cylinder_patch({bore_x, bore_y, -plate_thickness / 2}, {0, 0, 1}, bore_radius,
                                   plate_thickness, true));
  return patches;
}

/// The bore wall, and what of the other faces is not in the bore.
bool outside_bore(const Sample& s)
{
  return s.patch == plate_wall_patch || outside_disc(s.position, bore_x, bore_y, bore_radius);
}

Scene_plan plate_drilled_full()
{
  Scene_plan plan;
  plan.note = "watertight plate (1.6 x 1 x 0.15) with a drilled through-hole of radius 0.14: "
              "every face sampled, so no boundary; the bore's edge circles are creases";
  plan.patches = plate_patches();
  plan.keep = outside_bore;
  Hole_plan bore = circle_hole(Loop_type::physical, "drilled-through-hole",
                               {bore_x, bore_y, -plate_thickness / 2}, {0, 0, 1}, bore_radius);
  bore.hole.rim_role = Rim_role::crease;
  bore.hole.match_by_winding =
      Winding_match{bore.hole.center, bore.hole.axis, 2 * bore_radius, plate_thickness};
  bore.hole.note = "watertight: the rims (edge circles of the bore) are creases, not boundaries";
  bore.curve = [](double step) {
    Point_coordinates curve = circle_curve({bore_x, bore_y, 0}, {0, 0, 1}, bore_radius, step);
    append(curve, circle_curve({bore_x, bore_y, -plate_thickness}, {0, 0, 1}, bore_radius, step));
    return curve;
  };
  plan.holes.push_back(std::move(bore));
  return plan;
}

Scene_plan plate_drilled_scan()
{
  const double tilt = degrees(35);
  const Vector_3 view{-std::sin(tilt), 0, std::cos(tilt)};
  const double grazing = std::cos(degrees(85));
  const double dropout_x = 0.4, dropout_y = -0.1, dropout_radius = 0.11;
  Scene_plan plan;
  plan.note = "plate (1.6 x 1 x 0.15) with a drilled through-hole (radius 0.14), scanned at 35 "
              "deg (orthographic, occlusion by the bore exact); one missing-data hole on the top";
  plan.view = view;
  plan.patches = plate_patches();
  plan.keep = [=](const Sample& s) {
    if (dot(s.normal, view) <= grazing || !outside_bore(s))
      return false;
    const Vector_3& p = s.position;
    if (s.patch == 0 && !outside_disc(p, dropout_x, dropout_y, dropout_radius))
      return false;
    if (s.patch == plate_wall_patch) {
      // Bore wall: seen when the ray to the sensor leaves through the top opening (the bore is
      // convex, so then nothing is in the way).
      const Vector_3 exit = p + (-p[2] / view[2]) * view;
      return !outside_disc(exit, bore_x, bore_y, bore_radius);
    }
    return true; // top and the seen side face: nothing lies between them and the sensor
  };

  const double x0 = plate_box[0], x1 = plate_box[1], y0 = plate_box[2], y1 = plate_box[3],
               z0 = plate_box[4], z1 = plate_box[5];
  plan.holes.push_back(outer_border("scan-silhouette", view, [=](double step) {
    // The top's edges, and the seen side x = x0 down to the bottom: its top edge is a crease.
    return polygon_curve({{x0, y0, z1},
                          {x1, y0, z1},
                          {x1, y1, z1},
                          {x0, y1, z1},
                          {x0, y1, z0},
                          {x0, y0, z0},
                          {x0, y0, z1}},
                         step);
  }));

  // The seen region around the bore ends where the bore wall faces away (cos phi <= c_seen,
  // phi the wall angle from +x), where it is shadowed (depth 2 r cos phi / tan(tilt)) or at the
  // bottom edge.
  Hole_plan bore = circle_hole(Loop_type::physical, "drilled-through-hole-scan",
                               {bore_x, bore_y, -plate_thickness / 2}, {0, 0, 1}, bore_radius);
  bore.hole.note = "seen at an angle: part of the rim runs on the visible bore wall";
  bore.curve = [=](double step) {
    const double c_seen = grazing / std::sin(tilt);
    const double c_bottom = std::min(1.0, plate_thickness * std::tan(tilt) / (2 * bore_radius));
    const double phi_seen = std::acos(c_seen), phi_bottom = std::acos(c_bottom);
    const auto wall = [=](double phi, double depth) {
      return Vector_3{bore_x + bore_radius * std::cos(phi), bore_y + bore_radius * std::sin(phi),
                      -depth};
    };
    const auto shadow = [=](double phi) {
      return std::min(plate_thickness, 2 * bore_radius * std::cos(phi) / std::tan(tilt));
    };
    Point_coordinates curve = parametric_curve([&](double phi) { return wall(phi, 0); }, phi_seen,
                                               2 * pi - phi_seen, step);
    for (double sign : {-1.0, 1.0}) {
      const double phi = sign * phi_seen;
      append(curve, parametric_curve([&](double depth) { return wall(phi, depth); }, 0, shadow(phi),
                                     step));
      append(curve, parametric_curve([&](double t) { return wall(sign * t, shadow(sign * t)); },
                                     phi_bottom, phi_seen, step));
    }
    append(curve, parametric_curve([&](double phi) { return wall(phi, plate_thickness); },
                                   -phi_bottom, phi_bottom, step));
    return curve;
  };
  plan.holes.push_back(std::move(bore));
  plan.holes.push_back(circle_hole(Loop_type::surface, "dropout", {dropout_x, dropout_y, 0},
                                   {0, 0, 1}, dropout_radius));
  return plan;
}

constexpr double torus_major = 0.65, torus_minor = 0.25;

Scene_plan torus_full()
{
  Scene_plan plan;
  plan.note = "fully sampled torus (radii 0.65, 0.25): no boundary; the hole is given by its axis";
  plan.patches.push_back(torus_patch({0, 0, 0}, {0, 0, 1}, torus_major, torus_minor));
  plan.holes.push_back(axis_only_hole("torus-hole", {0, 0, 0}, {0, 0, 1}, torus_major - torus_minor,
                                      torus_major, 1.25 * torus_minor,
                                      "fully sampled torus: no boundary, hole given by axis"));
  return plan;
}

Scene_plan torus_scan()
{
  const double tilt = degrees(20);
  const Vector_3 view{std::sin(tilt), 0, std::cos(tilt)};
  const double grazing = std::cos(degrees(85));
  Scene_plan plan;
  plan.note = "one-sided orthographic scan of a torus (radii 0.65, 0.25), 20 deg off its axis "
              "(at this tilt the torus does not occlude itself)";
  plan.view = view;
  plan.patches.push_back(torus_patch({0, 0, 0}, {0, 0, 1}, torus_major, torus_minor));
  plan.keep = [=](const Sample& s) { return dot(s.normal, view) > grazing; };
  // At tube angle u the seen normals n(v) = cos v radial(u) + sin v z satisfy
  // A cos v + B sin v > grazing: an arc v0 +- delta; its end towards the inner equator (v = pi)
  // borders the hole, the other is the silhouette.
  const auto silhouette = [=](double side, double step) {
    return parametric_curve(
        [=](double u) {
          const double a = std::cos(u) * view[0] + std::sin(u) * view[1], b = view[2];
          const double v = std::atan2(b, a) + side * std::acos(grazing / std::hypot(a, b));
          const Vector_3 radial{std::cos(u), std::sin(u), 0};
          return (torus_major + torus_minor * std::cos(v)) * radial +
                 Vector_3{0, 0, torus_minor * std::sin(v)};
        },
        0, 2 * pi, step);
  };
  plan.holes.push_back(
      outer_border("scan-silhouette", view, [=](double step) { return silhouette(-1, step); }));
  Hole_plan hole = circle_hole(Loop_type::physical, "torus-hole-scan", {0, 0, 0}, {0, 0, 1},
                               torus_major - torus_minor);
  hole.hole.note = "inner silhouette of a single-view torus scan";
  hole.curve = [=](double step) { return silhouette(1, step); };
  plan.holes.push_back(std::move(hole));
  return plan;
}

Scene_plan pipe()
{
  const Vector_3 axis = normalized({0.336571, -0.533195, -0.776159});
  const Vector_3 center{1.2, -0.05, -0.17};
  const double radius = 0.3, length = 1.5;
  Scene_plan plan;
  plan.note = "one-layer open tube (radius 0.3, length 1.5) in a general pose: two end openings";
  plan.posed = true;
  plan.patches.push_back(cylinder_patch(center, axis, radius, length, false));
  for (double end : {-0.5, 0.5})
    plan.holes.push_back(
        circle_hole(Loop_type::physical, "pipe-end", center + (end * length) * axis, axis, radius));
  return plan;
}

Scene_plan mug()
{
  const double cup_radius = 0.4, cup_height = 0.9;
  const Vector_3 handle_center{0.45, 0, 0.45}, handle_axis{0, 1, 0};
  const double handle_major = 0.25, handle_minor = 0.05;
  Scene_plan plan;
  plan.note = "fully sampled one-layer mug (cup radius 0.4, height 0.9, bottom closed) with a "
              "tube handle: top opening (outer) + handle (axis only)";
  plan.patches.push_back(
      {pi * cup_radius * cup_radius, [=](Random& random) {
         const double rho = cup_radius * std::sqrt(random.uniform());
         const double angle = random.uniform(0, 2 * pi);
         return Sample{{rho * std::cos(angle), rho * std::sin(angle), 0}, {0, 0, -1}};
       }});
  plan.patches.push_back(
      cylinder_patch({0, 0, cup_height / 2}, {0, 0, 1}, cup_radius, cup_height, false));
  plan.patches.push_back(torus_patch(handle_center, handle_axis, handle_major, handle_minor));
  // The handle outside the cup, the cup wall outside the handle: one surface without a seam.
  plan.keep = [=](const Sample& s) {
    const Vector_3& p = s.position;
    if (s.patch == 0) // bottom
      return true;
    if (s.patch == 1) // wall
      return torus_distance(p, handle_center, handle_axis, handle_major, handle_minor) > 0;
    return p[0] * p[0] + p[1] * p[1] > cup_radius * cup_radius;
  };
  Hole_plan opening =
      circle_hole(Loop_type::outer, "cup-opening", {0, 0, cup_height}, {0, 0, 1}, cup_radius);
  opening.hole.accept_types = {Loop_type::outer, Loop_type::surface};
  opening.hole.note = "top opening of a one-layer cup (outer boundary; 'surface' also accepted)";
  plan.holes.push_back(std::move(opening));
  // The opening between wall (x = 0.4) and the handle's inner side (x up to 0.65).
  plan.holes.push_back(
      axis_only_hole("mug-handle", {0.52, 0, 0.45}, handle_axis, 0.15, 0.3, 2 * handle_minor,
                     "handle opening of a fully sampled mug: no boundary, given by axis"));
  return plan;
}

Scene_plan plan_of(Scene_kind kind)
{
  switch (kind) {
  case Scene_kind::plane_holes:
    return plane_holes();
  case Scene_kind::sphere_caps:
    return sphere_caps();
  case Scene_kind::plate_drilled_scan:
    return plate_drilled_scan();
  case Scene_kind::plate_drilled_full:
    return plate_drilled_full();
  case Scene_kind::torus_scan:
    return torus_scan();
  case Scene_kind::torus_full:
    return torus_full();
  case Scene_kind::pipe:
    return pipe();
  case Scene_kind::mug:
    return mug();
  }
  throw std::invalid_argument("generate_scene: unknown kind");
}

// ---------------------------------------------------------------- sampling and ground truth

/// Integer cells of side `cell`, for neighbour queries.
class Grid
{
public:
  Grid(const Point_coordinates& points, double cell) : cell_(cell)
  {
    for (std::size_t i = 0; i < points.size(); ++i)
      cells_[key(coordinates(points[i]))].push_back(i);
  }
  /// Calls visit(index) for every point in the cells within `ring` cells of p's.
  template <class Visit>
  void visit_near(const Vector_3& p, int ring, Visit visit) const
  {
    const std::array<std::int64_t, 3> c = coordinates(p);
    for (std::int64_t dx = -ring; dx <= ring; ++dx)
      for (std::int64_t dy = -ring; dy <= ring; ++dy)
        for (std::int64_t dz = -ring; dz <= ring; ++dz) {
          const auto found = cells_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (found != cells_.end())
            for (std::size_t i : found->second)
              visit(i);
        }
  }

private:
  std::array<std::int64_t, 3> coordinates(const Vector_3& p) const
  {
    return {static_cast<std::int64_t>(std::floor(p[0] / cell_)),
            static_cast<std::int64_t>(std::floor(p[1] / cell_)),
            static_cast<std::int64_t>(std::floor(p[2] / cell_))};
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c)
  {
    // 21 bits per coordinate: the scenes span a few units, cells are >= 1e-4.
    const auto part = [](std::int64_t v) {
      return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1fffffULL;
    };
    return (part(c[0]) << 42) | (part(c[1]) << 21) | part(c[2]);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

double median_nearest_distance(const Point_coordinates& points, double cell)
{
  const Grid grid(points, cell);
  std::vector<double> nearest(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    // Ring r holds every point within r cells of points[i]: grow it until the best is that close.
    int ring = 0;
    do {
      ++ring;
      grid.visit_near(points[i], ring, [&](std::size_t j) {
        if (j != i)
          best = std::min(best, squared_distance(points[i], points[j]));
      });
    } while (best > (ring * cell) * (ring * cell));
    nearest[i] = best;
  }
  for (double& d : nearest)
    d = std::sqrt(d);
  const std::size_t middle = nearest.size() / 2;
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(middle),
                   nearest.end());
  const double upper = nearest[middle];
  if (nearest.size() % 2 == 1)
    return upper;
  const double lower =
      *std::max_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(middle));
  return (lower + upper) / 2;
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
                                                Scene_kind::mug};
  return kinds;
}

std::size_t default_scene_points(Scene_kind kind)
{
  switch (kind) {
  case Scene_kind::pipe:
    return 3000;
  case Scene_kind::plane_holes:
  case Scene_kind::sphere_caps:
  case Scene_kind::plate_drilled_full:
    return 16000;
  default:
    return 12000;
  }
}

Scene generate_scene(Scene_kind kind, const Scene_options& options)
{
  const std::size_t n = options.points == 0 ? default_scene_points(kind) : options.points;
  if (n < minimum_scene_points || n > maximum_scene_points)
    throw std::invalid_argument("generate_scene: points = " + std::to_string(options.points) +
                                " is outside [" + std::to_string(minimum_scene_points) + ", " +
                                std::to_string(maximum_scene_points) + "]");
  if (!(options.noise >= 0 && options.noise <= maximum_scene_noise))
    throw std::invalid_argument("generate_scene: noise = " + std::to_string(options.noise) +
                                " is outside [0, 1] (a fraction of the spacing)");
  Scene_plan plan = plan_of(kind);
  Random random(options.seed);

  // Area-proportional draws over all patches, kept until n are in the cloud.
  std::vector<double> cumulative;
  double total_area = 0;
  for (const Patch& patch : plan.patches)
    cumulative.push_back(total_area += patch.area);
  std::vector<Sample> samples;
  samples.reserve(n);
  std::size_t draws = 0;
  while (samples.size() < n) {
    const double at = random.uniform() * total_area;
    const std::size_t which = static_cast<std::size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end() - 1, at) - cumulative.begin());
    Sample sample = plan.patches[which].draw(random);
    sample.patch = which;
    ++draws;
    if (plan.keep(sample))
      samples.push_back(sample);
  }
  const double kept_area = total_area * static_cast<double>(n) / static_cast<double>(draws);

  Scene scene;
  scene.kind = kind;
  scene.seed = options.seed;
  scene.spacing = std::sqrt(kept_area / static_cast<double>(n));
  scene.noise_sigma_relative = options.noise;
  scene.noise_sigma = options.noise * scene.spacing;
  scene.view_direction = plan.view;
  scene.posed = plan.posed;
  scene.note = plan.note;

  // Rims from the noise-free positions: each point within the band goes to its nearest curve.
  Point_coordinates clean(n);
  for (std::size_t i = 0; i < n; ++i)
    clean[i] = samples[i].position;
  const double band = scene.rim_band * scene.spacing;
  Point_coordinates curve_points;
  std::vector<std::size_t> curve_hole;
  for (std::size_t h = 0; h < plan.holes.size(); ++h) {
    plan.holes[h].hole.curve = plan.holes[h].curve(scene.spacing / 10);
    for (const Vector_3& c : plan.holes[h].hole.curve) {
      curve_points.push_back(c);
      curve_hole.push_back(h);
    }
  }
  std::vector<std::int64_t> nearest_hole(n, -1);
  if (!curve_points.empty()) {
    const Grid curves(curve_points, band);
    for (std::size_t i = 0; i < n; ++i) {
      double best = band * band;
      curves.visit_near(clean[i], 1, [&](std::size_t c) {
        const double d = squared_distance(clean[i], curve_points[c]);
        if (d <= best) {
          const auto h = static_cast<std::int64_t>(curve_hole[c]);
          // Ties go to the lower hole id: the result does not depend on the visiting order.
          if (d < best || nearest_hole[i] < 0 || h < nearest_hole[i])
            nearest_hole[i] = h;
          best = d;
        }
      });
    }
  }

  // Noise along the normal, then a shuffle (the rims follow through `position_of`).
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
    scene.points[i] = s.position + (scene.noise_sigma * random.normal()) * s.normal;
    scene.normals[i] = s.normal;
  }

  for (std::size_t h = 0; h < plan.holes.size(); ++h) {
    Scene_hole& hole = plan.holes[h].hole;
    hole.id = static_cast<std::int64_t>(h);
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < n; ++i)
      if (nearest_hole[i] == static_cast<std::int64_t>(h))
        members.push_back(i);
    if (plan.holes[h].center_from_rim && !members.empty()) {
      Vector_3 sum{0, 0, 0};
      for (std::size_t i : members)
        sum = sum + clean[i];
      hole.center = (1.0 / static_cast<double>(members.size())) * sum;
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
    for (std::size_t i : members) {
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
  scene.spacing_median_nn = median_nearest_distance(scene.points, scene.spacing);
  return scene;
}

} // namespace holes3d::tools
