#include <holes3d/core/border_chains.h>

#include <holes3d/internal/disjoint_sets.h>

#include <algorithm>
#include <limits>

namespace holes3d {

namespace {

constexpr Point_id unseen = std::numeric_limits<Point_id>::max();

/// Longest paths by double breadth-first search over the vertices not `removed`.
class Path_search
{
public:
  explicit Path_search(const Boundary_graph& graph)
      : graph_(graph), parent_(graph.number_of_points(), unseen)
  {
  }

  /// A longest path of the piece of `start` (from a farthest vertex v of a farthest vertex u
  /// of start, back to u); every vertex of the piece is marked in `reached`.
  std::vector<Point_id> longest_path(Point_id start, const std::vector<char>& removed,
                                     std::vector<char>& reached)
  {
    const Point_id u = farthest(start, removed);
    for (Point_id x : queue_)
      reached[x] = 1;
    clear();
    const Point_id v = farthest(u, removed);
    std::vector<Point_id> path;
    for (Point_id x = v;; x = parent_[x]) {
      path.push_back(x);
      if (parent_[x] == x)
        break;
    }
    clear();
    return path;
  }

private:
  Point_id farthest(Point_id source, const std::vector<char>& removed)
  {
    queue_.assign(1, source);
    parent_[source] = source;
    for (std::size_t head = 0; head < queue_.size(); ++head)
      for (Point_id y : graph_.neighbors(queue_[head]))
        if (!removed[y] && parent_[y] == unseen) {
          parent_[y] = queue_[head];
          queue_.push_back(y);
        }
    return queue_.back();
  }
  void clear()
  {
    for (Point_id x : queue_)
      parent_[x] = unseen;
  }

  const Boundary_graph& graph_;
  std::vector<Point_id> parent_;
  std::vector<Point_id> queue_;
};

/// One pass over the pieces of the vertices not `removed` (by smallest vertex): each piece's
/// longest path, kept (and, with `remove`, removed) when it has `minimum_path_vertices`.
bool cover_pass(const Boundary_graph& graph, std::size_t minimum_path_vertices, bool remove,
                std::vector<char>& removed, std::vector<std::vector<Point_id>>& chains)
{
  const std::size_t n = graph.number_of_points();
  std::vector<char> reached(n, 0);
  Path_search search(graph);
  bool found = false;
  for (std::size_t p = 0; p < n; ++p) {
    if (removed[p] || reached[p] || graph.degree(static_cast<Point_id>(p)) == 0)
      continue;
    std::vector<Point_id> path = search.longest_path(static_cast<Point_id>(p), removed, reached);
    if (path.size() < std::max<std::size_t>(minimum_path_vertices, 1))
      continue;
    if (remove)
      for (Point_id x : path)
        removed[x] = 1;
    chains.push_back(std::move(path));
    found = true;
  }
  return found;
}

} // namespace

std::vector<std::vector<Point_id>> extract_open_chains(const Boundary_graph& graph,
                                                       std::size_t minimum_path_vertices)
{
  std::vector<char> removed(graph.number_of_points(), 0);
  std::vector<std::vector<Point_id>> chains;
  cover_pass(graph, minimum_path_vertices, false, removed, chains);
  return chains;
}

std::vector<std::vector<Point_id>> extract_chain_cover(const Boundary_graph& graph,
                                                       std::size_t minimum_path_vertices)
{
  std::vector<char> removed(graph.number_of_points(), 0);
  std::vector<std::vector<Point_id>> chains;
  while (cover_pass(graph, minimum_path_vertices, true, removed, chains)) {
  }
  return chains;
}

Boundary_components::Boundary_components(const Boundary_graph& graph)
{
  const std::size_t n = graph.number_of_points();
  internal::Disjoint_sets<> sets(n);
  for (const Boundary_edge& edge : graph.edges())
    sets.unite(edge.u, edge.v);
  size_.assign(n, 0);
  component_.assign(n, n);
  for (std::size_t p = 0; p < n; ++p)
    if (graph.degree(static_cast<Point_id>(p)) > 0) {
      component_[p] = sets.find(p);
      ++size_[component_[p]];
    }
}

std::size_t Boundary_components::main_component(const std::vector<Point_id>& vertices) const
{
  std::vector<std::size_t> ids;
  for (Point_id p : vertices)
    if (p < component_.size() && component_[p] != none())
      ids.push_back(component_[p]);
  std::sort(ids.begin(), ids.end());
  std::size_t best = none(), best_count = 0;
  for (std::size_t a = 0; a < ids.size();) {
    std::size_t b = a;
    while (b < ids.size() && ids[b] == ids[a])
      ++b;
    if (b - a > best_count) {
      best_count = b - a;
      best = ids[a];
    }
    a = b;
  }
  return best;
}

bool is_border_notch(const std::vector<Point_id>& loop, const Boundary_components& components,
                     double fraction)
{
  if (!(fraction > 0))
    return false;
  const std::size_t c = components.main_component(loop);
  return c != components.none() && double(loop.size()) < fraction * double(components.size(c));
}

} // namespace holes3d
