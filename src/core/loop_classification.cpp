#include "loop_classification.h"

#include "cycle_attachment.h"

#include "hole_axis.h"

#include <limits>
#include <optional>

namespace holes3d::internal {

namespace {

/// The boundary `kind` of `loop`, or null when it has none (or kind is `tightest`).
const Loop_boundary* boundary_of(const Detected_loop& loop, Boundary_kind kind)
{
  const std::optional<Loop_boundary>* boundary = kind == Boundary_kind::search    ? &loop.search
                                                 : kind == Boundary_kind::minimal ? &loop.minimal
                                                 : kind == Boundary_kind::constricted
                                                     ? &loop.constricted
                                                     : nullptr;
  return boundary && *boundary ? &**boundary : nullptr;
}

/// See classify_loops. The minimal cycle keeps every epsilon-step of the rim; the constricted
/// one jumps along the long max-angle shortcuts, past rim points a boundary should visit.
Boundary_kind choose(const Detected_loop& loop, Boundary_kind kind,
                     const Boundary_candidates& candidates, double max_step)
{
  if (kind != Boundary_kind::tightest && boundary_of(loop, kind))
    return kind;
  // Passes from the strictest: closed with every step at most max_step, closed, any.
  constexpr double unbounded = std::numeric_limits<double>::infinity();
  for (const auto& [step_limit, must_close] :
       {std::pair{max_step, true}, std::pair{unbounded, true}, std::pair{unbounded, false}}) {
    std::optional<Boundary_kind> best;
    double best_length = unbounded;
    for (Boundary_kind k :
         {Boundary_kind::search, Boundary_kind::constricted, Boundary_kind::minimal}) {
      const Loop_boundary* boundary = boundary_of(loop, k);
      if (!boundary || (must_close && !boundary->metrics.closed) ||
          boundary->metrics.longest_step > step_limit)
        continue;
      const std::size_t on_rim = count_candidates(boundary->vertices, candidates);
      if (10 * on_rim >= 9 * boundary->vertices.size() && boundary->metrics.length < best_length) {
        best = k;
        best_length = boundary->metrics.length;
      }
    }
    if (best)
      return *best;
  }
  const Boundary_kind fallback[] = {Boundary_kind::search, Boundary_kind::minimal,
                                    Boundary_kind::constricted};
  for (Boundary_kind k : fallback)
    if (boundary_of(loop, k) && boundary_of(loop, k)->metrics.closed)
      return k;
  for (Boundary_kind k : fallback)
    if (boundary_of(loop, k))
      return k;
  return Boundary_kind::search;
}

/// The loop's opening (see Hole_plane::opening), or null when the reported boundary is a
/// 1-cycle itself or no 1-cycle goes around the same hole.
const std::vector<Point_id>* opening_of(const Detected_loop& loop, const Point_coordinates& points,
                                        double margin)
{
  if (loop.chosen != Boundary_kind::search)
    return nullptr;
  for (const std::optional<Loop_boundary>* cycle : {&loop.constricted, &loop.minimal})
    if (*cycle && (*cycle)->metrics.closed &&
        winds_around_axis((*cycle)->vertices, loop.search->vertices, points, margin))
      return &(*cycle)->vertices;
  return nullptr;
}

} // namespace

void classify_loops(std::vector<Detected_loop>& loops, const Point_coordinates& points,
                    const Neighborhood_graph& graph, const Normal_vectors& normals,
                    const Boundary_candidates& candidates, const Detection_options& options,
                    double axis_margin, double max_step)
{
  Point_marks marks(points.size());
  for (Detected_loop& loop : loops) {
    loop.chosen = choose(loop, options.boundary, candidates, max_step);
    const std::vector<Point_id>& boundary = loop.boundary().vertices;
    const std::optional<Vector_3> sight =
        options.hole_plane == Hole_plane::sight
            ? hole_axis(points, graph, normals, boundary, options.hole_classification.angle_degrees,
                        marks)
            : std::nullopt;
    loop.classification =
        sight ? classify_hole(normals, boundary, *sight, options.hole_classification)
              : classify_hole(points, normals, boundary, options.hole_classification,
                              options.hole_plane != Hole_plane::boundary
                                  ? opening_of(loop, points, axis_margin)
                                  : nullptr);
    if (loop.is_hole())
      loop.type = loop.rimless ? Loop_type::physical : loop.classification.type;
  }
}

} // namespace holes3d::internal
