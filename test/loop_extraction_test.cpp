// Breadth-first loop search and loop extraction (thesis "Boundary Loop Extraction") on
// hand-built boundary graphs: rings with dangling trees, acyclic components, isolated points;
// the chains and notches of borders that close no hole, and which chains are open outer
// borders.
#include "../src/core/open_borders.h"

#include <holes3d/core/border_chains.h>
#include <holes3d/core/boundary_graph.h>
#include <holes3d/core/loop_extraction.h>
#include <holes3d/core/neighborhood_graph.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace holes3d;

namespace {

using Edge = std::pair<Point_id, Point_id>;

Boundary_graph make_graph(std::size_t n, const std::vector<Edge>& edges)
{
  std::vector<Boundary_edge> list;
  for (const auto& [a, b] : edges)
    list.push_back({std::min(a, b), std::max(a, b), 0, 0, false});
  return Boundary_graph(n, std::move(list), 3, 1);
}

void add_ring(std::vector<Edge>& edges, const std::vector<Point_id>& ring)
{
  for (std::size_t i = 0; i < ring.size(); ++i)
    edges.emplace_back(ring[i], ring[(i + 1) % ring.size()]);
}

/// The cycle as a set of undirected edges: equal for every rotation and direction.
std::set<Edge> cycle_edges(const std::vector<Point_id>& loop)
{
  std::set<Edge> edges;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Point_id a = loop[i], b = loop[(i + 1) % loop.size()];
    edges.insert({std::min(a, b), std::max(a, b)});
  }
  return edges;
}

/// Distinct vertices, each consecutive pair (the closing one included) an edge of the graph.
bool is_cycle_of(const Boundary_graph& graph, const std::vector<Point_id>& loop)
{
  if (loop.size() < 3 || std::set<Point_id>(loop.begin(), loop.end()).size() != loop.size())
    return false;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto row = graph.neighbors(loop[i]);
    if (!std::binary_search(row.begin(), row.end(), loop[(i + 1) % loop.size()]))
      return false;
  }
  return true;
}

std::set<std::set<Edge>> cycle_set(const std::vector<std::vector<Point_id>>& loops)
{
  std::set<std::set<Edge>> cycles;
  for (const auto& loop : loops)
    cycles.insert(cycle_edges(loop));
  return cycles;
}

const std::vector<Point_id> ring_a = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
const std::vector<Point_id> ring_b = {30, 31, 32, 33, 34, 35};

/// Ring A (0-9) with a tree at 2 (10-13) and one at 7 (14, 15); an acyclic component 20-23;
/// isolated points 16-19 and 24-29. With `second_ring`: ring B (30-35) joined to 5 by 36, 37.
Boundary_graph rings_with_trees(bool second_ring)
{
  std::vector<Edge> edges = {{2, 10},  {10, 11}, {11, 12}, {10, 13}, {7, 14},
                             {14, 15}, {20, 21}, {21, 22}, {21, 23}};
  add_ring(edges, ring_a);
  if (second_ring) {
    add_ring(edges, ring_b);
    edges.insert(edges.end(), {{5, 36}, {36, 37}, {37, 30}});
  }
  return make_graph(second_ring ? 38 : 30, edges);
}

} // namespace

TEST_CASE("find_loop_by_search: every start on a ring's component finds the ring", "[loops]")
{
  const Boundary_graph graph = rings_with_trees(false);
  const std::set<Edge> ring = cycle_edges(ring_a);
  for (Point_id start = 0; start < 16; ++start) {
    CAPTURE(start);
    REQUIRE(graph.on_cyclic_component(start));
    const std::vector<Point_id> loop = find_loop_by_search(graph, start);
    CHECK(is_cycle_of(graph, loop));
    CHECK(cycle_edges(loop) == ring);
    // It starts where the two search paths meet: the start itself on the ring, else the
    // vertex where the start's tree hangs.
    const Point_id meeting = start < 10 ? start : start < 14 ? 2 : 7;
    CHECK(loop.front() == meeting);
  }
  for (Point_id start = 16; start < 30; ++start) {
    CAPTURE(start);
    CHECK_FALSE(graph.on_cyclic_component(start));
    CHECK(find_loop_by_search(graph, start).empty());
  }
  CHECK_THROWS_AS(find_loop_by_search(graph, 30), std::invalid_argument);
  CHECK_THROWS_AS(find_loop_by_search(Boundary_graph(), 0), std::invalid_argument);
}

TEST_CASE("find_loop_by_search: the cycle nearest the start in breadth-first order", "[loops]")
{
  // A 6-ring (0-5) and a 10-ring (0, 6-14) sharing vertex 0.
  std::vector<Edge> edges;
  add_ring(edges, {0, 1, 2, 3, 4, 5});
  add_ring(edges, {0, 6, 7, 8, 9, 10, 11, 12, 13, 14});
  const Boundary_graph graph = make_graph(15, edges);
  const std::set<Edge> small = cycle_edges({0, 1, 2, 3, 4, 5});
  const std::set<Edge> large = cycle_edges({0, 6, 7, 8, 9, 10, 11, 12, 13, 14});
  // From 10, opposite 0 on the large ring, the large ring closes at depth 5, the small one
  // only at 5 + 3; from 6, next to 0, the small one closes first (depth 1 + 3).
  CHECK(cycle_edges(find_loop_by_search(graph, 10)) == large);
  CHECK(cycle_edges(find_loop_by_search(graph, 6)) == small);
  CHECK(cycle_edges(find_loop_by_search(graph, 3)) == small);

  const Loop_extraction extraction = extract_loops(graph);
  CHECK(extraction.searches == 15);
  REQUIRE(extraction.loops.size() == 2);
  CHECK(cycle_set(extraction.loops) == std::set<std::set<Edge>>{small, large});
  // In the order found: vertex 0 finds the small ring first.
  CHECK(cycle_edges(extraction.loops[0]) == small);
}

TEST_CASE("extract_loops: distinct loops once, acyclic starts skipped", "[loops]")
{
  const Boundary_graph graph = rings_with_trees(true);
  const std::set<std::set<Edge>> both = {cycle_edges(ring_a), cycle_edges(ring_b)};

  SECTION("unseeded: every vertex with an edge starts, those on cyclic components search")
  {
    const Loop_extraction extraction = extract_loops(graph);
    // 0-15 and 30-37 are on the cyclic component; 20-23 are not.
    CHECK(extraction.searches == 24);
    REQUIRE(extraction.loops.size() == 2);
    CHECK(cycle_set(extraction.loops) == both);
    for (const auto& loop : extraction.loops)
      CHECK(is_cycle_of(graph, loop));
  }
  SECTION("explicit starts: acyclic and isolated ones are skipped, repeats search again")
  {
    const Loop_extraction none = extract_loops(graph, {20, 21, 25, 16});
    CHECK(none.searches == 0);
    CHECK(none.loops.empty());
    const Loop_extraction repeated = extract_loops(graph, {33, 20, 33, 31, 32});
    CHECK(repeated.searches == 4);
    REQUIRE(repeated.loops.size() == 1);
    CHECK(cycle_edges(repeated.loops[0]) == cycle_edges(ring_b));
    CHECK(extract_loops(graph, {}).searches == 0);
  }
  SECTION("not_on_found_loop: fewer searches, the same loops")
  {
    std::vector<Point_id> starts;
    for (Point_id p = 0; p < graph.number_of_points(); ++p)
      if (graph.degree(p) > 0)
        starts.push_back(p);
    const Loop_extraction every = extract_loops(graph, starts, Start_policy::every);
    const Loop_extraction skipping = extract_loops(graph, starts, Start_policy::not_on_found_loop);
    CHECK(every.searches == 24);
    // 0 finds A (1-9 skipped), 10-15 search, 30 finds B (31-35 skipped), 36 and 37 search.
    CHECK(skipping.searches == 10);
    CHECK(cycle_set(skipping.loops) == both);
    CHECK(cycle_set(every.loops) == both);

    // Seeds first: one seed per ring and the rest skip their rings' vertices.
    std::vector<Point_id> seeded = {33, 4};
    seeded.insert(seeded.end(), starts.begin(), starts.end());
    const Loop_extraction from_seeds =
        extract_loops(graph, seeded, Start_policy::not_on_found_loop);
    CHECK(from_seeds.searches == 2 + 6 + 2);
    REQUIRE(from_seeds.loops.size() == 2);
    CHECK(cycle_edges(from_seeds.loops[0]) == cycle_edges(ring_b));
    CHECK(cycle_edges(from_seeds.loops[1]) == cycle_edges(ring_a));
  }
  SECTION("bad starts throw")
  {
    CHECK_THROWS_AS(extract_loops(graph, {0, 38}), std::invalid_argument);
    CHECK_THROWS_AS(extract_loops(graph, {38}, Start_policy::not_on_found_loop),
                    std::invalid_argument);
  }
}

TEST_CASE("extract_open_chains: the longest path of each long enough component", "[loops]")
{
  // Component A: a path 0-1-...-9 with a short twig 4-20-21; component B: a star around 30
  // (bushy: its longest path has 3 vertices); 40 isolated.
  std::vector<Edge> edges;
  for (Point_id p = 0; p < 9; ++p)
    edges.emplace_back(p, p + 1);
  edges.emplace_back(4, 20);
  edges.emplace_back(20, 21);
  for (Point_id p = 31; p < 39; ++p)
    edges.emplace_back(30, p);
  const Boundary_graph graph = make_graph(41, edges);

  const std::vector<std::vector<Point_id>> chains = extract_open_chains(graph, 5);
  REQUIRE(chains.size() == 1);
  std::vector<Point_id> chain = chains[0];
  if (chain.front() > chain.back())
    std::reverse(chain.begin(), chain.end());
  const std::vector<Point_id> path = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  CHECK(chain == path);

  const std::vector<std::vector<Point_id>> all = extract_open_chains(graph, 3);
  REQUIRE(all.size() == 2);
  CHECK(all[1].size() == 3);
  CHECK(all[1][1] == 30);
  CHECK(extract_open_chains(graph, 11).empty());
  CHECK(extract_open_chains(Boundary_graph(), 1).empty());
}

TEST_CASE("extract_chain_cover: every long branch of a border, no twig, no noise cluster",
          "[loops]")
{
  // A border band: a trunk 0..19 with a long branch 5-40-41-...-47 (8 vertices) and a twig
  // 10-60-61; a bushy star around 70 (longest path 3 vertices).
  std::vector<Edge> edges;
  for (Point_id p = 0; p < 19; ++p)
    edges.emplace_back(p, p + 1);
  edges.emplace_back(5, 40);
  for (Point_id p = 40; p < 47; ++p)
    edges.emplace_back(p, p + 1);
  edges.emplace_back(10, 60);
  edges.emplace_back(60, 61);
  for (Point_id p = 71; p < 79; ++p)
    edges.emplace_back(70, p);
  const Boundary_graph graph = make_graph(80, edges);

  const std::vector<std::vector<Point_id>> chains = extract_chain_cover(graph, 5);
  std::set<Point_id> covered;
  for (const std::vector<Point_id>& chain : chains) {
    CHECK(chain.size() >= 5);
    for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
      const auto row = graph.neighbors(chain[i]);
      CHECK(std::find(row.begin(), row.end(), chain[i + 1]) != row.end());
    }
    for (Point_id p : chain)
      CHECK(covered.insert(p).second); // chains are disjoint
  }
  for (Point_id p = 0; p < 20; ++p)
    CHECK(covered.count(p) == 1);
  for (Point_id p = 40; p < 48; ++p)
    CHECK(covered.count(p) == 1);
  CHECK(covered.count(60) == 0);
  CHECK(covered.count(61) == 0);
  CHECK(covered.count(70) == 0);
  // The longest-path rule keeps the first path of the band only.
  const std::vector<std::vector<Point_id>> open = extract_open_chains(graph, 5);
  REQUIRE(open.size() == 1);
  CHECK(open[0].size() < covered.size());
  CHECK(extract_chain_cover(Boundary_graph(), 1).empty());
}

TEST_CASE("is_border_notch: a short loop on a long border's component, not a rim of its own",
          "[loops]")
{
  // A long border: ring 0..39; a separate rim: ring 50..59.
  std::vector<Edge> edges;
  std::vector<Point_id> border(40), rim(10);
  for (Point_id p = 0; p < 40; ++p)
    border[p] = p;
  for (Point_id p = 0; p < 10; ++p)
    rim[p] = 50 + p;
  add_ring(edges, border);
  add_ring(edges, rim);
  const Boundary_graph graph = make_graph(60, edges);
  const Boundary_components components(graph);
  CHECK(components.size(components.main_component(border)) == 40);
  CHECK(components.main_component({41, 42}) == components.none());

  const std::vector<Point_id> notch = {3, 4, 5};
  CHECK(is_border_notch(notch, components, 0.1));
  CHECK_FALSE(is_border_notch(notch, components, 0.05));
  CHECK_FALSE(is_border_notch(notch, components, 0));
  const std::vector<Point_id> half_rim = {50, 51, 52, 53, 54};
  CHECK_FALSE(is_border_notch(half_rim, components, 0.1));
  CHECK_FALSE(is_border_notch(border, components, 0.1));
}

TEST_CASE("open_outer_borders: a border's chain away from the loops, the longest of its "
          "component; not a strand inside the surface",
          "[loops]")
{
  // A 40 x 40 grid, spacing 1, in the plane z = 0: its edge y = 0 has no data beyond it.
  Point_coordinates points;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 40; ++x)
      points.push_back({double(x), double(y), 0.0});
  const auto id = [](int x, int y) { return static_cast<Point_id>(40 * y + x); };
  Neighborhood_options options;
  options.epsilon = 2.5;
  const Neighborhood neighborhood = build_neighborhood(points, options);
  const Normal_vectors normals(points.size(), {0.0, 0.0, 1.0});
  const auto row = [&](int y, int first, int last) {
    std::vector<Point_id> chain;
    for (int x = first; x <= last; ++x)
      chain.push_back(id(x, y));
    return chain;
  };
  const std::vector<Point_id> border = row(0, 5, 30), short_border = row(0, 33, 37);
  const std::vector<Point_id> inside = row(20, 5, 30);
  // Edges along each chain; the border's pieces joined through 31 and 32 into one component.
  std::vector<Edge> edges;
  for (const std::vector<Point_id>* chain : {&border, &short_border, &inside})
    for (std::size_t i = 1; i < chain->size(); ++i)
      edges.emplace_back((*chain)[i - 1], (*chain)[i]);
  edges.emplace_back(id(30, 0), id(31, 0));
  edges.emplace_back(id(31, 0), id(32, 0));
  edges.emplace_back(id(32, 0), id(33, 0));
  const Boundary_components components(make_graph(points.size(), edges));
  const std::vector<std::vector<Point_id>> chains = {inside, short_border, border};

  const auto borders = [&](const std::vector<Detected_loop>& loops, std::size_t minimum) {
    return internal::open_outer_borders(chains, loops, points, neighborhood.graph, normals, 2.5,
                                        components, minimum);
  };
  // The strand inside sees no empty sector; of the border's component, the longer chain.
  CHECK(borders({}, 3) == std::vector<std::vector<Point_id>>{border});
  CHECK(borders({}, 27).empty());
  // With only the short piece on its component, it is the border.
  const Boundary_components apart(make_graph(points.size(), {{id(33, 0), id(34, 0)}}));
  CHECK(internal::open_outer_borders({short_border}, {}, points, neighborhood.graph, normals, 2.5,
                                     apart, 3) == std::vector<std::vector<Point_id>>{short_border});

  // A loop through the border's row: the chain runs beside it, a strand of its band.
  Detected_loop loop;
  loop.type = Loop_type::outer;
  loop.search = Loop_boundary{row(1, 0, 39), {}};
  CHECK(borders({loop}, 3).empty());
  // A loop beside a fifth of it or less leaves it a border.
  loop.search = Loop_boundary{row(2, 0, 5), {}};
  CHECK(borders({loop}, 3) == std::vector<std::vector<Point_id>>{border});
}
