// holes3d: the command-line tool. Exit codes: 0 success, 2 bad input or parameters, 1 internal
// error.
#include "arguments.h"
#include "budget.h"
#include "detect.h"
#include "evaluate_command.h"
#include "generate.h"
#include "interruption.h"
#include "run.h"

#include <holes3d/io/read_point_cloud.h>

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#ifndef HOLES3D_VERSION
#define HOLES3D_VERSION "unknown"
#endif

namespace {

constexpr int exit_ok = 0;
constexpr int exit_internal = 1;
constexpr int exit_usage = 2;

struct Raw_options
{
  std::string cloud;
  std::string radius;
  std::string k;
  std::string threads;
  std::string max_memory;
  std::string out;
  std::string threshold;
  std::string method;
  std::string boundary;
  std::string surface_rule;
  std::string hole_plane;
  std::string svg;
  bool estimate_normals = false;
  bool quiet = false;
};

// The names of `values` as the core spells them, for parse_choice and the help.
template <class Enum>
std::vector<std::string> names_of(const std::vector<Enum>& values)
{
  std::vector<std::string> names;
  for (Enum value : values)
    names.emplace_back(holes3d::to_string(value));
  return names;
}

const std::vector<holes3d::Detection_method> methods = {holes3d::Detection_method::combined,
                                                        holes3d::Detection_method::feature,
                                                        holes3d::Detection_method::topological};
const std::vector<holes3d::Surface_rule> surface_rules = {holes3d::Surface_rule::not_physical,
                                                          holes3d::Surface_rule::parallel_chain};
const std::vector<holes3d::Hole_plane> hole_planes = {holes3d::Hole_plane::opening,
                                                      holes3d::Hole_plane::boundary};
const std::vector<holes3d::Boundary_kind> boundary_kinds = {
    holes3d::Boundary_kind::tightest, holes3d::Boundary_kind::minimal,
    holes3d::Boundary_kind::search, holes3d::Boundary_kind::constricted};

template <class Enum>
Enum parse_enum(const std::string& option, const std::string& text, const std::vector<Enum>& values)
{
  return values[holes3d::cli::parse_choice(option, text, names_of(values))];
}

std::string format(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// Defaults of the commands (detect uses more neighbours than the topology alone needs).
const holes3d::Detection_options detection_defaults;
const std::size_t betti_k = holes3d::Neighborhood_options().k;

void add_common_options(CLI::App& command, Raw_options& raw, std::size_t default_k)
{
  command.add_option("CLOUD", raw.cloud, "Point cloud: .ply (ascii or binary), .xyz, .off")
      ->required()
      ->type_name("FILE");
  command
      .add_option(
          "-r,--radius", raw.radius,
          "Rips radius epsilon, in the cloud's units (default: 2.5 x the average "
          "spacing, CGAL's compute_average_spacing over 6 neighbours). Refused when the graph "
          "would not fit in the memory budget (--max-memory) or would not be local (over 1000 "
          "points per neighbourhood)")
      ->type_name("R");
  command
      .add_option("-k,--k", raw.k,
                  "Neighbours per point added to the radius neighbourhood (default: " +
                      std::to_string(default_k) + ")")
      ->type_name("K");
  command
      .add_option("-t,--threads", raw.threads,
                  "Worker threads; 1 runs sequentially (default: all cores). Results do not "
                  "depend on it")
      ->type_name("N");
  command
      .add_option("--max-memory", raw.max_memory,
                  "Memory budget in bytes, suffix k, M, G or T allowed (decimal): a radius or k "
                  "whose estimated graph and complex exceed it is refused before any work, with "
                  "a radius that fits (default: half the physical memory)")
      ->type_name("BYTES");
  command.add_flag("-q,--quiet", raw.quiet, "No summary on stderr (the JSON line stays)");
}

int usage_error(const std::string& message)
{
  std::cerr << "holes3d: error: " << message << std::endl;
  return exit_usage;
}

int main_checked(int argc, char** argv)
{
  CLI::App app("holes3d " HOLES3D_VERSION
               ": Betti numbers and hole boundaries of 3D point clouds (Vietoris-Rips "
               "2-skeleton, Z/2 persistence; boundary probability and boundary loops).",
               "holes3d");
  app.set_version_flag("--version", "holes3d " HOLES3D_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'holes3d COMMAND --help' for the options of a command.\n"
             "Output: a summary on stderr; on stdout, as the last line, one JSON object.\n"
             "Exit codes: 0 success, 2 bad input or parameters, 1 internal error.\n"
             "Examples:  holes3d betti data/plane_holes.ply\n"
             "           holes3d detect data/plane_holes.ply    (writes data/plane_holes.holes/)");

  Raw_options raw;
  CLI::App* betti = app.add_subcommand(
      "betti", "Betti numbers beta0 and beta1 at radius epsilon, and the essential edges (one "
               "per independent 1-cycle)");
  add_common_options(*betti, raw, betti_k);
  betti->footer("JSON keys: command cloud points spacing radius k graph_edges edges triangles "
                "beta0 beta1\nessential_edges ([[u,v],...], 0-based point ids) seconds {read "
                "estimate neighborhood rips persistence total}.");

  CLI::App* cycles = app.add_subcommand(
      "cycles", "As betti, and write one minimal 1-cycle per hole to --out, one per line: "
                "'unknown i1 i2 ...' (0-based point ids in loop order)");
  add_common_options(*cycles, raw, betti_k);
  cycles->add_option("-o,--out", raw.out, "Cycles file, written atomically")
      ->required()
      ->type_name("FILE");
  cycles->footer("JSON: the betti keys, and out, cycles (lines written), not_holes (loops whose "
                 "interior is full of data:\nhandles or tunnels, not holes), seconds.boundaries.");

  CLI::App* detect = app.add_subcommand(
      "detect", "Hole boundaries: boundary points and one closed loop per hole or outer border, "
                "written as five files into an output directory");
  add_common_options(*detect, raw, detection_defaults.neighborhood.k);
  detect
      ->add_option("-o,--out", raw.out,
                   "Output directory, created if missing (default: NAME.holes next to the "
                   "cloud, NAME its file name without the extension)")
      ->type_name("DIR");
  detect
      ->add_option("--threshold", raw.threshold,
                   "Boundary probability above which a point is a boundary candidate, in [0, 1] "
                   "(default: " +
                       format(detection_defaults.threshold) + ")")
      ->type_name("T");
  detect
      ->add_option("--method", raw.method,
                   "combined: boundary-graph loops seeded by the minimal 1-cycles, plus loops "
                   "the topology cannot see (outer borders); feature: boundary-graph loops "
                   "only; topological: minimal 1-cycles and their constriction only (default: "
                   "combined)")
      ->type_name("combined|feature|topological");
  detect
      ->add_option("--boundary", raw.boundary,
                   "Which of a hole's boundaries loops.txt carries: tightest (the tightest "
                   "closed one on the rim), minimal (1-cycle), search (boundary-graph loop) or "
                   "constricted (default: tightest)")
      ->type_name("tightest|minimal|search|constricted");
  detect
      ->add_option("--surface-rule", raw.surface_rule,
                   "Which holes are surface holes: not_physical (every hole without an "
                   "orthogonal chain of 25 %) or parallel_chain (the thesis: a parallel chain "
                   "of 25 %, else unknown) (default: not_physical)")
      ->type_name("not_physical|parallel_chain");
  detect
      ->add_option("--hole-plane", raw.hole_plane,
                   "Whose least-squares plane is a hole's plane in the classification: opening "
                   "(the tightest 1-cycle around the hole, when there is one) or boundary (the "
                   "reported boundary's own, as in the thesis) (default: opening)")
      ->type_name("opening|boundary");
  detect
      ->add_option("--svg", raw.svg,
                   "Also write a picture of the result: the cloud seen along its smallest "
                   "principal axis, the loops coloured by type, a legend (written atomically)")
      ->type_name("FILE");
  detect->add_flag("--estimate-normals", raw.estimate_normals,
                   "Estimate normals (PCA) even when the cloud's file has some (PLY nx ny nz, "
                   "XYZ with 6 columns, NOFF); by default the file's normals are used");
  detect->footer(
      "Files in DIR, all replaced together at the end (a failed run leaves none):\n"
      "  boundary.txt  the boundary points: the loops and their rim band, one per line "
      "(0-based\n"
      "                input index, ascending)\n"
      "  loops.txt     one loop per line: 'TYPE i1 i2 ...' in loop order; TYPE outer (the "
      "border of\n"
      "                the scan), physical, surface or unknown (see --surface-rule)\n"
      "  report.json   every parameter used, beta0 beta1, counts, timings, and per loop its "
      "minimal,\n"
      "                search and constricted boundaries with their metrics and its "
      "classification\n"
      "                (hole normal, dot array, longest orthogonal and parallel chains)\n"
      "  points.ply    the points with properties probability, boundary, loop and colours\n"
      "  view.html     the result in 3D, for a browser (self-contained, no network): loops "
      "coloured\n"
      "                by type, a table of the loops, orbit/zoom\n"
      "JSON keys: command cloud out points spacing radius k beta0 beta1 (null for --method "
      "feature)\n"
      "loops holes (loops not outer) loop_types {surface physical outer unknown} "
      "boundary_points seconds.");

  holes3d::cli::Generate_arguments generate_arguments;
  CLI::App* generate = holes3d::cli::add_generate_command(app, generate_arguments);
  holes3d::cli::Evaluate_arguments evaluate_arguments;
  CLI::App* evaluate = holes3d::cli::add_evaluate_command(app, evaluate_arguments);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {
    return app.exit(success); // --help, --version
  } catch (const CLI::ParseError& error) {
    return usage_error(std::string(error.what()) + " (see 'holes3d --help')");
  }
  if (generate->parsed()) {
    holes3d::cli::run_generate(generate_arguments);
    return exit_ok;
  }
  if (evaluate->parsed()) {
    holes3d::cli::run_evaluate_command(evaluate_arguments);
    return exit_ok;
  }

  const std::size_t default_k = detect->parsed() ? detection_defaults.neighborhood.k : betti_k;
  const std::size_t k =
      raw.k.empty() ? default_k : holes3d::cli::parse_positive_integer("--k", raw.k);
  const double radius =
      raw.radius.empty() ? 0 : holes3d::cli::parse_positive_number("--radius", raw.radius);
  const std::size_t threads =
      raw.threads.empty() ? 0 : holes3d::cli::parse_positive_integer("--threads", raw.threads);
  if (!raw.max_memory.empty())
    holes3d::cli::set_max_memory(holes3d::cli::parse_byte_count("--max-memory", raw.max_memory));

  holes3d::cli::Detect_options detect_options;
  holes3d::cli::Run_options options;
  if (detect->parsed()) {
    detect_options.cloud = raw.cloud;
    detect_options.out = raw.out;
    detect_options.quiet = raw.quiet;
    detect_options.svg = raw.svg;
    detect_options.threads = threads;
    holes3d::Detection_options& detection = detect_options.detection;
    detection.neighborhood.k = k;
    detection.neighborhood.epsilon = radius;
    if (!raw.threshold.empty())
      detection.threshold = holes3d::cli::parse_fraction("--threshold", raw.threshold);
    if (!raw.method.empty())
      detection.method = parse_enum("--method", raw.method, methods);
    if (!raw.boundary.empty())
      detection.boundary = parse_enum("--boundary", raw.boundary, boundary_kinds);
    if (!raw.surface_rule.empty())
      detection.classification.surface_rule =
          parse_enum("--surface-rule", raw.surface_rule, surface_rules);
    if (!raw.hole_plane.empty())
      detection.hole_plane = parse_enum("--hole-plane", raw.hole_plane, hole_planes);
    detect_options.file_normals = !raw.estimate_normals;
  } else {
    options.command =
        cycles->parsed() ? holes3d::cli::Command::cycles : holes3d::cli::Command::betti;
    options.cloud = raw.cloud;
    options.out = raw.out;
    options.quiet = raw.quiet;
    options.k = k;
    options.radius = radius;
    options.threads = threads;
  }

#ifdef CGAL_LINKED_WITH_TBB
  std::optional<tbb::global_control> parallelism;
  if (threads > 0)
    parallelism.emplace(tbb::global_control::max_allowed_parallelism, threads);
#endif
  if (detect->parsed())
    holes3d::cli::run_detect(detect_options);
  else
    holes3d::cli::run(options);
  return exit_ok;
}

} // namespace

int main(int argc, char** argv)
{
  holes3d::cli::install_interruption_handlers();
  try {
    return main_checked(argc, argv);
  } catch (const holes3d::Input_error& error) {
    return usage_error(error.what());
  } catch (const holes3d::cli::Usage_error& error) {
    return usage_error(error.what());
  } catch (const std::bad_alloc&) {
    std::cerr << "holes3d: error: out of memory; try a smaller --radius or --k" << std::endl;
    return exit_internal;
  } catch (const std::exception& error) {
    std::cerr << "holes3d: internal error: " << error.what() << std::endl;
    return exit_internal;
  }
}
