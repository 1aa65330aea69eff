// The holes of a scan read into a CGAL::Point_set_3, in one call.
//
//   detect_holes CLOUD.ply
//
// Prints the Betti numbers and, per loop, its type (surface, physical, outer, unknown), the
// points on its boundary and, for a hole, the radius of the gap it surrounds and its centre as
// a Point_3 of the kernel; then any warnings. The point set needs no named parameters: its
// point map (and its normal map, when the file has normals) are found by themselves.
#include <holes3d/detect_holes.h>
#include <holes3d/loop_geometry.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <cmath>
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
  const holes3d::Detection detection =
      holes3d::detect_holes<CGAL::Parallel_if_available_tag>(points);
  const holes3d::Detection_diagnostics& diagnostics = detection.diagnostics;
  std::cout << "points " << points.size() << "\n"
            << "normals " << (detection.user_normals ? "from the file" : "estimated") << "\n"
            << "betti_0 " << *diagnostics.betti_0 << " betti_1 " << *diagnostics.betti_1 << "\n";
  for (const holes3d::Detected_loop& loop : detection.loops) {
    const holes3d::Loop_metrics& metrics = loop.boundary().metrics;
    std::cout << holes3d::to_string(loop.type) << ": " << metrics.vertex_count << " points, "
              << (metrics.closed ? "closed" : "open");
    if (loop.is_hole()) {
      const Kernel::Point_3 centre = holes3d::loop_centre<Kernel>(loop);
      // Rounded to the printed digits first, so that a coordinate near 0 never prints "-0.0".
      const auto tenths = [](double value) { return std::round(10 * value) / 10 + 0.0; };
      char text[96];
      std::snprintf(text, sizeof text, ", gap radius %.1f around (%.1f, %.1f, %.1f)",
                    metrics.empty_radius, tenths(centre.x()), tenths(centre.y()),
                    tenths(centre.z()));
      std::cout << text;
    }
    std::cout << "\n";
  }
  for (const std::string& warning : diagnostics.warnings)
    std::cout << "warning: " << warning << "\n";
}
