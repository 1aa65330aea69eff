#include "report.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

namespace holes3d::cli {

namespace {

std::string format(const char* pattern, double value)
{
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

} // namespace

std::string summary_text(const Run_report& report)
{
  std::ostringstream text;
  text << "holes3d " << (report.cycles ? "cycles" : "betti") << ": " << report.cloud << "\n"
       << "  points            " << report.points << "\n"
       << "  spacing           " << format("%.6g", report.spacing)
       << " (CGAL average spacing over 6 neighbours)\n"
       << "  radius            " << format("%.6g", report.radius)
       << (report.default_radius ? " (" + format("%g", report.radius_factor) + " x spacing)"
                                 : std::string(" (--radius)"))
       << "\n"
       << "  k                 " << report.k << "\n"
       << "  graph edges       " << report.graph_edges << "\n"
       << "  edges             " << report.edges << "\n"
       << "  triangles         " << report.triangles << "\n"
       << "  beta0             " << report.beta0 << "\n"
       << "  beta1             " << report.beta1 << "\n"
       << "  essential edges   " << report.essential_edges.size() << "\n";
  if (report.cycles)
    text << "  cycles written    " << report.cycles_written << " to " << report.out << "\n"
         << "  not holes         " << report.not_holes << " (loop interior full of data)\n";
  text << "  time             ";
  for (std::size_t i = 0; i < report.seconds.size(); ++i)
    text << (i == 0 ? " " : ", ") << report.seconds[i].first << " "
         << format("%.3f", report.seconds[i].second) << " s";
  text << "\n";
  return text.str();
}

std::string json_line(const Run_report& report)
{
  nlohmann::ordered_json json;
  json["command"] = report.cycles ? "cycles" : "betti";
  json["cloud"] = report.cloud;
  json["points"] = report.points;
  json["spacing"] = report.spacing;
  json["radius"] = report.radius;
  json["k"] = report.k;
  json["graph_edges"] = report.graph_edges;
  json["edges"] = report.edges;
  json["triangles"] = report.triangles;
  json["beta0"] = report.beta0;
  json["beta1"] = report.beta1;
  json["essential_edges"] = report.essential_edges;
  if (report.cycles) {
    json["out"] = report.out;
    json["cycles"] = report.cycles_written;
    json["not_holes"] = report.not_holes;
  }
  nlohmann::ordered_json seconds = nlohmann::ordered_json::object();
  for (const auto& [stage, duration] : report.seconds)
    seconds[stage] = duration;
  json["seconds"] = std::move(seconds);
  // File names need not be UTF-8: replace what JSON cannot carry instead of throwing.
  return json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

} // namespace holes3d::cli
