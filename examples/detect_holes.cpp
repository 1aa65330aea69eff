// The holes of a scan read into a CGAL::Point_set_3, in one call.
//
//   detect_holes CLOUD.ply
//
// Prints the Betti numbers and, per hole, its type (surface, physical, outer, unknown), the
// points on its boundary and the radius of the gap it surrounds; then any warnings. The point
// set needs no named parameters: its point map (and its normal map, when the file has normals)
// are found by themselves.
#include <holes3d/detect_holes.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <cstdio>
#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_set = CGAL::Point_set_3<Kernel::Point_3>;

int main(int argc, char** argv)
{
  if (argc != 2) {
    std::cerr << "usage: detect_holes CLOUD.ply\n";
    return 2;
  }
  Point_set points;
  if (!CGAL::IO::read_point_set(argv[1], points) || points.empty()) {
    std::cerr << "detect_holes: cannot read points from " << argv[1] << "\n";
    return 2;
  }
  const holes3d::Hole_report report =
      holes3d::detect_holes<CGAL::Parallel_if_available_tag>(points);
  const holes3d::Detection& detection = report.detection;
  std::cout << "points " << points.size() << "\n"
            << "normals " << (report.user_normals ? "from the file" : "estimated") << "\n"
            << "beta0 " << *detection.beta_0 << " beta1 " << *detection.beta_1 << "\n";
  for (const holes3d::Detected_hole& hole : detection.holes) {
    const holes3d::Loop_metrics& metrics = hole.boundary().metrics;
    char radius[32];
    std::snprintf(radius, sizeof radius, "%.1f", metrics.empty_radius);
    std::cout << holes3d::to_string(hole.type) << ": " << metrics.vertex_count << " points, "
              << (metrics.closed ? "closed" : "open");
    if (hole.type != holes3d::Loop_type::outer)
      std::cout << ", gap radius " << radius;
    std::cout << "\n";
  }
  for (const std::string& warning : detection.warnings)
    std::cout << "warning: " << warning << "\n";
}
