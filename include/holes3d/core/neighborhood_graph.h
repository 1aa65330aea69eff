// The symmetric k-epsilon nearest-neighbour graph (ALGORITHMS.md section 1), stored once as CSR
// and read by every later stage.
#ifndef HOLES3D_CORE_NEIGHBORHOOD_GRAPH_H
#define HOLES3D_CORE_NEIGHBORHOOD_GRAPH_H

#include <holes3d/core/types.h>

#include <cstddef>
#include <vector>

namespace holes3d {

/// Undirected graph on point ids: row p lists the neighbours of p, sorted by id, without p.
/// Symmetric: q is in row p iff p is in row q.
class Neighborhood_graph
{
public:
  Neighborhood_graph() = default;
  /// \pre `offsets` has n+1 non-decreasing entries, offsets.front() == 0,
  ///      offsets.back() == neighbors.size(); each row sorted, symmetric.
  Neighborhood_graph(std::vector<std::size_t> offsets, std::vector<Point_id> neighbors);

  /// One row per point.
  std::size_t number_of_points() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  /// Each undirected edge counted once.
  std::size_t number_of_edges() const { return neighbors_.size() / 2; }
  /// Row p: the neighbours of p, ascending.
  Id_range<Point_id> neighbors(Point_id p) const
  {
    return {neighbors_.data() + offsets_[p], neighbors_.data() + offsets_[p + 1]};
  }
  /// The CSR row offsets (n + 1 of them).
  const std::vector<std::size_t>& offsets() const { return offsets_; }
  /// The CSR rows, one after the other.
  const std::vector<Point_id>& neighbor_ids() const { return neighbors_; }

private:
  std::vector<std::size_t> offsets_;
  std::vector<Point_id> neighbors_;
};

/// What the neighbourhood search measured on the way (ALGORITHMS.md section 0).
struct Neighborhood_scale
{
  /// Mean over points of the mean distance to the 6 nearest neighbours
  /// (the definition of CGAL::compute_average_spacing).
  double average_spacing = 0;
  /// The fixed radius used for N_epsilon.
  double epsilon = 0;
  /// The neighbour count used for N_k.
  std::size_t k = 0;
};

/// Options of the neighbourhood search. A radius of 0 means "epsilon_factor x average spacing".
/// k = 24, not ALGORITHMS.md's 12: on random sampling the boundary criteria are too noisy with
/// 12 neighbours (doc/design.md); every entry point shares this default.
struct Neighborhood_options
{
  std::size_t k = 24;          ///< the nearest neighbours every row holds
  double epsilon = 0;          ///< the radius (0: epsilon_factor x the average spacing)
  double epsilon_factor = 2.5; ///< the default radius in average spacings
};

/// What build_neighborhood gives.
struct Neighborhood
{
  Neighborhood_graph graph; ///< the symmetric k-epsilon-NN graph
  Neighborhood_scale scale; ///< the spacing, epsilon and k used
};

/// Builds the symmetric k-epsilon-NN graph with one CGAL kd-tree: N_k(p) = the k nearest other
/// points, N_epsilon(p) = the other points within epsilon (inclusive), kNN_eps = their union,
/// made symmetric. Ties in the k-th distance are broken by smaller id, so the result is a
/// function of the coordinates alone, whatever the thread count and `order`.
/// \throws std::invalid_argument if k == 0, epsilon < 0 or not finite, epsilon_factor <= 0,
///         or fewer than 2 points.
Neighborhood build_neighborhood(const Point_coordinates& points,
                                const Neighborhood_options& options = {},
                                Execution execution = Execution::sequential,
                                Point_order order = Point_order::any);

} // namespace holes3d

#endif // HOLES3D_CORE_NEIGHBORHOOD_GRAPH_H
