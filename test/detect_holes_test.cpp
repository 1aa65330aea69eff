// The one-call front end (detect_holes): hole types on whole clouds (ALGORITHMS.md section 7),
// CGAL point ranges and kernels, user or estimated normals, the probability map, the report.
#include <holes3d/detect_holes.h>
#include <holes3d/tools/synthetic_scenes.h>

#include "support/clouds.h"
#include "support/loop_geometry.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace holes3d;
using namespace holes3d::tools;

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_set = CGAL::Point_set_3<Epick::Point_3, Epick::Vector_3>;
using Cartesian = CGAL::Simple_cartesian<double>;
using Oriented_point = std::pair<Cartesian::Point_3, Cartesian::Vector_3>;

constexpr double side = 36, spacing = 1;
const test::Disc bore = {22, 20, 5};
const test::Disc dropout = {9, 9, 3.5};

const test::Oriented_cloud& plate()
{
  static const test::Oriented_cloud cloud =
      test::drilled_plate_scan(side, spacing, bore, 6, {dropout});
  return cloud;
}

Point_set point_set(const test::Oriented_cloud& cloud, bool with_normals)
{
  Point_set points(with_normals);
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const auto& p = cloud.points[i];
    const auto& n = cloud.normals[i];
    if (with_normals)
      points.insert(Epick::Point_3(p[0], p[1], p[2]), Epick::Vector_3(n[0], n[1], n[2]));
    else
      points.insert(Epick::Point_3(p[0], p[1], p[2]));
  }
  return points;
}

std::vector<Oriented_point> oriented_points(const test::Oriented_cloud& cloud)
{
  std::vector<Oriented_point> points;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const auto& p = cloud.points[i];
    const auto& n = cloud.normals[i];
    points.emplace_back(Cartesian::Point_3(p[0], p[1], p[2]),
                        Cartesian::Vector_3(n[0], n[1], n[2]));
  }
  return points;
}

/// Winds once around the disc's centre, every vertex within 2 spacings of its rim (in xy).
bool around(const std::vector<Point_id>& loop, const test::Disc& disc)
{
  const Point_coordinates& points = plate().points;
  return std::abs(test::winding_number(points, loop, disc.x, disc.y)) == 1 &&
         std::all_of(loop.begin(), loop.end(), [&](Point_id p) {
           return std::abs(std::hypot(points[p][0] - disc.x, points[p][1] - disc.y) -
                           disc.radius) <= 2 * spacing;
         });
}

/// The drilled plate's three loops and their types: bore physical, dropout surface, border
/// outer, nothing else.
void check_plate_types(const Detection& detection)
{
  for (const Detected_loop& hole : detection.loops) {
    double x = 0, y = 0, z = 0;
    for (Point_id p : hole.boundary().vertices) {
      x += plate().points[p][0];
      y += plate().points[p][1];
      z += plate().points[p][2];
    }
    const double m = double(hole.boundary().vertices.size());
    UNSCOPED_INFO(to_string(hole.type)
                  << " " << m << " at " << x / m << " " << y / m << " " << z / m << " rimless "
                  << hole.rimless << " empty " << hole.boundary().metrics.empty_radius);
  }
  REQUIRE(detection.loops.size() == 3);
  std::size_t physical = 0, surface = 0, outer = 0;
  for (const Detected_loop& hole : detection.loops) {
    const std::vector<Point_id>& loop = hole.boundary().vertices;
    CHECK(hole.boundary().metrics.closed);
    if (around(loop, bore)) {
      CHECK(hole.type == Loop_type::physical);
      CHECK(hole.classification.orthogonal_fraction >= 0.25);
      physical += hole.type == Loop_type::physical;
    } else if (around(loop, dropout)) {
      CHECK(hole.type == Loop_type::surface);
      CHECK(hole.classification.orthogonal_fraction < 0.25);
      surface += hole.type == Loop_type::surface;
    } else {
      CHECK(hole.type == Loop_type::outer);
      outer += hole.type == Loop_type::outer;
    }
  }
  CHECK(physical == 1);
  CHECK(surface == 1);
  CHECK(outer == 1);
}

std::vector<std::vector<Point_id>> boundaries(const Detection& detection)
{
  std::vector<std::vector<Point_id>> loops;
  for (const Detected_loop& hole : detection.loops)
    loops.push_back(hole.boundary().vertices);
  return loops;
}

} // namespace

TEST_CASE("detect_holes: a drilled plate's bore is physical, a dropout surface, the border outer",
          "[detect_holes][classification]")
{
  SECTION("Point_set_3 (Epick), estimated normals")
  {
    const Detection report = detect_holes(point_set(plate(), false));
    CHECK_FALSE(report.user_normals);
    check_plate_types(report);
  }
  SECTION("vector of pairs (Simple_cartesian), the user's normals")
  {
    const std::vector<Oriented_point> points = oriented_points(plate());
    const Detection report = detect_holes(
        points, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Oriented_point>())
                    .normal_map(CGAL::Second_of_pair_property_map<Oriented_point>()));
    CHECK(report.user_normals);
    // The user's normals are the ones used: exact, so the wall's dots are 0 to rounding.
    CHECK(report.per_point.normals == plate().normals);
    check_plate_types(report);
  }
}

TEST_CASE("detect_holes: a bore seen at an angle is physical against its opening's plane",
          "[detect_holes][classification]")
{
  // Only the far half of the wall is seen: the boundary runs round the top of the near half and
  // the bottom of the far half, and its own least-squares plane tilts towards the wall.
  const test::Oriented_cloud cloud =
      test::drilled_plate_scan(side, spacing, bore, 6, {}, 1, /*far_wall_only=*/true);
  const auto bore_hole = [&](const Detection& detection) -> const Detected_loop& {
    const auto found =
        std::find_if(detection.loops.begin(), detection.loops.end(),
                     [](const Detected_loop& h) { return h.type != Loop_type::outer; });
    REQUIRE(found != detection.loops.end());
    return *found;
  };
  Detection_options options;
  const Detection opening = detect_holes_in_coordinates(cloud.points, options, &cloud.normals);
  REQUIRE(opening.loops.size() == 2);
  const Detected_loop& hole = bore_hole(opening);
  CHECK(hole.type == Loop_type::physical);
  CHECK(std::abs(hole.classification.hole_normal[2]) > 0.99);

  options.hole_plane = Hole_plane::boundary;
  const Detection own_plane = detect_holes_in_coordinates(cloud.points, options, &cloud.normals);
  REQUIRE(own_plane.loops.size() == 2);
  CHECK(std::abs(bore_hole(own_plane).classification.hole_normal[2]) < 0.95);
}

TEST_CASE("detect_holes: the bore of a watertight plate is a physical hole without a rim",
          "[detect_holes][classification]")
{
  // Every face sampled: no boundary, the bore is an H1 class whose tight loop may run along the
  // crease at its mouth, where the normals are neither the face's nor the wall's. Uniform random
  // sampling leaves sliver cycles of boundary points too: none may pass for an outer border.
  const Scene scene = generate_scene(Scene_kind::plate_drilled_full);
  REQUIRE(scene.holes.size() == 1);
  const Scene_hole& bore_truth = scene.holes[0];
  REQUIRE(std::abs(bore_truth.axis[2]) > 0.999);
  const Detection detection = detect_holes_in_coordinates(scene.points);
  std::size_t around_bore = 0;
  for (const Detected_loop& hole : detection.loops)
    if (std::abs(test::winding_number(scene.points, hole.boundary().vertices, bore_truth.center[0],
                                      bore_truth.center[1])) == 1) {
      ++around_bore;
      CHECK(hole.rimless);
      CHECK(hole.type == Loop_type::physical);
    }
  CHECK(around_bore == 1);
  CHECK(std::none_of(detection.loops.begin(), detection.loops.end(),
                     [](const Detected_loop& hole) { return hole.type == Loop_type::outer; }));
}

TEST_CASE("detect_holes: every range and kernel gives what the coordinates give", "[detect_holes]")
{
  const Detection expected = detect_holes_in_coordinates(plate().points);

  const Detection from_point_set = detect_holes(point_set(plate(), false));
  CHECK(boundaries(from_point_set) == boundaries(expected));
  CHECK(from_point_set.per_point.boundary_points == expected.per_point.boundary_points);

  // A Point_set_3 with a normal map uses it.
  const Detection with_normals = detect_holes(point_set(plate(), true));
  CHECK(with_normals.user_normals);
  CHECK(with_normals.per_point.normals == plate().normals);
  CHECK(boundaries(with_normals) ==
        boundaries(detect_holes_in_coordinates(plate().points, {}, &plate().normals)));

  // Every parameter used, with the scale the data gave.
  const Detection& report = from_point_set;
  CHECK(report.options.neighborhood.epsilon == report.diagnostics.scale.epsilon);
  CHECK(report.options.neighborhood.epsilon > 0);
  CHECK(report.options.neighborhood.k == 24);
  CHECK(report.options.threshold == Detection_options().threshold);
  REQUIRE(report.diagnostics.betti_1);
  CHECK(*report.diagnostics.betti_1 == 2);
}

TEST_CASE("detect_holes: the sequential and parallel tags give the same report", "[detect_holes]")
{
  const Point_set points = point_set(plate(), false);
  const Detection sequential = detect_holes<CGAL::Sequential_tag>(points);
  const Detection parallel = detect_holes<CGAL::Parallel_if_available_tag>(points);
  CHECK(boundaries(sequential) == boundaries(parallel));
  CHECK(sequential.per_point.boundary_points == parallel.per_point.boundary_points);
  CHECK(sequential.per_point.normals == parallel.per_point.normals);
  CHECK(sequential.diagnostics.warnings == parallel.diagnostics.warnings);
  for (std::size_t h = 0; h < sequential.loops.size(); ++h)
    CHECK(sequential.loops[h].classification.dots == parallel.loops[h].classification.dots);
}

TEST_CASE("detect_holes: boundary_probability_map receives every point's probability",
          "[detect_holes]")
{
  Point_set points = point_set(plate(), false);
  auto probability = points.add_property_map<double>("boundary_probability", -1.0).first;
  const Detection report =
      detect_holes(points, holes3d::parameters::boundary_probability_map(probability));
  REQUIRE(report.per_point.criteria.size() == points.size());
  std::size_t id = 0;
  for (Point_set::Index item : points)
    CHECK(probability[item] == report.per_point.criteria[id++].probability);

  // Chained with another parameter: the normals are the user's and Pi is still written.
  Point_set oriented = point_set(plate(), true);
  auto appended_probability = oriented.add_property_map<float>("boundary_probability", -1.0f).first;
  const Detection appended =
      detect_holes(oriented, holes3d::parameters::normal_map(oriented.normal_map())
                                 .boundary_probability_map(appended_probability));
  CHECK(appended.user_normals);
  id = 0;
  for (Point_set::Index item : oriented)
    CHECK(appended_probability[item] ==
          static_cast<float>(appended.per_point.criteria[id++].probability));
}

TEST_CASE("detect_holes: warnings and bad input", "[detect_holes]")
{
  SECTION("clean cloud: no warnings")
  {
    CHECK(detect_holes(point_set(plate(), false)).diagnostics.warnings.empty());
  }
  SECTION("an isolated point is named")
  {
    test::Oriented_cloud cloud = plate();
    cloud.points.push_back({18, 18, 15});
    cloud.normals.push_back({0, 0, 1});
    const std::vector<std::string> warnings =
        detect_holes(point_set(cloud, false)).diagnostics.warnings;
    CHECK(std::count_if(warnings.begin(), warnings.end(), [](const std::string& w) {
            return w.find("1 point has no neighbour within the radius") != std::string::npos;
          }) == 1);
    CHECK(std::count_if(warnings.begin(), warnings.end(), [](const std::string& w) {
            return w.find("the cloud falls into 2 pieces") != std::string::npos;
          }) == 1);
  }
  SECTION("a zero user normal")
  {
    test::Oriented_cloud cloud = plate();
    cloud.normals[7] = {0, 0, 0};
    CHECK_THROWS_AS(detect_holes(point_set(cloud, true)), std::invalid_argument);
  }
}
