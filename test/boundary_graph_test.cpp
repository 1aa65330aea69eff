// The boundary graph (ALGORITHMS.md section 4): valid edges, weights, eligibility, Kruskal's
// order and the loop-length rule, on hand-built criteria and against a brute-force replay.
#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/boundary_graph.h>
#include <holes3d/core/neighborhood_graph.h>

#include "support/clouds.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

using namespace holes3d;

namespace {

using Edge = std::pair<Point_id, Point_id>;

struct Hand_built
{
  Point_coordinates points;
  std::vector<Boundary_criteria> criteria;
  Boundary_candidates candidates;
};

/// Adds a point with probability 1, r_p = 1 and both max-angle vertices = itself.
Point_id add_point(Hand_built& cloud, const std::array<double, 3>& x, bool boundary)
{
  const auto p = static_cast<Point_id>(cloud.points.size());
  cloud.points.push_back(x);
  Boundary_criteria criteria;
  criteria.probability = 1;
  criteria.mean_distance = 1;
  criteria.max_angle_vertices = {p, p};
  criteria.status = Criteria_status::regular;
  cloud.criteria.push_back(criteria);
  cloud.candidates.is_candidate.push_back(boundary ? 1 : 0);
  if (boundary)
    cloud.candidates.ids.push_back(p);
  return p;
}

/// The 12 unit steps around the square [0, 3]^2, every point a boundary point whose max-angle
/// vertices are its ring neighbours: every edge has length 1 and, with r_p = 1 and Pi = 1,
/// w_prob = 0 and w_total = 1 exactly, so ties are exact and broken by (u, v).
Hand_built square_ring()
{
  const int corners[][2] = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2},
                            {3, 3}, {2, 3}, {1, 3}, {0, 3}, {0, 2}, {0, 1}};
  Hand_built cloud;
  for (const auto& c : corners)
    add_point(cloud, {double(c[0]), double(c[1]), 0}, true);
  const auto n = static_cast<Point_id>(cloud.points.size());
  for (Point_id p = 0; p < n; ++p)
    cloud.criteria[p].max_angle_vertices = {(p + n - 1) % n, (p + 1) % n};
  return cloud;
}

/// The epsilon that makes minimum_loop_edges = m for a mean eligible edge length d.
double epsilon_for(std::size_t m, double d)
{
  return (double(m) - 0.5) * d / (2 * test::pi);
}

std::vector<Edge> edge_list(const Boundary_graph& graph)
{
  std::vector<Edge> edges;
  for (const Boundary_edge& e : graph.edges())
    edges.emplace_back(e.u, e.v);
  return edges;
}

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

/// Edges between a and b in `adjacent` (unbounded breadth-first search), or max() if none.
std::size_t path_edges(const std::vector<std::vector<Point_id>>& adjacent, Point_id a, Point_id b)
{
  std::vector<std::size_t> depth(adjacent.size(), std::numeric_limits<std::size_t>::max());
  std::vector<Point_id> queue = {a};
  depth[a] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (Point_id y : adjacent[queue[head]])
      if (depth[y] == std::numeric_limits<std::size_t>::max()) {
        depth[y] = depth[queue[head]] + 1;
        queue.push_back(y);
      }
  return depth[b];
}

/// The shortest cycle of the graph (0 when it is a forest): for every root, a non-tree edge
/// (x, y) of its breadth-first tree closes a walk of depth(x) + depth(y) + 1 edges; the minimum
/// over all roots is the girth.
std::size_t girth(const Boundary_graph& graph)
{
  const std::size_t n = graph.number_of_points();
  std::size_t best = std::numeric_limits<std::size_t>::max();
  for (Point_id s = 0; s < n; ++s) {
    if (graph.degree(s) == 0)
      continue;
    std::vector<std::size_t> depth(n, std::numeric_limits<std::size_t>::max());
    std::vector<Point_id> parent(n, s), queue = {s};
    depth[s] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Point_id x = queue[head];
      for (Point_id y : graph.neighbors(x)) {
        if (depth[y] == std::numeric_limits<std::size_t>::max()) {
          depth[y] = depth[x] + 1;
          parent[y] = x;
          queue.push_back(y);
        } else if (y != parent[x] && x != parent[y]) {
          best = std::min(best, depth[x] + depth[y] + 1);
        }
      }
    }
  }
  return best == std::numeric_limits<std::size_t>::max() ? 0 : best;
}

} // namespace

TEST_CASE("build_boundary_graph: a ring closes once iff it is long enough", "[loops]")
{
  const Hand_built ring = square_ring();
  const std::size_t n = ring.points.size();
  // Kruskal order with equal weights: by (u, v).
  const std::vector<Edge> order = {{0, 1}, {0, 11}, {1, 2}, {2, 3}, {3, 4},  {4, 5},
                                   {5, 6}, {6, 7},  {7, 8}, {8, 9}, {9, 10}, {10, 11}};

  SECTION("minimum n - 1: the closing edge's other path has n - 1 edges, the ring closes")
  {
    const Boundary_graph graph =
        build_boundary_graph(ring.points, ring.criteria, ring.candidates, epsilon_for(n - 1, 1));
    CHECK(graph.minimum_loop_edges() == n - 1);
    CHECK(graph.mean_edge_length() == Approx(1));
    CHECK(graph.number_of_points() == n);
    REQUIRE(edge_list(graph) == order);
    for (std::size_t i = 0; i < n; ++i) {
      CHECK(graph.edges()[i].closes_cycle == (i == n - 1));
      CHECK(graph.edges()[i].probability_weight == 0);
      CHECK(graph.edges()[i].total_weight == 1);
    }
    for (Point_id p = 0; p < n; ++p) {
      CHECK(graph.degree(p) == 2);
      CHECK(graph.on_cyclic_component(p));
      const std::vector<Point_id> expected = {std::min((p + 1) % 12, (p + 11) % 12),
                                              std::max((p + 1) % 12, (p + 11) % 12)};
      CHECK(std::vector<Point_id>(graph.neighbors(p).begin(), graph.neighbors(p).end()) ==
            expected);
    }
  }
  SECTION("a much smaller minimum: still exactly one closing edge")
  {
    const Boundary_graph graph =
        build_boundary_graph(ring.points, ring.criteria, ring.candidates, epsilon_for(3, 1));
    CHECK(graph.minimum_loop_edges() == 3);
    REQUIRE(edge_list(graph) == order);
    CHECK(std::count_if(graph.edges().begin(), graph.edges().end(),
                        [](const Boundary_edge& e) { return e.closes_cycle; }) == 1);
    CHECK(graph.edges().back().closes_cycle);
  }
  SECTION("minimum n and more: the last edge would close a shorter loop, it is dropped")
  {
    for (std::size_t minimum : {n, n + 5}) {
      const Boundary_graph graph = build_boundary_graph(ring.points, ring.criteria, ring.candidates,
                                                        epsilon_for(minimum, 1));
      CHECK(graph.minimum_loop_edges() == minimum);
      CHECK(edge_list(graph) == std::vector<Edge>(order.begin(), order.end() - 1));
      for (const Boundary_edge& e : graph.edges())
        CHECK_FALSE(e.closes_cycle);
      for (Point_id p = 0; p < n; ++p)
        CHECK_FALSE(graph.on_cyclic_component(p));
    }
  }
  SECTION("the loop_length_factor scales the minimum")
  {
    // 2 pi eps / d = 5.5: a minimum of 6, and of 11 with factor 2 (the ring still closes).
    Boundary_graph_options options;
    CHECK(build_boundary_graph(ring.points, ring.criteria, ring.candidates, epsilon_for(6, 1),
                               options)
              .minimum_loop_edges() == 6);
    options.loop_length_factor = 2;
    const Boundary_graph graph = build_boundary_graph(ring.points, ring.criteria, ring.candidates,
                                                      epsilon_for(6, 1), options);
    CHECK(graph.minimum_loop_edges() == 11);
    CHECK(graph.edges().size() == n);
    options.loop_length_factor = 2.2; // 12.1: ceil 13, the ring stays open
    CHECK(build_boundary_graph(ring.points, ring.criteria, ring.candidates, epsilon_for(6, 1),
                               options)
              .edges()
              .size() == n - 1);
  }
}

TEST_CASE("build_boundary_graph: Kruskal's order is ascending w_total, ties by (u, v)", "[loops]")
{
  // Pi(3) = 0.8 makes (2, 3) and (3, 4) heavier (w_prob 0.2): they come last, (2, 3) first.
  Hand_built ring = square_ring();
  ring.criteria[3].probability = 0.8;
  const std::size_t n = ring.points.size();
  const std::vector<Edge> order = {{0, 1}, {0, 11}, {1, 2},  {4, 5},   {5, 6}, {6, 7},
                                   {7, 8}, {8, 9},  {9, 10}, {10, 11}, {2, 3}, {3, 4}};
  {
    const Boundary_graph graph =
        build_boundary_graph(ring.points, ring.criteria, ring.candidates, epsilon_for(n - 1, 1));
    REQUIRE(edge_list(graph) == order);
    CHECK(graph.edges().back().closes_cycle);
    CHECK(graph.edges()[n - 2].probability_weight == Approx(0.2));
    CHECK(graph.edges()[n - 2].total_weight == Approx(1.2));
  }
  {
    // Not closing: the heaviest edge of the ring is the one left out.
    const Boundary_graph graph =
        build_boundary_graph(ring.points, ring.criteria, ring.candidates, epsilon_for(n, 1));
    CHECK(edge_list(graph) == std::vector<Edge>(order.begin(), order.end() - 1));
  }
}

TEST_CASE("build_boundary_graph: valid edges join boundary points to their max-angle vertices",
          "[loops]")
{
  Hand_built cloud = square_ring();
  // Not boundary points: their max-angle vertices give no edge.
  const Point_id inside = add_point(cloud, {1.5, 1.5, 0}, false);
  const Point_id other = add_point(cloud, {1.5, 1.2, 0}, false);
  cloud.criteria[inside].max_angle_vertices = {0, 5};
  cloud.criteria[other].max_angle_vertices = {1, inside};
  // A boundary point with no max-angle vertex (itself twice): no loop edge.
  const Point_id lone = add_point(cloud, {10, 10, 0}, true);
  // The same vertex twice: one edge.
  const Point_id twice = add_point(cloud, {-1, 0, 0}, true);
  cloud.criteria[twice].max_angle_vertices = {0, 0};
  // A boundary point whose max-angle vertex is no boundary point still gets the edge.
  const Point_id to_inside = add_point(cloud, {1.5, 2.2, 0}, true);
  cloud.criteria[to_inside].max_angle_vertices = {inside, to_inside};

  const Boundary_graph graph =
      build_boundary_graph(cloud.points, cloud.criteria, cloud.candidates, epsilon_for(11, 1));
  std::set<Edge> expected;
  for (Point_id p = 0; p < 12; ++p)
    expected.insert({std::min<Point_id>(p, (p + 1) % 12), std::max<Point_id>(p, (p + 1) % 12)});
  expected.insert({0, twice});
  expected.insert({inside, to_inside});
  const std::vector<Edge> edges = edge_list(graph);
  CHECK(std::set<Edge>(edges.begin(), edges.end()) == expected);
  CHECK(edges.size() == expected.size()); // duplicates merged
  for (const Boundary_edge& e : graph.edges())
    CHECK(e.u < e.v);
  CHECK(graph.degree(lone) == 0);
  CHECK_FALSE(graph.on_cyclic_component(lone));
  CHECK(graph.degree(other) == 0);
  CHECK(graph.degree(0) == 3);
  // The dangling edges are on the ring's component, which holds a cycle.
  CHECK(graph.on_cyclic_component(twice));
  CHECK_FALSE(graph.on_cyclic_component(inside));
}

TEST_CASE("build_boundary_graph: weights and the eligibility thresholds", "[loops]")
{
  SECTION("w_prob = 2 - Pi(u) - Pi(v), w_total = w_prob + 2 |uv| / (r_u + r_v)")
  {
    Hand_built ring = square_ring();
    test::Random random(7);
    for (Boundary_criteria& c : ring.criteria) {
      c.probability = random.uniform(0.6, 1);
      c.mean_distance = random.uniform(0.5, 1.5);
    }
    ring.points[4][1] = 1.3; // unequal lengths
    const Boundary_graph graph =
        build_boundary_graph(ring.points, ring.criteria, ring.candidates, epsilon_for(3, 1));
    REQUIRE(graph.edges().size() == 12);
    double total_length = 0;
    for (const Boundary_edge& e : graph.edges()) {
      const Boundary_criteria &cu = ring.criteria[e.u], &cv = ring.criteria[e.v];
      const double length = distance(ring.points[e.u], ring.points[e.v]);
      total_length += length;
      CHECK(e.probability_weight == Approx(2 - cu.probability - cv.probability).epsilon(1e-12));
      CHECK(e.total_weight ==
            Approx(e.probability_weight + 2 * length / (cu.mean_distance + cv.mean_distance))
                .epsilon(1e-12));
    }
    CHECK(graph.mean_edge_length() == Approx(total_length / 12).epsilon(1e-12));
    CHECK(std::is_sorted(graph.edges().begin(), graph.edges().end(),
                         [](const Boundary_edge& a, const Boundary_edge& b) {
                           return std::tie(a.total_weight, a.u, a.v) <
                                  std::tie(b.total_weight, b.u, b.v);
                         }));
  }
  SECTION("edges with w_prob >= 1.1 or w_total >= 3 are not eligible")
  {
    // Isolated pairs p -> q along x, r_p = 1: w_density = |pq|.
    Hand_built cloud;
    const auto add_pair = [&cloud](double probability, double length) {
      const double y = 10 * double(cloud.points.size());
      const Point_id p = add_point(cloud, {0, y, 0}, true);
      const Point_id q = add_point(cloud, {length, y, 0}, false);
      cloud.criteria[p].probability = cloud.criteria[q].probability = probability;
      cloud.criteria[p].max_angle_vertices = {q, q};
      return Edge{p, q};
    };
    const Edge probable = add_pair(0.46, 0.5);   // w_prob 1.08
    const Edge improbable = add_pair(0.44, 0.5); // w_prob 1.12
    const Edge near = add_pair(1, 2.9);          // w_total 2.9
    const Edge far = add_pair(1, 3.1);           // w_total 3.1
    const Edge mixed = add_pair(0.9, 2.7);       // w_total 0.2 + 2.7 = 2.9
    const Edge mixed_far = add_pair(0.9, 2.9);   // 3.1

    const auto kept = [&](const Boundary_graph_options& options) {
      const std::vector<Edge> edges = edge_list(
          build_boundary_graph(cloud.points, cloud.criteria, cloud.candidates, 1, options));
      return std::set<Edge>(edges.begin(), edges.end());
    };
    CHECK(kept({}) == std::set<Edge>{probable, near, mixed});
    {
      const Boundary_graph graph =
          build_boundary_graph(cloud.points, cloud.criteria, cloud.candidates, 1);
      CHECK(graph.mean_edge_length() == Approx((0.5 + 2.9 + 2.7) / 3));
    }
    Boundary_graph_options lenient;
    lenient.max_probability_weight = 1.2;
    lenient.max_total_weight = 3.2;
    CHECK(kept(lenient) == std::set<Edge>{probable, improbable, near, far, mixed, mixed_far});
    Boundary_graph_options strict;
    strict.max_probability_weight = 1;
    strict.max_total_weight = 2.95;
    CHECK(kept(strict) == std::set<Edge>{near, mixed});
  }
}

TEST_CASE("build_boundary_graph: equals a brute-force replay; every cycle is long enough",
          "[loops]")
{
  // A jittered grid; each point's "max-angle vertices" are two random neighbours, so the valid
  // edges form a dense tangle with many short cycles the rule has to refuse.
  const Point_coordinates points = test::plane_with_holes(16, 1, {}, 3);
  Neighborhood_options neighborhood_options;
  neighborhood_options.k = 8;
  const Neighborhood neighborhood = build_neighborhood(points, neighborhood_options);
  const std::size_t n = points.size();
  test::Random random(11);
  std::vector<Boundary_criteria> criteria(n);
  Boundary_candidates candidates;
  for (Point_id p = 0; p < n; ++p) {
    const auto row = neighborhood.graph.neighbors(p);
    REQUIRE(row.size() >= 2);
    double sum = 0;
    for (Point_id q : row)
      sum += distance(points[p], points[q]);
    criteria[p].mean_distance = sum / double(row.size());
    criteria[p].probability = random.uniform(0.35, 1);
    criteria[p].max_angle_vertices = {row[random.next() % row.size()],
                                      row[random.next() % row.size()]};
    const bool boundary = random.uniform() < 0.8;
    candidates.is_candidate.push_back(boundary ? 1 : 0);
    if (boundary)
      candidates.ids.push_back(p);
  }
  const double epsilon = 1.2;
  const Boundary_graph graph = build_boundary_graph(points, criteria, candidates, epsilon);

  // The replay: eligible edges by the header's formulas, sorted, each kept when it joins two
  // components or its ends are at least minimum_loop_edges apart in what was kept.
  std::set<Edge> valid;
  for (Point_id p : candidates.ids)
    for (Point_id q : criteria[p].max_angle_vertices)
      if (q != p)
        valid.insert({std::min(p, q), std::max(p, q)});
  std::vector<std::tuple<double, Point_id, Point_id>> eligible;
  double total_length = 0;
  for (const auto& [u, v] : valid) {
    const double length = distance(points[u], points[v]);
    const double w_prob = 2 - criteria[u].probability - criteria[v].probability;
    const double w_total =
        w_prob + 2 * length / (criteria[u].mean_distance + criteria[v].mean_distance);
    if (w_prob < 1.1 && w_total < 3) {
      eligible.emplace_back(w_total, u, v);
      total_length += length;
    }
  }
  std::sort(eligible.begin(), eligible.end());
  const double d = total_length / double(eligible.size());
  const auto minimum = static_cast<std::size_t>(std::ceil(2 * test::pi * epsilon / d));
  CHECK(graph.mean_edge_length() == Approx(d).epsilon(1e-12));
  REQUIRE(graph.minimum_loop_edges() == minimum);
  REQUIRE(minimum >= 5);

  std::vector<std::vector<Point_id>> adjacent(n);
  std::vector<std::tuple<Point_id, Point_id, bool>> expected;
  std::size_t refused = 0;
  for (const auto& [w, u, v] : eligible) {
    const std::size_t apart = path_edges(adjacent, u, v);
    if (apart != std::numeric_limits<std::size_t>::max() && apart < minimum) {
      ++refused;
      continue;
    }
    expected.emplace_back(u, v, apart != std::numeric_limits<std::size_t>::max());
    adjacent[u].push_back(v);
    adjacent[v].push_back(u);
  }
  std::vector<std::tuple<Point_id, Point_id, bool>> got;
  for (const Boundary_edge& e : graph.edges())
    got.emplace_back(e.u, e.v, e.closes_cycle);
  CHECK(got == expected);
  CHECK(refused > 10);

  const std::size_t closing = std::count_if(graph.edges().begin(), graph.edges().end(),
                                            [](const Boundary_edge& e) { return e.closes_cycle; });
  REQUIRE(closing >= 3);
  // Header: "every cycle of the result has more [edges than minimum_loop_edges]".
  const std::size_t shortest = girth(graph);
  CHECK(shortest > minimum);
  // A vertex is on a cyclic component iff its component has a closing edge.
  std::vector<std::size_t> component(n, n);
  for (Point_id s = 0; s < n; ++s)
    if (component[s] == n) {
      std::vector<Point_id> queue = {s};
      component[s] = s;
      for (std::size_t head = 0; head < queue.size(); ++head)
        for (Point_id y : adjacent[queue[head]])
          if (component[y] == n) {
            component[y] = s;
            queue.push_back(y);
          }
    }
  std::vector<char> has_closing(n, 0);
  for (const Boundary_edge& e : graph.edges())
    if (e.closes_cycle)
      has_closing[component[e.u]] = 1;
  for (Point_id p = 0; p < n; ++p)
    CHECK(graph.on_cyclic_component(p) == (graph.degree(p) > 0 && has_closing[component[p]]));
}

TEST_CASE("build_boundary_graph: rejects bad arguments", "[loops]")
{
  const Hand_built ring = square_ring();
  const auto build = [&ring](const Point_coordinates& points,
                             const std::vector<Boundary_criteria>& criteria,
                             const Boundary_candidates& candidates, double epsilon,
                             const Boundary_graph_options& options = {}) {
    return build_boundary_graph(points, criteria, candidates, epsilon, options);
  };
  CHECK_NOTHROW(build(ring.points, ring.criteria, ring.candidates, 1));
  const Point_coordinates fewer(ring.points.begin(), ring.points.end() - 1);
  CHECK_THROWS_AS(build(fewer, ring.criteria, ring.candidates, 1), std::invalid_argument);
  const std::vector<Boundary_criteria> fewer_criteria(ring.criteria.begin(),
                                                      ring.criteria.end() - 1);
  CHECK_THROWS_AS(build(ring.points, fewer_criteria, ring.candidates, 1), std::invalid_argument);
  Boundary_candidates short_flags = ring.candidates;
  short_flags.is_candidate.pop_back();
  CHECK_THROWS_AS(build(ring.points, ring.criteria, short_flags, 1), std::invalid_argument);
  for (double epsilon : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    CHECK_THROWS_AS(build(ring.points, ring.criteria, ring.candidates, epsilon),
                    std::invalid_argument);
  for (double bad : {0.0, -1.0, std::nan("")}) {
    Boundary_graph_options options;
    options.max_total_weight = bad;
    CHECK_THROWS_AS(build(ring.points, ring.criteria, ring.candidates, 1, options),
                    std::invalid_argument);
    options = {};
    options.max_probability_weight = bad;
    CHECK_THROWS_AS(build(ring.points, ring.criteria, ring.candidates, 1, options),
                    std::invalid_argument);
    options = {};
    options.loop_length_factor = bad;
    CHECK_THROWS_AS(build(ring.points, ring.criteria, ring.candidates, 1, options),
                    std::invalid_argument);
  }
  std::vector<Boundary_criteria> out_of_range = ring.criteria;
  out_of_range[3].max_angle_vertices[1] = static_cast<Point_id>(ring.points.size());
  CHECK_THROWS_AS(build(ring.points, out_of_range, ring.candidates, 1), std::invalid_argument);
}
