#include "run_control.h"

#include <stdexcept>

namespace holes3d::python {

Run_control::Run_control(const std::optional<long long>& threads, py::object progress)
    : progress_(std::move(progress))
{
  if (threads) {
    if (*threads < 1)
      throw std::invalid_argument("threads: must be at least 1, got " + std::to_string(*threads));
    limit_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                   static_cast<std::size_t>(*threads));
    if (*threads == 1)
      execution_ = Execution::sequential;
  }
  if (!progress_.is_none() && !PyCallable_Check(progress_.ptr()))
    throw std::invalid_argument("progress: must be callable (stage, fraction) or None");
  callback_ = [this](const std::string& stage, double fraction) {
    return on_stage(stage, fraction);
  };
}

bool Run_control::on_stage(const std::string& stage, double fraction)
{
  py::gil_scoped_acquire gil;
  try {
    // Runs the Python signal handlers (main thread only): Ctrl-C raises KeyboardInterrupt here.
    if (PyErr_CheckSignals() != 0)
      throw py::error_already_set();
    if (!progress_.is_none())
      progress_(stage, fraction);
    return true;
  } catch (py::error_already_set& error) {
    cancellation_ = std::move(error);
    return false;
  }
}

} // namespace holes3d::python
