#include "gap_sites.h"

#include <holes3d/internal/plane_projection.h>
#include <holes3d/internal/vector_3.h>

#include "parallel_for.h"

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
  for (Point_id q : near) {
    const Vector_3 d = {points[q][0] - points[p][0], points[q][1] - points[p][1],
                        points[q][2] - points[p][2]};
    const double x = dot(d, plane.u), y = dot(d, plane.v);
    const double length = std::sqrt(x * x + y * y);
    // A point on p or on its normal line has no direction; one beyond 2r meets no such disc.
    if (!(length > 0) || length >= 2 * r)
      continue;
    const double half_width = std::acos(length / (2 * r));
    double start = std::atan2(y, x) - half_width;
    if (start < 0)
      start += 2 * pi;
    arcs.emplace_back(start, start + 2 * half_width);
  }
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
      if (free_directions(points, near, plane, id, r).empty())
        continue;
      // The disc may be wider than the neighbours reach (2r > epsilon): theirs may fall in it.
      for (Point_id q : neighbors)
        for (Point_id w : complex.neighbors(q))
          if (w != id && squared_distance(points[w], points[p]) < 4 * r * r)
            near.push_back(w);
      std::sort(near.begin(), near.end());
      near.erase(std::unique(near.begin(), near.end()), near.end());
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
