// Betti numbers at eps = 2.5 s on a plane with holes: holes3d's stages, and GUDHI's Rips +
// persistence (plain, or after edge collapse) on the same points and radius.
//
//   betti_benchmark --points N --tool holes3d|gudhi|gudhi-collapse [--threads T]
//                   [--order grid|shuffled]
//
// Prints one line `tool=... points=... key=value ...`. Peak memory is the resident high-water
// mark of the measured part alone: the peak is reset (/proc/self/clear_refs) once the input is
// ready, so generating the cloud, and for GUDHI computing its edge list, is not counted.
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/spatial_order.h>

#include "benchmark_support.h"
#include "support/clouds.h"

#ifdef HOLES3D_BENCHMARK_WITH_GUDHI
#include <gudhi/Flag_complex_edge_collapser.h>
#include <gudhi/Persistent_cohomology.h>
#include <gudhi/Simplex_tree.h>
#endif

#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <tuple>

namespace {

using holes3d::benchmark::Clock;
using holes3d::benchmark::peak_memory_mb;
using holes3d::benchmark::plane;
using holes3d::benchmark::reset_peak_memory;
using holes3d::benchmark::seconds_since;

// Scans arrive in no particular order: a seeded Fisher-Yates shuffle.
void shuffle(holes3d::Point_coordinates& points)
{
  holes3d::test::Random random(7);
  for (std::size_t i = points.size(); i > 1; --i)
    std::swap(points[i - 1], points[random.next() % i]);
}

int run_holes3d(const holes3d::Point_coordinates& points, holes3d::Execution execution)
{
  reset_peak_memory();
  const auto start = Clock::now();
  // As `holes3d betti`: the stages run on the points in Hilbert order.
  const holes3d::Point_coordinates arranged =
      holes3d::Spatial_order(points, execution).arrange(points);
  const double t_order = seconds_since(start);
  auto t = Clock::now();
  const holes3d::Neighborhood nb =
      holes3d::build_neighborhood(arranged, {}, execution, holes3d::Point_order::spatial);
  const double t_neighborhood = seconds_since(t);
  t = Clock::now();
  const holes3d::Rips_complex_2 rips =
      holes3d::build_rips_complex_2(arranged, nb.graph, nb.scale.epsilon, execution);
  const double t_rips = seconds_since(t);
  t = Clock::now();
  const holes3d::Persistence pers =
      holes3d::compute_persistence(rips, holes3d::Reduction::optimised, execution);
  const double t_persistence = seconds_since(t);
  std::printf("tool=holes3d points=%zu radius=%.6g edges=%zu triangles=%zu beta0=%zu beta1=%zu "
              "order_s=%.3f neighborhood_s=%.3f rips_s=%.3f persistence_s=%.3f total_s=%.3f "
              "peak_mb=%.0f\n",
              points.size(), nb.scale.epsilon, rips.number_of_edges(), pers.number_of_triangles,
              pers.betti_0, pers.betti_1, t_order, t_neighborhood, t_rips, t_persistence,
              seconds_since(start), peak_memory_mb());
  return 0;
}

#ifdef HOLES3D_BENCHMARK_WITH_GUDHI
struct Gudhi_options : Gudhi::Simplex_tree_options_fast_persistence
{
};

int run_gudhi(const holes3d::Point_coordinates& points, bool collapse)
{
  // The same edges as ours: every pair within eps, found with our neighbourhood search
  // (not timed; GUDHI's own Rips_complex compares all pairs, hopeless at this size).
  std::vector<std::tuple<int, int, double>> edges;
  double epsilon = 0;
  {
    const holes3d::Neighborhood nb = holes3d::build_neighborhood(points, {});
    epsilon = nb.scale.epsilon;
    const holes3d::Rips_complex_2 rips = holes3d::build_rips_complex_2(points, nb.graph, epsilon);
    edges.reserve(rips.number_of_edges());
    for (const holes3d::Rips_edge& e : rips.edges())
      edges.emplace_back(static_cast<int>(e.u), static_cast<int>(e.v), e.length);
  }
  reset_peak_memory();
  const auto start = Clock::now();
  std::size_t kept = edges.size();
  if (collapse) {
    auto collapsed = Gudhi::collapse::flag_complex_collapse_edges(edges);
    kept = collapsed.size();
    edges.assign(collapsed.begin(), collapsed.end());
  }
  const double t_collapse = seconds_since(start);
  auto t = Clock::now();
  Gudhi::Simplex_tree<Gudhi_options> tree;
  for (std::size_t v = 0; v < points.size(); ++v)
    tree.insert_simplex({static_cast<int>(v)}, 0.0);
  for (const auto& [u, v, length] : edges)
    tree.insert_simplex({u, v}, length);
  edges = {};
  tree.expansion(2);
  const double t_complex = seconds_since(t);
  t = Clock::now();
  Gudhi::persistent_cohomology::Persistent_cohomology<Gudhi::Simplex_tree<Gudhi_options>,
                                                      Gudhi::persistent_cohomology::Field_Zp>
      cohomology(tree);
  cohomology.init_coefficients(2);
  cohomology.compute_persistent_cohomology();
  const std::vector<int> betti = cohomology.betti_numbers();
  const double t_persistence = seconds_since(t);
  std::printf("tool=%s points=%zu radius=%.6g edges_kept=%zu simplices=%zu beta0=%d beta1=%d "
              "collapse_s=%.3f complex_s=%.3f persistence_s=%.3f total_s=%.3f peak_mb=%.0f\n",
              collapse ? "gudhi-collapse" : "gudhi", points.size(), epsilon, kept,
              static_cast<std::size_t>(tree.num_simplices()), betti.size() > 0 ? betti[0] : 0,
              betti.size() > 1 ? betti[1] : 0, t_collapse, t_complex, t_persistence,
              seconds_since(start), peak_memory_mb());
  return 0;
}
#endif

} // namespace

int main(int argc, char** argv)
{
  std::size_t n = 20000;
  std::string tool = "holes3d";
  int threads = 0;
  bool shuffled = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--points")
      n = std::strtoull(argv[i + 1], nullptr, 10);
    else if (option == "--tool")
      tool = argv[i + 1];
    else if (option == "--threads")
      threads = std::atoi(argv[i + 1]);
    else if (option == "--order")
      shuffled = std::string(argv[i + 1]) == "shuffled";
  }
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  threads);
  holes3d::Point_coordinates points = plane(n);
  if (shuffled)
    shuffle(points);
  if (tool == "holes3d")
    return run_holes3d(points, threads == 1 ? holes3d::Execution::sequential
                                            : holes3d::Execution::parallel);
#ifdef HOLES3D_BENCHMARK_WITH_GUDHI
  if (tool == "gudhi" || tool == "gudhi-collapse")
    return run_gudhi(points, tool == "gudhi-collapse");
#endif
  std::fprintf(stderr, "betti_benchmark: unknown or unavailable tool '%s'\n", tool.c_str());
  return 2;
}
