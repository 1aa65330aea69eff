// Must not compile: holes3d takes no geom_traits (see detect_holes.h).
#include <holes3d/detect_holes.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <vector>

int main()
{
  using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
  const std::vector<Kernel::Point_3> points;
  return static_cast<int>(
      holes3d::detect_holes(points, holes3d::parameters::geom_traits(Kernel())).loops.size());
}
