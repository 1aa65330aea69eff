// Reading a detector's output files (../shared/eval/README.md): boundary.txt, one point index
// per line, and loops.txt, one loop per line "TYPE i1 i2 ...". '#' starts a comment, blank lines
// are skipped, indices may be separated by blanks or commas.
#ifndef HOLES3D_TOOLS_DETECTION_FILES_H
#define HOLES3D_TOOLS_DETECTION_FILES_H

#include <holes3d/core/detection.h>
#include <holes3d/core/types.h>
#include <holes3d/tools/evaluation.h>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace holes3d::tools {

/// The names holes3d detect gives them in its output directory.
constexpr const char* boundary_file_name = "boundary.txt";
constexpr const char* loops_file_name = "loops.txt";

/// The lines holes3d detect writes to loops.txt for `detection`: each loop's reported boundary
/// in loop order, then each open outer border (type outer).
std::vector<Scored_loop> loops_file_lines(const Detection& detection);

/// The indices of a boundary file, ascending, duplicates removed (and reported in `warnings`).
/// \throws holes3d::Input_error naming the file and line of a token that is not an integer
///         index (a "12.0" is read as 12) or is outside [0, point_count).
std::vector<Point_id> read_boundary_file(const std::string& path, std::size_t point_count,
                                         std::vector<std::string>& warnings);

/// The loops of a loops file. The type is case-insensitive; a closing repetition of the first
/// index is dropped.
/// \throws holes3d::Input_error for an unknown type, a bad index (as read_boundary_file) or a
///         loop without indices.
std::vector<Scored_loop> read_loops_file(const std::string& path, std::size_t point_count,
                                         std::vector<std::string>& warnings);

/// What a detection directory holds: its boundary file and / or its loops file.
struct Detection_files
{
  std::optional<std::vector<Point_id>> boundary;
  std::optional<std::vector<Scored_loop>> loops;
};

/// The boundary.txt and loops.txt of `directory` (a detect output directory), those present.
/// \throws holes3d::Input_error if `directory` is not a directory or holds neither, or as
///         read_boundary_file and read_loops_file.
Detection_files read_detection_directory(const std::string& directory, std::size_t point_count,
                                         std::vector<std::string>& warnings);

} // namespace holes3d::tools

#endif // HOLES3D_TOOLS_DETECTION_FILES_H
