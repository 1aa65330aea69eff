#include <holes3d/tools/evaluation_report.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>

namespace holes3d::tools {

namespace {

using Json = nlohmann::ordered_json;

/// Undefined and non-finite numbers are null.
Json number(const std::optional<double>& value)
{
  if (!value || !std::isfinite(*value))
    return nullptr;
  return *value;
}

Json boundary_json(const Evaluation& evaluation)
{
  const Boundary_evaluation& b = evaluation.boundary;
  Json json;
  json["n_detected"] = b.detected;
  json["n_gt"] = b.ground_truth;
  json["n_optional"] = b.optional;
  json["tp"] = b.true_positives;
  json["fp"] = b.false_positives;
  json["neutral"] = b.neutral;
  json["precision"] = number(b.precision);
  json["recall"] = number(b.recall);
  json["f1"] = number(b.f1);
  json["fp_rate"] = b.false_positive_rate;
  json["exact_precision"] = number(b.exact_precision);
  json["exact_recall"] = number(b.exact_recall);
  Json per_hole = Json::object();
  for (const auto& [id, recall] : b.recall_per_hole)
    per_hole[std::to_string(id)] = recall;
  json["per_hole_recall"] = per_hole;
  return json;
}

Json holes_json(const Evaluation& e)
{
  Json json;
  json["n_gt"] = e.ground_truth_holes;
  json["n_matched"] = e.matched_holes;
  json["recall"] = number(e.hole_recall);
  json["n_matched_covered"] = e.matched_covered;
  json["recall_covered"] = number(e.hole_recall_covered);
  json["n_outer"] = e.outer_boundaries;
  json["outer_matched"] = e.outer_matched;
  json["n_loops"] = e.loops.size();
  json["matched_loops"] = e.matched_loops;
  json["false_loops"] = e.false_loops;
  json["merged_loops"] = e.merged_loops;
  json["duplicate_loops"] = e.duplicate_loops;
  json["loop_precision"] = number(e.loop_precision);
  json["hole_f1"] = number(e.hole_f1);
  json["mean_coverage"] = number(e.mean_coverage);
  return json;
}

Json classification_json(const Evaluation& e)
{
  Json json;
  json["n"] = e.classified;
  json["correct"] = e.correct;
  json["accuracy"] = number(e.class_accuracy);
  json["strict_accuracy"] = number(e.strict_accuracy);
  json["outer_label_accuracy"] = number(e.outer_label_accuracy);
  Json confusion = Json::object();
  for (const auto& [key, count] : e.confusion)
    confusion[key] = count;
  json["confusion"] = confusion;
  return json;
}

Json closure_json(const Evaluation& e)
{
  Json json;
  json["n_loops"] = e.loops.size();
  json["closed"] = e.closed_loops;
  json["closed_frac"] = number(e.closed_fraction);
  json["mean_continuity"] = number(e.mean_continuity);
  json["matched_closed_frac"] = number(e.matched_closed_fraction);
  return json;
}

Json optional_bool(const std::optional<bool>& value)
{
  return value ? Json(*value) : Json(nullptr);
}

Json per_hole_json(const Ground_truth& ground_truth, const Evaluation& e)
{
  Json rows = Json::array();
  for (std::size_t h = 0; h < e.holes.size(); ++h) {
    const Ground_truth_hole& hole = ground_truth.holes[h];
    const Hole_evaluation& row = e.holes[h];
    Json json;
    json["id"] = hole.id;
    json["type"] = to_string(hole.type);
    json["matched"] = row.matched();
    json["pred"] = row.predicted ? Json(to_string(*row.predicted)) : Json(nullptr);
    json["coverage"] = number(row.coverage);
    json["shape"] = hole.shape;
    json["optional"] = hole.optional;
    json["n_loops"] = row.loops;
    json["how"] = !row.matched() ? Json(nullptr) : Json(row.matched_by_winding ? "winding" : "rim");
    json["correct"] = optional_bool(row.correct);
    json["strict_correct"] = optional_bool(row.strict_correct);
    rows.push_back(json);
  }
  return rows;
}

std::string fixed(const std::optional<double>& value, int digits = 3)
{
  if (!value || !std::isfinite(*value))
    return "n/a";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, *value);
  return text;
}

} // namespace

std::string evaluation_json_line(const Ground_truth& ground_truth, const Evaluation& e,
                                 const std::vector<std::string>& warnings,
                                 const std::vector<std::pair<std::string, std::string>>& inputs)
{
  Json json;
  json["command"] = "evaluate";
  for (const auto& [key, value] : inputs)
    json[key] = value;
  json["scene"] = ground_truth.name.empty() ? Json(nullptr) : Json(ground_truth.name);
  json["n_points"] = e.points;
  json["spacing_median_nn"] = e.spacing;
  json["tol"] = e.tolerance;
  json["adj_tol"] = e.adjacency_distance;
  json["match_frac"] = e.match_fraction;
  if (e.boundary_from_loops)
    json["boundary_source"] = "union of loops";
  json["boundary"] = boundary_json(e);
  if (e.has_loops) {
    json["holes"] = holes_json(e);
    json["classification"] = classification_json(e);
    json["closure"] = closure_json(e);
    json["per_hole"] = per_hole_json(ground_truth, e);
  }
  json["combined"] = number(e.combined);
  if (e.boundary.ground_truth == 0)
    json["note"] = "scene has no required boundary points: every detected point counts as FP";
  json["warnings"] = warnings;
  json["ok"] = true;
  return json.dump();
}

std::string evaluation_text(const Ground_truth& ground_truth, const Evaluation& e,
                            const std::vector<std::string>& warnings)
{
  std::ostringstream out;
  char head[160];
  std::snprintf(head, sizeof head, "%zu points, median spacing %.5g, tolerance %.5g", e.points,
                e.spacing, e.tolerance);
  out << "scene " << (ground_truth.name.empty() ? "(unnamed)" : ground_truth.name) << ": " << head
      << "\n";
  const Boundary_evaluation& b = e.boundary;
  out << "  boundary points" << (e.boundary_from_loops ? " (union of the loops)" : "")
      << ": detected " << b.detected << ", ground truth " << b.ground_truth << " (+" << b.optional
      << " optional); TP " << b.true_positives << ", FP " << b.false_positives << ", neutral "
      << b.neutral << "\n";
  out << "    precision " << fixed(b.precision) << "  recall " << fixed(b.recall) << "  F1 "
      << fixed(b.f1) << "  exact-index P " << fixed(b.exact_precision) << " R "
      << fixed(b.exact_recall) << "  FP rate " << fixed(b.false_positive_rate, 4) << "\n";
  if (e.has_loops) {
    out << "  holes: " << e.matched_holes << "/" << e.ground_truth_holes << " matched (recall "
        << fixed(e.hole_recall) << "), " << e.matched_covered
        << " with half the rim covered (recall " << fixed(e.hole_recall_covered) << "); outer "
        << e.outer_matched << "/" << e.outer_boundaries << "\n";
    out << "  loops: " << e.loops.size() << ", matched " << e.matched_loops << ", false "
        << e.false_loops << " (merged " << e.merged_loops << "), duplicates " << e.duplicate_loops
        << "; loop precision " << fixed(e.loop_precision) << ", hole F1 " << fixed(e.hole_f1)
        << ", mean rim coverage " << fixed(e.mean_coverage) << "\n";
    out << "  classification: " << e.correct << "/" << e.classified << " correct (accuracy "
        << fixed(e.class_accuracy) << ", strict " << fixed(e.strict_accuracy)
        << "); outer label accuracy " << fixed(e.outer_label_accuracy) << "\n";
    out << "  closure: " << e.closed_loops << "/" << e.loops.size() << " loops closed; mean "
        << "continuity " << fixed(e.mean_continuity) << "\n";
    out << "    hole  type      matched  loops  how      predicted  coverage  shape\n";
    for (std::size_t h = 0; h < e.holes.size(); ++h) {
      const Ground_truth_hole& hole = ground_truth.holes[h];
      const Hole_evaluation& row = e.holes[h];
      char line[200];
      std::snprintf(line, sizeof line, "    %4lld  %-8s  %-7s  %5zu  %-7s  %-9s  %-8s  %s%s\n",
                    static_cast<long long>(hole.id), to_string(hole.type),
                    row.matched() ? "yes" : "no", row.loops,
                    row.matched() ? (row.matched_by_winding ? "winding" : "rim") : "-",
                    row.predicted ? to_string(*row.predicted) : "-", fixed(row.coverage).c_str(),
                    hole.shape.c_str(), hole.optional ? " (optional)" : "");
      out << line;
    }
    for (std::size_t i = 0; i < e.loops.size(); ++i) {
      const Loop_evaluation& row = e.loops[i];
      if (row.match)
        continue;
      out << "    false loop " << i << " (" << to_string(row.type) << ", " << row.size
          << " points, best rim fraction " << fixed(row.best_fraction);
      if (!row.merged.empty()) {
        out << ", merges holes";
        for (std::int64_t id : row.merged)
          out << " " << id;
      }
      out << ")\n";
    }
  }
  if (b.ground_truth == 0)
    out << "  note: no required boundary points: every detected point counts as FP\n";
  for (const std::string& warning : warnings)
    out << "  warning: " << warning << "\n";
  out << "  combined (mean of point F1, hole F1, class accuracy): " << fixed(e.combined) << "\n";
  return out.str();
}

} // namespace holes3d::tools
