#include "loop_classification.h"

#include "cycle_attachment.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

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

/// Whether at least 90 % of the boundary's vertices are candidates: it runs on the rim.
bool on_rim(const Loop_boundary& boundary, const Boundary_candidates& candidates)
{
  return 10 * count_candidates(boundary.vertices, candidates) >= 9 * boundary.vertices.size();
}

/// See classify_loops. The minimal cycle keeps every epsilon-step of the rim; the constricted
/// one jumps along the long max-angle shortcuts, across a small hole's rim.
Boundary_kind choose(const Detected_loop& loop, Boundary_kind kind,
                     const Boundary_candidates& candidates)
{
  if (kind != Boundary_kind::tightest && boundary_of(loop, kind))
    return kind;
  // The boundaries on the rim, each counted once.
  std::vector<std::pair<Boundary_kind, const Loop_boundary*>> rim;
  std::size_t most_vertices = 0;
  for (Boundary_kind k :
       {Boundary_kind::search, Boundary_kind::constricted, Boundary_kind::minimal}) {
    const Loop_boundary* boundary = boundary_of(loop, k);
    if (!boundary || !on_rim(*boundary, candidates))
      continue;
    rim.emplace_back(k, boundary);
    if (boundary->metrics.closed)
      most_vertices = std::max(most_vertices, boundary->vertices.size());
  }
  // Passes from the strictest: closed and not coarse, closed, any; the shortest in each.
  for (int pass = 0; pass < 3; ++pass) {
    std::optional<Boundary_kind> best;
    double best_length = std::numeric_limits<double>::infinity();
    for (const auto& [k, boundary] : rim) {
      if ((pass < 2 && !boundary->metrics.closed) ||
          (pass == 0 && 2 * boundary->vertices.size() < most_vertices) ||
          boundary->metrics.length >= best_length)
        continue;
      best = k;
      best_length = boundary->metrics.length;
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
                    const Normal_vectors& normals, bool normals_estimated,
                    const Boundary_candidates& candidates, const Detection_options& options,
                    Loop_judge& judge)
{
  for (Detected_loop& loop : loops)
    loop.chosen = choose(loop, options.boundary, candidates);
  std::optional<Normal_vectors> refined;
  if (normals_estimated && options.rim_normals == Rim_normals::quadric) {
    std::vector<Point_id> vertices;
    for (const Detected_loop& loop : loops)
      vertices.insert(vertices.end(), loop.boundary().vertices.begin(),
                      loop.boundary().vertices.end());
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    refined = normals;
    refine_normals_by_quadric(points, judge.graph(), vertices, *refined);
  }
  const Normal_vectors& rim_normals = refined ? *refined : normals;
  for (Detected_loop& loop : loops) {
    const std::vector<Point_id>& boundary = loop.boundary().vertices;
    const std::optional<Vector_3> sight =
        options.hole_plane == Hole_plane::sight ? judge.sight(boundary) : std::nullopt;
    loop.classification =
        sight ? classify_hole(rim_normals, boundary, *sight, options.hole_classification)
              : classify_hole(points, rim_normals, boundary, options.hole_classification,
                              options.hole_plane != Hole_plane::boundary
                                  ? opening_of(loop, points, judge.axis_margin())
                                  : nullptr);
    if (loop.is_hole())
      loop.type = loop.rimless ? Loop_type::physical : loop.classification.type;
  }
}

} // namespace holes3d::internal
