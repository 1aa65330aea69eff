// holes3d: the command-line tool. Exit codes: 0 success, 2 bad input or parameters, 1 internal
// error.
#include "arguments.h"
#include "run.h"

#include <holes3d/io.h>

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <string>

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
  std::string k = "12";
  std::string threads;
  std::string out;
  bool quiet = false;
};

void add_common_options(CLI::App& command, Raw_options& raw)
{
  command.add_option("CLOUD", raw.cloud, "Point cloud: .ply (ascii or binary), .xyz, .off")
      ->required()
      ->type_name("FILE");
  command
      .add_option(
          "-r,--radius", raw.radius,
          "Rips radius epsilon, in the cloud's units (default: 2.5 x the average "
          "spacing, CGAL's compute_average_spacing over 6 neighbours). Refused when the graph "
          "would not fit in half the memory or would not be local (over 1000 points per "
          "neighbourhood)")
      ->type_name("R");
  command
      .add_option("-k,--k", raw.k,
                  "Neighbours per point added to the radius neighbourhood (default: 12)")
      ->type_name("K");
  command
      .add_option("-t,--threads", raw.threads,
                  "Worker threads; 1 runs sequentially (default: all cores). Results do not "
                  "depend on it")
      ->type_name("N");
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
               "2-skeleton, Z/2 persistence).",
               "holes3d");
  app.set_version_flag("--version", "holes3d " HOLES3D_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'holes3d COMMAND --help' for the options of a command.\n"
             "Output: a summary on stderr; on stdout, as the last line, one JSON object.\n"
             "Exit codes: 0 success, 2 bad input or parameters, 1 internal error.\n"
             "Example:  holes3d betti data/plane_holes.ply");

  Raw_options raw;
  CLI::App* betti = app.add_subcommand(
      "betti", "Betti numbers beta0 and beta1 at radius epsilon, and the essential edges (one "
               "per independent 1-cycle)");
  add_common_options(*betti, raw);
  betti->footer("JSON keys: command cloud points spacing radius k graph_edges edges triangles "
                "beta0 beta1\nessential_edges ([[u,v],...], 0-based point ids) seconds {read "
                "estimate neighborhood rips persistence total}.");

  CLI::App* cycles = app.add_subcommand(
      "cycles", "As betti, and write one minimal 1-cycle per hole to --out, one per line: "
                "'unknown i1 i2 ...' (0-based point ids in loop order)");
  add_common_options(*cycles, raw);
  cycles->add_option("-o,--out", raw.out, "Cycles file, written atomically")
      ->required()
      ->type_name("FILE");
  cycles->footer("JSON: the betti keys, and out, cycles (lines written), not_holes (loops whose "
                 "interior is full of data:\nhandles or tunnels, not holes), seconds.boundaries.");

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {
    return app.exit(success); // --help, --version
  } catch (const CLI::ParseError& error) {
    return usage_error(std::string(error.what()) + " (see 'holes3d --help')");
  }

  holes3d::cli::Run_options options;
  options.command = cycles->parsed() ? holes3d::cli::Command::cycles : holes3d::cli::Command::betti;
  options.cloud = raw.cloud;
  options.out = raw.out;
  options.quiet = raw.quiet;
  options.k = holes3d::cli::parse_positive_integer("--k", raw.k);
  if (!raw.radius.empty())
    options.radius = holes3d::cli::parse_positive_number("--radius", raw.radius);
  if (!raw.threads.empty())
    options.threads = holes3d::cli::parse_positive_integer("--threads", raw.threads);

#ifdef CGAL_LINKED_WITH_TBB
  std::optional<tbb::global_control> parallelism;
  if (options.threads > 0)
    parallelism.emplace(tbb::global_control::max_allowed_parallelism, options.threads);
#endif
  holes3d::cli::run(options);
  return exit_ok;
}

} // namespace

int main(int argc, char** argv)
{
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
