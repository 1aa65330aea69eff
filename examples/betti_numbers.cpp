// Betti numbers and minimal 1-cycles of a scan read into a CGAL::Point_set_3.
//
//   betti_numbers CLOUD.ply
//
// Prints betti_0, betti_1 and, per essential 1-cycle, whether it surrounds a hole and its length in
// points. The point set needs no named parameters: its point map is found by itself.
#include <holes3d/compute_topology.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_set = CGAL::Point_set_3<Kernel::Point_3>;

int main(int argc, char** argv)
{
  if (argc != 2) {
    std::cerr << "usage: betti_numbers CLOUD.ply\n";
    return 2;
  }
  Point_set points;
  if (!CGAL::IO::read_point_set(argv[1], points) || points.empty()) {
    std::cerr << "betti_numbers: cannot read points from " << argv[1] << "\n";
    return 2;
  }
  const holes3d::Topology topology =
      holes3d::compute_topology<CGAL::Parallel_if_available_tag>(points);
  std::cout << "points " << points.size() << "\n"
            << "betti_0 " << topology.persistence.betti_0 << "\n"
            << "betti_1 " << topology.persistence.betti_1 << "\n";
  for (const holes3d::Topological_boundary& boundary : topology.boundaries)
    std::cout << "cycle " << (boundary.is_hole ? "hole" : "not-a-hole") << " of "
              << boundary.minimal.size() << " points\n";
}
