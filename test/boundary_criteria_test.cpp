// Normals (ALGORITHMS.md section 2), the boundary criteria and the point classification
// (section 4) on constructed neighbourhoods, analytic clouds, and through the CGAL front end.
#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/estimate_boundary_probabilities.h>

#include "support/clouds.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace holes3d;

namespace {

using Vector_3 = std::array<double, 3>;

constexpr Vector_3 up = {0, 0, 1};

double dot(const Vector_3& a, const Vector_3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double distance_2d(const Vector_3& p, double x, double y)
{
  return std::hypot(p[0] - x, p[1] - y);
}

// Point 0 is the centre, joined to every other point (a star: the others have one neighbour).
Neighborhood_graph star_graph(std::size_t n)
{
  std::vector<std::size_t> offsets = {0, n - 1};
  std::vector<Point_id> neighbors;
  for (Point_id q = 1; q < n; ++q)
    neighbors.push_back(q);
  for (Point_id q = 1; q < n; ++q) {
    neighbors.push_back(0);
    offsets.push_back(neighbors.size());
  }
  return Neighborhood_graph(std::move(offsets), std::move(neighbors));
}

// The centre (0, 0, 0) first, then the grid points of spacing h within `radius` accepted by
// `keep`, optionally jittered.
template <class Keep>
Point_coordinates neighbourhood_grid(double h, double radius, Keep keep, double jitter = 0,
                                     std::uint64_t seed = 1)
{
  test::Random random(seed);
  Point_coordinates points = {{0, 0, 0}};
  const int steps = static_cast<int>(radius / h) + 1;
  for (int i = -steps; i <= steps; ++i)
    for (int j = -steps; j <= steps; ++j) {
      const double x = i * h + jitter * h * random.uniform(-1, 1);
      const double y = j * h + jitter * h * random.uniform(-1, 1);
      if ((i != 0 || j != 0) && std::hypot(i * h, j * h) <= radius && keep(i * h, j * h))
        points.push_back({x, y, 0});
    }
  return points;
}

/// ALGORITHMS.md section 4's Gaussian width, r_p / 3 (the library's default is r_p): the
/// analytic cases below are the contract's.
Boundary_criteria_options contract_width()
{
  Boundary_criteria_options options;
  options.gaussian_width_factor = 1.0 / 3;
  return options;
}

Boundary_criteria centre_criteria(const Point_coordinates& points,
                                  const Boundary_criteria_options& options = contract_width(),
                                  const Vector_3& normal = up)
{
  const Normal_vectors normals(points.size(), normal);
  return compute_boundary_criteria(points, star_graph(points.size()), normals, options)[0];
}

std::size_t best_situation(const Boundary_criteria& criteria, Shape_kernel_width width)
{
  const auto shares = shape_situation_shares(criteria.shape_decision_vector, width);
  return static_cast<std::size_t>(std::max_element(shares.begin(), shares.end()) - shares.begin());
}

constexpr auto situation = [](Shape_situation s) { return static_cast<std::size_t>(s); };

bool same_bytes(const std::vector<Boundary_criteria>& a, const std::vector<Boundary_criteria>& b)
{
  if (a.size() != b.size())
    return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double x[] = {a[i].probability, a[i].angle, a[i].half_disc, a[i].shape,
                        a[i].mean_distance};
    const double y[] = {b[i].probability, b[i].angle, b[i].half_disc, b[i].shape,
                        b[i].mean_distance};
    if (std::memcmp(x, y, sizeof x) != 0 ||
        std::memcmp(a[i].shape_decision_vector.data(), b[i].shape_decision_vector.data(),
                    sizeof(double) * 3) != 0 ||
        a[i].max_angle_vertices != b[i].max_angle_vertices || a[i].status != b[i].status)
      return false;
  }
  return true;
}

// A 40 x 40 jittered plane with one hole of radius 6 at (20, 20).
Point_coordinates plane_with_hole(double jitter = 0.2)
{
  return test::plane_with_holes(40, 1.0, {{20, 20, 6}}, 5, jitter);
}

} // namespace

TEST_CASE("make_tangent_frame: right-handed orthonormal frame of any normal", "[criteria]")
{
  for (const Vector_3& n : {Vector_3{0, 0, 2}, Vector_3{1, -2, 0.5}, Vector_3{-3, 0, 0}}) {
    const Tangent_frame frame = make_tangent_frame(n);
    CHECK(dot(frame.normal, frame.normal) == Approx(1));
    CHECK(dot(frame.u, frame.u) == Approx(1));
    CHECK(dot(frame.v, frame.v) == Approx(1));
    CHECK(dot(frame.u, frame.normal) == Approx(0).margin(1e-15));
    CHECK(dot(frame.v, frame.normal) == Approx(0).margin(1e-15));
    CHECK(dot(frame.u, frame.v) == Approx(0).margin(1e-15));
    const Vector_3 u_cross_v = {frame.u[1] * frame.v[2] - frame.u[2] * frame.v[1],
                                frame.u[2] * frame.v[0] - frame.u[0] * frame.v[2],
                                frame.u[0] * frame.v[1] - frame.u[1] * frame.v[0]};
    CHECK(dot(u_cross_v, frame.normal) == Approx(1));
    CHECK(dot(frame.normal, n) > 0);
  }
  CHECK_THROWS_AS(make_tangent_frame({0, 0, 0}), std::invalid_argument);
  CHECK_THROWS_AS(make_tangent_frame({std::nan(""), 0, 1}), std::invalid_argument);
}

TEST_CASE("estimate_normals: planes and spheres, sign fixed, parallel identical", "[criteria]")
{
  const Point_coordinates plane = plane_with_hole();
  const Neighborhood plane_neighborhood = build_neighborhood(plane, {});
  const Normal_vectors plane_normals = estimate_normals(plane, plane_neighborhood.graph);
  REQUIRE(plane_normals.size() == plane.size());
  for (const Vector_3& n : plane_normals) {
    CHECK(n[2] == Approx(1)); // the largest coordinate is made positive
    CHECK(std::abs(n[0]) < 1e-9);
  }

  const Point_coordinates sphere = test::sphere(2000, 3.0);
  const Neighborhood sphere_neighborhood = build_neighborhood(sphere, {});
  const Normal_vectors sequential = estimate_normals(sphere, sphere_neighborhood.graph);
  for (std::size_t p = 0; p < sphere.size(); ++p) {
    CHECK(dot(sequential[p], sequential[p]) == Approx(1));
    CHECK(std::abs(dot(sequential[p], sphere[p])) / 3.0 > 0.995);
  }
  const Normal_vectors parallel =
      estimate_normals(sphere, sphere_neighborhood.graph, Execution::parallel);
  CHECK(parallel == sequential);

  // Fewer than 2 neighbours: still a unit vector.
  const Normal_vectors lone = estimate_normals({{0, 0, 0}, {1, 0, 0}}, star_graph(2));
  CHECK(dot(lone[0], lone[0]) == Approx(1));
  CHECK(lone[0][0] == Approx(0).margin(1e-12)); // orthogonal to the line through both points
  CHECK_THROWS_AS(estimate_normals(plane, sphere_neighborhood.graph), std::invalid_argument);
}

TEST_CASE("refine_normals_by_quadric: the normal at a border on a curved silhouette", "[criteria]")
{
  // A quarter of a unit cylinder, theta in [0, pi/2], its border on the silhouette theta = pi/2
  // (seen along x) whose true normal is (0, 1, 0): the plane of the one-sided neighbourhood
  // tilts towards the inside, the quadric's normal is the surface's at the point.
  const double step = 0.04;
  Point_coordinates points;
  std::vector<Point_id> border;
  for (int i = 0; i <= 39; ++i)
    for (int j = -15; j <= 15; ++j) {
      const double theta = test::pi / 2 - i * step;
      if (i == 0 && std::abs(j) <= 5)
        border.push_back(static_cast<Point_id>(points.size()));
      points.push_back({std::cos(theta), std::sin(theta), j * step});
    }
  const Neighborhood neighborhood = build_neighborhood(points, {});
  const Normal_vectors estimated = estimate_normals(points, neighborhood.graph);
  Normal_vectors refined = estimated;
  refine_normals_by_quadric(points, neighborhood.graph, border, refined);
  const Vector_3 truth = {0, 1, 0};
  for (Point_id p : border) {
    CAPTURE(p);
    CHECK(std::abs(dot(estimated[p], truth)) < std::cos(3 * test::pi / 180));
    CHECK(std::abs(dot(refined[p], truth)) > std::cos(0.3 * test::pi / 180));
    CHECK(dot(refined[p], estimated[p]) > 0); // the sign kept
    CHECK(dot(refined[p], refined[p]) == Approx(1));
  }
  for (std::size_t p = 0; p < points.size(); ++p)
    if (std::find(border.begin(), border.end(), p) == border.end())
      CHECK(refined[p] == estimated[p]); // only the ids given

  // A noisy plane: the quadric explains no more than noise would, the plane's normals stay.
  Point_coordinates noisy = plane_with_hole();
  for (std::size_t p = 0; p < noisy.size(); ++p)
    noisy[p][2] = 0.05 * std::sin(12.9898 * static_cast<double>(p) * 78.233);
  const Neighborhood noisy_neighborhood = build_neighborhood(noisy, {});
  const Normal_vectors noisy_normals = estimate_normals(noisy, noisy_neighborhood.graph);
  Normal_vectors noisy_refined = noisy_normals;
  std::vector<Point_id> all(noisy.size());
  for (std::size_t p = 0; p < all.size(); ++p)
    all[p] = static_cast<Point_id>(p);
  refine_normals_by_quadric(noisy, noisy_neighborhood.graph, all, noisy_refined);
  std::size_t changed = 0;
  for (std::size_t p = 0; p < noisy.size(); ++p)
    changed += noisy_refined[p] != noisy_normals[p];
  CHECK(changed * 50 < noisy.size());

  // Fewer than 7 neighbours: kept; bad input refused.
  Normal_vectors lone = {{0, 0, 1}, {0, 0, 1}};
  refine_normals_by_quadric({{0, 0, 0}, {1, 0, 0}}, star_graph(2), {0, 1}, lone);
  CHECK(lone == Normal_vectors{{0, 0, 1}, {0, 0, 1}});
  CHECK_THROWS_AS(refine_normals_by_quadric(points, neighborhood.graph,
                                            {static_cast<Point_id>(points.size())}, refined),
                  std::invalid_argument);
  CHECK_THROWS_AS(refine_normals_by_quadric(points, noisy_neighborhood.graph, border, refined),
                  std::invalid_argument);
}

TEST_CASE("compute_boundary_criteria: centre of a full disc has no gap and no offset", "[criteria]")
{
  // A regular ring: every gap is the uniform gap.
  Point_coordinates ring = {{0, 0, 0}};
  for (std::size_t i = 0; i < 12; ++i) {
    const double t = 2 * test::pi * static_cast<double>(i) / 12;
    ring.push_back({2 * std::cos(t), 2 * std::sin(t), 0});
  }
  const Boundary_criteria regular = centre_criteria(ring);
  CHECK(regular.status == Criteria_status::regular);
  CHECK(regular.angle == Approx(0).margin(1e-12));
  CHECK(regular.half_disc == Approx(0).margin(1e-12));
  CHECK(regular.mean_distance == Approx(2));

  const auto all = [](double, double) { return true; };
  Boundary_criteria_options wide;
  wide.gaussian_width_factor = 1;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Boundary_criteria jittered =
        centre_criteria(neighbourhood_grid(1.0, 2.5, all, 0.05, seed));
    CHECK(jittered.angle < 0.1);
    CHECK(jittered.half_disc < 0.15);
    CHECK(jittered.probability < 0.1);
    // sigma = r_p / 3 weighs mostly the nearest neighbour, so stronger jitter moves mu_p; a
    // wider kernel averages it out.
    const Point_coordinates strong = neighbourhood_grid(1.0, 2.5, all, 0.2, seed);
    CHECK(centre_criteria(strong, wide).half_disc < 0.1);
    CHECK(centre_criteria(strong, wide).half_disc < centre_criteria(strong).half_disc);
  }
}

TEST_CASE("compute_boundary_criteria: a point on the straight border of a half disc", "[criteria]")
{
  // The neighbours of a grid point on a straight border: the gap is exactly pi.
  const Point_coordinates half =
      neighbourhood_grid(1.0, 2.5, [](double, double y) { return y >= 0; });
  const Boundary_criteria border = centre_criteria(half);
  CHECK(border.angle == Approx(1));
  // The Gaussian (sigma = r_p / 3) weights only the nearest neighbours: mu_p sits about
  // r_p / 5 inside, about half the half-disc normaliser 4 r_p / (3 pi).
  CHECK(border.half_disc > 0.35);
  CHECK(border.probability > 0.5);
  for (Point_id vertex : border.max_angle_vertices)
    CHECK(half[vertex][1] == 0.0);
  CHECK(half[border.max_angle_vertices[0]][0] * half[border.max_angle_vertices[1]][0] < 0);

  // Neighbours on a half ring weigh the same: mu_p is the arc's centroid, 2 r / pi away.
  Point_coordinates half_ring = {{0, 0, 0}};
  for (std::size_t i = 0; i <= 8; ++i) {
    const double t = test::pi * static_cast<double>(i) / 8;
    half_ring.push_back({std::cos(t), std::sin(t), 0});
  }
  const Boundary_criteria ring_border = centre_criteria(half_ring);
  CHECK(ring_border.angle == Approx(1));
  CHECK(ring_border.half_disc == 1.0);

  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Boundary_criteria jittered = centre_criteria(neighbourhood_grid(
        1.0, 2.5, [](double, double y) { return y >= 0; }, 0.15, seed));
    CHECK(jittered.angle > 0.8);
    CHECK(jittered.half_disc > 0.3);
    CHECK(jittered.probability > 0.4);
  }
}

TEST_CASE("compute_boundary_criteria: the four shape situations", "[criteria]")
{
  // Dense constructed neighbourhoods (the criterion's analytic setting).
  const auto all = [](double, double) { return true; };
  const Boundary_criteria interior = centre_criteria(neighbourhood_grid(0.2, 2.5, all));
  CHECK(best_situation(interior, Shape_kernel_width::plain_norm) ==
        situation(Shape_situation::interior));
  CHECK(interior.shape_decision_vector[0] == Approx(0.5));
  CHECK(interior.shape < 1e-6);

  const Boundary_criteria boundary =
      centre_criteria(neighbourhood_grid(0.2, 2.5, [](double, double y) { return y >= 0; }));
  CHECK(best_situation(boundary, Shape_kernel_width::plain_norm) ==
        situation(Shape_situation::boundary));
  CHECK(boundary.shape > 0.5);
  // The thesis' squared width makes the boundary kernel so narrow that the line kernel wins.
  CHECK(best_situation(boundary, Shape_kernel_width::squared_norm) ==
        situation(Shape_situation::line));
  Boundary_criteria_options squared;
  squared.shape_kernel_width = Shape_kernel_width::squared_norm;
  CHECK(centre_criteria(neighbourhood_grid(0.2, 2.5, [](double, double y) { return y >= 0; }),
                        squared)
            .shape < 1e-6);

  // The corner of three orthogonal quarter planes (points on two planes kept once).
  Point_coordinates corner;
  for (int i = 0; i <= 25; ++i)
    for (int j = 0; j <= 25; ++j) {
      const double a = 0.1 * i, b = 0.1 * j;
      if ((i != 0 || j != 0) && std::hypot(a, b) <= 2.5) {
        corner.push_back({a, b, 0});
        corner.push_back({0, a, b});
        corner.push_back({b, 0, a});
      }
    }
  std::sort(corner.begin(), corner.end());
  corner.erase(std::unique(corner.begin(), corner.end()), corner.end());
  corner.insert(corner.begin(), {0, 0, 0});
  const Boundary_criteria corner_criteria = centre_criteria(corner, {}, {1, 1, 1});
  CHECK(best_situation(corner_criteria, Shape_kernel_width::plain_norm) ==
        situation(Shape_situation::corner));

  Point_coordinates line = {{0, 0, 0}};
  for (int i = 1; i <= 10; ++i) {
    line.push_back({0.25 * i, 0.01 * (i % 2), 0});
    line.push_back({-0.25 * i, -0.01 * (i % 2), 0});
  }
  const Boundary_criteria line_criteria = centre_criteria(line);
  CHECK(best_situation(line_criteria, Shape_kernel_width::plain_norm) ==
        situation(Shape_situation::line));
  CHECK(line_criteria.shape_decision_vector[0] > 0.99);
}

TEST_CASE("shape_situation_shares: normalised, ideal vectors win, no 0/0", "[criteria]")
{
  const Vector_3 ideal[] = {
      {2.0 / 3, 1.0 / 3, 0}, {0.5, 0.5, 0}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, {1, 0, 0}};
  for (Shape_kernel_width width :
       {Shape_kernel_width::plain_norm, Shape_kernel_width::squared_norm})
    for (std::size_t s = 0; s < 4; ++s) {
      const auto shares = shape_situation_shares(ideal[s], width);
      CHECK(shares[0] + shares[1] + shares[2] + shares[3] == Approx(1));
      CHECK(std::max_element(shares.begin(), shares.end()) - shares.begin() ==
            static_cast<std::ptrdiff_t>(s));
    }
  // Far from every ideal vector every kernel underflows; the shares stay finite and go to the
  // situation nearest in units of its width.
  const auto far = shape_situation_shares({0, 0, 40}, Shape_kernel_width::squared_norm);
  for (double share : far)
    CHECK(std::isfinite(share));
  CHECK(far[situation(Shape_situation::line)] == Approx(1));
}

TEST_CASE("compute_boundary_criteria: weights are validated and applied", "[criteria]")
{
  const Point_coordinates half = neighbourhood_grid(
      1.0, 2.5, [](double, double y) { return y >= 0; }, 0.15, 3);
  const Boundary_criteria equal = centre_criteria(half);
  CHECK(equal.probability == Approx((equal.angle + equal.half_disc + equal.shape) / 3));

  Boundary_criteria_options angle_only = contract_width();
  angle_only.weights = {1, 0, 0};
  CHECK(centre_criteria(half, angle_only).probability == Approx(equal.angle));
  Boundary_criteria_options uneven = contract_width();
  uneven.weights = {0.5, 0.25, 0.25 + 1e-10};
  CHECK(centre_criteria(half, uneven).probability ==
        Approx(0.5 * equal.angle + 0.25 * equal.half_disc + 0.25 * equal.shape));

  for (const Criterion_weights& bad :
       {Criterion_weights{0.5, 0.5, 0.5}, Criterion_weights{1.2, -0.2, 0},
        Criterion_weights{std::nan(""), 0.5, 0.5}, Criterion_weights{0.5, 0.25, 0.25 + 1e-8}}) {
    Boundary_criteria_options options;
    options.weights = bad;
    CHECK_THROWS_AS(centre_criteria(half, options), std::invalid_argument);
    CHECK_THROWS_AS(check_criterion_weights(bad, "test"), std::invalid_argument);
  }
  CHECK_NOTHROW(check_criterion_weights({}, "test"));
}

TEST_CASE("compute_boundary_criteria: few neighbours, duplicates and bad input", "[criteria]")
{
  // A lone point, and a point with two neighbours.
  const Point_coordinates pair_and_lone = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}};
  const Neighborhood_graph graph({0, 2, 3, 4, 4}, {1, 2, 0, 0});
  const Normal_vectors normals(4, up);
  const auto criteria = compute_boundary_criteria(pair_and_lone, graph, normals);
  CHECK(criteria[0].status == Criteria_status::few_neighbors);
  CHECK(criteria[0].probability == 1.0);
  std::array<Point_id, 2> vertices = criteria[0].max_angle_vertices;
  std::sort(vertices.begin(), vertices.end());
  CHECK(vertices == std::array<Point_id, 2>{1, 2});
  CHECK(criteria[0].mean_distance == Approx(1));
  CHECK(criteria[3].status == Criteria_status::few_neighbors);
  CHECK(criteria[3].probability == 1.0);
  CHECK(criteria[3].max_angle_vertices == std::array<Point_id, 2>{3, 3});
  CHECK(criteria[3].mean_distance == 0.0);
  const Boundary_candidates lone = select_boundary_candidates(criteria);
  CHECK(lone.ids == std::vector<Point_id>{0, 1, 2, 3});

  // A duplicate of the centre and a point straight above it have no direction: they must not
  // split the largest gap of the half ring.
  Point_coordinates half_ring = {{0, 0, 0}};
  for (std::size_t i = 0; i <= 6; ++i) {
    const double t = test::pi * static_cast<double>(i) / 6;
    half_ring.push_back({std::cos(t), std::sin(t), 0});
  }
  const double plain_angle = centre_criteria(half_ring).angle;
  half_ring.push_back({0, 0, 0});
  half_ring.push_back({0, 0, 0.5});
  const Boundary_criteria with_undirected = centre_criteria(half_ring);
  CHECK(with_undirected.status == Criteria_status::regular);
  CHECK(plain_angle == Approx(1));
  CHECK(with_undirected.angle == Approx(1));

  // Everything on one spot: no directions at all.
  const Boundary_criteria collapsed = centre_criteria({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}});
  CHECK(collapsed.status == Criteria_status::few_neighbors);
  CHECK(collapsed.max_angle_vertices == std::array<Point_id, 2>{0, 0});

  CHECK_THROWS_AS(compute_boundary_criteria(pair_and_lone, graph, Normal_vectors(3, up)),
                  std::invalid_argument);
  CHECK_THROWS_AS(compute_boundary_criteria(pair_and_lone, graph, {up, up, {0, 0, 0}, up}),
                  std::invalid_argument);
  CHECK_THROWS_AS(compute_boundary_criteria(pair_and_lone, star_graph(3), normals),
                  std::invalid_argument);
}

TEST_CASE("select_boundary_candidates: the point and both max-angle vertices above threshold",
          "[criteria]")
{
  std::vector<Boundary_criteria> criteria(4);
  const double probability[] = {0.6, 0.5, 0.31, 0.29};
  for (std::size_t p = 0; p < 4; ++p)
    criteria[p].probability = probability[p];
  criteria[0].max_angle_vertices = {1, 2};
  criteria[1].max_angle_vertices = {0, 2};
  criteria[2].max_angle_vertices = {1, 3}; // 3 is below: 2 is not a boundary point
  criteria[3].max_angle_vertices = {0, 1};
  const Boundary_candidates result = select_boundary_candidates(criteria, 0.3);
  CHECK(result.ids == std::vector<Point_id>{0, 1});
  CHECK(result.is_candidate == std::vector<std::uint8_t>{1, 1, 0, 0});
  CHECK(select_boundary_candidates(criteria, 0.28).ids == std::vector<Point_id>{0, 1, 2, 3});
  CHECK(select_boundary_candidates(criteria, 0.55).ids.empty());

  CHECK_THROWS_AS(select_boundary_candidates(criteria, -0.1), std::invalid_argument);
  CHECK_THROWS_AS(select_boundary_candidates(criteria, std::nan("")), std::invalid_argument);
  criteria[3].max_angle_vertices = {0, 4};
  CHECK_THROWS_AS(select_boundary_candidates(criteria), std::invalid_argument);
}

TEST_CASE("select_boundary_candidates: a plane with a hole", "[criteria]")
{
  // Spacing 1 with jitter 0.1 and the thesis' kernel width; jitter 0.2 needs a wider kernel
  // (sigma = r_p / 3 then follows the nearest neighbour and flags interior points).
  Boundary_criteria_options wide;
  wide.gaussian_width_factor = 1;
  const std::pair<double, Boundary_criteria_options> cases[] = {{0.1, {}}, {0.2, wide}};
  for (const auto& [jitter, options] : cases) {
    const Point_coordinates points = plane_with_hole(jitter);
    const Neighborhood neighborhood = build_neighborhood(points, {});
    const Normal_vectors normals = estimate_normals(points, neighborhood.graph);
    const auto criteria = compute_boundary_criteria(points, neighborhood.graph, normals, options);
    const Boundary_candidates result = select_boundary_candidates(criteria);

    const auto near_rim = [&](Point_id p, double band) {
      return std::abs(distance_2d(points[p], 20, 20) - 6) < band;
    };
    const auto near_border = [&](Point_id p, double band) {
      const Vector_3& q = points[p];
      return std::min({q[0], q[1], 40 - q[0], 40 - q[1]}) < band;
    };
    REQUIRE(!result.ids.empty());
    std::size_t off_boundary = 0;
    for (Point_id p : result.ids)
      off_boundary += near_rim(p, 1.5) || near_border(p, 1.5) ? 0 : 1;
    CHECK(off_boundary == 0);
    // The first ring of points around the hole (circumference ~40 spacings) is found.
    std::size_t rim_points = 0, rim_found = 0;
    for (Point_id p = 0; p < points.size(); ++p)
      if (distance_2d(points[p], 20, 20) < 6.8) {
        ++rim_points;
        rim_found += result.is_candidate[p];
      }
    CHECK(rim_points >= 30);
    CHECK(rim_found >= rim_points * 9 / 10);
    for (std::size_t p = 0; p < points.size(); ++p)
      CHECK(result.is_candidate[p] ==
            (std::binary_search(result.ids.begin(), result.ids.end(), static_cast<Point_id>(p))
                 ? 1
                 : 0));
  }
}

TEST_CASE("compute_boundary_criteria: parallel gives the same bytes", "[criteria][determinism]")
{
  const Point_coordinates points = test::sphere(3000, 2.0, {{{0, 0, 1}, 0.6}, {{1, 0, 0}, 0.4}});
  const Neighborhood neighborhood = build_neighborhood(points, {}, Execution::parallel);
  const Normal_vectors normals = estimate_normals(points, neighborhood.graph, Execution::parallel);
  const auto sequential = compute_boundary_criteria(points, neighborhood.graph, normals);
  const auto parallel =
      compute_boundary_criteria(points, neighborhood.graph, normals, {}, Execution::parallel);
  CHECK(same_bytes(sequential, parallel));
  CHECK(select_boundary_candidates(sequential).ids == select_boundary_candidates(parallel).ids);
}

namespace {

// Writes values in id order for a std::vector range: the key is an element of `base`.
template <class Value>
struct Element_indexed_map
{
  using key_type = Value;
  using value_type = double;
  using reference = double&;
  using category = boost::writable_property_map_tag;
  const Value* base;
  std::vector<double>* values;
  friend void put(const Element_indexed_map& map, const Value& key, double value)
  {
    (*map.values)[static_cast<std::size_t>(&key - map.base)] = value;
  }
};

std::vector<double> probabilities_of(const std::vector<Boundary_criteria>& criteria)
{
  std::vector<double> result;
  for (const Boundary_criteria& c : criteria)
    result.push_back(c.probability);
  return result;
}

} // namespace

TEST_CASE("estimate_boundary_probabilities: CGAL::Point_set_3 with and without normals",
          "[criteria][pipeline]")
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Point_set = CGAL::Point_set_3<Kernel::Point_3>;
  const Point_coordinates cloud = plane_with_hole();
  const Neighborhood neighborhood = build_neighborhood(cloud, {});
  const Normal_vectors pca = estimate_normals(cloud, neighborhood.graph);

  Point_set points; // no normal map: the helper's claim must not be trusted
  for (const auto& p : cloud)
    points.insert(Kernel::Point_3(p[0], p[1], p[2]));
  REQUIRE(!points.has_normal_map());
  auto probability = points.add_property_map<double>("probability", -1.0).first;
  const auto without = estimate_boundary_probabilities(
      points, neighborhood.graph, holes3d::parameters::boundary_probability_map(probability));
  CHECK(same_bytes(without, compute_boundary_criteria(cloud, neighborhood.graph, pca)));
  std::vector<double> written;
  for (auto index : points)
    written.push_back(probability[index]);
  CHECK(written == probabilities_of(without));

  // Tilted user normals replace PCA: the result is the core's with those normals.
  points.add_normal_map();
  const Kernel::Vector_3 tilted(0.6, 0, 0.8);
  for (auto index : points)
    points.normal(index) = tilted;
  const auto with = estimate_boundary_probabilities<CGAL::Parallel_if_available_tag>(
      points, neighborhood.graph, holes3d::parameters::boundary_probability_map(probability));
  const Normal_vectors user(cloud.size(), {0.6, 0, 0.8});
  CHECK(same_bytes(with, compute_boundary_criteria(cloud, neighborhood.graph, user)));
  CHECK(!same_bytes(with, without));

  CHECK_THROWS_AS(estimate_boundary_probabilities(points, star_graph(3)), std::invalid_argument);
}

TEST_CASE("estimate_boundary_probabilities: vector of pairs through property maps, two kernels",
          "[criteria][pipeline]")
{
  const Point_coordinates cloud = plane_with_hole();
  const Neighborhood neighborhood = build_neighborhood(cloud, {});
  const Normal_vectors pca = estimate_normals(cloud, neighborhood.graph);
  const Normal_vectors user(cloud.size(), {0, 0.6, -0.8});
  const auto expected_pca = compute_boundary_criteria(cloud, neighborhood.graph, pca);
  const auto expected_user = compute_boundary_criteria(cloud, neighborhood.graph, user);

  const auto check_kernel = [&](auto kernel) {
    using Kernel = decltype(kernel);
    using Point_with_normal = std::pair<typename Kernel::Point_3, typename Kernel::Vector_3>;
    std::vector<Point_with_normal> points;
    for (const auto& p : cloud)
      points.emplace_back(typename Kernel::Point_3(p[0], p[1], p[2]),
                          typename Kernel::Vector_3(0, 0.6, -0.8));
    std::vector<double> probability(points.size(), -1);
    const Element_indexed_map<Point_with_normal> map{points.data(), &probability};
    const auto with = estimate_boundary_probabilities(
        points, neighborhood.graph,
        holes3d::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
            .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>())
            .boundary_probability_map(map));
    CHECK(same_bytes(with, expected_user));
    CHECK(probability == probabilities_of(expected_user));

    const auto without = estimate_boundary_probabilities<CGAL::Parallel_tag>(
        points, neighborhood.graph,
        holes3d::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
            .boundary_probability_map(map));
    CHECK(same_bytes(without, expected_pca));
    CHECK(probability == probabilities_of(expected_pca));
  };
  check_kernel(CGAL::Simple_cartesian<double>());
  check_kernel(CGAL::Exact_predicates_inexact_constructions_kernel());
}
