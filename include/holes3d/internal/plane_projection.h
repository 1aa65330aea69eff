// Planes through point sets and exact tests on their projections, shared by the core, the CLI
// and the tools: the least-squares plane with a canonical frame, the half-open ray-crossing
// rule, and an even-odd polygon decided by CGAL's exact predicates (Epick).
#ifndef HOLES3D_INTERNAL_PLANE_PROJECTION_H
#define HOLES3D_INTERNAL_PLANE_PROJECTION_H

#include <holes3d/core/types.h>

#include <holes3d/internal/clamped_index.h>
#include <holes3d/internal/vector_3.h>

#include <CGAL/Eigen_diagonalize_traits.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/linear_least_squares_fitting_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace holes3d::internal {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_2 = Kernel::Point_2;
using Point_3 = Kernel::Point_3;
/// The least-squares plane of a point set with an orthonormal frame (e1, e2, normal).
struct Plane_frame
{
  Vector_3 origin;
  Vector_3 normal;
  Vector_3 e1;
  Vector_3 e2;

  Point_2 project(const std::array<double, 3>& p) const
  {
    const Vector_3 d = {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
    return Point_2(dot(d, e1), dot(d, e2));
  }
  std::array<double, 3> lift(const Point_2& q) const
  {
    return {origin[0] + q.x() * e1[0] + q.y() * e2[0], origin[1] + q.x() * e1[1] + q.y() * e2[1],
            origin[2] + q.x() * e1[2] + q.y() * e2[2]};
  }
};

inline Plane_frame fit_plane(const Point_coordinates& points, const std::vector<Point_id>& loop)
{
  std::vector<Point_3> loop_points;
  loop_points.reserve(loop.size());
  for (Point_id p : loop)
    loop_points.emplace_back(points[p][0], points[p][1], points[p][2]);
  Kernel::Plane_3 plane;
  Point_3 centroid;
  CGAL::linear_least_squares_fitting_3(loop_points.begin(), loop_points.end(), plane, centroid,
                                       CGAL::Dimension_tag<0>(), Kernel(),
                                       CGAL::Eigen_diagonalize_traits<double, 3>());
  const Kernel::Vector_3 n = plane.orthogonal_vector();
  Plane_frame frame;
  frame.origin = {centroid.x(), centroid.y(), centroid.z()};
  frame.normal = normalized({n.x(), n.y(), n.z()});
  // A canonical sign and in-plane axes, so the frame is a function of the plane alone.
  std::size_t largest = 0, smallest = 0;
  for (std::size_t i = 1; i < 3; ++i) {
    if (std::abs(frame.normal[i]) > std::abs(frame.normal[largest]))
      largest = i;
    if (std::abs(frame.normal[i]) < std::abs(frame.normal[smallest]))
      smallest = i;
  }
  if (frame.normal[largest] < 0)
    frame.normal = {-frame.normal[0], -frame.normal[1], -frame.normal[2]};
  Vector_3 axis = {0, 0, 0};
  axis[smallest] = 1;
  frame.e1 = normalized(cross(frame.normal, axis));
  frame.e2 = cross(frame.normal, frame.e1);
  return frame;
}

/// Whether segment ab crosses the ray from c towards +x, by the half-open rule: exactly one
/// endpoint strictly above c, and c strictly left of the segment directed upwards. Every closed
/// chain not passing through c crosses an odd number of times iff it winds around c an odd
/// number of times.
inline bool crosses_ray(const Point_2& a, const Point_2& b, const Point_2& c)
{
  const bool a_above = a.y() > c.y();
  if (a_above == (b.y() > c.y()))
    return false;
  return a_above ? CGAL::orientation(b, a, c) == CGAL::LEFT_TURN
                 : CGAL::orientation(a, b, c) == CGAL::LEFT_TURN;
}

/// A closed polygon, possibly self-intersecting, with its edges bucketed into horizontal slabs
/// so a query only tests the edges spanning its ordinate.
class Polygon_2
{
public:
  explicit Polygon_2(std::vector<Point_2> vertices) : vertices_(std::move(vertices))
  {
    const auto [x_min, x_max] =
        std::minmax_element(vertices_.begin(), vertices_.end(),
                            [](const Point_2& a, const Point_2& b) { return a.x() < b.x(); });
    const auto [y_min, y_max] =
        std::minmax_element(vertices_.begin(), vertices_.end(),
                            [](const Point_2& a, const Point_2& b) { return a.y() < b.y(); });
    x_min_ = x_min->x();
    x_max_ = x_max->x();
    y_min_ = y_min->y();
    y_max_ = y_max->y();
    const std::size_t m = vertices_.size();
    slabs_ = m;
    scale_ = y_max_ > y_min_ ? static_cast<double>(slabs_) / (y_max_ - y_min_) : 0;
    offsets_.assign(slabs_ + 1, 0);
    for (std::size_t pass = 0; pass < 2; ++pass) {
      std::vector<std::size_t> fill(offsets_.begin(), offsets_.end() - 1);
      for (std::size_t i = 0; i < m; ++i) {
        const Point_2& a = vertices_[i];
        const Point_2& b = vertices_[i + 1 == m ? 0 : i + 1];
        const std::size_t first = slab(std::min(a.y(), b.y()));
        const std::size_t last = slab(std::max(a.y(), b.y()));
        for (std::size_t s = first; s <= last; ++s) {
          if (pass == 0)
            ++offsets_[s + 1];
          else
            edges_[fill[s]++] = static_cast<std::uint32_t>(i);
        }
      }
      if (pass == 0) {
        for (std::size_t s = 0; s < slabs_; ++s)
          offsets_[s + 1] += offsets_[s];
        edges_.resize(offsets_[slabs_]);
      }
    }
  }

  double x_min() const { return x_min_; }
  double x_max() const { return x_max_; }
  double y_min() const { return y_min_; }
  double y_max() const { return y_max_; }
  const std::vector<Point_2>& vertices() const { return vertices_; }

  bool in_box(const Point_2& p) const
  {
    return p.x() >= x_min_ && p.x() <= x_max_ && p.y() >= y_min_ && p.y() <= y_max_;
  }

  /// Even-odd rule: an odd number of edges crosses the ray from p towards +x.
  bool has_odd_crossings(const Point_2& p) const
  {
    if (!in_box(p))
      return false;
    bool odd = false;
    for_each_edge_near(
        p.y(), [&](const Point_2& a, const Point_2& b) { odd = odd != crosses_ray(a, b, p); });
    return odd;
  }

  /// The closed polygon: odd crossings, or on an edge.
  bool contains(const Point_2& p) const
  {
    if (!in_box(p))
      return false;
    bool odd = false, on_edge = false;
    for_each_edge_near(p.y(), [&](const Point_2& a, const Point_2& b) {
      odd = odd != crosses_ray(a, b, p);
      on_edge = on_edge || (std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
                            std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y()) &&
                            CGAL::orientation(a, b, p) == CGAL::COLLINEAR);
    });
    return odd || on_edge;
  }

private:
  // Monotone in y, so an edge spanning y is registered in the slab of y.
  std::size_t slab(double y) const { return clamped_index((y - y_min_) * scale_, slabs_ - 1); }

  template <class Function>
  void for_each_edge_near(double y, Function f) const
  {
    const std::size_t s = slab(y);
    const std::size_t m = vertices_.size();
    for (std::size_t k = offsets_[s]; k < offsets_[s + 1]; ++k) {
      const std::size_t i = edges_[k];
      f(vertices_[i], vertices_[i + 1 == m ? 0 : i + 1]); // no division: queries are hot
    }
  }

  std::vector<Point_2> vertices_;
  double x_min_, x_max_, y_min_, y_max_;
  std::size_t slabs_;
  double scale_;
  std::vector<std::size_t> offsets_;
  std::vector<std::uint32_t> edges_;
};

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_PLANE_PROJECTION_H
