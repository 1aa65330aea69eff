// How much memory and work a run may take, the check against a sampled size estimate, and the
// guard that holds a run to its memory budget.
// Two limits: the estimated peak memory must fit in the memory budget (half the physical memory
// unless --max-memory says otherwise), and the radius
// must stay a local scale: a root-mean-square Rips degree above 1000 (about 18 spacings on a
// surface) is refused unless the whole run is small anyway (at most 1e9 wedges, seconds).
// Triangle work grows with the squared degree (~1e8 wedges/s here), so a radius that spans
// the cloud is refused on a large cloud and allowed on a tiny one.
#ifndef HOLES3D_CLI_BUDGET_H
#define HOLES3D_CLI_BUDGET_H

#include "graph_estimate.h"

#include <cstddef>
#include <string>

namespace holes3d::cli {

struct Budget
{
  /// Half the physical memory, or the --max-memory limit: the peak resident memory of the whole
  /// process.
  double bytes = 0;
  /// Whether `bytes` is the user's --max-memory (for the message).
  bool bytes_given = false;
  /// Resident memory the process holds before the graph is built (program, cloud).
  double used = 0;
  /// Root-mean-square Rips degree allowed beyond free_wedges.
  double degree = 1000;
  /// Triangle-enumeration work (wedges) allowed whatever the degree.
  double free_wedges = 1e9;
};

/// The process's budget: half the physical memory, or the last set_max_memory.
Budget default_budget();

/// --max-memory: the memory budget of every later default_budget(), in bytes (> 0).
void set_max_memory(double bytes);

/// Estimated peak memory of a run with that many points and edges, beyond what it holds before.
double estimated_bytes(double points, const Size_estimate& estimate);

/// The resident memory of this process now, in bytes (0 if unknown).
double resident_bytes();

/// From now on, a run whose resident memory grows past the budget is stopped: the stages the
/// estimate cannot foresee (their size depends on the complex's topology) keep the promise too.
/// A thread samples the resident size every 10 ms; past the budget it prints one error line
/// and ends the process with exit code 2, its outputs removed (interruption.h).
void guard_memory(const Budget& budget);

/// The budget of a run on that many points (budget.used: what the process holds now), once it
/// is known to leave room for the k nearest neighbours alone, before they are searched.
/// \throws Usage_error if the process already takes the budget, or the k nearest do not fit.
Budget nearest_neighbors_budget(double points, std::size_t k);

/// Refuses a radius whose estimated graph exceeds the budget, with a message that names a radius
/// that fits (and the default radius when the radius was the user's).
/// \pre the budget is nearest_neighbors_budget's, for the same points and k.
/// \throws Usage_error
void check_budget(const Graph_sampler& sampler, double points, double radius, bool is_default,
                  const Budget& budget, double default_radius);

} // namespace holes3d::cli

#endif // HOLES3D_CLI_BUDGET_H
