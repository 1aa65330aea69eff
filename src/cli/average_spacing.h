// The exact average spacing, for the default radius: a sample could miss the few far points
// that dominate a mean, and the radius derived from it must be checked before the graph is built.
#ifndef HOLES3D_CLI_AVERAGE_SPACING_H
#define HOLES3D_CLI_AVERAGE_SPACING_H

#include <holes3d/core/types.h>

namespace holes3d::cli {

/// CGAL::compute_average_spacing with 6 neighbours: build_neighborhood's definition.
double average_spacing(const Point_coordinates& points, Execution execution);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_AVERAGE_SPACING_H
