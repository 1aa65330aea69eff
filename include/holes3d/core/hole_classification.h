// Surface or physical: the orthogonal and parallel chains of a loop's dot array
// (ALGORITHMS.md section 7, thesis chapter 4, Algorithm 4-1).
#ifndef HOLES3D_CORE_HOLE_CLASSIFICATION_H
#define HOLES3D_CORE_HOLE_CLASSIFICATION_H

#include <holes3d/core/normals.h>
#include <holes3d/core/types.h>

#include <array>
#include <cstddef>
#include <vector>

namespace holes3d {

/// What a loop is. `outer` comes from the loop stage (a border around data); classification
/// gives `surface`, `physical` or `unknown`.
enum class Loop_type { surface, physical, outer, unknown };

/// The type's name, as loops.txt spells it: surface, physical, outer, unknown.
const char* to_string(Loop_type type);

/// What decides `surface`.
enum class Surface_rule {
  /// The thesis': a parallel chain of chain_fraction; neither chain long enough is unknown.
  parallel_chain,
  /// Every hole that is not physical (no orthogonal chain long enough): on a curved surface the
  /// rim normals lean away from the hole's plane by more than the parallel angle, yet no part
  /// of the rim is a wall (ALGORITHMS.md's definitions: physical iff a visible part of the rim
  /// is orthogonal). Unknown only for an empty dot array.
  not_physical
};

/// The rule's name ("parallel_chain", "not_physical").
const char* to_string(Surface_rule rule);

/// The thresholds and rule of the classification (ALGORITHMS.md section 7).
struct Hole_classification_options
{
  /// What decides `surface` (not_physical by default; the thesis' parallel_chain selectable).
  Surface_rule surface_rule = Surface_rule::not_physical;
  /// A loop point is orthogonal iff |n_h . n_i| < cos(90 - angle), parallel iff
  /// |n_h . n_i| > cos(angle) (the thesis' 20 degrees).
  double angle_degrees = 20;
  /// The longest chain must hold at least this fraction of the loop's points (the thesis' 25 %).
  double chain_fraction = 0.25;
  /// The chains are taken on the running median of the dots over this many consecutive loop
  /// points (cyclic; odd): one noisy normal does not break a wall's run. 1: the dots
  /// themselves, as in the thesis.
  std::size_t dot_median_window = 3;
};

/// A maximal run of consecutive loop points, cyclic: it may wrap past the last point.
struct Dot_chain
{
  /// Index in loop order of its first point.
  std::size_t first = 0;
  /// Its number of points (0: no such chain).
  std::size_t length = 0;
};

/// What the dot array of a loop says (ALGORITHMS.md section 7).
struct Hole_classification
{
  /// physical, surface, or unknown (outer is decided by the loop stage, not here).
  Loop_type type = Loop_type::unknown;
  /// The unit normal of the hole's plane the dots are taken against.
  std::array<double, 3> hole_normal{};
  /// |n_h . n_i| per loop point, in loop order.
  std::vector<double> dots;
  /// The longest chain of orthogonal points (|n_h . n_i| < sin(angle)).
  Dot_chain orthogonal;
  /// The longest chain of parallel points (|n_h . n_i| > cos(angle)).
  Dot_chain parallel;
  /// orthogonal.length over the loop's points.
  double orthogonal_fraction = 0;
  /// parallel.length over the loop's points.
  double parallel_fraction = 0;
};

/// The longest cyclic run of true flags (the first such run on ties); the whole array when all
/// are true, length 0 when none is. DIFFERENCE from Algorithm 4-1: the loop is cyclic, so a run
/// that wraps past the last point joins the first.
Dot_chain longest_cyclic_chain(const std::vector<bool>& flags);

/// Physical iff the longest orthogonal chain holds at least chain_fraction of the points;
/// otherwise surface by `surface_rule`; otherwise unknown. The chains are those of the running
/// median of the dots (dot_median_window; a loop with fewer points takes its dots as they
/// are); `dots` holds the dots given. hole_normal is left zero.
/// \throws std::invalid_argument if a dot is not in [0, 1] or an option is out of range
///         (angle in (0, 45], fraction in (0, 1], window odd).
Hole_classification classify_dot_array(const std::vector<double>& dots,
                                       const Hole_classification_options& options = {});

/// The dot array of `loop` (point ids in loop order, at least 3) against the normal of the
/// hole's plane, with `normals` (one per point, any non-zero length), classified. The hole's
/// plane is the least-squares plane of `plane_loop` when given (another loop around the same
/// hole: its opening), else of `loop` itself (ALGORITHMS.md section 7).
/// \throws std::invalid_argument if a loop has fewer than 3 points, a vertex is not a point
///         id, sizes differ or a normal is zero or not finite.
Hole_classification classify_hole(const Point_coordinates& points, const Normal_vectors& normals,
                                  const std::vector<Point_id>& loop,
                                  const Hole_classification_options& options = {},
                                  const std::vector<Point_id>* plane_loop = nullptr);

/// The same against a given hole normal (unit length).
/// \throws std::invalid_argument as above, or if hole_normal is not of unit length.
Hole_classification classify_hole(const Normal_vectors& normals, const std::vector<Point_id>& loop,
                                  const std::array<double, 3>& hole_normal,
                                  const Hole_classification_options& options = {});

} // namespace holes3d

#endif // HOLES3D_CORE_HOLE_CLASSIFICATION_H
