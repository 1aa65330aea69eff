#include "detect_outputs.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>

namespace holes3d::cli {

namespace {

using Json = nlohmann::ordered_json;

const char* to_string(Shape_kernel_width width)
{
  return width == Shape_kernel_width::plain_norm ? "plain_norm" : "squared_norm";
}

const char* to_string(Reduction reduction)
{
  return reduction == Reduction::plain ? "plain" : "optimised";
}

void append_ids(std::string& text, const std::vector<Point_id>& ids)
{
  for (Point_id p : ids) {
    text += ' ';
    text += std::to_string(p);
  }
}

Json metrics_json(const Loop_metrics& metrics)
{
  Json json;
  json["vertex_count"] = metrics.vertex_count;
  json["mean_probability"] = metrics.mean_probability;
  json["interior_points"] = metrics.interior_points;
  json["interior_occupancy"] = metrics.interior_occupancy;
  json["length"] = metrics.length;
  json["area"] = metrics.area;
  json["plane_rms"] = metrics.plane_rms;
  json["longest_step"] = metrics.longest_step;
  json["closed"] = metrics.closed;
  json["plane_point"] = metrics.plane_point;
  json["plane_normal"] = metrics.plane_normal;
  return json;
}

void add_boundary(Json& hole, const char* kind, const std::optional<Hole_boundary>& boundary)
{
  if (boundary)
    hole[kind] = {{"vertices", boundary->vertices}, {"metrics", metrics_json(boundary->metrics)}};
}

// Little-endian whatever the host.
void append_bytes(std::string& data, std::uint32_t value, int bytes)
{
  for (int i = 0; i < bytes; ++i)
    data += static_cast<char>((value >> (8 * i)) & 0xff);
}

void append_float(std::string& data, float value)
{
  std::uint32_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  append_bytes(data, bits, 4);
}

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

std::string boundary_text(const Detection& detection)
{
  std::string text;
  for (Point_id p : detection.boundary_points) {
    text += std::to_string(p);
    text += '\n';
  }
  return text;
}

std::string loops_text(const Detection& detection)
{
  std::string text;
  for (const Detected_hole& hole : detection.holes) {
    text += to_string(hole.type);
    append_ids(text, hole.boundary().vertices);
    text += '\n';
  }
  return text;
}

std::string report_json(const Detect_report& report, const Detection& detection)
{
  const Detection_options& options = report.options;
  Json json = detect_json_head(report, detection);
  json["default_radius"] = options.neighborhood.epsilon == 0;
  json["radius_factor"] = options.neighborhood.epsilon_factor;
  json["k"] = detection.scale.k;
  json["threshold"] = options.threshold;
  json["method"] = to_string(options.method);
  json["boundary"] = to_string(options.boundary);
  json["criteria"] = {{"weights",
                       {{"angle", options.criteria.weights.angle},
                        {"half_disc", options.criteria.weights.half_disc},
                        {"shape", options.criteria.weights.shape}}},
                      {"gaussian_width_factor", options.criteria.gaussian_width_factor},
                      {"shape_kernel_width", to_string(options.criteria.shape_kernel_width)}};
  json["graph"] = {{"max_total_weight", options.graph.max_total_weight},
                   {"max_probability_weight", options.graph.max_probability_weight},
                   {"loop_length_factor", options.graph.loop_length_factor}};
  json["outer_occupancy"] = options.outer_occupancy;
  json["min_hole_radius_factor"] = options.min_hole_radius_factor;
  json["rimless_min_radius_factor"] = options.rimless_min_radius_factor;
  json["classification"] = {{"surface_rule", to_string(options.classification.surface_rule)},
                            {"angle_degrees", options.classification.angle_degrees},
                            {"chain_fraction", options.classification.chain_fraction}};
  json["hole_plane"] = to_string(options.hole_plane);
  json["reduction"] = to_string(options.reduction);
  json["threads"] = report.threads;
  json["normals"] = report.file_normals ? "file" : "estimated";
  json["sampling_irregularity"] = detection.sampling_irregularity;
  json["beta0"] = betti_json(detection.beta_0);
  json["beta1"] = betti_json(detection.beta_1);
  json["counts"] = {{"graph_edges", detection.graph_edges},
                    {"classified_boundary_points", detection.classification.boundary_points.size()},
                    {"boundary_graph_edges", detection.boundary_graph_edges},
                    {"searches", detection.searches},
                    {"loops", detection.holes.size()},
                    {"boundary_points", detection.boundary_points.size()}};
  Json seconds = Json::object();
  for (const auto& [stage, duration] : report.seconds)
    seconds[stage] = duration;
  json["seconds"] = std::move(seconds);
  Json holes = Json::array();
  for (std::size_t i = 0; i < detection.holes.size(); ++i) {
    const Detected_hole& hole = detection.holes[i];
    Json entry;
    entry["index"] = i;
    entry["type"] = to_string(hole.type);
    entry["chosen"] = to_string(hole.chosen);
    entry["rimless"] = hole.rimless;
    const Hole_classification& c = hole.classification;
    const auto chain_json = [](const Dot_chain& run, double fraction) {
      return Json{{"first", run.first}, {"length", run.length}, {"fraction", fraction}};
    };
    entry["classification"] = {
        {"type", to_string(c.type)},
        {"hole_normal", c.hole_normal},
        {"orthogonal_chain", chain_json(c.orthogonal, c.orthogonal_fraction)},
        {"parallel_chain", chain_json(c.parallel, c.parallel_fraction)},
        {"dots", c.dots}};
    add_boundary(entry, "minimal", hole.minimal);
    add_boundary(entry, "search", hole.search);
    add_boundary(entry, "constricted", hole.constricted);
    holes.push_back(std::move(entry));
  }
  json["holes"] = std::move(holes);
  json["warnings"] = detection.warnings;
  return json.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string points_ply(const Point_coordinates& points, const Detection& detection)
{
  std::string data =
      "ply\n"
      "format binary_little_endian 1.0\n"
      "comment holes3d detect: probability = boundary probability Pi, boundary = 1 for the "
      "points of boundary.txt, loop = index in loops.txt (-1: none)\n"
      "comment colours: loops by index, other points above the threshold orange, "
      "the rest grey (darker = higher Pi)\n"
      "element vertex " +
      std::to_string(points.size()) +
      "\n"
      "property float x\n"
      "property float y\n"
      "property float z\n"
      "property float probability\n"
      "property uchar boundary\n"
      "property int loop\n"
      "property uchar red\n"
      "property uchar green\n"
      "property uchar blue\n"
      "end_header\n";
  constexpr std::size_t record_bytes = 4 * 4 + 1 + 4 + 3;
  data.reserve(data.size() + points.size() * record_bytes);
  std::vector<std::uint8_t> on_boundary(points.size(), 0);
  for (Point_id p : detection.boundary_points)
    on_boundary[p] = 1;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const double probability =
        p < detection.criteria.size() ? detection.criteria[p].probability : 0.0;
    const std::int32_t loop = p < detection.loop_of_point.size() ? detection.loop_of_point[p] : -1;
    const bool classified = p < detection.classification.is_boundary.size() &&
                            detection.classification.is_boundary[p] != 0;
    const Colour colour = loop >= 0
                              ? loop_palette[static_cast<std::size_t>(loop) % loop_palette.size()]
                          : classified || on_boundary[p] != 0 ? orange
                                                              : surface_colour(probability);
    for (double coordinate : points[p])
      append_float(data, static_cast<float>(coordinate));
    append_float(data, static_cast<float>(probability));
    data += static_cast<char>(on_boundary[p]);
    append_bytes(data, static_cast<std::uint32_t>(loop), 4);
    for (std::uint8_t channel : colour)
      data += static_cast<char>(channel);
  }
  return data;
}

} // namespace holes3d::cli
