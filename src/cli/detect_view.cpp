#include "detect_view.h"

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

namespace holes3d::cli {

namespace {

std::string number(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string betti(const std::optional<std::size_t>& value)
{
  return value ? std::to_string(*value) : std::string("not computed");
}

} // namespace

View_scene detect_view_scene(const Point_coordinates& points, const Detect_report& report,
                             const Detection& detection)
{
  View_scene scene;
  scene.points = &points;
  scene.boundary_points = detection.boundary_points;
  scene.spacing = detection.scale.average_spacing;
  for (const Detected_hole& hole : detection.holes) {
    const Hole_boundary& boundary = hole.boundary();
    scene.loops.push_back({hole.type, hole.rimless, boundary.vertices, boundary.metrics.length,
                           boundary.metrics.area});
  }
  scene.title = std::filesystem::path(report.cloud).filename().string();
  const bool default_radius = report.options.neighborhood.epsilon == 0;
  scene.facts = {
      {"cloud", report.cloud},
      {"points", std::to_string(points.size())},
      {"boundary points", std::to_string(detection.boundary_points.size())},
      {"loops", std::to_string(detection.holes.size())},
      {"spacing", number(detection.scale.average_spacing)},
      {"radius", number(detection.scale.epsilon) +
                     (default_radius ? " (" + number(report.options.neighborhood.epsilon_factor) +
                                           " x spacing)"
                                     : std::string(" (--radius)"))},
      {"k", std::to_string(detection.scale.k)},
      {"threshold", number(report.options.threshold)},
      {"method", to_string(report.options.method)},
      {"boundary", to_string(report.options.boundary)},
      {"normals", report.file_normals ? "from the file" : "estimated (PCA)"},
      {"beta0, beta1", betti(detection.beta_0) + ", " + betti(detection.beta_1)},
  };
  return scene;
}

} // namespace holes3d::cli
