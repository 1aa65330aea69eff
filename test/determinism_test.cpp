// Determinism of the detection: the same cloud in another point order gives the same holes,
// mapped through the permutation (exactly on a jittered plane; up to equal-weight ties on an
// exact grid).
#include <holes3d/core/detection.h>

#include "support/clouds.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <utility>
#include <vector>

using namespace holes3d;

namespace {

const Point_coordinates& cloud()
{
  static const Point_coordinates points =
      test::plane_with_holes(30, 1, {{8, 8, 3.5}, {21, 9, 4}, {15, 22, 4.5}}, 11);
  return points;
}

// A seeded Fisher-Yates shuffle: permutation[i] is the original id of permuted point i.
std::vector<Point_id> shuffled_ids(std::size_t n, std::uint64_t seed)
{
  std::vector<Point_id> ids(n);
  std::iota(ids.begin(), ids.end(), Point_id(0));
  test::Random random(seed);
  for (std::size_t i = n; i > 1; --i)
    std::swap(ids[i - 1], ids[random.next() % i]);
  return ids;
}

// A loop up to rotation and direction: started at its smallest vertex, in the direction whose
// second vertex is smaller.
std::vector<Point_id> canonical(std::vector<Point_id> loop)
{
  std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  if (loop.size() > 2 && loop.back() < loop[1])
    std::reverse(loop.begin() + 1, loop.end());
  return loop;
}

using Hole_key = std::pair<Loop_type, std::vector<Point_id>>;

// The holes with their loops in original ids.
std::set<Hole_key> holes_of(const Detection& detection, const std::vector<Point_id>& original_id)
{
  std::set<Hole_key> holes;
  for (const Detected_loop& hole : detection.loops) {
    std::vector<Point_id> loop;
    for (Point_id p : hole.boundary().vertices)
      loop.push_back(original_id[p]);
    holes.emplace(hole.type, canonical(loop));
  }
  return holes;
}

// Runs both orders and compares; `points` is the cloud in its original order.
void check_permutation_invariance(const Point_coordinates& points, Detection_method method,
                                  std::size_t expected_holes)
{
  Detection_options options;
  options.method = method;
  std::vector<Point_id> identity(points.size());
  std::iota(identity.begin(), identity.end(), Point_id(0));
  const Detection reference = detect_holes_in_coordinates(points, options);
  const std::set<Hole_key> expected = holes_of(reference, identity);
  REQUIRE(expected.size() == expected_holes);

  for (const std::uint64_t seed : {1u, 2u}) {
    const std::vector<Point_id> original_id = shuffled_ids(points.size(), seed);
    Point_coordinates permuted;
    for (Point_id p : original_id)
      permuted.push_back(points[p]);
    const Detection detection = detect_holes_in_coordinates(permuted, options);
    CAPTURE(seed, to_string(method));
    CHECK(holes_of(detection, original_id) == expected);
    std::set<Point_id> boundary;
    for (Point_id p : detection.per_point.boundary_points)
      boundary.insert(original_id[p]);
    CHECK(boundary == std::set<Point_id>(reference.per_point.boundary_points.begin(),
                                         reference.per_point.boundary_points.end()));
  }
}

} // namespace

TEST_CASE("detect_holes_in_coordinates: a permuted cloud gives the same holes", "[determinism]")
{
  // Three holes and the outer border (the topology alone sees no outer border).
  check_permutation_invariance(cloud(), Detection_method::combined, 4);
  check_permutation_invariance(cloud(), Detection_method::feature, 4);
  check_permutation_invariance(cloud(), Detection_method::topological, 3);
}

// The larger of the two directed Hausdorff distances between the vertex sets (in the plane).
double hausdorff(const Point_coordinates& points, const std::vector<Point_id>& a,
                 const std::vector<Point_id>& b)
{
  const auto directed = [&points](const std::vector<Point_id>& from,
                                  const std::vector<Point_id>& to) {
    double worst = 0;
    for (Point_id p : from) {
      double best = std::numeric_limits<double>::infinity();
      for (Point_id q : to)
        best = std::min(best, std::hypot(points[p][0] - points[q][0], points[p][1] - points[q][1]));
      worst = std::max(worst, best);
    }
    return worst;
  };
  return std::max(directed(a, b), directed(b, a));
}

TEST_CASE("detect_holes_in_coordinates: a permuted exact grid gives the same holes up to ties",
          "[determinism]")
{
  // No jitter: boundary-graph edges tie exactly in weight, and the id tie-break picks among
  // them, so the outer border may take other, equally good corner cuts (measured: 85 or 93
  // vertices against 128, 10-20 of about 210 boundary points differ). What stays: the holes,
  // their types, the hole's loop exactly, and the border within one diagonal spacing.
  const Point_coordinates grid = test::plane_with_holes(24, 1, {{12, 12, 4.5}}, 1, 0);
  const Detection reference = detect_holes_in_coordinates(grid);
  REQUIRE(reference.loops.size() == 2);
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const std::vector<Point_id> original_id = shuffled_ids(grid.size(), seed);
    Point_coordinates permuted;
    for (Point_id p : original_id)
      permuted.push_back(grid[p]);
    const Detection detection = detect_holes_in_coordinates(permuted);
    CAPTURE(seed);
    REQUIRE(detection.loops.size() == reference.loops.size());
    for (const Detected_loop& expected : reference.loops) {
      const auto same_type = std::find_if(
          detection.loops.begin(), detection.loops.end(),
          [&expected](const Detected_loop& hole) { return hole.type == expected.type; });
      REQUIRE(same_type != detection.loops.end());
      std::vector<Point_id> loop;
      for (Point_id p : same_type->boundary().vertices)
        loop.push_back(original_id[p]);
      CAPTURE(to_string(expected.type));
      if (expected.type == Loop_type::outer)
        CHECK(hausdorff(grid, loop, expected.boundary().vertices) <= std::sqrt(2.0) + 1e-9);
      else
        CHECK(canonical(loop) == canonical(expected.boundary().vertices));
    }
  }
}
