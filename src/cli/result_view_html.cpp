// view.html: the template (src/cli/view/view.html) filled with the libraries, the page's script
// and the scene as JSON. Positions travel as 16-bit integers over the bounding box in the
// principal frame (a step of 1/65535 of the extent), base64-encoded: 8 bytes a point.
#include "result_view.h"
#include "result_view_layout.h"
#include "view_assets.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace holes3d::cli {

namespace {

using Json = nlohmann::ordered_json;
using view::Vector_3;

std::string base64(const std::string& bytes)
{
  static constexpr char digits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t group = 0;
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    for (std::size_t k = 0; k < 3; ++k)
      group = group << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k)
      text += k <= n ? digits[(group >> (18 - 6 * k)) & 63] : '=';
  }
  return text;
}

// Local coordinates as integers 0..65535 over the bounds.
class Quantiser
{
public:
  Quantiser(const Point_coordinates& points, const view::Principal_frame& frame)
      : points_(points), frame_(frame), bounds_(view::local_bounds(frame, points))
  {
    for (std::size_t i = 0; i < 3; ++i) {
      const double extent = bounds_.max[i] - bounds_.min[i];
      step_[i] = extent > 0 ? extent / levels : 1;
    }
  }

  Json json() const { return {{"origin", bounds_.min}, {"step", step_}}; }

  /// Little-endian uint16 x y z per point, base64.
  std::string encode(const std::vector<Point_id>& ids) const
  {
    std::string bytes;
    bytes.reserve(ids.size() * 6);
    for (Point_id p : ids) {
      const Vector_3 local = view::local_coordinates(frame_, points_[p]);
      for (std::size_t i = 0; i < 3; ++i) {
        const double level = std::round((local[i] - bounds_.min[i]) / step_[i]);
        const auto q = static_cast<std::uint16_t>(std::clamp(level, 0.0, levels));
        bytes += static_cast<char>(q & 0xff);
        bytes += static_cast<char>(q >> 8);
      }
    }
    return base64(bytes);
  }

private:
  static constexpr double levels = 65535;
  const Point_coordinates& points_;
  const view::Principal_frame& frame_;
  view::Local_bounds bounds_;
  Vector_3 step_ = {1, 1, 1};
};

Json scene_json(const View_scene& scene, std::size_t max_cloud_points)
{
  const Point_coordinates& points = *scene.points;
  const view::Principal_frame frame = view::principal_frame(points);
  const Quantiser quantiser(points, frame);
  const std::vector<Point_id> cloud_ids = view::complement(points.size(), scene.boundary_points);
  const std::vector<Point_id> cloud = view::thinned(cloud_ids, max_cloud_points);

  Json kinds = Json::array();
  for (const view::Loop_kind_style& style : view::loop_kind_styles)
    kinds.push_back({{"name", style.name}, {"label", style.label}, {"colour", style.colour}});
  Json facts = Json::array();
  for (const auto& [name, value] : scene.facts)
    facts.push_back({name, value});

  Json loops = Json::array();
  std::vector<Point_id> loop_vertices;
  for (const View_loop& loop : scene.loops) {
    loops.push_back({{"kind", view::style_of(view::loop_kind(loop)).name},
                     {"length", loop.length},
                     {"area", loop.area},
                     {"points", loop.vertices.size()},
                     {"open", loop.open}});
    loop_vertices.insert(loop_vertices.end(), loop.vertices.begin(), loop.vertices.end());
  }

  Json json;
  json["title"] = scene.title;
  json["facts"] = std::move(facts);
  json["kinds"] = std::move(kinds);
  json["colours"] = {{"cloud", view::cloud_colour}, {"boundary", view::boundary_colour}};
  json["spacing"] = scene.spacing;
  json["quantisation"] = quantiser.json();
  json["points"] = points.size();
  json["cloud"] = {{"candidates", cloud_ids.size()},
                   {"shown", cloud.size()},
                   {"positions", quantiser.encode(cloud)}};
  json["boundary"] = {{"shown", scene.boundary_points.size()},
                      {"positions", quantiser.encode(scene.boundary_points)}};
  json["loops"] = std::move(loops);
  json["loop_positions"] = quantiser.encode(loop_vertices);
  return json;
}

// JSON inside a <script> element: '<', '>' and '&' only occur in strings, where \u escapes mean
// the same, so nothing in it can close the element or open a comment.
std::string script_safe_json(const Json& json)
{
  const std::string text = json.dump(-1, ' ', false, Json::error_handler_t::replace);
  std::string safe;
  safe.reserve(text.size());
  for (char c : text)
    switch (c) {
    case '<':
      safe += "\\u003c";
      break;
    case '>':
      safe += "\\u003e";
      break;
    case '&':
      safe += "\\u0026";
      break;
    default:
      safe += c;
    }
  return safe;
}

// The template with each placeholder replaced, in the order they appear.
std::string fill(std::string_view page,
                 const std::vector<std::pair<std::string_view, std::string>>& values)
{
  std::string filled;
  for (const auto& [placeholder, value] : values) {
    const std::size_t at = page.find(placeholder);
    if (at == std::string_view::npos)
      throw std::logic_error("view.html template: no " + std::string(placeholder));
    filled.append(page.substr(0, at));
    filled += value;
    page.remove_prefix(at + placeholder.size());
  }
  filled.append(page);
  return filled;
}

} // namespace

std::string view_html(const View_scene& scene, std::size_t max_cloud_points)
{
  view::check_scene(scene);
  std::string libraries;
  for (std::string_view library : view_assets::libraries()) {
    libraries += "<script>";
    libraries.append(library);
    libraries += "</script>\n";
  }
  return fill(view_assets::page_template,
              {{"@TITLE@", view::xml_escaped(scene.title)},
               {"@DATA@", script_safe_json(scene_json(scene, max_cloud_points))},
               {"@LIBRARIES@", std::move(libraries)},
               {"@SCRIPT@", std::string(view_assets::page_js)}});
}

} // namespace holes3d::cli
