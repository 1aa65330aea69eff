// Geometry of loops of point ids, shared by the loop tests.
#ifndef HOLES3D_TEST_SUPPORT_LOOP_GEOMETRY_H
#define HOLES3D_TEST_SUPPORT_LOOP_GEOMETRY_H

#include "clouds.h"

#include <holes3d/core/types.h>

#include <cmath>
#include <vector>

namespace holes3d::test {

/// Winding number of the xy-projection of a closed loop around (x, y).
inline int winding_number(const Point_coordinates& points, const std::vector<Point_id>& loop,
                          double x, double y)
{
  double angle = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto& a = points[loop[i]];
    const auto& b = points[loop[(i + 1) % loop.size()]];
    angle += std::atan2((a[0] - x) * (b[1] - y) - (a[1] - y) * (b[0] - x),
                        (a[0] - x) * (b[0] - x) + (a[1] - y) * (b[1] - y));
  }
  return static_cast<int>(std::lround(angle / (2 * pi)));
}

} // namespace holes3d::test

#endif // HOLES3D_TEST_SUPPORT_LOOP_GEOMETRY_H
