#include "open_borders.h"

#include <holes3d/internal/vector_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace holes3d::internal {

namespace {

constexpr double pi = 3.14159265358979323846;
// A border's vertex sees at least this much of the turn around it empty; inside a surface the
// largest gap among the hundred-odd points within 2 epsilon is a few degrees.
constexpr double open_sector = pi / 3;
// A chain with more of its vertices beside a loop is a strand of that loop's band.
constexpr double beside_loop_share = 0.2;

/// Points of a reported loop, and the graph neighbours within epsilon of one.
std::vector<char> beside_loops(const std::vector<Detected_loop>& loops,
                               const Point_coordinates& points, const Neighborhood_graph& graph,
                               double epsilon)
{
  std::vector<char> beside(points.size(), 0);
  for (const Detected_loop& loop : loops)
    for (Point_id p : loop.boundary().vertices) {
      beside[p] = 1;
      for (Point_id q : graph.neighbors(p))
        if (squared_distance(points[p], points[q]) <= epsilon * epsilon)
          beside[q] = 1;
    }
  return beside;
}

/// Whether the points two graph steps from p and within `radius` leave a sector of at least
/// open_sector empty around p, in p's tangent plane.
bool sees_open_sector(Point_id p, const Point_coordinates& points, const Neighborhood_graph& graph,
                      const Normal_vectors& normals, double radius, std::vector<double>& angles)
{
  const Tangent_frame frame = make_tangent_frame(normals[p]);
  angles.clear();
  const auto add = [&](Point_id q) {
    if (q == p || squared_distance(points[p], points[q]) > radius * radius)
      return;
    const Vector_3 d = {points[q][0] - points[p][0], points[q][1] - points[p][1],
                        points[q][2] - points[p][2]};
    const double x = dot(d, frame.u), y = dot(d, frame.v);
    if (x != 0 || y != 0)
      angles.push_back(std::atan2(y, x));
  };
  for (Point_id q : graph.neighbors(p)) {
    add(q);
    for (Point_id r : graph.neighbors(q))
      add(r);
  }
  if (angles.empty())
    return true;
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * pi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i)
    gap = std::max(gap, angles[i] - angles[i - 1]);
  return gap >= open_sector;
}

} // namespace

std::vector<std::vector<Point_id>>
open_outer_borders(const std::vector<std::vector<Point_id>>& chains,
                   const std::vector<Detected_loop>& loops, const Point_coordinates& points,
                   const Neighborhood_graph& graph, const Normal_vectors& normals, double epsilon,
                   const Boundary_components& components, std::size_t minimum_vertices)
{
  std::vector<std::vector<Point_id>> borders;
  if (chains.empty())
    return borders;
  const std::vector<char> beside = beside_loops(loops, points, graph, epsilon);
  std::vector<double> angles;
  for (const std::vector<Point_id>& chain : chains) {
    if (chain.size() < minimum_vertices)
      continue;
    const auto beside_count =
        std::count_if(chain.begin(), chain.end(), [&](Point_id p) { return beside[p] != 0; });
    if (double(beside_count) > beside_loop_share * double(chain.size()))
      continue;
    const auto open_count = std::count_if(chain.begin(), chain.end(), [&](Point_id p) {
      return sees_open_sector(p, points, graph, normals, 2 * epsilon, angles);
    });
    if (2 * open_count > std::ptrdiff_t(chain.size()))
      borders.push_back(chain);
  }
  std::vector<std::size_t> component(borders.size());
  std::vector<std::size_t> longest(components.none() + 1, borders.size());
  for (std::size_t i = 0; i < borders.size(); ++i) {
    component[i] = components.main_component(borders[i]);
    std::size_t& best = longest[component[i]];
    if (best == borders.size() || borders[i].size() > borders[best].size())
      best = i;
  }
  std::vector<std::vector<Point_id>> kept;
  for (std::size_t i = 0; i < borders.size(); ++i)
    if (longest[component[i]] == i)
      kept.push_back(std::move(borders[i]));
  return kept;
}

} // namespace holes3d::internal
