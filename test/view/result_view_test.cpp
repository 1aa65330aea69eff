// The picture of a result (src/cli/result_view.h) on plain data: the frame of the fixed view,
// the thinning of large clouds (never the boundary points or loops), escaping of what a file
// name may hold, and bad ids. view_test.py looks at the pictures in Chromium.
#include "result_view.h"
#include "result_view_layout.h"

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

using namespace holes3d;
using namespace holes3d::cli;

namespace {

// A grid of nx x ny points with step 1 in the plane spanned by `u` and `v`.
Point_coordinates grid(std::size_t nx, std::size_t ny, const view::Vector_3& u,
                       const view::Vector_3& v)
{
  Point_coordinates points;
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      const double a = static_cast<double>(i), b = static_cast<double>(j);
      points.push_back({a * u[0] + b * v[0], a * u[1] + b * v[1], a * u[2] + b * v[2]});
    }
  return points;
}

View_scene square_hole_scene(const Point_coordinates& points, std::size_t boundary_count)
{
  View_scene scene;
  scene.points = &points;
  for (std::size_t p = 0; p < boundary_count; ++p)
    scene.boundary_points.push_back(static_cast<Point_id>(p));
  scene.loops.push_back({Loop_type::physical, false, {0, 1, 3, 2}, 4, 1});
  scene.loops.push_back({Loop_type::surface, true, {4, 5, 7, 6}, 4, 1});
  scene.title = "cloud.ply";
  scene.spacing = 1;
  return scene;
}

nlohmann::json page_data(const std::string& html)
{
  const std::string start = "<script type=\"application/json\" id=\"holes3d-data\">";
  const std::size_t begin = html.find(start) + start.size();
  return nlohmann::json::parse(html.substr(begin, html.find("</script>", begin) - begin));
}

std::size_t count(const std::string& text, const std::string& part)
{
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
    ++n;
  return n;
}

void require_close(const view::Vector_3& a, const view::Vector_3& b)
{
  for (std::size_t i = 0; i < 3; ++i)
    REQUIRE(a[i] == Approx(b[i]).margin(1e-9));
}

} // namespace

TEST_CASE("thinned keeps at most the budget, the same ids on every call, ascending")
{
  std::vector<Point_id> ids;
  for (Point_id p = 0; p < 10000; p += 2)
    ids.push_back(p);
  const std::vector<Point_id> kept = view::thinned(ids, 1234);
  REQUIRE(kept.size() == 1234);
  REQUIRE(std::is_sorted(kept.begin(), kept.end()));
  REQUIRE(std::adjacent_find(kept.begin(), kept.end()) == kept.end());
  REQUIRE(std::includes(ids.begin(), ids.end(), kept.begin(), kept.end()));
  REQUIRE(view::thinned(ids, 1234) == kept);
  // Spread over the whole range, not a prefix.
  REQUIRE(kept.front() < 100);
  REQUIRE(kept.back() > 9900);
  REQUIRE(view::thinned(ids, ids.size()) == ids);
  REQUIRE(view::thinned(ids, 0).empty());
}

TEST_CASE("the view looks along the smallest principal axis, the world's z (else y) up")
{
  SECTION("a plate in the xy plane: seen from +z, x to the right, y up")
  {
    const Point_coordinates plate = grid(40, 20, {1, 0, 0}, {0, 1, 0});
    const view::Principal_frame frame = view::principal_frame(plate);
    require_close(frame.axes[2], {0, 0, 1});
    require_close(frame.axes[1], {0, 1, 0});
    require_close(frame.axes[0], {1, 0, 0});
    require_close(frame.centre, {19.5, 9.5, 0});
  }
  SECTION("a wall in the xz plane, taller than wide: seen from +y, z up")
  {
    const Point_coordinates wall = grid(20, 40, {1, 0, 0}, {0, 0, 1});
    const view::Principal_frame frame = view::principal_frame(wall);
    require_close(frame.axes[2], {0, 1, 0});
    require_close(frame.axes[1], {0, 0, 1});
    require_close(frame.axes[0], {-1, 0, 0});
  }
  SECTION("a tilted plane: an orthonormal right-handed frame, the normal towards the viewer")
  {
    const double c = std::cos(0.4), s = std::sin(0.4);
    const Point_coordinates tilted = grid(30, 30, {c, 0, s}, {0, 1, 0});
    const view::Principal_frame frame = view::principal_frame(tilted);
    require_close(frame.axes[2], {-s, 0, c});
    require_close(internal::cross(frame.axes[0], frame.axes[1]), frame.axes[2]);
    REQUIRE(internal::dot(frame.axes[0], frame.axes[1]) == Approx(0).margin(1e-12));
  }
}

TEST_CASE("view_html thins a large cloud for display, never its boundary points or loops")
{
  const Point_coordinates points = grid(500, 500, {1, 0, 0}, {0, 1, 0});
  const View_scene scene = square_hole_scene(points, 1000);
  const nlohmann::json data = page_data(view_html(scene));
  REQUIRE(data["points"] == 250000);
  REQUIRE(data["cloud"]["candidates"] == 249000);
  REQUIRE(data["cloud"]["shown"] == 200000);
  // 16-bit x y z per point, base64.
  REQUIRE(data["cloud"]["positions"].get<std::string>().size() == 200000 * 6 / 3 * 4);
  REQUIRE(data["boundary"]["shown"] == 1000);
  REQUIRE(data["boundary"]["positions"].get<std::string>().size() == 1000 * 6 / 3 * 4);
  REQUIRE(data["loops"].size() == 2);
  REQUIRE(data["loops"][0]["kind"] == "physical");
  REQUIRE(data["loops"][1]["kind"] == "rimless");
  REQUIRE(data["loop_positions"].get<std::string>().size() == 8 * 6 / 3 * 4);

  const nlohmann::json small = page_data(view_html(scene, 300000));
  REQUIRE(small["cloud"]["shown"] == 249000);
}

TEST_CASE("view_html quantises over the bounding box in the principal frame")
{
  const Point_coordinates points = grid(3, 2, {2, 0, 0}, {0, 1, 0});
  View_scene scene;
  scene.points = &points;
  const nlohmann::json data = page_data(view_html(scene));
  const auto origin = data["quantisation"]["origin"].get<std::vector<double>>();
  const auto step = data["quantisation"]["step"].get<std::vector<double>>();
  // Extents 4 by 1 around the centre (2, 0.5, 0); a flat axis gets step 1.
  REQUIRE(origin[0] == Approx(-2));
  REQUIRE(origin[1] == Approx(-0.5));
  REQUIRE(step[0] == Approx(4.0 / 65535));
  REQUIRE(step[1] == Approx(1.0 / 65535));
  REQUIRE(step[2] == 1);
  // Point 0 is the box's lower corner: levels (0, 0, 0), six zero bytes.
  const std::string positions = data["cloud"]["positions"];
  REQUIRE(positions.substr(0, 8) == "AAAAAAAA");
  REQUIRE(positions.size() == 6 * 6 / 3 * 4);
}

TEST_CASE("what a file name may hold is escaped in the page and the SVG")
{
  const Point_coordinates points = grid(4, 4, {1, 0, 0}, {0, 1, 0});
  View_scene scene = square_hole_scene(points, 8);
  scene.title = "a</script><!--<b>&\"'\xff\x01.ply";
  scene.facts = {{"cloud", "/x</SCRIPT>/" + scene.title}};
  const std::string expected_title = "a</script><!--<b>&\"'\xef\xbf\xbd";

  const std::string html = view_html(scene);
  // Three libraries' and the page's own script elements end in </script>, none from the data.
  REQUIRE(count(html, "<!--<b>") == 0);
  REQUIRE(count(html, "</SCRIPT>") == 0);
  REQUIRE(html.find("<title>a&lt;/script&gt;&lt;!--&lt;b&gt;&amp;&quot;&#39;\xef\xbf\xbd") !=
          std::string::npos);
  const nlohmann::json data = page_data(html);
  REQUIRE(data["title"].get<std::string>().rfind(expected_title, 0) == 0);
  REQUIRE(data["facts"][0][1].get<std::string>().rfind("/x</SCRIPT>/a</script>", 0) == 0);

  const std::string svg = view_svg(scene);
  REQUIRE(svg.find("\xff") == std::string::npos);
  REQUIRE(svg.find("\x01") == std::string::npos);
  REQUIRE(svg.find("<title>a&lt;/script&gt;&lt;!--&lt;b&gt;&amp;&quot;&#39;\xef\xbf\xbd"
                   "\xef\xbf\xbd.ply - holes3d detect</title>") != std::string::npos);
}

TEST_CASE("xml_escaped keeps well-formed UTF-8 and replaces the rest")
{
  const std::string replacement = "\xef\xbf\xbd";
  REQUIRE(view::xml_escaped("caf\xc3\xa9 \xf0\x9f\x98\x80\t\n") ==
          "caf\xc3\xa9 \xf0\x9f\x98\x80\t\n");
  REQUIRE(view::xml_escaped("\xc0\xaf") == replacement + replacement); // overlong
  REQUIRE(view::xml_escaped("\xed\xa0\x80") ==
          replacement + replacement + replacement); // surrogate
  REQUIRE(view::xml_escaped("\xef\xbf\xbe") == replacement + replacement + replacement); // U+FFFE
  REQUIRE(view::xml_escaped("\xe2\x82") == replacement + replacement); // truncated
  REQUIRE(view::xml_escaped(std::string("a\0b", 3)) == "a" + replacement + "b");
}

TEST_CASE("view_svg draws each loop as a closed polyline in its kind's colour")
{
  const Point_coordinates points = grid(4, 4, {1, 0, 0}, {0, 1, 0});
  const View_scene scene = square_hole_scene(points, 8);
  const std::string svg = view_svg(scene);
  REQUIRE(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg ", 0) == 0);
  REQUIRE(svg.size() >= 7);
  REQUIRE(svg.substr(svg.size() - 7) == "</svg>\n");
  REQUIRE(count(svg, "<polyline ") == 4);                   // a halo and a line per loop
  REQUIRE(count(svg, "<polyline stroke=\"#d62728\"") == 1); // physical
  REQUIRE(count(svg, "<polyline stroke=\"#ff7f0e\"") == 1); // rimless
  // Closed: the first vertex again at the end.
  const std::size_t at = svg.find("points=\"", svg.find("<polyline stroke=\"#d62728\"")) + 8;
  const std::string line = svg.substr(at, svg.find('"', at) - at);
  REQUIRE(line.substr(0, line.find(' ')) == line.substr(line.rfind(' ') + 1));
  REQUIRE(count(line, " ") == 4);
}

TEST_CASE("the view writers refuse ids that are not points, and draw an empty cloud")
{
  const Point_coordinates points = grid(3, 3, {1, 0, 0}, {0, 1, 0});
  View_scene scene = square_hole_scene(points, 2);
  scene.loops[0].vertices.push_back(9);
  REQUIRE_THROWS_AS(view_html(scene), std::invalid_argument);
  REQUIRE_THROWS_AS(view_svg(scene), std::invalid_argument);
  scene.loops.clear();
  scene.boundary_points.push_back(42);
  REQUIRE_THROWS_WITH(view_svg(scene), Catch::Contains("42") && Catch::Contains("9 points"));
  scene.points = nullptr;
  REQUIRE_THROWS_AS(view_html(scene), std::invalid_argument);

  const Point_coordinates none;
  View_scene empty;
  empty.points = &none;
  REQUIRE(page_data(view_html(empty))["cloud"]["shown"] == 0);
  REQUIRE(count(view_svg(empty), "<polyline") == 0);
}
