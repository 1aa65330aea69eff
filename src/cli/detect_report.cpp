#include "detect_report.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <optional>
#include <sstream>

namespace holes3d::cli {

namespace {

constexpr std::array<Loop_type, 4> loop_types = {Loop_type::surface, Loop_type::physical,
                                                 Loop_type::outer, Loop_type::unknown};

std::string format(const char* pattern, double value)
{
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string betti_text(const std::optional<std::size_t>& betti)
{
  return betti ? std::to_string(*betti) : std::string("not computed");
}

} // namespace

nlohmann::ordered_json betti_json(const std::optional<std::size_t>& betti)
{
  return betti ? nlohmann::ordered_json(*betti) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json detect_json_head(const Detect_report& report, const Detection& detection)
{
  nlohmann::ordered_json json;
  json["command"] = "detect";
  json["cloud"] = report.cloud;
  json["out"] = report.out;
  json["points"] = report.points;
  json["spacing"] = detection.scale.average_spacing;
  json["radius"] = detection.scale.epsilon;
  return json;
}

std::array<std::size_t, 4> count_loop_types(const Detection& detection)
{
  std::array<std::size_t, 4> counts{};
  for (const Detected_hole& hole : detection.holes)
    ++counts[static_cast<std::size_t>(hole.type)];
  return counts;
}

std::string detect_summary_text(const Detect_report& report, const Detection& detection,
                                const Stage_seconds& seconds)
{
  const bool default_radius = report.options.neighborhood.epsilon == 0;
  const std::array<std::size_t, 4> counts = count_loop_types(detection);
  std::string loops;
  for (Loop_type type : loop_types)
    if (counts[static_cast<std::size_t>(type)] > 0)
      loops += (loops.empty() ? ": " : ", ") +
               std::to_string(counts[static_cast<std::size_t>(type)]) + " " + to_string(type);

  std::ostringstream text;
  text << "holes3d detect: " << report.cloud << "\n"
       << "  points            " << report.points << "\n"
       << "  spacing           " << format("%.6g", detection.scale.average_spacing)
       << " (CGAL average spacing over 6 neighbours)\n"
       << "  radius            " << format("%.6g", detection.scale.epsilon)
       << (default_radius
               ? " (" + format("%g", report.options.neighborhood.epsilon_factor) + " x spacing)"
               : std::string(" (--radius)"))
       << "\n"
       << "  k                 " << detection.scale.k << "\n"
       << "  normals           " << (report.file_normals ? "from the file" : "estimated (PCA)")
       << "\n"
       << "  threshold         " << format("%g", report.options.threshold) << "\n"
       << "  method            " << to_string(report.options.method) << ", boundary "
       << to_string(report.options.boundary) << "\n"
       << "  beta0             " << betti_text(detection.beta_0) << "\n"
       << "  beta1             " << betti_text(detection.beta_1) << "\n"
       << "  boundary points   " << detection.boundary_points.size()
       << " reported (loops and their rim band), "
       << detection.classification.boundary_points.size() << " classified\n"
       << "  loops             " << detection.holes.size() << loops << "\n"
       << "  written to        " << report.out << "\n"
       << "  time             ";
  for (std::size_t i = 0; i < seconds.size(); ++i)
    text << (i == 0 ? " " : ", ") << seconds[i].first << " " << format("%.3f", seconds[i].second)
         << " s";
  text << "\n";
  for (const std::string& warning : detection.warnings)
    text << "  warning           " << warning << "\n";
  return text.str();
}

std::string detect_json_line(const Detect_report& report, const Detection& detection,
                             const Stage_seconds& seconds)
{
  const std::array<std::size_t, 4> counts = count_loop_types(detection);
  nlohmann::ordered_json json = detect_json_head(report, detection);
  json["k"] = detection.scale.k;
  json["beta0"] = betti_json(detection.beta_0);
  json["beta1"] = betti_json(detection.beta_1);
  json["loops"] = detection.holes.size();
  json["holes"] = detection.holes.size() - counts[static_cast<std::size_t>(Loop_type::outer)];
  nlohmann::ordered_json types = nlohmann::ordered_json::object();
  for (Loop_type type : loop_types)
    types[to_string(type)] = counts[static_cast<std::size_t>(type)];
  json["loop_types"] = std::move(types);
  json["boundary_points"] = detection.boundary_points.size();
  json["warnings"] = detection.warnings.size();
  nlohmann::ordered_json timing = nlohmann::ordered_json::object();
  for (const auto& [stage, duration] : seconds)
    timing[stage] = duration;
  json["seconds"] = std::move(timing);
  // File names need not be UTF-8: replace what JSON cannot carry instead of throwing.
  return json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

} // namespace holes3d::cli
