// Ground truth from the samples: which points lie on which rim, and the median spacing.
#ifndef HOLES3D_TOOLS_SCENE_RIMS_H
#define HOLES3D_TOOLS_SCENE_RIMS_H

#include <holes3d/core/types.h>

#include <cstdint>
#include <vector>

namespace holes3d::tools::scenes {

/// Per point: the curve (its position in `curves`) with a sample nearest to it within `band`,
/// ties to the lower curve, or -1. Points and curves in the same space.
std::vector<std::int64_t> nearest_curves(const Point_coordinates& points,
                                         const std::vector<Point_coordinates>& curves, double band);

/// The median distance from a point to its nearest other point (the mean of the two middle
/// ones for an even count); `cell` about the spacing.
double median_nearest_distance(const Point_coordinates& points, double cell);

} // namespace holes3d::tools::scenes

#endif // HOLES3D_TOOLS_SCENE_RIMS_H
