#include "run.h"

#include "arguments.h"
#include "average_spacing.h"
#include "budget.h"
#include "graph_estimate.h"
#include "output_file.h"
#include "report.h"

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/topological_boundary.h>
#include <holes3d/io.h>

#include <chrono>
#include <iostream>
#include <optional>
#include <string>

#include <unistd.h>

namespace holes3d::cli {

namespace {

using Clock = std::chrono::steady_clock;

// Times consecutive stages into the report, and prints their names for a person watching a
// long run; silent when stderr is a file or a pipe.
class Stages
{
public:
  Stages(Run_report& report, bool quiet)
      : report_(report), verbose_(!quiet && ::isatty(STDERR_FILENO)), start_(Clock::now()),
        stage_start_(start_)
  {
  }
  void begin(const std::string& name, const std::string& description)
  {
    if (verbose_)
      std::cerr << "holes3d: " << description << "..." << std::endl;
    name_ = name;
    stage_start_ = Clock::now();
  }
  void end() { report_.seconds.emplace_back(name_, seconds_since(stage_start_)); }
  void finish() { report_.seconds.emplace_back("total", seconds_since(start_)); }

private:
  static double seconds_since(Clock::time_point start)
  {
    return std::chrono::duration<double>(Clock::now() - start).count();
  }

  Run_report& report_;
  bool verbose_;
  Clock::time_point start_, stage_start_;
  std::string name_;
};

} // namespace

void run(const Run_options& options)
{
  const Execution execution = options.threads == 1 ? Execution::sequential : Execution::parallel;
  Run_report report;
  report.cycles = options.command == Command::cycles;
  report.cloud = options.cloud;
  report.out = options.out;
  Stages stages(report, options.quiet);

  // Before any work: a cycles run that cannot write its result should fail at once.
  std::optional<Output_file> out;
  if (report.cycles)
    out.emplace(options.out);

  stages.begin("read", "reading " + options.cloud);
  const Point_coordinates points = read_points(options.cloud);
  if (points.size() < 3)
    throw Input_error(options.cloud, "only " + std::to_string(points.size()) +
                                         (points.size() == 1 ? " point" : " points") +
                                         "; at least 3 are needed");
  stages.end();

  stages.begin("estimate", "checking the size of the graph");
  const double default_factor = Neighborhood_options().epsilon_factor;
  const auto default_radius = [&] { return default_factor * average_spacing(points, execution); };
  const double radius = options.radius > 0 ? options.radius : default_radius();
  if (!(radius > 0))
    throw Input_error(options.cloud, "the average spacing is 0 (each point coincides with its 6 "
                                     "nearest neighbours); pass --radius");
  const Graph_sampler sampler(points, options.k, radius, execution);
  check_budget(sampler, static_cast<double>(points.size()), radius, options.radius == 0, options.k,
               default_budget(), default_radius);
  stages.end();

  stages.begin("neighborhood", "building the neighbourhood graph");
  Neighborhood_options neighborhood_options;
  neighborhood_options.k = options.k;
  neighborhood_options.epsilon = options.radius;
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
  report.radius_factor = default_factor;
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
