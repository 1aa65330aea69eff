// The drilled plate and the torus: one-sided scans (orthographic or pinhole sensor) and their
// fully sampled variants. Rims are closed forms: the plate occludes itself only through the
// bore, and the torus not at all up to the largest view angle allowed.
#include "scene_plan.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace holes3d::tools::scenes {

namespace {

bool outside_disc(const Vector_3& p, double cx, double cy, double radius)
{
  return (p[0] - cx) * (p[0] - cx) + (p[1] - cy) * (p[1] - cy) > radius * radius;
}

/// The sensor looking at `center` from `angle` degrees off the z axis, tilted towards x by
/// `tilt_sign`: orthographic, or a pinhole at distance `options.perspective`.
Sensor sensor_of(const Scene_options& options, double tilt_sign, const Vector_3& center,
                 double reach)
{
  const double tilt = degrees(*options.view_angle);
  Sensor sensor;
  sensor.direction = {tilt_sign * std::sin(tilt), 0, std::cos(tilt)};
  sensor.center = center;
  sensor.reach = reach;
  if (options.perspective)
    sensor.position = center + *options.perspective * sensor.direction;
  return sensor;
}

std::string sensor_text(const Scene_options& options)
{
  return options.perspective ? "pinhole (distance " + number_text(*options.perspective) + ")"
                             : std::string("orthographic");
}

// ---------------------------------------------------------------- the drilled plate

// [-0.8, 0.8] x [-0.5, 0.5] x [-thickness, 0], a bore of radius 0.14 along z.
constexpr double plate_x0 = -0.8, plate_x1 = 0.8, plate_y0 = -0.5, plate_y1 = 0.5;
constexpr double bore_x = -0.35, bore_y = 0.05, bore_radius = 0.14;
constexpr double dropout_x = 0.4, dropout_y = -0.1, dropout_radius = 0.11;

// The plate's patches: top, bottom, four sides (x low, x high, y low, y high), bore wall.
constexpr std::size_t plate_top_patch = 0;
constexpr std::size_t plate_side_x0_patch = 2;
constexpr std::size_t plate_wall_patch = 6;

std::vector<Patch> plate_patches(double thickness)
{
  const std::array<double, 6> box = {plate_x0, plate_x1, plate_y0, plate_y1, -thickness, 0};
  std::vector<Patch> patches = {
      rectangle_patch(plate_x0, plate_x1, plate_y0, plate_y1, 0, 1),
      rectangle_patch(plate_x0, plate_x1, plate_y0, plate_y1, -thickness, -1)};
  for (int axis = 0; axis < 2; ++axis)
    for (bool high : {false, true})
      patches.push_back(box_side_patch(box, axis, high));
  patches.push_back(
      cylinder_patch({bore_x, bore_y, -thickness / 2}, {0, 0, 1}, bore_radius, thickness, true));
  return patches;
}

/// The bore wall, and what of the other faces is not in the bore.
bool outside_bore(const Sample& s)
{
  return s.patch == plate_wall_patch || outside_disc(s.position, bore_x, bore_y, bore_radius);
}

struct Disc
{
  double x, y, radius;
};

/// Small missing-data holes on the top, radii 1.5 to 3 x `spacing`, at least 4 spacings from
/// the plate's edges, the bore, the dropout and each other (their rim bands apart).
std::vector<Disc> small_dropouts(std::size_t count, double spacing, Random& random)
{
  std::vector<Disc> placed = {{bore_x, bore_y, bore_radius},
                              {dropout_x, dropout_y, dropout_radius}};
  const double gap = 4 * spacing;
  for (std::size_t attempt = 0; placed.size() < count + 2; ++attempt) {
    if (attempt == 1000 * count)
      throw std::invalid_argument("holes: " + std::to_string(count) +
                                  " small holes do not fit on the plate at this spacing; use "
                                  "fewer holes or more points");
    const double radius = random.uniform(1.5, 3) * spacing;
    const double margin = radius + gap;
    const Disc disc{random.uniform(plate_x0 + margin, plate_x1 - margin),
                    random.uniform(plate_y0 + margin, plate_y1 - margin), radius};
    const bool apart = std::all_of(placed.begin(), placed.end(), [&](const Disc& other) {
      return std::hypot(disc.x - other.x, disc.y - other.y) >= disc.radius + other.radius + gap;
    });
    if (apart)
      placed.push_back(disc);
  }
  return {placed.begin() + 1, placed.end()};
}

/// Orthographic: the bore's rim seen at `tilt` (the closed form). The seen region around the
/// bore ends where the wall faces away (cos phi <= c_seen, phi the wall angle from +x), where
/// it is shadowed (depth 2 r cos phi / tan(tilt)) or at the bottom edge.
Point_coordinates orthographic_bore_rim(double tilt, double thickness, double grazing, double step)
{
  const double c_seen = grazing / std::sin(tilt);
  if (!(c_seen < 1)) // the wall is never seen: the rim is the top circle
    return circle_curve({bore_x, bore_y, 0}, {0, 0, 1}, bore_radius, step);
  const double c_bottom = std::min(1.0, thickness * std::tan(tilt) / (2 * bore_radius));
  const double phi_seen = std::acos(c_seen);
  // Seen down to the bottom between -phi_bottom and phi_bottom (all the seen wall, when the
  // shadow at the grazing line is deeper than the plate).
  const double phi_bottom = std::min(std::acos(c_bottom), phi_seen);
  const auto wall = [=](double phi, double depth) {
    return Vector_3{bore_x + bore_radius * std::cos(phi), bore_y + bore_radius * std::sin(phi),
                    -depth};
  };
  const auto shadow = [=](double phi) {
    return std::min(thickness, 2 * bore_radius * std::cos(phi) / std::tan(tilt));
  };
  Point_coordinates curve =
      parametric_curve([&](double phi) { return wall(phi, 0); }, phi_seen, 2 * pi - phi_seen, step);
  for (double sign : {-1.0, 1.0}) {
    const double phi = sign * phi_seen;
    append(curve,
           parametric_curve([&](double depth) { return wall(phi, depth); }, 0, shadow(phi), step));
    append(curve, parametric_curve([&](double t) { return wall(sign * t, shadow(sign * t)); },
                                   phi_bottom, phi_seen, step));
  }
  if (c_bottom < 1) // else the shadow never reaches the bottom
    append(curve, parametric_curve([&](double phi) { return wall(phi, thickness); }, -phi_bottom,
                                   phi_bottom, step));
  return curve;
}

/// A pinhole at `camera`: the bore's rim. At wall angle phi the wall is seen from the top down
/// to a depth D(phi) = min(thickness, grazing depth, shadow depth), both in closed form (the
/// wall's inward normal is horizontal, so its cosine to the ray falls with depth; the ray
/// leaves through the top opening down to the shadow depth). The rim runs on the wall at that
/// depth, and on the top circle where D <= 0; D is continuous, so this is one closed curve.
Point_coordinates pinhole_bore_rim(const Vector_3& camera, double thickness, double grazing,
                                   double step)
{
  const auto seen_depth = [=](double phi) {
    const double ex = std::cos(phi), ey = std::sin(phi);
    const double mx = camera[0] - bore_x - bore_radius * ex,
                 my = camera[1] - bore_y - bore_radius * ey;
    const double horizontal = mx * mx + my * my;
    // The inward normal's component towards the camera, times the distance.
    const double k = -(ex * mx + ey * my);
    if (k <= 0)
      return -1.0;
    const double reach = k / grazing;
    const double graze =
        reach * reach > horizontal ? std::sqrt(reach * reach - horizontal) - camera[2] : -1.0;
    const double lambda = 2 * bore_radius * k / horizontal;
    const double shadow =
        lambda < 1 ? lambda * camera[2] / (1 - lambda) : std::numeric_limits<double>::infinity();
    return std::min({thickness, graze, shadow});
  };
  Point_coordinates curve = adaptive_curve(
      [&](double phi) {
        const double depth = std::max(0.0, seen_depth(phi));
        return Vector_3{bore_x + bore_radius * std::cos(phi), bore_y + bore_radius * std::sin(phi),
                        -depth};
      },
      0, 2 * pi, step);
  curve.pop_back(); // the closing point repeats the first
  return curve;
}

} // namespace

Scene_plan plate_drilled_full(const Scene_options& options)
{
  const double thickness = *options.thickness;
  Scene_plan plan;
  plan.note = "watertight plate (1.6 x 1 x " + number_text(thickness) +
              ") with a drilled through-hole of radius 0.14: every face sampled, so no boundary; "
              "the bore's edge circles are creases";
  plan.patches = plate_patches(thickness);
  plan.keep = outside_bore;
  Hole_plan bore = circle_hole(Loop_type::physical, "drilled-through-hole",
                               {bore_x, bore_y, -thickness / 2}, {0, 0, 1}, bore_radius);
  bore.hole.rim_role = Rim_role::crease;
  bore.hole.match_by_winding =
      Winding_match{bore.hole.center, bore.hole.axis, 2 * bore_radius, thickness};
  bore.hole.note = "watertight: the rims (edge circles of the bore) are creases, not boundaries";
  bore.curve = [thickness](double step) {
    Point_coordinates curve = circle_curve({bore_x, bore_y, 0}, {0, 0, 1}, bore_radius, step);
    append(curve, circle_curve({bore_x, bore_y, -thickness}, {0, 0, 1}, bore_radius, step));
    return curve;
  };
  plan.holes.push_back(std::move(bore));
  return plan;
}

Scene_plan plate_drilled_scan(const Scene_options& options, Random& random)
{
  const double thickness = *options.thickness;
  const double reach =
      std::sqrt(plate_x1 * plate_x1 + plate_y1 * plate_y1 + thickness * thickness / 4);
  const Sensor sensor = sensor_of(options, -1, {0, 0, -thickness / 2}, reach);
  const double grazing = sensor.grazing_cos;
  const double top_area = (plate_x1 - plate_x0) * (plate_y1 - plate_y0);
  std::vector<Disc> dropouts = {{dropout_x, dropout_y, dropout_radius}};
  if (*options.holes > 0) {
    const std::vector<Disc> small = small_dropouts(
        *options.holes, std::sqrt(top_area / static_cast<double>(options.points)), random);
    dropouts = {small.begin(), small.end()};
  }

  // What faces the sensor: all of the top, none of the bottom and of the sides but x = x0, that
  // one all or nothing (a pinhole could see part of a face; such sensors are refused).
  const auto faces = [&](const Vector_3& p, const Vector_3& normal) {
    return sensor.faces(Sample{p, normal, 0});
  };
  const std::vector<Vector_3> top_corners = {{plate_x0, plate_y0, 0},
                                             {plate_x1, plate_y0, 0},
                                             {plate_x1, plate_y1, 0},
                                             {plate_x0, plate_y1, 0}};
  for (const Vector_3& corner : top_corners)
    if (!faces(corner, {0, 0, 1}))
      throw std::invalid_argument(
          "view-angle: the plate's top is beyond the grazing limit of this sensor in part; use "
          "a smaller view angle or a larger perspective distance");
  const Vector_3 side_normal{-1, 0, 0};
  const bool side_seen = faces({plate_x0, 0, 0}, side_normal);
  for (const Vector_3& corner : std::vector<Vector_3>{{plate_x0, plate_y0, 0},
                                                      {plate_x0, plate_y1, 0},
                                                      {plate_x0, plate_y0, -thickness},
                                                      {plate_x0, plate_y1, -thickness}})
    if (faces(corner, side_normal) != side_seen)
      throw std::invalid_argument(
          "view-angle: the grazing limit of this sensor crosses the plate's side face; use "
          "another view angle or perspective distance");

  Scene_plan plan;
  plan.note = "plate (1.6 x 1 x " + number_text(thickness) +
              ") with a drilled through-hole (radius 0.14), scanned at " +
              number_text(*options.view_angle) + " deg (" + sensor_text(options) +
              ", occlusion by the bore exact); one missing-data hole on the top";
  if (dropouts.size() > 1)
    plan.note +=
        " and " + std::to_string(dropouts.size() - 1) + " small ones (radii 1.5 to 3 spacings)";
  plan.sensor = sensor;
  plan.patches = plate_patches(thickness);
  plan.exists = outside_bore;
  plan.keep = [=](const Sample& s) {
    if (!sensor.faces(s) || !outside_bore(s))
      return false;
    const Vector_3& p = s.position;
    if (s.patch == plate_top_patch)
      for (const Disc& disc : dropouts)
        if (!outside_disc(p, disc.x, disc.y, disc.radius))
          return false;
    if (s.patch == plate_wall_patch) {
      // Bore wall: seen when the ray to the sensor leaves through the top opening (the bore is
      // convex, so then nothing is in the way).
      const Vector_3 ray = sensor.towards(p);
      const Vector_3 exit = p + (-p[2] / ray[2]) * ray;
      return !outside_disc(exit, bore_x, bore_y, bore_radius);
    }
    return true; // top and the seen side face: nothing lies between them and the sensor
  };

  const double z0 = -thickness;
  plan.holes.push_back(outer_border("scan-silhouette", sensor.direction, [=](double step) {
    // The top's edges, and the seen side x = x0 down to the bottom: its top edge is a crease.
    if (!side_seen)
      return polygon_curve(top_corners, step);
    return polygon_curve({{plate_x0, plate_y0, 0},
                          {plate_x1, plate_y0, 0},
                          {plate_x1, plate_y1, 0},
                          {plate_x0, plate_y1, 0},
                          {plate_x0, plate_y1, z0},
                          {plate_x0, plate_y0, z0},
                          {plate_x0, plate_y0, 0}},
                         step);
  }));

  Hole_plan bore = circle_hole(Loop_type::physical, "drilled-through-hole-scan",
                               {bore_x, bore_y, -thickness / 2}, {0, 0, 1}, bore_radius);
  bore.hole.note = "seen at an angle: part of the rim runs on the visible bore wall";
  const double tilt = degrees(*options.view_angle);
  bore.curve = [=](double step) {
    return sensor.position ? pinhole_bore_rim(*sensor.position, thickness, grazing, step)
                           : orthographic_bore_rim(tilt, thickness, grazing, step);
  };
  plan.holes.push_back(std::move(bore));
  for (const Disc& disc : dropouts)
    plan.holes.push_back(
        circle_hole(Loop_type::surface, "dropout", {disc.x, disc.y, 0}, {0, 0, 1}, disc.radius));
  return plan;
}

// ---------------------------------------------------------------- the torus

namespace {

constexpr double torus_major = 0.65, torus_minor = 0.25;

/// The torus's seen region is, at tube angle u, an arc of the tube circle: the silhouette
/// (`side` -1, where it begins in v) and the hole's rim (+1, where it ends), v from the outer
/// equator towards +z. Orthographic: the normals n(v) = cos v radial(u) + sin v z with
/// A cos v + B sin v > grazing, in closed form; a pinhole: the root of that test with the ray
/// to the camera, bracketed near the orthographic one.
Vector_3 torus_contour(const Sensor& sensor, double u, double side)
{
  const Vector_3 radial{std::cos(u), std::sin(u), 0};
  const auto point = [&](double v) {
    return (torus_major + torus_minor * std::cos(v)) * radial +
           Vector_3{0, 0, torus_minor * std::sin(v)};
  };
  const Vector_3 view = sensor.towards(torus_major * radial);
  const double a = std::cos(u) * view[0] + std::sin(u) * view[1], b = view[2];
  const double v0 = std::atan2(b, a) + side * std::acos(sensor.grazing_cos / std::hypot(a, b));
  if (!sensor.position)
    return point(v0);
  // Seen minus not seen: increasing through the root at the arc's start, decreasing at its end.
  const auto margin = [&](double v) {
    const Vector_3 normal = std::cos(v) * radial + Vector_3{0, 0, std::sin(v)};
    return -side * (dot(normal, sensor.towards(point(v))) - sensor.grazing_cos);
  };
  double low = v0, high = v0;
  for (double width = 0.01; !(margin(low) < 0 && margin(high) > 0); width *= 1.5) {
    if (width > pi)
      throw std::logic_error("torus_contour: no silhouette near the orthographic one");
    low = v0 - width;
    high = v0 + width;
  }
  for (int i = 0; i < 100 && high - low > 1e-15; ++i) {
    const double middle = (low + high) / 2;
    (margin(middle) < 0 ? low : high) = middle;
  }
  return point((low + high) / 2);
}

} // namespace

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

Scene_plan torus_scan(const Scene_options& options)
{
  const Sensor sensor = sensor_of(options, 1, {0, 0, 0}, torus_major + torus_minor);
  Scene_plan plan;
  plan.note = "one-sided " + sensor_text(options) + " scan of a torus (radii 0.65, 0.25), " +
              number_text(*options.view_angle) +
              " deg off its axis (at this tilt the torus does not occlude itself)";
  plan.sensor = sensor;
  plan.patches.push_back(torus_patch({0, 0, 0}, {0, 0, 1}, torus_major, torus_minor));
  plan.keep = [=](const Sample& s) { return sensor.faces(s); };
  // Orthographic contours are smooth in u: equal steps (the original closed form); a pinhole
  // moves them less evenly.
  const auto silhouette = [=](double side, double step) {
    const auto contour = [&](double u) { return torus_contour(sensor, u, side); };
    return sensor.position ? adaptive_curve(contour, 0, 2 * pi, step)
                           : parametric_curve(contour, 0, 2 * pi, step);
  };
  plan.holes.push_back(outer_border("scan-silhouette", sensor.direction,
                                    [=](double step) { return silhouette(-1, step); }));
  Hole_plan hole = circle_hole(Loop_type::physical, "torus-hole-scan", {0, 0, 0}, {0, 0, 1},
                               torus_major - torus_minor);
  hole.hole.note = "inner silhouette of a single-view torus scan";
  hole.curve = [=](double step) { return silhouette(1, step); };
  plan.holes.push_back(std::move(hole));
  return plan;
}

} // namespace holes3d::tools::scenes
