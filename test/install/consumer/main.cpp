// An outside project, written against the README: the installed package found with
// find_package(holes3d), a CGAL::Point_set_3, detect_holes with named parameters, a hole's
// centre in the user's kernel, and the installed reader (holes3d::io).
#include <holes3d/detect_holes.h>
#include <holes3d/io/read_point_cloud.h>
#include <holes3d/loop_geometry.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>

#include <cmath>
#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

int main()
{
  // A 40 x 40 grid with a round hole of radius 6 at (20, 20).
  CGAL::Point_set_3<Kernel::Point_3> points;
  for (int i = 0; i <= 40; ++i)
    for (int j = 0; j <= 40; ++j)
      if (std::hypot(i - 20.0, j - 20.0) > 6)
        points.insert(Kernel::Point_3(i + 0.1 * std::sin(7.0 * j), j + 0.1 * std::cos(5.0 * i), 0));
  const holes3d::Detection detection = holes3d::detect_holes<CGAL::Parallel_if_available_tag>(
      points, holes3d::parameters::number_of_neighbors(24));
  std::size_t holes = 0, outer = 0;
  for (const holes3d::Detected_loop& loop : detection.loops) {
    if (!loop.is_hole()) {
      ++outer;
      continue;
    }
    ++holes;
    const Kernel::Point_3 centre = holes3d::loop_centre<Kernel>(loop);
    std::cout << "centre near (20, 20): "
              << (std::hypot(centre.x() - 20, centre.y() - 20) < 1 ? "yes" : "no") << "\n";
  }
  try {
    holes3d::read_point_cloud("/nonexistent.ply");
  } catch (const holes3d::Input_error& error) {
    std::cout << "reader: " << error.detail() << "\n";
  }
  std::cout << "betti_0=" << *detection.diagnostics.betti_0
            << " betti_1=" << *detection.diagnostics.betti_1 << " holes=" << holes
            << " outer=" << outer << "\n";
}
