// The lower bound on closed walks about a point that prunes the minimal-cycle search.
#include "../src/core/enclosure_bound.h"

#include "support/clouds.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using holes3d::internal::Enclosure_bound;
using holes3d::internal::Point_2;

namespace {

constexpr double pi = 3.14159265358979323846;

/// A closed polygon as CSR segments: vertex a joined to a - 1 and a + 1.
struct Polygon_segments
{
  std::vector<Point_2> positions;
  std::vector<std::size_t> offsets;
  std::vector<std::uint32_t> targets;
};

Polygon_segments segments_of(const std::vector<Point_2>& polygon)
{
  Polygon_segments s;
  s.positions = polygon;
  const auto n = static_cast<std::uint32_t>(polygon.size());
  s.offsets.push_back(0);
  for (std::uint32_t a = 0; a < n; ++a) {
    s.targets.push_back((a + n - 1) % n);
    s.targets.push_back((a + 1) % n);
    s.offsets.push_back(s.targets.size());
  }
  return s;
}

std::vector<char> all(const Polygon_segments& s)
{
  return std::vector<char>(s.positions.size(), 1);
}

double perimeter(const std::vector<Point_2>& polygon)
{
  double length = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Point_2& a = polygon[i];
    const Point_2& b = polygon[(i + 1) % polygon.size()];
    length += std::hypot(a.x() - b.x(), a.y() - b.y());
  }
  return length;
}

} // namespace

TEST_CASE("Enclosure_bound: no walk about the centre is shorter than the bound", "[cycles]")
{
  holes3d::test::Random random(7);
  for (int trial = 0; trial < 200; ++trial) {
    // A star-shaped polygon about c, stretched up to 10:1: it is the walk, and its edges are
    // the segments that bound the empty face around c.
    const Point_2 c(random.uniform(-5, 5), random.uniform(-5, 5));
    const double stretch = random.uniform(1, 10);
    const auto n = static_cast<std::size_t>(random.uniform(3, 200));
    std::vector<Point_2> polygon;
    for (std::size_t i = 0; i < n; ++i) {
      const double theta = 2 * pi * (double(i) + random.uniform(0, 0.9)) / double(n);
      const double r = random.uniform(0.5, 1.5);
      polygon.emplace_back(c.x() + stretch * r * std::cos(theta), c.y() + r * std::sin(theta));
    }
    const Polygon_segments s = segments_of(polygon);
    const double length = perimeter(polygon);
    const Enclosure_bound bound(s.positions, s.offsets, s.targets, all(s), c, length / 2);
    for (const Point_2& x : polygon)
      CHECK(bound.through(x) <= length);
    // The face is the polygon's inside: the bound is near the walk's length when the polygon
    // is convex-ish, never the disc bound's 2 pi r_min alone (a regular polygon's case).
    if (trial % 50 == 0) {
      std::vector<Point_2> regular;
      for (std::size_t i = 0; i < 64; ++i)
        regular.emplace_back(c.x() + stretch * std::cos(2 * pi * double(i) / 64),
                             c.y() + std::sin(2 * pi * double(i) / 64));
      const Polygon_segments r = segments_of(regular);
      const double walk = perimeter(regular);
      const Enclosure_bound tight(r.positions, r.offsets, r.targets, all(r), c, walk / 2);
      CHECK(tight.through(regular[0]) <= walk);
      CHECK(tight.through(regular[0]) >= 0.9 * walk);
    }
  }
}

TEST_CASE("Enclosure_bound: a segment through the centre leaves only the point itself", "[cycles]")
{
  const std::vector<Point_2> positions = {Point_2(-1, 0), Point_2(1, 0), Point_2(0, 3)};
  const std::vector<std::size_t> offsets = {0, 1, 2, 2};
  const std::vector<std::uint32_t> targets = {1, 0};
  const Enclosure_bound bound(positions, offsets, targets, std::vector<char>(3, 1), Point_2(0, 0),
                              10);
  CHECK(bound.through(Point_2(0, 3)) == Approx(6));
  CHECK(bound.through(Point_2(0, 3)) <= 6);
}

TEST_CASE("Enclosure_bound: segments with an unusable end do not shrink the star", "[cycles]")
{
  // A regular 64-gon about the origin, and a chord near the origin that cuts off the star's
  // right half, with an end that no walk shorter than the bound may use.
  std::vector<Point_2> polygon;
  for (std::size_t i = 0; i < 64; ++i)
    polygon.emplace_back(std::cos(2 * pi * double(i) / 64), std::sin(2 * pi * double(i) / 64));
  Polygon_segments s = segments_of(polygon);
  s.positions.emplace_back(0.1, -0.9);
  s.positions.emplace_back(0.1, 0.9);
  s.targets.push_back(65);
  s.offsets.push_back(s.targets.size());
  s.targets.push_back(64);
  s.offsets.push_back(s.targets.size());
  const double walk = perimeter(polygon);
  std::vector<char> usable(66, 1);
  const Enclosure_bound with_segment(s.positions, s.offsets, s.targets, usable, Point_2(0, 0),
                                     walk / 2);
  usable[64] = 0;
  const Enclosure_bound without(s.positions, s.offsets, s.targets, usable, Point_2(0, 0), walk / 2);
  CHECK(with_segment.through(polygon[32]) < 0.9 * walk);
  CHECK(without.through(polygon[32]) >= 0.9 * walk);
  CHECK(without.through(polygon[32]) <= walk);
}
