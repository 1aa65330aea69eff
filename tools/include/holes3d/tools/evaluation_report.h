// What evaluate prints: a table for a person (stderr) and one JSON line whose keys are those of
// ../shared/eval/score.py's summary, so the two can be compared.
#ifndef HOLES3D_TOOLS_EVALUATION_REPORT_H
#define HOLES3D_TOOLS_EVALUATION_REPORT_H

#include <holes3d/tools/evaluation.h>

#include <string>
#include <utility>
#include <vector>

namespace holes3d::tools {

/// One line, no newline: scene n_points spacing_median_nn tol adj_tol match_frac
/// [boundary_source] boundary{...} holes{...} classification{...} closure{...} per_hole[...]
/// combined [note] warnings ok, after command and the string fields `inputs` (which files).
std::string evaluation_json_line(const Ground_truth& ground_truth, const Evaluation& evaluation,
                                 const std::vector<std::string>& warnings,
                                 const std::vector<std::pair<std::string, std::string>>& inputs);

/// The table: boundary scores, hole counts, classification, closure, one row per hole and per
/// false loop, warnings.
std::string evaluation_text(const Ground_truth& ground_truth, const Evaluation& evaluation,
                            const std::vector<std::string>& warnings);

} // namespace holes3d::tools

#endif // HOLES3D_TOOLS_EVALUATION_REPORT_H
