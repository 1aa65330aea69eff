// B_initial and B_min of the essential edges (ALGORITHMS.md 3.5-3.6) on analytic clouds.
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/topological_boundary.h>

#include "support/clouds.h"
#include "support/loop_geometry.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

using namespace holes3d;

namespace {

struct Pipeline
{
  Point_coordinates points;
  Neighborhood neighborhood;
  Rips_complex_2 complex;
  Persistence persistence;
};

Pipeline run_pipeline(Point_coordinates points)
{
  Pipeline pipeline;
  pipeline.points = std::move(points);
  pipeline.neighborhood = build_neighborhood(pipeline.points, {});
  pipeline.complex = build_rips_complex_2(pipeline.points, pipeline.neighborhood.graph,
                                          pipeline.neighborhood.scale.epsilon);
  pipeline.persistence = compute_persistence(pipeline.complex);
  return pipeline;
}

double loop_length(const Pipeline& pipeline, const std::vector<Point_id>& loop)
{
  double length = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto e = pipeline.complex.find_edge(loop[i], loop[(i + 1) % loop.size()]);
    REQUIRE(e);
    length += pipeline.complex.edges()[*e].length;
  }
  return length;
}

bool is_closed_chain(const Pipeline& pipeline, const std::vector<Point_id>& loop)
{
  if (loop.size() < 3)
    return false;
  for (std::size_t i = 0; i < loop.size(); ++i)
    if (!pipeline.complex.find_edge(loop[i], loop[(i + 1) % loop.size()]))
      return false;
  return std::set<Point_id>(loop.begin(), loop.end()).size() == loop.size();
}

using test::winding_number;

/// The boundary of a cloud with one essential class.
Topological_boundary only_boundary(const Pipeline& pipeline)
{
  REQUIRE(pipeline.persistence.essential_edges.size() == 1);
  auto boundaries =
      extract_topological_boundaries(pipeline.points, pipeline.complex, pipeline.persistence);
  REQUIRE(boundaries.size() == 1);
  return std::move(boundaries[0]);
}

bool same(const Topological_boundary& a, const Topological_boundary& b)
{
  return a.essential_edge == b.essential_edge && a.initial == b.initial &&
         a.interior == b.interior && a.minimal == b.minimal && a.plane_point == b.plane_point &&
         a.plane_normal == b.plane_normal && a.centre == b.centre &&
         a.empty_radius == b.empty_radius && a.is_hole == b.is_hole;
}

} // namespace

TEST_CASE("extract_topological_boundaries: the minimal cycle of a plane hole hugs its rim",
          "[cycles]")
{
  const double h = 1, radius = 4;
  const test::Disc hole{10, 10, radius};
  const Pipeline pipeline = run_pipeline(test::plane_with_holes(20, h, {hole}));
  const double s = pipeline.neighborhood.scale.average_spacing;
  const Topological_boundary b = only_boundary(pipeline);
  CHECK(b.essential_edge == pipeline.persistence.essential_edges[0]);
  REQUIRE(b.is_hole);
  CHECK(std::abs(b.plane_normal[2]) == Approx(1));
  CHECK(std::hypot(b.centre[0] - hole.x, b.centre[1] - hole.y) < h);
  CHECK(b.empty_radius > radius - h);
  CHECK(b.empty_radius < radius + h);

  REQUIRE(is_closed_chain(pipeline, b.minimal));
  for (Point_id p : b.minimal) {
    const double to_centre =
        std::hypot(pipeline.points[p][0] - hole.x, pipeline.points[p][1] - hole.y);
    CHECK(std::abs(to_centre - radius) <= 2 * s);
  }
  CHECK(std::abs(winding_number(pipeline.points, b.minimal, hole.x, hole.y)) == 1);
  CHECK(loop_length(pipeline, b.minimal) <= loop_length(pipeline, b.initial) * (1 + 1e-12));
  // P_interior = every point off B_initial that B_initial winds around an odd number of times
  // (the plane is z = 0, so the projection is the xy-plane).
  const std::set<Point_id> on_initial(b.initial.begin(), b.initial.end());
  const auto winds_odd = [&](Point_id p) {
    const auto& x = pipeline.points[p];
    return winding_number(pipeline.points, b.initial, x[0], x[1]) % 2 != 0;
  };
  std::vector<Point_id> expected;
  for (Point_id p = 0; p < pipeline.points.size(); ++p)
    if (!on_initial.count(p) && winds_odd(p))
      expected.push_back(p);
  CHECK(!expected.empty());
  CHECK(b.interior == expected);
}

TEST_CASE("extract_topological_boundaries: one cycle around each hole of a plane", "[cycles]")
{
  const std::vector<test::Disc> holes = {{10, 10, 4}, {30, 12, 3}, {19, 29, 5}, {33, 32, 3.5}};
  const Pipeline pipeline = run_pipeline(test::plane_with_holes(42, 1, holes, 5));
  REQUIRE(pipeline.persistence.essential_edges.size() == holes.size());
  const auto boundaries =
      extract_topological_boundaries(pipeline.points, pipeline.complex, pipeline.persistence);
  REQUIRE(boundaries.size() == holes.size());
  std::vector<int> cycles_around(holes.size(), 0);
  std::size_t initial_around_several = 0;
  for (const Topological_boundary& b : boundaries) {
    std::size_t initial_around = 0;
    for (const test::Disc& hole : holes)
      initial_around += winding_number(pipeline.points, b.initial, hole.x, hole.y) != 0;
    initial_around_several += initial_around > 1;
    REQUIRE(b.is_hole);
    REQUIRE(is_closed_chain(pipeline, b.minimal));
    CHECK(loop_length(pipeline, b.minimal) <= loop_length(pipeline, b.initial) * (1 + 1e-12));
    std::size_t around = 0;
    for (std::size_t k = 0; k < holes.size(); ++k) {
      const int w = winding_number(pipeline.points, b.minimal, holes[k].x, holes[k].y);
      CHECK(std::abs(w) <= 1);
      if (w != 0) {
        ++around;
        ++cycles_around[k];
        CHECK(std::hypot(b.centre[0] - holes[k].x, b.centre[1] - holes[k].y) < holes[k].radius);
      }
    }
    CHECK(around == 1);
  }
  for (int count : cycles_around)
    CHECK(count == 1);
  // The case the sharing out of holes is for: a forest cycle around two holes, whose largest
  // gap is another cycle's hole.
  CHECK(initial_around_several >= 1);
}

TEST_CASE("extract_topological_boundaries: B_initial is the forest path closed by the essential "
          "edge",
          "[cycles]")
{
  const std::vector<test::Disc> holes = {{8, 8, 3}, {20, 14, 4}};
  const Pipeline pipeline = run_pipeline(test::plane_with_holes(28, 1, holes, 3));
  const std::set<Edge_id> forest(pipeline.persistence.forest_edges.begin(),
                                 pipeline.persistence.forest_edges.end());
  const auto boundaries =
      extract_topological_boundaries(pipeline.points, pipeline.complex, pipeline.persistence);
  REQUIRE(boundaries.size() == 2);
  for (const Topological_boundary& b : boundaries) {
    REQUIRE(b.initial.size() >= 4);
    CHECK(std::set<Point_id>(b.initial.begin(), b.initial.end()).size() == b.initial.size());
    const Rips_edge& essential = pipeline.complex.edges()[b.essential_edge];
    CHECK(b.initial.front() == essential.u);
    CHECK(b.initial.back() == essential.v);
    CHECK(pipeline.complex.find_edge(b.initial.back(), b.initial.front()) == b.essential_edge);
    for (std::size_t i = 0; i + 1 < b.initial.size(); ++i) {
      const auto e = pipeline.complex.find_edge(b.initial[i], b.initial[i + 1]);
      REQUIRE(e);
      CHECK(forest.count(*e) == 1);
    }
  }
}

TEST_CASE("extract_topological_boundaries: of a torus' two classes only the opening is a hole",
          "[cycles]")
{
  // H1 of a torus has two generators. A loop around the central opening encloses, in the plane
  // of the torus, the empty disc of radius R - r: a through-hole. Any other class winds around
  // the tube, and there is no second hole to give it.
  const double major = 3, minor = 1;
  const auto check_opening = [&](const Pipeline& pipeline, const Topological_boundary& b) {
    REQUIRE(b.is_hole);
    CHECK(std::abs(b.plane_normal[2]) > 0.99);
    CHECK(std::hypot(b.centre[0], b.centre[1]) < 0.1);
    CHECK(b.empty_radius > major - minor - 0.1);
    REQUIRE(is_closed_chain(pipeline, b.minimal));
    CHECK(std::abs(winding_number(pipeline.points, b.minimal, 0, 0)) == 1);
    CHECK(loop_length(pipeline, b.minimal) <= loop_length(pipeline, b.initial) * (1 + 1e-12));
  };
  SECTION("a loop around the tube has its projected interior full of data")
  {
    // Dense around the tube: a meridian circle closes first and stays essential. Its plane
    // contains the axis of the torus; the neighbouring turns of the tube project into the disc
    // it bounds and leave no gap wider than epsilon: a handle loop.
    const Pipeline pipeline = run_pipeline(test::torus(60, 40, major, minor));
    REQUIRE(pipeline.persistence.essential_edges.size() == 2);
    const auto boundaries =
        extract_topological_boundaries(pipeline.points, pipeline.complex, pipeline.persistence);
    REQUIRE(boundaries.size() == 2);
    const Topological_boundary& tube = boundaries[0];
    CHECK(std::abs(tube.plane_normal[2]) < 0.01);
    CHECK(winding_number(pipeline.points, tube.initial, 0, 0) == 0);
    CHECK_FALSE(tube.is_hole);
    CHECK(tube.minimal.empty());
    CHECK(tube.empty_radius == 0);
    CHECK(tube.interior.size() > 4 * tube.initial.size());
    check_opening(pipeline, boundaries[1]);
  }
  SECTION("a loop around both the tube and the opening finds the opening taken")
  {
    // Sparse around the tube: the classes found are the inner equator and a loop winding once
    // around the tube and once around the axis. The latter's polygon encloses the opening, but
    // the opening is the inner equator's hole already: one hole is reported once.
    const Pipeline pipeline = run_pipeline(test::torus(60, 16, major, minor));
    REQUIRE(pipeline.persistence.essential_edges.size() == 2);
    const auto boundaries =
        extract_topological_boundaries(pipeline.points, pipeline.complex, pipeline.persistence);
    REQUIRE(boundaries.size() == 2);
    check_opening(pipeline, boundaries[0]);
    const Topological_boundary& mixed = boundaries[1];
    CHECK(std::abs(winding_number(pipeline.points, mixed.initial, 0, 0)) == 1);
    CHECK_FALSE(mixed.is_hole);
    CHECK(mixed.minimal.empty());
    CHECK(mixed.empty_radius == 0);
  }
}

TEST_CASE("extract_topological_boundaries: sequential and parallel give the same result",
          "[cycles][determinism]")
{
  const std::vector<test::Disc> holes = {{10, 10, 4}, {30, 12, 3}, {19, 29, 5}, {33, 32, 3.5}};
  for (const Pipeline& pipeline : {run_pipeline(test::plane_with_holes(42, 1, holes, 5)),
                                   run_pipeline(test::torus(60, 16, 3, 1))}) {
    const auto sequential = extract_topological_boundaries(
        pipeline.points, pipeline.complex, pipeline.persistence, Execution::sequential);
    const auto parallel = extract_topological_boundaries(pipeline.points, pipeline.complex,
                                                         pipeline.persistence, Execution::parallel);
    REQUIRE(sequential.size() == parallel.size());
    for (std::size_t i = 0; i < sequential.size(); ++i)
      CHECK(same(sequential[i], parallel[i]));
  }
}

TEST_CASE("extract_topological_boundaries: rejects inputs that do not belong together", "[cycles]")
{
  const Pipeline pipeline = run_pipeline(test::plane_with_holes(10, 1, {{5, 5, 2}}));
  REQUIRE(pipeline.persistence.essential_edges.size() == 1);
  Point_coordinates fewer(pipeline.points.begin(), pipeline.points.end() - 1);
  CHECK_THROWS_AS(extract_topological_boundaries(fewer, pipeline.complex, pipeline.persistence),
                  std::invalid_argument);
  Persistence without_forest = pipeline.persistence;
  without_forest.forest_edges.clear();
  CHECK_THROWS_AS(extract_topological_boundaries(pipeline.points, pipeline.complex, without_forest),
                  std::invalid_argument);
  Persistence unknown_edge = pipeline.persistence;
  unknown_edge.essential_edges.push_back(static_cast<Edge_id>(pipeline.complex.number_of_edges()));
  CHECK_THROWS_AS(extract_topological_boundaries(pipeline.points, pipeline.complex, unknown_edge),
                  std::invalid_argument);
}

TEST_CASE("extract_topological_boundaries: gaps narrower than min_hole_radius are no holes",
          "[cycles]")
{
  const std::vector<test::Disc> holes = {{10, 10, 4}, {30, 12, 2}};
  const Pipeline pipeline = run_pipeline(test::plane_with_holes(42, 1, holes, 5));
  const auto all = extract_topological_boundaries(pipeline.points, pipeline.complex,
                                                  pipeline.persistence, Execution::sequential);
  const std::size_t n = pipeline.points.size();
  const auto no_floor =
      extract_topological_boundaries(pipeline.points, pipeline.complex, pipeline.persistence,
                                     Execution::sequential, {}, std::vector<double>(n, 0.0));
  REQUIRE(no_floor.size() == all.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    CHECK(same(all[i], no_floor[i]));
  // Between the two holes' radii: only the wide hole is left.
  const auto wide_only =
      extract_topological_boundaries(pipeline.points, pipeline.complex, pipeline.persistence,
                                     Execution::sequential, {}, std::vector<double>(n, 3.0));
  std::size_t hole_count = 0;
  for (const Topological_boundary& b : wide_only) {
    hole_count += b.is_hole;
    if (b.is_hole)
      CHECK(b.empty_radius >= 3.0);
  }
  CHECK(hole_count == 1);
  CHECK_THROWS_AS(extract_topological_boundaries(pipeline.points, pipeline.complex,
                                                 pipeline.persistence, Execution::sequential, {},
                                                 std::vector<double>(n - 1, 0.0)),
                  std::invalid_argument);
}

TEST_CASE("extract_topological_boundaries: screening the classes by gap sites keeps the holes",
          "[cycles]")
{
  // Uniform random: sampling gaps everywhere, and most classes surround no hole.
  const std::vector<test::Disc> holes = {{12, 12, 5}, {28, 25, 4}};
  test::Random random(7);
  Point_coordinates points;
  while (points.size() < 3000) {
    const double x = 40 * random.uniform(), y = 40 * random.uniform();
    bool inside = false;
    for (const test::Disc& d : holes)
      inside = inside || std::hypot(x - d.x, y - d.y) < d.radius;
    if (!inside)
      points.push_back({x, y, 0.0});
  }
  // A lone point in the first hole: a piece of its own, inside every polygon around the hole,
  // in none of their patches.
  points.push_back({holes[0].x, holes[0].y, 0.0});
  const Pipeline pipeline = run_pipeline(std::move(points));
  const std::size_t n = pipeline.points.size();
  // Wider than the sampling's gaps, narrower than the holes.
  const std::vector<double> floor(n, 0.5 * holes[1].radius);
  const Normal_vectors normals(n, {0, 0, 1});
  const auto plain = extract_topological_boundaries(
      pipeline.points, pipeline.complex, pipeline.persistence, Execution::sequential, {}, floor);
  const auto screened =
      extract_topological_boundaries(pipeline.points, pipeline.complex, pipeline.persistence,
                                     Execution::sequential, {}, floor, normals);
  REQUIRE(plain.size() == screened.size());
  REQUIRE(plain.size() > 20);
  const auto hole_cycles = [](const std::vector<Topological_boundary>& boundaries) {
    std::set<std::vector<Point_id>> cycles;
    for (const Topological_boundary& b : boundaries)
      if (b.is_hole) {
        std::vector<Point_id> cycle = b.minimal;
        std::sort(cycle.begin(), cycle.end());
        cycles.insert(cycle);
      }
    return cycles;
  };
  CHECK(hole_cycles(plain).size() == holes.size());
  CHECK(hole_cycles(screened) == hole_cycles(plain));
  // The classes that are no hole grew no patch to keep, or let it go.
  std::size_t plain_patches = 0, screened_patches = 0;
  for (std::size_t i = 0; i < plain.size(); ++i)
    if (!plain[i].is_hole) {
      plain_patches += !plain[i].interior.empty();
      screened_patches += !screened[i].interior.empty();
    }
  CHECK(plain_patches > 0);
  CHECK(screened_patches == 0);
  // Each class's B_initial, let go while it is not worked on, comes back whole.
  for (std::size_t i = 0; i < plain.size(); ++i) {
    CHECK(is_closed_chain(pipeline, screened[i].initial));
    CHECK(screened[i].initial == plain[i].initial);
  }
  // The detection's call gives the holes alone, in order, on one core or both.
  std::vector<const Topological_boundary*> screened_holes;
  for (const Topological_boundary& b : screened)
    if (b.is_hole)
      screened_holes.push_back(&b);
  for (Execution execution : {Execution::sequential, Execution::parallel}) {
    const auto only_holes = extract_hole_boundaries(
        pipeline.points, pipeline.complex, pipeline.persistence, execution, {}, floor, normals);
    REQUIRE(only_holes.size() == screened_holes.size());
    for (std::size_t i = 0; i < only_holes.size(); ++i)
      CHECK(same(only_holes[i], *screened_holes[i]));
  }
  // Every class's screening and patch decision is sequential: both cores give the same.
  const auto parallel =
      extract_topological_boundaries(pipeline.points, pipeline.complex, pipeline.persistence,
                                     Execution::parallel, {}, floor, normals);
  REQUIRE(parallel.size() == screened.size());
  for (std::size_t i = 0; i < screened.size(); ++i)
    CHECK(same(screened[i], parallel[i]));
  CHECK_THROWS_AS(extract_topological_boundaries(pipeline.points, pipeline.complex,
                                                 pipeline.persistence, Execution::sequential, {},
                                                 floor, Normal_vectors(n - 1, {0, 0, 1})),
                  std::invalid_argument);
}

TEST_CASE("extract_topological_boundaries: the minimal cycle of a long slot hugs its rim",
          "[cycles]")
{
  // A stadium 24 long and 3 wide: the search's bounds about the centre are weakest here.
  const double h = 1, half_width = 1.5, x0 = 8, x1 = 32, y = 8;
  std::vector<test::Disc> slot;
  for (double x = x0; x <= x1; x += 0.5)
    slot.push_back({x, y, half_width});
  const Pipeline pipeline = run_pipeline(test::plane_with_holes(40, h, slot, 3));
  const double s = pipeline.neighborhood.scale.average_spacing;
  const Topological_boundary b = only_boundary(pipeline);
  REQUIRE(b.is_hole);
  REQUIRE(is_closed_chain(pipeline, b.minimal));
  CHECK(std::abs(winding_number(pipeline.points, b.minimal, (x0 + x1) / 2, y)) == 1);
  for (Point_id p : b.minimal) {
    const auto& q = pipeline.points[p];
    const double along = std::clamp(q[0], x0, x1);
    CHECK(std::hypot(q[0] - along, q[1] - y) - half_width <= 2 * s);
  }
  const double stadium = 2 * (x1 - x0) + 2 * 3.14159265358979323846 * half_width;
  CHECK(loop_length(pipeline, b.minimal) <= 1.1 * stadium);
}
