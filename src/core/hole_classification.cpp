// The dot array of a loop and its longest cyclic chains (thesis Algorithm 4-1, made cyclic).
#include <holes3d/core/hole_classification.h>

#include <holes3d/core/option_choices.h>
#include <holes3d/internal/plane_projection.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace holes3d {

const char* to_string(Loop_type type)
{
  switch (type) {
  case Loop_type::surface:
    return "surface";
  case Loop_type::physical:
    return "physical";
  case Loop_type::outer:
    return "outer";
  case Loop_type::unknown:
    return "unknown";
  }
  return "?";
}

const char* to_string(Surface_rule rule)
{
  return choice_name(rule);
}

Dot_chain longest_cyclic_chain(const std::vector<bool>& flags)
{
  const std::size_t m = flags.size();
  std::size_t first_false = 0;
  while (first_false < m && flags[first_false])
    ++first_false;
  if (first_false == m)
    return {0, m};
  // Walk once around, starting after a false flag, so no run is cut by the array's end.
  Dot_chain best;
  std::size_t run_first = 0, run_length = 0;
  for (std::size_t step = 1; step <= m; ++step) {
    const std::size_t i = (first_false + step) % m;
    if (flags[i]) {
      if (run_length == 0)
        run_first = i;
      ++run_length;
      continue;
    }
    if (run_length > best.length ||
        (run_length == best.length && run_length > 0 && run_first < best.first))
      best = {run_first, run_length};
    run_length = 0;
  }
  return best;
}

namespace {

/// The median of each value and the (window - 1) / 2 on either side of it, cyclically; the
/// values themselves when there are fewer than `window`.
std::vector<double> cyclic_running_median(const std::vector<double>& values, std::size_t window)
{
  const std::size_t n = values.size();
  if (window <= 1 || n < window)
    return values;
  const std::size_t half = window / 2;
  std::vector<double> medians(n);
  std::vector<double> around(window);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < window; ++j)
      around[j] = values[(i + n - half + j) % n];
    std::nth_element(around.begin(), around.begin() + static_cast<std::ptrdiff_t>(half),
                     around.end());
    medians[i] = around[half];
  }
  return medians;
}

} // namespace

Hole_classification classify_dot_array(const std::vector<double>& dots,
                                       const Hole_classification_options& options)
{
  if (!(options.angle_degrees > 0 && options.angle_degrees <= 45))
    throw std::invalid_argument("classify_dot_array: angle_degrees must be in (0, 45], got " +
                                std::to_string(options.angle_degrees));
  if (!(options.chain_fraction > 0 && options.chain_fraction <= 1))
    throw std::invalid_argument("classify_dot_array: chain_fraction must be in (0, 1], got " +
                                std::to_string(options.chain_fraction));
  if (options.dot_median_window % 2 == 0)
    throw std::invalid_argument("classify_dot_array: dot_median_window must be odd, got " +
                                std::to_string(options.dot_median_window));
  constexpr double pi = 3.14159265358979323846;
  const double angle = options.angle_degrees * pi / 180;
  const double orthogonal_below = std::sin(angle); // cos(90 - angle)
  const double parallel_above = std::cos(angle);
  for (std::size_t i = 0; i < dots.size(); ++i)
    if (!(dots[i] >= 0 && dots[i] <= 1))
      throw std::invalid_argument("classify_dot_array: dot " + std::to_string(i) + " is " +
                                  std::to_string(dots[i]) + ", not in [0, 1]");
  const std::vector<double> smoothed = cyclic_running_median(dots, options.dot_median_window);
  std::vector<bool> orthogonal(dots.size()), parallel(dots.size());
  for (std::size_t i = 0; i < dots.size(); ++i) {
    orthogonal[i] = smoothed[i] < orthogonal_below;
    parallel[i] = smoothed[i] > parallel_above;
  }
  Hole_classification result;
  result.dots = dots;
  result.orthogonal = longest_cyclic_chain(orthogonal);
  result.parallel = longest_cyclic_chain(parallel);
  const double m = dots.empty() ? 1 : double(dots.size());
  result.orthogonal_fraction = double(result.orthogonal.length) / m;
  result.parallel_fraction = double(result.parallel.length) / m;
  if (!dots.empty() && result.orthogonal_fraction >= options.chain_fraction)
    result.type = Loop_type::physical;
  else if (!dots.empty() && (options.surface_rule == Surface_rule::not_physical ||
                             result.parallel_fraction >= options.chain_fraction))
    result.type = Loop_type::surface;
  return result;
}

Hole_classification classify_hole(const Normal_vectors& normals, const std::vector<Point_id>& loop,
                                  const std::array<double, 3>& hole_normal,
                                  const Hole_classification_options& options)
{
  if (loop.size() < 3)
    throw std::invalid_argument("classify_hole: a loop needs 3 points, got " +
                                std::to_string(loop.size()));
  if (!(std::abs(internal::dot(hole_normal, hole_normal) - 1) < 1e-9))
    throw std::invalid_argument("classify_hole: the hole normal is not of unit length");
  std::vector<double> dots;
  dots.reserve(loop.size());
  for (Point_id p : loop) {
    if (p >= normals.size())
      throw std::invalid_argument("classify_hole: loop vertex " + std::to_string(p) +
                                  " is not a point id (" + std::to_string(normals.size()) +
                                  " points)");
    const std::array<double, 3>& n = normals[p];
    const double length = std::sqrt(internal::dot(n, n));
    if (!(length > 0) || !std::isfinite(length))
      throw std::invalid_argument("classify_hole: the normal of point " + std::to_string(p) +
                                  " is zero or not finite");
    dots.push_back(std::min(1.0, std::abs(internal::dot(n, hole_normal)) / length));
  }
  Hole_classification result = classify_dot_array(dots, options);
  result.hole_normal = hole_normal;
  return result;
}

Hole_classification classify_hole(const Point_coordinates& points, const Normal_vectors& normals,
                                  const std::vector<Point_id>& loop,
                                  const Hole_classification_options& options,
                                  const std::vector<Point_id>* plane_loop)
{
  if (normals.size() != points.size())
    throw std::invalid_argument("classify_hole: " + std::to_string(normals.size()) +
                                " normals for " + std::to_string(points.size()) + " points");
  if (loop.size() < 3)
    throw std::invalid_argument("classify_hole: a loop needs 3 points, got " +
                                std::to_string(loop.size()));
  const std::vector<Point_id>& plane_points = plane_loop ? *plane_loop : loop;
  if (plane_points.size() < 3)
    throw std::invalid_argument("classify_hole: a plane loop needs 3 points, got " +
                                std::to_string(plane_points.size()));
  for (const std::vector<Point_id>* ids : {&loop, &plane_points})
    for (Point_id p : *ids)
      if (p >= points.size())
        throw std::invalid_argument("classify_hole: loop vertex " + std::to_string(p) +
                                    " is not a point id (" + std::to_string(points.size()) +
                                    " points)");
  return classify_hole(normals, loop, internal::fit_plane(points, plane_points).normal, options);
}

} // namespace holes3d
