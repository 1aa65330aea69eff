// Per-loop metrics (ALGORITHMS.md section 6) on the loop's least-squares plane.
#include <holes3d/core/loop_metrics.h>

#include <holes3d/internal/plane_projection.h>
#include <holes3d/internal/surface_patch.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace holes3d {

namespace {

using internal::distance;
using internal::dot;
using internal::Point_2;
using internal::Polygon_2;

/// Twice the signed area of a closed polygon (positive when counter-clockwise).
double twice_signed_area(const std::vector<Point_2>& polygon)
{
  double sum = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point_2& a = polygon[i];
    const Point_2& b = polygon[(i + 1) % polygon.size()];
    sum += a.x() * b.y() - a.y() * b.x();
  }
  return sum;
}

void check_positive(double value, const char* name)
{
  if (!std::isfinite(value) || value <= 0)
    throw std::invalid_argument(std::string("measure_loop: ") + name +
                                " must be finite and > 0, got " + std::to_string(value));
}

} // namespace

Loop_metrics measure_loop(const Point_coordinates& points, const Neighborhood_graph& graph,
                          const std::vector<double>& probabilities,
                          const std::vector<Point_id>& loop, double spacing,
                          double closure_distance)
{
  internal::Point_marks marks(points.size());
  return measure_loop(points, graph, probabilities, loop, spacing, closure_distance, marks);
}

Loop_metrics measure_loop(const Point_coordinates& points, const Neighborhood_graph& graph,
                          const std::vector<double>& probabilities,
                          const std::vector<Point_id>& loop, double spacing,
                          double closure_distance, internal::Point_marks& marks,
                          const Patch_limits& limits)
{
  const std::size_t n = points.size();
  if (graph.number_of_points() != n || probabilities.size() != n)
    throw std::invalid_argument("measure_loop: " + std::to_string(n) + " points, a graph on " +
                                std::to_string(graph.number_of_points()) + " and " +
                                std::to_string(probabilities.size()) + " probabilities");
  if (limits.normals && limits.normals->size() != n)
    throw std::invalid_argument("measure_loop: " + std::to_string(limits.normals->size()) +
                                " normals for " + std::to_string(n) + " points");
  check_positive(spacing, "spacing");
  check_positive(closure_distance, "closure_distance");
  for (Point_id p : loop)
    if (p >= n)
      throw std::invalid_argument("measure_loop: loop vertex " + std::to_string(p) +
                                  " is not a point id (" + std::to_string(n) + " points)");
  Loop_metrics metrics;
  const std::size_t m = loop.size();
  metrics.vertex_count = m;
  if (m == 0)
    return metrics;
  for (std::size_t i = 0; i < m; ++i) {
    metrics.mean_probability += probabilities[loop[i]];
    const double step = distance(points[loop[i]], points[loop[(i + 1) % m]]);
    metrics.length += step;
    metrics.longest_step = std::max(metrics.longest_step, step);
  }
  metrics.mean_probability /= double(m);
  metrics.closed = m >= 3 && metrics.longest_step <= closure_distance;
  if (m < 3)
    return metrics;

  const internal::Plane_frame frame = internal::fit_plane(points, loop);
  metrics.plane_point = frame.origin;
  metrics.plane_normal = frame.normal;
  std::vector<Point_2> projected;
  projected.reserve(m);
  double squares = 0;
  for (Point_id p : loop) {
    projected.push_back(frame.project(points[p]));
    const internal::Vector_3 d = {points[p][0] - frame.origin[0], points[p][1] - frame.origin[1],
                                  points[p][2] - frame.origin[2]};
    squares += dot(d, frame.normal) * dot(d, frame.normal);
  }
  metrics.plane_rms = std::sqrt(squares / double(m));
  const double signed_area = twice_signed_area(projected) / 2;
  metrics.area = std::abs(signed_area);
  const Polygon_2 polygon(projected);

  // Data side: each vertex' offset to its neighbours' mean against the inward normal.
  for (std::size_t i = 0; i < m; ++i) {
    const Point_id p = loop[i];
    std::array<double, 3> mean = {0, 0, 0};
    std::size_t count = 0;
    for (Point_id q : graph.neighbors(p)) {
      for (int c = 0; c < 3; ++c)
        mean[c] += points[q][c];
      ++count;
    }
    if (count == 0)
      continue;
    const internal::Vector_3 offset = {mean[0] / double(count) - points[p][0],
                                       mean[1] / double(count) - points[p][1],
                                       mean[2] / double(count) - points[p][2]};
    const double length = std::sqrt(dot(offset, offset));
    const Point_2& before = projected[(i + m - 1) % m];
    const Point_2& after = projected[(i + 1) % m];
    double tx = after.x() - before.x(), ty = after.y() - before.y();
    const double t = std::sqrt(tx * tx + ty * ty);
    if (length == 0 || t == 0)
      continue;
    tx /= t;
    ty /= t;
    // Left of the direction of travel is inside for a counter-clockwise polygon.
    const double side = signed_area >= 0 ? 1 : -1;
    const double s = side * (-ty * dot(offset, frame.e1) + tx * dot(offset, frame.e2)) / length;
    metrics.data_side += s;
    metrics.data_side_spread += std::abs(s);
  }
  metrics.data_side /= double(m);
  metrics.data_side_spread /= double(m);

  // The patch the loop bounds: reached from the loop through points projecting inside.
  double radius = 0;
  for (Point_id p : loop)
    radius = std::max(radius, distance(points[p], frame.origin));
  const double ball = limits.ball_factor * radius;
  const auto in_ball = [&](Point_id q) {
    return !limits.normals || distance(points[q], frame.origin) <= ball;
  };
  internal::Projected_points patch = internal::grow_patch(
      points, loop, frame, polygon, [&graph](Point_id p) { return graph.neighbors(p); }, marks,
      in_ball);
  std::vector<Point_2> covering(patch.positions.begin(),
                                patch.positions.begin() + static_cast<std::ptrdiff_t>(m));
  const internal::Vector_3& facing = limits.facing_axis ? *limits.facing_axis : frame.normal;
  for (std::size_t i = m; i < patch.ids.size(); ++i) {
    if (limits.normals) {
      const internal::Vector_3& normal = (*limits.normals)[patch.ids[i]];
      const double length = std::sqrt(dot(normal, normal));
      if (!(std::abs(dot(normal, facing)) >= limits.min_facing * length))
        continue;
    }
    covering.push_back(patch.positions[i]);
  }
  const std::vector<Point_2> interior(covering.begin() + static_cast<std::ptrdiff_t>(m),
                                      covering.end());
  metrics.interior_points = interior.size();
  metrics.interior_occupancy = internal::occupancy(polygon, interior, 2 * spacing);
  metrics.centre = frame.origin;
  if (metrics.interior_occupancy <= 0.5) {
    const internal::Empty_circle circle = internal::largest_empty_circle(covering, polygon);
    metrics.empty_radius = circle.radius;
    if (circle.radius > 0)
      metrics.centre = frame.lift(circle.centre);
  }
  return metrics;
}

} // namespace holes3d
