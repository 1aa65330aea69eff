// The generic entry point with CGAL containers, property maps and two kernels.
#include <holes3d/compute_topology.h>

#include "support/clouds.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>

#include <catch2/catch.hpp>

#include <utility>
#include <vector>

using namespace holes3d;

namespace {

Point_coordinates plane_with_two_holes()
{
  return test::plane_with_holes(40, 1.0, {{12, 12, 5}, {28, 26, 4}}, 3);
}

void check_two_holes(const Topology& topology, std::size_t n)
{
  CHECK(topology.neighborhood.graph.number_of_points() == n);
  CHECK(topology.persistence.betti_0 == 1);
  CHECK(topology.persistence.betti_1 == 2);
  CHECK(topology.boundaries.size() == 2);
  CHECK(topology.neighborhood.scale.k == Neighborhood_options().k);
  CHECK(topology.neighborhood.scale.epsilon ==
        Approx(2.5 * topology.neighborhood.scale.average_spacing));
}

} // namespace

TEST_CASE("compute_topology: CGAL::Point_set_3 needs no parameters", "[pipeline][topology]")
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const Point_coordinates cloud = plane_with_two_holes();
  CGAL::Point_set_3<Kernel::Point_3> points;
  for (const auto& p : cloud)
    points.insert(Kernel::Point_3(p[0], p[1], p[2]));
  const Topology sequential = compute_topology(points);
  check_two_holes(sequential, cloud.size());

  const Topology parallel = compute_topology<CGAL::Parallel_if_available_tag>(points);
  CHECK(parallel.persistence.essential_edges == sequential.persistence.essential_edges);
  CHECK(parallel.persistence.forest_edges == sequential.persistence.forest_edges);
  REQUIRE(parallel.boundaries.size() == sequential.boundaries.size());
  for (std::size_t i = 0; i < parallel.boundaries.size(); ++i)
    CHECK(parallel.boundaries[i].minimal == sequential.boundaries[i].minimal);
}

TEST_CASE("compute_topology: vector of pairs through a point map, another kernel",
          "[pipeline][topology]")
{
  using Kernel = CGAL::Simple_cartesian<double>;
  using Point_with_normal = std::pair<Kernel::Point_3, Kernel::Vector_3>;
  const Point_coordinates cloud = plane_with_two_holes();
  std::vector<Point_with_normal> points;
  for (const auto& p : cloud)
    points.emplace_back(Kernel::Point_3(p[0], p[1], p[2]), Kernel::Vector_3(0, 0, 1));
  Detection_options options;
  options.reduction = Reduction::plain;
  const Topology topology = compute_topology(
      points, holes3d::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                  .detection_options(options));
  check_two_holes(topology, cloud.size());

  // The same points as a plain vector of Epick points give the same essential edges.
  using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Epick::Point_3> plain;
  for (const auto& p : cloud)
    plain.emplace_back(p[0], p[1], p[2]);
  CHECK(compute_topology(plain).persistence.essential_edges ==
        topology.persistence.essential_edges);
}

TEST_CASE("compute_topology: an explicit radius and k are used as given", "[pipeline][topology]")
{
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<Kernel::Point_3> points;
  for (const auto& p : test::circle(120, 10.0))
    points.emplace_back(p[0], p[1], p[2]);
  const Topology topology =
      compute_topology(points, holes3d::parameters::neighbor_radius(1.5).number_of_neighbors(4));
  CHECK(topology.neighborhood.scale.epsilon == 1.5);
  CHECK(topology.neighborhood.scale.k == 4);
  CHECK(topology.persistence.betti_0 == 1);
  CHECK(topology.persistence.betti_1 == 1);
  for (const Rips_edge& e : topology.complex.edges())
    CHECK(e.length <= 1.5);
}
