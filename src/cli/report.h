// What a run measured, and its two renderings: the human summary (stderr) and the JSON line
// (stdout).
#ifndef HOLES3D_CLI_REPORT_H
#define HOLES3D_CLI_REPORT_H

#include <holes3d/core/types.h>

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace holes3d::cli {

struct Run_report
{
  bool cycles = false;
  std::string cloud;
  std::size_t points = 0;
  double spacing = 0;
  double radius = 0;
  /// True when the radius is the default, a multiple of the spacing.
  bool default_radius = true;
  double radius_factor = 0;
  std::size_t k = 0;
  std::size_t graph_edges = 0;
  std::size_t edges = 0;
  std::size_t triangles = 0;
  std::size_t beta0 = 0;
  std::size_t beta1 = 0;
  /// The essential edges as (u, v), u < v, in essential-edge order.
  std::vector<std::array<Point_id, 2>> essential_edges;
  /// cycles only: the file, the loops written, the loops that are not holes.
  std::string out;
  std::size_t cycles_written = 0;
  std::size_t not_holes = 0;
  /// Stage name and duration, in run order; "total" last.
  std::vector<std::pair<std::string, double>> seconds;
};

/// Several lines, each ending in '\n'.
std::string summary_text(const Run_report& report);

/// One JSON object, no newline.
std::string json_line(const Run_report& report);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_REPORT_H
