// The boundary graph: weighted edges from boundary points to their max-angle vertices, joined
// by Kruskal's rule with the loop-length condition (ALGORITHMS.md section 4, thesis "Boundary
// Loop Extraction").
#ifndef HOLES3D_CORE_BOUNDARY_GRAPH_H
#define HOLES3D_CORE_BOUNDARY_GRAPH_H

#include <holes3d/core/boundary_criteria.h>
#include <holes3d/core/types.h>

#include <array>
#include <cstddef>
#include <vector>

namespace holes3d {

/// The thresholds of the boundary graph (ALGORITHMS.md section 4).
struct Boundary_graph_options
{
  /// An edge is eligible iff w_total < max_total_weight and w_prob < max_probability_weight
  /// (the thesis' 3 and 1.1).
  double max_total_weight = 3;
  /// See max_total_weight.
  double max_probability_weight = 1.1;
  /// An edge closing a cycle is kept only when the shortest path between its ends in the graph
  /// kept so far has at least loop_length_factor x 2 pi epsilon / d edges (d = mean eligible edge
  /// length): 1 is the thesis' rule, loops at least as long as a circle of radius epsilon.
  double loop_length_factor = 1;
};

/// One kept edge, u < v, with its weights.
struct Boundary_edge
{
  Point_id u; ///< the smaller end
  Point_id v; ///< the larger end
  /// w_prob = 2 - Pi(u) - Pi(v).
  double probability_weight;
  /// w_total = w_prob + w_density, w_density = 2 |u - v| / (r_u + r_v).
  double total_weight;
  /// True when the edge joined two vertices already connected (it closes a loop).
  bool closes_cycle;
};

/// The kept edges as an undirected graph over all point ids (most points have no edge).
class Boundary_graph
{
public:
  Boundary_graph() = default;
  /// The graph of `edges` (as build_boundary_graph keeps them) over `number_of_points` ids.
  Boundary_graph(std::size_t number_of_points, std::vector<Boundary_edge> edges,
                 std::size_t minimum_loop_edges, double mean_edge_length);

  /// Every point id is a vertex, most without an edge.
  std::size_t number_of_points() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  /// In the order Kruskal's rule kept them (ascending w_total, ties by (u, v)).
  const std::vector<Boundary_edge>& edges() const { return edges_; }
  /// Neighbours of p, ascending.
  Id_range<Point_id> neighbors(Point_id p) const
  {
    return {targets_.data() + offsets_[p], targets_.data() + offsets_[p + 1]};
  }
  /// The number of kept edges at p.
  std::size_t degree(Point_id p) const { return offsets_[p + 1] - offsets_[p]; }
  /// Whether the connected component of p holds a cycle (some kept edge closes one).
  bool on_cyclic_component(Point_id p) const { return cyclic_[p] != 0; }
  /// The loop-length rule's minimum: ceil(loop_length_factor x 2 pi epsilon / d).
  std::size_t minimum_loop_edges() const { return minimum_loop_edges_; }
  /// d, the mean length of the eligible edges.
  double mean_edge_length() const { return mean_edge_length_; }

private:
  std::vector<Boundary_edge> edges_;
  std::vector<std::size_t> offsets_;
  std::vector<Point_id> targets_;
  std::vector<char> cyclic_;
  std::size_t minimum_loop_edges_ = 0;
  double mean_edge_length_ = 0;
};

/// Valid edges (p, n1), (p, n2) for every boundary point p and its max-angle vertices n1, n2
/// (loops p = n skipped, duplicates merged), the eligible ones in ascending w_total (ties by
/// (u, v)): an edge joining two components is kept; one inside a component only when the
/// shortest path between its ends in the edges kept before has at least minimum_loop_edges()
/// edges, so every cycle of the result has more.
/// \throws std::invalid_argument if the sizes of points, criteria and candidates differ,
///         epsilon is not finite and > 0, or an option is not finite and > 0.
Boundary_graph build_boundary_graph(const Point_coordinates& points,
                                    const std::vector<Boundary_criteria>& criteria,
                                    const Boundary_candidates& candidates, double epsilon,
                                    const Boundary_graph_options& options = {});

} // namespace holes3d

#endif // HOLES3D_CORE_BOUNDARY_GRAPH_H
