// What the user should know about a detection, one sentence each.
#ifndef HOLES3D_SRC_CORE_DETECTION_WARNINGS_H
#define HOLES3D_SRC_CORE_DETECTION_WARNINGS_H

#include <holes3d/core/detection.h>

#include <string>
#include <vector>

namespace holes3d::internal {

/// Points without a neighbour within epsilon, a cloud in several pieces, open boundary chains,
/// loops whose boundary is open, holes whose type is unknown. Reads `detection`'s loops, open
/// chains and diagnostics.
std::vector<std::string> detection_warnings(const Detection& detection,
                                            const Point_coordinates& points,
                                            const Neighborhood_graph& graph);

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_DETECTION_WARNINGS_H
