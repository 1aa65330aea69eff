// holes3d: the command-line tool. Every command is added by its add_*_command and run by its
// run_*_command. Exit codes: 0 success, 2 bad input or parameters, 1 internal error.
#include "arguments.h"
#include "detect_command.h"
#include "evaluate_command.h"
#include "generate.h"
#include "interruption.h"
#include "topology_command.h"

#include <holes3d/io/read_point_cloud.h>

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <new>
#include <string>

#ifndef HOLES3D_VERSION
#define HOLES3D_VERSION "unknown"
#endif

namespace {

constexpr int exit_ok = 0;
constexpr int exit_internal = 1;
constexpr int exit_usage = 2;

int usage_error(const std::string& message)
{
  std::cerr << "holes3d: error: " << message << std::endl;
  return exit_usage;
}

int main_checked(int argc, char** argv)
{
  using namespace holes3d::cli;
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

  Topology_arguments betti_arguments, cycles_arguments;
  CLI::App* betti = add_betti_command(app, betti_arguments);
  CLI::App* cycles = add_cycles_command(app, cycles_arguments);
  Detect_arguments detect_arguments;
  CLI::App* detect = add_detect_command(app, detect_arguments);
  Generate_arguments generate_arguments;
  CLI::App* generate = add_generate_command(app, generate_arguments);
  Evaluate_arguments evaluate_arguments;
  CLI::App* evaluate = add_evaluate_command(app, evaluate_arguments);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {
    return app.exit(success); // --help, --version
  } catch (const CLI::ParseError& error) {
    return usage_error(std::string(error.what()) + " (see 'holes3d --help')");
  }
  if (betti->parsed())
    run_topology_command(betti_arguments, false);
  else if (cycles->parsed())
    run_topology_command(cycles_arguments, true);
  else if (detect->parsed())
    run_detect_command(detect_arguments);
  else if (generate->parsed())
    run_generate(generate_arguments);
  else if (evaluate->parsed())
    run_evaluate_command(evaluate_arguments);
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
