// The order the pipeline runs on: the cloud's points along a Hilbert curve, so that a point's
// neighbours lie near it in memory. Scans come shuffled or in scan lines; on a shuffled cloud
// nearly every neighbour a stage visits is a cache miss (a 1M-point uniform plane: detect 16.8 s
// in file order, 13.7 s in Hilbert order). Results are given back in the caller's ids.
#ifndef HOLES3D_CORE_SPATIAL_ORDER_H
#define HOLES3D_CORE_SPATIAL_ORDER_H

#include <holes3d/core/types.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <vector>

namespace holes3d {

/// A permutation of a cloud's points: position i of the order holds the caller's point
/// original(i).
class Spatial_order
{
public:
  /// The points along a Hilbert curve (CGAL::hilbert_sort, middle policy), the same for any
  /// order of the same points (coincident points by their ids) and any `execution`.
  /// \throws std::invalid_argument for a coordinate that is NaN or infinite, or more points
  ///         than 32-bit ids name.
  explicit Spatial_order(const Point_coordinates& points,
                         Execution execution = Execution::sequential);

  /// The number of points.
  std::size_t size() const { return original_.size(); }
  /// The caller's id of the point at `position`.
  Point_id original(Point_id position) const { return original_[position]; }
  /// The edge between the points at positions u and v, in the caller's ids, the smaller first.
  std::array<Point_id, 2> original_edge(Point_id u, Point_id v) const
  {
    return {std::min(original_[u], original_[v]), std::max(original_[u], original_[v])};
  }

  /// Per-point values of the caller's points, arranged in the order.
  /// \pre values.size() == size().
  template <class T>
  std::vector<T> arrange(const std::vector<T>& values) const
  {
    std::vector<T> arranged;
    arranged.reserve(values.size());
    for (Point_id i : original_)
      arranged.push_back(values[i]);
    return arranged;
  }

  /// Per-point values in the order, given back in the caller's ids. \pre values.size() == size().
  template <class T>
  std::vector<T> restore(const std::vector<T>& values) const
  {
    std::vector<T> restored(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      restored[original_[i]] = values[i];
    return restored;
  }

  /// Point ids of the order renamed as the caller's, in place.
  void rename(std::vector<Point_id>& ids) const
  {
    for (Point_id& p : ids)
      p = original_[p];
  }

private:
  std::vector<Point_id> original_;
};

} // namespace holes3d

#endif // HOLES3D_CORE_SPATIAL_ORDER_H
