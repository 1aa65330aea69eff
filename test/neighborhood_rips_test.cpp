// Neighbourhood graph (ALGORITHMS.md sections 0-1) and Rips 2-skeleton (section 3.1) against
// brute force.
#include <holes3d/core/nearest_neighbors.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/spatial_order.h>
#include <holes3d/tools/synthetic_scenes.h>

#include "support/clouds.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/compute_average_spacing.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

using namespace holes3d;

namespace {

Point_coordinates random_cloud(std::size_t n, std::uint64_t seed)
{
  test::Random random(seed);
  Point_coordinates points(n);
  for (auto& p : points)
    p = {random.uniform(), random.uniform(), 0.2 * random.uniform()};
  return points;
}

double squared_distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
         (a[2] - b[2]) * (a[2] - b[2]);
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt(squared_distance(a, b));
}

// Brute force: N_k by (distance, id), N_eps inclusive, then symmetrised; rows ascending. On
// squared distances, as the graph: two that differ in their last bit may have equal roots.
std::vector<std::vector<Point_id>> brute_force_graph(const Point_coordinates& points, std::size_t k,
                                                     double epsilon)
{
  std::vector<std::set<Point_id>> rows(points.size());
  for (Point_id p = 0; p < points.size(); ++p) {
    std::vector<std::pair<double, Point_id>> others;
    for (Point_id q = 0; q < points.size(); ++q)
      if (q != p)
        others.emplace_back(squared_distance(points[p], points[q]), q);
    std::sort(others.begin(), others.end());
    for (std::size_t r = 0; r < others.size(); ++r)
      if (r < k || others[r].first <= epsilon * epsilon) {
        rows[p].insert(others[r].second);
        rows[others[r].second].insert(p);
      }
  }
  std::vector<std::vector<Point_id>> result;
  for (const auto& row : rows)
    result.emplace_back(row.begin(), row.end());
  return result;
}

double cgal_average_spacing(const Point_coordinates& points)
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_3> cgal_points;
  for (const auto& p : points)
    cgal_points.emplace_back(p[0], p[1], p[2]);
  return CGAL::compute_average_spacing<CGAL::Sequential_tag>(cgal_points, 6);
}

} // namespace

TEST_CASE("build_neighborhood: average spacing equals CGAL's compute_average_spacing",
          "[core][neighborhood]")
{
  const Point_coordinates points = random_cloud(500, 7);
  const double expected = cgal_average_spacing(points);
  const Neighborhood neighborhood = build_neighborhood(points, {});
  CHECK(neighborhood.scale.average_spacing == Approx(expected).epsilon(1e-12));
  CHECK(neighborhood.scale.epsilon == Approx(2.5 * expected).epsilon(1e-12));
  CHECK(neighborhood.scale.k == Neighborhood_options().k);
}

TEST_CASE("build_neighborhood: symmetric union of k nearest and epsilon ball",
          "[core][neighborhood]")
{
  const Point_coordinates points = random_cloud(400, 3);
  Neighborhood_options options;
  options.k = 5;
  options.epsilon = 0.04;
  const Neighborhood neighborhood = build_neighborhood(points, options);
  const Neighborhood_graph& graph = neighborhood.graph;
  REQUIRE(graph.number_of_points() == points.size());
  CHECK(neighborhood.scale.epsilon == 0.04);

  const auto expected = brute_force_graph(points, options.k, options.epsilon);
  for (Point_id p = 0; p < points.size(); ++p) {
    const auto row = graph.neighbors(p);
    CHECK(std::is_sorted(row.begin(), row.end()));
    CHECK(std::vector<Point_id>(row.begin(), row.end()) == expected[p]);
  }
}

TEST_CASE("Nearest_neighbors: the one scale pass gives the spacing, balls and graph of separate "
          "computations",
          "[core][neighborhood]")
{
  tools::Scene_options scene_options;
  scene_options.points = 2000;
  const Point_coordinates points =
      tools::generate_scene(tools::Scene_kind::plane_holes, scene_options).points;
  const Neighborhood_options options; // k = 24, the default radius
  Nearest_neighbors nearest(points, options.k, Execution::parallel);
  CHECK(&nearest.points() == &points);
  CHECK(nearest.k() == options.k);
  const double spacing = cgal_average_spacing(points);
  CHECK(nearest.average_spacing() == Approx(spacing).epsilon(1e-12));

  // The size guard's ball searches: every point within the radius, and none much beyond.
  for (const double radius : {0.0, 2 * spacing, 7 * spacing, 100.0})
    for (const Point_id p : {Point_id(0), Point_id(777), Point_id(1999)}) {
      std::vector<Point_id> near = {Point_id(5)}; // appended to, not replaced
      nearest.append_points_near(p, radius, near);
      CHECK(near.front() == 5);
      const std::set<Point_id> found(near.begin() + 1, near.end());
      CHECK(found.size() == near.size() - 1);
      std::set<Point_id> within;
      for (Point_id q = 0; q < points.size(); ++q)
        if (distance(points[p], points[q]) <= radius)
          within.insert(q);
      CHECK(std::includes(found.begin(), found.end(), within.begin(), within.end()));
      for (Point_id q : found)
        CHECK(distance(points[p], points[q]) <= radius * (1 + 1e-6) + 1e-12);
    }

  const Neighborhood neighborhood =
      build_neighborhood(std::move(nearest), options, Execution::parallel);
  CHECK(neighborhood.scale.average_spacing == Approx(spacing).epsilon(1e-12));
  const auto expected = brute_force_graph(points, options.k, neighborhood.scale.epsilon);
  for (Point_id p = 0; p < points.size(); ++p) {
    const auto row = neighborhood.graph.neighbors(p);
    CHECK(std::vector<Point_id>(row.begin(), row.end()) == expected[p]);
  }
  // Used up: its tree is gone.
  std::vector<Point_id> near;
  CHECK_THROWS_AS(nearest.append_points_near(0, 1.0, near), std::logic_error);
  CHECK_THROWS_AS(build_neighborhood(std::move(nearest), options), std::invalid_argument);
  Neighborhood_options other_k;
  other_k.k = 12;
  CHECK_THROWS_AS(build_neighborhood(Nearest_neighbors(points, 24), other_k),
                  std::invalid_argument);
}

TEST_CASE("build_neighborhood: ties in the k-th distance go to the smaller id",
          "[core][neighborhood]")
{
  // A centre with four arms at distance 1 (ids 1-4), each arm with a partner 0.5 further out
  // (ids 5-8), so an arm's nearest point is its partner and the centre's four nearest tie.
  const Point_coordinates points = {{0, 0, 0},   {1, 0, 0},   {0, 1, 0},    {-1, 0, 0},  {0, -1, 0},
                                    {1.5, 0, 0}, {0, 1.5, 0}, {-1.5, 0, 0}, {0, -1.5, 0}};
  Neighborhood_options options;
  options.k = 1;
  options.epsilon = 0.1;
  const Neighborhood neighborhood = build_neighborhood(points, options);
  const auto row = neighborhood.graph.neighbors(0);
  CHECK(std::vector<Point_id>(row.begin(), row.end()) == std::vector<Point_id>{1});
  const auto arm = neighborhood.graph.neighbors(1);
  CHECK(std::vector<Point_id>(arm.begin(), arm.end()) == std::vector<Point_id>{0, 5});
}

TEST_CASE("build_neighborhood: duplicate points are neighbours at distance 0",
          "[core][neighborhood]")
{
  Point_coordinates points = random_cloud(50, 4);
  points.push_back(points[10]);
  const Neighborhood neighborhood = build_neighborhood(points, {});
  const auto row = neighborhood.graph.neighbors(10);
  CHECK(std::find(row.begin(), row.end(), Point_id(50)) != row.end());
  CHECK(std::find(row.begin(), row.end(), Point_id(10)) == row.end());
}

TEST_CASE("build_neighborhood: rejects bad arguments", "[core][neighborhood]")
{
  const Point_coordinates points = random_cloud(10, 1);
  Neighborhood_options options;
  options.k = 0;
  CHECK_THROWS_AS(build_neighborhood(points, options), std::invalid_argument);
  options = {};
  options.epsilon = -1;
  CHECK_THROWS_AS(build_neighborhood(points, options), std::invalid_argument);
  options.epsilon = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(build_neighborhood(points, options), std::invalid_argument);
  CHECK_THROWS_AS(build_neighborhood(Point_coordinates(1), {}), std::invalid_argument);
}

TEST_CASE("build_neighborhood: sequential and parallel give identical graphs",
          "[core][neighborhood][determinism]")
{
  const Point_coordinates points = random_cloud(3000, 11);
  const Neighborhood a = build_neighborhood(points, {}, Execution::sequential);
  const Neighborhood b = build_neighborhood(points, {}, Execution::parallel);
  CHECK(a.graph.offsets() == b.graph.offsets());
  CHECK(a.graph.neighbor_ids() == b.graph.neighbor_ids());
  CHECK(a.scale.average_spacing == b.scale.average_spacing);
}

TEST_CASE("Nearest_neighbors: the graph does not depend on the order the points are queried in",
          "[core][neighborhood][determinism]")
{
  // Point_order::spatial skips the pass's own Hilbert sort: points in a Spatial_order are
  // queried as given, and any others only more slowly. A grid adds ties at every distance.
  Point_coordinates points = random_cloud(2500, 21);
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 20; ++y)
      points.push_back({2 + 0.05 * x, 0.05 * y, 0});
  const Point_coordinates arranged = Spatial_order(points, Execution::parallel).arrange(points);
  CHECK(arranged == Spatial_order(points).arrange(points));
  const Neighborhood_options options;
  for (const Point_coordinates* cloud :
       std::array<const Point_coordinates*, 2>{&points, &arranged}) {
    const Neighborhood any = build_neighborhood(*cloud, options, Execution::parallel);
    const Neighborhood spatial = build_neighborhood(
        Nearest_neighbors(*cloud, options.k, Execution::parallel, Point_order::spatial), options);
    CHECK(spatial.scale.average_spacing == any.scale.average_spacing);
    CHECK(spatial.graph.offsets() == any.graph.offsets());
    CHECK(spatial.graph.neighbor_ids() == any.graph.neighbor_ids());
    const auto expected = brute_force_graph(*cloud, options.k, any.scale.epsilon);
    for (Point_id p = 0; p < cloud->size(); ++p) {
      const auto row = spatial.graph.neighbors(p);
      CHECK(std::vector<Point_id>(row.begin(), row.end()) == expected[p]);
    }
  }
}

TEST_CASE("build_rips_complex_2: edges and triangles equal brute force", "[core][rips]")
{
  const Point_coordinates points = random_cloud(300, 5);
  const Neighborhood neighborhood = build_neighborhood(points, {});
  const double epsilon = neighborhood.scale.epsilon;
  const Rips_complex_2 complex = build_rips_complex_2(points, neighborhood.graph, epsilon);

  std::vector<std::tuple<double, Point_id, Point_id>> expected;
  for (Point_id u = 0; u < points.size(); ++u)
    for (Point_id v = u + 1; v < points.size(); ++v)
      if (distance(points[u], points[v]) <= epsilon)
        expected.emplace_back(distance(points[u], points[v]), u, v);
  std::sort(expected.begin(), expected.end());
  REQUIRE(complex.number_of_edges() == expected.size());
  for (std::size_t e = 0; e < expected.size(); ++e) {
    const Rips_edge& edge = complex.edges()[e];
    CHECK(edge.u == std::get<1>(expected[e]));
    CHECK(edge.v == std::get<2>(expected[e]));
    CHECK(edge.length == Approx(std::get<0>(expected[e])).epsilon(1e-15));
    CHECK(complex.find_edge(edge.v, edge.u) == Edge_id(e));
  }

  std::size_t triangles = 0;
  for (Point_id u = 0; u < points.size(); ++u)
    for (Point_id v = u + 1; v < points.size(); ++v)
      for (Point_id w = v + 1; w < points.size(); ++w)
        triangles += complex.find_edge(u, v) && complex.find_edge(u, w) && complex.find_edge(v, w);
  CHECK(complex.count_triangles() == triangles);
  CHECK(complex.count_triangles(Execution::parallel) == triangles);

  // Filtration order: by longest edge, then apex; each triangle's edges youngest first.
  const std::vector<Rips_triangle> ordered = complex.triangles_in_filtration_order();
  REQUIRE(ordered.size() == triangles);
  for (std::size_t t = 0; t < ordered.size(); ++t) {
    const Rips_triangle& tri = ordered[t];
    CHECK(tri.edges[0] == tri.key.max_edge);
    CHECK(tri.edges[0] > tri.edges[1]);
    CHECK(tri.edges[1] > tri.edges[2]);
    if (t > 0)
      CHECK(ordered[t - 1].key < tri.key);
  }

  // The coboundary of an edge: every triangle containing it, keyed like the filtration.
  std::size_t cofaces = 0;
  for (Edge_id e = 0; e < complex.number_of_edges(); ++e)
    complex.for_each_coface(e, [&](const Triangle_key& key) {
      ++cofaces;
      const Rips_triangle tri = complex.triangle(key);
      CHECK(std::find(tri.edges.begin(), tri.edges.end(), e) != tri.edges.end());
      CHECK(tri.edges[0] == key.max_edge);
      const Rips_edge& longest = complex.edges()[key.max_edge];
      CHECK(key.apex != longest.u);
      CHECK(key.apex != longest.v);
    });
  CHECK(cofaces == 3 * triangles);
}

TEST_CASE("build_rips_complex_2: sequential and parallel give identical complexes",
          "[core][rips][determinism]")
{
  const Point_coordinates points = random_cloud(3000, 13);
  const Neighborhood neighborhood = build_neighborhood(points, {});
  const Rips_complex_2 a = build_rips_complex_2(points, neighborhood.graph,
                                                neighborhood.scale.epsilon, Execution::sequential);
  const Rips_complex_2 b = build_rips_complex_2(points, neighborhood.graph,
                                                neighborhood.scale.epsilon, Execution::parallel);
  REQUIRE(a.number_of_edges() == b.number_of_edges());
  bool same = true;
  for (std::size_t e = 0; e < a.number_of_edges(); ++e)
    same = same && a.edges()[e].u == b.edges()[e].u && a.edges()[e].v == b.edges()[e].v &&
           a.edges()[e].length == b.edges()[e].length;
  CHECK(same);
  for (Point_id p = 0; p < points.size(); p += 97) {
    const auto ra = a.incident_edges(p), rb = b.incident_edges(p);
    CHECK(std::vector<Edge_id>(ra.begin(), ra.end()) == std::vector<Edge_id>(rb.begin(), rb.end()));
  }
}

TEST_CASE("build_rips_complex_2: rejects bad arguments", "[core][rips]")
{
  const Point_coordinates points = random_cloud(20, 2);
  const Neighborhood neighborhood = build_neighborhood(points, {});
  CHECK_THROWS_AS(build_rips_complex_2(points, neighborhood.graph, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(build_rips_complex_2(points, neighborhood.graph, -1.0), std::invalid_argument);
  CHECK_THROWS_AS(build_rips_complex_2(random_cloud(21, 2), neighborhood.graph, 0.1),
                  std::invalid_argument);
}
