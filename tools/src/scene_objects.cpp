// Scenes that are not scans: a plane and a sphere with missing data, one-layer pipes (straight,
// bent) and a mug, a spheroid with many small holes, a thick-walled pipe.
#include "scene_plan.h"

#include <algorithm>
#include <cmath>
#include <functional>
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

} // namespace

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
  plan.patches.push_back(sphere_patch());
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
  plan.patches.push_back(disc_patch(cup_radius));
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

Scene_plan bent_pipe(const Scene_options& options)
{
  const double radius = 0.3, length = 1.5;
  const double bend = *options.bend;
  const double curvature = degrees(bend) / length;
  const Pose pose =
      pose_along(normalized({0.48, 0.36, 0.8}), {0.3, -0.2, 0.1}); // z: the bend's normal
  Scene_plan plan;
  plan.note = "one-layer tube (radius 0.3, centre line 1.5 long) bent by " + number_text(bend) +
              " deg in a general pose: two end openings";
  plan.posed = true;
  plan.patches.push_back(tube_patch(pose, curvature, length, radius));
  for (double s : {0.0, length})
    plan.holes.push_back(circle_hole(Loop_type::physical, "pipe-end",
                                     pose.point(tube_center_line(curvature, s)),
                                     pose.direction(tube_tangent(curvature, s)), radius));
  return plan;
}

namespace {

/// `surface` (one closed patch; `inside` negative within it) with `count` circular holes of
/// radii 3 to 8 x sqrt(area / points), centres uniform on it, rim to rim at least 6 of those
/// spacings apart; each hole removes the surface within its radius of the normal line through
/// its centre and of its centre along that line (no other part of the surface). The largest
/// must stay below `largest_radius` (a fraction of the least radius of curvature, so that each
/// cut is one disc).
Scene_plan closed_surface_with_holes(Patch surface,
                                     const std::function<double(const Vector_3&)>& inside,
                                     double largest_radius, const std::string& kind,
                                     std::size_t count, std::size_t points, Random& random)
{
  const double spacing = std::sqrt(surface.area / static_cast<double>(points));
  if (8 * spacing > largest_radius)
    throw std::invalid_argument("points: " + kind + " needs at least " +
                                std::to_string(static_cast<std::size_t>(
                                    std::ceil(surface.area * std::pow(8 / largest_radius, 2)))) +
                                " points (its holes are 3 to 8 spacings wide)");
  struct Cut
  {
    Vector_3 center, axis;
    double radius;
  };
  std::vector<Cut> cuts;
  for (std::size_t attempt = 0; cuts.size() < count; ++attempt) {
    if (attempt == 1000 * count)
      throw std::invalid_argument("holes: " + std::to_string(count) + " holes do not fit on " +
                                  kind + " at this spacing; use fewer holes or more points");
    const double radius = random.uniform(3, 8) * spacing;
    const Sample at = surface.draw(random);
    const bool apart = std::all_of(cuts.begin(), cuts.end(), [&](const Cut& other) {
      return std::sqrt(squared_distance(at.position, other.center)) >=
             radius + other.radius + 6 * spacing;
    });
    if (apart)
      cuts.push_back({at.position, at.normal, radius});
  }

  Scene_plan plan;
  plan.posed = true;
  plan.patches.push_back(std::move(surface));
  plan.keep = [cuts](const Sample& s) {
    for (const Cut& cut : cuts) {
      const Vector_3 d = s.position - cut.center;
      const double along = dot(d, cut.axis);
      if (std::abs(along) < cut.radius && dot(d, d) - along * along < cut.radius * cut.radius)
        return false;
    }
    return true;
  };
  for (const Cut& cut : cuts) {
    Hole_plan hole = circle_hole(Loop_type::surface, "circle", cut.center, cut.axis, cut.radius);
    // The rim: where the cylinder about the normal line meets the surface, on each of the
    // cylinder's lines the crossing nearest the tangent plane (bracketed, then regula falsi
    // with the Illinois step).
    hole.curve = [=](double step) {
      const auto [e1, e2] = frame(cut.axis);
      Point_coordinates curve = parametric_curve(
          [&](double angle) {
            const Vector_3 q = cut.center + (cut.radius * std::cos(angle)) * e1 +
                               (cut.radius * std::sin(angle)) * e2;
            const auto value = [&](double s) { return inside(q + s * cut.axis); };
            const double start = value(0), reach = cut.radius / 50;
            double low = 0, high = 0;
            for (int k = 1; k <= 50 && high == 0; ++k) // within the cut
              for (double sign : {-1.0, 1.0})
                if (high == 0 && (value(sign * k * reach) < 0) != (start < 0)) {
                  low = sign * (k - 1) * reach;
                  high = sign * k * reach;
                }
            if (high == 0)
              throw std::logic_error("closed_surface_with_holes: a rim line misses the surface");
            double f_low = value(low), f_high = value(high), root = low;
            for (int i = 0, kept = 0; i < 100; ++i) {
              root = (low * f_high - high * f_low) / (f_high - f_low);
              const double f = value(root);
              if (std::abs(f) < 1e-13)
                break;
              if ((f < 0) == (f_low < 0)) {
                low = root, f_low = f;
                f_high /= kept == 1 ? 2 : 1; // the other end stayed twice: halve its weight
                kept = 1;
              } else {
                high = root, f_high = f;
                f_low /= kept == -1 ? 2 : 1;
                kept = -1;
              }
            }
            return q + root * cut.axis;
          },
          0, 2 * pi, step);
      curve.pop_back(); // the closing point repeats the first
      return curve;
    };
    plan.holes.push_back(std::move(hole));
  }
  return plan;
}

} // namespace

Scene_plan spheroid_holes(const Scene_options& options, Random& random)
{
  const double equatorial = 0.75, polar = 1.1;
  const Pose pose = pose_along(normalized({0.2, -0.5, 0.84}), {0.1, -0.2, 0.3});
  const auto inside = [=](const Vector_3& p) {
    const Vector_3 q = pose.local_point(p);
    return (q[0] * q[0] + q[1] * q[1]) / (equatorial * equatorial) + q[2] * q[2] / (polar * polar) -
           1;
  };
  // Half the least radius of curvature, e^2 / p.
  Scene_plan plan = closed_surface_with_holes(
      spheroid_patch(pose, equatorial, polar), inside, 0.5 * equatorial * equatorial / polar,
      "spheroid_holes", *options.holes, options.points, random);
  plan.note = "closed spheroid (semi-axes 0.75, 0.75, 1.1) in a general pose with " +
              std::to_string(*options.holes) +
              " circular missing-data holes (radii 3 to 8 x sqrt(area / points), cut along "
              "the normal at their centres)";
  return plan;
}

Scene_plan blob_holes(const Scene_options& options, Random& random)
{
  const Pose pose = pose_along(normalized({-0.3, 0.6, 0.74}), {-0.1, 0.25, 0.05});
  const auto inside = [=](const Vector_3& p) {
    const Vector_3 q = pose.local_point(p);
    const double length = std::sqrt(dot(q, q));
    return length - blob_radius((1 / length) * q);
  };
  Scene_plan plan = closed_surface_with_holes(blob_patch(pose), inside, 0.25, "blob_holes",
                                              *options.holes, options.points, random);
  plan.note = "closed non-convex blob (a peanut 2.8 long, waist 1.2 wide, with bumps) in a "
              "general pose with " +
              std::to_string(*options.holes) +
              " circular missing-data holes (radii 3 to 8 x sqrt(area / points), cut along "
              "the normal at their centres)";
  return plan;
}

Scene_plan thick_pipe(const Scene_options& options)
{
  const double outer = 0.4, length = 1.2;
  const double inner = outer - *options.thickness;
  const Vector_3 axis = normalized({-0.42, 0.3, 0.856});
  const Vector_3 center{-0.2, 0.35, 0.1};
  Scene_plan plan;
  plan.note = "watertight thick-walled pipe (outer radius 0.4, bore radius " + number_text(inner) +
              ", length 1.2) in a general pose: every face sampled, so no boundary; the bore's "
              "edge circles are creases";
  plan.posed = true;
  plan.patches.push_back(cylinder_patch(center, axis, outer, length, false));
  plan.patches.push_back(cylinder_patch(center, axis, inner, length, true));
  for (double end : {-1.0, 1.0})
    plan.patches.push_back(
        annulus_patch(pose_along(end * axis, center + (end * length / 2) * axis), inner, outer));
  Hole_plan bore = circle_hole(Loop_type::physical, "thick-pipe-bore", center, axis, inner);
  bore.hole.rim_role = Rim_role::crease;
  bore.hole.match_by_winding = Winding_match{center, axis, 2 * inner, length};
  bore.hole.note = "watertight: the rims (edge circles of the bore) are creases, not boundaries";
  bore.curve = [=](double step) {
    Point_coordinates curve = circle_curve(center - (length / 2) * axis, axis, inner, step);
    append(curve, circle_curve(center + (length / 2) * axis, axis, inner, step));
    return curve;
  };
  plan.holes.push_back(std::move(bore));
  return plan;
}

} // namespace holes3d::tools::scenes
