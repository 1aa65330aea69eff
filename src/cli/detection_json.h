// The detection's types as JSON, field by field as the structs document them (report.json).
#ifndef HOLES3D_CLI_DETECTION_JSON_H
#define HOLES3D_CLI_DETECTION_JSON_H

#include <holes3d/core/detection.h>

#include <nlohmann/json.hpp>

namespace holes3d::cli {

/// Every field of Detection_options, nested as in the struct; enums by their names.
nlohmann::ordered_json options_json(const Detection_options& options);
/// Every field of Loop_metrics.
nlohmann::ordered_json metrics_json(const Loop_metrics& metrics);
/// A loop: index, type, chosen, rimless, classification, and each boundary it has (vertices and
/// metrics).
nlohmann::ordered_json loop_json(const Detected_loop& loop, std::size_t index);
/// Every field of Detection_diagnostics but the seconds (the run's record has them with its
/// own stages), the counts of candidates and boundary points, and the open chains.
nlohmann::ordered_json diagnostics_json(const Detection& detection);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_DETECTION_JSON_H
