#include "graph_estimate.h"

#include <algorithm>
#include <cstring>
#include <limits>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_for.h>
#endif

namespace holes3d::cli {

namespace {

// The exponent and the 3 leading mantissa bits of a non-negative double: monotone in the value,
// 8 bins per octave.
constexpr int bin_shift = 49;
// 64 octaves of squared length (32 of length) below the top; shorter distances, duplicates
// included, share the first bin, longer ones the last.
constexpr std::size_t bin_count = 64 * 8 + 2;
constexpr double distance_budget = 1e8;

std::size_t global_bin(double squared_length)
{
  std::uint64_t bits = 0;
  std::memcpy(&bits, &squared_length, sizeof bits);
  return static_cast<std::size_t>(bits >> bin_shift);
}

} // namespace

std::size_t Graph_sampler::bin(double squared_length) const
{
  const std::size_t global = global_bin(squared_length);
  return global < first_bin_ ? 0 : std::min(global - first_bin_, bin_count - 1);
}

double Graph_sampler::bin_end(std::size_t b) const
{
  const std::uint64_t bits = std::uint64_t(first_bin_ + b + 1) << bin_shift;
  double value = 0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

Graph_sampler::Graph_sampler(const Nearest_neighbors& nearest, double radius, Execution execution)
{
  const Point_coordinates& points = nearest.points();
  const std::size_t n = points.size();
  const auto wanted = static_cast<std::size_t>(distance_budget / static_cast<double>(n));
  const std::size_t m = std::min(n, std::clamp<std::size_t>(wanted, 32, 512));
  scale_ = static_cast<double>(n) / static_cast<double>(m);
  k_ = static_cast<double>(std::min(nearest.k(), n - 1));
  // The top bin ends at (2 radius)^2, kept finite and normal.
  const double top2 = std::clamp(4 * radius * radius, std::numeric_limits<double>::min(),
                                 std::numeric_limits<double>::max());
  const std::size_t top = global_bin(top2);
  first_bin_ = top < bin_count - 2 ? 0 : top - (bin_count - 2);
  // Every distance below the last bin is within this of its sample.
  const double near = std::sqrt(bin_end(bin_count - 2));

  // Per sample: a histogram of squared distances to every other point.
  std::vector<std::vector<std::uint32_t>> histograms(m);
  const auto sample = [&](std::size_t s) {
    const auto id = static_cast<std::size_t>((static_cast<double>(s) + 0.5) * scale_);
    const auto& p = points[id];
    std::vector<std::uint32_t>& histogram = histograms[s];
    histogram.assign(bin_count, 0);
    std::vector<Point_id> within;
    nearest.append_points_near(static_cast<Point_id>(id), near, within);
    for (Point_id j : within) {
      const double dx = points[j][0] - p[0], dy = points[j][1] - p[1], dz = points[j][2] - p[2];
      ++histogram[bin(dx * dx + dy * dy + dz * dz)];
    }
    histogram[bin_count - 1] += static_cast<std::uint32_t>(n - within.size());
    --histogram[bin(0)]; // the sample itself
  };
#ifdef CGAL_LINKED_WITH_TBB
  if (execution == Execution::parallel)
    tbb::parallel_for(std::size_t(0), m, sample);
  else
#endif
    for (std::size_t s = 0; s < m; ++s)
      sample(s);
  (void)execution;

  // Reductions in sample order: the estimate does not depend on the thread count.
  degree_sum_.assign(bin_count, 0);
  graph_degree_sum_.assign(bin_count, 0);
  squared_degree_sum_.assign(bin_count, 0);
  for (std::size_t s = 0; s < m; ++s) {
    double cumulative = 0;
    for (std::size_t b = 0; b < bin_count; ++b) {
      cumulative += histograms[s][b];
      degree_sum_[b] += cumulative;
      // Symmetrising the k nearest adds up to k more neighbours; 1.5 k is typical.
      graph_degree_sum_[b] += std::max(cumulative, 1.5 * k_);
      squared_degree_sum_[b] += cumulative * cumulative;
    }
  }
}

Size_estimate Graph_sampler::at_bin(std::size_t b) const
{
  Size_estimate estimate;
  estimate.graph_edges = scale_ * graph_degree_sum_[b] / 2;
  estimate.rips_edges = scale_ * degree_sum_[b] / 2;
  estimate.wedges = scale_ * squared_degree_sum_[b] / 2;
  return estimate;
}

Size_estimate Graph_sampler::at(double radius) const
{
  return at_bin(bin(radius * radius));
}

} // namespace holes3d::cli
