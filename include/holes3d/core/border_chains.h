// Boundary points that close no hole: the chains of a broken border, and the short loops that
// only cut across a notch of a longer border (doc/design.md "Open chains", "Border notches").
#ifndef HOLES3D_CORE_BORDER_CHAINS_H
#define HOLES3D_CORE_BORDER_CHAINS_H

#include <holes3d/core/boundary_graph.h>
#include <holes3d/core/types.h>

#include <cstddef>
#include <vector>

namespace holes3d {

/// Per connected component of the graph, a longest path by double breadth-first search (from
/// its smallest vertex to a farthest vertex u, then from u to a farthest v; exact on trees,
/// ties by the last reached): the path from v back to u, kept when it has at least
/// `minimum_path_vertices` vertices. In component order (by smallest vertex). A scan border
/// whose classification breaks on a grazing stretch leaves such open chains: boundary points,
/// though no loop closes.
std::vector<std::vector<Point_id>> extract_open_chains(const Boundary_graph& graph,
                                                       std::size_t minimum_path_vertices);

/// Covers each component of the graph by long paths, greedily: a longest path (double
/// breadth-first search over the vertices not yet covered, as extract_open_chains) is kept when
/// it has at least `minimum_path_vertices` vertices; its vertices are removed and the rest is
/// covered again, until no piece holds a long enough path. A scan border is a band with
/// branches along its whole length, every branch a long path; a noise cluster or a twig on a
/// rim is bushy and short, and is left out. In the order found (rounds, then smallest vertex).
std::vector<std::vector<Point_id>> extract_chain_cover(const Boundary_graph& graph,
                                                       std::size_t minimum_path_vertices);

/// The connected components of the boundary graph's edges.
class Boundary_components
{
public:
  /// No component (no graph).
  Boundary_components() = default;
  /// The components of `graph`; a component's id is its smallest vertex.
  explicit Boundary_components(const Boundary_graph& graph);
  /// The component holding most of `vertices` (ties: the smallest id), or none() when no
  /// vertex has an edge.
  std::size_t main_component(const std::vector<Point_id>& vertices) const;
  /// Vertices with an edge in component `c`.
  std::size_t size(std::size_t c) const { return size_[c]; }
  /// The id that stands for no component (the number of points).
  std::size_t none() const { return size_.size(); }

private:
  std::vector<std::size_t> component_; // per point; none() without an edge
  std::vector<std::size_t> size_;
};

/// Whether `loop` (a candidate hole) is a notch of a longer border: most of it lies on one
/// boundary-graph component with more than `loop.size() / fraction` vertices. A real hole's rim
/// is a component of its own (the loop threads one of its two rows: about half of it); a short
/// loop across a bay of a scan's silhouette is a sliver of the silhouette's band (r05: 8 to 25
/// of 2 220 vertices). `fraction` 0 turns the test off.
bool is_border_notch(const std::vector<Point_id>& loop, const Boundary_components& components,
                     double fraction);

} // namespace holes3d

#endif // HOLES3D_CORE_BORDER_CHAINS_H
