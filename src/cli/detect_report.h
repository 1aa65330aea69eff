// What a detect run used and measured besides the Detection itself, and its two renderings on
// the terminal: the human summary (stderr) and the JSON line (stdout).
#ifndef HOLES3D_CLI_DETECT_REPORT_H
#define HOLES3D_CLI_DETECT_REPORT_H

#include "stages.h"

#include <holes3d/core/hole_detection.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace holes3d::cli {

/// The output file names inside the output directory.
constexpr const char* boundary_file_name = "boundary.txt";
constexpr const char* loops_file_name = "loops.txt";
constexpr const char* report_file_name = "report.json";
constexpr const char* points_file_name = "points.ply";
constexpr const char* view_file_name = "view.html";

struct Detect_report
{
  std::string cloud;
  /// The output directory.
  std::string out;
  std::size_t points = 0;
  /// The options passed to the pipeline (radius 0 when it is the default).
  Detection_options options;
  std::size_t threads = 1;
  /// Whether the normals came from the cloud's file (else they were estimated).
  bool file_normals = false;
  /// read, estimate, then the pipeline's stages; "total" (before the files are written) last.
  Stage_seconds seconds;
};

/// The keys report.json and the JSON line begin with: command, cloud, out, points, spacing,
/// radius.
nlohmann::ordered_json detect_json_head(const Detect_report& report, const Detection& detection);

/// A Betti number, or null when the method did not compute it.
nlohmann::ordered_json betti_json(const std::optional<std::size_t>& betti);

/// Loops per Loop_type, indexed by the enum value.
std::array<std::size_t, 4> count_loop_types(const Detection& detection);

/// Several lines, each ending in '\n'. `seconds` are the timings to show (with the writing).
std::string detect_summary_text(const Detect_report& report, const Detection& detection,
                                const Stage_seconds& seconds);

/// One JSON object, no newline.
std::string detect_json_line(const Detect_report& report, const Detection& detection,
                             const Stage_seconds& seconds);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_DETECT_REPORT_H
