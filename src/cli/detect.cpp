#include "detect.h"

#include "cloud_input.h"
#include "detect_outputs.h"
#include "detect_report.h"
#include "detect_view.h"
#include "output_directory.h"
#include "output_file.h"
#include "result_view.h"
#include "stages.h"

#include <filesystem>
#include <iostream>
#include <optional>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

namespace holes3d::cli {

namespace {

std::size_t thread_count(Execution execution)
{
#ifdef CGAL_LINKED_WITH_TBB
  if (execution == Execution::parallel)
    return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
#endif
  static_cast<void>(execution);
  return 1;
}

} // namespace

std::string default_output_directory(const std::string& cloud)
{
  const std::filesystem::path path(cloud);
  return (path.parent_path() / (path.stem().string() + ".holes")).string();
}

void run_detect(const Detect_options& options)
{
  const Execution execution = options.threads == 1 ? Execution::sequential : Execution::parallel;
  Detect_report report;
  report.cloud = options.cloud;
  report.out = options.out.empty() ? default_output_directory(options.cloud) : options.out;
  report.options = options.detection;
  report.threads = thread_count(execution);
  Stage_seconds seconds;
  Stages stages(seconds, options.quiet);

  // The default directory is named after the cloud: a missing cloud is the error to report,
  // not the directory (read_points names the problem).
  if (options.out.empty() && !std::filesystem::is_regular_file(options.cloud))
    read_cloud(options.cloud);
  // Before any work: a run that cannot write its result fails at once.
  Output_directory directory(report.out, {boundary_file_name, loops_file_name, report_file_name,
                                          points_file_name, view_file_name});
  std::optional<Output_file> svg_file;
  if (!options.svg.empty())
    svg_file.emplace(options.svg);

  stages.begin("read", "reading " + options.cloud);
  Point_cloud cloud = read_cloud_with_normals(options.cloud);
  const Point_coordinates points = std::move(cloud.points);
  if (!options.file_normals)
    cloud.normals.reset();
  report.file_normals = cloud.normals.has_value();
  stages.end();
  report.points = points.size();

  stages.begin("estimate", "checking the size of the graph");
  check_graph_size(points, options.cloud, options.detection.neighborhood, execution);
  stages.end();

  Detection_options detection_options = options.detection;
  detection_options.progress = [&stages](const std::string& stage) { stages.show(stage); };
  const Detection detection = detect_holes_in_coordinates(
      points, detection_options, cloud.normals ? &*cloud.normals : nullptr, execution);
  seconds.insert(seconds.end(), detection.seconds.begin(), detection.seconds.end());
  // report.json gets the total up to here; the terminal output adds the writing.
  report.seconds = seconds;
  report.seconds.emplace_back("total", stages.elapsed());

  stages.begin("write", "writing " + report.out);
  directory.write(boundary_file_name, boundary_text(detection));
  directory.write(loops_file_name, loops_text(detection));
  directory.write(report_file_name, report_json(report, detection));
  directory.write(points_file_name, points_ply(points, detection));
  const View_scene view = detect_view_scene(points, report, detection);
  directory.write(view_file_name, view_html(view));
  if (svg_file)
    svg_file->write(view_svg(view));
  directory.publish();
  if (svg_file)
    svg_file->publish();
  stages.end();
  stages.finish();

  if (!options.quiet)
    std::cerr << detect_summary_text(report, detection, seconds) << std::flush;
  std::cout << detect_json_line(report, detection, seconds) << std::endl;
}

} // namespace holes3d::cli
