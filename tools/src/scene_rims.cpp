#include "scene_rims.h"

#include <holes3d/internal/vector_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <unordered_map>
#include <utility>

namespace holes3d::tools::scenes {

namespace {

using internal::squared_distance;
using internal::Vector_3;

/// Integer cells of side `cell` over a set of points, for neighbour queries: the point ids
/// sorted by cell, and per non-empty cell its range (compact for millions of points).
class Cell_grid
{
public:
  Cell_grid(const Point_coordinates& points, double cell) : cell_(cell)
  {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      keyed[i] = {key(coordinates(points[i])), static_cast<std::uint32_t>(i)};
    std::sort(keyed.begin(), keyed.end());
    order_.resize(keyed.size());
    ranges_.reserve(keyed.size() / 2);
    for (std::size_t i = 0; i < keyed.size();) {
      std::size_t end = i;
      for (; end < keyed.size() && keyed[end].first == keyed[i].first; ++end)
        order_[end] = keyed[end].second;
      ranges_.emplace(keyed[i].first, std::make_pair(i, end));
      cells_.push_back({i, end});
      i = end;
    }
  }

  /// Calls visit(first, last) with the range of ids() of every non-empty cell within `ring`
  /// cells of p's.
  template <class Visit>
  void visit_near_cells(const Vector_3& p, int ring, Visit visit) const
  {
    const std::array<std::int64_t, 3> c = coordinates(p);
    for (std::int64_t dx = -ring; dx <= ring; ++dx)
      for (std::int64_t dy = -ring; dy <= ring; ++dy)
        for (std::int64_t dz = -ring; dz <= ring; ++dz) {
          const auto found = ranges_.find(key({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (found != ranges_.end())
            visit(found->second.first, found->second.second);
        }
  }

  /// Calls visit(index) for every point in the cells within `ring` cells of p's.
  template <class Visit>
  void visit_near(const Vector_3& p, int ring, Visit visit) const
  {
    visit_near_cells(p, ring, [&](std::size_t first, std::size_t last) {
      for (std::size_t k = first; k < last; ++k)
        visit(order_[k]);
    });
  }

  /// The non-empty cells as ranges of `ids()`.
  const std::vector<std::pair<std::size_t, std::size_t>>& cells() const { return cells_; }
  const std::vector<std::uint32_t>& ids() const { return order_; }
  double cell() const { return cell_; }

private:
  std::array<std::int64_t, 3> coordinates(const Vector_3& p) const
  {
    return {static_cast<std::int64_t>(std::floor(p[0] / cell_)),
            static_cast<std::int64_t>(std::floor(p[1] / cell_)),
            static_cast<std::int64_t>(std::floor(p[2] / cell_))};
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& c)
  {
    // 21 bits per coordinate: the scenes span a few units, cells are >= 1e-5.
    const auto part = [](std::int64_t v) {
      return static_cast<std::uint64_t>(v + (1 << 20)) & 0x1fffffULL;
    };
    return (part(c[0]) << 42) | (part(c[1]) << 21) | part(c[2]);
  }
  double cell_;
  std::vector<std::uint32_t> order_;
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t>> ranges_;
  std::vector<std::pair<std::size_t, std::size_t>> cells_;
};

} // namespace

std::vector<std::int64_t> nearest_curves(const Point_coordinates& points,
                                         const std::vector<Point_coordinates>& curves, double band)
{
  std::vector<std::int64_t> nearest(points.size(), -1);
  if (std::all_of(curves.begin(), curves.end(),
                  [](const Point_coordinates& curve) { return curve.empty(); }))
    return nearest;
  // From the curves' side (far fewer samples near a rim than points): cells of the band hold
  // every pair within it in neighbouring cells.
  const Cell_grid grid(points, band);
  std::vector<double> best(points.size(), band * band);
  for (std::size_t h = 0; h < curves.size(); ++h) {
    const auto curve = static_cast<std::int64_t>(h);
    for (const Vector_3& c : curves[h])
      grid.visit_near(c, 1, [&](std::size_t i) {
        const double d = squared_distance(points[i], c);
        if (d <= best[i]) {
          // Ties go to the lower curve: the result does not depend on the visiting order.
          if (d < best[i] || nearest[i] < 0 || curve < nearest[i])
            nearest[i] = curve;
          best[i] = d;
        }
      });
  }
  return nearest;
}

double median_nearest_distance(const Point_coordinates& points, double cell)
{
  const Cell_grid grid(points, cell);
  // The points in cell order, so that a cell's neighbours are near in memory.
  Point_coordinates sorted(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    sorted[k] = points[grid.ids()[k]];
  std::vector<double> nearest(points.size(), std::numeric_limits<double>::infinity());
  std::vector<std::pair<std::size_t, std::size_t>> neighbours;
  for (const auto& [begin, end] : grid.cells()) {
    // The 27 cells about this one hold every point within `cell` of its points.
    neighbours.clear();
    grid.visit_near_cells(sorted[begin], 1, [&](std::size_t first, std::size_t last) {
      neighbours.emplace_back(first, last);
    });
    for (std::size_t k = begin; k < end; ++k) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [first, last] : neighbours)
        for (std::size_t j = first; j < last; ++j)
          if (j != k)
            best = std::min(best, squared_distance(sorted[k], sorted[j]));
      // Farther: grow the ring until it holds every point as near as the best.
      for (int ring = 2; best > ((ring - 1) * cell) * ((ring - 1) * cell); ++ring)
        grid.visit_near_cells(sorted[k], ring, [&](std::size_t first, std::size_t last) {
          for (std::size_t j = first; j < last; ++j)
            if (j != k)
              best = std::min(best, squared_distance(sorted[k], sorted[j]));
        });
      nearest[k] = best;
    }
  }
  for (double& d : nearest)
    d = std::sqrt(d);
  const std::size_t middle = nearest.size() / 2;
  std::nth_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(middle),
                   nearest.end());
  const double upper = nearest[middle];
  if (nearest.size() % 2 == 1)
    return upper;
  const double lower =
      *std::max_element(nearest.begin(), nearest.begin() + static_cast<std::ptrdiff_t>(middle));
  return (lower + upper) / 2;
}

} // namespace holes3d::tools::scenes
