// The holebench scores on hand-made detections of a unit grid with two square holes, whose
// values follow from counting grid points: perfect, empty, everything, a shifted loop, a loop
// over two holes, open loops, votes and a hole given by its axis only.
#include <holes3d/core/neighborhood_graph.h>
#include <holes3d/core/spacing.h>
#include <holes3d/tools/evaluation.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace holes3d;
using namespace holes3d::tools;

namespace {

/// A W x H grid of spacing 1 in the plane z = 0 without the points of the removed boxes.
class Grid_scene
{
public:
  struct Box
  {
    int x0, y0, x1, y1;
  };

  Grid_scene(int width, int height, std::vector<Box> holes) : width_(width), height_(height)
  {
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        bool removed = false;
        for (const Box& b : holes)
          removed = removed || (x >= b.x0 && x <= b.x1 && y >= b.y0 && y <= b.y1);
        if (removed)
          continue;
        ids_[{x, y}] = static_cast<Point_id>(points_.size());
        points_.push_back({double(x), double(y), 0.0});
      }
  }

  const Point_coordinates& points() const { return points_; }
  Point_id id(int x, int y) const { return ids_.at({x, y}); }

  /// The points on the perimeter of the box (x0, y0) - (x1, y1), counter-clockwise from
  /// (x0, y0), shifted by (dx, dy).
  std::vector<Point_id> ring(const Box& b, int dx = 0, int dy = 0) const
  {
    std::vector<Point_id> ring;
    for (int x = b.x0; x < b.x1; ++x)
      ring.push_back(id(x + dx, b.y0 + dy));
    for (int y = b.y0; y < b.y1; ++y)
      ring.push_back(id(b.x1 + dx, y + dy));
    for (int x = b.x1; x > b.x0; --x)
      ring.push_back(id(x + dx, b.y1 + dy));
    for (int y = b.y1; y > b.y0; --y)
      ring.push_back(id(b.x0 + dx, y + dy));
    return ring;
  }

  Box border() const { return {0, 0, width_ - 1, height_ - 1}; }

private:
  int width_, height_;
  Point_coordinates points_;
  std::map<std::pair<int, int>, Point_id> ids_;
};

Ground_truth_hole hole(std::int64_t id, Loop_type type, std::vector<Point_id> rim)
{
  Ground_truth_hole h;
  h.id = id;
  h.type = type;
  h.rim = std::move(rim);
  return h;
}

std::vector<Point_id> union_of(const std::vector<std::vector<Point_id>>& sets)
{
  std::vector<Point_id> all;
  for (const auto& s : sets)
    all.insert(all.end(), s.begin(), s.end());
  return all;
}

/// 40 x 30 grid; holes A (x 8-13, y 7-12) and B (x 26-31, y 7-12); rims are the rings around
/// them, one spacing out, and the grid's border.
struct Two_holes
{
  const Grid_scene::Box a{8, 7, 13, 12}, b{26, 7, 31, 12};
  const Grid_scene::Box ring_a{7, 6, 14, 13}, ring_b{25, 6, 32, 13};
  const Grid_scene grid{40, 30, {a, b}};
  const std::vector<Point_id> rim_a = grid.ring(ring_a), rim_b = grid.ring(ring_b),
                              rim_outer = grid.ring(grid.border());
  Ground_truth truth{"two holes",
                     {hole(0, Loop_type::outer, rim_outer), hole(1, Loop_type::surface, rim_a),
                      hole(2, Loop_type::physical, rim_b)}};

  std::vector<Scored_loop> perfect_loops() const
  {
    return {
        {Loop_type::outer, rim_outer}, {Loop_type::surface, rim_a}, {Loop_type::physical, rim_b}};
  }
};

} // namespace

TEST_CASE("median_nearest_neighbor_spacing: grid, duplicates and too few points", "[evaluation]")
{
  const Grid_scene grid(5, 4, {});
  CHECK(median_nearest_neighbor_spacing(grid.points()) == Approx(1));
  // Three of four points coincide: the median nearest distance is 0.
  CHECK(median_nearest_neighbor_spacing({{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {5, 0, 0}}) == 0);
  // Even count: the mean of the two middle values (1 and 3).
  CHECK(median_nearest_neighbor_spacing({{0, 0, 0}, {1, 0, 0}, {4, 0, 0}, {20, 0, 0}}) ==
        Approx(2));
  CHECK_THROWS_AS(median_nearest_neighbor_spacing({{0, 0, 0}}), std::invalid_argument);
}

TEST_CASE("sampling_irregularity: regular, graded and random sampling", "[evaluation]")
{
  const auto irregularity = [](const Point_coordinates& points) {
    return sampling_irregularity(points, build_neighborhood(points).graph);
  };
  CHECK(irregularity(Grid_scene(30, 30, {}).points()) == Approx(0).margin(1e-6));
  // Scan lines 2 apart whose rays spread by 3 % a step (0.5 to 1.6): the nearest distances
  // vary by a third about their mean across the cloud, yet locally the sampling is nearly as
  // regular as the grid.
  Point_coordinates graded;
  for (int line = 0; line < 20; ++line) {
    double x = 0;
    for (int ray = 0; ray < 40; ++ray, x += 0.5 * std::pow(1.03, ray))
      graded.push_back({x, 2.0 * line, 0});
  }
  CHECK(irregularity(graded) < 0.05);
  // Uniform random points: the nearest distance's spread of a Poisson process (0.52).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(0, 40);
  Point_coordinates uniform(2000);
  for (auto& p : uniform)
    p = {coordinate(random), coordinate(random), 0};
  CHECK(irregularity(uniform) == Approx(0.5).margin(0.08));
  const Point_coordinates two = {{0, 0, 0}, {1, 0, 0}};
  CHECK_THROWS_AS(sampling_irregularity(graded, build_neighborhood(two).graph),
                  std::invalid_argument);
}

TEST_CASE("evaluate_detection: perfect detection scores 1 everywhere", "[evaluation]")
{
  const Two_holes scene;
  const std::vector<Scored_loop> loops = scene.perfect_loops();
  const Evaluation e =
      evaluate_detection(scene.grid.points(), scene.truth,
                         union_of({scene.rim_a, scene.rim_b, scene.rim_outer}), loops);
  CHECK(e.spacing == Approx(1));
  CHECK(e.tolerance == Approx(2));
  CHECK(e.boundary.false_positives == 0);
  CHECK(*e.boundary.precision == 1);
  CHECK(*e.boundary.recall == 1);
  CHECK(*e.boundary.f1 == 1);
  CHECK(*e.boundary.exact_precision == 1);
  CHECK(e.ground_truth_holes == 2);
  CHECK(e.matched_holes == 2);
  CHECK(*e.hole_recall == 1);
  CHECK(*e.hole_recall_covered == 1);
  CHECK(e.outer_matched == 1);
  CHECK(e.false_loops == 0);
  CHECK(e.duplicate_loops == 0);
  CHECK(*e.loop_precision == 1);
  CHECK(*e.hole_f1 == 1);
  CHECK(*e.class_accuracy == 1);
  CHECK(*e.strict_accuracy == 1);
  CHECK(*e.outer_label_accuracy == 1);
  CHECK(*e.closed_fraction == 1);
  CHECK(*e.mean_continuity == 1);
  CHECK(*e.combined == 1);
  REQUIRE(e.holes.size() == 3);
  CHECK(*e.holes[2].coverage == 1);
  CHECK(*e.holes[2].predicted == Loop_type::physical);
}

TEST_CASE("evaluate_detection: empty detection recalls nothing and has no false loops",
          "[evaluation]")
{
  const Two_holes scene;
  const Evaluation e = evaluate_detection(scene.grid.points(), scene.truth, std::vector<Point_id>{},
                                          std::vector<Scored_loop>{});
  CHECK(e.boundary.detected == 0);
  CHECK_FALSE(e.boundary.precision.has_value()); // nothing detected: undefined
  CHECK(*e.boundary.recall == 0);
  CHECK_FALSE(e.boundary.f1.has_value());
  CHECK(e.matched_holes == 0);
  CHECK(*e.hole_recall == 0);
  CHECK(e.false_loops == 0);
  CHECK_FALSE(e.loop_precision.has_value());
  CHECK(*e.hole_f1 == 0);
  CHECK_FALSE(e.class_accuracy.has_value());
  CHECK_FALSE(e.closed_fraction.has_value());
  CHECK(*e.combined == 0); // the hole F1 only
}

TEST_CASE("evaluate_detection: every point detected, precision is the near fraction",
          "[evaluation]")
{
  // 10 x 10 grid whose border ring (36 points) is the only rim: with tolerance 2 every point
  // but the 4 x 4 centre (3 or more from the border) is near it.
  const Grid_scene grid(10, 10, {});
  const Ground_truth truth{"border", {hole(0, Loop_type::outer, grid.ring(grid.border()))}};
  std::vector<Point_id> all(grid.points().size());
  for (std::size_t i = 0; i < all.size(); ++i)
    all[i] = static_cast<Point_id>(i);
  const Evaluation e = evaluate_detection(grid.points(), truth, all, std::nullopt);
  CHECK(e.boundary.true_positives == 84);
  CHECK(e.boundary.false_positives == 16);
  CHECK(*e.boundary.precision == Approx(0.84));
  CHECK(*e.boundary.recall == 1);
  CHECK(*e.boundary.f1 == Approx(2 * 0.84 / 1.84));
  CHECK(e.boundary.false_positive_rate == Approx(0.16));
  CHECK(*e.boundary.exact_precision == Approx(0.36));
  CHECK_FALSE(e.has_loops);
  CHECK(*e.combined == Approx(2 * 0.84 / 1.84)); // the point F1 only
}

TEST_CASE("evaluate_detection: a loop shifted beyond the tolerance is a false loop", "[evaluation]")
{
  const Two_holes scene;
  // Ring A moved 12 up: 5 or more from every rim.
  const std::vector<Point_id> shifted = scene.grid.ring(scene.ring_a, 0, 12);
  const Evaluation e = evaluate_detection(scene.grid.points(), scene.truth, std::nullopt,
                                          std::vector<Scored_loop>{{Loop_type::surface, shifted}});
  CHECK(e.boundary_from_loops);
  CHECK(e.boundary.true_positives == 0);
  CHECK(*e.boundary.precision == 0);
  REQUIRE(e.loops.size() == 1);
  CHECK_FALSE(e.loops[0].match.has_value());
  CHECK(*e.loops[0].best_fraction == 0);
  CHECK(e.loops[0].merged.empty());
  CHECK(e.loops[0].closed); // still a closed loop
  CHECK(e.false_loops == 1);
  CHECK(e.merged_loops == 0);
  CHECK(e.matched_holes == 0);
  CHECK(*e.loop_precision == 0);
  CHECK(*e.hole_f1 == 0);
}

TEST_CASE("evaluate_detection: one loop over two holes is a merged false loop", "[evaluation]")
{
  const Two_holes scene;
  // Equal rings: half of the loop on each rim, below the 60 % of a match.
  REQUIRE(scene.rim_a.size() == scene.rim_b.size());
  const std::vector<Point_id> both = union_of({scene.rim_a, scene.rim_b});
  const Evaluation e = evaluate_detection(scene.grid.points(), scene.truth, std::nullopt,
                                          std::vector<Scored_loop>{{Loop_type::surface, both}});
  REQUIRE(e.loops.size() == 1);
  CHECK_FALSE(e.loops[0].match.has_value());
  CHECK(*e.loops[0].best_fraction == Approx(0.5));
  CHECK(e.loops[0].merged == std::vector<std::int64_t>{1, 2});
  CHECK(e.false_loops == 1);
  CHECK(e.merged_loops == 1);
  CHECK(e.matched_holes == 0);
  // One step of the 55, (7, 7) -> (25, 6), jumps between the rings; the closing step, from
  // (25, 7) back to (7, 6), opens the loop.
  CHECK_FALSE(e.loops[0].closed);
  CHECK(e.loops[0].continuity == Approx(54.0 / 55.0));
  CHECK(e.loops[0].max_step == Approx(std::sqrt(325.0)));
  CHECK(e.loops[0].closing_gap == Approx(std::sqrt(325.0)));
}

TEST_CASE("evaluate_detection: closure and continuity of open loops", "[evaluation]")
{
  const Two_holes scene;
  // Ring A runs counter-clockwise from (7, 6) and ends up the left side at (7, 7).
  std::vector<Point_id> gap_of_5 = scene.rim_a, gap_of_2 = scene.rim_a;
  gap_of_5.resize(scene.rim_a.size() - 4); // last kept (7, 11)
  gap_of_2.resize(scene.rim_a.size() - 1); // last kept (7, 8)
  const Evaluation e = evaluate_detection(
      scene.grid.points(), scene.truth, std::nullopt,
      std::vector<Scored_loop>{{Loop_type::surface, gap_of_5}, {Loop_type::surface, gap_of_2}});
  REQUIRE(e.loops.size() == 2);
  CHECK(e.loops[0].closing_gap == Approx(5));
  CHECK_FALSE(e.loops[0].closed);
  CHECK(e.loops[1].closing_gap == Approx(2));
  CHECK(e.loops[1].closed);
  CHECK(*e.closed_fraction == Approx(0.5));
  CHECK(e.loops[0].continuity == 1); // the closing step does not count
  // Both match hole A: one duplicate; coverage of the union is complete.
  CHECK(e.holes[1].loops == 2);
  CHECK(e.duplicate_loops == 1);
  CHECK(*e.holes[1].coverage == 1);
  CHECK(*e.matched_closed_fraction == Approx(0.5));
}

TEST_CASE("evaluate_detection: the type is the size-weighted vote, accept_types count",
          "[evaluation]")
{
  Two_holes scene;
  const std::vector<Point_id> part(scene.rim_a.begin(), scene.rim_a.begin() + 8);
  // Hole A: 28 points say physical, 8 say surface. Hole B: outer, accepted by accept_types.
  scene.truth.holes[2].accept_types = {Loop_type::physical, Loop_type::outer};
  const Evaluation e = evaluate_detection(scene.grid.points(), scene.truth, std::nullopt,
                                          std::vector<Scored_loop>{
                                              {Loop_type::surface, part},
                                              {Loop_type::physical, scene.rim_a},
                                              {Loop_type::outer, scene.rim_b},
                                          });
  CHECK(*e.holes[1].predicted == Loop_type::physical);
  CHECK_FALSE(*e.holes[1].correct);
  CHECK(*e.holes[2].predicted == Loop_type::outer);
  CHECK(*e.holes[2].correct);
  CHECK_FALSE(*e.holes[2].strict_correct);
  CHECK(*e.class_accuracy == Approx(0.5));
  CHECK(*e.strict_accuracy == 0);
  CHECK_FALSE(e.outer_label_accuracy.has_value()); // the outer border is not matched
  CHECK(e.confusion == std::vector<std::pair<std::string, std::size_t>>{{"physical->outer", 1},
                                                                        {"surface->physical", 1}});
  // A small fragment matches too (the README's caveat): its coverage tells.
  const Evaluation fragment =
      evaluate_detection(scene.grid.points(), scene.truth, std::nullopt,
                         std::vector<Scored_loop>{{Loop_type::surface, part}});
  CHECK(fragment.matched_holes == 1);
  CHECK(fragment.matched_covered == 0);
  // The 8 points, (7..14, 6), cover 12 of the 28: the bottom side, (14, 7..8), (7, 7..8).
  CHECK(*fragment.holes[1].coverage == Approx(12.0 / 28.0));
}

TEST_CASE("evaluate_detection: a hole given by its axis matches a loop winding once",
          "[evaluation]")
{
  Two_holes scene;
  Ground_truth_hole axis_only = hole(7, Loop_type::physical, {});
  axis_only.rim_role = Rim_role::none;
  axis_only.match_by_rim = false;
  axis_only.match_by_winding = Winding_match{{10.5, 9.5, 0}, {0, 0, 2}, 5, 1};
  scene.truth.holes = {axis_only};
  std::vector<Point_id> twice = union_of({scene.rim_a, scene.rim_a});
  const Evaluation e = evaluate_detection(scene.grid.points(), scene.truth, std::nullopt,
                                          std::vector<Scored_loop>{
                                              {Loop_type::physical, scene.rim_a},
                                              {Loop_type::physical, twice},
                                              {Loop_type::physical, scene.rim_b},
                                          });
  CHECK(e.loops[0].matched_by_winding);
  CHECK(e.loops[0].match == std::optional<std::size_t>(0));
  CHECK_FALSE(e.loops[1].match.has_value()); // winds twice
  CHECK_FALSE(e.loops[2].match.has_value()); // around another axis
  CHECK(e.ground_truth_holes == 1);
  CHECK(*e.hole_recall == 1);
  CHECK_FALSE(e.holes[0].coverage.has_value());
  CHECK(e.matched_covered == 1); // nothing to cover
  CHECK(*e.class_accuracy == 1);
  CHECK_FALSE(e.boundary.recall.has_value()); // no required rim
  CHECK(*e.boundary.precision == 0);
}

TEST_CASE("evaluate_detection: crease rims are neutral, optional holes are not counted",
          "[evaluation]")
{
  Two_holes scene;
  scene.truth.holes[1].rim_role = Rim_role::crease;
  scene.truth.holes[2].optional = true;
  const std::vector<Scored_loop> loops = scene.perfect_loops();
  const Evaluation e =
      evaluate_detection(scene.grid.points(), scene.truth, union_of({scene.rim_a}), loops);
  CHECK(e.boundary.neutral == scene.rim_a.size());
  CHECK(e.boundary.true_positives == 0);
  CHECK_FALSE(e.boundary.precision.has_value());
  CHECK(e.ground_truth_holes == 1);
  CHECK(e.false_loops == 0); // the loop on the optional hole matches it
  CHECK(e.matched_holes == 1);
}

TEST_CASE("evaluate_detection: bad arguments", "[evaluation]")
{
  const Two_holes scene;
  const auto n = static_cast<Point_id>(scene.grid.points().size());
  CHECK_THROWS_AS(evaluate_detection(scene.grid.points(), scene.truth, std::nullopt, std::nullopt),
                  std::invalid_argument);
  CHECK_THROWS_AS(
      evaluate_detection(scene.grid.points(), scene.truth, std::vector<Point_id>{n}, std::nullopt),
      std::invalid_argument);
  CHECK_THROWS_AS(evaluate_detection(scene.grid.points(), scene.truth, std::nullopt,
                                     std::vector<Scored_loop>{{Loop_type::surface, {}}}),
                  std::invalid_argument);
  Ground_truth bad_rim = scene.truth;
  bad_rim.holes[0].rim.push_back(n);
  CHECK_THROWS_AS(
      evaluate_detection(scene.grid.points(), bad_rim, std::vector<Point_id>{}, std::nullopt),
      std::invalid_argument);
  Evaluation_options options;
  options.match_fraction = 0;
  CHECK_THROWS_AS(evaluate_detection(scene.grid.points(), scene.truth, std::vector<Point_id>{},
                                     std::nullopt, options),
                  std::invalid_argument);
}
