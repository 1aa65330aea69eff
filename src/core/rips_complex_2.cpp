#include <holes3d/core/rips_complex_2.h>

#include "parallel_for.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

namespace holes3d {

namespace {

// A function object, not a function pointer, so that the sort inlines the comparison.
struct Filtration_less
{
  bool operator()(const Rips_edge& a, const Rips_edge& b) const
  {
    return std::tie(a.length, a.u, a.v) < std::tie(b.length, b.u, b.v);
  }
};

} // namespace

Rips_complex_2 build_rips_complex_2(const Point_coordinates& points,
                                    const Neighborhood_graph& graph, double epsilon,
                                    Execution execution)
{
  if (!(epsilon > 0) || !std::isfinite(epsilon))
    throw std::invalid_argument("build_rips_complex_2: epsilon must be positive and finite, got " +
                                std::to_string(epsilon));
  const std::size_t n = points.size();
  if (graph.number_of_points() != n)
    throw std::invalid_argument("build_rips_complex_2: the graph has " +
                                std::to_string(graph.number_of_points()) + " points, the cloud " +
                                std::to_string(n));
  const double epsilon2 = epsilon * epsilon;
  const auto squared_distance = [&](Point_id a, Point_id b) {
    const auto& p = points[a];
    const auto& q = points[b];
    const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
    return dx * dx + dy * dy + dz * dz;
  };

  // Edges u < v within epsilon, gathered per vertex u into disjoint slots ("row order"), and the
  // degree of every vertex in the complex.
  const auto within = [&](Point_id a, Point_id b) { return squared_distance(a, b) <= epsilon2; };
  std::vector<std::size_t> upper(n + 1, 0), degree(n + 1, 0);
  internal::parallel_for(n, execution, [&](std::size_t u) {
    std::size_t above = 0, all = 0;
    for (Point_id v : graph.neighbors(static_cast<Point_id>(u)))
      if (within(static_cast<Point_id>(u), v)) {
        above += (v > u);
        ++all;
      }
    upper[u + 1] = above;
    degree[u + 1] = all;
  });
  std::partial_sum(upper.begin(), upper.end(), upper.begin());
  if (upper[n] > std::size_t(std::numeric_limits<Edge_id>::max()))
    throw std::invalid_argument("build_rips_complex_2: more edges than 32-bit ids can name");

  Rips_complex_2 complex;
  complex.epsilon_ = epsilon;
  auto& edges = complex.edges_;
  edges.resize(upper[n]);
  // Each edge holds its row slot in place of v while sorted: within a row the slots follow v,
  // so (length, u, slot) is the order of (length, u, v), and the slot then gives v and the
  // edge's rank without a search. Slots fit a Point_id: edges are fewer than 32-bit ids name.
  internal::Uninitialized_vector<Point_id> upper_end(upper[n]); // the v of each edge, in row order
  internal::parallel_for(n, execution, [&](std::size_t u) {
    std::size_t slot = upper[u];
    for (Point_id v : graph.neighbors(static_cast<Point_id>(u)))
      if (v > u && within(static_cast<Point_id>(u), v)) {
        upper_end[slot] = v;
        edges[slot] = Rips_edge{static_cast<Point_id>(u), static_cast<Point_id>(slot),
                                std::sqrt(squared_distance(static_cast<Point_id>(u), v))};
        ++slot;
      }
  });
  internal::parallel_sort(edges.begin(), edges.end(), Filtration_less(), execution);

  // rank: the row slot of edge {u, v}, u < v, to its edge id.
  internal::Uninitialized_vector<Edge_id> rank(edges.size());
  internal::parallel_for(edges.size(), execution, [&](std::size_t e) {
    const Point_id slot = edges[e].v;
    rank[slot] = static_cast<Edge_id>(e);
    edges[e].v = upper_end[slot];
  });

  // Per-vertex adjacency, each row by id: the lower neighbours (q < p), then the upper ones
  // (p's row of upper_end). The lower ones are the upper rows read by target: visited by
  // increasing u, each target's row fills in id order (no search: finding each lower edge's
  // row slot took a quarter of the stage).
  std::vector<std::size_t>& offsets = complex.offsets_;
  offsets = std::move(degree);
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  complex.adjacent_.resize(offsets[n]);
  complex.incident_.resize(offsets[n]);
  internal::parallel_for(n, execution, [&](std::size_t p) {
    std::size_t at = offsets[p + 1] - (upper[p + 1] - upper[p]);
    for (std::size_t slot = upper[p]; slot < upper[p + 1]; ++slot, ++at) {
      complex.adjacent_[at] = upper_end[slot];
      complex.incident_[at] = rank[slot];
    }
  });
  std::vector<std::size_t> lower_fill(offsets.begin(), offsets.end() - 1);
  for (std::size_t u = 0; u < n; ++u)
    for (std::size_t slot = upper[u]; slot < upper[u + 1]; ++slot) {
      const std::size_t at = lower_fill[upper_end[slot]]++;
      complex.adjacent_[at] = static_cast<Point_id>(u);
      complex.incident_[at] = rank[slot];
    }
  return complex;
}

std::optional<Edge_id> Rips_complex_2::find_edge(Point_id u, Point_id v) const
{
  if (u >= number_of_vertices() || v >= number_of_vertices())
    return std::nullopt;
  const Id_range<Point_id> row = neighbors(u);
  const Point_id* found = std::lower_bound(row.begin(), row.end(), v);
  if (found == row.end() || *found != v)
    return std::nullopt;
  return incident_[offsets_[u] + static_cast<std::size_t>(found - row.begin())];
}

Rips_triangle Rips_complex_2::triangle(const Triangle_key& key) const
{
  const Rips_edge& longest = edges_[key.max_edge];
  const std::optional<Edge_id> a = find_edge(longest.u, key.apex);
  const std::optional<Edge_id> b = find_edge(longest.v, key.apex);
  if (!a || !b)
    throw std::invalid_argument("Rips_complex_2::triangle: the key names no triangle");
  std::array<Edge_id, 3> ids = {key.max_edge, *a, *b};
  std::sort(ids.begin(), ids.end(), [](Edge_id x, Edge_id y) { return x > y; });
  return Rips_triangle{key, ids};
}

std::size_t Rips_complex_2::count_triangles(Execution execution) const
{
  std::vector<std::size_t> per_edge(edges_.size(), 0);
  internal::parallel_for(edges_.size(), execution, [&](std::size_t e) {
    std::size_t c = 0;
    for_each_triangle_with_max_edge(static_cast<Edge_id>(e), [&c](Point_id) { ++c; });
    per_edge[e] = c;
  });
  return std::accumulate(per_edge.begin(), per_edge.end(), std::size_t(0));
}

std::vector<Rips_triangle> Rips_complex_2::triangles_in_filtration_order() const
{
  std::vector<Rips_triangle> triangles;
  for (std::size_t e = 0; e < edges_.size(); ++e)
    for_each_triangle_with_max_edge(static_cast<Edge_id>(e), [&](Point_id apex) {
      triangles.push_back(triangle(Triangle_key{static_cast<Edge_id>(e), apex}));
    });
  return triangles;
}

} // namespace holes3d
