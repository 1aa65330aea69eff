// Per-loop metrics (ALGORITHMS.md section 6) on known polygons: lengths, areas and planes in
// closed form, and the interior test on a loop around a hole and around a filled disc.
#include <holes3d/core/loop_metrics.h>
#include <holes3d/core/neighborhood_graph.h>

#include <holes3d/internal/surface_patch.h>

#include "../src/core/loop_judgement.h"
#include "support/clouds.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

using namespace holes3d;

namespace {

/// No neighbourhood edges: the metrics of the polygon alone.
Neighborhood_graph no_edges(std::size_t n)
{
  return Neighborhood_graph(std::vector<std::size_t>(n + 1, 0), {});
}

std::vector<Point_id> first_ids(std::size_t m)
{
  std::vector<Point_id> ids(m);
  for (std::size_t i = 0; i < m; ++i)
    ids[i] = static_cast<Point_id>(i);
  return ids;
}

/// Rotates about the axis (1, 2, 2) / 3 by 0.7 rad and shifts: a plane in general position.
std::array<double, 3> place(const std::array<double, 3>& p)
{
  const double axis[] = {1.0 / 3, 2.0 / 3, 2.0 / 3};
  const double c = std::cos(0.7), s = std::sin(0.7);
  const double d = axis[0] * p[0] + axis[1] * p[1] + axis[2] * p[2];
  const double cross[] = {axis[1] * p[2] - axis[2] * p[1], axis[2] * p[0] - axis[0] * p[2],
                          axis[0] * p[1] - axis[1] * p[0]};
  std::array<double, 3> q;
  for (int k = 0; k < 3; ++k)
    q[k] = p[k] * c + cross[k] * s + axis[k] * d * (1 - c) + 5.0 * (k + 1);
  return q;
}

/// m points on the circle of radius `radius` about the origin (z = 0) first, then the others.
Point_coordinates ring_then(std::size_t m, double radius, const Point_coordinates& others)
{
  Point_coordinates points = test::circle(m, radius);
  points.insert(points.end(), others.begin(), others.end());
  return points;
}

} // namespace

TEST_CASE("measure_loop: a regular polygon on a tilted plane", "[loops]")
{
  const std::size_t m = 9;
  const double radius = 2;
  Point_coordinates points = test::circle(m, radius);
  for (auto& p : points)
    p = place(p);
  std::vector<double> probabilities(m);
  for (std::size_t i = 0; i < m; ++i)
    probabilities[i] = 0.1 * double(i);
  const double side = 2 * radius * std::sin(test::pi / double(m));
  const std::vector<Point_id> loop = first_ids(m);

  const Loop_metrics metrics =
      measure_loop(points, no_edges(m), probabilities, loop, 0.5, side * (1 + 1e-9));
  CHECK(metrics.vertex_count == m);
  CHECK(metrics.length == Approx(double(m) * side));
  CHECK(metrics.area == Approx(0.5 * double(m) * radius * radius * std::sin(2 * test::pi / m)));
  CHECK(metrics.plane_rms == Approx(0).margin(1e-9));
  CHECK(metrics.longest_step == Approx(side));
  CHECK(metrics.mean_probability == Approx(0.4));
  CHECK(metrics.closed);
  // The plane: the centre, and the rotated z axis up to sign.
  const std::array<double, 3> centre = place({0, 0, 0});
  const std::array<double, 3> up = place({0, 0, 1});
  double alignment = 0;
  for (int k = 0; k < 3; ++k) {
    CHECK(metrics.plane_point[k] == Approx(centre[k]));
    alignment += metrics.plane_normal[k] * (up[k] - centre[k]);
  }
  CHECK(std::abs(alignment) == Approx(1));
  CHECK(metrics.interior_points == 0);
  CHECK(metrics.data_side == 0); // no neighbours: no side

  // One step shorter than a side opens it; reversing the loop changes nothing measured.
  CHECK_FALSE(
      measure_loop(points, no_edges(m), probabilities, loop, 0.5, side * (1 - 1e-9)).closed);
  std::vector<Point_id> reversed(loop.rbegin(), loop.rend());
  const Loop_metrics backwards =
      measure_loop(points, no_edges(m), probabilities, reversed, 0.5, side * 1.01);
  CHECK(backwards.length == Approx(metrics.length));
  CHECK(backwards.area == Approx(metrics.area));
}

TEST_CASE("measure_loop: a rectangle, a gap, and loops too short to close", "[loops]")
{
  const Point_coordinates points = {{0, 0, 0}, {3, 0, 0}, {3, 2, 0}, {0, 2, 0}, {1.5, 1, 0}};
  const std::vector<double> probabilities = {1, 0.5, 0.5, 1, 0};
  const Neighborhood_graph graph = no_edges(points.size());
  const Loop_metrics rectangle = measure_loop(points, graph, probabilities, {0, 1, 2, 3}, 1, 3);
  CHECK(rectangle.length == Approx(10));
  CHECK(rectangle.area == Approx(6));
  CHECK(rectangle.longest_step == Approx(3));
  CHECK(rectangle.mean_probability == Approx(0.75));
  CHECK(rectangle.closed);
  CHECK(std::abs(rectangle.plane_normal[2]) == Approx(1));
  CHECK(rectangle.plane_point[0] == Approx(1.5));
  CHECK(rectangle.plane_point[1] == Approx(1));
  CHECK_FALSE(measure_loop(points, graph, probabilities, {0, 1, 2, 3}, 1, 2.9).closed);
  // The closing step counts: a triangle with its long side closing the loop.
  const Loop_metrics triangle = measure_loop(points, graph, probabilities, {1, 2, 0}, 1, 3.5);
  CHECK(triangle.longest_step == Approx(std::sqrt(13.0)));
  CHECK(triangle.length == Approx(5 + std::sqrt(13.0)));
  CHECK_FALSE(triangle.closed);

  const Loop_metrics two = measure_loop(points, graph, probabilities, {0, 1}, 1, 10);
  CHECK(two.vertex_count == 2);
  CHECK(two.length == Approx(6));
  CHECK_FALSE(two.closed);
  const Loop_metrics empty = measure_loop(points, graph, probabilities, {}, 1, 10);
  CHECK(empty.vertex_count == 0);
  CHECK_FALSE(empty.closed);
}

TEST_CASE("measure_loop: plane_rms of a loop with alternating z offsets", "[loops]")
{
  const std::size_t m = 16;
  const double delta = 0.05;
  Point_coordinates points = test::circle(m, 3);
  for (std::size_t i = 0; i < m; ++i)
    points[i][2] = i % 2 == 0 ? delta : -delta;
  const Loop_metrics metrics =
      measure_loop(points, no_edges(m), std::vector<double>(m, 1), first_ids(m), 1, 2);
  CHECK(metrics.plane_rms == Approx(delta));
  CHECK(std::abs(metrics.plane_normal[2]) == Approx(1));
  CHECK(metrics.plane_point[2] == Approx(0).margin(1e-12));
  CHECK(metrics.closed);
}

TEST_CASE("measure_loop: a loop around a hole and one around a filled disc", "[loops]")
{
  const double h = 1, rho = 5;
  const std::size_t m = 32; // rim step 2 pi rho / m ~ h
  test::Random random(3);
  const auto jittered = [&random, h](double x, double y) {
    return std::array<double, 3>{x + 0.2 * h * random.uniform(-1, 1),
                                 y + 0.2 * h * random.uniform(-1, 1), 0};
  };
  const std::vector<Point_id> loop = first_ids(m);

  SECTION("a hole: data only outside the rim")
  {
    Point_coordinates outside;
    for (int i = -12; i <= 12; ++i)
      for (int j = -12; j <= 12; ++j)
        if (std::hypot(i * h, j * h) > rho + 0.6 * h)
          outside.push_back(jittered(i * h, j * h));
    const Point_coordinates points = ring_then(m, rho, outside);
    const Neighborhood neighborhood = build_neighborhood(points, {});
    std::vector<double> probabilities(points.size(), 0);
    std::fill(probabilities.begin(), probabilities.begin() + m, 0.8);
    const Loop_metrics metrics =
        measure_loop(points, neighborhood.graph, probabilities, loop, h, 2 * h);
    CHECK(metrics.closed);
    CHECK(metrics.mean_probability == Approx(0.8));
    CHECK(metrics.interior_points == 0);
    CHECK(metrics.interior_occupancy == Approx(0).margin(1e-12));
    CHECK(metrics.data_side < -0.5);
    CHECK(metrics.data_side_spread >= -metrics.data_side);
    CHECK(metrics.empty_radius == Approx(rho).epsilon(0.02));
    CHECK(metrics.plane_rms == Approx(0).margin(1e-12));
    // The reversed loop bounds the same side.
    const std::vector<Point_id> reversed(loop.rbegin(), loop.rend());
    const Loop_metrics backwards =
        measure_loop(points, neighborhood.graph, probabilities, reversed, h, 2 * h);
    CHECK(backwards.data_side == Approx(metrics.data_side));
    CHECK(backwards.empty_radius == Approx(metrics.empty_radius));

    // A second sheet above the hole projects inside the loop but is not reached from it.
    Point_coordinates with_sheet = points;
    for (int i = -3; i <= 3; ++i)
      for (int j = -3; j <= 3; ++j)
        with_sheet.push_back({i * 0.5 * h, j * 0.5 * h, 8 * h});
    const Neighborhood sheet_neighborhood = build_neighborhood(with_sheet, {});
    probabilities.resize(with_sheet.size(), 0);
    const Loop_metrics sheet =
        measure_loop(with_sheet, sheet_neighborhood.graph, probabilities, loop, h, 2 * h);
    CHECK(sheet.interior_points == 0);
    CHECK(sheet.interior_occupancy == Approx(0).margin(1e-12));
    CHECK(sheet.empty_radius == Approx(rho).epsilon(0.02));
  }
  SECTION("a filled disc: data only inside the rim")
  {
    Point_coordinates inside;
    for (int i = -6; i <= 6; ++i)
      for (int j = -6; j <= 6; ++j)
        if (std::hypot(i * h, j * h) < rho - 0.6 * h)
          inside.push_back(jittered(i * h, j * h));
    const Point_coordinates points = ring_then(m, rho, inside);
    const Neighborhood neighborhood = build_neighborhood(points, {});
    const Loop_metrics metrics = measure_loop(
        points, neighborhood.graph, std::vector<double>(points.size(), 0.5), loop, h, 2 * h);
    CHECK(metrics.closed);
    CHECK(metrics.interior_points == inside.size());
    CHECK(metrics.interior_occupancy > 0.9);
    CHECK(metrics.interior_occupancy <= 1);
    CHECK(metrics.data_side > 0.5);
    CHECK(metrics.empty_radius == 0); // not computed for a border around data
    CHECK(metrics.area == Approx(0.5 * double(m) * rho * rho * std::sin(2 * test::pi / m)));
  }
}

TEST_CASE("measure_loop: rejects bad arguments", "[loops]")
{
  const Point_coordinates points = test::circle(6, 1);
  const Neighborhood_graph graph = no_edges(6);
  const std::vector<double> probabilities(6, 1);
  const std::vector<Point_id> loop = first_ids(6);
  CHECK_NOTHROW(measure_loop(points, graph, probabilities, loop, 1, 1));
  CHECK_THROWS_AS(measure_loop(points, no_edges(5), probabilities, loop, 1, 1),
                  std::invalid_argument);
  CHECK_THROWS_AS(measure_loop(points, graph, std::vector<double>(5, 1), loop, 1, 1),
                  std::invalid_argument);
  CHECK_THROWS_AS(measure_loop(points, graph, probabilities, {0, 1, 6}, 1, 1),
                  std::invalid_argument);
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    CHECK_THROWS_AS(measure_loop(points, graph, probabilities, loop, bad, 1),
                    std::invalid_argument);
    CHECK_THROWS_AS(measure_loop(points, graph, probabilities, loop, 1, bad),
                    std::invalid_argument);
  }
}

TEST_CASE("measure_loop: a long thin loop has a bounded occupancy grid", "[loops][issue15]")
{
  // Issue 15's fuzz finding: the grid's cell came from the bounding box's area, so a loop 1e22
  // long and at most 1 wide asked for ~1e22 cells on one axis (undefined behaviour, then an
  // allocation of that many cells).
  for (const double width : {1.0, 0.0}) {
    CAPTURE(width);
    const Point_coordinates points = {
        {0, 0, 0}, {1e22, 0, 0}, {1e22, width, 0}, {0, width, 0}, {5e21, 0, 0}};
    const std::vector<double> probabilities(points.size(), 1);
    const Loop_metrics metrics =
        measure_loop(points, no_edges(points.size()), probabilities, {0, 4, 1, 2, 3}, 1, 1e30);
    CHECK(metrics.length == Approx(2e22 + 2 * width));
    CHECK(metrics.interior_occupancy >= 0);
    CHECK(metrics.interior_occupancy <= 1);
  }
}

namespace {

bool same_metrics(const Loop_metrics& a, const Loop_metrics& b)
{
  return a.vertex_count == b.vertex_count && a.mean_probability == b.mean_probability &&
         a.interior_points == b.interior_points && a.interior_occupancy == b.interior_occupancy &&
         a.data_side == b.data_side && a.data_side_spread == b.data_side_spread &&
         a.empty_radius == b.empty_radius && a.centre == b.centre && a.length == b.length &&
         a.area == b.area && a.plane_rms == b.plane_rms && a.longest_step == b.longest_step &&
         a.closed == b.closed;
}

} // namespace

TEST_CASE("Loop_judge: a batch measures each loop as measuring it alone does", "[loops]")
{
  // A ring of 32 points round a hole in a jittered grid; the grid's points keep their (i, j).
  const double h = 1, rho = 5;
  const std::size_t m = 32;
  test::Random random(5);
  Point_coordinates grid;
  std::map<std::pair<int, int>, Point_id> id_at;
  for (int i = -12; i <= 12; ++i)
    for (int j = -12; j <= 12; ++j)
      if (std::hypot(i * h, j * h) > rho + 0.6 * h) {
        id_at[{i, j}] = static_cast<Point_id>(m + grid.size());
        grid.push_back(
            {i * h + 0.2 * h * random.uniform(-1, 1), j * h + 0.2 * h * random.uniform(-1, 1), 0});
      }
  const Point_coordinates points = ring_then(m, rho, grid);
  const Neighborhood neighborhood = build_neighborhood(points, {});
  std::vector<Boundary_criteria> criteria(points.size());
  for (std::size_t p = 0; p < points.size(); ++p) {
    criteria[p].probability = p < m ? 0.8 : 0.1;
    criteria[p].mean_distance = h;
  }
  const Normal_vectors normals(points.size(), {0, 0, 1});
  const Detection_options options;

  const std::vector<Point_id> ring = first_ids(m);
  std::vector<Point_id> square; // round the filled square [6, 10]^2
  for (int t = 0; t < 16; ++t) {
    const int side = t / 4, step = t % 4;
    const int i = side == 0 ? 6 + step : side == 1 ? 10 : side == 2 ? 10 - step : 6;
    const int j = side == 0 ? 6 : side == 1 ? 6 + step : side == 2 ? 10 : 10 - step;
    square.push_back(id_at.at({i, j}));
  }
  std::vector<Point_id> rotated = ring;
  std::rotate(rotated.begin(), rotated.begin() + 7, rotated.end());
  const std::vector<std::vector<Point_id>> loops = {
      ring, {ring.rbegin(), ring.rend()}, square, rotated, ring, {0, 1, 2}, {0, 1}};

  const auto alone = [&](const std::vector<Point_id>& loop, Patch_rule rule) {
    internal::Loop_judge fresh(points, neighborhood.graph, criteria, normals, h, 2.5 * h, 0.5,
                               options, Execution::sequential);
    return fresh.measure(loop, rule);
  };
  for (Execution execution : {Execution::sequential, Execution::parallel})
    for (Patch_rule rule : {Patch_rule::facing, Patch_rule::projection}) {
      CAPTURE(int(execution), int(rule));
      internal::Loop_judge judge(points, neighborhood.graph, criteria, normals, h, 2.5 * h, 0.5,
                                 options, execution);
      // A bad id fails the whole batch, before anything is measured or kept.
      std::vector<std::vector<Point_id>> bad = loops;
      bad.push_back({0, 1, static_cast<Point_id>(points.size() + 5)});
      CHECK_THROWS_AS(judge.measure(bad, rule), std::invalid_argument);
      const std::vector<Loop_boundary> batch = judge.measure(loops, rule);
      REQUIRE(batch.size() == loops.size());
      for (std::size_t i = 0; i < loops.size(); ++i) {
        CAPTURE(i);
        const Loop_boundary expected = alone(loops[i], rule);
        CHECK(batch[i].vertices == expected.vertices);
        CHECK(same_metrics(batch[i].metrics, expected.metrics));
        const Loop_boundary again = judge.measure(loops[i], rule);
        CHECK(again.vertices == expected.vertices);
        CHECK(same_metrics(again.metrics, expected.metrics));
      }
      // A hole and a filled square: the batch's metrics are not all alike.
      CHECK(batch[0].metrics.empty_radius > 3 * h);
      CHECK(batch[2].metrics.interior_points > 0);
      CHECK(batch[1].vertices.size() == m);
    }
}

TEST_CASE("find_gaps_at: the gaps of find_gaps whose rim holds the first site", "[loops]")
{
  using internal::Gap;
  using internal::Point_2;
  // Jittered grids with holes of several sizes; every site in turn is put first.
  const auto key = [](const Gap& gap) {
    return std::make_tuple(gap.rim, gap.radius, gap.centre.x(), gap.centre.y());
  };
  std::size_t compared = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    test::Random random(seed);
    std::vector<Point_2> sites;
    for (int i = 0; i < 14; ++i)
      for (int j = 0; j < 14; ++j) {
        const double x = i + 0.3 * random.uniform(-1, 1), y = j + 0.3 * random.uniform(-1, 1);
        if (std::hypot(x - 4, y - 5) > 1.6 && std::hypot(x - 9, y - 8) > 2.4 &&
            random.uniform() > 0.05)
          sites.emplace_back(x, y);
      }
    const internal::Polygon_2 square(
        {Point_2(0, 0), Point_2(13, 0), Point_2(13, 13), Point_2(0, 13)});
    for (std::size_t first = 0; first < sites.size(); first += 7) {
      std::vector<Point_2> ordered = sites;
      std::swap(ordered[0], ordered[first]);
      std::vector<Point_id> ids(ordered.size());
      for (std::size_t i = 0; i < ids.size(); ++i)
        ids[i] = static_cast<Point_id>(ids.size() - 1 - i); // distinct, not ascending
      std::vector<std::tuple<std::vector<Point_id>, double, double, double>> expected, got;
      for (const Gap& gap : internal::find_gaps(ordered, ids, square, 0.6, 1.2))
        if (std::binary_search(gap.rim.begin(), gap.rim.end(), ids[0]))
          expected.push_back(key(gap));
      for (const Gap& gap : internal::find_gaps_at(ordered, ids, square, 0.6, 1.2))
        got.push_back(key(gap));
      std::sort(expected.begin(), expected.end());
      std::sort(got.begin(), got.end());
      CAPTURE(seed, first);
      CHECK(got == expected);
      compared += !expected.empty();
    }
  }
  // Enough sites on a rim to mean something.
  CHECK(compared >= 10);
}
