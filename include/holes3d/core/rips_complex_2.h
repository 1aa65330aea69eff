// The Vietoris-Rips 2-skeleton at scale epsilon with the length-ordered filtration
// (ALGORITHMS.md section 3.1).
#ifndef HOLES3D_CORE_RIPS_COMPLEX_2_H
#define HOLES3D_CORE_RIPS_COMPLEX_2_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/types.h>
#include <holes3d/internal/uninitialized_vector.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <vector>

namespace holes3d {

/// An edge {u, v}, u < v, of length at most epsilon.
struct Rips_edge
{
  Point_id u;    ///< the smaller end
  Point_id v;    ///< the larger end
  double length; ///< |u - v|
};

/// A triangle named by its longest edge in filtration order and the vertex opposite it.
/// Triangles are ordered by (max_edge, apex): by their longest edge, ties by the third vertex,
/// which is the lexicographic order of their sorted vertex triples.
struct Triangle_key
{
  Edge_id max_edge; ///< the longest edge (the youngest in filtration order)
  Point_id apex;    ///< the vertex opposite it

  /// The filtration order of triangles.
  friend bool operator<(const Triangle_key& a, const Triangle_key& b)
  {
    return a.max_edge != b.max_edge ? a.max_edge < b.max_edge : a.apex < b.apex;
  }
  /// The same triangle.
  friend bool operator==(const Triangle_key& a, const Triangle_key& b)
  {
    return a.max_edge == b.max_edge && a.apex == b.apex;
  }
  /// Another triangle.
  friend bool operator!=(const Triangle_key& a, const Triangle_key& b) { return !(a == b); }
};

/// A triangle with its three edges, youngest first: edges[0] == key.max_edge.
struct Rips_triangle
{
  Triangle_key key;             ///< its name and place in the filtration
  std::array<Edge_id, 3> edges; ///< youngest first
};

/// Vertices are the points; edges are the pairs at distance <= epsilon, numbered in filtration
/// order (length, then u, then v); triangles are the 3-cliques, never stored: they are
/// enumerated from their longest edge on demand, which keeps memory linear in the edges.
class Rips_complex_2
{
public:
  Rips_complex_2() = default;

  /// The radius.
  double epsilon() const { return epsilon_; }
  /// The points.
  std::size_t number_of_vertices() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  /// The pairs within epsilon.
  std::size_t number_of_edges() const { return edges_.size(); }
  /// Edges in filtration order: edges()[e] is edge e.
  const internal::Uninitialized_vector<Rips_edge>& edges() const { return edges_; }

  /// The neighbours of p in the complex, sorted by id, and the ids of the connecting edges.
  Id_range<Point_id> neighbors(Point_id p) const
  {
    return {adjacent_.data() + offsets_[p], adjacent_.data() + offsets_[p + 1]};
  }
  /// The ids of the edges to neighbors(p), in the same order.
  Id_range<Edge_id> incident_edges(Point_id p) const
  {
    return {incident_.data() + offsets_[p], incident_.data() + offsets_[p + 1]};
  }
  /// The edge {u, v} if it is in the complex.
  std::optional<Edge_id> find_edge(Point_id u, Point_id v) const;

  /// Calls f(w, uw, vw) for each common neighbour w of u and v, in increasing w order, with
  /// the ids of the edges {u, w} and {v, w}.
  template <class Function>
  void for_each_common_neighbor(Point_id u, Point_id v, Function f) const;
  /// Calls f(apex) for each triangle whose longest edge is e, in increasing apex order.
  template <class Function>
  void for_each_triangle_with_max_edge(Edge_id e, Function f) const;
  /// Calls f(Triangle_key) for each triangle that contains edge e (its coboundary), in
  /// increasing order of the vertex opposite e.
  template <class Function>
  void for_each_coface(Edge_id e, Function f) const;

  /// The three edges of a triangle, youngest first.
  Rips_triangle triangle(const Triangle_key& key) const;

  /// Number of triangles (enumerates them all).
  std::size_t count_triangles(Execution execution = Execution::sequential) const;
  /// All triangles in filtration order; memory grows with the triangle count, so this is for
  /// the plain reduction and for tests on small complexes.
  std::vector<Rips_triangle> triangles_in_filtration_order() const;

  friend Rips_complex_2 build_rips_complex_2(const Point_coordinates&, const Neighborhood_graph&,
                                             double, Execution);

private:
  double epsilon_ = 0;
  internal::Uninitialized_vector<Rips_edge> edges_;
  std::vector<std::size_t> offsets_;
  internal::Uninitialized_vector<Point_id> adjacent_;
  internal::Uninitialized_vector<Edge_id> incident_;
};

/// The Rips 2-skeleton at `epsilon`: the edges of `graph` not longer than epsilon.
/// `graph` must contain every pair at distance <= epsilon (the k-epsilon-NN graph built with
/// the same or a larger radius does).
/// \throws std::invalid_argument if epsilon is not positive and finite or sizes disagree.
Rips_complex_2 build_rips_complex_2(const Point_coordinates& points,
                                    const Neighborhood_graph& graph, double epsilon,
                                    Execution execution = Execution::sequential);

// ---------------------------------------------------------------- inline definitions

template <class Function>
void Rips_complex_2::for_each_common_neighbor(Point_id u, Point_id v, Function f) const
{
  const Point_id* a = adjacent_.data() + offsets_[u];
  const Point_id* b = adjacent_.data() + offsets_[v];
  const Edge_id* a_edge = incident_.data() + offsets_[u];
  const Edge_id* b_edge = incident_.data() + offsets_[v];
  const std::size_t a_size = offsets_[u + 1] - offsets_[u], b_size = offsets_[v + 1] - offsets_[v];
  std::size_t i = 0, j = 0;
  while (i < a_size && j < b_size) {
    const Point_id x = a[i], y = b[j];
    if (x == y)
      f(x, a_edge[i], b_edge[j]);
    // Branch-free advance: the order of x and y is unpredictable.
    i += (x <= y);
    j += (y <= x);
  }
}

template <class Function>
void Rips_complex_2::for_each_triangle_with_max_edge(Edge_id e, Function f) const
{
  // A common neighbour w closes a triangle whose longest edge is e iff both other edges are
  // older than e.
  for_each_common_neighbor(edges_[e].u, edges_[e].v, [&](Point_id w, Edge_id uw, Edge_id vw) {
    if (uw < e && vw < e)
      f(w);
  });
}

template <class Function>
void Rips_complex_2::for_each_coface(Edge_id e, Function f) const
{
  const Rips_edge& edge = edges_[e];
  // The apex is the vertex off the longest edge: w if that is e, else the endpoint of e that
  // the longest edge {u, w} or {v, w} misses. No edge needs to be read for it.
  for_each_common_neighbor(edge.u, edge.v, [&](Point_id w, Edge_id uw, Edge_id vw) {
    if (e > uw && e > vw)
      f(Triangle_key{e, w});
    else if (uw > vw)
      f(Triangle_key{uw, edge.v});
    else
      f(Triangle_key{vw, edge.u});
  });
}

} // namespace holes3d

#endif // HOLES3D_CORE_RIPS_COMPLEX_2_H
