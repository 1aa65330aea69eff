// The outer/hole judgement and the hole's axis do not depend on how the surface lies in space
// (issue 12 item 3): small generated scenes, estimated normals, each rule beside the one it
// replaces (Patch_rule::facing, the default, against projection, Hole_plane::sight, the
// default, against opening).
#include <holes3d/core/detection.h>
#include <holes3d/tools/synthetic_scenes.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <vector>

using namespace holes3d;
using namespace holes3d::tools;

namespace {

Scene scene_of(Scene_kind kind, std::size_t points, Scene_options options)
{
  options.points = points;
  return generate_scene(kind, options);
}

/// The loop sharing the most vertices with the rim of the scene's first hole of `type`.
const Detected_loop& loop_on_rim(const Detection& detection, const Scene& scene, Loop_type type)
{
  const auto hole = std::find_if(scene.holes.begin(), scene.holes.end(),
                                 [type](const Scene_hole& h) { return h.type == type; });
  REQUIRE(hole != scene.holes.end());
  const std::set<Point_id> rim(hole->rim.begin(), hole->rim.end());
  const auto shared = [&rim](const Detected_loop& loop) {
    const std::vector<Point_id>& vertices = loop.boundary().vertices;
    return std::count_if(vertices.begin(), vertices.end(),
                         [&rim](Point_id p) { return rim.count(p) > 0; });
  };
  REQUIRE_FALSE(detection.loops.empty());
  const auto best = std::max_element(
      detection.loops.begin(), detection.loops.end(),
      [&](const Detected_loop& a, const Detected_loop& b) { return shared(a) < shared(b); });
  REQUIRE(2 * shared(*best) >= static_cast<std::ptrdiff_t>(best->boundary().vertices.size()));
  return *best;
}

std::size_t count_type(const Detection& detection, Loop_type type)
{
  return static_cast<std::size_t>(
      std::count_if(detection.loops.begin(), detection.loops.end(),
                    [type](const Detected_loop& loop) { return loop.type == type; }));
}

} // namespace

TEST_CASE("pose-independent judgement: a one-layer tube bent by 120 degrees has two physical "
          "end openings",
          "[judgement]")
{
  // Near each end the wall runs along the loop's axis; farther on, the bend brings it inside
  // the opening's projection, where the projection rule saw data filling the loop.
  Scene_options options;
  options.bend = 120;
  const Scene scene = scene_of(Scene_kind::bent_pipe, 3000, options);
  const Detection detection = detect_holes_in_coordinates(scene.points);
  CHECK(count_type(detection, Loop_type::outer) == 0);
  CHECK(count_type(detection, Loop_type::physical) >= 2);

  Detection_options projection;
  projection.patch_rule = Patch_rule::projection;
  CHECK(count_type(detect_holes_in_coordinates(scene.points, projection), Loop_type::outer) > 0);
}

TEST_CASE("pose-independent judgement: an open cup's rim stays an outer border", "[judgement]")
{
  // The bottom spans the rim but lies 2.25 rim radii below it, beyond the facing rule's ball,
  // and the wall runs along the axis: the facing patch covers nothing. The rim is the only
  // border of the cup, though, so no passage leads on from it.
  const Scene scene = scene_of(Scene_kind::mug, 5000, {});
  const Detection detection = detect_holes_in_coordinates(scene.points);
  CHECK(loop_on_rim(detection, scene, Loop_type::outer).type == Loop_type::outer);
  CHECK(count_type(detection, Loop_type::outer) == 1);
}

TEST_CASE("pose-independent judgement: a bore through a thick plate scanned at 20 degrees is a "
          "physical hole",
          "[judgement]")
{
  // The far half of the bore's wall is seen through the hole and fills the loop's projection,
  // but it runs along the loop's axis and covers nothing.
  Scene_options options;
  options.thickness = 0.45;
  options.view_angle = 20;
  const Scene scene = scene_of(Scene_kind::plate_drilled_scan, 6000, options);
  const Detection detection = detect_holes_in_coordinates(scene.points);
  CHECK(loop_on_rim(detection, scene, Loop_type::physical).type == Loop_type::physical);
  CHECK(loop_on_rim(detection, scene, Loop_type::surface).type == Loop_type::surface);
  CHECK(loop_on_rim(detection, scene, Loop_type::outer).type == Loop_type::outer);

  Detection_options projection;
  projection.patch_rule = Patch_rule::projection;
  const Detection before = detect_holes_in_coordinates(scene.points, projection);
  CHECK(loop_on_rim(before, scene, Loop_type::physical).type == Loop_type::outer);
}

TEST_CASE("pose-independent judgement: a bore four radii deep scanned 10-20 degrees off is a "
          "physical hole against the plate's normal",
          "[judgement]")
{
  // The loop runs round the top on one side and down the walls: the rim's normals share no
  // orthogonal direction, and the wall holds 40 % of the surround, too much for the
  // concentration test (0.58 against 0.6); face and wall together are the surround.
  for (double view_angle : {10.0, 20.0}) {
    CAPTURE(view_angle);
    Scene_options options;
    options.thickness = 0.6;
    options.view_angle = view_angle;
    const Scene scene = generate_scene(Scene_kind::plate_drilled_scan, options);
    const Detection detection = detect_holes_in_coordinates(scene.points);
    const Detected_loop& bore = loop_on_rim(detection, scene, Loop_type::physical);
    CHECK(bore.type == Loop_type::physical);
    CHECK(std::abs(bore.classification.hole_normal[2]) > 0.95);
  }
}

TEST_CASE("pose-independent judgement: a drilled plate scanned at 35 degrees has a physical "
          "bore against the plate's normal",
          "[judgement]")
{
  // The bore's loop runs round the top on the near side and down the far wall: its own plane
  // tilts towards the wall, the plate around it does not.
  const Scene scene = scene_of(Scene_kind::plate_drilled_scan, 6000, {});
  const Detection detection = detect_holes_in_coordinates(scene.points);
  const Detected_loop& bore = loop_on_rim(detection, scene, Loop_type::physical);
  CHECK(bore.type == Loop_type::physical);
  CHECK(std::abs(bore.classification.hole_normal[2]) > 0.95);
  CHECK(loop_on_rim(detection, scene, Loop_type::surface).type == Loop_type::surface);
}

TEST_CASE("pose-independent judgement: a torus scanned 45 or 55 degrees off its axis has a "
          "physical hole",
          "[judgement]")
{
  // The hole's rim lies on the silhouettes, whose normals are orthogonal to the view, not to
  // the loop's own plane. At 55 degrees the loop's vector area lies 79 degrees from the view.
  for (double view_angle : {45.0, 55.0}) {
    CAPTURE(view_angle);
    Scene_options options;
    options.view_angle = view_angle;
    const Scene scene = scene_of(Scene_kind::torus_scan, 6000, options);
    const Detection detection = detect_holes_in_coordinates(scene.points);
    CHECK(loop_on_rim(detection, scene, Loop_type::physical).type == Loop_type::physical);
    CHECK(loop_on_rim(detection, scene, Loop_type::outer).type == Loop_type::outer);

    Detection_options opening;
    opening.hole_plane = Hole_plane::opening;
    const Detection before = detect_holes_in_coordinates(scene.points, opening);
    CHECK(loop_on_rim(before, scene, Loop_type::physical).type == Loop_type::surface);
  }
}

TEST_CASE("pose-independent judgement: a torus scanned along scan lines off its axis has one "
          "hole, not a second one over its top",
          "[judgement]")
{
  // Tilted, the shortest way round the hole runs over the torus's top, outside the rim: a
  // rimless 1-cycle whose empty circle is the hole's own. Before, it was a second physical loop
  // in half of these scans.
  for (std::uint64_t seed : {1, 2, 3}) {
    for (double view_angle : {45.0, 50.0}) {
      CAPTURE(seed, view_angle);
      Scene_options options;
      options.seed = seed;
      options.sampling = Scene_sampling::scanlines;
      options.view_angle = view_angle;
      const Scene scene = generate_scene(Scene_kind::torus_scan, options);
      const Detection detection = detect_holes_in_coordinates(scene.points);
      CHECK(count_type(detection, Loop_type::physical) == 1);
      CHECK(count_type(detection, Loop_type::outer) == 1);
      CHECK(loop_on_rim(detection, scene, Loop_type::physical).type == Loop_type::physical);
    }
  }
}

TEST_CASE("pose-independent judgement: a torus scanned along its axis has a physical hole with "
          "the rim's quadric normals",
          "[judgement]")
{
  // The hole's rim lies on the inner silhouette, whose normals are orthogonal to the axis; the
  // plane of a rim point's one-sided neighbourhood tilts 70 degrees from it, not 90, and the
  // dot array then finds no orthogonal chain (Rim_normals::plane, the thesis).
  std::size_t surface_by_plane = 0;
  for (std::uint64_t seed : {3, 5, 6}) {
    CAPTURE(seed);
    Scene_options options;
    options.seed = seed;
    options.sampling = Scene_sampling::scanlines;
    options.view_angle = 0;
    const Scene scene = generate_scene(Scene_kind::torus_scan, options);
    const Detection detection = detect_holes_in_coordinates(scene.points);
    CHECK(loop_on_rim(detection, scene, Loop_type::physical).type == Loop_type::physical);
    CHECK(loop_on_rim(detection, scene, Loop_type::outer).type == Loop_type::outer);

    Detection_options plane; // the thesis' normals and raw dots
    plane.rim_normals = Rim_normals::plane;
    plane.hole_classification.dot_median_window = 1;
    const Detection before = detect_holes_in_coordinates(scene.points, plane);
    surface_by_plane += loop_on_rim(before, scene, Loop_type::physical).type == Loop_type::surface;
  }
  CHECK(surface_by_plane == 3);
}
