// Reading a holebench ground-truth file (NAME.gt.json, format "holebench-gt/1", described in
// ../shared/eval/README.md) into the core's Ground_truth.
#ifndef HOLES3D_TOOLS_GROUND_TRUTH_H
#define HOLES3D_TOOLS_GROUND_TRUTH_H

#include <holes3d/tools/evaluation.h>

#include <holes3d/core/types.h>

#include <cstddef>
#include <string>

namespace holes3d::tools {

struct Ground_truth_file
{
  Ground_truth ground_truth;
  std::size_t point_count = 0;
  /// The cloud the file names, as a path next to the file; empty when it names none.
  std::string cloud;
};

/// Reads and checks a ground-truth file: the format tag, n_points, and per hole its id (unique),
/// type, rim (ids below n_points), accept_types, rim_role, match (winding parameters, center
/// and axis when by_winding) and optional flag.
/// \throws holes3d::Input_error naming the file and the problem.
Ground_truth_file read_ground_truth(const std::string& path);

/// A ground-truth file with the cloud it describes (what evaluate --gt scores against).
struct Ground_truth_scene
{
  Ground_truth ground_truth;
  /// The cloud's path and its points.
  std::string cloud;
  Point_coordinates points;
};

/// Reads the ground truth at `path` and the cloud `cloud`, or the one the file names when
/// `cloud` is empty.
/// \throws holes3d::Input_error as read_ground_truth and read_points do, and if no cloud is
///         named, or the cloud's point count differs from the file's or is below 2.
Ground_truth_scene read_ground_truth_scene(const std::string& path, const std::string& cloud);

/// The type names of loops.txt and of the ground truth: surface, physical, outer, unknown.
/// \returns false when `name` is none of them.
bool parse_loop_type(const std::string& name, Loop_type& type);

} // namespace holes3d::tools

#endif // HOLES3D_TOOLS_GROUND_TRUTH_H
