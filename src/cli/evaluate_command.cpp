#include "evaluate_command.h"

#include "arguments.h"
#include "cloud_options.h"
#include "evaluate.h"

#include <optional>
#include <vector>

namespace holes3d::cli {

using namespace holes3d::tools;

namespace {

void refuse_with(bool given, const std::string& option, const std::string& mode)
{
  if (given)
    throw Usage_error("evaluate: " + option + " cannot be used with " + mode);
}

Evaluate_options checked(const Evaluate_arguments& a)
{
  Evaluate_options options;
  const bool reference = !a.reference.empty();
  if (reference == !a.ground_truth.empty())
    throw Usage_error("evaluate: give either --gt FILE --detected DIR or --reference MESH");
  if (reference) {
    refuse_with(!a.detected.empty(), "--detected", "--reference");
    refuse_with(!a.cloud.empty(), "--cloud", "--reference (the cloud comes from the mesh)");
    refuse_with(a.vertices && !a.samples.empty(), "--vertices", "--samples");
    options.reference = a.reference;
    if (!a.samples.empty())
      options.samples = parse_positive_integer("--samples", a.samples);
    Detection_options& detection = options.detection;
    if (!a.k.empty())
      detection.neighborhood.k = parse_positive_integer("--k", a.k);
    if (!a.radius.empty())
      detection.neighborhood.epsilon = parse_positive_number("--radius", a.radius);
    if (!a.threshold.empty())
      detection.threshold = parse_fraction("--threshold", a.threshold);
    if (!a.method.empty())
      detection.method = parse_option_choice<Detection_method>("--method", a.method);
  } else {
    if (a.detected.empty())
      throw Usage_error("evaluate: --gt needs --detected DIR (a detect output directory)");
    const std::string mode = "--gt (detect options apply to --reference only)";
    refuse_with(a.vertices, "--vertices", mode);
    for (const auto& [option, value] :
         std::vector<std::pair<std::string, std::string>>{{"--samples", a.samples},
                                                          {"--radius", a.radius},
                                                          {"--k", a.k},
                                                          {"--threshold", a.threshold},
                                                          {"--method", a.method}})
      refuse_with(!value.empty(), option, mode);
    options.ground_truth = a.ground_truth;
    options.detected = a.detected;
    options.cloud = a.cloud;
  }
  if (!a.tolerance_factor.empty())
    options.evaluation.tolerance_factor = parse_positive_number("--tol-factor", a.tolerance_factor);
  if (!a.match_fraction.empty()) {
    options.evaluation.match_fraction = parse_fraction("--match-frac", a.match_fraction);
    if (options.evaluation.match_fraction == 0)
      throw Usage_error("--match-frac: must be > 0, got " + a.match_fraction);
  }
  if (!a.adjacency_factor.empty())
    options.evaluation.adjacency_factor = parse_positive_number("--adj-factor", a.adjacency_factor);
  options.quiet = a.quiet;
  return options;
}

} // namespace

CLI::App* add_evaluate_command(CLI::App& app, Evaluate_arguments& a)
{
  CLI::App* command = app.add_subcommand(
      "evaluate", "Scores of a detection against ground truth (the holebench metrics): boundary "
                  "precision, recall and F1, holes matched, false loops, classification, closure");
  command->add_option("--gt", a.ground_truth, "Ground truth NAME.gt.json (holebench-gt/1)")
      ->type_name("FILE");
  command
      ->add_option("--detected", a.detected,
                   "Detection to score: a directory with boundary.txt and / or loops.txt (as "
                   "holes3d detect writes); without boundary.txt the loops' points are scored")
      ->type_name("DIR");
  command
      ->add_option("--cloud", a.cloud,
                   "The cloud (default: the one the ground truth names, "
                   "next to it)")
      ->type_name("FILE");
  command
      ->add_option("--reference", a.reference,
                   "Instead of --gt: a triangle mesh (.off, .ply, .obj) whose border cycles are "
                   "the truth; the cloud is made from it and detect runs on it")
      ->type_name("MESH");
  command->add_flag("--vertices", a.vertices,
                    "--reference: the cloud is the mesh's vertices "
                    "(the default)");
  command
      ->add_option("--samples", a.samples,
                   "--reference: the cloud is N points drawn uniformly on the faces (fixed "
                   "seed); a rim is the samples within 1.5 median spacings of the border")
      ->type_name("N");
  command->add_option("-r,--radius", a.radius, "--reference: detect's --radius")->type_name("R");
  command->add_option("-k,--k", a.k, "--reference: detect's --k")->type_name("K");
  command->add_option("--threshold", a.threshold, "--reference: detect's --threshold")
      ->type_name("T");
  command->add_option("--method", a.method, "--reference: detect's --method")
      ->type_name("combined|feature|topological");
  command->add_option("-t,--threads", a.threads, "Worker threads (default: all cores)")
      ->type_name("N");
  command
      ->add_option("--tol-factor", a.tolerance_factor,
                   "Distance tolerance in median nearest-neighbour spacings (default: 2)")
      ->type_name("F");
  command
      ->add_option("--match-frac", a.match_fraction,
                   "Fraction of a loop's points near a rim for a match (default: 0.6)")
      ->type_name("X");
  command
      ->add_option("--adj-factor", a.adjacency_factor,
                   "Consecutive loop points are adjacent within this many spacings (default: 4)")
      ->type_name("A");
  command->add_flag("-q,--quiet", a.quiet, "No table on stderr (the JSON line stays)");
  command->footer(
      "The metrics and their names are those of ../shared/eval/score.py (README there).\n"
      "JSON keys (last stdout line): command, the input files, scene n_points spacing_median_nn "
      "tol adj_tol\nmatch_frac boundary{n_detected n_gt n_optional tp fp neutral precision "
      "recall f1 fp_rate\nexact_precision exact_recall per_hole_recall} holes{n_gt n_matched "
      "recall n_matched_covered\nrecall_covered n_outer outer_matched n_loops matched_loops "
      "false_loops merged_loops\nduplicate_loops loop_precision hole_f1 mean_coverage} "
      "classification{n correct accuracy\nstrict_accuracy outer_label_accuracy confusion} "
      "closure{n_loops closed closed_frac\nmean_continuity matched_closed_frac} per_hole[{id "
      "type matched pred coverage shape optional\nn_loops how correct strict_correct}] "
      "combined warnings ok.");
  return command;
}

void run_evaluate_command(const Evaluate_arguments& arguments)
{
  const Evaluate_options options = checked(arguments);
  const std::size_t threads =
      arguments.threads.empty() ? 0 : parse_positive_integer("--threads", arguments.threads);
  const Thread_limit limit(threads);
  run_evaluate(options);
}

} // namespace holes3d::cli
