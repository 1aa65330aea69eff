#include "detect_view.h"
#include "short_number.h"

#include <holes3d/internal/vector_3.h>

#include <filesystem>
#include <optional>
#include <string>

namespace holes3d::cli {

namespace {

std::string betti(const std::optional<std::size_t>& value)
{
  return value ? std::to_string(*value) : std::string("not computed");
}

} // namespace

View_scene detect_view_scene(const Point_coordinates& points, const Run_record& record,
                             const Detection& detection)
{
  const Detection_options& options = detection.options;
  const Detection_diagnostics& diagnostics = detection.diagnostics;
  View_scene scene;
  scene.points = &points;
  scene.boundary_points = detection.per_point.boundary_points;
  scene.spacing = diagnostics.scale.average_spacing;
  for (const Detected_loop& loop : detection.loops) {
    const Loop_boundary& boundary = loop.boundary();
    scene.loops.push_back({loop.type, loop.rimless, boundary.vertices, boundary.metrics.length,
                           boundary.metrics.area});
  }
  for (const std::vector<Point_id>& border : detection.open_outer_borders) {
    double length = 0;
    for (std::size_t i = 1; i < border.size(); ++i)
      length += internal::distance(points[border[i - 1]], points[border[i]]);
    scene.loops.push_back({Loop_type::outer, false, border, length, 0, true});
  }
  scene.title = std::filesystem::path(record.cloud).filename().string();
  scene.facts = {
      {"cloud", record.cloud},
      {"points", std::to_string(points.size())},
      {"boundary points", std::to_string(detection.per_point.boundary_points.size())},
      {"loops", std::to_string(detection.loops.size())},
      {"spacing", short_number(diagnostics.scale.average_spacing, 4)},
      {"radius",
       short_number(diagnostics.scale.epsilon, 4) +
           (record.default_radius
                ? " (" + short_number(options.neighborhood.epsilon_factor, 4) + " x spacing)"
                : std::string(" (--radius)"))},
      {"k", std::to_string(diagnostics.scale.k)},
      {"threshold", short_number(options.threshold, 4)},
      {"method", to_string(options.method)},
      {"boundary", to_string(options.boundary)},
      {"normals", detection.user_normals ? "from the file" : "estimated (PCA)"},
      {"betti_0, betti_1", betti(diagnostics.betti_0) + ", " + betti(diagnostics.betti_1)},
  };
  return scene;
}

} // namespace holes3d::cli
