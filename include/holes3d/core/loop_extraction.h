// Boundary loops from the boundary graph by breadth-first search (thesis "Boundary Loop
// Extraction"; ALGORITHMS.md section 4), from every vertex or from seeds.
#ifndef HOLES3D_CORE_LOOP_EXTRACTION_H
#define HOLES3D_CORE_LOOP_EXTRACTION_H

#include <holes3d/core/boundary_graph.h>
#include <holes3d/core/types.h>

#include <cstddef>
#include <vector>

namespace holes3d {

/// The thesis' search: breadth-first from `start` with white / grey / black colours until a
/// vertex meets a grey neighbour that is not its parent; the loop is the two paths traced back
/// from that edge, joined where they meet (the stem from `start` is dropped). Neighbours are
/// visited in ascending id. Vertices in loop order, starting at the meeting vertex, without
/// repeating it; empty when the component of `start` holds no cycle.
/// \throws std::invalid_argument if start is not a point id of the graph.
std::vector<Point_id> find_loop_by_search(const Boundary_graph& graph, Point_id start);

/// What extract_loops found.
struct Loop_extraction
{
  /// Distinct loops (as vertex cycles, whatever the start and direction), in the order found.
  std::vector<std::vector<Point_id>> loops;
  /// Searches run (starts on a component with a cycle; others cannot find one).
  std::size_t searches = 0;
};

/// Which starts search.
enum class Start_policy {
  /// Every start (on a component with a cycle): the thesis' procedure.
  every,
  /// Starts not on a loop found before: seeds first, then every vertex, finds each rim once
  /// from the seeds and still reaches what they miss.
  not_on_found_loop
};

/// Runs find_loop_by_search from each start in order (starts on acyclic components are
/// skipped, and by `policy`) and keeps the distinct loops. Rotating a loop to its smallest
/// vertex and orienting it towards its smaller neighbour makes equal cycles compare equal.
/// \throws std::invalid_argument if a start is not a point id of the graph.
Loop_extraction extract_loops(const Boundary_graph& graph, const std::vector<Point_id>& starts,
                              Start_policy policy = Start_policy::every);

/// Unseeded extraction (the thesis' baseline): every vertex with an edge starts, by id.
Loop_extraction extract_loops(const Boundary_graph& graph);

/// One loop per loop-closing edge (u, v) of the graph: the path u -> v in the forest of the
/// other edges, closed by (u, v), in the order of graph.edges(); vertices from u. The search
/// finds the cycle nearest its start, so of a rim with a short noise cycle beside it, it finds
/// the short one from almost every start; each fundamental cycle is found once, the rim's
/// included.
std::vector<std::vector<Point_id>> extract_fundamental_loops(const Boundary_graph& graph);

/// Per connected component of the graph, a longest path by double breadth-first search (from
/// its smallest vertex to a farthest vertex u, then from u to a farthest v; exact on trees,
/// ties by the last reached): the path from v back to u, kept when it has at least
/// `minimum_path_vertices` vertices. In component order (by smallest
/// vertex). A scan border whose classification breaks on a grazing stretch leaves such open
/// chains: boundary points, though no loop closes.
std::vector<std::vector<Point_id>> extract_open_chains(const Boundary_graph& graph,
                                                       std::size_t minimum_path_vertices);

} // namespace holes3d

#endif // HOLES3D_CORE_LOOP_EXTRACTION_H
