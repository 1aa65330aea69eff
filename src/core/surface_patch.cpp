#include <holes3d/internal/surface_patch.h>

#include <holes3d/internal/disjoint_sets.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <tuple>
#include <utility>

namespace holes3d::internal {

namespace {

using Vertex_base = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Kernel>;
using Face_base = CGAL::Triangulation_face_base_with_info_2<std::uint32_t, Kernel>;
using Data_structure = CGAL::Triangulation_data_structure_2<Vertex_base, Face_base>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Data_structure>;

/// The sites' Delaunay triangulation, each vertex's info its site index.
Delaunay triangulate(const std::vector<Point_2>& sites)
{
  // In the sites' order, each insertion walking from the last one's face: a patch grows
  // breadth-first, so each site lies next to the one before, and the range insertion's spatial
  // sort costs more than it saves on these small sets (a 300k-point detect 6 % faster). A
  // duplicate site keeps the first id.
  Delaunay triangulation;
  Delaunay::Face_handle hint;
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    const std::size_t before = triangulation.number_of_vertices();
    const Delaunay::Vertex_handle vertex = triangulation.insert(sites[i], hint);
    if (triangulation.number_of_vertices() > before)
      vertex->info() = i;
    hint = vertex->face();
  }
  return triangulation;
}

/// Whether two empty circles across the side from a to b are one gap (see find_gaps).
bool joined(const Point_2& a, const Point_2& b, const Point_2& centre, const Point_2& across,
            double join_length)
{
  const CGAL::Orientation side = CGAL::orientation(a, b, centre);
  return CGAL::squared_distance(a, b) > join_length * join_length ||
         (side != CGAL::COLLINEAR && side == CGAL::orientation(a, b, across));
}

} // namespace

double occupancy(const Polygon_2& polygon, const std::vector<Point_2>& interior, double cell,
                 double max_cells)
{
  const double width = polygon.x_max() - polygon.x_min();
  const double height = polygon.y_max() - polygon.y_min();
  if (width * height / (cell * cell) > max_cells)
    cell = std::sqrt(width * height / max_cells);
  cell = std::max({cell, width / max_cells, height / max_cells});
  // Both are at most max_cells + 1 now (and finite: the polygon's box is).
  const auto nx = static_cast<std::size_t>(std::floor(width / cell)) + 1;
  const auto ny = static_cast<std::size_t>(std::floor(height / cell)) + 1;
  std::vector<char> occupied(nx * ny, 0);
  for (const Point_2& q : interior) {
    const double x = std::floor((q.x() - polygon.x_min()) / cell);
    const double y = std::floor((q.y() - polygon.y_min()) / cell);
    if (x >= 0 && y >= 0 && x < double(nx) && y < double(ny))
      occupied[static_cast<std::size_t>(y) * nx + static_cast<std::size_t>(x)] = 1;
  }
  std::size_t inside = 0, full = 0;
  for (std::size_t iy = 0; iy < ny; ++iy)
    for (std::size_t ix = 0; ix < nx; ++ix)
      if (polygon.has_odd_crossings(Point_2(polygon.x_min() + (double(ix) + 0.5) * cell,
                                            polygon.y_min() + (double(iy) + 0.5) * cell))) {
        ++inside;
        full += occupied[iy * nx + ix];
      }
  if (inside == 0)
    return interior.empty() ? 0 : 1;
  return double(full) / double(inside);
}

std::vector<Empty_circle> empty_circles_inside(const std::vector<Point_2>& sites,
                                               const Polygon_2& polygon, double min_radius)
{
  Delaunay triangulation = triangulate(sites);
  std::vector<Empty_circle> circles;
  std::vector<Delaunay::Face_handle> faces;
  for (auto face = triangulation.all_faces_begin(); face != triangulation.all_faces_end(); ++face)
    face->info() = no_circle;
  for (auto face = triangulation.finite_faces_begin(); face != triangulation.finite_faces_end();
       ++face) {
    const Point_2 centre = triangulation.circumcenter(face);
    const double radius = std::sqrt(CGAL::squared_distance(centre, face->vertex(0)->point()));
    if (radius <= min_radius || !polygon.has_odd_crossings(centre))
      continue;
    face->info() = static_cast<std::uint32_t>(circles.size());
    Empty_circle circle;
    circle.centre = centre;
    circle.radius = radius;
    for (int j = 0; j < 3; ++j)
      circle.sites[j] = face->vertex(j)->info();
    circles.push_back(circle);
    faces.push_back(face);
  }
  for (std::size_t c = 0; c < circles.size(); ++c)
    for (int j = 0; j < 3; ++j) {
      const Delaunay::Face_handle next = faces[c]->neighbor(j);
      circles[c].neighbours[j] = triangulation.is_infinite(next) ? no_circle : next->info();
    }
  return circles;
}

Empty_circle largest_empty_circle(const std::vector<Point_2>& sites, const Polygon_2& polygon)
{
  Empty_circle best;
  for (const Empty_circle& circle : empty_circles_inside(sites, polygon, 0))
    if (circle.radius > best.radius)
      best = circle;
  return best;
}

std::vector<Gap> find_gaps(const std::vector<Point_2>& sites, const std::vector<Point_id>& ids,
                           const Polygon_2& polygon, double min_radius, double join_length)
{
  const std::vector<Empty_circle> circles = empty_circles_inside(sites, polygon, min_radius);
  Disjoint_sets<> regions(circles.size());
  for (std::uint32_t c = 0; c < circles.size(); ++c)
    for (int j = 0; j < 3; ++j) {
      const std::uint32_t next = circles[c].neighbours[j];
      if (next == no_circle)
        continue;
      // The side opposite site j runs from site cw(j) to site ccw(j).
      const Point_2& a = sites[circles[c].sites[(j + 2) % 3]];
      const Point_2& b = sites[circles[c].sites[(j + 1) % 3]];
      if (joined(a, b, circles[c].centre, circles[next].centre, join_length))
        regions.unite(c, next);
    }

  // Largest first, ties by position then face: independent of the triangulation's face order
  // except between faces with the same circumcircle.
  std::vector<std::tuple<double, double, double, std::uint32_t>> by_size;
  by_size.reserve(circles.size());
  for (std::uint32_t c = 0; c < circles.size(); ++c)
    by_size.emplace_back(circles[c].radius, circles[c].centre.x(), circles[c].centre.y(), c);
  std::sort(by_size.begin(), by_size.end(), std::greater<>());
  constexpr std::uint32_t none = no_circle;
  std::vector<std::uint32_t> gap_of(circles.size(), none);
  std::vector<Gap> gaps;
  for (const auto& [radius, x, y, c] : by_size) {
    const std::size_t region = regions.find(c);
    if (gap_of[region] != none)
      continue;
    gap_of[region] = static_cast<std::uint32_t>(gaps.size());
    gaps.push_back(Gap{Point_2(x, y), radius, {}});
  }
  for (std::uint32_t c = 0; c < circles.size(); ++c) {
    Gap& gap = gaps[gap_of[regions.find(c)]];
    for (std::uint32_t site : circles[c].sites)
      gap.rim.push_back(ids[site]);
  }
  for (Gap& gap : gaps) {
    std::sort(gap.rim.begin(), gap.rim.end());
    gap.rim.erase(std::unique(gap.rim.begin(), gap.rim.end()), gap.rim.end());
  }
  return gaps;
}

std::vector<Gap> find_gaps_at(const std::vector<Point_2>& sites, const std::vector<Point_id>& ids,
                              const Polygon_2& polygon, double min_radius, double join_length)
{
  Delaunay triangulation = triangulate(sites);
  if (triangulation.dimension() < 2)
    return {}; // no face, no circle
  // Per face: unknown, no circle, or its index among the circles met; only the faces of the
  // gaps at site 0 and the faces around them are looked at.
  constexpr std::uint32_t unknown = no_circle - 1;
  for (auto face = triangulation.all_faces_begin(); face != triangulation.all_faces_end(); ++face)
    face->info() = unknown;
  std::vector<std::pair<Point_2, double>> circles;
  std::vector<char> seen;
  const auto circle_of = [&](Delaunay::Face_handle face) {
    if (face->info() == unknown) {
      face->info() = no_circle;
      if (!triangulation.is_infinite(face)) {
        const Point_2 centre = triangulation.circumcenter(face);
        const double radius = std::sqrt(CGAL::squared_distance(centre, face->vertex(0)->point()));
        if (radius > min_radius && polygon.has_odd_crossings(centre)) {
          face->info() = static_cast<std::uint32_t>(circles.size());
          circles.emplace_back(centre, radius);
          seen.push_back(0);
        }
      }
    }
    return face->info();
  };
  // Site 0 is the first inserted: its vertex is its own.
  Delaunay::Vertex_handle site = triangulation.finite_vertices_begin();
  for (auto v = triangulation.finite_vertices_begin(); v != triangulation.finite_vertices_end();
       ++v)
    if (v->info() == 0)
      site = v;
  std::vector<Gap> gaps;
  std::vector<Delaunay::Face_handle> queue;
  auto around = triangulation.incident_faces(site), end = around;
  do {
    const Delaunay::Face_handle start = around;
    const std::uint32_t first = circle_of(start);
    if (first == no_circle || seen[first])
      continue;
    seen[first] = 1;
    Gap gap;
    queue.assign(1, start);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Delaunay::Face_handle face = queue[head];
      const auto [centre, radius] = circles[face->info()]; // a copy: circles grows below
      if (std::make_tuple(radius, centre.x(), centre.y()) >
          std::make_tuple(gap.radius, gap.centre.x(), gap.centre.y())) {
        gap.radius = radius;
        gap.centre = centre;
      }
      for (int j = 0; j < 3; ++j) {
        gap.rim.push_back(ids[face->vertex(j)->info()]);
        const Delaunay::Face_handle next = face->neighbor(j);
        const std::uint32_t c = circle_of(next);
        if (c == no_circle || seen[c])
          continue;
        const Point_2& a = face->vertex(Delaunay::cw(j))->point();
        const Point_2& b = face->vertex(Delaunay::ccw(j))->point();
        if (joined(a, b, centre, circles[c].first, join_length)) {
          seen[c] = 1;
          queue.push_back(next);
        }
      }
    }
    std::sort(gap.rim.begin(), gap.rim.end());
    gap.rim.erase(std::unique(gap.rim.begin(), gap.rim.end()), gap.rim.end());
    gaps.push_back(std::move(gap));
  } while (++around != end);
  return gaps;
}

} // namespace holes3d::internal
