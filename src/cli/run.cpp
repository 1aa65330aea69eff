#include "run.h"

#include "cloud_input.h"
#include "output_file.h"
#include "report.h"
#include "stages.h"

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/topological_boundary.h>

#include <iostream>
#include <optional>
#include <string>

namespace holes3d::cli {

void run(const Run_options& options)
{
  const Execution execution = options.threads == 1 ? Execution::sequential : Execution::parallel;
  Run_report report;
  report.cycles = options.command == Command::cycles;
  report.cloud = options.cloud;
  report.out = options.out;
  Stages stages(report.seconds, options.quiet);

  // Before any work: a cycles run that cannot write its result should fail at once.
  std::optional<Output_file> out;
  if (report.cycles)
    out.emplace(options.out);

  stages.begin("read", "reading " + options.cloud);
  const Point_coordinates points = read_cloud(options.cloud);
  stages.end();

  Neighborhood_options neighborhood_options;
  neighborhood_options.k = options.k;
  neighborhood_options.epsilon = options.radius;
  stages.begin("estimate", "checking the size of the graph");
  check_graph_size(points, options.cloud, neighborhood_options, execution);
  stages.end();

  stages.begin("neighborhood", "building the neighbourhood graph");
  const Neighborhood neighborhood = build_neighborhood(points, neighborhood_options, execution);
  stages.end();

  stages.begin("rips", "building the Rips complex");
  const Rips_complex_2 complex =
      build_rips_complex_2(points, neighborhood.graph, neighborhood.scale.epsilon, execution);
  stages.end();

  stages.begin("persistence", "computing persistence");
  const Persistence persistence = compute_persistence(complex, Reduction::optimised, execution);
  stages.end();

  if (report.cycles) {
    stages.begin("boundaries", "extracting the minimal cycles");
    std::string text;
    for (const Topological_boundary& boundary :
         extract_topological_boundaries(points, complex, persistence, execution)) {
      if (!boundary.is_hole || boundary.minimal.empty()) {
        ++report.not_holes;
        continue;
      }
      // The class is not decided at this stage: "unknown" until the classification runs.
      text += "unknown";
      for (Point_id p : boundary.minimal)
        text += " " + std::to_string(p);
      text += "\n";
      ++report.cycles_written;
    }
    out->commit(text);
    stages.end();
  }
  stages.finish();

  report.points = points.size();
  report.spacing = neighborhood.scale.average_spacing;
  report.radius = neighborhood.scale.epsilon;
  report.default_radius = options.radius == 0;
  report.radius_factor = neighborhood_options.epsilon_factor;
  report.k = neighborhood.scale.k;
  report.graph_edges = neighborhood.graph.number_of_edges();
  report.edges = complex.number_of_edges();
  report.triangles = persistence.number_of_triangles;
  report.beta0 = persistence.betti_0;
  report.beta1 = persistence.betti_1;
  for (Edge_id e : persistence.essential_edges)
    report.essential_edges.push_back({complex.edges()[e].u, complex.edges()[e].v});
  if (!options.quiet)
    std::cerr << summary_text(report) << std::flush;
  std::cout << json_line(report) << std::endl;
}

} // namespace holes3d::cli
