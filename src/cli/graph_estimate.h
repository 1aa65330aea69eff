// Estimated sizes of the neighbourhood graph and of the Rips complex around a radius, from exact
// distances between a few sample points and all points: computed before the graph, so that
// a radius (or k) that would exhaust memory or run for hours is refused with a better one named.
#ifndef HOLES3D_CLI_GRAPH_ESTIMATE_H
#define HOLES3D_CLI_GRAPH_ESTIMATE_H

#include <holes3d/core/nearest_neighbors.h>
#include <holes3d/core/types.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace holes3d::cli {

struct Size_estimate
{
  /// Edges of the symmetric k-epsilon-NN graph.
  double graph_edges = 0;
  /// Edges of the Rips complex (pairs within the radius).
  double rips_edges = 0;
  /// Sum over points of (Rips degree)^2 / 2: the work of enumerating the triangles.
  double wedges = 0;
};

class Graph_sampler
{
public:
  /// m sample points spread evenly over the ids (m = n for small clouds, fewer so that the
  /// m x n distances stay near 1e8 for large ones). Their distances are binned with a ratio of
  /// 2^(1/16) in length over 32 octaves up to 2 x `radius`; the points that near come from the
  /// scale pass's tree, the others all fall in the last bin.
  Graph_sampler(const Nearest_neighbors& nearest, double radius, Execution execution);

  /// Overestimates by at most one bin up to 2 x the constructor's radius; beyond, every point
  /// counts.
  Size_estimate at(double radius) const;
  /// The largest radius below `radius` whose estimate satisfies fits, or 0 if none does.
  template <class Fits>
  double largest_radius(double radius, Fits fits) const;

private:
  Size_estimate at_bin(std::size_t bin) const;
  std::size_t bin(double squared_length) const;
  double bin_end(std::size_t bin) const;

  double scale_ = 0; // n / m
  double k_ = 0;
  std::size_t first_bin_ = 0;
  // Per bin b, sums over the samples s of c_s(b) = the number of points in bins <= b from s.
  std::vector<double> degree_sum_, graph_degree_sum_, squared_degree_sum_;
};

template <class Fits>
double Graph_sampler::largest_radius(double radius, Fits fits) const
{
  for (std::size_t b = bin(radius * radius); b-- > 0;)
    if (fits(at_bin(b)))
      return std::sqrt(bin_end(b));
  return 0;
}

} // namespace holes3d::cli

#endif // HOLES3D_CLI_GRAPH_ESTIMATE_H
