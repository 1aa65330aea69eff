#include <holes3d/core/boundary_criteria.h>

#include "parallel_for.h"
#include <holes3d/internal/vector_3.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace holes3d {

namespace {

using internal::dot;
using internal::Vector_3;

constexpr double pi = 3.14159265358979323846;
// A neighbour whose projection is shorter than this fraction of r_p has no direction around p.
constexpr double direction_tolerance = 1e-9;
// A weighted covariance whose trace is below this fraction of r_p^2 is rounding noise.
constexpr double extent_tolerance = 1e-20;

Vector_3 difference(const Vector_3& a, const Vector_3& b)
{
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}

double squared_norm(const Vector_3& a)
{
  return dot(a, a);
}

// Ideal decision vectors, in the order of Shape_situation.
constexpr std::array<Vector_3, 4> ideal_vectors = {
    {{2.0 / 3, 1.0 / 3, 0.0}, {0.5, 0.5, 0.0}, {1.0 / 3, 1.0 / 3, 1.0 / 3}, {1.0, 0.0, 0.0}}};

std::array<double, 4> kernel_widths(Shape_kernel_width width)
{
  // T_Lambda = the triangle (interior, corner, line).
  Vector_3 centroid{};
  for (std::size_t i = 0; i < 3; ++i)
    centroid[i] = (ideal_vectors[1][i] + ideal_vectors[2][i] + ideal_vectors[3][i]) / 3;
  std::array<double, 4> sigma{};
  for (std::size_t s = 0; s < 4; ++s) {
    const double distance = std::sqrt(squared_norm(difference(ideal_vectors[s], centroid)));
    sigma[s] = (width == Shape_kernel_width::plain_norm ? distance : distance * distance) / 3;
  }
  return sigma;
}

// Softmax of -d^2 / sigma^2: the normalised Gaussian kernels, without a 0 / 0 when they all
// underflow.
std::array<double, 4> situation_shares(const Vector_3& decision_vector,
                                       const std::array<double, 4>& sigma)
{
  std::array<double, 4> exponent{};
  for (std::size_t s = 0; s < 4; ++s)
    exponent[s] =
        -squared_norm(difference(decision_vector, ideal_vectors[s])) / (sigma[s] * sigma[s]);
  const double largest = *std::max_element(exponent.begin(), exponent.end());
  double sum = 0;
  for (double& e : exponent) {
    e = std::exp(e - largest);
    sum += e;
  }
  for (double& e : exponent)
    e /= sum;
  return exponent;
}

struct Directed_neighbor
{
  double angle;
  Point_id id;
  bool operator<(const Directed_neighbor& other) const
  {
    return angle < other.angle || (angle == other.angle && id < other.id);
  }
};

// The symmetric 3x3 eigenvalues, largest first, clamped at 0 (rounding can make them negative).
Vector_3 eigenvalues_descending(const Eigen::Matrix3d& matrix)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(matrix, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ascending = solver.eigenvalues();
  return {std::max(ascending[2], 0.0), std::max(ascending[1], 0.0), std::max(ascending[0], 0.0)};
}

/// One thread's working arrays, reused from point to point (four allocations a point took 3 %
/// of the criteria's time).
struct Criteria_scratch
{
  std::vector<Vector_3> offsets;
  std::vector<double> squared_distances;
  std::vector<Directed_neighbor> directed;
  std::vector<double> weights;
};

class Point_criteria
{
public:
  Point_criteria(const Point_coordinates& points, const Boundary_criteria_options& options)
      : points_(points), options_(options), sigma_(kernel_widths(options.shape_kernel_width))
  {
  }

  Boundary_criteria operator()(Point_id p, Id_range<Point_id> neighbors, const Vector_3& normal,
                               Criteria_scratch& scratch) const
  {
    Boundary_criteria result;
    const Vector_3& origin = points_[p];
    const Tangent_frame frame = make_tangent_frame(normal);

    // Offsets q - p: a cloud far from the origin keeps its precision.
    std::vector<Vector_3>& offsets = scratch.offsets;
    std::vector<double>& squared_distances = scratch.squared_distances;
    offsets.resize(neighbors.size());
    squared_distances.resize(neighbors.size());
    double distance_sum = 0;
    for (std::size_t i = 0; i < neighbors.size(); ++i) {
      offsets[i] = difference(points_[neighbors[i]], origin);
      squared_distances[i] = squared_norm(offsets[i]);
      distance_sum += std::sqrt(squared_distances[i]);
    }
    const double r = neighbors.empty() ? 0 : distance_sum / static_cast<double>(neighbors.size());
    result.mean_distance = r;

    // Angle criterion.
    std::vector<Directed_neighbor>& directed = scratch.directed;
    directed.clear();
    // Compared squared: std::hypot took 2 % of a 1M-point detect.
    const double no_direction = direction_tolerance * r;
    for (std::size_t i = 0; i < neighbors.size(); ++i) {
      const double x = dot(offsets[i], frame.u), y = dot(offsets[i], frame.v);
      if (x * x + y * y <= no_direction * no_direction)
        continue;
      double angle = std::atan2(y, x);
      if (angle < 0)
        angle += 2 * pi;
      directed.push_back({angle, neighbors[i]});
    }
    std::sort(directed.begin(), directed.end());
    if (directed.size() < 3) {
      result.max_angle_vertices =
          directed.empty() ? std::array<Point_id, 2>{p, p}
                           : std::array<Point_id, 2>{directed.front().id, directed.back().id};
      return result; // few_neighbors: every part is 1
    }
    result.status = Criteria_status::regular;
    const std::size_t m = directed.size();
    // The wrap-around gap first, then the others in angular order; the first largest wins.
    double gap = directed.front().angle + 2 * pi - directed.back().angle;
    result.max_angle_vertices = {directed.back().id, directed.front().id};
    for (std::size_t i = 0; i + 1 < m; ++i) {
      const double g = directed[i + 1].angle - directed[i].angle;
      if (g > gap) {
        gap = g;
        result.max_angle_vertices = {directed[i].id, directed[i + 1].id};
      }
    }
    const double uniform_gap = 2 * pi / static_cast<double>(m);
    result.angle = std::clamp((gap - uniform_gap) / (pi - uniform_gap), 0.0, 1.0);

    // Half-disc criterion. r > 0 here (a directed neighbour exists). The weights are scaled by
    // exp(d_min^2 / sigma^2), which cancels in every weighted mean, so the nearest neighbour
    // weighs 1 and the weight sum never underflows.
    const double sigma = options_.gaussian_width_factor * r;
    const double nearest2 = *std::min_element(squared_distances.begin(), squared_distances.end());
    std::vector<double>& weights = scratch.weights;
    weights.resize(neighbors.size());
    double weight_sum = 0;
    Vector_3 mean{};
    for (std::size_t i = 0; i < neighbors.size(); ++i) {
      const double excess = squared_distances[i] - nearest2;
      weights[i] = excess <= 0 ? 1.0 : std::exp(-excess / (sigma * sigma));
      weight_sum += weights[i];
      for (std::size_t c = 0; c < 3; ++c)
        mean[c] += weights[i] * offsets[i][c];
    }
    for (double& c : mean)
      c /= weight_sum;
    const double height = dot(mean, frame.normal);
    const Vector_3 in_plane = {mean[0] - height * frame.normal[0],
                               mean[1] - height * frame.normal[1],
                               mean[2] - height * frame.normal[2]};
    result.half_disc = std::min(std::sqrt(squared_norm(in_plane)) / (4 * r / (3 * pi)), 1.0);

    // Shape criterion: the weighted covariance about mu_p.
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < neighbors.size(); ++i) {
      const Vector_3 d = difference(offsets[i], mean);
      const Eigen::Vector3d e(d[0], d[1], d[2]);
      covariance += (weights[i] / weight_sum) * (e * e.transpose());
    }
    const Vector_3 lambda = eigenvalues_descending(covariance);
    const double trace = lambda[0] + lambda[1] + lambda[2];
    if (trace > extent_tolerance * r * r) {
      result.shape_decision_vector = {lambda[0] / trace, lambda[1] / trace, lambda[2] / trace};
      result.shape = situation_shares(result.shape_decision_vector, sigma_)[0];
    }

    const Criterion_weights& w = options_.weights;
    result.probability = std::clamp(
        w.angle * result.angle + w.half_disc * result.half_disc + w.shape * result.shape, 0.0, 1.0);
    return result;
  }

private:
  const Point_coordinates& points_;
  Boundary_criteria_options options_;
  std::array<double, 4> sigma_;
};

} // namespace

void check_criterion_weights(const Criterion_weights& weights, const char* function)
{
  const std::pair<const char*, double> named[] = {
      {"angle", weights.angle}, {"half_disc", weights.half_disc}, {"shape", weights.shape}};
  for (const auto& [name, value] : named)
    if (!(value >= 0) || !std::isfinite(value))
      throw std::invalid_argument(std::string(function) + ": criterion weight " + name +
                                  " must be finite and >= 0, got " + std::to_string(value));
  const double sum = weights.angle + weights.half_disc + weights.shape;
  if (!(std::abs(sum - 1) <= 1e-9))
    throw std::invalid_argument(std::string(function) + ": criterion weights must sum to 1, got " +
                                std::to_string(sum));
}

std::array<double, 4> shape_situation_shares(const std::array<double, 3>& decision_vector,
                                             Shape_kernel_width width)
{
  return situation_shares(decision_vector, kernel_widths(width));
}

std::vector<Boundary_criteria> compute_boundary_criteria(const Point_coordinates& points,
                                                         const Neighborhood_graph& graph,
                                                         const Normal_vectors& normals,
                                                         const Boundary_criteria_options& options,
                                                         Execution execution)
{
  const char* function = "compute_boundary_criteria";
  check_criterion_weights(options.weights, function);
  if (graph.number_of_points() != points.size() || normals.size() != points.size())
    throw std::invalid_argument(std::string(function) +
                                ": sizes differ: " + std::to_string(points.size()) + " points, " +
                                std::to_string(graph.number_of_points()) + " graph points, " +
                                std::to_string(normals.size()) + " normals");
  if (!(options.gaussian_width_factor > 0) || !std::isfinite(options.gaussian_width_factor))
    throw std::invalid_argument(std::string(function) +
                                ": gaussian_width_factor must be finite and > 0, got " +
                                std::to_string(options.gaussian_width_factor));
  for (std::size_t p = 0; p < normals.size(); ++p) {
    const double length2 = squared_norm(normals[p]);
    if (!(length2 > 0) || !std::isfinite(length2))
      throw std::invalid_argument(std::string(function) + ": the normal of point " +
                                  std::to_string(p) + " is zero or not finite");
  }
  const Point_criteria criteria(points, options);
  std::vector<Boundary_criteria> result(points.size());
  internal::Per_thread<Criteria_scratch> scratch([] { return Criteria_scratch(); });
  internal::parallel_for(points.size(), execution, [&](std::size_t p) {
    const auto id = static_cast<Point_id>(p);
    result[p] = criteria(id, graph.neighbors(id), normals[p], scratch.local());
  });
  return result;
}

Boundary_candidates select_boundary_candidates(const std::vector<Boundary_criteria>& criteria,
                                               double threshold)
{
  if (!(threshold >= 0 && threshold <= 1))
    throw std::invalid_argument("select_boundary_candidates: threshold must be in [0, 1], got " +
                                std::to_string(threshold));
  Boundary_candidates result;
  result.is_candidate.assign(criteria.size(), 0);
  for (std::size_t p = 0; p < criteria.size(); ++p) {
    const Boundary_criteria& c = criteria[p];
    for (Point_id vertex : c.max_angle_vertices)
      if (vertex >= criteria.size())
        throw std::invalid_argument("select_boundary_candidates: max-angle vertex " +
                                    std::to_string(vertex) + " of point " + std::to_string(p) +
                                    " is not a point id");
    if (c.probability > threshold && criteria[c.max_angle_vertices[0]].probability > threshold &&
        criteria[c.max_angle_vertices[1]].probability > threshold) {
      result.is_candidate[p] = 1;
      result.ids.push_back(static_cast<Point_id>(p));
    }
  }
  return result;
}

} // namespace holes3d
