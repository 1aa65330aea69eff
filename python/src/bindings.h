// The parts of the module, one per file, and what they share.
#ifndef HOLES3D_PYTHON_BINDINGS_H
#define HOLES3D_PYTHON_BINDINGS_H

#include <holes3d/core/detection.h>
#include <holes3d/core/detection_options.h>
#include <holes3d/core/stage_clock.h>

#include <pybind11/pybind11.h>

#include <vector>

namespace holes3d::python {

namespace py = pybind11;

/// What holes3d.detect returns (Python class Detection): the core's result, the probabilities
/// as one array, and the time of the whole call.
struct Python_detection
{
  Detection detection;
  std::vector<double> probabilities;
  double seconds = 0;
};

/// detect, Detection and the classes of its fields.
void bind_detection(py::module_& m);
/// betti and Betti_numbers.
void bind_topology(py::module_& m);
/// read_point_cloud.
void bind_io(py::module_& m);
/// evaluate.
void bind_evaluation(py::module_& m);

/// Every option, nested as in report.json's "options".
py::dict options_dict(const Detection_options& options);
/// Seconds per stage in run order (a stage run twice summed), and "total".
py::dict seconds_dict(const Stage_seconds& stages, double total);

} // namespace holes3d::python

#endif // HOLES3D_PYTHON_BINDINGS_H
