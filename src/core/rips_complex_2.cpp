#include <holes3d/core/rips_complex_2.h>

#include "parallel_for.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_sort.h>
#endif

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

  // Edges u < v within epsilon, gathered per vertex u into disjoint slots.
  std::vector<std::size_t> count(n + 1, 0);
  internal::parallel_for(n, execution, [&](std::size_t u) {
    std::size_t c = 0;
    for (Point_id v : graph.neighbors(static_cast<Point_id>(u)))
      c += (v > u && squared_distance(static_cast<Point_id>(u), v) <= epsilon2);
    count[u + 1] = c;
  });
  std::partial_sum(count.begin(), count.end(), count.begin());
  if (count[n] > std::size_t(std::numeric_limits<Edge_id>::max()))
    throw std::invalid_argument("build_rips_complex_2: more edges than 32-bit ids can name");

  Rips_complex_2 complex;
  complex.epsilon_ = epsilon;
  std::vector<Rips_edge>& edges = complex.edges_;
  edges.resize(count[n]);
  internal::parallel_for(n, execution, [&](std::size_t u) {
    std::size_t slot = count[u];
    for (Point_id v : graph.neighbors(static_cast<Point_id>(u))) {
      if (v <= u)
        continue;
      const double d2 = squared_distance(static_cast<Point_id>(u), v);
      if (d2 <= epsilon2)
        edges[slot++] = Rips_edge{static_cast<Point_id>(u), v, std::sqrt(d2)};
    }
  });
  // A total order: any sort gives the same sequence.
#ifdef CGAL_LINKED_WITH_TBB
  if (execution == Execution::parallel)
    tbb::parallel_sort(edges.begin(), edges.end(), Filtration_less());
  else
#endif
    std::sort(edges.begin(), edges.end(), Filtration_less());

  // Per-vertex adjacency with edge ids, rows sorted by neighbour id.
  std::vector<std::size_t>& offsets = complex.offsets_;
  offsets.assign(n + 1, 0);
  for (const Rips_edge& e : edges) {
    ++offsets[e.u + 1];
    ++offsets[e.v + 1];
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  complex.adjacent_.resize(offsets[n]);
  complex.incident_.resize(offsets[n]);
  std::vector<std::size_t> cursor(offsets.begin(), offsets.end() - 1);
  for (std::size_t id = 0; id < edges.size(); ++id) {
    const Rips_edge& e = edges[id];
    complex.adjacent_[cursor[e.u]] = e.v;
    complex.incident_[cursor[e.u]++] = static_cast<Edge_id>(id);
    complex.adjacent_[cursor[e.v]] = e.u;
    complex.incident_[cursor[e.v]++] = static_cast<Edge_id>(id);
  }
  internal::parallel_for(n, execution, [&](std::size_t p) {
    const std::size_t first = offsets[p], last = offsets[p + 1];
    std::vector<std::pair<Point_id, Edge_id>> row;
    row.reserve(last - first);
    for (std::size_t i = first; i < last; ++i)
      row.emplace_back(complex.adjacent_[i], complex.incident_[i]);
    std::sort(row.begin(), row.end());
    for (std::size_t i = first; i < last; ++i) {
      complex.adjacent_[i] = row[i - first].first;
      complex.incident_[i] = row[i - first].second;
    }
  });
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
