// Holes of points given with their normals, as a std::vector of (point, normal) pairs in a
// Simple_cartesian kernel: the property maps say where each is.
//
//   detect_holes_with_normals
//
// The cloud is an open pipe sampled with its exact normals: its two ends are physical holes
// (their rims are orthogonal to the opening's plane), and the given normals are used instead of
// estimated ones.
#include <holes3d/detect_holes.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <iostream>
#include <utility>
#include <vector>

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Oriented_point = std::pair<Point, Vector>;

int main()
{
  // Rings of 48 points, 1 apart, around the z axis; alternate rings turned by half a step.
  const double pi = 3.14159265358979323846, radius = 48 / (2 * pi);
  std::vector<Oriented_point> pipe;
  for (int ring = 0; ring < 30; ++ring)
    for (int i = 0; i < 48; ++i) {
      const double angle = 2 * pi * (i + 0.5 * (ring % 2)) / 48;
      const Vector normal(std::cos(angle), std::sin(angle), 0);
      pipe.emplace_back(Point(radius * normal.x(), radius * normal.y(), ring), normal);
    }

  const holes3d::Detection detection = holes3d::detect_holes(
      pipe, holes3d::parameters::point_map(CGAL::First_of_pair_property_map<Oriented_point>())
                .normal_map(CGAL::Second_of_pair_property_map<Oriented_point>()));

  std::cout << "points " << pipe.size() << "\n"
            << "normals " << (detection.user_normals ? "given" : "estimated") << "\n";
  for (const holes3d::Detected_loop& loop : detection.loops) {
    const holes3d::Hole_classification& c = loop.classification;
    double z = 0;
    for (holes3d::Point_id p : loop.boundary().vertices)
      z += pipe[p].first.z() / double(loop.boundary().vertices.size());
    std::cout << holes3d::to_string(loop.type) << " at z = " << std::lround(z) << ": "
              << loop.boundary().vertices.size() << " points, orthogonal chain of "
              << c.orthogonal.length << " (" << std::lround(100 * c.orthogonal_fraction) << " %)\n";
  }
}
