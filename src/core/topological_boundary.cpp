// Initial boundaries and minimal 1-cycles of the essential edges (ALGORITHMS.md 3.5-3.6).
//
// Per essential edge (u, v), in parallel:
// 1. B_initial = the spanning-forest path u -> v closed by (u, v).
// 2. A least-squares plane of B_initial (CGAL PCA) and an orthonormal frame on it.
// 3. P_interior = the points reached from B_initial by a breadth-first search over complex
//    edges that stays inside the projected polygon, by the even-odd rule (the projected
//    B_initial may self-intersect; a point on the polygon counts as inside): the surface patch
//    the polygon bounds, found without touching the rest of the cloud.
// 4. The gaps of the projected patch: connected regions inside the polygon farther than
//    epsilon / 2 from every point of it, each with its largest empty circle (Voronoi vertices).
//    With normals and a minimal hole radius (DIFFERENCE, speed), steps 3-4 run only for the
//    classes whose polygon holds a gap site nothing accounts for yet (Gap_record), smallest
//    polygons first; the others take the gaps already found: a random cloud's thousands of
//    sampling-gap classes grow no patch.
// Then, once for all edges (DIFFERENCE, see match_holes): an essential cycle built from the
// forest may enclose several holes (it is a sum of hole classes), and taking each cycle's
// largest gap would report one hole twice and miss another. The holes are shared out by a
// matching; the hole centre c of an edge is the largest empty circle of its matched gap.
// 5. B_min = the shortest cycle of the region graph (complex edges among B_initial and
//    P_interior) that crosses the ray from c towards +x an odd number of times: Dijkstra on the
//    two-layer cover of the region graph, a crossing edge switching layers (in parallel again).
// Every geometric decision (point in polygon, ray crossing) is an exact predicate of CGAL's
// Epick kernel on the projected double coordinates, with one half-open crossing rule shared by
// the polygon test and the cover, so B_initial crosses the ray from c an odd number of times
// exactly when c is inside the polygon.
#include <holes3d/core/topological_boundary.h>

#include <holes3d/internal/disjoint_sets.h>
#include <holes3d/internal/plane_projection.h>
#include <holes3d/internal/surface_patch.h>

#include "enclosure_bound.h"
#include "gap_sites.h"
#include "parallel_for.h"
#include "release_memory.h"
#include "tree_path.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

namespace holes3d {

namespace {

using internal::crosses_ray;
using internal::distance;
using internal::fit_plane;
using internal::Gap;
using internal::Kernel;
using internal::pi;
using internal::Plane_frame;
using internal::Point_2;
using internal::Polygon_2;

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();

/// The spanning forest rooted at the smallest id of each tree: the path between two vertices
/// is found by climbing to their lowest common ancestor, in time linear in its length.
class Rooted_forest
{
public:
  Rooted_forest(const Rips_complex_2& complex, const std::vector<Edge_id>& forest_edges)
      : parent_(complex.number_of_vertices(), none), depth_(complex.number_of_vertices(), 0),
        root_(complex.number_of_vertices(), none)
  {
    const std::size_t n = complex.number_of_vertices();
    std::vector<std::size_t> offsets(n + 1, 0);
    for (Edge_id e : forest_edges) {
      ++offsets[complex.edges()[e].u + 1];
      ++offsets[complex.edges()[e].v + 1];
    }
    for (std::size_t i = 0; i < n; ++i)
      offsets[i + 1] += offsets[i];
    std::vector<Point_id> adjacent(offsets[n]);
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for (Edge_id e : forest_edges) {
      const Rips_edge& edge = complex.edges()[e];
      adjacent[fill[edge.u]++] = edge.v;
      adjacent[fill[edge.v]++] = edge.u;
    }
    std::vector<Point_id> queue;
    for (std::size_t root = 0; root < n; ++root) {
      if (parent_[root] != none)
        continue;
      parent_[root] = static_cast<Point_id>(root);
      queue.assign(1, static_cast<Point_id>(root));
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const Point_id p = queue[head];
        root_[p] = static_cast<Point_id>(root);
        for (std::size_t i = offsets[p]; i < offsets[p + 1]; ++i) {
          const Point_id q = adjacent[i];
          if (parent_[q] != none)
            continue;
          parent_[q] = p;
          depth_[q] = depth_[p] + 1;
          queue.push_back(q);
        }
      }
    }
  }

  bool same_tree(Point_id u, Point_id v) const { return root_[u] == root_[v]; }
  /// The root of v's tree: one id per connected piece of the complex.
  Point_id root(Point_id v) const { return root_[v]; }

  /// The vertices of the tree path from u to v, both included.
  /// \pre same_tree(u, v).
  std::vector<Point_id> path(Point_id u, Point_id v) const
  {
    return internal::tree_path(parent_, depth_, u, v);
  }

private:
  std::vector<Point_id> parent_;
  std::vector<std::uint32_t> depth_;
  std::vector<Point_id> root_;
};

/// B_initial and P_interior, B_initial first, with their projections.
using Region = internal::Projected_points;

/// The region graph (complex edges among B_initial and P_interior) as CSR over local vertices,
/// each directed edge with its length and whether it crosses the ray from the hole centre.
struct Region_graph
{
  std::vector<std::size_t> offsets;
  std::vector<std::uint32_t> targets;
  std::vector<double> lengths;
  std::vector<char> crossing;
};

/// What one essential edge gives before the holes are shared out among the essential edges.
struct Cycle_analysis
{
  Topological_boundary boundary;
  Plane_frame frame;
  std::vector<Gap> gaps;
  /// Per gap, when the class was screened: its index among the gaps found so far, the same
  /// for every class that reuses it.
  std::vector<std::uint32_t> gap_ids;
  double initial_length = 0;
  /// B_initial's vertices: boundary.initial is held only while the class is worked on (on a
  /// 10M-point plane the 521 000 classes' forest paths together took 2.2 GB).
  std::size_t initial_size = 0;
};

using internal::Point_marks;

using Scratch = internal::Per_thread<Point_marks>;

Polygon_2 project_polygon(const Point_coordinates& points, const std::vector<Point_id>& initial,
                          const Plane_frame& frame)
{
  std::vector<Point_2> vertices;
  for (Point_id p : initial)
    vertices.push_back(frame.project(points[p]));
  return Polygon_2(std::move(vertices));
}

/// The region: B_initial (local ids 0..m-1), then P_interior, the points reached from it over
/// complex edges that stay inside the polygon: the surface patch the polygon bounds. Grown
/// again for the minimal cycle instead of kept: on a random cloud hundreds of forest paths
/// wind around a large hole, and their patches together outweigh the cloud.
Region grow_region(const Point_coordinates& points, const Rips_complex_2& complex,
                   const std::vector<Point_id>& initial, const Plane_frame& frame,
                   const Polygon_2& polygon, Point_marks& local)
{
  return internal::grow_patch(
      points, initial, frame, polygon, [&complex](Point_id p) { return complex.neighbors(p); },
      local);
}

/// Traces a class's B_initial, the forest path closed by its essential edge, unless it holds
/// it (see Cycle_analysis::initial_size).
void trace_initial(const Rips_complex_2& complex, const Rooted_forest& forest,
                   Cycle_analysis& analysis)
{
  if (analysis.boundary.initial.empty()) {
    const Rips_edge& edge = complex.edges()[analysis.boundary.essential_edge];
    analysis.boundary.initial = forest.path(edge.u, edge.v);
  }
}

/// B_initial of an essential edge, its length and plane: all a class needs before its patch.
Cycle_analysis outline_cycle(const Point_coordinates& points, const Rips_complex_2& complex,
                             const Rooted_forest& forest, Edge_id essential_edge)
{
  Cycle_analysis analysis;
  Topological_boundary& result = analysis.boundary;
  result.essential_edge = essential_edge;
  trace_initial(complex, forest, analysis);
  const std::vector<Point_id>& initial = result.initial;
  const std::size_t m = analysis.initial_size = initial.size();
  for (std::size_t i = 0; i < m; ++i)
    analysis.initial_length += distance(points[initial[i]], points[initial[(i + 1) % m]]);

  const Plane_frame& frame = analysis.frame = fit_plane(points, initial);
  result.plane_point = result.centre = frame.origin;
  result.plane_normal = frame.normal;
  return analysis;
}

/// P_interior and the gaps of an outlined class.
void find_cycle_gaps(const Point_coordinates& points, const Rips_complex_2& complex,
                     Cycle_analysis& analysis, Point_marks& local)
{
  Topological_boundary& result = analysis.boundary;
  const std::vector<Point_id>& initial = result.initial;
  const Polygon_2 polygon = project_polygon(points, initial, analysis.frame);
  const Region region = grow_region(points, complex, initial, analysis.frame, polygon, local);
  result.interior.assign(region.ids.begin() + static_cast<std::ptrdiff_t>(initial.size()),
                         region.ids.end());
  std::sort(result.interior.begin(), result.interior.end());

  // An empty circle of radius r > epsilon / 2 around c keeps every complex edge (projected
  // length <= epsilon, endpoints farther than r from c) away from c, so crossing the ray from c
  // is a well-defined winding parity for all edge cycles. Smaller gaps are what an interior
  // full of samples shows (about 0.7 s = 0.3 epsilon in a square grid, epsilon = 2.5 s),
  // and on a flat patch a round gap of radius < epsilon / 2 cannot carry an essential class: its
  // rim points lie within epsilon of each other, so they span a clique of the complex, which
  // fills it.
  analysis.gaps = internal::find_gaps(region.positions, region.ids, polygon, complex.epsilon() / 2,
                                      complex.epsilon());
}

/// Removes the gaps narrower than the mean of `min_hole_radius` over their rim (all of them
/// are kept when it is empty): a class around gaps of the sampling alone is no hole, and it
/// must cost neither the matching (every polygon holds the sampling gaps around it, so each is
/// found by many classes: 5000 classes and 350000 gaps on a 100k-point uniform plane) nor
/// memory until the end.
void drop_sampling_gaps(Cycle_analysis& analysis, const std::vector<double>& min_hole_radius)
{
  if (min_hole_radius.empty())
    return;
  const auto narrow = [&](const Gap& gap) {
    return gap.radius < internal::rim_floor(gap, min_hole_radius);
  };
  analysis.gaps.erase(std::remove_if(analysis.gaps.begin(), analysis.gaps.end(), narrow),
                      analysis.gaps.end());
  // The dropped gaps' room too: 2.4 million of them (117 MB) on a 1M-point uniform plane.
  analysis.gaps.shrink_to_fit();
}

/// Shares the holes out among the essential edges: a maximum matching of essential edges to
/// holes they enclose (a gap of their polygon), by augmenting paths in edge order, each edge
/// trying its gaps largest first. Two gaps are one hole when at least half the rim of the
/// smaller is on the rim of the other (adjacent holes share a few rim points at most) and each
/// centre lies in the other's empty circle (a small gap of the sampling at the rim of a large
/// hole shares most of its few rim points with it, yet is another hole). The
/// winding parities of the essential cycles around the holes form an invertible matrix when
/// each class is a sum of hole classes, so such a matching covers every edge; an edge left over
/// encloses only holes other classes account for: a handle or tunnel loop.
/// Returns, per edge, the index of its matched gap or `none`.
std::vector<std::uint32_t> match_holes(const std::vector<Cycle_analysis>& analyses)
{
  std::vector<std::size_t> first_gap(analyses.size() + 1, 0);
  std::vector<const Gap*> gaps;
  std::vector<std::array<double, 3>> centres;
  for (std::size_t i = 0; i < analyses.size(); ++i) {
    first_gap[i + 1] = first_gap[i] + analyses[i].gaps.size();
    for (const Gap& gap : analyses[i].gaps) {
      gaps.push_back(&gap);
      centres.push_back(analyses[i].frame.lift(gap.centre));
    }
  }
  // A gap many classes reuse is one node: its rim is counted once, not once per pair of them.
  std::vector<std::size_t> node(gaps.size());
  std::unordered_map<std::uint32_t, std::size_t> node_of_id;
  for (std::size_t i = 0, g = 0; i < analyses.size(); ++i)
    for (std::size_t j = 0; j < analyses[i].gaps.size(); ++j, ++g)
      node[g] = analyses[i].gap_ids.empty()
                    ? g
                    : node_of_id.emplace(analyses[i].gap_ids[j], g).first->second;
  std::unordered_map<Point_id, std::vector<std::size_t>> gaps_at;
  for (std::size_t g = 0; g < gaps.size(); ++g)
    if (node[g] == g)
      for (Point_id p : gaps[g]->rim)
        gaps_at[p].push_back(g);
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> shared;
  for (const auto& entry : gaps_at)
    for (std::size_t a = 0; a < entry.second.size(); ++a)
      for (std::size_t b = a + 1; b < entry.second.size(); ++b)
        ++shared[{entry.second[a], entry.second[b]}];
  internal::Disjoint_sets<> holes(gaps.size());
  for (std::size_t g = 0; g < gaps.size(); ++g)
    holes.unite(g, node[g]);
  for (const auto& [pair, count] : shared)
    if (2 * count >= std::min(gaps[pair.first]->rim.size(), gaps[pair.second]->rim.size()) &&
        distance(centres[pair.first], centres[pair.second]) <
            std::min(gaps[pair.first]->radius, gaps[pair.second]->radius))
      holes.unite(pair.first, pair.second);
  const auto hole_of = [&](std::size_t i, std::size_t g) { return holes.find(first_gap[i] + g); };

  std::vector<std::size_t> owner(first_gap.back(), none);
  std::vector<std::uint32_t> matched(analyses.size(), none);
  std::vector<char> visited;
  const std::function<bool(std::size_t)> augment = [&](std::size_t i) {
    for (std::uint32_t g = 0; g < analyses[i].gaps.size(); ++g) {
      const std::size_t hole = hole_of(i, g);
      if (visited[hole])
        continue;
      visited[hole] = 1;
      if (owner[hole] == none || augment(owner[hole])) {
        owner[hole] = i;
        matched[i] = g;
        return true;
      }
    }
    return false;
  };
  for (std::size_t i = 0; i < analyses.size(); ++i) {
    if (analyses[i].gaps.empty())
      continue;
    visited.assign(first_gap.back(), 0);
    augment(i);
  }
  return matched;
}

/// A lower bound on the length of a closed curve through a point at distance rho from c that
/// winds an odd number of times around c without entering the disc of radius `inner` around c.
/// The winding number is odd on the whole disc, so the curve's convex hull contains the disc
/// and the point, and the curve is at least as long as the hull of those two: the belt of two
/// tangents and the far arc.
double belt_length(double rho, double inner)
{
  if (rho <= inner)
    return 2 * pi * inner;
  return 2 * std::sqrt(rho * rho - inner * inner) + 2 * inner * (pi - std::acos(inner / rho));
}

/// A vertex seen from c: its angle from the ray in (0, 2 pi] (on the ray it lies below it, as
/// the crossing rule says), its tangent's length to the disc of radius `inner` about c and the
/// angle the tangent point makes with it.
struct Around_centre
{
  Around_centre() = default;
  Around_centre(const Point_2& x, const Point_2& c, double inner)
  {
    const double dx = x.x() - c.x(), dy = x.y() - c.y();
    theta = std::atan2(dy, dx);
    if (dy > 0)
      theta = std::max(theta, std::numeric_limits<double>::min());
    else if (theta <= 0)
      theta += 2 * pi;
    const double rho = std::max(std::sqrt(dx * dx + dy * dy), inner);
    tangent = std::sqrt(rho * rho - inner * inner);
    alpha = rho > 0 ? std::acos(std::min(1.0, inner / rho)) : pi / 2;
  }
  bool known() const { return theta > 0; }
  double theta = -1; // none yet
  double tangent = 0;
  double alpha = 0;
};

/// A lower bound on the rest of a walk at b in `layer` that must end at s in layer 1. The
/// walk so far swept theta_b - theta_s + 2 pi layer about c, modulo 4 pi (each ray crossing
/// switches the layer), and the whole walk sweeps an odd multiple of 2 pi, so the rest sweeps
/// psi = 2 pi (1 - layer) - (theta_b - theta_s) modulo 4 pi, never entering the disc of
/// `inner`: at least the straight line when the disc does not block it, else two tangents and
/// the arc between. Rounded down a little: the angles are rounded.
double return_bound(const Around_centre& b, const Around_centre& s, const Point_2& b_position,
                    const Point_2& s_position, std::uint32_t layer, double inner)
{
  constexpr double safety = 1 - 1e-9;
  double psi = 2 * pi * (1 - double(layer)) - (b.theta - s.theta);
  psi = std::abs(psi - 4 * pi * std::round(psi / (4 * pi)));
  const double unblocked = b.alpha + s.alpha;
  if (psi <= unblocked)
    return safety * std::sqrt(CGAL::squared_distance(b_position, s_position));
  return safety * (b.tangent + s.tangent + inner * (psi - unblocked));
}

/// The shortest closed walk of the region graph through some source crossing the ray an odd
/// number of times, if shorter than `bound`; local vertices in walk order, from the source.
/// Sources are the lower endpoints of the crossing edges, which every such walk visits. No edge
/// comes closer to c than `inner`, so a walk through a vertex is at least its belt length:
/// sources are taken by increasing belt length while it is below the best length found, and a
/// vertex is left when the walk to it and the least return (return_bound) reach it. A walk
/// through a vertex also encloses the empty star about c (Enclosure_bound), a tighter bound
/// around an elongated hole: sources and vertices whose bound reaches the best length found
/// are skipped. Skipping them changes no result: they lie on no shorter walk.
std::vector<std::uint32_t> shortest_odd_cycle(const Region_graph& graph,
                                              const std::vector<Point_2>& positions,
                                              const Point_2& centre, double inner, double bound)
{
  const std::size_t n = positions.size();
  std::vector<double> belt(n);
  for (std::size_t a = 0; a < n; ++a)
    belt[a] = belt_length(std::sqrt(CGAL::squared_distance(positions[a], centre)), inner);
  // Both bounds are computed when first needed: around a small hole one search often ends it.
  std::vector<Around_centre> around(n);
  const auto seen_from_centre = [&](std::uint32_t a) -> const Around_centre& {
    if (!around[a].known())
      around[a] = Around_centre(positions[a], centre, inner);
    return around[a];
  };
  // The hull once a cycle is found: its length then caps the star and leaves few vertices
  // usable (the first search's bound, B_initial's length, leaves most of the region).
  std::optional<internal::Enclosure_bound> enclosure;
  std::vector<double> enclosing(n, -1);
  std::vector<std::uint32_t> best;
  const auto skipped = [&](std::uint32_t a) {
    if (belt[a] >= bound)
      return true;
    if (best.empty())
      return false;
    if (!enclosure) {
      std::vector<char> usable(n);
      for (std::size_t v = 0; v < n; ++v)
        usable[v] = belt[v] < bound;
      enclosure.emplace(positions, graph.offsets, graph.targets, usable, centre, bound / 2);
    }
    if (enclosing[a] < 0)
      enclosing[a] = enclosure->through(positions[a]);
    return enclosing[a] >= bound;
  };
  std::vector<std::pair<double, std::uint32_t>> sources;
  for (std::uint32_t a = 0; a < n; ++a)
    for (std::size_t k = graph.offsets[a]; k < graph.offsets[a + 1]; ++k)
      if (graph.crossing[k] && positions[a].y() <= centre.y()) {
        sources.emplace_back(belt[a], a);
        break;
      }
  std::sort(sources.begin(), sources.end());

  std::vector<double> distance(2 * n, infinity);
  std::vector<std::uint32_t> predecessor(2 * n, none);
  std::vector<std::uint32_t> touched;
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  for (const auto& [source_belt, s] : sources) {
    if (source_belt >= bound)
      break;
    if (skipped(s))
      continue;
    for (std::uint32_t node : touched) {
      distance[node] = infinity;
      predecessor[node] = none;
    }
    touched.clear();
    heap = {};
    // Node 2 a + layer; crossing the ray switches the layer.
    const std::uint32_t start = 2 * s, target = 2 * s + 1;
    distance[start] = 0;
    touched.push_back(start);
    heap.emplace(0.0, start);
    while (!heap.empty()) {
      const auto [d, node] = heap.top();
      heap.pop();
      if (d >= bound)
        break;
      if (d > distance[node])
        continue;
      if (node == target) {
        bound = d;
        best.clear();
        for (std::uint32_t x = predecessor[target]; x != start; x = predecessor[x])
          best.push_back(x / 2);
        best.push_back(s);
        std::reverse(best.begin(), best.end());
        break;
      }
      const std::uint32_t a = node / 2, layer = node % 2;
      for (std::size_t k = graph.offsets[a]; k < graph.offsets[a + 1]; ++k) {
        const std::uint32_t b = graph.targets[k];
        const double nd = d + graph.lengths[k];
        // The walk still has to come back from b to s, and it passes through b.
        const std::uint32_t next = 2 * b + (graph.crossing[k] ? 1 - layer : layer);
        if (nd + return_bound(seen_from_centre(b), seen_from_centre(s), positions[b], positions[s],
                              next % 2, inner) >=
                bound ||
            skipped(b))
          continue;
        if (nd < distance[next]) {
          if (distance[next] == infinity)
            touched.push_back(next);
          distance[next] = nd;
          predecessor[next] = node;
          heap.emplace(nd, next);
        }
      }
    }
  }
  return best;
}

/// Cuts a closed walk at a repeated vertex into two closed walks, keeping the one with an odd
/// number of crossings (the parities of the parts add up), until the walk is a simple cycle.
/// Only zero-length edges (duplicate points) can make a shortest walk repeat a vertex.
void make_simple(std::vector<std::uint32_t>& walk, const std::vector<Point_2>& positions,
                 const Point_2& centre)
{
  for (bool repeated = true; repeated;) {
    repeated = false;
    std::unordered_map<std::uint32_t, std::size_t> seen;
    for (std::size_t j = 0; j < walk.size() && !repeated; ++j) {
      const auto [it, inserted] = seen.emplace(walk[j], j);
      if (inserted)
        continue;
      const auto i = static_cast<std::ptrdiff_t>(it->second);
      const auto end = static_cast<std::ptrdiff_t>(j);
      bool odd = false;
      for (std::ptrdiff_t k = i; k < end; ++k)
        odd = odd != crosses_ray(positions[walk[k]], positions[walk[k + 1]], centre);
      if (odd)
        walk = std::vector<std::uint32_t>(walk.begin() + i, walk.begin() + end);
      else
        walk.erase(walk.begin() + i, walk.begin() + end);
      repeated = true;
    }
  }
}

/// The region graph: complex edges among the region's vertices, as CSR over local ids.
/// \pre `local` maps every region vertex to its local id.
Region_graph make_region_graph(const Point_coordinates& points, const Rips_complex_2& complex,
                               const Region& region, const Point_2& centre,
                               const Point_marks& local)
{
  Region_graph graph;
  graph.offsets.push_back(0);
  for (std::uint32_t a = 0; a < region.ids.size(); ++a) {
    const Point_id p = region.ids[a];
    for (Point_id q : complex.neighbors(p)) {
      const std::uint32_t b = local[q];
      if (b == Point_marks::unseen || b == Point_marks::outside)
        continue;
      graph.targets.push_back(b);
      // From the coordinates: neighbours have nearby ids, edge ids are scattered.
      graph.lengths.push_back(distance(points[p], points[q]));
      graph.crossing.push_back(crosses_ray(region.positions[a], region.positions[b], centre));
    }
    graph.offsets.push_back(graph.targets.size());
  }
  return graph;
}

/// The region graph with the shortcut edges {p, n} added (thesis Algorithm 3-1): p on B_min, n
/// one of its max-angle vertices in the region. They may be longer than epsilon (N_k reaches
/// beyond the ball), so `inner` shrinks to the distance from c of the closest one.
Region_graph add_shortcuts(const Point_coordinates& points, const Region& region,
                           const Region_graph& graph, const std::vector<std::uint32_t>& cycle,
                           const std::vector<std::array<Point_id, 2>>& shortcut_vertices,
                           const Point_2& centre, const Point_marks& local, double& inner)
{
  std::vector<std::vector<std::uint32_t>> extra(region.ids.size());
  for (std::uint32_t a : cycle)
    for (Point_id n : shortcut_vertices[region.ids[a]]) {
      const std::uint32_t b = local[n];
      if (n == region.ids[a] || b == Point_marks::unseen || b == Point_marks::outside)
        continue;
      const auto begin = graph.targets.begin() + static_cast<std::ptrdiff_t>(graph.offsets[a]);
      const auto end = graph.targets.begin() + static_cast<std::ptrdiff_t>(graph.offsets[a + 1]);
      if (std::find(begin, end, b) != end)
        continue;
      extra[a].push_back(b);
      extra[b].push_back(a);
      const Kernel::Segment_2 segment(region.positions[a], region.positions[b]);
      inner = std::min(inner, std::sqrt(CGAL::squared_distance(segment, centre)));
    }
  Region_graph result;
  result.offsets.push_back(0);
  for (std::uint32_t a = 0; a < region.ids.size(); ++a) {
    std::sort(extra[a].begin(), extra[a].end());
    extra[a].erase(std::unique(extra[a].begin(), extra[a].end()), extra[a].end());
    for (std::size_t k = graph.offsets[a]; k < graph.offsets[a + 1]; ++k) {
      result.targets.push_back(graph.targets[k]);
      result.lengths.push_back(graph.lengths[k]);
      result.crossing.push_back(graph.crossing[k]);
    }
    for (std::uint32_t b : extra[a]) {
      result.targets.push_back(b);
      result.lengths.push_back(distance(points[region.ids[a]], points[region.ids[b]]));
      result.crossing.push_back(crosses_ray(region.positions[a], region.positions[b], centre));
    }
    result.offsets.push_back(result.targets.size());
  }
  return result;
}

double cycle_length(const Point_coordinates& points, const std::vector<Point_id>& cycle)
{
  double length = 0;
  for (std::size_t i = 0; i < cycle.size(); ++i)
    length += distance(points[cycle[i]], points[cycle[(i + 1) % cycle.size()]]);
  return length;
}

/// Turns the region's projection about the gap's centre so that the ray towards +x meets the
/// rim where it is farthest: every winding cycle crosses the ray whatever its direction, but
/// the search starts from each crossing edge whose belt length is below the best cycle, and
/// beyond the far rim of an elongated hole the belt lengths are already close to it.
void point_ray_at_far_rim(Region& region, const Gap& gap, const Point_marks& local)
{
  double farthest = 0;
  Point_2 far = gap.centre;
  for (Point_id p : gap.rim) {
    const std::uint32_t a = local[p];
    if (a == Point_marks::unseen || a == Point_marks::outside)
      continue;
    const Point_2& x = region.positions[a];
    const double d = CGAL::squared_distance(x, gap.centre);
    // Ties by position, not by id: the same direction whatever the points' order.
    if (d > farthest || (d == farthest && farthest > 0 && x < far)) {
      farthest = d;
      far = x;
    }
  }
  if (!(farthest > 0))
    return;
  const double length = std::sqrt(farthest);
  const double cos = (far.x() - gap.centre.x()) / length;
  const double sin = (far.y() - gap.centre.y()) / length;
  for (Point_2& x : region.positions) {
    const double dx = x.x() - gap.centre.x(), dy = x.y() - gap.centre.y();
    x = Point_2(gap.centre.x() + cos * dx + sin * dy, gap.centre.y() - sin * dx + cos * dy);
  }
}

/// B_min around the centre of the matched gap, and its constriction when shortcut vertices are
/// given. B_initial is a closed walk of the region graph crossing the ray an odd number of times
/// (the centre is inside the polygon): it is the incumbent, replaced only by a strictly shorter
/// cycle; B_min is in turn the incumbent of the constriction.
void find_minimal_cycle(const Point_coordinates& points, const Rips_complex_2& complex,
                        const Rooted_forest& forest,
                        const std::vector<std::array<Point_id, 2>>& shortcut_vertices,
                        Cycle_analysis& analysis, const Gap& gap, bool reused, Point_marks& local)
{
  trace_initial(complex, forest, analysis);
  Topological_boundary& result = analysis.boundary;
  result.is_hole = true;
  result.empty_radius = gap.radius;
  result.centre = analysis.frame.lift(gap.centre);
  const std::size_t m = result.initial.size();
  Region region = grow_region(points, complex, result.initial, analysis.frame,
                              project_polygon(points, result.initial, analysis.frame), local);
  result.interior.assign(region.ids.begin() + static_cast<std::ptrdiff_t>(m), region.ids.end());
  std::sort(result.interior.begin(), result.interior.end());
  for (std::uint32_t a = 0; a < region.ids.size(); ++a)
    local.set(region.ids[a], a);
  point_ray_at_far_rim(region, gap, local);
  const Region_graph graph = make_region_graph(points, complex, region, gap.centre, local);
  // Region vertices are at least gap.radius from c and projected edges at most epsilon long,
  // so no edge comes closer to c than this. A gap another class found was measured in that
  // class's plane: here its vertices may come closer.
  double empty_radius = gap.radius;
  if (reused)
    for (const Point_2& x : region.positions)
      empty_radius = std::min(empty_radius, std::sqrt(CGAL::squared_distance(x, gap.centre)));
  const double epsilon = complex.epsilon();
  double inner = std::sqrt(std::max(0.0, empty_radius * empty_radius - epsilon * epsilon / 4));
  std::vector<std::uint32_t> cycle =
      shortest_odd_cycle(graph, region.positions, gap.centre, inner, analysis.initial_length);
  if (cycle.empty()) {
    result.minimal = result.initial;
    for (std::uint32_t a = 0; a < result.initial.size(); ++a)
      cycle.push_back(a);
  } else {
    make_simple(cycle, region.positions, gap.centre);
    for (std::uint32_t r : cycle)
      result.minimal.push_back(region.ids[r]);
  }
  result.constricted = result.minimal;
  if (!shortcut_vertices.empty()) {
    const Region_graph enlarged =
        add_shortcuts(points, region, graph, cycle, shortcut_vertices, gap.centre, local, inner);
    std::vector<std::uint32_t> tighter = shortest_odd_cycle(
        enlarged, region.positions, gap.centre, inner, cycle_length(points, result.minimal));
    if (!tighter.empty()) {
      make_simple(tighter, region.positions, gap.centre);
      result.constricted.clear();
      for (std::uint32_t r : tighter)
        result.constricted.push_back(region.ids[r]);
    }
  }
  local.clear();
}

/// What the gap sites tell of a class before its patch is grown.
struct Class_screen
{
  /// The gap sites whose centre its projected polygon holds (boundary included).
  std::vector<std::uint32_t> sites;
  /// A vertex's normal more than 60 degrees off the polygon's plane: the surface does not lie
  /// flat under the polygon (a tube's ring), so its projection may show a gap that no site's
  /// tangent plane shows.
  bool steep = false;
};

Class_screen screen_class(const Point_coordinates& points, const Normal_vectors& normals,
                          const internal::Gap_sites& sites, const Cycle_analysis& analysis)
{
  constexpr double min_facing = 0.5; // cos 60 degrees
  Class_screen screen;
  const std::vector<Point_id>& initial = analysis.boundary.initial;
  const Plane_frame& frame = analysis.frame;
  std::array<double, 3> low = points[initial.front()], high = low;
  double off_plane = 0;
  for (Point_id p : initial) {
    for (std::size_t a = 0; a < 3; ++a) {
      low[a] = std::min(low[a], points[p][a]);
      high[a] = std::max(high[a], points[p][a]);
    }
    const internal::Vector_3& n = normals[p];
    if (!(std::abs(internal::dot(n, frame.normal)) >= min_facing * std::sqrt(internal::dot(n, n))))
      screen.steep = true;
    const internal::Vector_3 d = {points[p][0] - frame.origin[0], points[p][1] - frame.origin[1],
                                  points[p][2] - frame.origin[2]};
    off_plane = std::max(off_plane, std::abs(internal::dot(d, frame.normal)));
  }
  if (screen.steep)
    return screen;
  const Polygon_2 polygon = project_polygon(points, initial, frame);
  // A centre inside the polygon may stand off its plane (a cap): the box reaches as far along
  // the normal as the polygon is wide.
  const double reach =
      std::hypot(polygon.x_max() - polygon.x_min(), polygon.y_max() - polygon.y_min()) + off_plane;
  for (std::size_t a = 0; a < 3; ++a) {
    low[a] -= reach * std::abs(frame.normal[a]) + off_plane;
    high[a] += reach * std::abs(frame.normal[a]) + off_plane;
  }
  // A site whose point projects outside the polygon is in no patch of the class, so it
  // witnesses none of its gaps (each kept gap has sites on its rim in the patch): waiting for
  // it to be known would only have every class around it grow its patch (at 3M points two
  // such sites next to a few long forest paths made 478 classes of up to a million points
  // grow theirs).
  sites.for_each_in_box(low, high, [&](std::size_t s) {
    if (polygon.contains(frame.project(sites[s].centre)) &&
        polygon.contains(frame.project(sites[s].position)))
      screen.sites.push_back(static_cast<std::uint32_t>(s));
  });
  std::sort(screen.sites.begin(), screen.sites.end());
  return screen;
}

/// A gap found in one class's patch, in 3D so that other classes can test it.
struct Known_gap
{
  std::array<double, 3> centre;
  double radius;
  std::vector<Point_id> rim;
};

/// What the analysed classes have found: their gaps, and for each gap site whose centre one of
/// their polygons holds, with its point in that patch, the gaps on whose rim the point lies
/// (maybe none). A site's centre is in a gap's core (farther than epsilon / 2 from every
/// point), which no complex edge reaches into: a polygon holding the centre holds the core,
/// so its patch shows the gap. A class whose sites are all known therefore holds exactly the
/// known gaps whose centres it encloses.
class Gap_record
{
public:
  explicit Gap_record(std::size_t sites) : entry_(sites, none) {}

  bool knows(std::uint32_t site) const { return entry_[site] != none; }

  /// Records that no kept gap lies at a site.
  void know_no_gap(std::uint32_t site) { entry(site); }

  bool explains(const std::vector<std::uint32_t>& sites) const
  {
    return std::all_of(sites.begin(), sites.end(), [&](std::uint32_t s) { return knows(s); });
  }

  /// The gaps of a class whose sites are all known, widest first.
  void reuse(const Point_coordinates& points, const Rips_complex_2& complex,
             const Rooted_forest& forest, Cycle_analysis& analysis,
             const std::vector<std::uint32_t>& sites) const
  {
    std::vector<std::uint32_t> ids;
    for (std::uint32_t s : sites)
      ids.insert(ids.end(), entries_[entry_[s]].begin(), entries_[entry_[s]].end());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    if (ids.empty())
      return;
    trace_initial(complex, forest, analysis);
    const Polygon_2 polygon = project_polygon(points, analysis.boundary.initial, analysis.frame);
    internal::release_memory(analysis.boundary.initial);
    std::vector<std::pair<double, std::uint32_t>> inside;
    for (std::uint32_t id : ids)
      if (polygon.has_odd_crossings(analysis.frame.project(gaps_[id].centre)))
        inside.emplace_back(-gaps_[id].radius, id);
    std::sort(inside.begin(), inside.end());
    for (const auto& [negated_radius, id] : inside) {
      analysis.gaps.push_back(
          Gap{analysis.frame.project(gaps_[id].centre), -negated_radius, gaps_[id].rim});
      analysis.gap_ids.push_back(id);
    }
  }

  /// Records an analysed class's gaps and what its patch tells of its sites, and lets the
  /// patch and B_initial go (the minimal cycle's search grows them again).
  void record(const internal::Gap_sites& all_sites, Cycle_analysis& analysis,
              const std::vector<std::uint32_t>& sites)
  {
    const auto base = static_cast<std::uint32_t>(gaps_.size());
    for (std::uint32_t t = 0; t < analysis.gaps.size(); ++t) {
      const Gap& gap = analysis.gaps[t];
      gaps_.push_back(Known_gap{analysis.frame.lift(gap.centre), gap.radius, gap.rim});
      analysis.gap_ids.push_back(base + t);
    }
    const std::vector<Point_id>& interior = analysis.boundary.interior;
    std::vector<Point_id> initial = analysis.boundary.initial;
    std::sort(initial.begin(), initial.end());
    for (std::uint32_t s : sites) {
      const Point_id p = all_sites[s].point;
      if (!std::binary_search(interior.begin(), interior.end(), p) &&
          !std::binary_search(initial.begin(), initial.end(), p))
        continue;
      std::vector<std::uint32_t>& gaps_here = entry(s);
      for (std::uint32_t t = 0; t < analysis.gaps.size(); ++t)
        if (std::binary_search(analysis.gaps[t].rim.begin(), analysis.gaps[t].rim.end(), p))
          gaps_here.push_back(base + t);
    }
    internal::release_memory(analysis.boundary.interior);
    internal::release_memory(analysis.boundary.initial);
  }

private:
  /// The known gaps at a site, made known (with none) if it was not.
  std::vector<std::uint32_t>& entry(std::uint32_t site)
  {
    if (entry_[site] == none) {
      entry_[site] = static_cast<std::uint32_t>(entries_.size());
      entries_.emplace_back();
    }
    return entries_[entry_[site]];
  }

  std::vector<Known_gap> gaps_;
  std::vector<std::uint32_t> entry_;
  std::vector<std::vector<std::uint32_t>> entries_;
};

/// The gaps of every class, each class's patch grown only while the gap sites inside its
/// polygon are not all known (see Gap_record); `reused` marks the classes given known gaps.
/// False when `progress` stopped it.
template <class InParts>
bool screen_classes(const Point_coordinates& points, const Rips_complex_2& complex,
                    const Rooted_forest& forest, const Persistence& persistence,
                    const Normal_vectors& normals, const std::vector<double>& min_hole_radius,
                    Execution execution, const std::function<bool(double)>& progress,
                    const InParts& in_parts, Scratch& scratch,
                    std::vector<Cycle_analysis>& analyses, std::vector<char>& reused)
{
  const std::size_t k = analyses.size();
  constexpr double analysis_share = 0.9;
  // The sites' disc: no wider than a kept gap (epsilon / 2, and min_hole_radius around the
  // site less a margin: a gap's floor is the mean over its rim). A gap in a plane tilted
  // from the tangent one looks narrower there, never wider.
  constexpr double site_margin = 0.9;
  std::vector<double> site_radius(points.size());
  internal::parallel_for(points.size(), execution, [&](std::size_t p) {
    double floor = min_hole_radius[p];
    for (Point_id q : complex.neighbors(static_cast<Point_id>(p)))
      floor = std::min(floor, min_hole_radius[q]);
    site_radius[p] = std::max(site_margin * floor, complex.epsilon() / 2);
  });
  const internal::Gap_sites sites(points, complex, normals, site_radius, execution);
  std::vector<Class_screen> screens(k);
  constexpr double screen_share = 0.1;
  if (!in_parts(0.0, screen_share, [&](std::size_t i) {
        analyses[i] = outline_cycle(points, complex, forest, persistence.essential_edges[i]);
        screens[i] = screen_class(points, normals, sites, analyses[i]);
        internal::release_memory(analyses[i].boundary.initial);
      }))
    return false;
  // Small polygons first: their patches are small, and the gaps they find stand for those of
  // the larger classes around them. Patches grow in parallel batches; a class whose unknown
  // sites a class of the batch will see waits for the next batch's decisions.
  std::vector<std::uint32_t> order(k);
  for (std::uint32_t i = 0; i < k; ++i)
    order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return std::make_pair(analyses[a].initial_size, a) <
           std::make_pair(analyses[b].initial_size, b);
  });
  Gap_record record(sites.size());
  // Most sites border only gaps of the sampling, which a small patch around them shows: those
  // are known before any class's patch. A site that the 3 epsilon patch leaves open gets one of
  // 6 epsilon: an elongated sampling gap not held by any small polygon otherwise had the first
  // large class around it grow its patch (1M plane: 28 classes of 5 600-9 800 vertices).
  std::vector<char> narrow_only(sites.size());
  internal::parallel_for(sites.size(), execution, [&](std::size_t s) {
    narrow_only[s] = internal::borders_only_narrow_gaps(points, complex, normals, min_hole_radius,
                                                        site_margin, sites[s], scratch.local()) ||
                     internal::borders_only_narrow_gaps(points, complex, normals, min_hole_radius,
                                                        site_margin, sites[s], scratch.local(), 6);
  });
  // Patches grow over complex edges from their cycle, so a site on a piece of the cloud that
  // holds no class (a lone point, a pair) lies in no patch: it borders no gap a class keeps.
  // Left unknown, it would have every class around it grow its patch.
  std::vector<char> holds_class(points.size(), 0);
  for (Edge_id e : persistence.essential_edges)
    holds_class[forest.root(complex.edges()[e].u)] = 1;
  for (std::uint32_t s = 0; s < sites.size(); ++s)
    if (narrow_only[s] || !holds_class[forest.root(sites[s].point)])
      record.know_no_gap(s);
  std::vector<char> pending(sites.size(), 0);
  std::vector<std::uint32_t> waiting, analysed, reusing;
  constexpr std::size_t batch = 256;
  for (std::size_t next = 0; next < k || !waiting.empty();) {
    analysed.clear();
    reusing.clear();
    for (std::uint32_t i : waiting)
      (record.explains(screens[i].sites) ? reusing : analysed).push_back(i);
    waiting.clear();
    while (next < k && analysed.size() < batch) {
      const std::uint32_t i = order[next++];
      const std::vector<std::uint32_t>& own = screens[i].sites;
      if (screens[i].steep) {
        analysed.push_back(i);
      } else if (record.explains(own)) {
        reusing.push_back(i);
      } else if (std::all_of(own.begin(), own.end(),
                             [&](std::uint32_t s) { return pending[s] || record.knows(s); })) {
        waiting.push_back(i);
      } else {
        analysed.push_back(i);
        for (std::uint32_t s : own)
          pending[s] = 1;
      }
    }
    internal::parallel_for(
        analysed.size(), execution,
        [&](std::size_t j) {
          trace_initial(complex, forest, analyses[analysed[j]]);
          find_cycle_gaps(points, complex, analyses[analysed[j]], scratch.local());
          drop_sampling_gaps(analyses[analysed[j]], min_hole_radius);
        },
        internal::Body_lengths::uneven);
    internal::parallel_for(reusing.size(), execution, [&](std::size_t j) {
      record.reuse(points, complex, forest, analyses[reusing[j]], screens[reusing[j]].sites);
      reused[reusing[j]] = 1;
    });
    for (std::uint32_t i : analysed) {
      record.record(sites, analyses[i], screens[i].sites);
      for (std::uint32_t s : screens[i].sites)
        pending[s] = 0;
    }
    if (progress && !progress(screen_share + (analysis_share - screen_share) *
                                                 double(next - waiting.size()) / double(k)))
      return false;
  }
  return true;
}

/// Which classes extract_boundaries returns.
enum class Classes { all, holes };

std::vector<Topological_boundary>
extract_boundaries(const Point_coordinates& points, const Rips_complex_2& complex,
                   const Persistence& persistence, Execution execution,
                   const std::vector<std::array<Point_id, 2>>& shortcut_vertices,
                   const std::vector<double>& min_hole_radius, const Normal_vectors& normals,
                   const std::function<bool(double)>& progress, Classes classes)
{
  if (points.size() != complex.number_of_vertices())
    throw std::invalid_argument("extract_topological_boundaries: the cloud has " +
                                std::to_string(points.size()) + " points, the complex " +
                                std::to_string(complex.number_of_vertices()) + " vertices");
  for (const std::vector<Edge_id>* edges :
       {&persistence.forest_edges, &persistence.essential_edges})
    for (Edge_id e : *edges)
      if (e >= complex.number_of_edges())
        throw std::invalid_argument("extract_topological_boundaries: persistence names edge " +
                                    std::to_string(e) + ", the complex has " +
                                    std::to_string(complex.number_of_edges()));
  if (!shortcut_vertices.empty() && shortcut_vertices.size() != points.size())
    throw std::invalid_argument(
        "extract_topological_boundaries: " + std::to_string(shortcut_vertices.size()) +
        " shortcut vertex pairs for " + std::to_string(points.size()) + " points");
  if (!min_hole_radius.empty() && min_hole_radius.size() != points.size())
    throw std::invalid_argument(
        "extract_topological_boundaries: " + std::to_string(min_hole_radius.size()) +
        " minimal hole radii for " + std::to_string(points.size()) + " points");
  if (!normals.empty() && normals.size() != points.size())
    throw std::invalid_argument(
        "extract_topological_boundaries: " + std::to_string(normals.size()) + " normals for " +
        std::to_string(points.size()) + " points");
  for (const std::array<Point_id, 2>& pair : shortcut_vertices)
    for (Point_id q : pair)
      if (q >= points.size())
        throw std::invalid_argument("extract_topological_boundaries: shortcut vertex " +
                                    std::to_string(q) + " is not a point id (" +
                                    std::to_string(points.size()) + " points)");
  const std::size_t k = persistence.essential_edges.size();
  if (k == 0)
    return {};
  const Rooted_forest forest(complex, persistence.forest_edges);
  for (Edge_id e : persistence.essential_edges)
    if (!forest.same_tree(complex.edges()[e].u, complex.edges()[e].v))
      throw std::invalid_argument("extract_topological_boundaries: essential edge " +
                                  std::to_string(e) + " joins two trees of the forest");
  // In tenths, each in parallel, progress reported between them.
  constexpr std::size_t parts = 10;
  const auto in_parts = [&](double done, double share, const auto& body) {
    for (std::size_t part = 0; part < parts; ++part) {
      const std::size_t begin = k * part / parts, end = k * (part + 1) / parts;
      internal::parallel_for(
          end - begin, execution, [&](std::size_t i) { body(begin + i); },
          internal::Body_lengths::uneven);
      if (progress && !progress(done + share * double(part + 1) / double(parts)))
        return false;
    }
    return true;
  };
  std::vector<Cycle_analysis> analyses(k);
  std::vector<char> reused(k, 0);
  Scratch scratch([&points] { return Point_marks(points.size()); });
  constexpr double analysis_share = 0.9;
  if (normals.empty() || min_hole_radius.empty()) {
    // Every class grows its patch; only matched ones search a minimal cycle.
    if (!in_parts(0.0, analysis_share, [&](std::size_t i) {
          analyses[i] = outline_cycle(points, complex, forest, persistence.essential_edges[i]);
          find_cycle_gaps(points, complex, analyses[i], scratch.local());
          drop_sampling_gaps(analyses[i], min_hole_radius);
          internal::release_memory(analyses[i].boundary.initial);
        }))
      return {};
  } else {
    if (!screen_classes(points, complex, forest, persistence, normals, min_hole_radius, execution,
                        progress, in_parts, scratch, analyses, reused))
      return {};
  }
  const std::vector<std::uint32_t> matched = match_holes(analyses);
  // Few classes are holes, each a long search: they run side by side, in up to ten parts of
  // at least eight, not in tenths of k (most tenths would hold one search).
  std::vector<std::size_t> holes;
  for (std::size_t i = 0; i < k; ++i)
    if (matched[i] != none)
      holes.push_back(i);
  const std::size_t searched_parts = std::max<std::size_t>(1, std::min(parts, holes.size() / 8));
  for (std::size_t part = 0; part < searched_parts; ++part) {
    const std::size_t begin = holes.size() * part / searched_parts;
    const std::size_t end = holes.size() * (part + 1) / searched_parts;
    internal::parallel_for(
        end - begin, execution,
        [&](std::size_t j) {
          const std::size_t i = holes[begin + j];
          find_minimal_cycle(points, complex, forest, shortcut_vertices, analyses[i],
                             analyses[i].gaps[matched[i]], reused[i] != 0, scratch.local());
        },
        internal::Body_lengths::uneven);
    if (progress && !progress(analysis_share +
                              (1 - analysis_share) * double(part + 1) / double(searched_parts)))
      return {};
  }
  std::vector<Topological_boundary> boundaries;
  if (classes == Classes::holes) {
    for (std::size_t i : holes)
      boundaries.push_back(std::move(analyses[i].boundary));
    return boundaries;
  }
  internal::parallel_for(k, execution,
                         [&](std::size_t i) { trace_initial(complex, forest, analyses[i]); });
  boundaries.resize(k);
  for (std::size_t i = 0; i < k; ++i)
    boundaries[i] = std::move(analyses[i].boundary);
  return boundaries;
}

} // namespace

std::vector<Topological_boundary> extract_topological_boundaries(
    const Point_coordinates& points, const Rips_complex_2& complex, const Persistence& persistence,
    Execution execution, const std::vector<std::array<Point_id, 2>>& shortcut_vertices,
    const std::vector<double>& min_hole_radius, const Normal_vectors& normals,
    const std::function<bool(double)>& progress)
{
  return extract_boundaries(points, complex, persistence, execution, shortcut_vertices,
                            min_hole_radius, normals, progress, Classes::all);
}

std::vector<Topological_boundary>
extract_hole_boundaries(const Point_coordinates& points, const Rips_complex_2& complex,
                        const Persistence& persistence, Execution execution,
                        const std::vector<std::array<Point_id, 2>>& shortcut_vertices,
                        const std::vector<double>& min_hole_radius, const Normal_vectors& normals,
                        const std::function<bool(double)>& progress)
{
  return extract_boundaries(points, complex, persistence, execution, shortcut_vertices,
                            min_hole_radius, normals, progress, Classes::holes);
}

} // namespace holes3d
