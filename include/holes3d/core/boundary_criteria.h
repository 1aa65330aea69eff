// The boundary probability of every point from three local criteria, and the boundary point
// classification (ALGORITHMS.md section 4, after Bendels et al.; thesis "Boundary Probability").
#ifndef HOLES3D_CORE_BOUNDARY_CRITERIA_H
#define HOLES3D_CORE_BOUNDARY_CRITERIA_H

#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/normals.h>
#include <holes3d/core/types.h>

#include <array>
#include <cstdint>
#include <vector>

namespace holes3d {

/// Weights of the angle, half-disc and shape criteria in the combined probability.
struct Criterion_weights
{
  double angle = 1.0 / 3;     ///< w_angle, of the largest angular gap Pi_angle
  double half_disc = 1.0 / 3; ///< w_mu, of the half-disc criterion Pi_mu
  double shape = 1.0 / 3;     ///< w_phi, of the shape criterion Pi_phi
};

/// \throws std::invalid_argument (naming `function`) unless every weight is finite and
///         non-negative and they sum to 1 within 1e-9.
void check_criterion_weights(const Criterion_weights& weights, const char* function);

/// Kernel width of the shape criterion, sigma_phi = (1/3) |Lambda_phi - centroid(T_Lambda)|.
/// The thesis prints the norm squared, which makes the boundary kernel about 0.006 wide; we read
/// that as a typo (ALGORITHMS.md section 4) and keep it only as an option.
enum class Shape_kernel_width { plain_norm, squared_norm };

/// The four characteristic neighbourhood shapes, in the order of shape_situation_shares().
enum class Shape_situation { boundary, interior, corner, line };

/// How the boundary probability is computed (ALGORITHMS.md section 4).
struct Boundary_criteria_options
{
  /// The weights of the three criteria in Pi (equal by default).
  Criterion_weights weights;
  /// The width of the shape criterion's kernels (the contract's plain norm by default).
  Shape_kernel_width shape_kernel_width = Shape_kernel_width::plain_norm;
  /// sigma = gaussian_width_factor x r_p for the neighbour weights exp(-d^2 / sigma^2) of the
  /// half-disc and shape criteria. 1, not ALGORITHMS.md's 1/3: the thesis' 1/3 weighs little
  /// more than the nearest one or two neighbours, so on irregular sampling mu_p and the
  /// covariance follow the nearest neighbour (doc/benchmarks.md measures both).
  double gaussian_width_factor = 1;
};

/// Whether the criteria could be measured at a point.
enum class Criteria_status {
  /// At least 3 neighbours with a direction in the tangent plane.
  regular,
  /// Fewer than 3 neighbours whose projection on the tangent plane is a direction (neighbours
  /// on p or on its normal line have none): the angle formula is undefined for fewer than 3.
  /// Such a point is an end or a lone point: every part and the probability are 1.
  few_neighbors
};

/// The criteria of one point p (N_p = its row of the neighbourhood graph).
struct Boundary_criteria
{
  /// Pi = w_angle Pi_angle + w_half_disc Pi_mu + w_shape Pi_phi, in [0, 1].
  double probability = 1;
  /// Pi_angle from the largest angular gap g of N_p projected on the tangent plane.
  double angle = 1;
  /// Pi_mu from the distance of the projected Gaussian-weighted neighbour mean to p.
  double half_disc = 1;
  /// Pi_phi, the boundary share of the shape situations.
  double shape = 1;
  /// r_p, the mean distance from p to N_p (0 when p has no neighbour).
  double mean_distance = 0;
  /// Lambda_p = (l0, l1, l2) / (l0 + l1 + l2), l0 >= l1 >= l2 the eigenvalues of the weighted
  /// covariance of N_p about mu_p; zero when undefined (few neighbours or no extent).
  std::array<double, 3> shape_decision_vector{};
  /// The neighbours bounding the largest gap, in counter-clockwise order around the tangent
  /// frame's normal: the gap runs from the first to the second. With few neighbours: the first
  /// and last directed neighbours in angular order (the same one twice if there is one), or p
  /// itself twice if there is none, so an edge (p, vertex) may be a loop to be skipped.
  std::array<Point_id, 2> max_angle_vertices{};
  /// Whether the criteria could be measured (see Criteria_status).
  Criteria_status status = Criteria_status::few_neighbors;
};

/// The shares (summing to 1) of the four situations for a decision vector Lambda: Gaussian
/// kernels g(d) = exp(-d^2 / sigma_phi^2) of d = |Lambda - Lambda_phi|, normalised. Computed as
/// a softmax of -d^2 / sigma_phi^2 so the normalisation never divides by zero: when every kernel
/// underflows the shares tend, as the exact values do, to the situation of smallest d / sigma_phi.
std::array<double, 4> shape_situation_shares(const std::array<double, 3>& decision_vector,
                                             Shape_kernel_width width);

/// The criteria of every point. `normals` (one per point, any non-zero length; estimated or the
/// user's) give the tangent planes.
/// Conventions: a point with fewer than 3 directed neighbours has status few_neighbors and
/// probability 1 (see Criteria_status); a neighbourhood whose weighted covariance has no extent
/// (all weighted neighbours on one spot) has no shape: Pi_phi = 1, Lambda = 0.
/// \throws std::invalid_argument if the sizes of points, graph and normals differ, a normal is
///         zero or not finite, the weights are invalid or gaussian_width_factor is not finite
///         and > 0.
std::vector<Boundary_criteria> compute_boundary_criteria(
    const Point_coordinates& points, const Neighborhood_graph& graph, const Normal_vectors& normals,
    const Boundary_criteria_options& options = {}, Execution execution = Execution::sequential);

/// The points the boundary probabilities single out (the thesis' point classification): the
/// vertices of the boundary graph. The detection reports a subset of them as boundary points.
struct Boundary_candidates
{
  /// Per point id: 1 for a candidate, 0 otherwise.
  std::vector<std::uint8_t> is_candidate;
  /// The candidate ids, ascending.
  std::vector<Point_id> ids;
};

/// p is a candidate iff Pi(p) > threshold and Pi of both its max-angle vertices > threshold.
/// The thesis uses thresholds in [0.2, 0.35]; ALGORITHMS.md section 0 sets 0.3.
/// \throws std::invalid_argument if threshold is not in [0, 1] or a max-angle vertex is not a
///         point id of `criteria`.
Boundary_candidates select_boundary_candidates(const std::vector<Boundary_criteria>& criteria,
                                               double threshold = 0.3);

} // namespace holes3d

#endif // HOLES3D_CORE_BOUNDARY_CRITERIA_H
