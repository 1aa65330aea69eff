// Betti numbers of the Rips 2-skeleton by persistence reduction over Z/2
// (ALGORITHMS.md sections 3.2-3.4).
#ifndef HOLES3D_CORE_PERSISTENCE_H
#define HOLES3D_CORE_PERSISTENCE_H

#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/types.h>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace holes3d {

/// A positive edge killed by a negative triangle.
struct Persistence_pair
{
  Edge_id edge;          ///< the positive edge
  Triangle_key triangle; ///< the negative triangle that kills it

  /// Same edge, same triangle.
  friend bool operator==(const Persistence_pair& a, const Persistence_pair& b)
  {
    return a.edge == b.edge && a.triangle == b.triangle;
  }
};

/// Which reduction computes the pairs (both give the same).
enum class Reduction {
  /// The thesis' reduction (Edelsbrunner-Letscher-Zomorodian): every triangle in filtration
  /// order, its positive edges reduced against the table of stored cycles. Memory and time grow
  /// with the triangle count; the reference for the optimised path.
  plain,
  /// Same pairs, computed by the dual (cohomology) reduction with clearing of forest edges and
  /// apparent pairs, triangles enumerated on demand (see persistence.cpp).
  optimised
};

/// The persistence of a Rips 2-skeleton at its radius (ALGORITHMS.md 3.2-3.3).
struct Persistence
{
  std::size_t betti_0 = 0; ///< connected components
  std::size_t betti_1 = 0; ///< independent 1-cycles: positive edges less negative triangles
  /// Negative edges: the minimum spanning forest of the complex (union-find in filtration
  /// order), ascending.
  std::vector<Edge_id> forest_edges;
  /// (edge, triangle) pairs, sorted by edge.
  std::vector<Persistence_pair> pairs;
  /// Unpaired positive edges, ascending: one per independent 1-cycle at epsilon.
  std::vector<Edge_id> essential_edges;
  /// Positive triangles (they create 2-cycles of the 2-skeleton).
  std::size_t positive_triangles = 0;
  /// Triangles of the complex.
  std::size_t number_of_triangles = 0;
};

/// The thesis' reduction (section 3.3) on an abstract filtration, the engine of
/// Reduction::plain: `triangles` in filtration order, each by its three edge ids (edge ids are
/// filtration positions); `positive[e]` is true for positive edges.
struct Positive_edge_reduction
{
  /// Per triangle: the edge it kills (the youngest edge of its reduced lambda), or nothing for a
  /// positive triangle.
  std::vector<std::optional<Edge_id>> killed_edge;
  /// T: per edge, the reduced lambda stored there (sorted), empty if the edge is not killed.
  std::vector<std::vector<Edge_id>> stored;
};
/// The plain reduction of the thesis' worked example form (see Positive_edge_reduction).
Positive_edge_reduction
reduce_positive_edge_sets(const std::vector<std::array<Edge_id, 3>>& triangles,
                          const std::vector<bool>& positive);

/// Betti numbers, persistence pairs, forest and essential edges of `complex` at its radius
/// (ALGORITHMS.md 3.2-3.3). Both reductions give the same pairs; every execution the same
/// result.
Persistence compute_persistence(const Rips_complex_2& complex,
                                Reduction reduction = Reduction::optimised,
                                Execution execution = Execution::sequential);

} // namespace holes3d

#endif // HOLES3D_CORE_PERSISTENCE_H
