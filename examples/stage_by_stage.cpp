// The method stage by stage, on any point range: the code the README quotes ("The stages one by
// one"), run on a CGAL::Point_set_3 (no parameters needed) and on a std::vector of (point,
// normal) pairs in another kernel (property maps say where each is).
//
//   stage_by_stage CLOUD.ply
//
// Prints, per range, the Betti numbers, the boundary candidates and the minimal 1-cycles.
#include <holes3d/holes3d.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <iostream>
#include <utility>
#include <vector>

template <class PointRange, class PointParameters, class NormalParameters>
void run_stages(const char* name, const PointRange& points, const PointParameters& point_np,
                const NormalParameters& normal_np)
{
  // [stages]
  holes3d::Neighborhood nb = holes3d::build_neighborhood(points, point_np); // s, eps, CSR graph
  std::vector<holes3d::Boundary_criteria> criteria =
      holes3d::estimate_boundary_probabilities(points, nb.graph, normal_np); // Pi per point
  holes3d::Boundary_candidates candidates = holes3d::select_boundary_candidates(criteria);
  holes3d::Rips_complex_2 rips =
      holes3d::build_rips_complex_2(points, nb.graph, nb.scale.epsilon, point_np);
  holes3d::Persistence pers = holes3d::compute_persistence(rips); // betti_0, betti_1, pairs
  std::vector<holes3d::Topological_boundary> cycles =
      holes3d::extract_topological_boundaries(points, rips, pers, point_np); // B_initial, B_min
  // [stages]
  std::cout << name << ": betti_0 " << pers.betti_0 << " betti_1 " << pers.betti_1 << ", "
            << candidates.ids.size() << " boundary candidates\n";
  for (const holes3d::Topological_boundary& cycle : cycles)
    std::cout << "  cycle " << (cycle.is_hole ? "hole" : "not-a-hole") << " of "
              << cycle.minimal.size() << " points\n";
}

int main(int argc, char** argv)
{
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  if (argc != 2) {
    std::cerr << "usage: stage_by_stage CLOUD.ply\n";
    return 2;
  }
  CGAL::Point_set_3<Epick::Point_3> point_set;
  if (!CGAL::IO::read_point_set(argv[1], point_set) || point_set.empty()) {
    std::cerr << "stage_by_stage: cannot read points from " << argv[1] << "\n";
    return 2;
  }
  run_stages("Point_set_3", point_set, holes3d::parameters::default_values(),
             holes3d::parameters::default_values());

  // The same points with upward normals, as pairs in Simple_cartesian.
  using Kernel = CGAL::Simple_cartesian<double>;
  using Oriented_point = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  std::vector<Oriented_point> pairs;
  for (const Epick::Point_3& p : point_set.points())
    pairs.emplace_back(Kernel::Point_3(p.x(), p.y(), p.z()), Kernel::Vector_3(0, 0, 1));
  const auto point_np =
      holes3d::parameters::point_map(CGAL::First_of_pair_property_map<Oriented_point>());
  run_stages("pairs", pairs, point_np,
             point_np.normal_map(CGAL::Second_of_pair_property_map<Oriented_point>()));
}
