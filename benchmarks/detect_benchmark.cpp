// holes3d detect on a plane with holes, end to end without file reading, and the thesis'
// comparison of loop extraction seeded by the minimal 1-cycles against unseeded (Fig. 3-14).
//
//   detect_benchmark --points N [--method combined|feature|topological] [--k K] [--threads T]
//   detect_benchmark --points N --compare-seeding
//
// Prints one line of key=value pairs. Peak memory is the resident high-water mark of the
// measured part (reset once the cloud is generated).
#include <holes3d/core/detection.h>
#include <holes3d/core/loop_extraction.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/topological_boundary.h>

#include "benchmark_support.h"

#include <tbb/global_control.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace {

using holes3d::benchmark::Clock;
using holes3d::benchmark::seconds_since;

int run_detect(const holes3d::Point_coordinates& points, holes3d::Detection_method method,
               std::size_t k, holes3d::Execution execution)
{
  holes3d::Detection_options options;
  options.method = method;
  if (k > 0)
    options.neighborhood.k = k;
  holes3d::benchmark::reset_peak_memory();
  const auto start = Clock::now();
  const holes3d::Detection detection =
      holes3d::detect_holes_in_coordinates(points, options, nullptr, execution);
  const double total = seconds_since(start);
  std::size_t outer = 0;
  for (const holes3d::Detected_loop& hole : detection.loops)
    outer += hole.type == holes3d::Loop_type::outer;
  std::printf(
      "detect method=%s k=%zu points=%zu loops=%zu outer=%zu boundary_points=%zu searches=%zu",
      holes3d::to_string(method), detection.diagnostics.scale.k, points.size(),
      detection.loops.size(), outer, detection.per_point.boundary_points.size(),
      detection.diagnostics.searches);
  for (const auto& [stage, seconds] : detection.diagnostics.seconds)
    std::printf(" %s_s=%.3f", stage.c_str(), seconds);
  std::printf(" total_s=%.3f peak_mb=%.0f\n", total, holes3d::benchmark::peak_memory_mb());
  return 0;
}

/// Both extractions on the same boundary graph: from every vertex (the thesis' unseeded
/// baseline) and from the vertices of the minimal 1-cycles only.
int compare_seeding(const holes3d::Point_coordinates& points, holes3d::Execution execution)
{
  const holes3d::Detection_options options;
  const holes3d::Neighborhood nb =
      holes3d::build_neighborhood(points, options.neighborhood, execution);
  const holes3d::Normal_vectors normals = holes3d::estimate_normals(points, nb.graph, execution);
  const auto criteria =
      holes3d::compute_boundary_criteria(points, nb.graph, normals, options.criteria, execution);
  const auto classification = holes3d::select_boundary_candidates(criteria, options.threshold);
  const holes3d::Boundary_graph graph =
      holes3d::build_boundary_graph(points, criteria, classification, nb.scale.epsilon);
  const holes3d::Rips_complex_2 complex =
      holes3d::build_rips_complex_2(points, nb.graph, nb.scale.epsilon, execution);
  const holes3d::Persistence persistence =
      holes3d::compute_persistence(complex, holes3d::Reduction::optimised, execution);
  std::vector<holes3d::Point_id> seeds;
  for (const holes3d::Topological_boundary& cycle :
       holes3d::extract_topological_boundaries(points, complex, persistence, execution))
    for (holes3d::Point_id p : cycle.minimal)
      if (graph.degree(p) > 0)
        seeds.push_back(p);

  auto start = Clock::now();
  const holes3d::Loop_extraction unseeded = holes3d::extract_loops(graph);
  const double t_unseeded = seconds_since(start);
  start = Clock::now();
  const holes3d::Loop_extraction seeded = holes3d::extract_loops(graph, seeds);
  const double t_seeded = seconds_since(start);
  std::printf("seeding points=%zu graph_edges=%zu beta1=%zu seeds=%zu unseeded_searches=%zu "
              "unseeded_loops=%zu unseeded_s=%.4f seeded_searches=%zu seeded_loops=%zu "
              "seeded_s=%.4f ratio=%.1f\n",
              points.size(), graph.edges().size(), persistence.betti_1, seeds.size(),
              unseeded.searches, unseeded.loops.size(), t_unseeded, seeded.searches,
              seeded.loops.size(), t_seeded, t_seeded > 0 ? t_unseeded / t_seeded : 0.0);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t n = 20000;
  std::string method = "combined";
  int threads = 0;
  std::size_t k = 0;
  bool seeding = false;
  for (int i = 1; i < argc; ++i) {
    const std::string option = argv[i];
    if (option == "--compare-seeding")
      seeding = true;
    else if (i + 1 < argc && option == "--points")
      n = std::strtoull(argv[++i], nullptr, 10);
    else if (i + 1 < argc && option == "--method")
      method = argv[++i];
    else if (i + 1 < argc && option == "--k")
      k = std::strtoull(argv[++i], nullptr, 10);
    else if (i + 1 < argc && option == "--threads")
      threads = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "detect_benchmark: unknown option '%s'\n", option.c_str());
      return 2;
    }
  }
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  threads);
  const holes3d::Execution execution =
      threads == 1 ? holes3d::Execution::sequential : holes3d::Execution::parallel;
  const holes3d::Point_coordinates points = holes3d::benchmark::plane(n);
  if (seeding)
    return compare_seeding(points, execution);
  if (method == "combined")
    return run_detect(points, holes3d::Detection_method::combined, k, execution);
  if (method == "feature")
    return run_detect(points, holes3d::Detection_method::feature, k, execution);
  if (method == "topological")
    return run_detect(points, holes3d::Detection_method::topological, k, execution);
  std::fprintf(stderr, "detect_benchmark: unknown method '%s'\n", method.c_str());
  return 2;
}
