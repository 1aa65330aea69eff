// The contents of the four files a detect run writes (see `holes3d detect --help`).
#ifndef HOLES3D_CLI_DETECT_OUTPUTS_H
#define HOLES3D_CLI_DETECT_OUTPUTS_H

#include "detect_report.h"

#include <holes3d/core/hole_detection.h>
#include <holes3d/core/types.h>

#include <string>

namespace holes3d::cli {

/// boundary.txt: one boundary point id per line, ascending.
std::string boundary_text(const Detection& detection);

/// loops.txt: one line per loop, "TYPE i1 i2 ..." with the chosen boundary's vertices in loop
/// order.
std::string loops_text(const Detection& detection);

/// report.json: the parameters, counts, timings and, per loop, its three boundaries.
std::string report_json(const Detect_report& report, const Detection& detection);

/// points.ply: binary little-endian PLY of the points (float x y z), their probability, boundary
/// flag, loop id and a colour that shows them.
std::string points_ply(const Point_coordinates& points, const Detection& detection);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_DETECT_OUTPUTS_H
