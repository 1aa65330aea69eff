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

#include "parallel_for.h"
#include "tree_path.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/enumerable_thread_specific.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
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
  double initial_length = 0;
};

using internal::Point_marks;

#ifdef CGAL_LINKED_WITH_TBB
using Scratch = tbb::enumerable_thread_specific<Point_marks>;
#else
/// Without TBB everything runs on one thread.
class Scratch
{
public:
  template <class Make>
  explicit Scratch(Make make) : index_(make())
  {
  }
  Point_marks& local() { return index_; }

private:
  Point_marks index_;
};
#endif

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

Cycle_analysis analyse_cycle(const Point_coordinates& points, const Rips_complex_2& complex,
                             const Rooted_forest& forest, Edge_id essential_edge,
                             Point_marks& local)
{
  Cycle_analysis analysis;
  Topological_boundary& result = analysis.boundary;
  result.essential_edge = essential_edge;
  const Rips_edge& edge = complex.edges()[essential_edge];
  result.initial = forest.path(edge.u, edge.v);
  const std::vector<Point_id>& initial = result.initial;
  const std::size_t m = initial.size();
  for (std::size_t i = 0; i < m; ++i)
    analysis.initial_length += distance(points[initial[i]], points[initial[(i + 1) % m]]);

  const Plane_frame& frame = analysis.frame = fit_plane(points, initial);
  result.plane_point = result.centre = frame.origin;
  result.plane_normal = frame.normal;

  const Polygon_2 polygon = project_polygon(points, initial, frame);
  const Region region = grow_region(points, complex, initial, frame, polygon, local);
  result.interior.assign(region.ids.begin() + static_cast<std::ptrdiff_t>(m), region.ids.end());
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
  return analysis;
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
    double sum = 0;
    for (Point_id p : gap.rim)
      sum += min_hole_radius[p];
    return gap.radius < sum / double(gap.rim.size());
  };
  analysis.gaps.erase(std::remove_if(analysis.gaps.begin(), analysis.gaps.end(), narrow),
                      analysis.gaps.end());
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
  std::unordered_map<Point_id, std::vector<std::size_t>> gaps_at;
  for (std::size_t g = 0; g < gaps.size(); ++g)
    for (Point_id p : gaps[g]->rim)
      gaps_at[p].push_back(g);
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> shared;
  for (const auto& entry : gaps_at)
    for (std::size_t a = 0; a < entry.second.size(); ++a)
      for (std::size_t b = a + 1; b < entry.second.size(); ++b)
        ++shared[{entry.second[a], entry.second[b]}];
  internal::Disjoint_sets<> holes(gaps.size());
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
  constexpr double pi = 3.14159265358979323846;
  if (rho <= inner)
    return 2 * pi * inner;
  return 2 * std::sqrt(rho * rho - inner * inner) + 2 * inner * (pi - std::acos(inner / rho));
}

/// The shortest closed walk of the region graph through some source crossing the ray an odd
/// number of times, if shorter than `bound`; local vertices in walk order, from the source.
/// Sources are the lower endpoints of the crossing edges, which every such walk visits. No edge
/// comes closer to c than `inner`, so a walk through a vertex is at least its belt length:
/// sources are taken by increasing belt length while it is below the best length found, and
/// the search skips vertices whose belt length reaches it.
std::vector<std::uint32_t> shortest_odd_cycle(const Region_graph& graph,
                                              const std::vector<Point_2>& positions,
                                              const Point_2& centre, double inner, double bound)
{
  const std::size_t n = positions.size();
  std::vector<double> belt(n);
  for (std::size_t a = 0; a < n; ++a)
    belt[a] = belt_length(std::sqrt(CGAL::squared_distance(positions[a], centre)), inner);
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
  std::vector<std::uint32_t> best;
  for (const auto& [source_belt, s] : sources) {
    if (source_belt >= bound)
      break;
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
        if (belt[b] >= bound ||
            nd + std::sqrt(CGAL::squared_distance(positions[b], positions[s])) >= bound)
          continue;
        const std::uint32_t next = 2 * b + (graph.crossing[k] ? 1 - layer : layer);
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

/// B_min around the centre of the matched gap, and its constriction when shortcut vertices are
/// given. B_initial is a closed walk of the region graph crossing the ray an odd number of times
/// (the centre is inside the polygon): it is the incumbent, replaced only by a strictly shorter
/// cycle; B_min is in turn the incumbent of the constriction.
void find_minimal_cycle(const Point_coordinates& points, const Rips_complex_2& complex,
                        const std::vector<std::array<Point_id, 2>>& shortcut_vertices,
                        Cycle_analysis& analysis, const Gap& gap, Point_marks& local)
{
  Topological_boundary& result = analysis.boundary;
  result.is_hole = true;
  result.empty_radius = gap.radius;
  result.centre = analysis.frame.lift(gap.centre);
  const Region region = grow_region(points, complex, result.initial, analysis.frame,
                                    project_polygon(points, result.initial, analysis.frame), local);
  for (std::uint32_t a = 0; a < region.ids.size(); ++a)
    local.set(region.ids[a], a);
  const Region_graph graph = make_region_graph(points, complex, region, gap.centre, local);
  // Region vertices are at least gap.radius from c and projected edges at most epsilon long,
  // so no edge comes closer to c than this.
  const double epsilon = complex.epsilon();
  double inner = std::sqrt(std::max(0.0, gap.radius * gap.radius - epsilon * epsilon / 4));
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

} // namespace

std::vector<Topological_boundary> extract_topological_boundaries(
    const Point_coordinates& points, const Rips_complex_2& complex, const Persistence& persistence,
    Execution execution, const std::vector<std::array<Point_id, 2>>& shortcut_vertices,
    const std::vector<double>& min_hole_radius, const std::function<bool(double)>& progress)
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
  // In tenths, each in parallel, progress reported between them: the analyses take nearly all
  // the time (every class grows its patch; only matched ones search a minimal cycle).
  constexpr std::size_t parts = 10;
  constexpr double analysis_share = 0.9;
  const auto in_parts = [&](double done, double share, const auto& body) {
    for (std::size_t part = 0; part < parts; ++part) {
      const std::size_t begin = k * part / parts, end = k * (part + 1) / parts;
      internal::parallel_for(end - begin, execution, [&](std::size_t i) { body(begin + i); });
      if (progress && !progress(done + share * double(part + 1) / double(parts)))
        return false;
    }
    return true;
  };
  std::vector<Cycle_analysis> analyses(k);
  Scratch scratch([&points] { return Point_marks(points.size()); });
  if (!in_parts(0.0, analysis_share, [&](std::size_t i) {
        analyses[i] =
            analyse_cycle(points, complex, forest, persistence.essential_edges[i], scratch.local());
        drop_sampling_gaps(analyses[i], min_hole_radius);
      }))
    return {};
  const std::vector<std::uint32_t> matched = match_holes(analyses);
  std::vector<Topological_boundary> boundaries(k);
  if (!in_parts(analysis_share, 1 - analysis_share, [&](std::size_t i) {
        if (matched[i] != none)
          find_minimal_cycle(points, complex, shortcut_vertices, analyses[i],
                             analyses[i].gaps[matched[i]], scratch.local());
        boundaries[i] = std::move(analyses[i].boundary);
        analyses[i] = Cycle_analysis();
      }))
    return {};
  return boundaries;
}

} // namespace holes3d
