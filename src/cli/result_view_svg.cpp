// The SVG: the cloud seen along its smallest principal axis, orthographic, points as round
// dots, loops as polylines with a white halo, a legend under the picture.
#include "result_view.h"
#include "result_view_layout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace holes3d::cli {

namespace {

using view::Vector_3;

// The picture's largest side, its margin, and the heights of the title and legend lines.
constexpr double picture_size = 900;
constexpr double margin = 24;
constexpr double header_height = 52;
constexpr double legend_line = 20;
constexpr double min_width = 560;

std::string number(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", value);
  return text;
}

std::string count(std::size_t value)
{
  return std::to_string(value);
}

// Screen positions: x along axes[0], y along axes[1] upwards.
class Projection
{
public:
  Projection(const View_scene& scene, const view::Principal_frame& frame)
      : points_(*scene.points), frame_(frame)
  {
    const view::Local_bounds bounds = view::local_bounds(frame, points_);
    min_ = bounds.min;
    const double dx = bounds.max[0] - bounds.min[0];
    const double dy = bounds.max[1] - bounds.min[1];
    const double largest = std::max(dx, dy);
    scale_ = largest > 0 ? picture_size / largest : 1;
    width_ = dx * scale_;
    height_ = dy * scale_;
    top_ = bounds.max[1];
  }

  double width() const { return width_; }
  double height() const { return height_; }
  double scale() const { return scale_; }
  /// Offsets of the picture in the page.
  void place(double left, double top)
  {
    left_ = left;
    page_top_ = top;
  }
  std::array<double, 2> operator()(Point_id p) const
  {
    const Vector_3 local = view::local_coordinates(frame_, points_[p]);
    return {left_ + (local[0] - min_[0]) * scale_, page_top_ + (top_ - local[1]) * scale_};
  }

private:
  const Point_coordinates& points_;
  const view::Principal_frame& frame_;
  Vector_3 min_;
  double scale_ = 1, width_ = 0, height_ = 0, top_ = 0, left_ = 0, page_top_ = 0;
};

// One path of zero-length segments with round caps: a dot per point, compact.
void append_dots(std::string& svg, const Projection& project, const std::vector<Point_id>& ids,
                 const char* colour, double diameter)
{
  if (ids.empty())
    return;
  svg += "<path fill=\"none\" stroke=\"";
  svg += colour;
  svg += "\" stroke-width=\"" + number(diameter) + "\" stroke-linecap=\"round\" d=\"";
  for (Point_id p : ids) {
    const auto [x, y] = project(p);
    svg += 'M' + number(x) + ' ' + number(y) + "h0";
  }
  svg += "\"/>\n";
}

std::string polyline_points(const Projection& project, const std::vector<Point_id>& vertices,
                            bool open)
{
  std::string points;
  for (std::size_t i = 0; i < vertices.size() + (open ? 0 : 1); ++i) {
    const auto [x, y] = project(vertices[i % vertices.size()]); // closed: back to the first
    if (i > 0)
      points += ' ';
    points += number(x) + ',' + number(y);
  }
  return points;
}

} // namespace

std::string view_svg(const View_scene& scene, std::size_t max_points)
{
  view::check_scene(scene);
  const Point_coordinates& points = *scene.points;
  const view::Principal_frame frame = view::principal_frame(points);
  Projection project(scene, frame);

  const std::vector<Point_id> cloud_ids = view::complement(points.size(), scene.boundary_points);
  const std::vector<Point_id> cloud = view::thinned(cloud_ids, max_points);
  const std::vector<Point_id> boundary = view::thinned(scene.boundary_points, max_points);

  std::array<std::size_t, view::loop_kind_styles.size()> kind_counts{};
  for (const View_loop& loop : scene.loops)
    for (std::size_t k = 0; k < kind_counts.size(); ++k)
      kind_counts[k] += view::loop_kind_styles[k].kind == view::loop_kind(loop) ? 1 : 0;
  const std::size_t legend_lines =
      2 + static_cast<std::size_t>(std::count_if(kind_counts.begin(), kind_counts.end(),
                                                 [](std::size_t n) { return n > 0; }));

  const double width = std::max(min_width, project.width() + 2 * margin);
  const double legend_top = header_height + project.height() + 2 * margin;
  const double height = legend_top + static_cast<double>(legend_lines) * legend_line + margin;
  project.place((width - project.width()) / 2, header_height + margin);

  // Dots a little smaller than the spacing (larger where the cloud is thinned): the surface
  // reads as a surface, a hole as a gap.
  const auto dot_size = [&](std::size_t all, std::size_t shown, double factor, double least) {
    const double density = shown == 0 ? 1 : std::sqrt(static_cast<double>(all) / shown);
    return std::clamp(factor * scene.spacing * project.scale() * density, least, 12.0);
  };

  std::string svg = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                    "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
                    number(width) + "\" height=\"" + number(height) + "\" viewBox=\"0 0 " +
                    number(width) + ' ' + number(height) +
                    "\" font-family=\"Helvetica, Arial, sans-serif\">\n";
  const std::string title = view::xml_escaped(scene.title);
  svg += "<title>" + title + " - holes3d detect</title>\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
  svg += "<text x=\"" + number(margin) + "\" y=\"" + number(margin + 8) +
         "\" font-size=\"18\" font-weight=\"bold\" fill=\"#202124\">" + title + "</text>\n";
  std::string caption = count(points.size()) + " points";
  if (cloud.size() + boundary.size() < points.size())
    caption += " (" + count(cloud.size() + boundary.size()) + " shown)";
  caption += ", " + count(scene.boundary_points.size()) + " boundary points, " +
             count(scene.loops.size()) +
             " loops; orthographic view along the smallest "
             "principal axis";
  svg += "<text x=\"" + number(margin) + "\" y=\"" + number(margin + 30) +
         "\" font-size=\"12\" fill=\"#5f6368\">" + view::xml_escaped(caption) + "</text>\n";

  svg += "<g id=\"cloud\">\n";
  append_dots(svg, project, cloud, view::cloud_colour,
              dot_size(cloud_ids.size(), cloud.size(), 0.8, 0.8));
  append_dots(svg, project, boundary, view::boundary_colour,
              dot_size(scene.boundary_points.size(), boundary.size(), 1.0, 1.2));
  svg += "</g>\n<g id=\"loops\" fill=\"none\" stroke-linejoin=\"round\" "
         "stroke-linecap=\"round\">\n";
  // Outer borders first: the holes inside them stay on top.
  for (bool outer : {true, false})
    for (std::size_t i = 0; i < scene.loops.size(); ++i) {
      const View_loop& loop = scene.loops[i];
      if ((loop.type == Loop_type::outer) != outer || loop.vertices.empty())
        continue;
      const view::Loop_kind_style& style = view::style_of(view::loop_kind(loop));
      const std::string line = polyline_points(project, loop.vertices, loop.open);
      svg += "<g class=\"loop " + std::string(style.name) + "\"><title>loop " + count(i + 1) +
             ": " + style.name + ", " + count(loop.vertices.size()) + " points</title>\n";
      svg += "<polyline stroke=\"#ffffff\" stroke-width=\"5\" points=\"" + line + "\"/>\n";
      svg += "<polyline stroke=\"" + std::string(style.colour) +
             "\" stroke-width=\"2.5\" points=\"" + line + "\"/>\n</g>\n";
    }
  svg += "</g>\n<g id=\"legend\" font-size=\"13\" fill=\"#202124\">\n";
  double y = legend_top;
  const auto legend_entry = [&](const std::string& mark, const std::string& label) {
    svg += mark + "<text x=\"" + number(margin + 34) + "\" y=\"" + number(y + 4.5) + "\">" +
           view::xml_escaped(label) + "</text>\n";
    y += legend_line;
  };
  const auto dot_mark = [&](const char* colour, double diameter) {
    return "<circle cx=\"" + number(margin + 13) + "\" cy=\"" + number(y) + "\" r=\"" +
           number(diameter / 2) + "\" fill=\"" + colour + "\"/>";
  };
  for (std::size_t k = 0; k < kind_counts.size(); ++k)
    if (kind_counts[k] > 0) {
      const view::Loop_kind_style& style = view::loop_kind_styles[k];
      legend_entry("<line x1=\"" + number(margin) + "\" y1=\"" + number(y) + "\" x2=\"" +
                       number(margin + 26) + "\" y2=\"" + number(y) + "\" stroke=\"" +
                       style.colour + "\" stroke-width=\"3\"/>",
                   std::string(style.label) + ": " + count(kind_counts[k]));
    }
  legend_entry(dot_mark(view::boundary_colour, 6), "boundary points");
  legend_entry(dot_mark(view::cloud_colour, 6), "other points");
  svg += "</g>\n</svg>\n";
  return svg;
}

} // namespace holes3d::cli
