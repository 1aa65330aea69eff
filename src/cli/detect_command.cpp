#include "detect_command.h"

#include "arguments.h"
#include "cloud_input.h"
#include "detect_outputs.h"
#include "detect_summary.h"
#include "detect_view.h"
#include "output_directory.h"
#include "output_file.h"
#include "result_view.h"
#include "run_record.h"
#include "stage_display.h"

#include <holes3d/core/detection.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>
#include <vector>

namespace holes3d::cli {

namespace {

std::string format(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

std::string files_footer()
{
  std::string text = "Files in DIR, all replaced together at the end (a failed run leaves none):\n";
  for (const Output_file_description& file : detect_output_files())
    text += "  " + std::string(file.name) + std::string(14 - std::string(file.name).size(), ' ') +
            file.description + "\n";
  return text + "JSON keys: command cloud out points spacing radius k betti_0 betti_1 (null for "
                "--method feature)\nloops holes (loops not outer) loop_types {surface physical "
                "outer unknown} boundary_points warnings seconds.";
}

} // namespace

CLI::App* add_detect_command(CLI::App& app, Detect_arguments& arguments)
{
  const Detection_options defaults;
  CLI::App* detect = app.add_subcommand(
      "detect", "Hole boundaries: boundary points and one closed loop per hole or outer border, "
                "written as files into an output directory");
  add_cloud_options(*detect, arguments.cloud);
  detect
      ->add_option("-o,--out", arguments.out,
                   "Output directory, created if missing (default: NAME.holes next to the "
                   "cloud, NAME its file name without the extension)")
      ->type_name("DIR");
  detect
      ->add_option("--threshold", arguments.threshold,
                   "Boundary probability above which a point is a boundary candidate, in [0, 1] "
                   "(default: " +
                       format(defaults.threshold) + ")")
      ->type_name("T");
  detect
      ->add_option("--method", arguments.method,
                   "combined: boundary-graph loops seeded by the minimal 1-cycles, plus loops "
                   "the topology cannot see (outer borders); feature: boundary-graph loops "
                   "only; topological: minimal 1-cycles and their constriction only (default: "
                   "combined)")
      ->type_name(choice_names<Detection_method>("|"));
  detect
      ->add_option("--boundary", arguments.boundary,
                   "Which of a loop's boundaries loops.txt carries: tightest (the tightest "
                   "closed one on the rim), minimal (1-cycle), search (boundary-graph loop) or "
                   "constricted (default: tightest)")
      ->type_name(choice_names<Boundary_kind>("|"));
  detect
      ->add_option("--surface-rule", arguments.surface_rule,
                   "Which holes are surface holes: not_physical (every hole without an "
                   "orthogonal chain of 25 %) or parallel_chain (the thesis: a parallel chain "
                   "of 25 %, else unknown) (default: not_physical)")
      ->type_name(choice_names<Surface_rule>("|"));
  detect
      ->add_option("--hole-plane", arguments.hole_plane,
                   "The hole's plane in the classification: sight (the direction the "
                   "boundary's normals are all orthogonal to, when the loop encloses area seen "
                   "along it; else as opening), opening (the least-squares plane of the "
                   "tightest 1-cycle around the hole, when there is one) or boundary (the "
                   "reported boundary's own, as in the thesis) (default: sight)")
      ->type_name(choice_names<Hole_plane>("|"));
  detect
      ->add_option("--rim-normals", arguments.rim_normals,
                   "Which normals the classification takes at a loop's vertices when they are "
                   "estimated: quadric (the normal at the point of a least-squares quadric, "
                   "where it fits significantly better than a plane: a border on a curved "
                   "silhouette) or plane (the PCA normals, as in the thesis) (default: quadric)")
      ->type_name(choice_names<Rim_normals>("|"));
  detect
      ->add_option("--patch-rule", arguments.patch_rule,
                   "Which points cover a loop when telling an outer border from a hole: facing "
                   "(those near the loop whose normal faces along the loop's normal; the only "
                   "border of a surface is also judged by projection) or projection (every "
                   "point of the patch projecting inside it) (default: facing)")
      ->type_name(choice_names<Patch_rule>("|"));
  detect
      ->add_option("--chain-rule", arguments.chain_rule,
                   "Which boundary-graph paths that close no loop give boundary points (a "
                   "broken border): chain_cover (every long branch, length scaled by the "
                   "sampling irregularity) or longest_path (each component's longest path, as "
                   "before issue 12) (default: chain_cover)")
      ->type_name(choice_names<Chain_rule>("|"));
  detect
      ->add_option("--notch-fraction", arguments.notch_fraction,
                   "A candidate hole lying on a boundary-graph component more than 1 / F times "
                   "its size is a notch of a longer border, not a hole; 0 turns the test off, "
                   "in [0, 1] (default: " +
                       format(defaults.notch_fraction) + ")")
      ->type_name("F");
  detect
      ->add_option("--rim-band", arguments.rim_band,
                   "The candidates within F average spacings of a loop or open chain are "
                   "boundary points too (the rim band); 0: the loops' and chains' vertices alone "
                   "(default: " +
                       format(defaults.rim_band_factor) + ")")
      ->type_name("F");
  detect
      ->add_option("--structured-irregularity", arguments.structured_irregularity,
                   "Below this sampling irregularity (range scans about 0.08, uniform random "
                   "0.5) every candidate at --link-threshold linked to the reported boundary "
                   "through such candidates is a boundary point too (a scan border or small "
                   "hole that closes no loop); 0 turns it off (default: " +
                       format(defaults.structured_sampling_irregularity) + ")")
      ->type_name("X");
  detect
      ->add_option("--link-threshold", arguments.link_threshold,
                   "On structured sampling, the lower threshold of a hysteresis: a point that "
                   "passes the candidate test at it links to the reported boundary, in [0, 1] "
                   "(default: " +
                       format(defaults.structured_link_threshold) + ")")
      ->type_name("P");
  detect
      ->add_option("--svg", arguments.svg,
                   "Also write a picture of the result: the cloud seen along its smallest "
                   "principal axis, the loops coloured by type, a legend (written atomically)")
      ->type_name("FILE");
  detect->add_flag("--estimate-normals", arguments.estimate_normals,
                   "Estimate normals (PCA) even when the cloud's file has some (PLY nx ny nz, "
                   "XYZ with 6 columns, NOFF); by default the file's normals are used");
  detect->footer(files_footer());
  return detect;
}

std::string default_output_directory(const std::string& cloud)
{
  const std::filesystem::path path(cloud);
  return (path.parent_path() / (path.stem().string() + ".holes")).string();
}

void run_detect_command(const Detect_arguments& arguments)
{
  const Cloud_options cloud_options = parse_cloud_arguments(arguments.cloud);
  Detection_options options;
  options.neighborhood = cloud_options.neighborhood;
  if (!arguments.threshold.empty())
    options.threshold = parse_fraction("--threshold", arguments.threshold);
  if (!arguments.method.empty())
    options.method = parse_option_choice<Detection_method>("--method", arguments.method);
  if (!arguments.boundary.empty())
    options.boundary = parse_option_choice<Boundary_kind>("--boundary", arguments.boundary);
  if (!arguments.surface_rule.empty())
    options.hole_classification.surface_rule =
        parse_option_choice<Surface_rule>("--surface-rule", arguments.surface_rule);
  if (!arguments.hole_plane.empty())
    options.hole_plane = parse_option_choice<Hole_plane>("--hole-plane", arguments.hole_plane);
  if (!arguments.rim_normals.empty())
    options.rim_normals = parse_option_choice<Rim_normals>("--rim-normals", arguments.rim_normals);
  if (!arguments.chain_rule.empty())
    options.chain_rule = parse_option_choice<Chain_rule>("--chain-rule", arguments.chain_rule);
  if (!arguments.notch_fraction.empty())
    options.notch_fraction = parse_fraction("--notch-fraction", arguments.notch_fraction);
  if (!arguments.rim_band.empty())
    options.rim_band_factor = parse_non_negative_number("--rim-band", arguments.rim_band);
  if (!arguments.structured_irregularity.empty())
    options.structured_sampling_irregularity =
        parse_fraction("--structured-irregularity", arguments.structured_irregularity);
  if (!arguments.link_threshold.empty())
    options.structured_link_threshold =
        parse_fraction("--link-threshold", arguments.link_threshold);
  if (!arguments.patch_rule.empty())
    options.patch_rule = parse_option_choice<Patch_rule>("--patch-rule", arguments.patch_rule);

  const Thread_limit threads(cloud_options.threads);
  const Execution execution = cloud_options.execution();
  const std::string& cloud = cloud_options.cloud;
  Run_record record;
  record.command = "detect";
  record.cloud = cloud;
  record.out = arguments.out.empty() ? default_output_directory(cloud) : arguments.out;
  record.threads = Thread_limit::active(execution);
  record.default_radius = options.neighborhood.epsilon == 0;
  const Progress_callback display = stage_display(cloud_options.quiet);
  Stage_clock clock(record.seconds, display);

  // The default directory is named after the cloud: a missing cloud is the error to report,
  // not the directory (read_points names the problem).
  if (arguments.out.empty() && !std::filesystem::is_regular_file(cloud))
    read_cloud(cloud);
  // Before any work: a run that cannot write its result fails at once.
  std::vector<std::string> names;
  for (const Output_file_description& file : detect_output_files())
    names.emplace_back(file.name);
  Output_directory directory(record.out, names);
  std::optional<Output_file> svg_file;
  if (!arguments.svg.empty())
    svg_file.emplace(arguments.svg);

  clock.start("read", 0);
  Point_cloud input = read_cloud_with_normals(cloud);
  if (arguments.estimate_normals)
    input.normals.reset();
  record.points = input.points.size();
  const Detection detection =
      checked_detection(input.points, input.normals ? &*input.normals : nullptr, cloud, options,
                        execution, clock, display);
  record.seconds.insert(record.seconds.end(), detection.diagnostics.seconds.begin(),
                        detection.diagnostics.seconds.end());
  // report.json gets the total up to here; the terminal output adds the writing.
  Run_record reported = record;
  reported.seconds.emplace_back("total", clock.elapsed());

  clock.start("write", 1);
  for (const Output_file_description& file : detect_output_files())
    directory.write(file.name, file.content(reported, input.points, detection));
  if (svg_file)
    svg_file->write(view_svg(detect_view_scene(input.points, reported, detection)));
  directory.publish();
  if (svg_file)
    svg_file->publish();
  clock.stop();
  record.seconds.emplace_back("total", clock.elapsed());

  if (!cloud_options.quiet)
    std::cerr << detect_summary_text(record, detection) << std::flush;
  std::cout << detect_json_line(record, detection) << std::endl;
}

} // namespace holes3d::cli
