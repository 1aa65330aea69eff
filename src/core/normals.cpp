#include <holes3d/core/normals.h>

#include "parallel_for.h"
#include <holes3d/internal/vector_3.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace holes3d {

namespace {

/// The F statistic above which refine_normals_by_quadric takes the quadric's normal.
constexpr double quadric_significance = 10;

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

void refine_normals_by_quadric(const Point_coordinates& points, const Neighborhood_graph& graph,
                               const std::vector<Point_id>& ids, Normal_vectors& normals)
{
  if (graph.number_of_points() != points.size() || normals.size() != points.size())
    throw std::invalid_argument("refine_normals_by_quadric: " + std::to_string(points.size()) +
                                " points, " + std::to_string(graph.number_of_points()) +
                                " graph points, " + std::to_string(normals.size()) + " normals");
  for (Point_id p : ids) {
    if (p >= points.size())
      throw std::invalid_argument("refine_normals_by_quadric: " + std::to_string(p) +
                                  " is not a point id");
    const Id_range<Point_id> neighbors = graph.neighbors(p);
    if (neighbors.size() < 7) // the F-test needs a residual degree of freedom
      continue;
    const Tangent_frame frame = make_tangent_frame(normals[p]);
    // Rows (x^2, xy, y^2, x, y, 1) and heights z of the neighbours relative to p; p itself
    // adds the row (0, 0, 0, 0, 0, 1) with height 0.
    Eigen::MatrixXd rows(neighbors.size() + 1, 6);
    Eigen::VectorXd heights(neighbors.size() + 1);
    rows.row(0) << 0, 0, 0, 0, 0, 1;
    heights[0] = 0;
    // In units of the farthest neighbour: the columns' scales stay comparable for the rank.
    double reach = 0;
    for (Point_id q : neighbors)
      reach = std::max(reach, internal::distance(points[q], points[p]));
    if (!(reach > 0))
      continue;
    Eigen::Index row = 1;
    for (Point_id q : neighbors) {
      const Vector_3 d = {(points[q][0] - points[p][0]) / reach,
                          (points[q][1] - points[p][1]) / reach,
                          (points[q][2] - points[p][2]) / reach};
      const double x = internal::dot(d, frame.u);
      const double y = internal::dot(d, frame.v);
      rows.row(row) << x * x, x * y, y * y, x, y, 1;
      heights[row++] = internal::dot(d, frame.normal);
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> fit(rows);
    if (fit.rank() < 6)
      continue;
    const Eigen::VectorXd c = fit.solve(heights);
    // The F-test of the nested fits: the quadric is taken where its curvature explains the
    // heights beyond what noise about a plane would (F above 10 is the 0.1 % level for about
    // 20 neighbours); on a noisy flat or gently curved patch its normal is the noisier one.
    const Eigen::MatrixXd plane_rows = rows.rightCols(3);
    const Eigen::VectorXd plane = plane_rows.colPivHouseholderQr().solve(heights);
    const double plane_residual = (plane_rows * plane - heights).squaredNorm();
    const double quadric_residual = (rows * c - heights).squaredNorm();
    const double degrees = static_cast<double>(rows.rows() - 6);
    if (!(3 * quadric_residual * quadric_significance <
          degrees * (plane_residual - quadric_residual)))
      continue;
    Vector_3 normal;
    for (std::size_t i = 0; i < 3; ++i)
      normal[i] = frame.normal[i] - c[3] * frame.u[i] - c[4] * frame.v[i];
    const double length = norm(normal);
    if (std::isfinite(length) && length > 0)
      normals[p] = scaled(normal, 1 / length);
  }
}

} // namespace holes3d
