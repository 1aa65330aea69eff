// The files a detect run writes into its output directory: their names, what they hold, and
// their contents.
#ifndef HOLES3D_CLI_DETECT_OUTPUTS_H
#define HOLES3D_CLI_DETECT_OUTPUTS_H

#include "run_record.h"

#include <holes3d/core/detection.h>
#include <holes3d/tools/detection_files.h>

#include <string>
#include <vector>

namespace holes3d::cli {

/// The names of the files other commands read back (evaluate --detected).
using tools::boundary_file_name;
using tools::loops_file_name;

struct Output_file_description
{
  const char* name;
  /// For `holes3d detect --help`.
  const char* description;
  std::string (*content)(const Run_record& record, const Point_coordinates& points,
                         const Detection& detection);
};

/// boundary.txt, loops.txt, report.json, points.ply and view.html, in that order.
const std::vector<Output_file_description>& detect_output_files();

/// boundary.txt: one boundary point id per line, ascending.
std::string boundary_text(const Detection& detection);
/// loops.txt: one line per loop, "TYPE i1 i2 ..." with the reported boundary's vertices in
/// loop order.
std::string loops_text(const Detection& detection);
/// report.json: the run, every option used, the diagnostics and every loop with its three
/// boundaries and their metrics.
std::string report_json(const Run_record& record, const Detection& detection);
/// points.ply: binary little-endian PLY of the points (float x y z), their probability,
/// boundary flag, loop id and a colour that shows them.
std::string points_ply(const Point_coordinates& points, const Detection& detection);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_DETECT_OUTPUTS_H
