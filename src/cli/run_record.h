// What a command run records besides its results: the input, the output, the threads and the
// time per stage. One record for every command that reads a cloud.
#ifndef HOLES3D_CLI_RUN_RECORD_H
#define HOLES3D_CLI_RUN_RECORD_H

#include <holes3d/core/stage_clock.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>

namespace holes3d::cli {

struct Run_record
{
  /// betti, cycles or detect.
  std::string command;
  std::string cloud;
  /// The output file or directory (none for betti).
  std::string out;
  std::size_t points = 0;
  std::size_t threads = 1;
  /// Whether the radius was the default (a multiple of the spacing).
  bool default_radius = true;
  /// read, estimate, the pipeline's stages, "total" last.
  Stage_seconds seconds;
};

/// The keys every JSON line and report.json begin with: command, cloud, out (when there is
/// one), points.
nlohmann::ordered_json run_json_head(const Run_record& record);

/// {"stage": seconds, ...} in run order.
nlohmann::ordered_json seconds_json(const Stage_seconds& seconds);

/// "read 0.010 s, neighborhood 0.200 s, ...".
std::string seconds_text(const Stage_seconds& seconds);

/// A Betti number, or null when it was not computed.
nlohmann::ordered_json betti_json(const std::optional<std::size_t>& betti);

/// One JSON line (no newline); file names need not be UTF-8, so what JSON cannot carry is
/// replaced instead of throwing.
std::string json_line(const nlohmann::ordered_json& json);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_RUN_RECORD_H
