#include <holes3d/core/normals.h>

#include "parallel_for.h"
#include <holes3d/internal/vector_3.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace holes3d {

namespace {

using internal::cross;
using internal::Vector_3;

double norm(const Vector_3& a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

Vector_3 scaled(const Vector_3& a, double s)
{
  return {a[0] * s, a[1] * s, a[2] * s};
}

Vector_3 pca_normal(const Point_coordinates& points, Point_id p, Id_range<Point_id> neighbors)
{
  // Coordinates relative to p: a cloud far from the origin keeps its precision.
  const Vector_3& origin = points[p];
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(); // p itself contributes 0
  for (Point_id q : neighbors)
    centroid += Eigen::Vector3d(points[q][0] - origin[0], points[q][1] - origin[1],
                                points[q][2] - origin[2]);
  centroid /= static_cast<double>(neighbors.size() + 1);
  Eigen::Matrix3d covariance = centroid * centroid.transpose(); // p's own term
  for (Point_id q : neighbors) {
    const Eigen::Vector3d d = Eigen::Vector3d(points[q][0] - origin[0], points[q][1] - origin[1],
                                              points[q][2] - origin[2]) -
                              centroid;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  // Eigen sorts eigenvalues in increasing order: column 0 belongs to the smallest.
  const Eigen::Vector3d e = solver.eigenvectors().col(0);
  Vector_3 normal = {e[0], e[1], e[2]};
  std::size_t largest = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(normal[i]) > std::abs(normal[largest]))
      largest = i;
  const double length = norm(normal);
  return scaled(normal, (normal[largest] < 0 ? -1.0 : 1.0) / length);
}

} // namespace

Tangent_frame make_tangent_frame(const std::array<double, 3>& normal)
{
  const double length = norm(normal);
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument("make_tangent_frame: normal must be finite and non-zero");
  const Vector_3 n = scaled(normal, 1 / length);
  std::size_t least = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(n[i]) < std::abs(n[least]))
      least = i;
  Vector_3 axis = {0, 0, 0};
  axis[least] = 1;
  const Vector_3 u_direction = cross(n, axis);
  const Vector_3 u = scaled(u_direction, 1 / norm(u_direction));
  return {n, u, cross(n, u)};
}

Normal_vectors estimate_normals(const Point_coordinates& points, const Neighborhood_graph& graph,
                                Execution execution)
{
  if (graph.number_of_points() != points.size())
    throw std::invalid_argument("estimate_normals: graph has " +
                                std::to_string(graph.number_of_points()) +
                                " points, coordinates have " + std::to_string(points.size()));
  Normal_vectors normals(points.size());
  internal::parallel_for(points.size(), execution, [&](std::size_t p) {
    const auto id = static_cast<Point_id>(p);
    normals[p] = pca_normal(points, id, graph.neighbors(id));
  });
  return normals;
}

} // namespace holes3d
