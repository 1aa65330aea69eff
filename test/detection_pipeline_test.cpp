// The detection pipeline (ALGORITHMS.md sections 0-6) on a plane with holes: every hole and the
// outer border as closed loops on their rims, by each method; its bookkeeping; determinism.
#include <holes3d/core/detection.h>
#include <holes3d/core/option_choices.h>
#include <holes3d/core/spatial_order.h>

#include <holes3d/tools/synthetic_scenes.h>

#include "support/clouds.h"
#include "support/loop_geometry.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <iterator>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace holes3d;

namespace {

constexpr double side = 36, spacing = 1;

const std::vector<test::Disc>& true_holes()
{
  static const std::vector<test::Disc> holes = {
      {9, 9, 3.5}, {26, 10, 4}, {12, 26, 4.5}, {26, 26, 3.5}};
  return holes;
}

const Point_coordinates& cloud()
{
  static const Point_coordinates points = test::plane_with_holes(side, spacing, true_holes(), 5);
  return points;
}

Detection detect(Detection_method method, Boundary_kind kind = Boundary_kind::tightest,
                 Execution execution = Execution::sequential)
{
  Detection_options options;
  options.method = method;
  options.boundary = kind;
  return detect_holes_in_coordinates(cloud(), options, nullptr, execution);
}

/// Every vertex within 2 spacings of the rim circle of `hole`.
bool on_rim(const std::vector<Point_id>& loop, const test::Disc& hole)
{
  const Point_coordinates& points = cloud();
  return !loop.empty() && std::all_of(loop.begin(), loop.end(), [&](Point_id p) {
    return std::abs(std::hypot(points[p][0] - hole.x, points[p][1] - hole.y) - hole.radius) <=
           2 * spacing;
  });
}

/// Every vertex within 2 spacings of the square's border.
bool on_border(const std::vector<Point_id>& loop)
{
  const Point_coordinates& points = cloud();
  return !loop.empty() && std::all_of(loop.begin(), loop.end(), [&](Point_id p) {
    const auto& x = points[p];
    return std::min({x[0], x[1], side - x[0], side - x[1]}) <= 2 * spacing;
  });
}

/// For each true hole, the index of the one detected hole whose chosen boundary is on its rim
/// (checked to be unique); the outer border's index last.
std::vector<std::size_t> match(const Detection& detection, bool with_outer)
{
  std::vector<std::size_t> matched;
  for (const test::Disc& hole : true_holes()) {
    std::vector<std::size_t> on;
    for (std::size_t h = 0; h < detection.loops.size(); ++h)
      if (on_rim(detection.loops[h].boundary().vertices, hole))
        on.push_back(h);
    CAPTURE(hole.x, hole.y, hole.radius);
    REQUIRE(on.size() == 1);
    CHECK(detection.loops[on[0]].type == Loop_type::surface);
    matched.push_back(on[0]);
  }
  if (with_outer) {
    std::vector<std::size_t> outer;
    for (std::size_t h = 0; h < detection.loops.size(); ++h)
      if (detection.loops[h].type == Loop_type::outer)
        outer.push_back(h);
    REQUIRE(outer.size() == 1);
    CHECK(on_border(detection.loops[outer[0]].boundary().vertices));
    matched.push_back(outer[0]);
  }
  CHECK(std::set<std::size_t>(matched.begin(), matched.end()).size() == matched.size());
  CHECK(detection.loops.size() == matched.size()); // no false loops
  return matched;
}

const Loop_boundary* get(const Detected_loop& hole, Boundary_kind kind)
{
  const std::optional<Loop_boundary>& b = kind == Boundary_kind::minimal       ? hole.minimal
                                          : kind == Boundary_kind::constricted ? hole.constricted
                                                                               : hole.search;
  return b ? &*b : nullptr;
}

bool same_metrics(const Loop_metrics& a, const Loop_metrics& b)
{
  const double x[] = {a.mean_probability,
                      a.interior_occupancy,
                      a.data_side,
                      a.data_side_spread,
                      a.empty_radius,
                      a.length,
                      a.area,
                      a.plane_rms,
                      a.longest_step};
  const double y[] = {b.mean_probability,
                      b.interior_occupancy,
                      b.data_side,
                      b.data_side_spread,
                      b.empty_radius,
                      b.length,
                      b.area,
                      b.plane_rms,
                      b.longest_step};
  return std::memcmp(x, y, sizeof x) == 0 && a.vertex_count == b.vertex_count &&
         a.interior_points == b.interior_points && a.closed == b.closed &&
         a.plane_point == b.plane_point && a.plane_normal == b.plane_normal;
}

bool same_boundary(const std::optional<Loop_boundary>& a, const std::optional<Loop_boundary>& b)
{
  return a.has_value() == b.has_value() &&
         (!a || (a->vertices == b->vertices && same_metrics(a->metrics, b->metrics)));
}

/// Whether point q links to the reported boundary on structured sampling: it and its two
/// max-angle vertices are above the lower of the two thresholds.
bool links(const Detection& detection, Point_id q)
{
  const auto& criteria = detection.per_point.criteria;
  const double low =
      std::min(detection.options.threshold, detection.options.structured_link_threshold);
  return criteria[q].probability > low &&
         criteria[criteria[q].max_angle_vertices[0]].probability > low &&
         criteria[criteria[q].max_angle_vertices[1]].probability > low;
}

void check_bookkeeping(const Detection& detection, const Point_coordinates& points = cloud())
{
  const std::size_t n = points.size();
  // The boundary points, ascending (header): the vertices of each reported boundary (rimless
  // holes excepted), of its hole's search loop and of the open chains, and the boundary points
  // within rim_band_factor spacings of such a vertex.
  std::set<Point_id> on_loops;
  for (const Detected_loop& hole : detection.loops) {
    if (!hole.rimless)
      on_loops.insert(hole.boundary().vertices.begin(), hole.boundary().vertices.end());
    if (hole.search)
      on_loops.insert(hole.search->vertices.begin(), hole.search->vertices.end());
  }
  for (const std::vector<Point_id>& chain : detection.open_chains)
    on_loops.insert(chain.begin(), chain.end());
  const double reach =
      detection.options.rim_band_factor * detection.diagnostics.scale.average_spacing;
  std::vector<Point_id> expected;
  for (Point_id q = 0; q < n; ++q)
    if (on_loops.count(q) || (detection.per_point.candidates.is_candidate[q] &&
                              std::any_of(on_loops.begin(), on_loops.end(), [&](Point_id p) {
                                const auto &a = points[p], &b = points[q];
                                return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) +
                                                 (a[1] - b[1]) * (a[1] - b[1]) +
                                                 (a[2] - b[2]) * (a[2] - b[2])) <= reach;
                              })))
      expected.push_back(q);
  // On structured sampling, and the points linked to those within epsilon through candidates
  // at the link threshold.
  if (detection.diagnostics.sampling_irregularity <
      detection.options.structured_sampling_irregularity) {
    std::vector<char> reported(n, 0);
    for (Point_id q : expected)
      reported[q] = 1;
    const double epsilon = detection.diagnostics.scale.epsilon;
    for (std::size_t head = 0; head < expected.size(); ++head)
      for (Point_id q = 0; q < n; ++q) {
        const auto &a = points[expected[head]], &b = points[q];
        if (!reported[q] && links(detection, q) &&
            std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) <= epsilon) {
          reported[q] = 1;
          expected.push_back(q);
        }
      }
    std::sort(expected.begin(), expected.end());
  }
  CHECK(detection.per_point.boundary_points == expected);
  // loop_of_point: the first hole whose reported loop holds the point, else -1.
  REQUIRE(detection.per_point.loop_of_point.size() == n);
  for (Point_id p = 0; p < n; ++p) {
    std::int32_t first = -1;
    for (std::size_t h = 0; h < detection.loops.size() && first < 0; ++h) {
      const auto& v = detection.loops[h].boundary().vertices;
      if (std::find(v.begin(), v.end(), p) != v.end())
        first = static_cast<std::int32_t>(h);
    }
    CHECK(detection.per_point.loop_of_point[p] == first);
  }
  // Deterministic order: by smallest vertex of the chosen loop.
  for (std::size_t h = 0; h + 1 < detection.loops.size(); ++h) {
    const auto& a = detection.loops[h].boundary().vertices;
    const auto& b = detection.loops[h + 1].boundary().vertices;
    CHECK(*std::min_element(a.begin(), a.end()) < *std::min_element(b.begin(), b.end()));
  }
  for (const Detected_loop& hole : detection.loops) {
    CHECK(hole.chosen != Boundary_kind::tightest);
    REQUIRE(get(hole, hole.chosen) != nullptr);
    CHECK(&hole.boundary() == get(hole, hole.chosen));
    CHECK(hole.boundary().metrics.closed);
    CHECK(hole.boundary().metrics.vertex_count == hole.boundary().vertices.size());
    CHECK(hole.minimal.has_value() == hole.constricted.has_value());
  }
  CHECK(detection.per_point.criteria.size() == n);
  CHECK(detection.per_point.normals.size() == n);
  CHECK(detection.per_point.candidates.is_candidate.size() == n);
}

} // namespace

TEST_CASE("detect_holes_in_coordinates: combined and feature find every hole and the border",
          "[loops]")
{
  for (Detection_method method : {Detection_method::combined, Detection_method::feature}) {
    CAPTURE(to_string(method));
    const Detection detection = detect(method);
    const std::vector<std::size_t> matched = match(detection, true);
    check_bookkeeping(detection);
    for (const Detected_loop& hole : detection.loops) {
      CHECK_FALSE(hole.rimless);
      REQUIRE(hole.search.has_value());
      CHECK(hole.search->metrics.closed);
    }
    const Detected_loop& outer = detection.loops[matched.back()];
    CHECK(outer.boundary().metrics.interior_occupancy > 0.5);
    CHECK(outer.boundary().metrics.data_side > 0.5);
    for (std::size_t i = 0; i < true_holes().size(); ++i) {
      const Loop_metrics& metrics = detection.loops[matched[i]].boundary().metrics;
      CHECK(metrics.interior_occupancy < 0.5);
      CHECK(metrics.data_side < -0.5);
    }
    if (method == Detection_method::combined) {
      REQUIRE(detection.diagnostics.betti_0);
      REQUIRE(detection.diagnostics.betti_1);
      CHECK(*detection.diagnostics.betti_0 == 1);
      CHECK(*detection.diagnostics.betti_1 == true_holes().size());
      // The topology sees each hole: each has its minimal and constricted boundaries.
      for (std::size_t i = 0; i < true_holes().size(); ++i) {
        const Detected_loop& hole = detection.loops[matched[i]];
        REQUIRE(hole.minimal.has_value());
        CHECK(on_rim(hole.minimal->vertices, true_holes()[i]));
        CHECK(on_rim(hole.search->vertices, true_holes()[i]));
      }
      CHECK_FALSE(outer.minimal.has_value());
    } else {
      CHECK_FALSE(detection.diagnostics.betti_0);
      CHECK_FALSE(detection.diagnostics.betti_1);
      for (const Detected_loop& hole : detection.loops) {
        CHECK(hole.chosen == Boundary_kind::search);
        CHECK_FALSE(hole.minimal.has_value());
      }
    }
  }
}

TEST_CASE("detect_holes_in_coordinates: the rim band is the candidates within rim_band_factor "
          "spacings of a loop",
          "[loops]")
{
  // Strongly jittered: rims two or three points wide, candidates beside the loops.
  const Point_coordinates points = test::plane_with_holes(side, spacing, true_holes(), 7, 0.5);
  std::vector<Point_id> narrower;
  for (double factor : {0.0, 1.0, 1.75, 3.0}) {
    CAPTURE(factor);
    Detection_options options;
    options.rim_band_factor = factor;
    const Detection detection = detect_holes_in_coordinates(points, options);
    check_bookkeeping(detection, points);
    const std::vector<Point_id>& band = detection.per_point.boundary_points;
    // A wider band holds every point of a narrower one, and more.
    CHECK(std::includes(band.begin(), band.end(), narrower.begin(), narrower.end()));
    CHECK(band.size() > narrower.size());
    narrower = band;
  }
}

TEST_CASE("detect_holes_in_coordinates: the topological method finds the holes, not the border",
          "[loops]")
{
  const Detection detection = detect(Detection_method::topological);
  match(detection, false);
  check_bookkeeping(detection);
  CHECK(detection.diagnostics.searches == 0);
  for (const Detected_loop& hole : detection.loops) {
    CHECK(hole.type == Loop_type::surface);
    CHECK(hole.minimal.has_value());
    CHECK(hole.constricted.has_value());
    CHECK_FALSE(hole.search.has_value());
    CHECK(hole.chosen != Boundary_kind::search);
  }
}

TEST_CASE("detect_holes_in_coordinates: seeded extraction searches less than unseeded", "[loops]")
{
  const Detection combined = detect(Detection_method::combined);
  const Detection feature = detect(Detection_method::feature);
  CHECK(combined.diagnostics.searches > 0);
  CHECK(combined.diagnostics.searches < feature.diagnostics.searches);
  // The same boundary graph, and the same loops from both.
  CHECK(combined.diagnostics.boundary_graph_edges == feature.diagnostics.boundary_graph_edges);
  REQUIRE(combined.loops.size() == feature.loops.size());
  std::set<std::set<Point_id>> from_combined, from_feature;
  for (const Detected_loop& hole : combined.loops)
    from_combined.insert({hole.search->vertices.begin(), hole.search->vertices.end()});
  for (const Detected_loop& hole : feature.loops)
    from_feature.insert({hole.search->vertices.begin(), hole.search->vertices.end()});
  CHECK(from_combined == from_feature);
}

TEST_CASE("detect_holes_in_coordinates: which boundary is reported", "[loops]")
{
  const Detection tightest = detect(Detection_method::combined);
  const std::vector<std::size_t> matched = match(tightest, true);
  // The default: the shortest closed boundary whose vertices are (90 %) boundary points and
  // that has at least half the vertices of the fullest such boundary (a coarser one cuts
  // across the rim); only when there is none, the shortest of them.
  std::size_t coarse_passed_over = 0;
  for (const Detected_loop& hole : tightest.loops) {
    std::vector<const Loop_boundary*> on_rim;
    std::size_t most_vertices = 0;
    for (Boundary_kind kind :
         {Boundary_kind::minimal, Boundary_kind::search, Boundary_kind::constricted}) {
      const Loop_boundary* b = get(hole, kind);
      if (!b || !b->metrics.closed)
        continue;
      std::size_t on = 0;
      for (Point_id p : b->vertices)
        on += tightest.per_point.candidates.is_candidate[p];
      if (10 * on >= 9 * b->vertices.size()) {
        on_rim.push_back(b);
        most_vertices = std::max(most_vertices, b->vertices.size());
      }
    }
    const Loop_metrics& reported = hole.boundary().metrics;
    if (!on_rim.empty())
      CHECK(2 * hole.boundary().vertices.size() >= most_vertices);
    for (const Loop_boundary* b : on_rim) {
      if (2 * b->vertices.size() >= most_vertices)
        CHECK(reported.length <= b->metrics.length);
      else
        coarse_passed_over += b->metrics.length < reported.length;
    }
  }
  // The constriction of the smallest hole cuts across its rim on this cloud.
  CHECK(coarse_passed_over > 0);
  for (Boundary_kind kind :
       {Boundary_kind::minimal, Boundary_kind::search, Boundary_kind::constricted}) {
    CAPTURE(to_string(kind));
    const Detection chosen = detect(Detection_method::combined, kind);
    match(chosen, true);
    check_bookkeeping(chosen);
    REQUIRE(chosen.loops.size() == tightest.loops.size());
    std::size_t with_kind = 0;
    for (const Detected_loop& hole : chosen.loops) {
      const Loop_boundary* b = get(hole, kind);
      if (b) {
        ++with_kind;
        CHECK(hole.chosen == kind);
        CHECK(hole.boundary().vertices == b->vertices);
      } else {
        CHECK(hole.chosen != kind);
      }
    }
    // Every hole has a search loop; all but the outer border have the topological ones.
    CHECK(with_kind ==
          (kind == Boundary_kind::search ? tightest.loops.size() : tightest.loops.size() - 1));
  }
}

TEST_CASE("detect_holes_in_coordinates: sequential and parallel give identical results",
          "[loops][determinism]")
{
  for (Detection_method method :
       {Detection_method::combined, Detection_method::feature, Detection_method::topological}) {
    CAPTURE(to_string(method));
    const Detection a = detect(method, Boundary_kind::tightest, Execution::sequential);
    const Detection b = detect(method, Boundary_kind::tightest, Execution::parallel);
    CHECK(a.per_point.boundary_points == b.per_point.boundary_points);
    CHECK(a.per_point.loop_of_point == b.per_point.loop_of_point);
    CHECK(a.diagnostics.searches == b.diagnostics.searches);
    CHECK(a.diagnostics.boundary_graph_edges == b.diagnostics.boundary_graph_edges);
    CHECK(a.diagnostics.graph_edges == b.diagnostics.graph_edges);
    CHECK(a.diagnostics.betti_0 == b.diagnostics.betti_0);
    CHECK(a.diagnostics.betti_1 == b.diagnostics.betti_1);
    CHECK(std::memcmp(&a.diagnostics.sampling_irregularity, &b.diagnostics.sampling_irregularity,
                      sizeof(double)) == 0);
    CHECK(a.per_point.normals == b.per_point.normals);
    CHECK(a.per_point.candidates.ids == b.per_point.candidates.ids);
    REQUIRE(a.loops.size() == b.loops.size());
    for (std::size_t h = 0; h < a.loops.size(); ++h) {
      CHECK(a.loops[h].type == b.loops[h].type);
      CHECK(a.loops[h].chosen == b.loops[h].chosen);
      CHECK(same_boundary(a.loops[h].minimal, b.loops[h].minimal));
      CHECK(same_boundary(a.loops[h].constricted, b.loops[h].constricted));
      CHECK(same_boundary(a.loops[h].search, b.loops[h].search));
    }
  }
}

TEST_CASE("detect_holes_in_coordinates: from the scale pass, the result of the points alone",
          "[loops]")
{
  const Detection a = detect(Detection_method::combined);
  // The points as detect_holes_in_coordinates runs them: in their Hilbert order.
  const Spatial_order order(cloud());
  const Point_coordinates arranged = order.arrange(cloud());
  const Detection b =
      detect_holes_in_coordinates(Nearest_neighbors(arranged, Detection_options().neighborhood.k,
                                                    Execution::parallel, Point_order::spatial),
                                  {}, nullptr, Execution::sequential, {}, &order);
  CHECK(a.diagnostics.graph_edges == b.diagnostics.graph_edges);
  CHECK(a.diagnostics.scale.average_spacing == b.diagnostics.scale.average_spacing);
  CHECK(a.per_point.normals == b.per_point.normals);
  CHECK(a.per_point.boundary_points == b.per_point.boundary_points);
  CHECK(a.per_point.loop_of_point == b.per_point.loop_of_point);
  REQUIRE(a.loops.size() == b.loops.size());
  for (std::size_t h = 0; h < a.loops.size(); ++h)
    CHECK(same_boundary(a.loops[h].search, b.loops[h].search));
  Detection_options other_k;
  other_k.neighborhood.k = 12;
  CHECK_THROWS_AS(detect_holes_in_coordinates(Nearest_neighbors(cloud(), 24), other_k),
                  std::invalid_argument);
}

TEST_CASE("detect_holes_in_coordinates: the result does not depend on the points' order",
          "[loops][determinism]")
{
  // The cloud shuffled: shuffled[i] = cloud()[moved[i]].
  const Point_coordinates& points = cloud();
  std::vector<Point_id> moved(points.size());
  for (Point_id i = 0; i < moved.size(); ++i)
    moved[i] = i;
  test::Random random(5);
  for (std::size_t i = moved.size() - 1; i > 0; --i)
    std::swap(moved[i], moved[random.next() % (i + 1)]);
  Point_coordinates shuffled;
  for (Point_id i : moved)
    shuffled.push_back(points[i]);
  const auto renamed = [&](std::vector<Point_id> ids) {
    for (Point_id& p : ids)
      p = moved[p];
    return ids;
  };
  const auto ascending = [](std::vector<Point_id> ids) {
    std::sort(ids.begin(), ids.end());
    return ids;
  };

  const Detection a = detect(Detection_method::combined);
  const Detection b =
      detect_holes_in_coordinates(shuffled, Detection_options(), nullptr, Execution::parallel);
  REQUIRE(a.loops.size() == true_holes().size() + 1);
  // The same loops, with the same vertices in the same order; listed by their smallest id,
  // which the shuffle changes.
  REQUIRE(a.loops.size() == b.loops.size());
  std::vector<std::int32_t> b_loop(a.loops.size(), -1);
  for (std::size_t h = 0; h < a.loops.size(); ++h)
    for (std::size_t g = 0; g < b.loops.size(); ++g)
      if (ascending(a.loops[h].boundary().vertices) ==
          ascending(renamed(b.loops[g].boundary().vertices)))
        b_loop[h] = static_cast<std::int32_t>(g);
  for (std::size_t h = 0; h < a.loops.size(); ++h) {
    CAPTURE(h);
    REQUIRE(b_loop[h] >= 0);
    const Detected_loop &x = a.loops[h], &y = b.loops[static_cast<std::size_t>(b_loop[h])];
    CHECK(x.type == y.type);
    CHECK(x.chosen == y.chosen);
    for (const auto& [from_a, from_b] :
         {std::pair{&x.search, &y.search}, std::pair{&x.minimal, &y.minimal},
          std::pair{&x.constricted, &y.constricted}}) {
      REQUIRE(from_a->has_value() == from_b->has_value());
      if (*from_a)
        CHECK((*from_a)->vertices == renamed((*from_b)->vertices));
    }
  }
  CHECK(a.per_point.boundary_points == ascending(renamed(b.per_point.boundary_points)));
  CHECK(a.per_point.candidates.ids == ascending(renamed(b.per_point.candidates.ids)));
  REQUIRE(b.per_point.criteria.size() == points.size());
  for (Point_id i = 0; i < points.size(); ++i) {
    CAPTURE(i);
    const Point_id p = moved[i];
    const std::int32_t on = a.per_point.loop_of_point[p];
    CHECK((on < 0 ? -1 : b_loop[static_cast<std::size_t>(on)]) == b.per_point.loop_of_point[i]);
    CHECK(a.per_point.normals[p] == b.per_point.normals[i]);
    CHECK(a.per_point.candidates.is_candidate[p] == b.per_point.candidates.is_candidate[i]);
    const Boundary_criteria &x = a.per_point.criteria[p], &y = b.per_point.criteria[i];
    CHECK(x.probability == y.probability);
    CHECK(x.max_angle_vertices[0] == moved[y.max_angle_vertices[0]]);
    CHECK(x.max_angle_vertices[1] == moved[y.max_angle_vertices[1]]);
  }
  CHECK(a.diagnostics.betti_1 == b.diagnostics.betti_1);
  CHECK(a.diagnostics.warnings.size() == b.diagnostics.warnings.size());
}

TEST_CASE("detect_holes_in_coordinates: given normals, progress, and bad options", "[loops]")
{
  const Point_coordinates& points = cloud();
  std::vector<std::string> announced;
  std::vector<double> fractions;
  const Progress_callback progress = [&](const std::string& stage, double fraction) {
    announced.push_back(stage);
    fractions.push_back(fraction);
    return true;
  };
  const Normal_vectors up(points.size(), {0, 0, 1});
  const Detection detection =
      detect_holes_in_coordinates(points, {}, &up, Execution::sequential, progress);
  CHECK(detection.per_point.normals == up);
  CHECK(detection.user_normals);
  CHECK_FALSE(detection.interrupted);
  match(detection, true);
  REQUIRE(!detection.diagnostics.seconds.empty());
  std::vector<std::string> timed;
  for (const auto& [stage, seconds] : detection.diagnostics.seconds) {
    timed.push_back(stage);
    CHECK(seconds >= 0);
  }
  // Each stage as it starts, the minimal cycles again as they advance.
  std::vector<std::string> started = announced;
  started.erase(std::unique(started.begin(), started.end()), started.end());
  CHECK(started == timed);
  CHECK(std::count(announced.begin(), announced.end(), "cycles") > 1);
  CHECK(timed.front() == "neighborhood");
  // The fraction done grows from 0 and stays below 1.
  CHECK(fractions.front() == 0);
  CHECK(std::is_sorted(fractions.begin(), fractions.end()));
  CHECK(fractions.back() < 1);

  // Cancelled at each call in turn: nothing but the options and the stages run so far.
  for (std::size_t stop = 0; stop < announced.size(); ++stop) {
    std::vector<std::string> before(announced.begin(),
                                    announced.begin() + static_cast<std::ptrdiff_t>(stop));
    before.erase(std::unique(before.begin(), before.end()), before.end());
    std::size_t calls = 0;
    const Detection cancelled =
        detect_holes_in_coordinates(points, {}, &up, Execution::sequential,
                                    [&](const std::string&, double) { return calls++ < stop; });
    CHECK(cancelled.interrupted);
    CHECK(cancelled.loops.empty());
    CHECK(cancelled.per_point.criteria.empty());
    CHECK(cancelled.diagnostics.seconds.size() == before.size());
  }

  for (double bad : {-0.1, 1.1, std::nan("")}) {
    Detection_options threshold;
    threshold.threshold = bad;
    CHECK_THROWS_AS(detect_holes_in_coordinates(points, threshold), std::invalid_argument);
    Detection_options occupancy;
    occupancy.outer_occupancy = bad;
    CHECK_THROWS_AS(detect_holes_in_coordinates(points, occupancy), std::invalid_argument);
    Detection_options link;
    link.structured_link_threshold = bad;
    CHECK_THROWS_AS(detect_holes_in_coordinates(points, link), std::invalid_argument);
  }
  Detection_options band;
  band.rim_band_factor = -1;
  CHECK_THROWS_WITH(detect_holes_in_coordinates(points, band),
                    "detect_holes: rim_band_factor must be finite and >= 0, got -1.000000");
  const Normal_vectors fewer(points.size() - 1, {0, 0, 1});
  CHECK_THROWS_AS(detect_holes_in_coordinates(points, {}, &fewer), std::invalid_argument);
  Point_coordinates not_finite = points;
  not_finite[12][1] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(detect_holes_in_coordinates(not_finite),
                    "Spatial_order: point 12 has a coordinate that is NaN or infinite");
  // The error names the caller's point, not its place in the order the stages run in.
  Normal_vectors one_zero(points.size(), {0, 0, 1});
  one_zero[37] = {0, 0, 0};
  CHECK_THROWS_WITH(detect_holes_in_coordinates(points, {}, &one_zero),
                    "detect_holes: the normal of point 37 is zero or not finite");
  Detection_options no_k;
  no_k.neighborhood.k = 0;
  CHECK_THROWS_AS(detect_holes_in_coordinates(points, no_k), std::invalid_argument);
  // Too few points: a message, not a sort of nothing (the fuzzer's 0-point input).
  CHECK_THROWS_WITH(detect_holes_in_coordinates(Point_coordinates{}),
                    "detect_holes: needs at least 2 points, got 0");
  CHECK_THROWS_WITH(detect_holes_in_coordinates(Point_coordinates{{1, 2, 3}}),
                    "detect_holes: needs at least 2 points, got 1");
  CHECK(Spatial_order(Point_coordinates{}).size() == 0);
  CHECK(Spatial_order(Point_coordinates{{1, 2, 3}}).original(0) == 0);
}

TEST_CASE("detect_holes_in_coordinates: the one hole of a closed scan, which topology cannot see",
          "[loops]")
{
  // A sphere without a cap: beta_1 = 0, so only the unseeded search can find the opening.
  const double cap = 0.6;
  const Point_coordinates points = test::sphere(2000, 1, {{{0, 0, 1}, cap}});
  const double spacing_on_sphere = std::sqrt(4 * test::pi / 2000);
  Detection_options options;
  const Detection combined = detect_holes_in_coordinates(points, options);
  REQUIRE(combined.diagnostics.betti_1);
  CHECK(*combined.diagnostics.betti_1 == 0);
  REQUIRE(combined.loops.size() == 1);
  const Detected_loop& hole = combined.loops[0];
  CHECK(hole.type == Loop_type::surface);
  CHECK_FALSE(hole.minimal.has_value());
  REQUIRE(hole.search.has_value());
  CHECK(hole.boundary().metrics.closed);
  CHECK(hole.boundary().metrics.data_side < 0);
  for (Point_id p : hole.boundary().vertices) {
    const double polar = std::acos(std::clamp(points[p][2], -1.0, 1.0));
    CHECK(std::abs(polar - cap) <= 2 * spacing_on_sphere);
  }
  options.method = Detection_method::topological;
  CHECK(detect_holes_in_coordinates(points, options).loops.empty());
}

TEST_CASE("detect_holes_in_coordinates: the opening of a fully sampled torus is a rimless hole",
          "[loops]")
{
  const Point_coordinates points = test::torus(60, 16, 3, 1);
  const auto around_axis = [&points](const std::vector<Point_id>& loop) {
    double angle = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const auto& a = points[loop[i]];
      const auto& b = points[loop[(i + 1) % loop.size()]];
      angle += std::atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]);
    }
    return std::abs(std::lround(angle / (2 * test::pi)));
  };
  Detection_options options;
  const Detection combined = detect_holes_in_coordinates(points, options);
  check_bookkeeping(combined, points);
  CHECK(combined.diagnostics.boundary_graph_edges == 0); // no boundary points, no rim
  // Two classes: around the opening, and around the tube, whose loop's projected interior is
  // full of the tube's own points (section 6): a handle loop, not a hole.
  REQUIRE(combined.diagnostics.betti_1);
  CHECK(*combined.diagnostics.betti_1 == 2);
  REQUIRE(combined.loops.size() == 1);
  const Detected_loop& hole = combined.loops[0];
  CHECK(hole.rimless);
  CHECK(hole.type == Loop_type::physical);
  CHECK_FALSE(hole.search.has_value());
  REQUIRE(hole.minimal.has_value());
  CHECK(hole.boundary().metrics.closed);
  CHECK(around_axis(hole.boundary().vertices) == 1);
  // Its loop runs over the surface: no boundary points, but the points know their loop.
  CHECK(combined.per_point.boundary_points.empty());
  for (Point_id p : hole.boundary().vertices)
    CHECK(combined.per_point.loop_of_point[p] == 0);

  options.method = Detection_method::feature;
  CHECK(detect_holes_in_coordinates(points, options).loops.empty());
}

TEST_CASE("detect_holes_in_coordinates: combined keeps the small holes the topology sees",
          "[loops]")
{
  // Rims of 2.5-3 spacings are about as long as the loop-length rule's minimum: the boundary
  // graph often leaves them open, the minimal 1-cycles do not.
  const std::vector<test::Disc> holes = {{9, 9, 2.5}, {26, 10, 3}, {12, 26, 2.5}, {26, 26, 3}};
  std::size_t seen_by_topology = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    CAPTURE(seed);
    const Point_coordinates points = test::plane_with_holes(side, spacing, holes, seed);
    const auto around = [&](const Detection& detection, const test::Disc& hole) {
      return std::any_of(detection.loops.begin(), detection.loops.end(),
                         [&](const Detected_loop& found) {
                           return found.type != Loop_type::outer && !found.rimless &&
                                  std::abs(test::winding_number(points, found.boundary().vertices,
                                                                hole.x, hole.y)) == 1;
                         });
    };
    Detection_options options;
    options.method = Detection_method::topological;
    const Detection topological = detect_holes_in_coordinates(points, options);
    options.method = Detection_method::combined;
    const Detection combined = detect_holes_in_coordinates(points, options);
    for (const test::Disc& hole : holes) {
      CAPTURE(hole.x, hole.y, hole.radius);
      if (!around(topological, hole))
        continue;
      ++seen_by_topology;
      CHECK(around(combined, hole));
    }
  }
  CHECK(seen_by_topology >= 12);
}

TEST_CASE("option choices: each option's table names every value once, its default first",
          "[options]")
{
  const auto check = [](const auto& choices, auto default_value) {
    REQUIRE(choices.front().value == default_value);
    for (std::size_t i = 0; i < choices.size(); ++i) {
      CHECK(holes3d::choice_value<decltype(default_value)>(choices[i].name) == choices[i].value);
      CHECK(std::string(holes3d::choice_name(choices[i].value)) == choices[i].name);
      for (std::size_t j = 0; j < i; ++j)
        CHECK(choices[i].value != choices[j].value);
    }
    CHECK_FALSE(holes3d::choice_value<decltype(default_value)>("no such choice"));
  };
  const holes3d::Detection_options defaults;
  using holes3d::Option_choices;
  check(Option_choices<holes3d::Detection_method>::all, defaults.method);
  check(Option_choices<holes3d::Boundary_kind>::all, defaults.boundary);
  check(Option_choices<holes3d::Surface_rule>::all, defaults.hole_classification.surface_rule);
  check(Option_choices<holes3d::Hole_plane>::all, defaults.hole_plane);
  check(Option_choices<holes3d::Patch_rule>::all, defaults.patch_rule);
  check(Option_choices<holes3d::Rim_normals>::all, defaults.rim_normals);
  check(Option_choices<holes3d::Chain_rule>::all, defaults.chain_rule);
  check(Option_choices<holes3d::Reduction>::all, defaults.reduction);
  check(Option_choices<holes3d::Shape_kernel_width>::all, defaults.criteria.shape_kernel_width);
  CHECK(holes3d::choice_names<holes3d::Hole_plane>("|") == "sight|opening|boundary");
}

TEST_CASE("detect_holes_in_coordinates: on structured sampling, points linked to the "
          "boundary are boundary points",
          "[loops]")
{
  const auto detect_linking = [](const Point_coordinates& points, double irregularity,
                                 double link_threshold =
                                     Detection_options().structured_link_threshold) {
    Detection_options options;
    options.structured_sampling_irregularity = irregularity;
    options.structured_link_threshold = link_threshold;
    return detect_holes_in_coordinates(points, options);
  };
  // A drilled plate scanned in noisy scan lines: structured, its rim bands wider than the
  // loops' band on the grazing side.
  tools::Scene_options scene_options;
  scene_options.sampling = tools::Scene_sampling::scanlines;
  scene_options.noise = 0.05;
  const tools::Scene scene =
      tools::generate_scene(tools::Scene_kind::plate_drilled_scan, scene_options);
  const Point_coordinates& points = scene.points;
  const Detection linked =
      detect_linking(points, Detection_options().structured_sampling_irregularity);
  REQUIRE(linked.diagnostics.sampling_irregularity < 0.25);
  const std::vector<Point_id>& with = linked.per_point.boundary_points;
  const std::vector<Point_id> without = detect_linking(points, 0).per_point.boundary_points;
  REQUIRE(std::includes(with.begin(), with.end(), without.begin(), without.end()));
  std::vector<Point_id> added;
  std::set_difference(with.begin(), with.end(), without.begin(), without.end(),
                      std::back_inserter(added));
  CHECK(!added.empty());
  // The added points are by the rims (within 2 epsilon of a rim point: the band on the grazing
  // side is wide, and weak evidence links there), not interior noise.
  const double reach = 2 * linked.diagnostics.scale.epsilon;
  std::size_t near_rim = 0;
  for (Point_id p : added)
    for (std::size_t q = 0; q < points.size(); ++q)
      if (scene.boundary_labels[q] >= 0 &&
          std::hypot(points[p][0] - points[q][0], points[p][1] - points[q][1],
                     points[p][2] - points[q][2]) <= reach) {
        ++near_rim;
        break;
      }
  CHECK(near_rim == added.size());
  // Weaker evidence links too: some added points are no candidates, and with the link
  // threshold at 1 (above the threshold) only candidates link (fewer points).
  CHECK(std::any_of(added.begin(), added.end(),
                    [&](Point_id p) { return !linked.per_point.candidates.is_candidate[p]; }));
  const std::vector<Point_id> candidates_only =
      detect_linking(points, Detection_options().structured_sampling_irregularity, 1)
          .per_point.boundary_points;
  CHECK(candidates_only.size() < with.size());
  CHECK(std::includes(with.begin(), with.end(), candidates_only.begin(), candidates_only.end()));
  // Closed under the links within epsilon.
  const double epsilon = linked.diagnostics.scale.epsilon;
  const std::set<Point_id> reported(with.begin(), with.end());
  std::size_t open_links = 0;
  for (std::size_t p = 0; p < points.size(); ++p)
    if (links(linked, Point_id(p)) && !reported.count(Point_id(p)))
      for (Point_id q : reported)
        open_links += std::hypot(points[p][0] - points[q][0], points[p][1] - points[q][1],
                                 points[p][2] - points[q][2]) <= epsilon;
  CHECK(open_links == 0);
  // Jittered by half a spacing a grid is irregular: the default leaves it off.
  const std::vector<test::Disc> holes = {{9, 9, 2.5}, {26, 10, 3}};
  const Point_coordinates irregular = test::plane_with_holes(side, spacing, holes, 1, 0.5);
  const Detection by_default = detect_holes_in_coordinates(irregular, Detection_options());
  CHECK(by_default.diagnostics.sampling_irregularity > 0.25);
  CHECK(by_default.per_point.boundary_points ==
        detect_linking(irregular, 0).per_point.boundary_points);
}
