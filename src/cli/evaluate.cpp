#include "evaluate.h"

#include "arguments.h"
#include "cloud_input.h"
#include "detect_outputs.h"

#include <holes3d/io/read_point_cloud.h>
#include <holes3d/tools/detection_files.h>
#include <holes3d/tools/evaluation_report.h>
#include <holes3d/tools/ground_truth.h>
#include <holes3d/tools/reference_mesh.h>

#include <filesystem>
#include <iostream>
#include <optional>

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
  const Ground_truth_file truth = read_ground_truth(options.ground_truth);
  const std::string cloud = options.cloud.empty() ? truth.cloud : options.cloud;
  if (cloud.empty())
    throw Input_error(options.ground_truth, "names no cloud; pass --cloud");
  const Point_coordinates points = read_points(cloud);
  if (points.size() != truth.point_count)
    throw Input_error(cloud, "has " + std::to_string(points.size()) +
                                 " points but the ground truth " + options.ground_truth + " says " +
                                 std::to_string(truth.point_count));
  if (points.size() < 2)
    throw Input_error(cloud, "only 1 point; at least 2 are needed for a spacing");

  const std::filesystem::path directory(options.detected);
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error))
    throw Usage_error("--detected " + options.detected + ": not a directory");
  const std::string boundary_path = (directory / boundary_file_name).string();
  const std::string loops_path = (directory / loops_file_name).string();
  const bool has_boundary = std::filesystem::exists(boundary_path, error);
  const bool has_loops = std::filesystem::exists(loops_path, error);
  if (!has_boundary && !has_loops)
    throw Usage_error("--detected " + options.detected + ": holds neither " + boundary_file_name +
                      " nor " + loops_file_name);

  std::vector<std::string> warnings;
  std::optional<std::vector<Point_id>> boundary;
  std::optional<std::vector<Scored_loop>> loops;
  if (has_boundary)
    boundary = read_boundary_file(boundary_path, points.size(), warnings);
  if (has_loops)
    loops = read_loops_file(loops_path, points.size(), warnings);
  const Evaluation evaluation =
      evaluate_detection(points, truth.ground_truth, boundary, loops, options.evaluation);
  print(truth.ground_truth, evaluation, warnings,
        {{"gt", options.ground_truth}, {"cloud", cloud}, {"detected", options.detected}},
        options.quiet);
}

void evaluate_reference_mesh(const Evaluate_options& options)
{
  const Reference_scene scene = read_reference_scene(options.reference, options.samples);
  check_graph_size(scene.points, options.reference, options.detection.neighborhood,
                   Execution::parallel);
  const Detection detection =
      detect_holes_in_coordinates(scene.points, options.detection, nullptr, Execution::parallel);
  std::vector<Scored_loop> loops;
  for (const Detected_loop& loop : detection.loops)
    loops.push_back({loop.type, loop.boundary().vertices});
  const Evaluation evaluation =
      evaluate_detection(scene.points, scene.ground_truth, detection.per_point.boundary_points,
                         loops, options.evaluation);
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
