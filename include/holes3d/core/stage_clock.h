// Timing the stages of a run, reporting progress and asking whether to go on: one clock for the
// detection pipeline and the command line.
#ifndef HOLES3D_CORE_STAGE_CLOCK_H
#define HOLES3D_CORE_STAGE_CLOCK_H

#include <chrono>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace holes3d {

/// Stage name and seconds, in run order.
using Stage_seconds = std::vector<std::pair<std::string, double>>;

/// Called as each stage starts with its name and the fraction of the run done before it, in
/// [0, 1] (and with "done", 1 at the end), and within a long stage (the minimal cycles) with its
/// name again as it advances. Returning false cancels the run at that point.
using Progress_callback = std::function<bool(const std::string& stage, double fraction)>;

/// Times consecutive stages into a Stage_seconds and announces each start.
class Stage_clock
{
public:
  /// Records into `seconds`, announces each stage to `progress` (if any).
  explicit Stage_clock(Stage_seconds& seconds, Progress_callback progress = {})
      : seconds_(seconds), progress_(std::move(progress)), start_(Clock::now())
  {
  }
  Stage_clock(const Stage_clock&) = delete;
  Stage_clock& operator=(const Stage_clock&) = delete;
  ~Stage_clock() { stop(); }

  /// Ends the running stage and starts `name`, `fraction` of the run being done.
  /// \returns false when the progress callback asks to cancel (the stage is not started).
  bool start(const std::string& name, double fraction)
  {
    stop();
    if (progress_ && !progress_(name, fraction))
      return false;
    name_ = name;
    stage_start_ = Clock::now();
    return true;
  }
  /// Reports progress within the running stage, `fraction` of the run being done.
  /// \returns false when the progress callback asks to cancel.
  bool advance(double fraction)
  {
    return !progress_ || name_.empty() || progress_(name_, fraction);
  }
  /// Ends the running stage, if any.
  void stop()
  {
    if (name_.empty())
      return;
    seconds_.emplace_back(name_, seconds_since(stage_start_));
    name_.clear();
  }
  /// Seconds since construction.
  double elapsed() const { return seconds_since(start_); }

private:
  using Clock = std::chrono::steady_clock;
  static double seconds_since(Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  Stage_seconds& seconds_;
  Progress_callback progress_;
  Clock::time_point start_, stage_start_;
  std::string name_;
};

} // namespace holes3d

#endif // HOLES3D_CORE_STAGE_CLOCK_H
