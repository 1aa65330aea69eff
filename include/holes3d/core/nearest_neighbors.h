// The scale pass (ALGORITHMS.md section 0): one kd-tree over the cloud and one k-nearest search
// per point, from which the average spacing, the size guard's estimate and the neighbourhood
// graph all come, so that none of them builds a tree or searches the cloud again.
#ifndef HOLES3D_CORE_NEAREST_NEIGHBORS_H
#define HOLES3D_CORE_NEAREST_NEIGHBORS_H

#include <holes3d/core/types.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace holes3d {

struct Neighborhood;
struct Neighborhood_options;

/// The scale pass over a cloud: its kd-tree, every point's nearest neighbours and the average
/// spacing, which the neighbourhood graph then uses up (build_neighborhood(Nearest_neighbors&&)).
class Nearest_neighbors
{
public:
  /// Builds the tree and finds, for every point, its nearest other points (at least k + 1 and
  /// 6, in (distance, id) order). Keeps a reference to `points`, which must outlive it. The
  /// result does not depend on `order`, only the time it takes.
  /// \throws std::invalid_argument if k == 0 or there are fewer than 2 points.
  Nearest_neighbors(const Point_coordinates& points, std::size_t k,
                    Execution execution = Execution::sequential,
                    Point_order order = Point_order::any);
  /// Takes over the other's tree and lists.
  Nearest_neighbors(Nearest_neighbors&&) noexcept;
  /// Takes over the other's tree and lists.
  Nearest_neighbors& operator=(Nearest_neighbors&&) noexcept;
  ~Nearest_neighbors();

  /// The cloud searched.
  const Point_coordinates& points() const { return *points_; }
  /// The k asked for (the rows of the graph hold min(k, n - 1)).
  std::size_t k() const { return k_; }
  /// The mean over points of the mean distance to the 6 nearest other points, the point itself
  /// counted as a seventh at distance 0: CGAL::compute_average_spacing's definition.
  double average_spacing() const { return average_spacing_; }
  /// Appends to `out` every point within `radius` of point p (p itself included), and perhaps
  /// a few just beyond: the tree's ball search, for callers that measure distances themselves.
  /// \throws std::logic_error once used up by build_neighborhood.
  void append_points_near(Point_id p, double radius, std::vector<Point_id>& out) const;

private:
  friend Neighborhood build_neighborhood(Nearest_neighbors&& nearest,
                                         const Neighborhood_options& options, Execution execution);
  struct Search;
  const Point_coordinates* points_;
  std::size_t k_;
  double average_spacing_ = 0;
  std::unique_ptr<Search> search_; // null once used up by build_neighborhood
};

/// build_neighborhood(points, options, execution) from the scale pass of the same points,
/// whose k must be options.k; the pass is used up (its memory freed).
/// \throws std::invalid_argument if options.k is not the pass's k, or as build_neighborhood.
Neighborhood build_neighborhood(Nearest_neighbors&& nearest, const Neighborhood_options& options,
                                Execution execution = Execution::sequential);

} // namespace holes3d

#endif // HOLES3D_CORE_NEAREST_NEIGHBORS_H
