// Loop constriction (ALGORITHMS.md section 5) through extract_topological_boundaries' shortcut
// vertices, on a plane with holes and the max-angle vertices of its boundary criteria.
#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/detection.h>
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
#include <vector>

using namespace holes3d;

namespace {

struct Constriction_case
{
  std::vector<test::Disc> holes;
  Point_coordinates points;
  Neighborhood neighborhood;
  Rips_complex_2 complex;
  Persistence persistence;
  std::vector<std::array<Point_id, 2>> shortcuts;
};

Constriction_case make_case()
{
  Constriction_case c;
  c.holes = {{8, 8, 3.5}, {21, 9, 3}, {14, 21, 4.5}};
  c.points = test::plane_with_holes(28, 1, c.holes, 7);
  c.neighborhood = build_neighborhood(c.points, Neighborhood_options());
  c.complex = build_rips_complex_2(c.points, c.neighborhood.graph, c.neighborhood.scale.epsilon);
  c.persistence = compute_persistence(c.complex);
  const Normal_vectors normals = estimate_normals(c.points, c.neighborhood.graph);
  const std::vector<Boundary_criteria> criteria = compute_boundary_criteria(
      c.points, c.neighborhood.graph, normals, Boundary_criteria_options());
  for (const Boundary_criteria& p : criteria)
    c.shortcuts.push_back(p.max_angle_vertices);
  return c;
}

double cycle_length(const Point_coordinates& points, const std::vector<Point_id>& cycle)
{
  double length = 0;
  for (std::size_t i = 0; i < cycle.size(); ++i) {
    const auto& a = points[cycle[i]];
    const auto& b = points[cycle[(i + 1) % cycle.size()]];
    length += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                        (a[2] - b[2]) * (a[2] - b[2]));
  }
  return length;
}

using test::winding_number;

/// Every step is a complex edge or a shortcut edge {p, n}, n a max-angle vertex of p.
bool steps_are_edges(const Constriction_case& c, const std::vector<Point_id>& loop)
{
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Point_id a = loop[i], b = loop[(i + 1) % loop.size()];
    const auto shortcut = [&c](Point_id p, Point_id n) {
      return c.shortcuts[p][0] == n || c.shortcuts[p][1] == n;
    };
    if (!c.complex.find_edge(a, b) && !shortcut(a, b) && !shortcut(b, a))
      return false;
  }
  return true;
}

} // namespace

TEST_CASE("extract_topological_boundaries: constriction never lengthens, still winds once",
          "[loops][cycles]")
{
  const Constriction_case c = make_case();
  REQUIRE(c.persistence.essential_edges.size() == c.holes.size());
  const auto plain = extract_topological_boundaries(c.points, c.complex, c.persistence);
  const auto constricted = extract_topological_boundaries(c.points, c.complex, c.persistence,
                                                          Execution::sequential, c.shortcuts);
  REQUIRE(constricted.size() == c.holes.size());
  REQUIRE(plain.size() == c.holes.size());
  std::size_t shorter = 0;
  std::vector<int> around(c.holes.size(), 0);
  for (std::size_t i = 0; i < constricted.size(); ++i) {
    const Topological_boundary& b = constricted[i];
    REQUIRE(b.is_hole);
    // Without shortcut vertices the constricted boundary is B_min; B_min does not depend on
    // the shortcuts.
    CHECK(plain[i].constricted == plain[i].minimal);
    CHECK(b.minimal == plain[i].minimal);
    REQUIRE(b.constricted.size() >= 3);
    CHECK(std::set<Point_id>(b.constricted.begin(), b.constricted.end()).size() ==
          b.constricted.size());
    CHECK(steps_are_edges(c, b.constricted));
    const double minimal_length = cycle_length(c.points, b.minimal);
    const double constricted_length = cycle_length(c.points, b.constricted);
    CHECK(constricted_length <= minimal_length * (1 + 1e-12));
    shorter += constricted_length < minimal_length * (1 - 1e-9);
    // It still surrounds its hole's centre, once, and no other hole.
    std::size_t holes_around = 0;
    for (std::size_t k = 0; k < c.holes.size(); ++k) {
      const int w = winding_number(c.points, b.constricted, c.holes[k].x, c.holes[k].y);
      const int w_min = winding_number(c.points, b.minimal, c.holes[k].x, c.holes[k].y);
      CHECK(std::abs(w) <= 1);
      CHECK(std::abs(w) == std::abs(w_min));
      if (w != 0) {
        ++holes_around;
        ++around[k];
      }
    }
    CHECK(holes_around == 1);
  }
  for (int count : around)
    CHECK(count == 1);
  // The shortcuts do cut the rim somewhere: constriction is not a no-op here.
  CHECK(shorter >= 1);
}

TEST_CASE("extract_topological_boundaries: constriction is deterministic and checks its input",
          "[loops][cycles][determinism]")
{
  const Constriction_case c = make_case();
  const auto sequential = extract_topological_boundaries(c.points, c.complex, c.persistence,
                                                         Execution::sequential, c.shortcuts);
  const auto parallel = extract_topological_boundaries(c.points, c.complex, c.persistence,
                                                       Execution::parallel, c.shortcuts);
  REQUIRE(sequential.size() == parallel.size());
  for (std::size_t i = 0; i < sequential.size(); ++i) {
    CHECK(sequential[i].minimal == parallel[i].minimal);
    CHECK(sequential[i].constricted == parallel[i].constricted);
  }
  // Shortcut pairs naming the point itself mean no vertex: B_min stays.
  std::vector<std::array<Point_id, 2>> none(c.points.size());
  for (Point_id p = 0; p < none.size(); ++p)
    none[p] = {p, p};
  for (const Topological_boundary& b : extract_topological_boundaries(
           c.points, c.complex, c.persistence, Execution::sequential, none))
    CHECK(b.constricted == b.minimal);
  std::vector<std::array<Point_id, 2>> fewer(c.shortcuts.begin(), c.shortcuts.end() - 1);
  CHECK_THROWS_AS(extract_topological_boundaries(c.points, c.complex, c.persistence,
                                                 Execution::sequential, fewer),
                  std::invalid_argument);
}
