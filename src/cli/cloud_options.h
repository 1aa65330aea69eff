// The options every command that reads a cloud shares (betti, cycles, detect): the cloud, the
// scale (radius, k), threads, memory budget, quiet; and how they are checked and applied.
#ifndef HOLES3D_CLI_CLOUD_OPTIONS_H
#define HOLES3D_CLI_CLOUD_OPTIONS_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/types.h>

#include <CLI/CLI.hpp>

#include <cstddef>
#include <memory>
#include <string>

namespace holes3d::cli {

/// The command line as given; checked by parse_cloud_arguments.
struct Cloud_arguments
{
  std::string cloud;
  std::string radius;
  std::string k;
  std::string threads;
  std::string max_memory;
  bool quiet = false;
};

/// Adds CLOUD, --radius, --k, --threads, --max-memory and --quiet to `command`.
void add_cloud_options(CLI::App& command, Cloud_arguments& arguments);

struct Cloud_options
{
  std::string cloud;
  /// k and the radius (0: the default), the library's defaults otherwise.
  Neighborhood_options neighborhood;
  /// 0: all cores.
  std::size_t threads = 0;
  bool quiet = false;
  /// Parallel unless one thread is asked for.
  Execution execution() const { return threads == 1 ? Execution::sequential : Execution::parallel; }
};

/// Checks the values and sets the memory budget (--max-memory) for the run.
/// \throws Usage_error naming the option.
Cloud_options parse_cloud_arguments(const Cloud_arguments& arguments);

/// Limits the worker threads while it lives (nothing for 0: all cores).
class Thread_limit
{
public:
  explicit Thread_limit(std::size_t threads);
  ~Thread_limit();
  Thread_limit(const Thread_limit&) = delete;
  Thread_limit& operator=(const Thread_limit&) = delete;
  /// The threads the parallel stages use under this limit (1 when sequential).
  static std::size_t active(Execution execution);

private:
  struct Control;
  std::unique_ptr<Control> control_;
};

} // namespace holes3d::cli

#endif // HOLES3D_CLI_CLOUD_OPTIONS_H
