#include "detect_outputs.h"

#include "detect_view.h"
#include "detection_json.h"
#include "result_view.h"

#include <holes3d/io/ply_writer.h>

#include <algorithm>
#include <array>
#include <cstdint>

namespace holes3d::cli {

namespace {

using Colour = std::array<std::uint8_t, 3>;

// Loops cycle through colours far from the grey of the surface and from orange.
constexpr std::array<Colour, 10> loop_palette = {{{230, 25, 75},
                                                  {60, 180, 75},
                                                  {0, 130, 200},
                                                  {145, 30, 180},
                                                  {70, 240, 240},
                                                  {240, 50, 230},
                                                  {210, 245, 60},
                                                  {0, 128, 128},
                                                  {170, 110, 40},
                                                  {128, 0, 0}}};
constexpr Colour orange = {255, 150, 0};

// Grey, darker as the boundary probability rises.
Colour surface_colour(double probability)
{
  const auto level =
      static_cast<std::uint8_t>(210 - 150 * std::min(1.0, std::max(0.0, probability)));
  return {level, level, level};
}

} // namespace

const std::vector<Output_file_description>& detect_output_files()
{
  static const std::vector<Output_file_description> files = {
      {boundary_file_name,
       "the boundary points: the loops and their rim band, one per line (0-based\n"
       "                input index, ascending)",
       [](const Run_record&, const Point_coordinates&, const Detection& detection) {
         return boundary_text(detection);
       }},
      {loops_file_name,
       "one loop per line: 'TYPE i1 i2 ...' in loop order; TYPE outer (the border of\n"
       "                the scan), physical, surface or unknown (see --surface-rule); then the\n"
       "                open outer borders (borders that close no loop), type outer",
       [](const Run_record&, const Point_coordinates&, const Detection& detection) {
         return loops_text(detection);
       }},
      {"report.json",
       "every option used, betti_0 betti_1, counts, warnings, timings, and per loop\n"
       "                its minimal, search and constricted boundaries with their metrics and\n"
       "                its classification (hole normal, dot array, longest chains)",
       [](const Run_record& record, const Point_coordinates&, const Detection& detection) {
         return report_json(record, detection);
       }},
      {"points.ply", "the points with properties probability, boundary, loop and colours",
       [](const Run_record&, const Point_coordinates& points, const Detection& detection) {
         return points_ply(points, detection);
       }},
      {"view.html",
       "the result in 3D, for a browser (self-contained, no network): loops coloured\n"
       "                by type, a table of the loops, orbit/zoom",
       [](const Run_record& record, const Point_coordinates& points, const Detection& detection) {
         return view_html(detect_view_scene(points, record, detection));
       }}};
  return files;
}

std::string boundary_text(const Detection& detection)
{
  std::string text;
  for (Point_id p : detection.per_point.boundary_points) {
    text += std::to_string(p);
    text += '\n';
  }
  return text;
}

std::string loops_text(const Detection& detection)
{
  std::string text;
  for (const tools::Scored_loop& line : tools::loops_file_lines(detection)) {
    text += to_string(line.type);
    for (Point_id p : line.vertices) {
      text += ' ';
      text += std::to_string(p);
    }
    text += '\n';
  }
  return text;
}

std::string report_json(const Run_record& record, const Detection& detection)
{
  nlohmann::ordered_json json = run_json_head(record);
  json["threads"] = record.threads;
  json["normals"] = detection.user_normals ? "file" : "estimated";
  json["default_radius"] = record.default_radius;
  json["options"] = options_json(detection.options);
  json["diagnostics"] = diagnostics_json(detection);
  json["seconds"] = seconds_json(record.seconds);
  nlohmann::ordered_json loops = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < detection.loops.size(); ++i)
    loops.push_back(loop_json(detection.loops[i], i));
  json["loops"] = std::move(loops);
  json["open_outer_borders"] = detection.open_outer_borders;
  return json.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::string points_ply(const Point_coordinates& points, const Detection& detection)
{
  using Type = Ply_writer::Type;
  Ply_writer ply(points.size(),
                 {"holes3d detect: probability = boundary probability Pi, boundary = 1 for the "
                  "points of boundary.txt, loop = index in loops.txt (-1: none)",
                  "colours: loops by index, other points above the threshold orange, the rest "
                  "grey (darker = higher Pi)"},
                 {{"x", Type::float32},
                  {"y", Type::float32},
                  {"z", Type::float32},
                  {"probability", Type::float32},
                  {"boundary", Type::uint8},
                  {"loop", Type::int32},
                  {"red", Type::uint8},
                  {"green", Type::uint8},
                  {"blue", Type::uint8}});
  const Point_results& per_point = detection.per_point;
  std::vector<std::uint8_t> on_boundary(points.size(), 0);
  for (Point_id p : per_point.boundary_points)
    on_boundary[p] = 1;
  // The line of loops.txt a point is on: its loop's, else its open outer border's.
  std::vector<std::int32_t> line = per_point.loop_of_point;
  line.resize(points.size(), -1);
  for (std::size_t i = 0; i < detection.open_outer_borders.size(); ++i)
    for (Point_id p : detection.open_outer_borders[i])
      if (line[p] < 0)
        line[p] = static_cast<std::int32_t>(detection.loops.size() + i);
  for (std::size_t p = 0; p < points.size(); ++p) {
    const double probability =
        p < per_point.criteria.size() ? per_point.criteria[p].probability : 0.0;
    const std::int32_t loop = line[p];
    const bool candidate =
        p < per_point.candidates.is_candidate.size() && per_point.candidates.is_candidate[p] != 0;
    const Colour colour = loop >= 0
                              ? loop_palette[static_cast<std::size_t>(loop) % loop_palette.size()]
                          : candidate || on_boundary[p] != 0 ? orange
                                                             : surface_colour(probability);
    for (double coordinate : points[p])
      ply.add_float(static_cast<float>(coordinate));
    ply.add_float(static_cast<float>(probability));
    ply.add_uint8(on_boundary[p]);
    ply.add_int32(loop);
    for (std::uint8_t channel : colour)
      ply.add_uint8(channel);
  }
  return ply.bytes();
}

} // namespace holes3d::cli
