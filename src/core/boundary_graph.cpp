// Kruskal's rule over the valid boundary edges with the thesis' loop-length condition: an edge
// inside a component closes a loop only when the loop is at least as long as an
// epsilon-circle, so the short cycles of noisy rims and interiors never close.
// DIFFERENCE: the thesis measures the tree path between the edge's ends; we measure the
// shortest path in the graph kept so far (tree and earlier loop edges). With tree paths only,
// two long loops closed side by side make a short cycle (their sum); with graph paths every
// cycle of the result has at least the minimum length, so a breadth-first search finds a rim,
// never a triangle beside it.
#include <holes3d/core/boundary_graph.h>

#include <holes3d/internal/clamped_index.h>
#include <holes3d/internal/disjoint_sets.h>
#include <holes3d/internal/vector_3.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <tuple>

namespace holes3d {

namespace {

constexpr double pi = 3.14159265358979323846;

using internal::distance;

using internal::Disjoint_sets;

/// The kept edges so far over local vertex ids, with a depth-limited search for the distance
/// between two vertices.
class Growing_graph
{
public:
  explicit Growing_graph(std::size_t n) : adjacent_(n), stamp_(n, 0), depth_(n, 0) {}

  void add(std::uint32_t a, std::uint32_t b)
  {
    adjacent_[a].push_back(b);
    adjacent_[b].push_back(a);
  }

  /// Whether a path from a to b has fewer than `limit` edges.
  bool closer_than(std::uint32_t a, std::uint32_t b, std::size_t limit)
  {
    ++search_;
    queue_.assign(1, a);
    stamp_[a] = search_;
    depth_[a] = 0;
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const std::uint32_t x = queue_[head];
      if (x == b)
        return true;
      if (depth_[x] + 1 >= limit)
        continue;
      for (std::uint32_t y : adjacent_[x])
        if (stamp_[y] != search_) {
          stamp_[y] = search_;
          depth_[y] = depth_[x] + 1;
          queue_.push_back(y);
        }
    }
    return false;
  }

private:
  std::vector<std::vector<std::uint32_t>> adjacent_;
  std::vector<std::size_t> stamp_;
  std::vector<std::size_t> depth_;
  std::vector<std::uint32_t> queue_;
  std::size_t search_ = 0;
};

void check_positive(double value, const char* name)
{
  if (!std::isfinite(value) || value <= 0)
    throw std::invalid_argument(std::string("build_boundary_graph: ") + name +
                                " must be finite and > 0, got " + std::to_string(value));
}

} // namespace

Boundary_graph::Boundary_graph(std::size_t number_of_points, std::vector<Boundary_edge> edges,
                               std::size_t minimum_loop_edges, double mean_edge_length)
    : edges_(std::move(edges)), offsets_(number_of_points + 1, 0), cyclic_(number_of_points, 0),
      minimum_loop_edges_(minimum_loop_edges), mean_edge_length_(mean_edge_length)
{
  for (const Boundary_edge& edge : edges_) {
    ++offsets_[edge.u + 1];
    ++offsets_[edge.v + 1];
  }
  for (std::size_t p = 0; p < number_of_points; ++p)
    offsets_[p + 1] += offsets_[p];
  targets_.resize(offsets_.back());
  std::vector<std::size_t> fill(offsets_.begin(), offsets_.end() - 1);
  for (const Boundary_edge& edge : edges_) {
    targets_[fill[edge.u]++] = edge.v;
    targets_[fill[edge.v]++] = edge.u;
  }
  for (std::size_t p = 0; p < number_of_points; ++p)
    std::sort(targets_.begin() + static_cast<std::ptrdiff_t>(offsets_[p]),
              targets_.begin() + static_cast<std::ptrdiff_t>(offsets_[p + 1]));
  // A component holds a cycle iff it has at least as many edges as vertices.
  Disjoint_sets<> components(number_of_points);
  for (const Boundary_edge& edge : edges_)
    components.unite(edge.u, edge.v);
  std::vector<std::size_t> edge_count(number_of_points, 0), vertex_count(number_of_points, 0);
  for (const Boundary_edge& edge : edges_)
    ++edge_count[components.find(edge.u)];
  for (std::size_t p = 0; p < number_of_points; ++p)
    if (degree(static_cast<Point_id>(p)) > 0)
      ++vertex_count[components.find(p)];
  for (std::size_t p = 0; p < number_of_points; ++p) {
    const std::size_t root = components.find(p);
    cyclic_[p] = degree(static_cast<Point_id>(p)) > 0 && edge_count[root] >= vertex_count[root];
  }
}

Boundary_graph build_boundary_graph(const Point_coordinates& points,
                                    const std::vector<Boundary_criteria>& criteria,
                                    const Boundary_candidates& candidates, double epsilon,
                                    const Boundary_graph_options& options)
{
  const std::size_t n = points.size();
  if (criteria.size() != n || candidates.is_candidate.size() != n)
    throw std::invalid_argument("build_boundary_graph: " + std::to_string(n) + " points, " +
                                std::to_string(criteria.size()) + " criteria, " +
                                std::to_string(candidates.is_candidate.size()) +
                                " candidate flags");
  check_positive(epsilon, "epsilon");
  check_positive(options.max_total_weight, "max_total_weight");
  check_positive(options.max_probability_weight, "max_probability_weight");
  check_positive(options.loop_length_factor, "loop_length_factor");

  // Valid edges: a boundary point to each of its max-angle vertices.
  std::vector<std::pair<Point_id, Point_id>> valid;
  for (Point_id p : candidates.ids)
    for (Point_id q : criteria[p].max_angle_vertices)
      if (q != p) {
        if (q >= n)
          throw std::invalid_argument("build_boundary_graph: max-angle vertex " +
                                      std::to_string(q) + " of point " + std::to_string(p) +
                                      " is not a point id");
        valid.emplace_back(std::min(p, q), std::max(p, q));
      }
  std::sort(valid.begin(), valid.end());
  valid.erase(std::unique(valid.begin(), valid.end()), valid.end());

  std::vector<Boundary_edge> eligible;
  double total_length = 0;
  for (const auto& [u, v] : valid) {
    const double length = distance(points[u], points[v]);
    const double radii = criteria[u].mean_distance + criteria[v].mean_distance;
    const double w_prob = 2 - criteria[u].probability - criteria[v].probability;
    const double w_density = length == 0 ? 0 : radii > 0 ? 2 * length / radii : 3;
    const double w_total = w_prob + w_density;
    if (w_total < options.max_total_weight && w_prob < options.max_probability_weight) {
      eligible.push_back({u, v, w_prob, w_total, false});
      total_length += length;
    }
  }
  const double mean_length = eligible.empty() ? 0 : total_length / double(eligible.size());
  // No loop has 2^32 edges (32-bit point ids): the clamp keeps a radius far beyond the edge
  // lengths (a far outlier) from overflowing the conversion.
  const double minimum_edges =
      mean_length > 0 ? std::ceil(options.loop_length_factor * 2 * pi * epsilon / mean_length) : 0;
  const std::size_t minimum_loop_edges =
      internal::clamped_index(minimum_edges, std::size_t(1) << 32);
  std::sort(eligible.begin(), eligible.end(), [](const Boundary_edge& a, const Boundary_edge& b) {
    return std::tie(a.total_weight, a.u, a.v) < std::tie(b.total_weight, b.u, b.v);
  });

  // Local ids for the vertices of eligible edges only: the forest touches no other point.
  std::vector<Point_id> vertices;
  for (const Boundary_edge& edge : eligible) {
    vertices.push_back(edge.u);
    vertices.push_back(edge.v);
  }
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  const auto local = [&vertices](Point_id p) {
    return static_cast<std::uint32_t>(std::lower_bound(vertices.begin(), vertices.end(), p) -
                                      vertices.begin());
  };
  Disjoint_sets<> components(vertices.size());
  Growing_graph kept_graph(vertices.size());
  std::vector<Boundary_edge> kept;
  for (Boundary_edge edge : eligible) {
    const std::uint32_t a = local(edge.u), b = local(edge.v);
    if (components.find(a) != components.find(b))
      components.unite(a, b);
    else if (!kept_graph.closer_than(a, b, minimum_loop_edges))
      edge.closes_cycle = true;
    else
      continue;
    kept_graph.add(a, b);
    kept.push_back(edge);
  }
  return Boundary_graph(n, std::move(kept), minimum_loop_edges, mean_length);
}

} // namespace holes3d
