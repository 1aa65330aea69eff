// Must not compile: build_neighborhood uses no normals, so a normal_map would be ignored.
#include <holes3d/build_neighborhood.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/property_map.h>

#include <utility>
#include <vector>

int main()
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Oriented_point = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  const std::vector<Oriented_point> points;
  return static_cast<int>(
      holes3d::build_neighborhood(
          points, holes3d::parameters::point_map(CGAL::First_of_pair_property_map<Oriented_point>())
                      .normal_map(CGAL::Second_of_pair_property_map<Oriented_point>()))
          .scale.k);
}
