// The evaluate subcommand's command line: options, checks, and the run.
#ifndef HOLES3D_CLI_EVALUATE_COMMAND_H
#define HOLES3D_CLI_EVALUATE_COMMAND_H

#include <CLI/CLI.hpp>

#include <string>

namespace holes3d::cli {

/// The command line as given; checked by run_evaluate_command.
struct Evaluate_arguments
{
  std::string ground_truth;
  std::string detected;
  std::string cloud;
  std::string reference;
  bool vertices = false;
  std::string samples;
  std::string radius;
  std::string k;
  std::string threshold;
  std::string method;
  std::string threads;
  std::string tolerance_factor;
  std::string match_fraction;
  std::string adjacency_factor;
  bool quiet = false;
};

/// Adds the evaluate subcommand to `app`, filling `arguments` when parsed.
CLI::App* add_evaluate_command(CLI::App& app, Evaluate_arguments& arguments);

/// Checks the arguments and runs evaluate (see run_evaluate).
/// \throws Usage_error for a bad combination or value, holes3d::Input_error for bad input files
///         (exit code 2).
void run_evaluate_command(const Evaluate_arguments& arguments);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_EVALUATE_COMMAND_H
