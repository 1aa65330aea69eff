// The betti and cycles commands: the topological half of the method on a cloud file.
#ifndef HOLES3D_CLI_TOPOLOGY_COMMAND_H
#define HOLES3D_CLI_TOPOLOGY_COMMAND_H

#include "cloud_options.h"

#include <CLI/CLI.hpp>

#include <string>

namespace holes3d::cli {

/// The command line as given; checked by run_topology_command.
struct Topology_arguments
{
  Cloud_arguments cloud;
  /// cycles only: the cycles file.
  std::string out;
};

/// Adds the betti subcommand (Betti numbers and essential edges) to `app`.
CLI::App* add_betti_command(CLI::App& app, Topology_arguments& arguments);
/// Adds the cycles subcommand (betti, and the minimal 1-cycles written to --out) to `app`.
CLI::App* add_cycles_command(CLI::App& app, Topology_arguments& arguments);

/// Runs betti (or cycles, with `write_cycles`): the summary on stderr, one JSON line on stdout.
/// \throws Usage_error or holes3d::Input_error for bad parameters or input (exit code 2).
void run_topology_command(const Topology_arguments& arguments, bool write_cycles);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_TOPOLOGY_COMMAND_H
