// How a computation runs under Python: on the threads asked for, with the GIL released, and
// cancelled at the next stage by Ctrl-C (any Python signal handler that raises) or by an
// exception from the caller's progress function, whose exception then propagates.
#ifndef HOLES3D_PYTHON_RUN_CONTROL_H
#define HOLES3D_PYTHON_RUN_CONTROL_H

#include <holes3d/core/stage_clock.h>
#include <holes3d/core/types.h>

#include <pybind11/pybind11.h>
#include <tbb/global_control.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>

namespace holes3d::python {

namespace py = pybind11;

class Run_control
{
public:
  /// `threads`: empty for all cores, else at least 1 (1 runs sequentially); the limit holds
  /// while this object lives. `progress`: None, or a callable (stage: str, fraction: float).
  /// \throws std::invalid_argument (ValueError) for threads < 1 or a progress that is not
  ///         callable.
  Run_control(const std::optional<long long>& threads, py::object progress);
  Run_control(const Run_control&) = delete;
  Run_control& operator=(const Run_control&) = delete;

  /// Runs `work(execution, callback)` with the GIL released; `callback` is the core's progress
  /// callback (it takes the GIL for the checks). Then raises the Python exception that cancelled
  /// the run, if any; otherwise returns what `work` returned.
  template <class Work>
  auto run(Work&& work)
  {
    auto result = [&] {
      py::gil_scoped_release release;
      return work(execution_, callback_);
    }();
    if (cancellation_) {
      py::error_already_set error = std::move(*cancellation_);
      cancellation_.reset();
      throw error;
    }
    return result;
  }

private:
  bool on_stage(const std::string& stage, double fraction);

  std::unique_ptr<tbb::global_control> limit_;
  Execution execution_ = Execution::parallel;
  py::object progress_;
  std::optional<py::error_already_set> cancellation_;
  Progress_callback callback_;
};

} // namespace holes3d::python

#endif // HOLES3D_PYTHON_RUN_CONTROL_H
