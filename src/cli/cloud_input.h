// The first steps of every command: read the cloud, find its nearest neighbours, and refuse a
// radius (or k) whose graph would not fit before building it.
#ifndef HOLES3D_CLI_CLOUD_INPUT_H
#define HOLES3D_CLI_CLOUD_INPUT_H

#include <holes3d/core/detection.h>
#include <holes3d/core/nearest_neighbors.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/stage_clock.h>
#include <holes3d/core/types.h>
#include <holes3d/io/read_point_cloud.h>

#include <string>

namespace holes3d::cli {

/// read_points, and at least 3 points spanning between 1e-150 and 1e150 (or nothing: all in
/// one place), where squared distances neither overflow nor vanish.
/// \throws holes3d::Input_error
Point_coordinates read_cloud(const std::string& path);

/// read_point_cloud (the normals too, when the file has some), and the points as read_cloud.
/// \throws holes3d::Input_error
Point_cloud read_cloud_with_normals(const std::string& path);

/// The scale pass (Nearest_neighbors) of `points`, arranged in a Spatial_order, for options.k,
/// then the graph of `options`
/// (epsilon 0: epsilon_factor x the pass's average spacing) checked against the memory and
/// locality budget (the memory the process held before the pass included): refuses a radius
/// within which most points have no neighbour, and warns (stderr) when the radius joins every
/// pair of points. Then holds the rest of the run to the memory budget (guard_memory). The
/// pass is timed as stage "nearest", the check as "estimate".
/// \throws holes3d::Input_error if the default radius is 0 (coincident points), Usage_error if
///         the budget is exceeded (by the k nearest alone: before the pass) or the radius is
///         that small.
Nearest_neighbors checked_nearest_neighbors(const Point_coordinates& points,
                                            const std::string& path,
                                            const Neighborhood_options& options,
                                            Execution execution, Stage_clock& clock);

/// detect_holes_in_coordinates on `points` (and `normals`) arranged in their Hilbert order
/// (Spatial_order, timed as stage "order"), from checked_nearest_neighbors' pass; the result
/// names the cloud's ids. The points and normals are arranged in place for the run (one copy of
/// the cloud is held) and given back in the cloud's order at its end.
/// \throws as checked_nearest_neighbors and detect_holes_in_coordinates.
Detection checked_detection(Point_coordinates& points, Normal_vectors* normals,
                            const std::string& path, const Detection_options& options,
                            Execution execution, Stage_clock& clock,
                            const Progress_callback& progress = {});

} // namespace holes3d::cli

#endif // HOLES3D_CLI_CLOUD_INPUT_H
