// The scene generator against what its scenes claim, on every kind and on variants of the sensor,
// shape and sampling options: rims near their true curves (in the sensor's grid of rays for scan
// lines), true curves on the cloud's border, only what the sensor sees, hole counts and shapes,
// perfect scores for the ground truth itself, determinism and the options' limits.
#include <holes3d/tools/evaluation.h>
#include <holes3d/tools/synthetic_scenes.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

using namespace holes3d;
using namespace holes3d::tools;

namespace {

using Vector = std::array<double, 3>;

constexpr double pi = 3.14159265358979323846;

Vector plus(const Vector& a, const Vector& b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

Vector minus(const Vector& a, const Vector& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

Vector scaled(double s, const Vector& a)
{
  return {s * a[0], s * a[1], s * a[2]};
}

double dot(const Vector& a, const Vector& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vector cross(const Vector& a, const Vector& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double distance(const Vector& a, const Vector& b)
{
  const Vector d = minus(a, b);
  return std::sqrt(dot(d, d));
}

Vector unit(const Vector& a)
{
  return scaled(1 / std::sqrt(dot(a, a)), a);
}

double distance_to_curve(const Vector& p, const Point_coordinates& curve)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Vector& c : curve)
    best = std::min(best, distance(p, c));
  return best;
}

struct Variant
{
  Scene_kind kind;
  Scene_options options;
  std::string name;
  /// Expected surface, physical and outer holes.
  std::array<std::size_t, 3> counts;
};

Scene_options with(std::size_t points, double noise, std::uint64_t seed,
                   const std::function<void(Scene_options&)>& change = {})
{
  Scene_options options;
  options.points = points;
  options.noise = noise;
  options.seed = seed;
  if (change)
    change(options);
  return options;
}

/// Every kind, and the sensor, shape and sampling options on the kinds they apply to.
std::vector<Variant> variants(std::size_t points, double noise, std::uint64_t seed)
{
  using K = Scene_kind;
  const auto o = [&](const std::function<void(Scene_options&)>& change = {}) {
    return with(points, noise, seed, change);
  };
  return {
      {K::plane_holes, o(), "plane_holes", {4, 0, 1}},
      {K::sphere_caps, o(), "sphere_caps", {3, 0, 0}},
      {K::plate_drilled_scan, o(), "plate_drilled_scan", {1, 1, 1}},
      {K::plate_drilled_full, o(), "plate_drilled_full", {0, 1, 0}},
      {K::torus_scan, o(), "torus_scan", {0, 1, 1}},
      {K::torus_full, o(), "torus_full", {0, 1, 0}},
      {K::pipe, o(), "pipe", {0, 2, 0}},
      {K::mug, o(), "mug", {0, 1, 1}},
      {K::bent_pipe, o(), "bent_pipe", {0, 2, 0}},
      {K::spheroid_holes,
       with(std::max<std::size_t>(points, 10000), noise, seed),
       "spheroid_holes",
       {30, 0, 0}},
      {K::blob_holes,
       with(std::max<std::size_t>(points, 15000), noise, seed),
       "blob_holes",
       {30, 0, 0}},
      {K::thick_pipe, o(), "thick_pipe", {0, 1, 0}},
      {K::plate_drilled_scan,
       o([](Scene_options& s) {
         s.thickness = 0.45;
         s.view_angle = 42;
       }),
       "thick plate at 42 deg",
       {1, 1, 1}},
      {K::plate_drilled_scan,
       o([](Scene_options& s) {
         s.thickness = 0.45;
         s.view_angle = 42;
         s.perspective = 3;
       }),
       "thick plate, pinhole",
       {1, 1, 1}},
      {K::plate_drilled_scan,
       o([](Scene_options& s) { s.view_angle = 3; }),
       "plate from above (no side, no wall)",
       {1, 1, 1}},
      {K::plate_drilled_scan,
       with(std::max<std::size_t>(points, 6000), noise, seed,
            [](Scene_options& s) {
              s.sampling = Scene_sampling::scanlines;
              s.holes = 4;
            }),
       "plate, scan lines, small holes",
       {5, 1, 1}},
      {K::plate_drilled_scan,
       o([](Scene_options& s) {
         s.sampling = Scene_sampling::scanlines;
         s.view_angle = 60;
         s.perspective = 2.5;
       }),
       "plate, scan lines, pinhole",
       {1, 1, 1}},
      {K::plate_drilled_full,
       o([](Scene_options& s) {
         s.thickness = 0.3;
         s.sampling = Scene_sampling::grid;
       }),
       "thick watertight plate, grid",
       {0, 1, 0}},
      {K::torus_scan,
       o([](Scene_options& s) {
         s.view_angle = 45;
         s.perspective = 3;
       }),
       "torus at 45 deg, pinhole",
       {0, 1, 1}},
      {K::torus_scan,
       o([](Scene_options& s) {
         s.view_angle = 55;
         s.sampling = Scene_sampling::scanlines;
       }),
       "torus at 55 deg, scan lines",
       {0, 1, 1}},
      {K::torus_scan,
       o([](Scene_options& s) {
         s.view_angle = 30;
         s.perspective = 2;
         s.sampling = Scene_sampling::scanlines;
       }),
       "torus, scan lines, pinhole",
       {0, 1, 1}},
      {K::bent_pipe, o([](Scene_options& s) { s.bend = 0; }), "straight bent_pipe", {0, 2, 0}},
      {K::bent_pipe,
       o([](Scene_options& s) {
         s.bend = 180;
         s.sampling = Scene_sampling::grid;
       }),
       "bent_pipe 180 deg, grid",
       {0, 2, 0}},
      {K::thick_pipe, o([](Scene_options& s) { s.thickness = 0.25; }), "thin bore", {0, 1, 0}},
      {K::mug,
       o([](Scene_options& s) { s.sampling = Scene_sampling::grid; }),
       "mug, grid",
       {0, 1, 1}},
      {K::spheroid_holes,
       with(10000, noise, seed, [](Scene_options& s) { s.holes = 12; }),
       "spheroid, 12 holes",
       {12, 0, 0}},
  };
}

/// A point's coordinates in the scan's grid of rays (Scene::ray_step), computed here again.
Vector sensor_grid(const Scene& scene, const Vector& p)
{
  const Vector d = *scene.view_direction;
  const Vector helper = std::abs(d[1]) < 0.9 ? Vector{0, 1, 0} : Vector{1, 0, 0};
  const Vector along = unit(minus(helper, scaled(dot(helper, d), d)));
  const Vector across = cross(d, along);
  const double step = scene.ray_step, step_across = scene.anisotropy * scene.ray_step;
  if (!scene.sensor_position) {
    const Vector v = minus(p, scene.sensor_center);
    return {dot(v, along) / step, dot(v, across) / step_across, 0};
  }
  const Vector v = minus(p, *scene.sensor_position);
  const double depth = -dot(v, d);
  return {dot(v, along) / (depth * step), dot(v, across) / (depth * step_across), 0};
}

/// Unit vector from p towards the scan's sensor.
Vector towards_sensor(const Scene& scene, const Vector& p)
{
  return scene.sensor_position ? unit(minus(*scene.sensor_position, p)) : *scene.view_direction;
}

/// The scene's ground truth as the scorer reads it.
Ground_truth ground_truth(const Scene& scene)
{
  Ground_truth truth;
  for (const Scene_hole& hole : scene.holes) {
    Ground_truth_hole h;
    h.id = hole.id;
    h.type = hole.type;
    h.accept_types = hole.accept_types;
    h.rim = hole.rim;
    h.rim_role = hole.rim_role;
    h.match_by_rim = hole.match_by_rim;
    h.match_by_winding = hole.match_by_winding;
    h.shape = hole.shape;
    truth.holes.push_back(h);
  }
  return truth;
}

/// Whether the ray from p towards `direction` meets the surface whose signed distance (or a lower
/// bound of it) is `sdf`, before `far`: sphere tracing from just above p.
bool occluded(const Vector& p, const Vector& normal, const Vector& direction, double far,
              const std::function<double(const Vector&)>& sdf)
{
  const double lift = 1e-4;
  Vector q = plus(p, scaled(lift, normal));
  double travelled = 0;
  for (int step = 0; step < 100000; ++step) {
    const double d = sdf(q);
    if (d < 1e-7)
      return true;
    if (std::abs(q[0]) + std::abs(q[1]) + std::abs(q[2]) > 5 || travelled > far)
      return false;
    const double advance = std::max(d, 1e-6);
    q = plus(q, scaled(advance, direction));
    travelled += advance;
  }
  return true;
}

} // namespace

TEST_CASE("generate_scene: the same options give the same scene, another seed another one",
          "[generate]")
{
  const std::vector<Variant> a_variants = variants(1000, 0.2, 42);
  const std::vector<Variant> c_variants = variants(1000, 0.2, 43);
  for (std::size_t v = 0; v < a_variants.size(); ++v) {
    INFO(a_variants[v].name);
    const Scene a = generate_scene(a_variants[v].kind, a_variants[v].options);
    const Scene b = generate_scene(a_variants[v].kind, a_variants[v].options);
    CHECK(a.points == b.points);
    CHECK(a.normals == b.normals);
    CHECK(a.boundary_labels == b.boundary_labels);
    CHECK(a.spacing == b.spacing);
    REQUIRE(a.holes.size() == b.holes.size());
    for (std::size_t h = 0; h < a.holes.size(); ++h) {
      CHECK(a.holes[h].rim == b.holes[h].rim);
      CHECK(a.holes[h].center == b.holes[h].center);
    }
    const Scene c = generate_scene(c_variants[v].kind, c_variants[v].options);
    CHECK(c.points != a.points);
  }
}

TEST_CASE("generate_scene: rims, labels and normals agree with the cloud", "[generate]")
{
  const double noise = 0.1;
  for (const Variant& variant : variants(1000, noise, 7)) {
    INFO(variant.name);
    const Scene scene = generate_scene(variant.kind, variant.options);
    const std::size_t n = scene.points.size();
    const auto asked = static_cast<double>(variant.options.points);
    if (variant.options.sampling == Scene_sampling::uniform)
      REQUIRE(n == variant.options.points);
    else
      REQUIRE(std::abs(static_cast<double>(n) - asked) <= asked / 100);
    REQUIRE(scene.normals.size() == n);
    REQUIRE(scene.boundary_labels.size() == n);
    CHECK(scene.spacing > 0);
    CHECK(scene.spacing_median_nn > 0);
    CHECK(scene.spacing_median_nn < scene.spacing);
    CHECK(scene.noise_sigma == Approx(noise * scene.spacing));
    const bool in_rays = variant.options.sampling == Scene_sampling::scanlines;
    CHECK(scene.rim_band_in_rays == in_rays);

    for (const Vector& normal : scene.normals)
      REQUIRE(std::sqrt(dot(normal, normal)) == Approx(1).margin(1e-12));
    if (scene.view_direction) {
      const double grazing = std::cos(scene.grazing_limit_degrees * pi / 180);
      for (std::size_t i = 0; i < n; ++i)
        REQUIRE(dot(scene.normals[i], towards_sensor(scene, scene.points[i])) > grazing - 1e-3);
    }

    // Distances in space, or in the sensor's grid of rays (the noise runs along the ray: it
    // does not move a point in that grid).
    const auto place = [&](const Vector& p) { return in_rays ? sensor_grid(scene, p) : p; };
    const double band = in_rays ? scene.rim_band : scene.rim_band * scene.spacing;
    const double slack = in_rays ? 1e-6 : 6 * scene.noise_sigma;
    Point_coordinates placed(n);
    for (std::size_t i = 0; i < n; ++i)
      placed[i] = place(scene.points[i]);

    std::array<std::size_t, 3> counts{0, 0, 0};
    std::vector<std::int64_t> expected_labels(n, -1);
    std::vector<int> rims_of(n, 0);
    std::vector<Point_coordinates> curves;
    for (std::size_t h = 0; h < scene.holes.size(); ++h) {
      const Scene_hole& hole = scene.holes[h];
      INFO("hole " << h << " " << hole.shape);
      CHECK(hole.id == static_cast<std::int64_t>(h));
      ++counts[hole.type == Loop_type::surface ? 0 : hole.type == Loop_type::physical ? 1 : 2];
      REQUIRE(!hole.accept_types.empty());
      CHECK(hole.accept_types.front() == hole.type);
      CHECK(std::sqrt(dot(hole.axis, hole.axis)) == Approx(1).margin(1e-5));
      Point_coordinates curve;
      for (const Vector& c : hole.curve)
        curve.push_back(place(c));
      curves.push_back(curve);
      if (hole.rim_role == Rim_role::none) {
        CHECK(hole.rim.empty());
        CHECK(hole.curve.empty());
        CHECK(!hole.match_by_rim);
        REQUIRE(hole.match_by_winding.has_value());
        CHECK(hole.match_by_winding->max_radius > *hole.radius);
        continue;
      }
      REQUIRE(!hole.rim.empty());
      CHECK(hole.match_by_rim);
      for (Point_id id : hole.rim) {
        REQUIRE(id < n);
        ++rims_of[id];
        if (hole.rim_role == Rim_role::boundary)
          expected_labels[id] = hole.id;
        REQUIRE(distance_to_curve(placed[id], curve) <= band + slack);
      }
    }
    // Conversely, every point well inside a band is on a rim (its nearest); points outside the
    // curve's bounding box grown by the band are not.
    for (const Point_coordinates& curve : curves) {
      if (curve.empty())
        continue;
      Vector low = curve.front(), high = curve.front();
      for (const Vector& c : curve)
        for (int k = 0; k < 3; ++k) {
          low[k] = std::min(low[k], c[k] - band);
          high[k] = std::max(high[k], c[k] + band);
        }
      for (std::size_t i = 0; i < n; ++i) {
        const Vector& p = placed[i];
        const bool inside = p[0] >= low[0] && p[0] <= high[0] && p[1] >= low[1] &&
                            p[1] <= high[1] && p[2] >= low[2] && p[2] <= high[2];
        if (inside && distance_to_curve(p, curve) < band - slack)
          REQUIRE(rims_of[i] == 1);
      }
    }
    CHECK(counts == variant.counts);
    CHECK(scene.boundary_labels == expected_labels);
    CHECK(*std::max_element(rims_of.begin(), rims_of.end()) <= 1);
  }
}

TEST_CASE("generate_scene: the true rim curves run along the border of the cloud", "[generate]")
{
  // Noise-free and dense: near each curve sample there is a point, and the points within 2.5
  // spacings, seen in the tangent plane of the nearest one, leave a gap of more than 80 degrees
  // (at least 90 at a hole's corner, 180 along a smooth border; inside the surface a gap that
  // wide is rare, so a curve off the border fails on most of its samples).
  for (const Variant& variant : variants(8000, 0, 11)) {
    if (variant.options.sampling != Scene_sampling::uniform)
      continue; // the curves do not depend on the sampling
    INFO(variant.name);
    const Scene scene = generate_scene(variant.kind, variant.options);
    const double radius = 2.5 * scene.spacing, reach = 3 * scene.spacing;
    // The points sorted by x: those within `reach` of a sample lie in a slab of the order.
    std::vector<std::size_t> by_x(scene.points.size());
    for (std::size_t i = 0; i < by_x.size(); ++i)
      by_x[i] = i;
    std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) {
      return scene.points[a][0] < scene.points[b][0];
    });
    for (const Scene_hole& hole : scene.holes) {
      if (hole.rim_role != Rim_role::boundary)
        continue;
      INFO(hole.shape);
      std::size_t far = 0, surrounded = 0, checked = 0;
      const std::size_t stride = std::max<std::size_t>(1, hole.curve.size() / 60);
      for (std::size_t c = 0; c < hole.curve.size(); c += stride, ++checked) {
        const Vector& q = hole.curve[c];
        std::size_t nearest = by_x.front();
        std::vector<Vector> near;
        const auto first =
            std::lower_bound(by_x.begin(), by_x.end(), q[0] - reach,
                             [&](std::size_t i, double x) { return scene.points[i][0] < x; });
        for (auto it = first; it != by_x.end() && scene.points[*it][0] <= q[0] + reach; ++it) {
          const double d = distance(scene.points[*it], q);
          if (d < distance(scene.points[nearest], q))
            nearest = *it;
          if (d < radius)
            near.push_back(minus(scene.points[*it], q));
        }
        // Random sampling leaves a gap of 3 spacings at a straight border with probability
        // e^-14, at a right-angled corner of the surface e^-7.
        far += distance(scene.points[nearest], q) > reach;
        const Vector n = scene.normals[nearest];
        const Vector e1 = unit(cross(n, std::abs(n[0]) < 0.9 ? Vector{1, 0, 0} : Vector{0, 1, 0}));
        const Vector e2 = cross(n, e1);
        std::vector<double> angles;
        for (const Vector& v : near)
          if (dot(v, e1) != 0 || dot(v, e2) != 0)
            angles.push_back(std::atan2(dot(v, e2), dot(v, e1)));
        std::sort(angles.begin(), angles.end());
        double gap = angles.empty() ? 2 * pi : angles.front() + 2 * pi - angles.back();
        for (std::size_t a = 1; a < angles.size(); ++a)
          gap = std::max(gap, angles[a] - angles[a - 1]);
        surrounded += gap < 80 * pi / 180;
      }
      CHECK(far == 0);
      CHECK(surrounded == 0);
      CHECK(checked >= 60);
    }
  }
}

TEST_CASE("generate_scene: scans keep only what the sensor sees", "[generate]")
{
  const double major = 0.65, minor = 0.25;
  const auto torus = [&](const Vector& q) {
    return std::hypot(std::hypot(q[0], q[1]) - major, q[2]) - minor;
  };
  // The drilled plate: the box minus the bore (the max of the two distances is a lower bound).
  const auto plate = [](double thickness) {
    return [thickness](const Vector& q) {
      const Vector half{0.8, 0.5, thickness / 2};
      const Vector centre{0, 0, -thickness / 2};
      double outside = 0, inside = -std::numeric_limits<double>::infinity();
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(q[c] - centre[c]) - half[c];
        outside += std::max(d, 0.0) * std::max(d, 0.0);
        inside = std::max(inside, d);
      }
      const double box = std::sqrt(outside) + std::min(inside, 0.0);
      const double bore = 0.14 - std::hypot(q[0] + 0.35, q[1] - 0.05);
      return std::max(box, bore);
    };
  };
  for (const Variant& variant : variants(2000, 0, 3)) {
    if (!is_scan(variant.kind))
      continue;
    INFO(variant.name);
    const Scene scene = generate_scene(variant.kind, variant.options);
    REQUIRE(scene.view_direction.has_value());
    const std::function<double(const Vector&)> sdf =
        variant.kind == Scene_kind::torus_scan
            ? std::function<double(const Vector&)>(torus)
            : std::function<double(const Vector&)>(plate(*scene.options.thickness));
    std::size_t off_surface = 0, hidden = 0;
    for (std::size_t i = 0; i < scene.points.size(); ++i) {
      const Vector& p = scene.points[i];
      if (std::abs(sdf(p)) > 1e-6)
        ++off_surface;
      const double far = scene.sensor_position ? distance(*scene.sensor_position, p)
                                               : std::numeric_limits<double>::infinity();
      if (occluded(p, scene.normals[i], towards_sensor(scene, p), far, sdf))
        ++hidden;
    }
    CHECK(off_surface == 0);
    CHECK(hidden == 0);
  }
}

TEST_CASE("generate_scene: scan-line points lie on the sensor's grid of rays", "[generate]")
{
  for (const Variant& variant : variants(3000, 0.3, 5)) {
    if (variant.options.sampling != Scene_sampling::scanlines)
      continue;
    INFO(variant.name);
    const Scene scene = generate_scene(variant.kind, variant.options);
    REQUIRE(scene.ray_step > 0);
    CHECK(scene.anisotropy == 2);
    std::set<std::pair<long, long>> rays;
    for (const Vector& p : scene.points) {
      const Vector g = sensor_grid(scene, p);
      REQUIRE(std::abs(g[0] - std::round(g[0])) < 1e-4);
      REQUIRE(std::abs(g[1] - std::round(g[1])) < 1e-4);
      rays.insert({std::lround(g[0]), std::lround(g[1])});
    }
    CHECK(rays.size() == scene.points.size()); // one point per ray
  }
}

TEST_CASE("generate_scene: the ground truth itself scores 1", "[generate]")
{
  for (const Variant& variant : variants(1500, 0.2, 9)) {
    INFO(variant.name);
    const Scene scene = generate_scene(variant.kind, variant.options);
    std::vector<Point_id> boundary;
    std::vector<Scored_loop> loops;
    bool axis_only = false;
    for (const Scene_hole& hole : scene.holes) {
      axis_only = axis_only || hole.rim.empty();
      if (hole.rim_role == Rim_role::boundary)
        boundary.insert(boundary.end(), hole.rim.begin(), hole.rim.end());
      if (!hole.rim.empty())
        loops.push_back({hole.type, hole.rim}); // sorted by angle around the axis
    }
    if (axis_only)
      continue; // a hole given by its axis has no rim to make a loop of
    const Evaluation evaluation =
        evaluate_detection(scene.points, ground_truth(scene), boundary, loops);
    if (!boundary.empty())
      CHECK(evaluation.boundary.f1 == Approx(1));
    CHECK(evaluation.hole_recall == Approx(1));
    CHECK(evaluation.hole_recall_covered == Approx(1));
    CHECK(evaluation.false_loops == 0);
    CHECK(evaluation.class_accuracy == Approx(1));
    if (evaluation.outer_boundaries > 0)
      CHECK(evaluation.outer_label_accuracy == Approx(1));
  }
}

TEST_CASE("generate_scene: a bent pipe's ends are the bend apart", "[generate]")
{
  for (double bend : {0.0, 45.0, 120.0, 180.0}) {
    INFO("bend " << bend);
    Scene_options options = with(2000, 0, 1);
    options.bend = bend;
    const Scene scene = generate_scene(Scene_kind::bent_pipe, options);
    REQUIRE(scene.holes.size() == 2);
    const Scene_hole &a = scene.holes[0], &b = scene.holes[1];
    CHECK(*a.radius == Approx(0.3));
    // The angle between the end axes, and the chord between the end centres of a centre line
    // 1.5 long bent by that angle.
    CHECK(std::acos(std::clamp(dot(a.axis, b.axis), -1.0, 1.0)) * 180 / pi ==
          Approx(bend).margin(1e-3));
    const double angle = bend * pi / 180;
    const double chord = angle == 0 ? 1.5 : 2 * (1.5 / angle) * std::sin(angle / 2);
    CHECK(distance(a.center, b.center) == Approx(chord).margin(1e-5));
  }
}

TEST_CASE("generate_scene: a closed surface's holes are apart and 3 to 8 spacings wide",
          "[generate]")
{
  for (const auto& [kind, holes] :
       std::vector<std::pair<Scene_kind, std::size_t>>{{Scene_kind::spheroid_holes, 1},
                                                       {Scene_kind::spheroid_holes, 20},
                                                       {Scene_kind::spheroid_holes, 40},
                                                       {Scene_kind::blob_holes, 30}}) {
    INFO(to_string(kind) << ", " << holes << " holes");
    Scene_options options = with(15000, 0.1, holes);
    options.holes = holes;
    const Scene scene = generate_scene(kind, options);
    REQUIRE(scene.holes.size() == holes);
    // The nominal spacing before the holes were cut: sqrt(area / points), slightly above the
    // spacing of the cut surface.
    const double nominal = scene.spacing * 1.2;
    for (const Scene_hole& a : scene.holes) {
      CHECK(a.type == Loop_type::surface);
      CHECK(*a.radius >= 3 * scene.spacing);
      CHECK(*a.radius <= 8 * nominal);
      CHECK(a.rim.size() >= 15);
      for (const Scene_hole& b : scene.holes)
        if (a.id < b.id)
          CHECK(distance(a.center, b.center) > *a.radius + *b.radius + 5 * scene.spacing);
    }
  }
}

TEST_CASE("generate_scene: watertight kinds have no boundary, their bore matches by winding",
          "[generate]")
{
  for (Scene_kind kind :
       {Scene_kind::torus_full, Scene_kind::plate_drilled_full, Scene_kind::thick_pipe}) {
    INFO(to_string(kind));
    const Scene scene = generate_scene(kind, with(1000, 0.1, 5));
    CHECK(std::count(scene.boundary_labels.begin(), scene.boundary_labels.end(), -1) == 1000);
    REQUIRE(scene.holes.size() == 1);
    CHECK(scene.holes[0].type == Loop_type::physical);
    CHECK(scene.holes[0].match_by_winding.has_value());
  }
}

TEST_CASE("generate_scene: a jittered grid is more regular than random draws", "[generate]")
{
  // Median nearest-neighbour distance over the spacing: about 0.47 for uniform random points,
  // 1 for a square lattice.
  const auto ratio = [](Scene_sampling sampling) {
    Scene_options options = with(8000, 0, 2);
    options.sampling = sampling;
    const Scene scene = generate_scene(Scene_kind::plane_holes, options);
    return scene.spacing_median_nn / scene.spacing;
  };
  const double uniform = ratio(Scene_sampling::uniform), grid = ratio(Scene_sampling::grid);
  CHECK(uniform < 0.55);
  CHECK(grid > 0.75);
}

TEST_CASE("generate_scene: a jittered grid stays a grid at poles and centres", "[generate]")
{
  // Where a parametrisation is singular (a sphere's pole, a disc's centre) its cells would be
  // slivers: points close together along the parallels. The grid pieces keep the median nearest
  // neighbour near a square grid's there too.
  const Vector axis = unit({0.2, -0.5, 0.84});
  const std::vector<std::tuple<Scene_kind, std::size_t, Vector>> places = {
      {Scene_kind::sphere_caps, 16000, {0, 0, -1}},
      {Scene_kind::spheroid_holes, 15000, plus(Vector{0.1, -0.2, 0.3}, scaled(1.1, axis))},
      {Scene_kind::spheroid_holes, 15000, minus(Vector{0.1, -0.2, 0.3}, scaled(1.1, axis))},
      {Scene_kind::mug, 12000, {0, 0, 0}}};
  for (const auto& [kind, points, place] : places) {
    INFO(to_string(kind) << " near " << place[0] << " " << place[1] << " " << place[2]);
    Scene_options options = with(points, 0, 4);
    options.sampling = Scene_sampling::grid;
    if (kind == Scene_kind::spheroid_holes)
      options.holes = 1;
    const Scene scene = generate_scene(kind, options);
    std::vector<double> nearest;
    for (const Vector& p : scene.points) {
      if (distance(p, place) > 6 * scene.spacing)
        continue;
      double best = std::numeric_limits<double>::infinity();
      for (const Vector& q : scene.points)
        if (&q != &p)
          best = std::min(best, distance(p, q));
      nearest.push_back(best / scene.spacing);
    }
    REQUIRE(nearest.size() > 50);
    std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
    CHECK(nearest[nearest.size() / 2] > 0.65);
  }
}

TEST_CASE("generate_scene: bad options are refused, naming the option", "[generate]")
{
  const auto refused = [](Scene_kind kind, const std::function<void(Scene_options&)>& change,
                          const std::string& option) {
    Scene_options options;
    change(options);
    INFO(to_string(kind) << " " << option);
    try {
      generate_scene(kind, options);
      FAIL("accepted");
    } catch (const std::invalid_argument& error) {
      CHECK(std::string(error.what()).rfind(option + ": ", 0) == 0);
    }
  };
  using K = Scene_kind;
  refused(
      K::pipe, [](Scene_options& o) { o.points = minimum_scene_points - 1; }, "points");
  refused(
      K::pipe, [](Scene_options& o) { o.points = maximum_scene_points + 1; }, "points");
  refused(
      K::pipe, [](Scene_options& o) { o.noise = -0.1; }, "noise");
  refused(
      K::pipe, [](Scene_options& o) { o.noise = 1.5; }, "noise");
  refused(
      K::pipe, [](Scene_options& o) { o.noise = std::nan(""); }, "noise");
  refused(
      K::pipe, [](Scene_options& o) { o.sampling = Scene_sampling::scanlines; }, "sampling");
  refused(
      K::pipe, [](Scene_options& o) { o.view_angle = 10; }, "view-angle");
  refused(
      K::mug, [](Scene_options& o) { o.perspective = 3; }, "perspective");
  refused(
      K::torus_scan, [](Scene_options& o) { o.view_angle = 60; }, "view-angle");
  refused(
      K::plate_drilled_scan, [](Scene_options& o) { o.view_angle = -1; }, "view-angle");
  refused(
      K::plate_drilled_scan, [](Scene_options& o) { o.view_angle = 81; }, "view-angle");
  refused(
      K::torus_scan, [](Scene_options& o) { o.perspective = 1; }, "perspective");
  refused(
      K::torus_scan, [](Scene_options& o) { o.thickness = 0.2; }, "thickness");
  refused(
      K::plate_drilled_scan, [](Scene_options& o) { o.thickness = 0.01; }, "thickness");
  refused(
      K::thick_pipe, [](Scene_options& o) { o.thickness = 0.4; }, "thickness");
  refused(
      K::pipe, [](Scene_options& o) { o.bend = 90; }, "bend");
  refused(
      K::bent_pipe, [](Scene_options& o) { o.bend = 181; }, "bend");
  refused(
      K::bent_pipe, [](Scene_options& o) { o.bend = std::nan(""); }, "bend");
  refused(
      K::torus_full, [](Scene_options& o) { o.holes = 3; }, "holes");
  refused(
      K::blob_holes, [](Scene_options& o) { o.sampling = Scene_sampling::grid; }, "sampling");
  refused(
      K::spheroid_holes, [](Scene_options& o) { o.holes = 0; }, "holes");
  refused(
      K::spheroid_holes, [](Scene_options& o) { o.holes = 61; }, "holes");
  // Limits that show while planning: too few points for the spheroid's holes, too many holes
  // for the plate, a pinhole whose grazing limit crosses the plate's side face.
  refused(
      K::spheroid_holes, [](Scene_options& o) { o.points = 2000; }, "points");
  refused(
      K::plate_drilled_scan,
      [](Scene_options& o) {
        o.points = 500;
        o.holes = 40;
      },
      "holes");
  refused(
      K::plate_drilled_scan,
      [](Scene_options& o) {
        o.view_angle = 28.5;
        o.perspective = 2;
      },
      "view-angle");
}

TEST_CASE("scene_kinds: names are distinct and default sizes are accepted", "[generate]")
{
  std::set<std::string> names;
  for (Scene_kind kind : scene_kinds()) {
    names.insert(to_string(kind));
    CHECK(default_scene_points(kind) >= minimum_scene_points);
    CHECK(default_scene_points(kind) <= maximum_scene_points);
    CHECK(default_scene_options(kind).points == default_scene_points(kind));
    CHECK_NOTHROW(check_scene_options(kind, default_scene_options(kind)));
  }
  CHECK(names.size() == scene_kinds().size());
  CHECK(names.size() == 12);
  CHECK(generate_scene(Scene_kind::pipe).points.size() == default_scene_points(Scene_kind::pipe));
}
