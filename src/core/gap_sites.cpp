#include "gap_sites.h"

#include <holes3d/internal/plane_projection.h>
#include <holes3d/internal/vector_3.h>

#include "parallel_for.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace holes3d::internal {

namespace {

constexpr double pi = 3.14159265358979323846;

/// A normal make_tangent_frame takes: the boundary criteria have framed every point's normal
/// by now, but the front end's caller may pass any.
bool usable(const Vector_3& normal)
{
  const double length = std::sqrt(dot(normal, normal));
  return length > 0 && std::isfinite(length);
}

/// Calls f(x, y, d) for each point of `near` whose projection on p's tangent plane lies at
/// (x, y), d = |(x, y)| in (0, 2r) from p: the points that block some disc of radius r
/// touching p. A point on p or on its normal line has no direction; one beyond 2r meets no such
/// disc.
template <class F>
void for_each_blocking(const Point_coordinates& points, const std::vector<Point_id>& near,
                       const Tangent_frame& plane, Point_id p, double r, F f)
{
  for (Point_id q : near) {
    const Vector_3 d = {points[q][0] - points[p][0], points[q][1] - points[p][1],
                        points[q][2] - points[p][2]};
    const double x = dot(d, plane.u), y = dot(d, plane.v);
    const double length = std::sqrt(x * x + y * y);
    if (length > 0 && length < 2 * r)
      f(x, y, length);
  }
}

/// The middle directions (angles in the tangent plane) of the arcs of directions theta in
/// which a disc of radius r touching p holds no projected point of `near`; {} when every
/// direction is blocked, and no direction at all (a lone point) as a single NaN. A point at
/// projected distance d and angle phi is inside the disc towards theta exactly when
/// d < 2 r cos(theta - phi): it blocks the directions within acos(d / 2r) of phi.
std::vector<double> free_directions(const Point_coordinates& points,
                                    const std::vector<Point_id>& near, const Tangent_frame& plane,
                                    Point_id p, double r)
{
  std::vector<std::pair<double, double>> arcs;
  for_each_blocking(points, near, plane, p, r, [&](double x, double y, double length) {
    const double half_width = std::acos(length / (2 * r));
    double start = std::atan2(y, x) - half_width;
    if (start < 0)
      start += 2 * pi;
    arcs.emplace_back(start, start + 2 * half_width);
  });
  if (arcs.empty())
    return {std::nan("")};
  std::sort(arcs.begin(), arcs.end());
  // One turn from the first arc's start, which the arcs that pass 2 pi cover at first, and
  // the arcs again one turn later close.
  double reach = arcs.front().second;
  for (const auto& [start, stop] : arcs)
    reach = std::max(reach, stop - 2 * pi);
  const std::size_t count = arcs.size();
  for (std::size_t i = 0; i < count; ++i)
    arcs.emplace_back(arcs[i].first + 2 * pi, arcs[i].second + 2 * pi);
  std::vector<double> directions;
  const double end = arcs.front().first + 2 * pi;
  for (std::size_t i = 1; i < arcs.size() && reach < end; ++i) {
    // Two arcs that only touch leave a free direction: the test errs towards sites.
    if (arcs[i].first >= reach)
      directions.push_back((reach + std::min(arcs[i].first, end)) / 2);
    reach = std::max(reach, arcs[i].second);
  }
  return directions;
}

/// A blocking point's direction from p and the half width h of the directions it blocks.
struct Blocked_arc
{
  double order;                ///< increases with the angle, 0 to 4 from +x
  double cos_angle, sin_angle; ///< the direction
  double cos_half, sin_half;   ///< cos h = d / 2r and sin h
  bool operator<(const Blocked_arc& other) const { return order < other.order; }
};

/// Whether every disc of radius r touching p is blocked, shown without trigonometry: when each
/// angular gap between consecutive blocking points is narrower than the half widths at its two
/// ends (by a margin far above rounding), their arcs overlap all round. A false answer decides
/// nothing: free_directions then looks at every arc. `arcs` is scratch.
bool blocked_all_round(const Point_coordinates& points, const std::vector<Point_id>& near,
                       const Tangent_frame& plane, Point_id p, double r,
                       std::vector<Blocked_arc>& arcs)
{
  arcs.clear();
  for_each_blocking(points, near, plane, p, r, [&](double x, double y, double length) {
    // The "diamond angle": monotone in the angle, as atan2 is.
    const double order = y >= 0 ? (x >= 0 ? y / (x + y) : 1 - x / (y - x))
                                : (x < 0 ? 2 - y / (-x - y) : 3 + x / (x - y));
    const double cos_half = length / (2 * r);
    arcs.push_back({order, x / length, y / length, cos_half, std::sqrt(1 - cos_half * cos_half)});
  });
  if (arcs.size() < 3)
    return false;
  std::sort(arcs.begin(), arcs.end());
  constexpr double margin = 1e-6;
  for (std::size_t i = 0; i < arcs.size(); ++i) {
    const Blocked_arc& a = arcs[i];
    const Blocked_arc& b = arcs[(i + 1) % arcs.size()];
    // The gap from a to b is below pi (positive cross product) and its cosine above that of
    // h_a + h_b (below pi too): the two arcs overlap across it.
    const double cross = a.cos_angle * b.sin_angle - a.sin_angle * b.cos_angle;
    const double cosine = a.cos_angle * b.cos_angle + a.sin_angle * b.sin_angle;
    const double cos_sum = a.cos_half * b.cos_half - a.sin_half * b.sin_half;
    if (!(cross > 0) || !(cosine > cos_sum + margin))
      return false;
  }
  return true;
}

} // namespace

Gap_sites::Gap_sites(const Point_coordinates& points, const Rips_complex_2& complex,
                     const Normal_vectors& normals, const std::vector<double>& radius,
                     Execution execution)
{
  const std::size_t n = points.size();
  constexpr std::size_t block = 4096;
  std::vector<std::vector<Gap_site>> found((n + block - 1) / block);
  internal::parallel_for(found.size(), execution, [&](std::size_t b) {
    std::vector<Point_id> near;
    std::vector<Blocked_arc> arcs;
    for (std::size_t p = b * block; p < std::min(n, (b + 1) * block); ++p) {
      const auto id = static_cast<Point_id>(p);
      const double r = radius[p];
      // Without a tangent plane no direction is blocked: a site at the point itself.
      if (!usable(normals[p])) {
        found[b].push_back(Gap_site{id, points[p], points[p]});
        continue;
      }
      const Tangent_frame plane = make_tangent_frame(normals[p]);
      const auto neighbors = complex.neighbors(id);
      near.assign(neighbors.begin(), neighbors.end());
      if (blocked_all_round(points, near, plane, id, r, arcs) ||
          free_directions(points, near, plane, id, r).empty())
        continue;
      // The disc may be wider than the neighbours reach (2r > epsilon): theirs may fall in it.
      for (Point_id q : neighbors)
        for (Point_id w : complex.neighbors(q))
          if (w != id && squared_distance(points[w], points[p]) < 4 * r * r)
            near.push_back(w);
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
      if (blocked_all_round(points, near, plane, id, r, arcs))
        continue;
      for (double theta : free_directions(points, near, plane, id, r)) {
        Gap_site site{id, points[p], points[p]};
        if (!std::isnan(theta))
          for (std::size_t a = 0; a < 3; ++a)
            site.centre[a] += r * (std::cos(theta) * plane.u[a] + std::sin(theta) * plane.v[a]);
        found[b].push_back(site);
      }
    }
  });
  for (const std::vector<Gap_site>& part : found)
    sites_.insert(sites_.end(), part.begin(), part.end());
  std::sort(sites_.begin(), sites_.end(), [](const Gap_site& a, const Gap_site& b) {
    return std::tie(a.centre[0], a.point, a.centre[1], a.centre[2]) <
           std::tie(b.centre[0], b.point, b.centre[1], b.centre[2]);
  });
}

double rim_floor(const Gap& gap, const std::vector<double>& min_hole_radius)
{
  double sum = 0;
  for (Point_id p : gap.rim)
    sum += min_hole_radius[p];
  return sum / double(gap.rim.size());
}

bool borders_only_narrow_gaps(const Point_coordinates& points, const Rips_complex_2& complex,
                              const Normal_vectors& normals,
                              const std::vector<double>& min_hole_radius, double margin,
                              const Gap_site& site, Point_marks& marks, double reach_epsilons)
{
  const double epsilon = complex.epsilon();
  const double reach = reach_epsilons * epsilon, whole = (reach_epsilons - 0.6) * epsilon;
  if (!usable(normals[site.point]))
    return false;
  const Tangent_frame plane = make_tangent_frame(normals[site.point]);
  const Plane_frame frame{site.centre, plane.normal, plane.u, plane.v};
  const Polygon_2 square({Point_2(-reach, -reach), Point_2(reach, -reach), Point_2(reach, reach),
                          Point_2(-reach, reach)});
  const Projected_points patch = grow_patch(
      points, {site.point}, frame, square, [&complex](Point_id p) { return complex.neighbors(p); },
      marks, [&](Point_id q) { return squared_distance(points[q], site.centre) <= reach * reach; });
  // The patch grows from the site's point: it is the first of patch.ids.
  for (const Gap& gap : find_gaps_at(patch.positions, patch.ids, square, epsilon / 2, epsilon)) {
    for (Point_id q : gap.rim)
      if (squared_distance(points[q], site.centre) > whole * whole)
        return false;
    if (!(gap.radius < margin * rim_floor(gap, min_hole_radius)))
      return false;
  }
  return true;
}

} // namespace holes3d::internal
