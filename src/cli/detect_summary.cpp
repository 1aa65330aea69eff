#include "detect_summary.h"

#include <array>
#include <cstdio>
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

/// Loops per Loop_type, indexed by the enum value.
std::array<std::size_t, 4> count_loop_types(const Detection& detection)
{
  std::array<std::size_t, 4> counts{};
  for (const Detected_loop& loop : detection.loops)
    ++counts[static_cast<std::size_t>(loop.type)];
  return counts;
}

} // namespace

std::string detect_summary_text(const Run_record& record, const Detection& detection)
{
  const Detection_options& options = detection.options;
  const Detection_diagnostics& diagnostics = detection.diagnostics;
  const std::array<std::size_t, 4> counts = count_loop_types(detection);
  std::string loops;
  for (Loop_type type : loop_types)
    if (counts[static_cast<std::size_t>(type)] > 0)
      loops += (loops.empty() ? ": " : ", ") +
               std::to_string(counts[static_cast<std::size_t>(type)]) + " " + to_string(type);

  std::ostringstream text;
  text << "holes3d detect: " << record.cloud << "\n"
       << "  points            " << record.points << "\n"
       << "  spacing           " << format("%.6g", diagnostics.scale.average_spacing)
       << " (CGAL average spacing over 6 neighbours)\n"
       << "  radius            " << format("%.6g", diagnostics.scale.epsilon)
       << (record.default_radius
               ? " (" + format("%g", options.neighborhood.epsilon_factor) + " x spacing)"
               : std::string(" (--radius)"))
       << "\n"
       << "  k                 " << diagnostics.scale.k << "\n"
       << "  normals           " << (detection.user_normals ? "from the file" : "estimated (PCA)")
       << "\n"
       << "  threshold         " << format("%g", options.threshold) << "\n"
       << "  method            " << to_string(options.method) << ", boundary "
       << to_string(options.boundary) << "\n"
       << "  betti_0           " << betti_text(diagnostics.betti_0) << "\n"
       << "  betti_1           " << betti_text(diagnostics.betti_1) << "\n"
       << "  boundary points   " << detection.per_point.boundary_points.size()
       << " reported (loops and their rim band), " << detection.per_point.candidates.ids.size()
       << " candidates\n"
       << "  loops             " << detection.loops.size() << loops << "\n";
  if (!detection.open_outer_borders.empty())
    text << "  open borders      " << detection.open_outer_borders.size()
         << " outer (close no loop; after the loops in loops.txt)\n";
  text << "  written to        " << record.out << "\n"
       << "  time              " << seconds_text(record.seconds) << "\n";
  for (const std::string& warning : diagnostics.warnings)
    text << "  warning           " << warning << "\n";
  return text.str();
}

std::string detect_json_line(const Run_record& record, const Detection& detection)
{
  const std::array<std::size_t, 4> counts = count_loop_types(detection);
  nlohmann::ordered_json json = run_json_head(record);
  json["spacing"] = detection.diagnostics.scale.average_spacing;
  json["radius"] = detection.diagnostics.scale.epsilon;
  json["k"] = detection.diagnostics.scale.k;
  json["betti_0"] = betti_json(detection.diagnostics.betti_0);
  json["betti_1"] = betti_json(detection.diagnostics.betti_1);
  json["loops"] = detection.loops.size();
  json["holes"] = count_holes(detection);
  nlohmann::ordered_json types = nlohmann::ordered_json::object();
  for (Loop_type type : loop_types)
    types[to_string(type)] = counts[static_cast<std::size_t>(type)];
  json["loop_types"] = std::move(types);
  json["open_outer_borders"] = detection.open_outer_borders.size();
  json["boundary_points"] = detection.per_point.boundary_points.size();
  json["warnings"] = detection.diagnostics.warnings.size();
  json["seconds"] = seconds_json(record.seconds);
  return json_line(json);
}

} // namespace holes3d::cli
