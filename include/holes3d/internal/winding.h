// How many times a closed polygon turns around a line: used to tell whether a loop goes around a
// hole (the detection, the ground truth's axis-only holes, the scorer's winding match).
#ifndef HOLES3D_INTERNAL_WINDING_H
#define HOLES3D_INTERNAL_WINDING_H

#include <holes3d/internal/vector_3.h>

#include <cmath>
#include <cstddef>

namespace holes3d::internal {

/// The winding number of the closed polygon position(0), ..., position(m - 1) around the line
/// through `origin` along the unit vector `axis`: the signed angles between consecutive offsets
/// from the line (their components orthogonal to it), summed and divided by 2 pi. A vertex on
/// the line contributes no angle.
template <class PositionAt>
double turns_around_axis(std::size_t m, PositionAt position, const Vector_3& origin,
                         const Vector_3& axis)
{
  const auto radial = [&](std::size_t i) {
    const Vector_3& p = position(i);
    const Vector_3 d = {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
    const double along = dot(d, axis);
    return Vector_3{d[0] - along * axis[0], d[1] - along * axis[1], d[2] - along * axis[2]};
  };
  double turned = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Vector_3 a = radial(i);
    const Vector_3 b = radial((i + 1) % m);
    turned += std::atan2(dot(cross(a, b), axis), dot(a, b));
  }
  return turned / (2 * pi);
}

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_WINDING_H
