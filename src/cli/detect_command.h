// The detect command: the hole boundaries of a cloud file, written as files into a directory.
#ifndef HOLES3D_CLI_DETECT_COMMAND_H
#define HOLES3D_CLI_DETECT_COMMAND_H

#include "cloud_options.h"

#include <CLI/CLI.hpp>

#include <string>

namespace holes3d::cli {

/// The command line as given; checked by run_detect_command.
struct Detect_arguments
{
  Cloud_arguments cloud;
  std::string out;
  std::string threshold;
  std::string method;
  std::string boundary;
  std::string surface_rule;
  std::string hole_plane;
  std::string rim_normals;
  std::string chain_rule;
  std::string notch_fraction;
  std::string rim_band;
  std::string structured_irregularity;
  std::string link_threshold;
  std::string patch_rule;
  /// Also an SVG picture of the result (empty: none).
  std::string svg;
  bool estimate_normals = false;
};

/// Adds the detect subcommand to `app`, filling `arguments` when parsed.
CLI::App* add_detect_command(CLI::App& app, Detect_arguments& arguments);

/// NAME.holes next to the cloud, NAME its file name without the extension.
std::string default_output_directory(const std::string& cloud);

/// Runs detect: the summary on stderr, one JSON line on stdout, the files into the output
/// directory (all of them or none).
/// \throws Usage_error or holes3d::Input_error for bad parameters, input or output directory
///         (exit code 2).
void run_detect_command(const Detect_arguments& arguments);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_DETECT_COMMAND_H
