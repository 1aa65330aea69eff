#include "hole_axis.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace holes3d::internal {

namespace {

// See hole_axis.
// Rejects only directions near the loop's own plane (cosine 0): a torus scanned 50-55 degrees
// off its axis has its hole's vector area 70-80 degrees from the rays (stop 26; 0.3 before).
constexpr double min_area_cosine = 0.15;
constexpr double min_turn = 0.25;
constexpr double surround_radii = 2;
constexpr double min_concentration = 0.6;
// A face and the wall of a bore through it: most of the surround parallel or orthogonal to h,
// the face the larger part.
constexpr double min_face = 0.5;
constexpr double min_face_or_wall = 0.9;

Eigen::Vector3d eigen(const std::array<double, 3>& v)
{
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Matrix3d unit_scatter(const Normal_vectors& normals, const std::vector<Point_id>& ids)
{
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (Point_id p : ids) {
    const Eigen::Vector3d n = eigen(normals[p]);
    scatter += n * n.transpose() / n.squaredNorm();
  }
  return scatter;
}

Vector_3 to_vector(const Eigen::Vector3d& v)
{
  const Eigen::Vector3d u = v.normalized();
  return {u(0), u(1), u(2)};
}

/// Whether each of at least min_face_or_wall of the normals of `ids` is within `angle` (radians)
/// of `axis` or of its orthogonal plane, and at least min_face of them of `axis`.
bool face_and_wall(const Normal_vectors& normals, const std::vector<Point_id>& ids,
                   const Eigen::Vector3d& axis, double angle)
{
  const double face_above = std::cos(angle);
  const double wall_below = std::sin(angle);
  std::size_t face = 0;
  std::size_t wall = 0;
  for (Point_id p : ids) {
    const double cosine = std::abs(eigen(normals[p]).normalized().dot(axis));
    face += cosine > face_above;
    wall += cosine < wall_below;
  }
  const double n = double(ids.size());
  return double(face) >= min_face * n && double(face + wall) >= min_face_or_wall * n;
}

/// The points within `radius` of `centre` reached from `loop` through such points.
std::vector<Point_id> surface_around(const Point_coordinates& points,
                                     const Neighborhood_graph& graph,
                                     const std::vector<Point_id>& loop,
                                     const Eigen::Vector3d& centre, double radius,
                                     Point_marks& marks)
{
  std::vector<Point_id> around;
  for (Point_id p : loop)
    if (marks[p] == Point_marks::unseen) {
      marks.set(p, 0);
      around.push_back(p);
    }
  for (std::size_t head = 0; head < around.size(); ++head)
    for (Point_id q : graph.neighbors(around[head])) {
      if (marks[q] != Point_marks::unseen)
        continue;
      marks.set(q, 0);
      if ((eigen(points[q]) - centre).norm() <= radius)
        around.push_back(q);
    }
  marks.clear();
  return around;
}

} // namespace

std::optional<Vector_3> hole_axis(const Point_coordinates& points, const Neighborhood_graph& graph,
                                  const Normal_vectors& normals, const std::vector<Point_id>& loop,
                                  double orthogonal_angle, Point_marks& marks)
{
  const double angle = orthogonal_angle * std::acos(-1.0) / 180;
  const double max_mean_square = std::pow(std::sin(angle), 2);
  const double m = double(loop.size());
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (Point_id p : loop)
    centroid += eigen(points[p]) / m;
  Eigen::Vector3d area = Eigen::Vector3d::Zero();
  double radius = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Eigen::Vector3d a = eigen(points[loop[i]]) - centroid;
    const Eigen::Vector3d b = eigen(points[loop[(i + 1) % loop.size()]]) - centroid;
    area += a.cross(b) / 2;
    radius = std::max(radius, a.norm());
  }

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> rim(unit_scatter(normals, loop));
  const Eigen::Vector3d sight = rim.eigenvectors().col(0);
  if (rim.eigenvalues()(0) <= max_mean_square * m && rim.eigenvalues()(1) >= min_turn * m &&
      std::abs(area.dot(sight)) >= min_area_cosine * area.norm())
    return to_vector(sight);

  const std::vector<Point_id> around =
      surface_around(points, graph, loop, centroid, surround_radii * radius, marks);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> surface(unit_scatter(normals, around));
  const Eigen::Vector3d face = surface.eigenvectors().col(2);
  if (surface.eigenvalues()(2) >= min_concentration * double(around.size()) ||
      face_and_wall(normals, around, face, angle))
    return to_vector(face);
  return std::nullopt;
}

} // namespace holes3d::internal
