// What the user should know about a detection, one sentence each.
#ifndef HOLES3D_SRC_CORE_DETECTION_WARNINGS_H
#define HOLES3D_SRC_CORE_DETECTION_WARNINGS_H

#include <holes3d/core/border_chains.h>
#include <holes3d/core/detection.h>

#include <cstddef>
#include <string>
#include <vector>

namespace holes3d::internal {

/// Points without a neighbour within epsilon, a cloud in several pieces, `broken_chains` open
/// boundary chains of broken borders, the open outer borders, loops whose boundary is open, holes
/// whose type is unknown. Reads `detection`'s loops and diagnostics.
std::vector<std::string> detection_warnings(const Detection& detection,
                                            const Point_coordinates& points,
                                            const Neighborhood_graph& graph,
                                            std::size_t broken_chains);

/// How many of `open_chains` lie (mostly) on a boundary-graph component that carries no loop
/// (search or minimal boundary): a broken border. A chain beside a loop is a branch of that
/// border, which the loop stands for.
std::size_t count_broken_chains(const std::vector<std::vector<Point_id>>& open_chains,
                                const std::vector<Detected_loop>& loops,
                                const Boundary_components& components);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_DETECTION_WARNINGS_H
