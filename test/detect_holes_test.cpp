// The CGAL front end: detect_holes on whole clouds (hole types, ALGORITHMS.md section 7), CGAL
// point ranges and kernels, user or estimated normals, the probability map; named parameters,
// one set of defaults through every route, the callback, results in the user's kernel, two
// threads at once.
#include <holes3d/holes3d.h>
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
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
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

TEST_CASE("detect_holes: named parameters are honoured", "[detect_holes][parameters]")
{
  const Point_set points = point_set(plate(), false);
  SECTION("neighbor_radius and number_of_neighbors set epsilon and k")
  {
    const Detection detection =
        detect_holes(points, holes3d::parameters::neighbor_radius(2.2).number_of_neighbors(12));
    CHECK(detection.options.neighborhood.epsilon == 2.2);
    CHECK(detection.diagnostics.scale.epsilon == 2.2);
    CHECK(detection.options.neighborhood.k == 12);
    CHECK(detection.diagnostics.scale.k == 12);
  }
  SECTION("boundary_threshold sets tau")
  {
    const Detection detection = detect_holes(points, holes3d::parameters::boundary_threshold(0.4));
    CHECK(detection.options.threshold == 0.4);
    CHECK(detection.per_point.candidates.ids ==
          select_boundary_candidates(detection.per_point.criteria, 0.4).ids);
    CHECK(detection.per_point.candidates.ids !=
          select_boundary_candidates(detection.per_point.criteria, 0.3).ids);
  }
  SECTION("detection_method and detection_options; a parameter overrides the options")
  {
    const Detection feature =
        detect_holes(points, holes3d::parameters::detection_method(Detection_method::feature));
    CHECK(feature.options.method == Detection_method::feature);
    CHECK_FALSE(feature.diagnostics.betti_1);
    Detection_options options;
    options.boundary = Boundary_kind::search;
    options.threshold = 0.25;
    const Detection given = detect_holes(
        points, holes3d::parameters::detection_options(options).boundary_threshold(0.35));
    CHECK(given.options.threshold == 0.35);
    REQUIRE_FALSE(given.loops.empty());
    for (const Detected_loop& loop : given.loops)
      CHECK(loop.chosen == Boundary_kind::search);
    // The positional options and the named ones agree.
    CHECK(boundaries(detect_holes(points, options)) ==
          boundaries(detect_holes(points, holes3d::parameters::detection_options(options))));
  }
  SECTION("bad values are refused")
  {
    CHECK_THROWS_AS(detect_holes(points, holes3d::parameters::number_of_neighbors(0)),
                    std::invalid_argument);
    CHECK_THROWS_AS(detect_holes(points, holes3d::parameters::boundary_threshold(1.5)),
                    std::invalid_argument);
    CHECK_THROWS_AS(detect_holes(points, holes3d::parameters::neighbor_radius(-1.0)),
                    std::invalid_argument);
  }
}

TEST_CASE("detect_holes: every route gives the same probabilities, Betti numbers and loops",
          "[detect_holes][defaults]")
{
  const Point_set points = point_set(plate(), false);
  const Detection one_call = detect_holes(points);
  const Detection coordinates = detect_holes_in_coordinates(plate().points);
  CHECK(boundaries(one_call) == boundaries(coordinates));
  CHECK(one_call.per_point.boundary_points == coordinates.per_point.boundary_points);

  // Stage by stage with each stage's defaults, on the points in the order detect_holes runs
  // them (the average spacing is a sum over the points, and the sum's last bit follows their
  // order).
  const Spatial_order order(plate().points);
  const Point_set arranged =
      point_set({order.arrange(plate().points), order.arrange(plate().normals)}, false);
  const Neighborhood neighborhood = build_neighborhood(arranged);
  CHECK(neighborhood.scale.epsilon == one_call.diagnostics.scale.epsilon);
  CHECK(neighborhood.scale.k == one_call.diagnostics.scale.k);
  const std::vector<Boundary_criteria> criteria =
      estimate_boundary_probabilities(arranged, neighborhood.graph);
  REQUIRE(criteria.size() == one_call.per_point.criteria.size());
  std::size_t different = 0;
  for (Point_id p = 0; p < criteria.size(); ++p)
    different +=
        criteria[p].probability != one_call.per_point.criteria[order.original(p)].probability;
  CHECK(different == 0);
  const Topology topology = compute_topology(arranged);
  CHECK(topology.persistence.betti_0 == *one_call.diagnostics.betti_0);
  CHECK(topology.persistence.betti_1 == *one_call.diagnostics.betti_1);
  CHECK(compute_topology(points).persistence.betti_1 == *one_call.diagnostics.betti_1);
  const Rips_complex_2 complex =
      build_rips_complex_2(arranged, neighborhood.graph, neighborhood.scale.epsilon);
  const Persistence persistence = compute_persistence(complex);
  CHECK(persistence.essential_edges == topology.persistence.essential_edges);
  CHECK(extract_topological_boundaries(arranged, complex, persistence).size() ==
        topology.boundaries.size());
}

TEST_CASE("detect_holes: the callback gets the fraction done and can cancel",
          "[detect_holes][callback]")
{
  Point_set points = point_set(plate(), false);
  std::vector<double> fractions;
  const std::function<bool(double)> record = [&fractions](double fraction) {
    fractions.push_back(fraction);
    return true;
  };
  const Detection complete = detect_holes(points, holes3d::parameters::callback(record));
  CHECK_FALSE(complete.interrupted);
  REQUIRE(fractions.size() >= 5);
  CHECK(fractions.front() == 0);
  CHECK(std::is_sorted(fractions.begin(), fractions.end()));
  CHECK(fractions.back() < 1);
  CHECK(boundaries(complete) == boundaries(detect_holes(points)));

  auto probability = points.add_property_map<double>("probability", -1.0).first;
  std::size_t calls = 0;
  const std::function<bool(double)> cancel_third = [&calls](double) { return ++calls < 3; };
  const Detection cancelled = detect_holes(
      points, holes3d::parameters::callback(cancel_third).boundary_probability_map(probability));
  CHECK(cancelled.interrupted);
  CHECK(calls == 3);
  CHECK(cancelled.loops.empty());
  CHECK(cancelled.per_point.criteria.empty());
  CHECK(cancelled.diagnostics.seconds.size() == 2);
  for (Point_set::Index item : points)
    CHECK(probability[item] == -1.0); // nothing written
}

TEST_CASE("detect_holes: loops in the user's kernel", "[detect_holes][kernel]")
{
  const Detection detection = detect_holes(point_set(plate(), false));
  std::size_t found = 0;
  for (const Detected_loop& loop : detection.loops) {
    if (!around(loop.boundary().vertices, bore))
      continue;
    ++found;
    const Epick::Point_3 centre = loop_centre<Epick>(loop);
    CHECK(std::hypot(centre.x() - bore.x, centre.y() - bore.y) < spacing);
    const Epick::Vector_3 normal = loop_normal<Epick>(loop);
    CHECK(std::abs(normal.z()) > 0.99);
    const Epick::Plane_3 plane = loop_plane<Epick>(loop);
    // Through the centre, to rounding (the axis is an eigenvector, not an exact axis).
    CHECK(CGAL::squared_distance(plane, centre) < 1e-20 * spacing * spacing);
    const Cartesian::Point_3 same = loop_centre<Cartesian>(loop);
    CHECK(same.x() == centre.x());
  }
  CHECK(found == 1);
}

TEST_CASE("detect_holes: two threads at once get what they get one after the other",
          "[detect_holes][reentrant]")
{
  const Point_set plate_points = point_set(plate(), false);
  const Point_set other_points =
      point_set(test::drilled_plate_scan(24, spacing, {12, 12, 4}, 4, {}, 7), false);
  const Detection plate_alone = detect_holes<CGAL::Parallel_if_available_tag>(plate_points);
  const Detection other_alone = detect_holes<CGAL::Parallel_if_available_tag>(other_points);
  for (int round = 0; round < 2; ++round) {
    Detection plate_concurrent, other_concurrent;
    std::thread first(
        [&] { plate_concurrent = detect_holes<CGAL::Parallel_if_available_tag>(plate_points); });
    std::thread second(
        [&] { other_concurrent = detect_holes<CGAL::Sequential_tag>(other_points); });
    first.join();
    second.join();
    CHECK(boundaries(plate_concurrent) == boundaries(plate_alone));
    CHECK(boundaries(other_concurrent) == boundaries(other_alone));
    CHECK(plate_concurrent.per_point.boundary_points == plate_alone.per_point.boundary_points);
    CHECK(other_concurrent.per_point.boundary_points == other_alone.per_point.boundary_points);
    CHECK(plate_concurrent.diagnostics.warnings == plate_alone.diagnostics.warnings);
  }
}
