#include "run.h"

#include "arguments.h"
#include "average_spacing.h"
#include "budget.h"
#include "graph_estimate.h"
#include "output_file.h"

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/topological_boundary.h>
#include <holes3d/io.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <unistd.h>

namespace holes3d::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Stage lines for a person watching a long run; silent when stderr is a file or pipe.
class Progress
{
public:
  explicit Progress(bool quiet) : enabled_(!quiet && ::isatty(STDERR_FILENO)) {}
  void stage(const std::string& text) const
  {
    if (enabled_)
      std::cerr << "holes3d: " << text << "..." << std::endl;
  }

private:
  bool enabled_;
};

std::string fixed(double value, int digits)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string general(double value)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

} // namespace

void run(const Run_options& options)
{
  const Clock::time_point start = Clock::now();
  const Execution execution = options.threads == 1 ? Execution::sequential : Execution::parallel;
  const Progress progress(options.quiet);
  const bool cycles = options.command == Command::cycles;

  // Before any work: a cycles run that cannot write its result should fail at once.
  std::optional<Output_file> out;
  if (cycles)
    out.emplace(options.out);

  progress.stage("reading " + options.cloud);
  Clock::time_point stage = Clock::now();
  const Point_coordinates points = read_points(options.cloud);
  if (points.size() < 3)
    throw Input_error(options.cloud, "only " + std::to_string(points.size()) +
                                         (points.size() == 1 ? " point" : " points") +
                                         "; at least 3 are needed");
  const double read_seconds = seconds_since(stage);

  progress.stage("checking the size of the graph");
  stage = Clock::now();
  const double default_factor = Neighborhood_options().epsilon_factor;
  const auto default_radius = [&] { return default_factor * average_spacing(points, execution); };
  const double radius = options.radius > 0 ? options.radius : default_radius();
  if (!(radius > 0))
    throw Input_error(options.cloud, "the average spacing is 0 (each point coincides with its 6 "
                                     "nearest neighbours); pass --radius");
  const Graph_sampler sampler(points, options.k, radius, execution);
  check_budget(sampler, static_cast<double>(points.size()), radius, options.radius == 0, options.k,
               default_budget(), default_radius);
  const double estimate_seconds = seconds_since(stage);

  progress.stage("building the neighbourhood graph");
  stage = Clock::now();
  Neighborhood_options neighborhood_options;
  neighborhood_options.k = options.k;
  neighborhood_options.epsilon = options.radius;
  const Neighborhood neighborhood = build_neighborhood(points, neighborhood_options, execution);
  const double neighborhood_seconds = seconds_since(stage);

  progress.stage("building the Rips complex");
  stage = Clock::now();
  const Rips_complex_2 complex =
      build_rips_complex_2(points, neighborhood.graph, neighborhood.scale.epsilon, execution);
  const double rips_seconds = seconds_since(stage);

  progress.stage("computing persistence");
  stage = Clock::now();
  const Persistence persistence = compute_persistence(complex, Reduction::optimised, execution);
  const double persistence_seconds = seconds_since(stage);

  std::size_t written = 0, not_holes = 0;
  double boundary_seconds = 0;
  if (cycles) {
    progress.stage("extracting the minimal cycles");
    stage = Clock::now();
    const std::vector<Topological_boundary> boundaries =
        extract_topological_boundaries(points, complex, persistence, execution);
    std::string text;
    for (const Topological_boundary& boundary : boundaries) {
      if (!boundary.is_hole || boundary.minimal.empty()) {
        ++not_holes;
        continue;
      }
      // The class is not decided at this stage: "unknown" until the classification runs.
      text += "unknown";
      for (Point_id p : boundary.minimal)
        text += " " + std::to_string(p);
      text += "\n";
      ++written;
    }
    out->commit(text);
    boundary_seconds = seconds_since(stage);
  }
  const double total_seconds = seconds_since(start);

  const Neighborhood_scale& scale = neighborhood.scale;
  if (!options.quiet) {
    std::ostringstream summary;
    summary << "holes3d " << (cycles ? "cycles" : "betti") << ": " << options.cloud << "\n"
            << "  points            " << points.size() << "\n"
            << "  spacing           " << general(scale.average_spacing)
            << " (mean distance to the 6 nearest neighbours)\n"
            << "  radius            " << general(scale.epsilon)
            << (options.radius > 0 ? " (--radius)" : " (" + general(default_factor) + " x spacing)")
            << "\n"
            << "  k                 " << scale.k << "\n"
            << "  graph edges       " << neighborhood.graph.number_of_edges() << "\n"
            << "  edges             " << complex.number_of_edges() << "\n"
            << "  triangles         " << persistence.number_of_triangles << "\n"
            << "  beta0             " << persistence.betti_0 << "\n"
            << "  beta1             " << persistence.betti_1 << "\n"
            << "  essential edges   " << persistence.essential_edges.size() << "\n";
    if (cycles)
      summary << "  cycles written    " << written << " to " << options.out << "\n"
              << "  not holes         " << not_holes << " (loop interior full of data)\n";
    summary << "  time              read " << fixed(read_seconds, 3) << " s, size estimate "
            << fixed(estimate_seconds, 3) << " s, neighborhood " << fixed(neighborhood_seconds, 3)
            << " s, rips " << fixed(rips_seconds, 3) << " s, persistence "
            << fixed(persistence_seconds, 3) << " s";
    if (cycles)
      summary << ", boundaries " << fixed(boundary_seconds, 3) << " s";
    summary << ", total " << fixed(total_seconds, 3) << " s\n";
    std::cerr << summary.str() << std::flush;
  }

  nlohmann::ordered_json json;
  json["command"] = cycles ? "cycles" : "betti";
  json["cloud"] = options.cloud;
  json["points"] = points.size();
  json["spacing"] = scale.average_spacing;
  json["radius"] = scale.epsilon;
  json["k"] = scale.k;
  json["graph_edges"] = neighborhood.graph.number_of_edges();
  json["edges"] = complex.number_of_edges();
  json["triangles"] = persistence.number_of_triangles;
  json["beta0"] = persistence.betti_0;
  json["beta1"] = persistence.betti_1;
  nlohmann::ordered_json essential = nlohmann::ordered_json::array();
  for (Edge_id e : persistence.essential_edges) {
    const Rips_edge& edge = complex.edges()[e];
    essential.push_back({edge.u, edge.v});
  }
  json["essential_edges"] = std::move(essential);
  if (cycles) {
    json["out"] = options.out;
    json["cycles"] = written;
    json["not_holes"] = not_holes;
  }
  nlohmann::ordered_json seconds;
  seconds["read"] = read_seconds;
  seconds["estimate"] = estimate_seconds;
  seconds["neighborhood"] = neighborhood_seconds;
  seconds["rips"] = rips_seconds;
  seconds["persistence"] = persistence_seconds;
  if (cycles)
    seconds["boundaries"] = boundary_seconds;
  seconds["total"] = total_seconds;
  json["seconds"] = std::move(seconds);
  // File names need not be UTF-8: replace what JSON cannot carry instead of throwing.
  std::cout << json.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace)
            << std::endl;
}

} // namespace holes3d::cli
