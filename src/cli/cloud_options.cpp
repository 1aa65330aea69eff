#include "cloud_options.h"

#include "arguments.h"
#include "budget.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <optional>

namespace holes3d::cli {

void add_cloud_options(CLI::App& command, Cloud_arguments& arguments)
{
  command.add_option("CLOUD", arguments.cloud, "Point cloud: .ply (ascii or binary), .xyz, .off")
      ->required()
      ->type_name("FILE");
  command
      .add_option(
          "-r,--radius", arguments.radius,
          "Rips radius epsilon, in the cloud's units (default: 2.5 x the average "
          "spacing, CGAL's compute_average_spacing over 6 neighbours). Refused when the graph "
          "would not fit in the memory budget (--max-memory) or would not be local (over 1000 "
          "points per neighbourhood)")
      ->type_name("R");
  command
      .add_option("-k,--k", arguments.k,
                  "Neighbours per point added to the radius neighbourhood (default: " +
                      std::to_string(Neighborhood_options().k) + ")")
      ->type_name("K");
  command
      .add_option("-t,--threads", arguments.threads,
                  "Worker threads; 1 runs sequentially (default: all cores). Results do not "
                  "depend on it")
      ->type_name("N");
  command
      .add_option("--max-memory", arguments.max_memory,
                  "Memory budget in bytes, suffix k, M, G or T allowed (decimal): a radius or k "
                  "whose estimated graph and complex exceed it is refused before any work, with "
                  "a radius that fits (default: half the physical memory)")
      ->type_name("BYTES");
  command.add_flag("-q,--quiet", arguments.quiet, "No summary on stderr (the JSON line stays)");
}

Cloud_options parse_cloud_arguments(const Cloud_arguments& arguments)
{
  Cloud_options options;
  options.cloud = arguments.cloud;
  options.quiet = arguments.quiet;
  if (!arguments.k.empty())
    options.neighborhood.k = parse_positive_integer("--k", arguments.k);
  if (!arguments.radius.empty())
    options.neighborhood.epsilon = parse_positive_number("--radius", arguments.radius);
  if (!arguments.threads.empty())
    options.threads = parse_positive_integer("--threads", arguments.threads);
  if (!arguments.max_memory.empty())
    set_max_memory(parse_byte_count("--max-memory", arguments.max_memory));
  return options;
}

#ifdef CGAL_LINKED_WITH_TBB
struct Thread_limit::Control
{
  explicit Control(std::size_t threads)
      : control(tbb::global_control::max_allowed_parallelism, threads)
  {
  }
  tbb::global_control control;
};

Thread_limit::Thread_limit(std::size_t threads)
{
  if (threads > 0)
    control_ = std::make_unique<Control>(threads);
}

std::size_t Thread_limit::active(Execution execution)
{
  if (execution == Execution::parallel)
    return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
  return 1;
}
#else
struct Thread_limit::Control
{
};

Thread_limit::Thread_limit(std::size_t) {}

std::size_t Thread_limit::active(Execution)
{
  return 1;
}
#endif

Thread_limit::~Thread_limit() = default;

} // namespace holes3d::cli
