#include "topology_command.h"

#include "cloud_input.h"
#include "output_file.h"
#include "run_record.h"
#include "stage_display.h"

#include <holes3d/core/nearest_neighbors.h>
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/persistence.h>
#include <holes3d/core/rips_complex_2.h>
#include <holes3d/core/spatial_order.h>
#include <holes3d/core/topological_boundary.h>

#include <array>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

namespace holes3d::cli {

namespace {

/// What betti and cycles measured.
struct Topology_summary
{
  Neighborhood_scale scale;
  double radius_factor = 0;
  std::size_t graph_edges = 0;
  std::size_t edges = 0;
  std::size_t triangles = 0;
  std::size_t betti_0 = 0;
  std::size_t betti_1 = 0;
  /// The essential edges as (u, v), u < v, in essential-edge order.
  std::vector<std::array<Point_id, 2>> essential_edges;
  /// cycles only: the loops written, the classes that are not holes.
  std::optional<std::size_t> cycles_written;
  std::size_t not_holes = 0;
};

std::string format(const char* pattern, double value)
{
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

std::string summary_text(const Run_record& record, const Topology_summary& summary)
{
  std::ostringstream text;
  text << "holes3d " << record.command << ": " << record.cloud << "\n"
       << "  points            " << record.points << "\n"
       << "  spacing           " << format("%.6g", summary.scale.average_spacing)
       << " (CGAL average spacing over 6 neighbours)\n"
       << "  radius            " << format("%.6g", summary.scale.epsilon)
       << (record.default_radius ? " (" + format("%g", summary.radius_factor) + " x spacing)"
                                 : std::string(" (--radius)"))
       << "\n"
       << "  k                 " << summary.scale.k << "\n"
       << "  graph edges       " << summary.graph_edges << "\n"
       << "  edges             " << summary.edges << "\n"
       << "  triangles         " << summary.triangles << "\n"
       << "  betti_0           " << summary.betti_0 << "\n"
       << "  betti_1           " << summary.betti_1 << "\n"
       << "  essential edges   " << summary.essential_edges.size() << "\n";
  if (summary.cycles_written)
    text << "  cycles written    " << *summary.cycles_written << " to " << record.out << "\n"
         << "  not holes         " << summary.not_holes << " (loop interior full of data)\n";
  text << "  time              " << seconds_text(record.seconds) << "\n";
  return text.str();
}

std::string summary_json(const Run_record& record, const Topology_summary& summary)
{
  nlohmann::ordered_json json = run_json_head(record);
  json["spacing"] = summary.scale.average_spacing;
  json["radius"] = summary.scale.epsilon;
  json["k"] = summary.scale.k;
  json["graph_edges"] = summary.graph_edges;
  json["edges"] = summary.edges;
  json["triangles"] = summary.triangles;
  json["betti_0"] = summary.betti_0;
  json["betti_1"] = summary.betti_1;
  json["essential_edges"] = summary.essential_edges;
  if (summary.cycles_written) {
    json["cycles"] = *summary.cycles_written;
    json["not_holes"] = summary.not_holes;
  }
  json["seconds"] = seconds_json(record.seconds);
  return json_line(json);
}

/// The cycles file: "unknown i1 i2 ..." per minimal 1-cycle of a hole (the class is not
/// decided at this stage), in the file's ids.
std::string cycles_text(const std::vector<Topological_boundary>& boundaries,
                        const Spatial_order& order, Topology_summary& summary)
{
  std::string text;
  summary.cycles_written = 0;
  for (const Topological_boundary& boundary : boundaries) {
    if (!boundary.is_hole || boundary.minimal.empty()) {
      ++summary.not_holes;
      continue;
    }
    text += "unknown";
    for (Point_id p : boundary.minimal)
      text += " " + std::to_string(order.original(p));
    text += "\n";
    ++*summary.cycles_written;
  }
  return text;
}

} // namespace

CLI::App* add_betti_command(CLI::App& app, Topology_arguments& arguments)
{
  CLI::App* betti = app.add_subcommand(
      "betti", "Betti numbers betti_0 and betti_1 at radius epsilon, and the essential edges "
               "(one per independent 1-cycle)");
  add_cloud_options(*betti, arguments.cloud);
  betti->footer("JSON keys: command cloud points spacing radius k graph_edges edges triangles "
                "betti_0 betti_1\nessential_edges ([[u,v],...], 0-based point ids) seconds "
                "{read order nearest estimate neighborhood rips persistence total}.");
  return betti;
}

CLI::App* add_cycles_command(CLI::App& app, Topology_arguments& arguments)
{
  CLI::App* cycles = app.add_subcommand(
      "cycles", "As betti, and write one minimal 1-cycle per hole to --out, one per line: "
                "'unknown i1 i2 ...' (0-based point ids in loop order)");
  add_cloud_options(*cycles, arguments.cloud);
  cycles->add_option("-o,--out", arguments.out, "Cycles file, written atomically")
      ->required()
      ->type_name("FILE");
  cycles->footer("JSON: the betti keys, and out, cycles (lines written), not_holes (loops whose "
                 "interior is full of data:\nhandles or tunnels, not holes), seconds.boundaries.");
  return cycles;
}

void run_topology_command(const Topology_arguments& arguments, bool write_cycles)
{
  const Cloud_options options = parse_cloud_arguments(arguments.cloud);
  const Thread_limit threads(options.threads);
  const Execution execution = options.execution();
  Run_record record;
  record.command = write_cycles ? "cycles" : "betti";
  record.cloud = options.cloud;
  record.out = arguments.out;
  record.threads = Thread_limit::active(execution);
  record.default_radius = options.neighborhood.epsilon == 0;
  Topology_summary summary;
  summary.radius_factor = options.neighborhood.epsilon_factor;
  {
    Stage_clock clock(record.seconds, stage_display(options.quiet));
    // Before any work: a cycles run that cannot write its result fails at once.
    std::optional<Output_file> out;
    if (write_cycles)
      out.emplace(arguments.out);

    clock.start("read", 0);
    Point_coordinates points = read_cloud(options.cloud);
    record.points = points.size();
    // The stages run on the points in Hilbert order (as detect's); ids printed are the file's.
    clock.start("order", 0);
    const Spatial_order order(points, execution);
    points = order.arrange(points);
    Nearest_neighbors nearest =
        checked_nearest_neighbors(points, options.cloud, options.neighborhood, execution, clock);
    clock.start("neighborhood", 0.05);
    const Neighborhood neighborhood =
        build_neighborhood(std::move(nearest), options.neighborhood, execution);
    summary.scale = neighborhood.scale;
    summary.graph_edges = neighborhood.graph.number_of_edges();
    clock.start("rips", 0.4);
    const Rips_complex_2 complex =
        build_rips_complex_2(points, neighborhood.graph, neighborhood.scale.epsilon, execution);
    summary.edges = complex.number_of_edges();
    clock.start("persistence", 0.6);
    const Persistence persistence = compute_persistence(complex, Reduction::optimised, execution);
    summary.triangles = persistence.number_of_triangles;
    summary.betti_0 = persistence.betti_0;
    summary.betti_1 = persistence.betti_1;
    for (Edge_id e : persistence.essential_edges)
      summary.essential_edges.push_back(
          order.original_edge(complex.edges()[e].u, complex.edges()[e].v));
    if (write_cycles) {
      clock.start("boundaries", 0.8);
      out->commit(cycles_text(
          extract_topological_boundaries(points, complex, persistence, execution), order, summary));
    }
    clock.stop();
    record.seconds.emplace_back("total", clock.elapsed());
  }
  if (!options.quiet)
    std::cerr << summary_text(record, summary) << std::flush;
  std::cout << summary_json(record, summary) << std::endl;
}

} // namespace holes3d::cli
