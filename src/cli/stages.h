// Timing of consecutive stages, and their names on stderr for a person watching a long run.
#ifndef HOLES3D_CLI_STAGES_H
#define HOLES3D_CLI_STAGES_H

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace holes3d::cli {

/// Stage name and seconds, in run order.
using Stage_seconds = std::vector<std::pair<std::string, double>>;

class Stages
{
public:
  /// Progress lines go to stderr only when it is a terminal and not `quiet`.
  Stages(Stage_seconds& seconds, bool quiet);
  /// Starts timing `name`, showing `description`.
  void begin(const std::string& name, const std::string& description);
  /// Records the stage begun last.
  void end();
  /// Shows a progress line without timing (stages timed elsewhere).
  void show(const std::string& description) const;
  /// Seconds since construction.
  double elapsed() const;
  /// Records "total".
  void finish();

private:
  using Clock = std::chrono::steady_clock;

  Stage_seconds& seconds_;
  bool verbose_;
  Clock::time_point start_, stage_start_;
  std::string name_;
};

} // namespace holes3d::cli

#endif // HOLES3D_CLI_STAGES_H
