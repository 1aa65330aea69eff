#include <holes3d/core/hole_classification.h>

#include "support/clouds.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace holes3d;

TEST_CASE("classify_dot_array: the thesis' Figure 4-2 dot array is a physical hole",
          "[classification]")
{
  const std::vector<double> dots = {0.96, 0.74, 0.19, 0.18, 0.33, 0.00, 0.17, 0.27, 0.32,
                                    0.29, 0.25, 0.18, 0.38, 0.61, 0.85, 0.90, 0.45};
  Hole_classification_options thesis;
  thesis.dot_median_window = 1;
  const Hole_classification c = classify_dot_array(dots, thesis);
  CHECK(c.type == Loop_type::physical);
  // Values 3..12 (1-based) are below cos(70 degrees) = 0.342.
  CHECK(c.orthogonal.first == 2);
  CHECK(c.orthogonal.length == 10);
  CHECK(c.orthogonal_fraction == Approx(10.0 / 17));
  // Only 0.96 exceeds cos(20 degrees) = 0.940.
  CHECK(c.parallel.first == 0);
  CHECK(c.parallel.length == 1);
  CHECK(c.dots == dots);
  // The running median over 3 keeps the wall's run and drops the lone parallel point.
  const Hole_classification smoothed = classify_dot_array(dots);
  CHECK(smoothed.type == Loop_type::physical);
  CHECK(smoothed.orthogonal.first == 2);
  CHECK(smoothed.orthogonal.length == 10);
  CHECK(smoothed.parallel.length == 0);
  CHECK(smoothed.dots == dots);
}

TEST_CASE("classify_dot_array: single noisy normals do not break a wall's run", "[classification]")
{
  // 12 points of 40 on a wall (dots 0.1), every third of them noisy (0.5): runs of 2 in the
  // dots (5 %), one run of 11 (27 %) in their running median.
  std::vector<double> dots(40, 0.9);
  for (std::size_t i = 10; i < 22; ++i)
    dots[i] = (i - 10) % 3 == 2 ? 0.5 : 0.1;
  Hole_classification_options thesis;
  thesis.dot_median_window = 1;
  CHECK(classify_dot_array(dots, thesis).type == Loop_type::surface);
  const Hole_classification c = classify_dot_array(dots);
  CHECK(c.type == Loop_type::physical);
  CHECK(c.orthogonal.length == 11);
  // A window wider than the loop: the dots as they are.
  Hole_classification_options wide;
  wide.dot_median_window = 41;
  CHECK(classify_dot_array(dots, wide).orthogonal.length == 2);
  Hole_classification_options even;
  even.dot_median_window = 4;
  CHECK_THROWS_AS(classify_dot_array(dots, even), std::invalid_argument);
}

TEST_CASE("longest_cyclic_chain: a run that wraps past the end joins the first", "[classification]")
{
  // Indices 8, 9, 0, 1 form one run of 4, longer than the run 4..6.
  const std::vector<bool> flags = {true, true, false, false, true, true, true, false, true, true};
  const Dot_chain chain = longest_cyclic_chain(flags);
  CHECK(chain.first == 8);
  CHECK(chain.length == 4);
  CHECK(longest_cyclic_chain({false, false}).length == 0);
  CHECK(longest_cyclic_chain({true, true, true}).length == 3);
  CHECK(longest_cyclic_chain({}).length == 0);
  // Ties go to the run that starts first in loop order.
  const Dot_chain tie = longest_cyclic_chain({false, true, true, false, true, true});
  CHECK(tie.first == 1);
  CHECK(tie.length == 2);
}

TEST_CASE("classify_dot_array: surface, unknown, thresholds and bad input", "[classification]")
{
  Hole_classification_options thesis;
  thesis.surface_rule = Surface_rule::parallel_chain;
  CHECK(classify_dot_array({0.99, 0.98, 0.97, 0.2, 0.99}, thesis).type == Loop_type::surface);
  // A wrapped orthogonal chain of 2 in 8 (25 %) is physical; of 1 in 8 it is not.
  CHECK(classify_dot_array({0.1, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.2}).type == Loop_type::physical);
  // Neither chain: unknown for the thesis, surface by default (not physical).
  CHECK(classify_dot_array({0.1, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6}, thesis).type ==
        Loop_type::unknown);
  CHECK(classify_dot_array({0.1, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6}).type == Loop_type::surface);
  Hole_classification_options strict = thesis;
  strict.chain_fraction = 0.5;
  CHECK(classify_dot_array({0.1, 0.6, 0.6, 0.6, 0.6, 0.6, 0.6, 0.2}, strict).type ==
        Loop_type::unknown);
  CHECK(classify_dot_array({}).type == Loop_type::unknown);
  CHECK(classify_dot_array({}, thesis).type == Loop_type::unknown);
  CHECK_THROWS_AS(classify_dot_array({0.5, 1.5}), std::invalid_argument);
  CHECK_THROWS_AS(classify_dot_array({0.5, std::nan("")}), std::invalid_argument);
  Hole_classification_options bad;
  bad.angle_degrees = 60;
  CHECK_THROWS_AS(classify_dot_array({0.5}, bad), std::invalid_argument);
  bad = {};
  bad.chain_fraction = 0;
  CHECK_THROWS_AS(classify_dot_array({0.5}, bad), std::invalid_argument);
}

TEST_CASE("classify_hole: a plane opening is surface, a drilled bore's rim physical",
          "[classification]")
{
  // A ring of 24 points in the plane z = 0.
  Point_coordinates points;
  Normal_vectors plane_normals, bore_normals;
  for (int i = 0; i < 24; ++i) {
    const double t = 2 * test::pi * i / 24;
    points.push_back({std::cos(t), std::sin(t), 0});
    plane_normals.push_back({0, 0, i % 2 ? 2.0 : -1.0}); // any length, either sign
    bore_normals.push_back({std::cos(t), std::sin(t), 0.1});
  }
  std::vector<Point_id> loop;
  for (Point_id p = 0; p < 24; ++p)
    loop.push_back(p);
  const Hole_classification surface = classify_hole(points, plane_normals, loop);
  CHECK(surface.type == Loop_type::surface);
  CHECK(std::abs(surface.hole_normal[2]) == Approx(1));
  CHECK(surface.parallel.length == 24);
  const Hole_classification physical = classify_hole(points, bore_normals, loop);
  CHECK(physical.type == Loop_type::physical);
  CHECK(physical.orthogonal.length == 24);
  for (double d : physical.dots)
    CHECK(d == Approx(0.1 / std::sqrt(1.01)));
  CHECK_THROWS_AS(classify_hole(points, plane_normals, {0, 1}), std::invalid_argument);
  CHECK_THROWS_AS(classify_hole(points, plane_normals, {0, 1, 99}), std::invalid_argument);
  Normal_vectors zero = plane_normals;
  zero[3] = {0, 0, 0};
  CHECK_THROWS_AS(classify_hole(points, zero, loop), std::invalid_argument);
  CHECK_THROWS_AS(classify_hole(points, Normal_vectors(3, {0, 0, 1}), loop), std::invalid_argument);
}
