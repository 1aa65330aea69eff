// The generate command: a synthetic scene (KIND) written as a cloud, a copy with true normals
// and its ground truth (format holebench-gt/1).
#ifndef HOLES3D_CLI_GENERATE_H
#define HOLES3D_CLI_GENERATE_H

#include <CLI/CLI.hpp>

#include <string>

namespace holes3d::cli {

/// The command line as given; checked by run_generate.
struct Generate_arguments
{
  std::string kind;
  std::string points;
  std::string noise;
  std::string seed;
  std::string sampling;
  std::string view_angle;
  std::string perspective;
  std::string thickness;
  std::string bend;
  std::string holes;
  std::string out;
  bool quiet = false;
};

/// Adds the generate subcommand to `app`, filling `arguments` when parsed.
CLI::App* add_generate_command(CLI::App& app, Generate_arguments& arguments);

/// Writes FILE.ply (binary little-endian float x y z), FILE.normals.ply (x y z nx ny nz) and
/// FILE.gt.json, all replaced together at the end; a summary on stderr, one JSON line on stdout.
/// \throws Usage_error for a bad kind, option (also one the kind does not take) or output path
///         (exit code 2).
void run_generate(const Generate_arguments& arguments);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_GENERATE_H
