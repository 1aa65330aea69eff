#include "enclosure_bound.h"

#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

namespace holes3d::internal {

namespace {

// Sectors of K. Near an elongated hole's tips the distance to the nearest segment changes
// fastest with the direction; 128 sectors keep K's perimeter within a few percent there.
constexpr std::size_t sectors = 128;
// atan2 is not exact: a segment's angular interval is widened by this much on both sides.
constexpr double angle_slack = 1e-9;
// The bound is rounded down by this factor: hull points and lengths are rounded constructions.
constexpr double safety = 1 - 1e-9;

double length(const Point_2& a, const Point_2& b)
{
  return std::sqrt(CGAL::squared_distance(a, b));
}

} // namespace

Enclosure_bound::Enclosure_bound(const std::vector<Point_2>& positions,
                                 const std::vector<std::size_t>& offsets,
                                 const std::vector<std::uint32_t>& targets,
                                 const std::vector<char>& usable, const Point_2& centre, double cap)
{
  const std::size_t n = positions.size();
  double farthest = 0; // squared
  for (const Point_2& x : positions)
    farthest = std::max(farthest, CGAL::squared_distance(x, centre));
  // A sector no segment reaches into holds K up to the farthest vertex at least. Squared
  // distances throughout; segments beyond the cap change nothing, and need no angle.
  const double limit = std::min(cap * cap, farthest);
  std::vector<double> reach(sectors, limit);
  const double width = 2 * pi / double(sectors);
  std::vector<double> angle(n, std::numeric_limits<double>::quiet_NaN()); // when first needed
  const auto angle_of = [&](std::uint32_t a) {
    if (std::isnan(angle[a]))
      angle[a] = std::atan2(positions[a].y() - centre.y(), positions[a].x() - centre.x());
    return angle[a];
  };
  bool through_centre = false;
  for (std::uint32_t a = 0; a < n && !through_centre; ++a)
    for (std::size_t k = offsets[a]; usable[a] && k < offsets[a + 1]; ++k) {
      const std::uint32_t b = targets[k];
      if (!usable[b])
        continue;
      const double d =
          CGAL::squared_distance(centre, Kernel::Segment_2(positions[a], positions[b]));
      if (!(d > 0)) {
        through_centre = true;
        break;
      }
      if (d >= limit)
        continue;
      double delta = angle_of(b) - angle_of(a);
      if (delta > pi)
        delta -= 2 * pi;
      else if (delta <= -pi)
        delta += 2 * pi;
      const double start = (delta >= 0 ? angle_of(a) : angle_of(b)) + pi - angle_slack;
      const double end = start + std::abs(delta) + 2 * angle_slack;
      const auto first = static_cast<long>(std::floor(start / width));
      const auto last = std::abs(delta) + 2 * angle_slack >= pi
                            ? first + long(sectors) - 1
                            : static_cast<long>(std::floor(end / width));
      for (long j = first; j <= last; ++j) {
        double& r = reach[std::size_t((j % long(sectors) + long(sectors)) % long(sectors))];
        r = std::min(r, d);
      }
    }
  if (through_centre || !(farthest > 0)) {
    hull_ = {centre};
    prefix_ = {0.0};
    return;
  }
  // The sector boundaries' points: each lies in the closure of both sectors it bounds.
  std::vector<Point_2> corners;
  corners.reserve(sectors);
  for (std::size_t j = 0; j < sectors; ++j) {
    const double r = std::sqrt(std::min(reach[(j + sectors - 1) % sectors], reach[j]));
    const double theta = -pi + double(j) * width;
    corners.emplace_back(centre.x() + r * std::cos(theta), centre.y() + r * std::sin(theta));
  }
  CGAL::convex_hull_2(corners.begin(), corners.end(), std::back_inserter(hull_));
  prefix_.assign(hull_.size() + 1, 0.0);
  for (std::size_t i = 0; i < hull_.size(); ++i)
    prefix_[i + 1] = prefix_[i] + length(hull_[i], hull_[(i + 1) % hull_.size()]);
}

double Enclosure_bound::through(const Point_2& x) const
{
  const std::size_t h = hull_.size();
  if (h < 3) {
    // Three points or fewer: the perimeter of their hull is the sum of their distances.
    double sum = 0;
    for (std::size_t i = 0; i < h; ++i) {
      sum += length(hull_[i], x);
      for (std::size_t j = i + 1; j < h; ++j)
        sum += length(hull_[i], hull_[j]);
    }
    return h == 1 ? safety * sum * 2 : safety * sum;
  }
  // The hull is strictly convex and the test exact: the edges x sees from outside form one
  // run, which x replaces by two tangents.
  std::size_t first = 0, count = 0;
  const auto sees = [&](std::size_t i) {
    return CGAL::orientation(hull_[i], hull_[(i + 1) % h], x) == CGAL::RIGHT_TURN;
  };
  for (std::size_t i = 0; i < h; ++i)
    if (sees(i)) {
      ++count;
      if (!sees((i + h - 1) % h))
        first = i;
    }
  const double perimeter = prefix_[h];
  if (count == 0) // inside
    return safety * perimeter;
  const std::size_t last = first + count; // the run's end vertex, modulo h
  const double run =
      last <= h ? prefix_[last] - prefix_[first] : perimeter - prefix_[first] + prefix_[last - h];
  return safety * (perimeter - run + length(x, hull_[first]) + length(x, hull_[last % h]));
}

} // namespace holes3d::internal
