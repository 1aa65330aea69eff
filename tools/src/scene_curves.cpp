#include "scene_curves.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace holes3d::tools::scenes {

Point_coordinates parametric_curve(const std::function<Vector_3(double)>& f, double t0, double t1,
                                   double step)
{
  double length = 0;
  for (int i = 0; i < 1000; ++i)
    length += std::sqrt(
        squared_distance(f(t0 + (t1 - t0) * i / 1000.0), f(t0 + (t1 - t0) * (i + 1) / 1000.0)));
  const std::size_t pieces =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(1.01 * length / step)));
  Point_coordinates curve;
  curve.reserve(pieces + 1);
  for (std::size_t i = 0; i <= pieces; ++i)
    curve.push_back(f(t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(pieces)));
  return curve;
}

namespace {

/// Appends f on (a, b], fa = f(a) already appended, halving until chords are below `step`.
void refine(const std::function<Vector_3(double)>& f, double a, double b, const Vector_3& fa,
            const Vector_3& fb, double step, int depth, Point_coordinates& curve)
{
  if (depth < 20 && squared_distance(fa, fb) > step * step) {
    const double middle = (a + b) / 2;
    const Vector_3 fm = f(middle);
    refine(f, a, middle, fa, fm, step, depth + 1, curve);
    refine(f, middle, b, fm, fb, step, depth + 1, curve);
    return;
  }
  curve.push_back(fb);
}

} // namespace

Point_coordinates adaptive_curve(const std::function<Vector_3(double)>& f, double t0, double t1,
                                 double step)
{
  Point_coordinates curve{f(t0)};
  for (int i = 0; i < 1000; ++i) {
    const double a = t0 + (t1 - t0) * i / 1000.0, b = t0 + (t1 - t0) * (i + 1) / 1000.0;
    refine(f, a, b, curve.back(), f(b), step, 0, curve);
  }
  return curve;
}

Point_coordinates circle_curve(const Vector_3& center, const Vector_3& axis, double radius,
                               double step)
{
  const std::pair<Vector_3, Vector_3> e = frame(axis);
  const Vector_3 e1 = e.first, e2 = e.second;
  Point_coordinates curve = parametric_curve(
      [&](double t) { return center + (radius * std::cos(t)) * e1 + (radius * std::sin(t)) * e2; },
      0, 2 * pi, step);
  curve.pop_back(); // the closing point repeats the first
  return curve;
}

Point_coordinates polygon_curve(const std::vector<Vector_3>& corners, double step)
{
  Point_coordinates curve;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vector_3 a = corners[i], b = corners[(i + 1) % corners.size()];
    Point_coordinates side =
        parametric_curve([&](double t) { return (1 - t) * a + t * b; }, 0, 1, step);
    curve.insert(curve.end(), side.begin(), side.end() - 1);
  }
  return curve;
}

void append(Point_coordinates& curve, const Point_coordinates& piece)
{
  curve.insert(curve.end(), piece.begin(), piece.end());
}

} // namespace holes3d::tools::scenes
