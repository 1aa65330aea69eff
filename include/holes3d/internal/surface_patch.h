// The surface a closed loop bounds, seen on the loop's plane: the patch of points it encloses,
// how much of its area they cover, and the empty circles between them. One implementation for
// the topological boundaries (ALGORITHMS.md 3.6), the loop metrics (section 6) and the
// reference meshes of the tools.
#ifndef HOLES3D_INTERNAL_SURFACE_PATCH_H
#define HOLES3D_INTERNAL_SURFACE_PATCH_H

#include <holes3d/core/types.h>
#include <holes3d/internal/plane_projection.h>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace holes3d::internal {

/// A value per point id for one search at a time: an array over all points, reset entry by
/// entry, so a search costs time linear in what it touched, not in the cloud.
class Point_marks
{
public:
  static constexpr std::uint32_t unseen = std::numeric_limits<std::uint32_t>::max();
  static constexpr std::uint32_t outside = unseen - 1;

  explicit Point_marks(std::size_t n) : mark_(n, unseen) {}
  std::uint32_t operator[](Point_id p) const { return mark_[p]; }
  void set(Point_id p, std::uint32_t value)
  {
    if (mark_[p] == unseen)
      used_.push_back(p);
    mark_[p] = value;
  }
  void clear()
  {
    for (Point_id p : used_)
      mark_[p] = unseen;
    used_.clear();
  }

private:
  std::vector<std::uint32_t> mark_;
  std::vector<Point_id> used_;
};

/// Points with their projections on a plane frame.
struct Projected_points
{
  std::vector<Point_id> ids;
  std::vector<Point_2> positions;
};

/// The loop's vertices (first, in loop order) and the points reached from them through
/// `neighbors_of` edges while each new point projects into the closed polygon: the surface patch
/// the loop bounds, not other sheets that project inside (the far side of a closed surface is
/// reachable only through points outside). Each point is tested once; `marks` is left clear.
/// Points for which `admits` is false are outside too.
/// \pre `polygon` is the projection of `loop` on `frame`; `marks` is clear.
template <class NeighborsOf, class Admits>
Projected_points grow_patch(const Point_coordinates& points, const std::vector<Point_id>& loop,
                            const Plane_frame& frame, const Polygon_2& polygon,
                            NeighborsOf neighbors_of, Point_marks& marks, Admits admits)
{
  Projected_points patch;
  patch.ids = loop;
  for (std::uint32_t i = 0; i < loop.size(); ++i) {
    marks.set(loop[i], i);
    patch.positions.push_back(frame.project(points[loop[i]]));
  }
  for (std::size_t head = 0; head < patch.ids.size(); ++head)
    for (Point_id q : neighbors_of(patch.ids[head])) {
      if (marks[q] != Point_marks::unseen)
        continue;
      const Point_2 x = frame.project(points[q]);
      if (!admits(q) || !polygon.contains(x)) {
        marks.set(q, Point_marks::outside);
        continue;
      }
      marks.set(q, static_cast<std::uint32_t>(patch.ids.size()));
      patch.ids.push_back(q);
      patch.positions.push_back(x);
    }
  marks.clear();
  return patch;
}

/// grow_patch admitting every point.
template <class NeighborsOf>
Projected_points grow_patch(const Point_coordinates& points, const std::vector<Point_id>& loop,
                            const Plane_frame& frame, const Polygon_2& polygon,
                            NeighborsOf neighbors_of, Point_marks& marks)
{
  return grow_patch(points, loop, frame, polygon, neighbors_of, marks,
                    [](Point_id) { return true; });
}

/// The fraction of the square cells of side `cell` centred inside the polygon (odd crossings)
/// that hold one of `interior`; 1 when no cell centre is inside but a point is, else 0. Cells
/// grow beyond `cell` so that there are at most `max_cells` of them, and each axis has at most
/// `max_cells` too (a long thin polygon gets wide cells, never an unbounded grid).
double occupancy(const Polygon_2& polygon, const std::vector<Point_2>& interior, double cell,
                 double max_cells = 4e6);

/// A circle centred inside a polygon through three sites with none inside it: the circumcircle
/// of a Delaunay face of the sites.
struct Empty_circle
{
  Point_2 centre{0, 0};
  double radius = 0;
  /// The face's sites, as indices into the sites, in the face's counter-clockwise order.
  std::array<std::uint32_t, 3> sites{};
  /// Per side (opposite sites[j]): the index of the empty circle of the face across it, or
  /// `no_circle`.
  std::array<std::uint32_t, 3> neighbours{};
};
constexpr std::uint32_t no_circle = std::numeric_limits<std::uint32_t>::max();

/// The empty circles wider than `min_radius` centred inside `polygon` (odd crossings), in the
/// Delaunay triangulation's face order. Local maxima of the distance to a finite point set are
/// Voronoi vertices, so the widest of them is the largest empty circle inside the polygon.
/// The sites are inserted in their order, each from the last one's face: fast when each lies
/// near the one before (a patch in growth order); of coincident sites the first is kept.
std::vector<Empty_circle> empty_circles_inside(const std::vector<Point_2>& sites,
                                               const Polygon_2& polygon, double min_radius);

/// The widest of empty_circles_inside(sites, polygon, 0), or a circle of radius 0 at the
/// origin when there is none.
Empty_circle largest_empty_circle(const std::vector<Point_2>& sites, const Polygon_2& polygon);

/// A connected region inside a polygon farther than a radius from every site (a gap in the
/// data), with its largest empty circle and the sites on its circles.
struct Gap
{
  Point_2 centre{0, 0};
  double radius = 0;
  /// Point ids of the sites on the gap's circles, sorted.
  std::vector<Point_id> rim;
};

/// The gaps among `sites` (point ids `ids`) inside `polygon`: empty circles wider than
/// `min_radius`, joined into one gap across a Delaunay edge pq when |pq| > `join_length` or
/// both centres lie strictly on the same side of pq (the Voronoi edge between them then stays
/// farther from the sites than its ends). Largest first, ties by centre then face.
std::vector<Gap> find_gaps(const std::vector<Point_2>& sites, const std::vector<Point_id>& ids,
                           const Polygon_2& polygon, double min_radius, double join_length);

/// The gaps of find_gaps whose rim holds ids[0], each with the same rim and radius (its centre:
/// the widest circle's, ties by the larger position), in no set order: only the circles of
/// those gaps and their neighbours are computed (the narrow test of a gap site asks for no
/// other gap of its patch).
std::vector<Gap> find_gaps_at(const std::vector<Point_2>& sites, const std::vector<Point_id>& ids,
                              const Polygon_2& polygon, double min_radius, double join_length);

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_SURFACE_PATCH_H
