// The betti and cycles commands: read, check the budget, run the stages, report.
#ifndef HOLES3D_CLI_RUN_H
#define HOLES3D_CLI_RUN_H

#include <cstddef>
#include <string>

namespace holes3d::cli {

enum class Command { betti, cycles };

struct Run_options
{
  Command command = Command::betti;
  std::string cloud;
  /// 0: the default, 2.5 x the average spacing.
  double radius = 0;
  std::size_t k = 12;
  /// 0: all cores.
  std::size_t threads = 0;
  /// The cycles file (cycles only).
  std::string out;
  bool quiet = false;
};

/// Runs one command: the summary goes to stderr, one JSON line to stdout.
/// \throws Usage_error or holes3d::Input_error for bad parameters or input (exit code 2).
void run(const Run_options& options);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_RUN_H
