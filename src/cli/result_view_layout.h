// What the page and the SVG of a result share: the colours and names of the loop kinds, the
// principal frame that orients both, and the deterministic thinning of large clouds.
#ifndef HOLES3D_CLI_RESULT_VIEW_LAYOUT_H
#define HOLES3D_CLI_RESULT_VIEW_LAYOUT_H

#include "result_view.h"

#include <holes3d/internal/vector_3.h>

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace holes3d::cli::view {

using internal::Vector_3;

/// How a loop is drawn: its type, or `rimless` (a physical hole without a rim).
enum class Loop_kind { surface, physical, outer, unknown, rimless };

struct Loop_kind_style
{
  Loop_kind kind;
  /// As in loops.txt ("rimless" for rimless holes).
  const char* name;
  /// What the legend says.
  const char* label;
  /// "#rrggbb", saturated and far from the greys of the points and from each other.
  const char* colour;
};

constexpr std::array<Loop_kind_style, 5> loop_kind_styles = {{
    {Loop_kind::physical, "physical", "physical hole (through the object)", "#d62728"},
    {Loop_kind::rimless, "rimless", "physical hole without a rim", "#ff7f0e"},
    {Loop_kind::surface, "surface", "surface hole (missing data)", "#1f77b4"},
    {Loop_kind::outer, "outer", "outer border of the scan", "#2ca02c"},
    {Loop_kind::unknown, "unknown", "hole of unknown type", "#9467bd"},
}};

/// The colours of the points.
constexpr const char* cloud_colour = "#a0a4a8";
constexpr const char* boundary_colour = "#3c4650";

Loop_kind loop_kind(const View_loop& loop);
const Loop_kind_style& style_of(Loop_kind kind);

/// The frame both pictures are drawn in: `axes[2]` is the cloud's smallest principal axis (its
/// largest component positive), towards the viewer; `axes[1]` is up: the world's z projected
/// on the picture, or its y when looking along z (a scan's vertical stays vertical, a square
/// plate stays square); `axes[0] = axes[1] x axes[2]` to the right. A function of the cloud
/// alone.
struct Principal_frame
{
  Vector_3 centre = {0, 0, 0};
  std::array<Vector_3, 3> axes = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
};
Principal_frame principal_frame(const Point_coordinates& points);

/// Coordinates in the principal frame: along axes[0], axes[1], axes[2] from the centre.
Vector_3 local_coordinates(const Principal_frame& frame, const std::array<double, 3>& point);

/// The bounding box of the cloud in the principal frame (zero for an empty cloud).
struct Local_bounds
{
  Vector_3 min = {0, 0, 0};
  Vector_3 max = {0, 0, 0};
};
Local_bounds local_bounds(const Principal_frame& frame, const Point_coordinates& points);

/// At most `budget` of `ids`, chosen by a hash of the id (no stripes on scan-ordered clouds,
/// the same on every run), ascending.
std::vector<Point_id> thinned(const std::vector<Point_id>& ids, std::size_t budget);

/// The ids of the points not in `excluded` (ascending, ids < count).
std::vector<Point_id> complement(std::size_t count, const std::vector<Point_id>& excluded);

/// `text` for XML and HTML text and attribute values: markup characters as entities, invalid
/// UTF-8 and control characters as U+FFFD (a file name may hold any byte but NUL and '/').
std::string xml_escaped(const std::string& text);

/// \throws std::invalid_argument unless the scene has points and every id is one of them.
void check_scene(const View_scene& scene);

} // namespace holes3d::cli::view

#endif // HOLES3D_CLI_RESULT_VIEW_LAYOUT_H
