// Arithmetic on coordinate triples, and pi: shared by the core, the CLI and the tools.
#ifndef HOLES3D_INTERNAL_VECTOR_3_H
#define HOLES3D_INTERNAL_VECTOR_3_H

#include <array>
#include <cmath>

namespace holes3d::internal {

constexpr double pi = 3.14159265358979323846;

using Vector_3 = std::array<double, 3>;

inline double dot(const Vector_3& a, const Vector_3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

inline Vector_3 cross(const Vector_3& a, const Vector_3& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

inline double squared_distance(const Vector_3& a, const Vector_3& b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

inline double distance(const Vector_3& a, const Vector_3& b)
{
  return std::sqrt(squared_distance(a, b));
}

inline Vector_3 normalized(const Vector_3& a)
{
  const double length = std::sqrt(dot(a, a));
  return {a[0] / length, a[1] / length, a[2] / length};
}

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_VECTOR_3_H
