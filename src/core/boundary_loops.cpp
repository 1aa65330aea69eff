#include "boundary_loops.h"

#include <holes3d/core/boundary_graph.h>
#include <holes3d/core/loop_extraction.h>

#include <holes3d/internal/clamped_index.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace holes3d::internal {

namespace {

/// Keeps the first occurrence of each id.
std::vector<Point_id> unique_in_order(const std::vector<Point_id>& ids, std::size_t n)
{
  std::vector<char> seen(n, 0);
  std::vector<Point_id> result;
  for (Point_id p : ids)
    if (!seen[p]) {
      seen[p] = 1;
      result.push_back(p);
    }
  return result;
}

/// factor x the loop-length rule's minimum of a loop's edges, in vertices.
std::size_t minimum_vertices(const Boundary_graph& graph, double factor)
{
  return clamped_index(std::ceil(factor * double(graph.minimum_loop_edges())),
                       std::numeric_limits<Point_id>::max());
}

/// The paths of `graph` that close no loop, by options.chain_rule. A cover's chain is never
/// shorter than the shortest loop the graph may close (a regular sampling, irregularity near 0,
/// would otherwise keep every path).
std::vector<std::vector<Point_id>>
border_chains(const Boundary_graph& graph, const Detection_options& options, double irregularity)
{
  const bool cover = options.chain_rule == Chain_rule::chain_cover;
  const double factor =
      cover ? std::max(1.0, options.chain_cover_factor * irregularity) : options.open_chain_factor;
  const std::size_t vertices = minimum_vertices(graph, factor);
  return cover ? extract_chain_cover(graph, vertices) : extract_open_chains(graph, vertices);
}

} // namespace

Boundary_loops find_boundary_loops(const Point_coordinates& points,
                                   const std::vector<Boundary_criteria>& criteria,
                                   const Boundary_candidates& candidates, double epsilon,
                                   double irregularity,
                                   const std::vector<Topological_boundary>& cycles,
                                   const Detection_options& options, Stage_clock& clock,
                                   double fraction, double share)
{
  Boundary_loops result;
  if (!clock.start("boundary_graph", fraction))
    return result;
  const Boundary_graph graph =
      build_boundary_graph(points, criteria, candidates, epsilon, options.graph);
  result.graph_edges = graph.edges().size();
  result.open_border_minimum = minimum_vertices(graph, options.open_chain_factor);
  result.open_chains = border_chains(graph, options, irregularity);
  result.components = Boundary_components(graph);

  if (!clock.start("loops", fraction + 0.5 * share))
    return result;
  Loop_extraction extraction;
  if (options.method == Detection_method::feature) {
    extraction = extract_loops(graph);
  } else {
    std::vector<Point_id> seeds;
    for (const Topological_boundary& cycle : cycles)
      for (const std::vector<Point_id>* boundary : {&cycle.minimal, &cycle.constricted})
        for (Point_id p : *boundary)
          if (graph.degree(p) > 0)
            seeds.push_back(p);
    // Seeds first; then every vertex, for what the topology cannot see.
    for (std::size_t p = 0; p < points.size(); ++p)
      if (graph.degree(static_cast<Point_id>(p)) > 0)
        seeds.push_back(static_cast<Point_id>(p));
    extraction = extract_loops(graph, unique_in_order(seeds, points.size()),
                               Start_policy::not_on_found_loop);
  }
  result.searches = extraction.searches;
  result.loops = std::move(extraction.loops);
  // Each loop-closing edge's own cycle too: the search misses a rim with a short cycle beside
  // it. Duplicates are merged by the grouping.
  for (std::vector<Point_id>& loop : extract_fundamental_loops(graph))
    result.loops.push_back(std::move(loop));
  result.completed = true;
  return result;
}

} // namespace holes3d::internal
