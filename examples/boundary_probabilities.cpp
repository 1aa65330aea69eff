// The per-point boundary probability Pi, written by detect_holes into a property map of the
// point set and read back through it.
//
//   boundary_probabilities CLOUD.ply
//
// Prints how many points are boundary points (Pi >= the threshold) and, per hole, the mean Pi
// over its boundary, read through the map.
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
    std::cerr << "usage: boundary_probabilities CLOUD.ply\n";
    return 2;
  }
  Point_set points;
  if (!CGAL::IO::read_point_set(argv[1], points) || points.empty()) {
    std::cerr << "boundary_probabilities: cannot read points from " << argv[1] << "\n";
    return 2;
  }
  Point_set::Property_map<double> probability =
      points.add_property_map<double>("boundary_probability", 0.0).first;
  const holes3d::Detection detection =
      holes3d::detect_holes(points, holes3d::parameters::boundary_probability_map(probability));
  const double threshold = detection.options.threshold;

  std::size_t boundary_points = 0;
  for (Point_set::Index p : points)
    boundary_points += probability[p] >= threshold;
  std::cout << "points " << points.size() << "\n"
            << "boundary points (probability >= " << threshold << ") " << boundary_points << "\n";
  for (const holes3d::Detected_loop& loop : detection.loops) {
    double sum = 0;
    for (holes3d::Point_id id : loop.boundary().vertices)
      sum += probability[*(points.begin() + id)];
    char mean[32];
    std::snprintf(mean, sizeof mean, "%.2f", sum / double(loop.boundary().vertices.size()));
    std::cout << holes3d::to_string(loop.type) << ": mean probability " << mean << " over "
              << loop.boundary().vertices.size() << " points\n";
  }
}
