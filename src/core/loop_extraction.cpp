// Breadth-first loop search (thesis "Boundary Loop Extraction"). The search from a start stops
// at the first edge between two grey vertices: the cycle nearest the start in breadth-first
// order, so on a boundary graph (a forest plus the long loop-closing edges) every start on a
// rim finds that rim's loop.
#include <holes3d/core/loop_extraction.h>

#include "tree_path.h"

#include <algorithm>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

namespace holes3d {

namespace {

enum Colour : unsigned char { white, grey, black };

/// Per-search state over all point ids, reset entry by entry after each search.
class Search_state
{
public:
  explicit Search_state(std::size_t n) : colour_(n, white), parent_(n, 0), depth_(n, 0) {}

  std::vector<Point_id> search(const Boundary_graph& graph, Point_id start)
  {
    std::vector<Point_id> loop;
    visit(start, start, 0);
    for (std::size_t head = 0; head < queue_.size() && loop.empty(); ++head) {
      const Point_id x = queue_[head];
      for (Point_id y : graph.neighbors(x)) {
        if (y == parent_[x])
          continue;
        if (colour_[y] == white) {
          visit(y, x, depth_[x] + 1);
        } else if (colour_[y] == grey) {
          loop = trace(x, y);
          break;
        }
      }
      colour_[x] = black;
    }
    for (Point_id p : queue_)
      colour_[p] = white;
    queue_.clear();
    return loop;
  }

private:
  void visit(Point_id p, Point_id parent, std::size_t depth)
  {
    colour_[p] = grey;
    parent_[p] = parent;
    depth_[p] = depth;
    queue_.push_back(p);
  }

  /// The cycle closed by the edge (x, y): the lowest common ancestor of x and y, its tree path
  /// down to x, then y and its tree path up to the ancestor (excluded).
  std::vector<Point_id> trace(Point_id x, Point_id y) const
  {
    std::vector<Point_id> loop = internal::tree_path(parent_, depth_, y, x);
    std::rotate(loop.begin(),
                std::min_element(loop.begin(), loop.end(),
                                 [this](Point_id a, Point_id b) { return depth_[a] < depth_[b]; }),
                loop.end());
    return loop;
  }

  std::vector<Colour> colour_;
  std::vector<Point_id> parent_;
  std::vector<std::size_t> depth_;
  std::vector<Point_id> queue_;
};

/// Rotated to its smallest vertex and oriented towards the smaller of that vertex' two loop
/// neighbours: one representative per cycle.
std::vector<Point_id> canonical(std::vector<Point_id> loop)
{
  std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  if (loop.size() > 2 && loop.back() < loop[1])
    std::reverse(loop.begin() + 1, loop.end());
  return loop;
}

void check_start(const Boundary_graph& graph, Point_id start, const char* function)
{
  if (start >= graph.number_of_points())
    throw std::invalid_argument(std::string(function) + ": start " + std::to_string(start) +
                                " is not a point id (the graph has " +
                                std::to_string(graph.number_of_points()) + " points)");
}

} // namespace

std::vector<Point_id> find_loop_by_search(const Boundary_graph& graph, Point_id start)
{
  check_start(graph, start, "find_loop_by_search");
  return Search_state(graph.number_of_points()).search(graph, start);
}

Loop_extraction extract_loops(const Boundary_graph& graph, const std::vector<Point_id>& starts,
                              Start_policy policy)
{
  for (Point_id start : starts)
    check_start(graph, start, "extract_loops");
  Loop_extraction result;
  Search_state state(graph.number_of_points());
  std::set<std::vector<Point_id>> seen;
  std::vector<char> on_found_loop(policy == Start_policy::every ? 0 : graph.number_of_points(), 0);
  for (Point_id start : starts) {
    if (!graph.on_cyclic_component(start) || (!on_found_loop.empty() && on_found_loop[start]))
      continue;
    ++result.searches;
    std::vector<Point_id> loop = state.search(graph, start);
    if (loop.size() < 3 || !seen.insert(canonical(loop)).second)
      continue;
    if (!on_found_loop.empty())
      for (Point_id p : loop)
        on_found_loop[p] = 1;
    result.loops.push_back(std::move(loop));
  }
  return result;
}

Loop_extraction extract_loops(const Boundary_graph& graph)
{
  std::vector<Point_id> starts;
  for (std::size_t p = 0; p < graph.number_of_points(); ++p)
    if (graph.degree(static_cast<Point_id>(p)) > 0)
      starts.push_back(static_cast<Point_id>(p));
  return extract_loops(graph, starts);
}

std::vector<std::vector<Point_id>> extract_fundamental_loops(const Boundary_graph& graph)
{
  const std::size_t n = graph.number_of_points();
  // The forest of the edges that join components, rooted at the smallest id of each tree.
  std::vector<std::vector<Point_id>> tree(n);
  for (const Boundary_edge& edge : graph.edges())
    if (!edge.closes_cycle) {
      tree[edge.u].push_back(edge.v);
      tree[edge.v].push_back(edge.u);
    }
  constexpr Point_id unseen = std::numeric_limits<Point_id>::max();
  std::vector<Point_id> parent(n, unseen);
  std::vector<std::size_t> depth(n, 0);
  std::vector<Point_id> queue;
  for (std::size_t root = 0; root < n; ++root) {
    if (parent[root] != unseen || tree[root].empty())
      continue;
    parent[root] = static_cast<Point_id>(root);
    queue.assign(1, static_cast<Point_id>(root));
    for (std::size_t head = 0; head < queue.size(); ++head)
      for (Point_id y : tree[queue[head]])
        if (parent[y] == unseen) {
          parent[y] = queue[head];
          depth[y] = depth[queue[head]] + 1;
          queue.push_back(y);
        }
  }
  std::vector<std::vector<Point_id>> loops;
  for (const Boundary_edge& edge : graph.edges()) {
    if (!edge.closes_cycle)
      continue;
    loops.push_back(internal::tree_path(parent, depth, edge.u, edge.v));
  }
  return loops;
}

} // namespace holes3d
