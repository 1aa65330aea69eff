// Vector arithmetic, frames and rigid poses for the scene generator.
#ifndef HOLES3D_TOOLS_SCENE_GEOMETRY_H
#define HOLES3D_TOOLS_SCENE_GEOMETRY_H

#include "scene_random.h"

#include <holes3d/internal/vector_3.h>

#include <cmath>
#include <utility>

namespace holes3d::tools::scenes {

using internal::cross;
using internal::dot;
using internal::normalized;
using internal::squared_distance;
using internal::Vector_3;

inline Vector_3 operator+(const Vector_3& a, const Vector_3& b)
{
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

inline Vector_3 operator-(const Vector_3& a, const Vector_3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

inline Vector_3 operator*(double s, const Vector_3& a)
{
  return {s * a[0], s * a[1], s * a[2]};
}

inline double degrees(double angle)
{
  return angle * pi / 180;
}

/// Two unit vectors completing `axis` to an orthonormal frame.
inline std::pair<Vector_3, Vector_3> frame(const Vector_3& axis)
{
  const Vector_3 helper = std::abs(axis[0]) < 0.9 ? Vector_3{1, 0, 0} : Vector_3{0, 1, 0};
  const Vector_3 e1 = normalized(cross(axis, helper));
  return {e1, cross(axis, e1)};
}

/// A rotation (orthonormal columns x, y, z) followed by a translation: places an object built
/// in its own frame in a general pose.
struct Pose
{
  Vector_3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  Vector_3 origin{0, 0, 0};

  Vector_3 direction(const Vector_3& v) const { return v[0] * x + v[1] * y + v[2] * z; }
  Vector_3 point(const Vector_3& p) const { return origin + direction(p); }
  /// The inverses: coordinates in the object's own frame.
  Vector_3 local_direction(const Vector_3& v) const { return {dot(v, x), dot(v, y), dot(v, z)}; }
  Vector_3 local_point(const Vector_3& p) const { return local_direction(p - origin); }
};

/// The pose whose z axis is `axis` (its x axis completing the frame), at `origin`.
inline Pose pose_along(const Vector_3& axis, const Vector_3& origin)
{
  const Vector_3 z = normalized(axis);
  const auto [x, y] = frame(z);
  return {x, y, z, origin};
}

} // namespace holes3d::tools::scenes

#endif // HOLES3D_TOOLS_SCENE_GEOMETRY_H
