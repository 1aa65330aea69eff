#include "evaluate.h"

#include "cloud_input.h"

#include <holes3d/core/detection.h>
#include <holes3d/tools/detection_files.h>
#include <holes3d/tools/evaluation_report.h>
#include <holes3d/tools/ground_truth.h>
#include <holes3d/tools/reference_mesh.h>

#include <iostream>
#include <utility>

namespace holes3d::cli {

using namespace holes3d::tools;

namespace {

void print(const Ground_truth& ground_truth, const Evaluation& evaluation,
           const std::vector<std::string>& warnings,
           const std::vector<std::pair<std::string, std::string>>& inputs, bool quiet)
{
  if (!quiet)
    std::cerr << evaluation_text(ground_truth, evaluation, warnings) << std::flush;
  std::cout << evaluation_json_line(ground_truth, evaluation, warnings, inputs) << std::endl;
}

void evaluate_ground_truth_file(const Evaluate_options& options)
{
  const Ground_truth_scene scene = read_ground_truth_scene(options.ground_truth, options.cloud);
  std::vector<std::string> warnings;
  const Detection_files files =
      read_detection_directory(options.detected, scene.points.size(), warnings);
  const Evaluation evaluation = evaluate_detection(scene.points, scene.ground_truth, files.boundary,
                                                   files.loops, options.evaluation);
  print(scene.ground_truth, evaluation, warnings,
        {{"gt", options.ground_truth}, {"cloud", scene.cloud}, {"detected", options.detected}},
        options.quiet);
}

void evaluate_reference_mesh(const Evaluate_options& options)
{
  Reference_scene scene = read_reference_scene(options.reference, options.samples);
  Stage_seconds untimed;
  Stage_clock clock(untimed);
  const Detection detection = checked_detection(scene.points, nullptr, options.reference,
                                                options.detection, Execution::parallel, clock);
  const Evaluation evaluation =
      evaluate_detection(scene.points, scene.ground_truth, detection.per_point.boundary_points,
                         loops_file_lines(detection), options.evaluation);
  print(scene.ground_truth, evaluation, scene.warnings,
        {{"reference", options.reference},
         {"cloud_source",
          options.samples > 0 ? std::to_string(options.samples) + " samples" : "vertices"}},
        options.quiet);
}

} // namespace

void run_evaluate(const Evaluate_options& options)
{
  if (options.reference.empty())
    evaluate_ground_truth_file(options);
  else
    evaluate_reference_mesh(options);
}

} // namespace holes3d::cli
