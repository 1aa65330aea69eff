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
#include <utility>
#include <vector>

using namespace holes3d;
using namespace holes3d::tools;

namespace {

using Vector = std::array<double, 3>;

double dot(const Vector& a, const Vector& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double distance(const Vector& a, const Vector& b)
{
  const Vector d{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return std::sqrt(dot(d, d));
}

double distance_to_curve(const Vector& p, const Point_coordinates& curve)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Vector& c : curve)
    best = std::min(best, distance(p, c));
  return best;
}

struct Hole_counts
{
  std::size_t surface, physical, outer;
};

Hole_counts expected_counts(Scene_kind kind)
{
  switch (kind) {
  case Scene_kind::plane_holes:
    return {4, 0, 1};
  case Scene_kind::sphere_caps:
    return {3, 0, 0};
  case Scene_kind::plate_drilled_scan:
    return {1, 1, 1};
  case Scene_kind::plate_drilled_full:
  case Scene_kind::torus_full:
    return {0, 1, 0};
  case Scene_kind::torus_scan:
    return {0, 1, 1};
  case Scene_kind::pipe:
    return {0, 2, 0};
  case Scene_kind::mug:
    return {0, 1, 1};
  }
  return {0, 0, 0};
}

/// Whether the ray from p towards `direction` meets the surface whose signed distance (or a lower
/// bound of it) is `sdf`: sphere tracing from just above p.
bool occluded(const Vector& p, const Vector& normal, const Vector& direction,
              const std::function<double(const Vector&)>& sdf)
{
  const double lift = 1e-4;
  Vector q{p[0] + lift * normal[0], p[1] + lift * normal[1], p[2] + lift * normal[2]};
  for (int step = 0; step < 100000; ++step) {
    const double d = sdf(q);
    if (d < 1e-7)
      return true;
    if (std::abs(q[0]) + std::abs(q[1]) + std::abs(q[2]) > 5)
      return false;
    for (int c = 0; c < 3; ++c)
      q[c] += std::max(d, 1e-6) * direction[c];
  }
  return true;
}

} // namespace

TEST_CASE("generate_scene: the same options give the same scene, another seed another one",
          "[generate]")
{
  for (Scene_kind kind : scene_kinds()) {
    INFO(to_string(kind));
    const Scene_options options{1000, 0.2, 42};
    const Scene a = generate_scene(kind, options);
    const Scene b = generate_scene(kind, options);
    CHECK(a.points == b.points);
    CHECK(a.normals == b.normals);
    CHECK(a.boundary_labels == b.boundary_labels);
    CHECK(a.spacing == b.spacing);
    REQUIRE(a.holes.size() == b.holes.size());
    for (std::size_t h = 0; h < a.holes.size(); ++h) {
      CHECK(a.holes[h].rim == b.holes[h].rim);
      CHECK(a.holes[h].center == b.holes[h].center);
    }
    const Scene c = generate_scene(kind, {1000, 0.2, 43});
    CHECK(c.points != a.points);
  }
}

TEST_CASE("generate_scene: rims, labels and normals agree with the cloud", "[generate]")
{
  const double noise = 0.1;
  for (Scene_kind kind : scene_kinds()) {
    INFO(to_string(kind));
    const std::size_t n = 1000;
    const Scene scene = generate_scene(kind, {n, noise, 7});
    REQUIRE(scene.points.size() == n);
    REQUIRE(scene.normals.size() == n);
    REQUIRE(scene.boundary_labels.size() == n);
    CHECK(scene.spacing > 0);
    CHECK(scene.spacing_median_nn > 0);
    CHECK(scene.spacing_median_nn < scene.spacing);
    CHECK(scene.noise_sigma == Approx(noise * scene.spacing));

    for (const Vector& normal : scene.normals)
      REQUIRE(std::sqrt(dot(normal, normal)) == Approx(1).margin(1e-12));
    if (scene.view_direction) {
      const double grazing = std::cos(scene.grazing_limit_degrees * 3.14159265358979 / 180);
      for (const Vector& normal : scene.normals)
        REQUIRE(dot(normal, *scene.view_direction) > grazing);
    }

    Hole_counts counts{0, 0, 0};
    std::vector<std::int64_t> expected_labels(n, -1);
    std::vector<int> rims_of(n, 0);
    const double band = scene.rim_band * scene.spacing;
    // Noise moves a point along its normal by far less than 6 sigma.
    const double slack = 6 * scene.noise_sigma;
    for (std::size_t h = 0; h < scene.holes.size(); ++h) {
      const Scene_hole& hole = scene.holes[h];
      INFO("hole " << h << " " << hole.shape);
      CHECK(hole.id == static_cast<std::int64_t>(h));
      (hole.type == Loop_type::surface    ? counts.surface
       : hole.type == Loop_type::physical ? counts.physical
                                          : counts.outer)++;
      REQUIRE(!hole.accept_types.empty());
      CHECK(hole.accept_types.front() == hole.type);
      CHECK(std::sqrt(dot(hole.axis, hole.axis)) == Approx(1).margin(1e-5));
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
        REQUIRE(distance_to_curve(scene.points[id], hole.curve) <= band + slack);
      }
    }
    // Conversely, every point well inside a band is on a rim (its nearest).
    for (const Scene_hole& hole : scene.holes)
      for (std::size_t i = 0; i < n; ++i)
        if (distance_to_curve(scene.points[i], hole.curve) < band - slack)
          REQUIRE(rims_of[i] == 1);
    CHECK(counts.surface == expected_counts(kind).surface);
    CHECK(counts.physical == expected_counts(kind).physical);
    CHECK(counts.outer == expected_counts(kind).outer);
    CHECK(scene.boundary_labels == expected_labels);
    CHECK(*std::max_element(rims_of.begin(), rims_of.end()) <= 1);
  }
}

TEST_CASE("generate_scene: scans keep only what the sensor sees", "[generate]")
{
  const double major = 0.65, minor = 0.25;
  const auto torus = [&](const Vector& q) {
    return std::hypot(std::hypot(q[0], q[1]) - major, q[2]) - minor;
  };
  // The drilled plate: the box minus the bore (the max of the two distances is a lower bound).
  const auto plate = [](const Vector& q) {
    const Vector half{0.8, 0.5, 0.075};
    const Vector centre{0, 0, -0.075};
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
  const std::vector<std::pair<Scene_kind, std::function<double(const Vector&)>>> scans = {
      {Scene_kind::torus_scan, torus}, {Scene_kind::plate_drilled_scan, plate}};
  for (const auto& [kind, sdf] : scans) {
    INFO(to_string(kind));
    const Scene scene = generate_scene(kind, {2000, 0, 3});
    REQUIRE(scene.view_direction.has_value());
    std::size_t off_surface = 0, hidden = 0;
    for (std::size_t i = 0; i < scene.points.size(); ++i) {
      if (std::abs(sdf(scene.points[i])) > 1e-6)
        ++off_surface;
      if (occluded(scene.points[i], scene.normals[i], *scene.view_direction, sdf))
        ++hidden;
    }
    CHECK(off_surface == 0);
    CHECK(hidden == 0);
  }
}

TEST_CASE("generate_scene: a full torus and a watertight plate have no boundary", "[generate]")
{
  for (Scene_kind kind : {Scene_kind::torus_full, Scene_kind::plate_drilled_full}) {
    INFO(to_string(kind));
    const Scene scene = generate_scene(kind, {1000, 0.1, 5});
    CHECK(std::count(scene.boundary_labels.begin(), scene.boundary_labels.end(), -1) == 1000);
    REQUIRE(scene.holes.size() == 1);
    CHECK(scene.holes[0].match_by_winding.has_value());
  }
}

TEST_CASE("generate_scene: bad options are refused", "[generate]")
{
  CHECK_THROWS_AS(generate_scene(Scene_kind::pipe, {minimum_scene_points - 1, 0.1, 1}),
                  std::invalid_argument);
  CHECK_THROWS_AS(generate_scene(Scene_kind::pipe, {maximum_scene_points + 1, 0.1, 1}),
                  std::invalid_argument);
  CHECK_THROWS_AS(generate_scene(Scene_kind::pipe, {0, -0.1, 1}), std::invalid_argument);
  CHECK_THROWS_AS(generate_scene(Scene_kind::pipe, {0, 1.5, 1}), std::invalid_argument);
  CHECK_THROWS_AS(generate_scene(Scene_kind::pipe, {0, std::nan(""), 1}), std::invalid_argument);
}

TEST_CASE("scene_kinds: names are distinct and default sizes are accepted", "[generate]")
{
  std::set<std::string> names;
  for (Scene_kind kind : scene_kinds()) {
    names.insert(to_string(kind));
    CHECK(default_scene_points(kind) >= minimum_scene_points);
    CHECK(default_scene_points(kind) <= maximum_scene_points);
  }
  CHECK(names.size() == 8);
  CHECK(generate_scene(Scene_kind::pipe).points.size() == default_scene_points(Scene_kind::pipe));
}
