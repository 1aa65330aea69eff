// Persistence of the Rips 2-skeleton (ALGORITHMS.md sections 3.2-3.4): a hand-derived example,
// Betti numbers of analytic clouds, GUDHI as oracle, plain == optimised, sequential == parallel.
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>

#include "support/clouds.h"

#include <iostream> // GUDHI's Persistent_cohomology.h uses std::cout without including it

#include <gudhi/Persistent_cohomology.h>
#include <gudhi/Simplex_tree.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace holes3d;

namespace {

Rips_complex_2 rips_at_default_scale(const Point_coordinates& points,
                                     Execution execution = Execution::sequential)
{
  const Neighborhood neighborhood = build_neighborhood(points, {}, execution);
  return build_rips_complex_2(points, neighborhood.graph, neighborhood.scale.epsilon, execution);
}

void check_same(const Persistence& a, const Persistence& b)
{
  CHECK(a.betti_0 == b.betti_0);
  CHECK(a.betti_1 == b.betti_1);
  CHECK(a.forest_edges == b.forest_edges);
  CHECK(a.pairs == b.pairs);
  CHECK(a.essential_edges == b.essential_edges);
  CHECK(a.positive_triangles == b.positive_triangles);
  CHECK(a.number_of_triangles == b.number_of_triangles);
}

/// Invariants that hold whatever the reduction.
void check_invariants(const Rips_complex_2& complex, const Persistence& p)
{
  const std::size_t positive_edges = complex.number_of_edges() - p.forest_edges.size();
  CHECK(p.betti_0 == complex.number_of_vertices() - p.forest_edges.size());
  CHECK(p.betti_1 == positive_edges - p.pairs.size());
  CHECK(p.essential_edges.size() == p.betti_1);
  CHECK(p.number_of_triangles == complex.count_triangles());
  CHECK(p.positive_triangles == p.number_of_triangles - p.pairs.size());
  CHECK(std::is_sorted(p.forest_edges.begin(), p.forest_edges.end()));
  CHECK(std::is_sorted(p.essential_edges.begin(), p.essential_edges.end()));
  // Pairs strictly by edge; a class dies no earlier than it is born; a triangle kills at most
  // one class.
  CHECK(std::adjacent_find(p.pairs.begin(), p.pairs.end(),
                           [](const Persistence_pair& x, const Persistence_pair& y) {
                             return x.edge >= y.edge;
                           }) == p.pairs.end());
  CHECK(std::all_of(p.pairs.begin(), p.pairs.end(), [](const Persistence_pair& pair) {
    return pair.triangle.max_edge >= pair.edge;
  }));
  std::vector<Triangle_key> deaths;
  for (const Persistence_pair& pair : p.pairs)
    deaths.push_back(pair.triangle);
  std::sort(deaths.begin(), deaths.end());
  CHECK(std::adjacent_find(deaths.begin(), deaths.end()) == deaths.end());
}

/// GUDHI's answer on our filtration: a simplex tree whose edge filtration values are our edge
/// ids, so the edge order is exactly ours.
struct Oracle
{
  std::size_t betti_0 = 0;
  std::size_t betti_1 = 0;
  /// Finite dimension-1 intervals as (birth edge, longest edge of the death triangle).
  std::vector<std::pair<Edge_id, Edge_id>> pairs;
};

Oracle gudhi_persistence(const Rips_complex_2& complex)
{
  using Simplex_tree = Gudhi::Simplex_tree<>;
  using Field = Gudhi::persistent_cohomology::Field_Zp;
  using Cohomology = Gudhi::persistent_cohomology::Persistent_cohomology<Simplex_tree, Field>;
  using Vertex = Simplex_tree::Vertex_handle;
  Simplex_tree tree;
  for (std::size_t v = 0; v < complex.number_of_vertices(); ++v)
    tree.insert_simplex({static_cast<Vertex>(v)}, -1.0);
  for (std::size_t e = 0; e < complex.number_of_edges(); ++e) {
    const Rips_edge& edge = complex.edges()[e];
    tree.insert_simplex({static_cast<Vertex>(edge.u), static_cast<Vertex>(edge.v)},
                        static_cast<double>(e));
  }
  tree.expansion(2);
  Cohomology cohomology(tree);
  cohomology.init_coefficients(2);
  // Keep intervals of length 0: an edge killed by a triangle with it as longest edge.
  cohomology.compute_persistent_cohomology(-1.0);
  Oracle oracle;
  oracle.betti_0 = static_cast<std::size_t>(cohomology.betti_number(0));
  oracle.betti_1 = static_cast<std::size_t>(cohomology.betti_number(1));
  for (const auto& interval : cohomology.get_persistent_pairs()) {
    const auto birth = std::get<0>(interval), death = std::get<1>(interval);
    if (tree.dimension(birth) == 1 && death != tree.null_simplex())
      oracle.pairs.emplace_back(static_cast<Edge_id>(tree.filtration(birth)),
                                static_cast<Edge_id>(tree.filtration(death)));
  }
  std::sort(oracle.pairs.begin(), oracle.pairs.end());
  return oracle;
}

void check_against_gudhi(const Rips_complex_2& complex, const Persistence& p)
{
  const Oracle oracle = gudhi_persistence(complex);
  CHECK(p.betti_0 == oracle.betti_0);
  CHECK(p.betti_1 == oracle.betti_1);
  std::vector<std::pair<Edge_id, Edge_id>> ours;
  for (const Persistence_pair& pair : p.pairs)
    ours.emplace_back(pair.edge, pair.triangle.max_edge);
  std::sort(ours.begin(), ours.end());
  CHECK(ours == oracle.pairs);
}

Point_coordinates random_cloud(std::size_t n, std::uint64_t seed, double thickness)
{
  test::Random random(seed);
  Point_coordinates points(n);
  for (auto& p : points)
    p = {random.uniform(), random.uniform(), thickness * random.uniform()};
  return points;
}

struct Fixture
{
  std::string name;
  Point_coordinates points;
  std::size_t betti_0;
  std::size_t betti_1;
};

/// Clouds of known topology, small enough for sanitizer builds.
std::vector<Fixture> analytic_fixtures()
{
  std::vector<Fixture> fixtures;
  fixtures.push_back({"circle", test::circle(200, 1.0), 1, 1});
  Point_coordinates two = test::circle(150, 1.0);
  const Point_coordinates second = test::circle(150, 1.0, 3.0, 0.0);
  two.insert(two.end(), second.begin(), second.end());
  fixtures.push_back({"two disjoint circles", two, 2, 2});
  fixtures.push_back({"plane with 3 holes",
                      test::plane_with_holes(40, 1.0, {{10, 10, 4}, {28, 12, 5}, {20, 30, 6}}), 1,
                      3});
  fixtures.push_back({"sphere", test::sphere(1500, 1.0), 1, 0});
  const double cap = 0.35;
  fixtures.push_back(
      {"sphere with 3 caps removed",
       test::sphere(1500, 1.0, {{{1, 0, 0}, cap}, {{0, 1, 0}, cap}, {{0, 0, 1}, cap}}), 1, 2});
  fixtures.push_back({"torus", test::torus(80, 20, 3.0, 1.0), 1, 2});
  return fixtures;
}

} // namespace

TEST_CASE("compute_persistence: hand-derived five-point example", "[core][persistence]")
{
  // The thesis' filtration (Figs 3-3/3-4) is not a Rips complex: ab, ae and be are edges but abe
  // is no triangle, so no point set reproduces it. This one has its ingredients: 5 vertices, 8
  // edges, a triangle with 3 positive edges, and a lambda reduced through two stored cycles.
  // Squared lengths: cd 12, ae 18, be 27, bd 37, ac 42, ab 45, ad 46, bc 69 (ce 90, de 78 are
  // longer than epsilon). Edge ids 0..7 in that order.
  // Union-find: cd, ae, be, bd join components (negative); ac, ab, ad, bc are positive.
  // Triangles by (longest edge, apex) and the thesis' table T:
  //   abe (ab; e): lambda {ab}                               -> T[ab] = {ab}
  //   abd (ad; b): lambda {ab, ad}                            -> T[ad] = {ab, ad}
  //   acd (ad; c): lambda {ac, ad} ^ T[ad] = {ab, ac} ^ T[ab] = {ac} -> T[ac] = {ac}
  //   abc (bc; a): lambda {ac, ab, bc}                        -> T[bc] = {ac, ab, bc}
  //   bcd (bc; d): lambda {bc} ^ T[bc] = {ab, ac} ^ T[ab] = {ac} ^ T[ac] = {} -> positive
  // (bcd closes the 2-sphere abc + abd + acd + bcd.) beta_0 = 5 - 4 = 1, beta_1 = 4 - 4 = 0.
  const Point_coordinates points = {{2, 4, 3}, {8, 1, 3}, {6, 9, 2}, {8, 7, 4}, {3, 0, 2}};
  enum : Point_id { a, b, c, d, e };
  Neighborhood_options options;
  options.epsilon = 8.5;
  const Neighborhood neighborhood = build_neighborhood(points, options);
  const Rips_complex_2 complex = build_rips_complex_2(points, neighborhood.graph, 8.5);
  REQUIRE(complex.number_of_edges() == 8);
  const auto edge = [&](Point_id x, Point_id y) { return *complex.find_edge(x, y); };
  REQUIRE(edge(c, d) == 0);
  REQUIRE(edge(a, e) == 1);
  REQUIRE(edge(b, e) == 2);
  REQUIRE(edge(b, d) == 3);
  REQUIRE(edge(a, c) == 4);
  REQUIRE(edge(a, b) == 5);
  REQUIRE(edge(a, d) == 6);
  REQUIRE(edge(b, c) == 7);

  const std::vector<Persistence_pair> expected = {
      {4, {6, c}}, {5, {5, e}}, {6, {6, b}}, {7, {7, a}}};
  for (Reduction reduction : {Reduction::plain, Reduction::optimised}) {
    const Persistence p = compute_persistence(complex, reduction);
    CHECK(p.betti_0 == 1);
    CHECK(p.betti_1 == 0);
    CHECK(p.forest_edges == std::vector<Edge_id>{0, 1, 2, 3});
    CHECK(p.pairs == expected);
    CHECK(p.essential_edges.empty());
    CHECK(p.number_of_triangles == 5);
    CHECK(p.positive_triangles == 1);
  }
}

TEST_CASE("compute_persistence: a square has one essential edge", "[core][persistence]")
{
  // Unit square, epsilon below the diagonal: 4 edges, no triangle; the last edge closes the loop.
  const Point_coordinates points = {{0, 0, 0}, {1, 0, 0}, {1, 1.01, 0}, {0, 1.02, 0}};
  Neighborhood_options options;
  options.epsilon = 1.2;
  const Neighborhood neighborhood = build_neighborhood(points, options);
  const Rips_complex_2 complex = build_rips_complex_2(points, neighborhood.graph, 1.2);
  REQUIRE(complex.number_of_edges() == 4);
  for (Reduction reduction : {Reduction::plain, Reduction::optimised}) {
    const Persistence p = compute_persistence(complex, reduction);
    CHECK(p.betti_0 == 1);
    CHECK(p.betti_1 == 1);
    CHECK(p.forest_edges == std::vector<Edge_id>{0, 1, 2});
    CHECK(p.essential_edges == std::vector<Edge_id>{3});
    CHECK(p.pairs.empty());
    CHECK(p.number_of_triangles == 0);
  }
}

TEST_CASE("compute_persistence: empty complex and isolated points", "[core][persistence]")
{
  const Persistence empty = compute_persistence(Rips_complex_2());
  CHECK(empty.betti_0 == 0);
  CHECK(empty.betti_1 == 0);
  CHECK(empty.pairs.empty());

  const Point_coordinates points = {{0, 0, 0}, {5, 0, 0}, {0, 5, 0}};
  Neighborhood_options options;
  options.epsilon = 1.0;
  const Neighborhood neighborhood = build_neighborhood(points, options);
  const Rips_complex_2 complex = build_rips_complex_2(points, neighborhood.graph, 1.0);
  for (Reduction reduction : {Reduction::plain, Reduction::optimised}) {
    const Persistence p = compute_persistence(complex, reduction);
    CHECK(p.betti_0 == 3);
    CHECK(p.betti_1 == 0);
    CHECK(p.forest_edges.empty());
  }
}

TEST_CASE("compute_persistence: rejects an unknown reduction", "[core][persistence]")
{
  CHECK_THROWS_AS(compute_persistence(Rips_complex_2(), static_cast<Reduction>(7)),
                  std::invalid_argument);
}

TEST_CASE("compute_persistence: Betti numbers of analytic clouds", "[core][persistence]")
{
  for (const Fixture& fixture : analytic_fixtures()) {
    INFO(fixture.name << " (" << fixture.points.size() << " points)");
    const Rips_complex_2 complex = rips_at_default_scale(fixture.points);
    const Persistence p = compute_persistence(complex);
    CHECK(p.betti_0 == fixture.betti_0);
    CHECK(p.betti_1 == fixture.betti_1);
    check_invariants(complex, p);
  }
}

TEST_CASE("compute_persistence: plain and optimised reductions agree", "[core][persistence]")
{
  std::vector<Fixture> fixtures = analytic_fixtures();
  fixtures.push_back({"random slab", random_cloud(1500, 11, 0.1), 0, 0});
  fixtures.push_back({"random cube", random_cloud(400, 12, 1.0), 0, 0});
  for (const Fixture& fixture : fixtures) {
    INFO(fixture.name);
    const Rips_complex_2 complex = rips_at_default_scale(fixture.points);
    const Persistence plain = compute_persistence(complex, Reduction::plain);
    const Persistence optimised = compute_persistence(complex, Reduction::optimised);
    check_same(plain, optimised);
    check_invariants(complex, plain);
  }
}

TEST_CASE("compute_persistence: equals GUDHI's persistent cohomology",
          "[core][persistence][oracle]")
{
  std::vector<Fixture> fixtures;
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    fixtures.push_back({"random slab " + std::to_string(seed), random_cloud(800, seed, 0.1), 0, 0});
  fixtures.push_back({"random cube", random_cloud(300, 4, 1.0), 0, 0});
  for (Fixture& fixture : analytic_fixtures())
    if (fixture.points.size() <= 1700)
      fixtures.push_back(std::move(fixture));
  for (const Fixture& fixture : fixtures) {
    INFO(fixture.name);
    const Rips_complex_2 complex = rips_at_default_scale(fixture.points);
    check_against_gudhi(complex, compute_persistence(complex));
  }
}

TEST_CASE("compute_persistence: sequential and parallel give identical results",
          "[core][persistence][determinism]")
{
  const Point_coordinates points =
      test::plane_with_holes(60, 1.0, {{15, 15, 5}, {40, 20, 6}, {30, 45, 8}}, 3);
  const Rips_complex_2 sequential_complex = rips_at_default_scale(points);
  const Rips_complex_2 parallel_complex = rips_at_default_scale(points, Execution::parallel);
  const Persistence sequential = compute_persistence(sequential_complex);
  check_same(sequential,
             compute_persistence(sequential_complex, Reduction::optimised, Execution::parallel));
  check_same(sequential,
             compute_persistence(parallel_complex, Reduction::optimised, Execution::parallel));
  CHECK(sequential.betti_1 == 3);
}

TEST_CASE("reduce_positive_edge_sets: the thesis' worked example (Figs 3-3, 3-4)",
          "[core][persistence]")
{
  // Thesis filtration: vertices a..e are simplices 0-4, edges 5-12, triangles 13-15, with
  // be = 7, ce = 11, bc = 12 and the lambdas {be, ce, bc}, {ac, ce}, {ac, bc}. One filtration
  // consistent with the text: 5 ab, 6 ae, 7 be, 8 cd, 9 ad, 10 ac, 11 ce, 12 bc (ab, ae, cd, ad
  // negative), triangles 13 bce, 14 ace, 15 abc. Our edge ids are the thesis' minus 5.
  // (Not a Rips complex: ab, ae, be are edges but abe is not a triangle, so it is built here
  // as an abstract filtration.)
  enum : Edge_id { ab, ae, be, cd, ad, ac, ce, bc };
  std::vector<bool> positive(8, false);
  for (Edge_id e : {be, ac, ce, bc})
    positive[e] = true;
  const std::vector<std::array<Edge_id, 3>> triangles = {{bc, ce, be}, {ce, ac, ae}, {bc, ac, ab}};
  const Positive_edge_reduction reduction = reduce_positive_edge_sets(triangles, positive);

  // j = 13: lambda = {be, ce, bc}, i = 12 is free: stored at T[12].
  CHECK(reduction.killed_edge[0] == Edge_id(bc));
  CHECK(reduction.stored[bc] == std::vector<Edge_id>{be, ce, bc});
  // j = 14: lambda = {ac, ce}, stored at T[11].
  CHECK(reduction.killed_edge[1] == Edge_id(ce));
  CHECK(reduction.stored[ce] == std::vector<Edge_id>{ac, ce});
  // j = 15: {ac, bc} + T[12] = {be, ac, ce}; + T[11] = {be}; stored at T[7].
  CHECK(reduction.killed_edge[2] == Edge_id(be));
  CHECK(reduction.stored[be] == std::vector<Edge_id>{be});
  // ac stays unpaired: the one essential 1-cycle, beta1 = 4 positive edges - 3 negative triangles.
  CHECK(reduction.stored[ac].empty());

  CHECK_THROWS_AS(reduce_positive_edge_sets({{0, 1, 9}}, positive), std::invalid_argument);
}
