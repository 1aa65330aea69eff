// A picture of a result: view.html, a self-contained interactive 3D page (three.js inlined, no
// network), and an SVG with a fixed view, for papers and for people without a browser. The
// interface is plain data, independent of the pipeline's structs.
#ifndef HOLES3D_CLI_RESULT_VIEW_H
#define HOLES3D_CLI_RESULT_VIEW_H

#include <holes3d/core/hole_classification.h>
#include <holes3d/core/types.h>

#include <string>
#include <utility>
#include <vector>

namespace holes3d::cli {

struct View_loop
{
  Loop_type type = Loop_type::unknown;
  /// A hole with no rim in the cloud: shown in a colour of its own.
  bool rimless = false;
  /// Point ids in loop order (the loop closes from the last back to the first, unless open).
  std::vector<Point_id> vertices;
  double length = 0;
  double area = 0;
  /// An open outer border: drawn from the first to the last vertex only.
  bool open = false;
};

struct View_scene
{
  /// The cloud; must outlive the call.
  const Point_coordinates* points = nullptr;
  /// Shown in full, as the loops, however large the cloud.
  std::vector<Point_id> boundary_points;
  std::vector<View_loop> loops;
  /// Typically the cloud's file name.
  std::string title;
  /// Name and value pairs shown under the title (counts, parameters), in this order.
  std::vector<std::pair<std::string, std::string>> facts;
  /// The cloud's average spacing, for the size of the displayed points (0: estimated from the
  /// bounding box).
  double spacing = 0;
};

/// The page: the cloud (thinned to at most `max_cloud_points`, deterministically, which the page
/// says), the boundary points, each loop as a line coloured by type, a legend, a table of the
/// loops linked to the view, orbit/zoom and "reset view".
/// \throws std::invalid_argument if a point id is out of range.
std::string view_html(const View_scene& scene, std::size_t max_cloud_points = 200000);

/// An orthographic view along the cloud's smallest principal axis: the cloud and boundary
/// points (each thinned to at most `max_points`), the loops as polylines coloured by type, and
/// a legend.
/// \throws std::invalid_argument if a point id is out of range.
std::string view_svg(const View_scene& scene, std::size_t max_points = 20000);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_RESULT_VIEW_H
