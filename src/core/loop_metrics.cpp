// Per-loop metrics (ALGORITHMS.md section 6) on the loop's least-squares plane.
#include <holes3d/core/loop_metrics.h>

#include <holes3d/internal/clamped_index.h>
#include <holes3d/internal/plane_projection.h>

#include <CGAL/Delaunay_triangulation_2.h>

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

/// The fraction of cells (side 2 x spacing, fewer and larger when the polygon is huge) centred
/// inside the polygon that hold an interior point.
double occupancy(const Polygon_2& polygon, const std::vector<Point_2>& vertices,
                 const std::vector<Point_2>& interior, double spacing)
{
  double x_min = vertices[0].x(), x_max = x_min, y_min = vertices[0].y(), y_max = y_min;
  for (const Point_2& v : vertices) {
    x_min = std::min(x_min, v.x());
    x_max = std::max(x_max, v.x());
    y_min = std::min(y_min, v.y());
    y_max = std::max(y_max, v.y());
  }
  constexpr std::size_t max_cells = 4000000;
  double cell = 2 * spacing;
  const double width = x_max - x_min, height = y_max - y_min;
  const double area = width * height;
  if (area / (cell * cell) > max_cells)
    cell = std::sqrt(area / max_cells);
  // A long thin loop has a small area: each side is bounded too, so that there are at most
  // 3 x max_cells + 1 cells.
  cell = std::max({cell, width / max_cells, height / max_cells});
  const std::size_t nx = internal::clamped_index(width / cell, max_cells) + 1;
  const std::size_t ny = internal::clamped_index(height / cell, max_cells) + 1;
  std::vector<char> occupied(nx * ny, 0);
  for (const Point_2& q : interior) {
    const std::size_t ix = internal::clamped_index((q.x() - x_min) / cell, nx);
    const std::size_t iy = internal::clamped_index((q.y() - y_min) / cell, ny);
    if (ix < nx && iy < ny)
      occupied[iy * nx + ix] = 1;
  }
  std::size_t inside = 0, full = 0;
  for (std::size_t iy = 0; iy < ny; ++iy)
    for (std::size_t ix = 0; ix < nx; ++ix)
      if (polygon.has_odd_crossings(
              Point_2(x_min + (double(ix) + 0.5) * cell, y_min + (double(iy) + 0.5) * cell))) {
        ++inside;
        full += occupied[iy * nx + ix];
      }
  if (inside == 0)
    return interior.empty() ? 0 : 1;
  return double(full) / double(inside);
}

/// The largest circle centred inside the polygon and empty of the sites: local maxima of the
/// distance to a finite set are Voronoi vertices, the circumcentres of Delaunay faces.
double largest_empty_radius(const Polygon_2& polygon, const std::vector<Point_2>& sites)
{
  const CGAL::Delaunay_triangulation_2<internal::Kernel> triangulation(sites.begin(), sites.end());
  double best = 0;
  for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end();
       ++face) {
    const Point_2& a = face->vertex(0)->point();
    const Point_2& b = face->vertex(1)->point();
    const Point_2& c = face->vertex(2)->point();
    if (CGAL::collinear(a, b, c))
      continue;
    const Point_2 centre = CGAL::circumcenter(a, b, c);
    const double radius = std::sqrt(CGAL::squared_distance(centre, a));
    if (radius > best && polygon.has_odd_crossings(centre))
      best = radius;
  }
  return best;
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
  const std::size_t n = points.size();
  if (graph.number_of_points() != n || probabilities.size() != n)
    throw std::invalid_argument("measure_loop: " + std::to_string(n) + " points, a graph on " +
                                std::to_string(graph.number_of_points()) + " and " +
                                std::to_string(probabilities.size()) + " probabilities");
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
  std::vector<char> visited(n, 0);
  std::vector<Point_id> queue(loop.begin(), loop.end());
  for (Point_id p : loop)
    visited[p] = 1;
  std::vector<Point_2> interior;
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (Point_id q : graph.neighbors(queue[head])) {
      if (visited[q])
        continue;
      visited[q] = 1;
      const Point_2 x = frame.project(points[q]);
      if (!polygon.contains(x))
        continue;
      interior.push_back(x);
      queue.push_back(q);
    }
  metrics.interior_points = interior.size();
  metrics.interior_occupancy = occupancy(polygon, projected, interior, spacing);
  if (metrics.interior_occupancy <= 0.5) {
    std::vector<Point_2> sites = projected;
    sites.insert(sites.end(), interior.begin(), interior.end());
    metrics.empty_radius = largest_empty_radius(polygon, sites);
  }
  return metrics;
}

} // namespace holes3d
