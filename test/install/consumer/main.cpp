// An outside project: Betti numbers of points on a circle through the installed package.
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>

#include <cmath>
#include <iostream>

int main()
{
  holes3d::Point_coordinates points;
  for (int i = 0; i < 100; ++i)
    points.push_back({std::cos(0.0628318530718 * i), std::sin(0.0628318530718 * i), 0.0});
  const holes3d::Neighborhood neighborhood = holes3d::build_neighborhood(points, {});
  const holes3d::Rips_complex_2 complex =
      holes3d::build_rips_complex_2(points, neighborhood.graph, neighborhood.scale.epsilon);
  const holes3d::Persistence persistence = holes3d::compute_persistence(complex);
  std::cout << "beta0=" << persistence.betti_0 << " beta1=" << persistence.betti_1 << "\n";
}
