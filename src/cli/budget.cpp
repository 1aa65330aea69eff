#include "budget.h"
#include "short_number.h"

#include "arguments.h"
#include "interruption.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <thread>

#include <fcntl.h>
#include <unistd.h>

namespace holes3d::cli {

namespace {

std::string count(double value)
{
  return value < 1e6 ? std::to_string(static_cast<long long>(std::llround(value)))
                     : short_number(value);
}

std::string bytes_text(double bytes)
{
  if (bytes >= 1e9)
    return short_number(bytes / 1e9) + " GB";
  if (bytes >= 1e6)
    return short_number(bytes / 1e6) + " MB";
  return short_number(bytes / 1e3) + " kB";
}

// Set once from the command line, before any budget is asked for.
double max_memory = 0;

// Two significant digits, rounded down: a suggested radius must stay within the budget.
std::string radius_below(double radius)
{
  const double unit = std::pow(10.0, std::floor(std::log10(radius)) - 1);
  return short_number(std::floor(radius / unit) * unit);
}

} // namespace

Budget default_budget()
{
  if (max_memory > 0) {
    Budget budget;
    budget.bytes = max_memory;
    budget.bytes_given = true;
    return budget;
  }
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page_size = ::sysconf(_SC_PAGE_SIZE);
  Budget budget;
  budget.bytes = pages > 0 && page_size > 0
                     ? 0.5 * static_cast<double>(pages) * static_cast<double>(page_size)
                     : 4e9;
  return budget;
}

void set_max_memory(double bytes)
{
  max_memory = bytes;
}

double resident_bytes()
{
  // statm: "size resident shared ..." in pages. No allocation: the guard thread reads it too.
  char text[128];
  const int descriptor = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (descriptor < 0)
    return 0;
  const ssize_t length = ::read(descriptor, text, sizeof text - 1);
  ::close(descriptor);
  if (length <= 0)
    return 0;
  text[length] = '\0';
  char* end = nullptr;
  std::strtoull(text, &end, 10);
  const unsigned long long pages = std::strtoull(end, nullptr, 10);
  return static_cast<double>(pages) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
}

void guard_memory(const Budget& budget)
{
  static std::once_flag started;
  const double limit = budget.bytes;
  const std::string what =
      "holes3d: error: the run grew past the memory budget of " + bytes_text(limit) +
      (budget.bytes_given ? " (--max-memory)" : " (half the physical memory; see --max-memory)") +
      ", to ";
  std::call_once(started, [limit, what] {
    std::thread([limit, what] {
      for (;;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        const double resident = resident_bytes();
        if (resident > limit)
          end_run(2, what + bytes_text(resident) +
                         " resident, and was stopped: pass a smaller --radius or --k, or a "
                         "larger --max-memory\n");
      }
    }).detach();
  });
}

namespace {

/// Fault injection for the tests: HOLES3D_TEST_ESTIMATE_SCALE in (0, 1] shrinks the estimate, so
/// that a run outgrows it as a cloud the estimate misjudges would, and the guard must stop it.
double estimate_scale()
{
  static const double scale = [] {
    const char* text = std::getenv("HOLES3D_TEST_ESTIMATE_SCALE");
    const double value = text ? std::strtod(text, nullptr) : 1.0;
    return value > 0 && value <= 1 ? value : 1.0;
  }();
  return scale;
}

} // namespace

double estimated_bytes(double points, const Size_estimate& estimate)
{
  // detect's peak on uniform planes of 1M to 10M points (stop 24): per point the coordinates,
  // normals and criteria (~130 bytes) and the cycles' largest regions (~230), per estimated
  // graph edge ~9, per Rips edge the complex's 32; a fifth more for other clouds. Whatever the
  // size, the worker threads' stacks and the allocator's arenas take a few MB more.
  constexpr double margin = 1.2, threads_and_arenas = 6e6;
  return estimate_scale() *
         (margin * (360 * points + 9 * estimate.graph_edges + 32 * estimate.rips_edges) +
          threads_and_arenas);
}

namespace {

std::string budget_text(const Budget& budget)
{
  return bytes_text(budget.bytes) +
         (budget.bytes_given ? " (--max-memory)" : " (half the physical memory; see --max-memory)");
}

std::string memory_problem(double points, const Size_estimate& estimate, const Budget& budget)
{
  return "would need about " + bytes_text(budget.used + estimated_bytes(points, estimate)) +
         " for an estimated " + short_number(estimate.graph_edges) +
         " edges, more than the memory budget of " + budget_text(budget);
}

bool fits_in_memory(double points, const Size_estimate& estimate, const Budget& budget)
{
  return budget.used + estimated_bytes(points, estimate) <= budget.bytes;
}

} // namespace

Budget nearest_neighbors_budget(double points, std::size_t k)
{
  Budget budget = default_budget();
  budget.used = resident_bytes();
  if (budget.used >= budget.bytes)
    throw Usage_error("the program and the cloud of " + count(points) + " points already take " +
                      bytes_text(budget.used) + ", the memory budget is " + budget_text(budget));
  Size_estimate k_only; // no pair within the radius: the k nearest alone
  k_only.graph_edges = points * 1.5 * std::min(static_cast<double>(k), points - 1) / 2;
  if (!fits_in_memory(points, k_only, budget))
    throw Usage_error("--k " + std::to_string(k) + ": the k nearest neighbours alone " +
                      memory_problem(points, k_only, budget) + "; use a smaller --k");
  return budget;
}

void check_budget(const Graph_sampler& sampler, double points, double radius, bool is_default,
                  const Budget& budget, double default_radius)
{
  const auto rms_degree = [points](const Size_estimate& estimate) {
    return std::sqrt(2 * estimate.wedges / points);
  };
  const auto fits = [&](const Size_estimate& estimate) {
    return fits_in_memory(points, estimate, budget) &&
           (estimate.wedges <= budget.free_wedges || rms_degree(estimate) <= budget.degree);
  };
  const Size_estimate estimate = sampler.at(radius);
  if (fits(estimate))
    return;

  const std::string problem =
      !fits_in_memory(points, estimate, budget)
          ? memory_problem(points, estimate, budget)
          : "would put about " + count(rms_degree(estimate)) +
                " points in each neighbourhood (estimated root mean square; the limit is " +
                count(budget.degree) + "): not a local scale, and the triangle work (" +
                short_number(estimate.wedges) + " candidates) grows with its square";
  const std::string what =
      is_default ? "the default radius (2.5 x spacing, about " + short_number(radius) + ")"
                 : "--radius " + short_number(radius);
  const double fitting = sampler.largest_radius(radius, fits);
  std::string advice = "; pass a smaller --radius";
  // A default radius over a memory budget the user set is no sign of outliers.
  const std::string why = !is_default
                              ? " (the default would be about " + short_number(default_radius) + ")"
                          : !budget.bytes_given ? " (far outliers inflate the average spacing)"
                                                : "";
  if (fitting > 0)
    // Strictly inside the fitting bin: its end belongs to the next bin.
    advice = "; a --radius up to about " + radius_below(fitting * 0.999) + " fits" + why;
  throw Usage_error(what + " " + problem + advice);
}

} // namespace holes3d::cli
