// What detect prints: a summary for a person (stderr) and one JSON line (stdout).
#ifndef HOLES3D_CLI_DETECT_SUMMARY_H
#define HOLES3D_CLI_DETECT_SUMMARY_H

#include "run_record.h"

#include <holes3d/core/detection.h>

#include <string>

namespace holes3d::cli {

/// Several lines, each ending in '\n'.
std::string detect_summary_text(const Run_record& record, const Detection& detection);

/// One JSON object, no newline.
std::string detect_json_line(const Run_record& record, const Detection& detection);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_DETECT_SUMMARY_H
