// The detect command: hole boundaries of a cloud, written as five files into a directory.
#ifndef HOLES3D_CLI_DETECT_H
#define HOLES3D_CLI_DETECT_H

#include <holes3d/core/hole_detection.h>

#include <cstddef>
#include <string>

namespace holes3d::cli {

struct Detect_options
{
  std::string cloud;
  /// The output directory; empty: default_output_directory(cloud).
  std::string out;
  /// The pipeline's options (neighborhood.epsilon 0: the default radius). progress is set by
  /// run_detect.
  Detection_options detection;
  /// Use the normals of the cloud's file when it has some (else estimate them).
  bool file_normals = true;
  /// 0: all cores.
  std::size_t threads = 0;
  bool quiet = false;
  /// Also write the picture of result_view.h as SVG to this file (empty: none).
  std::string svg;
};

/// NAME.holes next to the cloud, NAME its file name without the extension.
std::string default_output_directory(const std::string& cloud);

/// Runs detect: the summary goes to stderr, one JSON line to stdout, the files to the output
/// directory (all of them or none).
/// \throws Usage_error or holes3d::Input_error for bad parameters, input or output directory
///         (exit code 2).
void run_detect(const Detect_options& options);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_DETECT_H
