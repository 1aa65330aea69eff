// holes3d.evaluate: `holes3d evaluate --gt` on a detect output directory or on a Detection,
// the summary as the command line prints it (its JSON line, as a dict).
#include "bindings.h"

#include <holes3d/tools/detection_files.h>
#include <holes3d/tools/evaluation_report.h>
#include <holes3d/tools/ground_truth.h>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace holes3d::python {

namespace {

using namespace holes3d::tools;

/// What is scored: the detection's boundary points and loops.
Detection_files detection_files(const Detection& detection, std::size_t point_count)
{
  const std::size_t points = detection.per_point.loop_of_point.size();
  if (points != point_count)
    throw std::invalid_argument("detected: a Detection of " + std::to_string(points) +
                                " points, but the cloud has " + std::to_string(point_count));
  Detection_files files;
  files.boundary = detection.per_point.boundary_points;
  files.loops = loops_file_lines(detection);
  return files;
}

py::object run_evaluate(const std::filesystem::path& ground_truth, py::object detected,
                        const std::optional<std::filesystem::path>& cloud,
                        std::optional<double> tolerance_factor,
                        std::optional<double> match_fraction,
                        std::optional<double> adjacency_factor)
{
  Evaluation_options options;
  if (tolerance_factor)
    options.tolerance_factor = *tolerance_factor;
  if (match_fraction)
    options.match_fraction = *match_fraction;
  if (adjacency_factor)
    options.adjacency_factor = *adjacency_factor;
  const Detection* detection = nullptr;
  std::string directory;
  if (py::isinstance<Python_detection>(detected))
    detection = &detected.cast<const Python_detection&>().detection;
  else
    directory = py::str(py::module_::import("os").attr("fspath")(detected));

  const std::string line = [&] {
    py::gil_scoped_release release;
    const Ground_truth_scene scene =
        read_ground_truth_scene(ground_truth.string(), cloud ? cloud->string() : "");
    std::vector<std::string> warnings;
    const Detection_files files =
        detection ? detection_files(*detection, scene.points.size())
                  : read_detection_directory(directory, scene.points.size(), warnings);
    const Evaluation evaluation =
        evaluate_detection(scene.points, scene.ground_truth, files.boundary, files.loops, options);
    std::vector<std::pair<std::string, std::string>> inputs = {{"gt", ground_truth.string()},
                                                               {"cloud", scene.cloud}};
    if (!detection)
      inputs.emplace_back("detected", directory);
    return evaluation_json_line(scene.ground_truth, evaluation, warnings, inputs);
  }();
  return py::module_::import("json").attr("loads")(line);
}

} // namespace

void bind_evaluation(py::module_& m)
{
  m.def("evaluate", &run_evaluate,
        R"doc(Scores a detection against a holebench ground truth (NAME.gt.json), as
`holes3d evaluate --gt GROUND_TRUTH --detected DIR [--cloud CLOUD]` does: boundary precision,
recall and F1, holes matched, false, merged and duplicate loops, classification accuracy,
closure (the holebench scorer's definitions, ../shared/eval/README.md).

  ground_truth      path of the ground-truth file.
  detected          a detect output directory (str or os.PathLike) holding boundary.txt and /
                    or loops.txt, or a Detection (holes3d.detect's result on the same cloud:
                    its boundary_points and its loops' vertices are scored).
  cloud             the cloud's path (None: the one the ground truth names, next to it).
  tolerance_factor  distance tolerance in median nearest-neighbour spacings (None: 2).
  match_fraction    fraction of a loop's points near a rim for a match, in (0, 1] (None: 0.6).
  adjacency_factor  consecutive loop points are adjacent within this many spacings (None: 4).

Returns the dict of the command line's JSON line: command, gt, cloud, detected (directories
only), scene, n_points, spacing_median_nn, tol, adj_tol, match_frac, boundary{...},
holes{...}, classification{...}, closure{...}, per_hole[...], combined, warnings, ok.
Raises holes3d.InputError (a ValueError) for unreadable or inconsistent files, with the
command line's message, and ValueError for bad options.)doc",
        py::arg("ground_truth"), py::arg("detected"), py::kw_only(), py::arg("cloud") = py::none(),
        py::arg("tolerance_factor") = py::none(), py::arg("match_fraction") = py::none(),
        py::arg("adjacency_factor") = py::none());
}

} // namespace holes3d::python
