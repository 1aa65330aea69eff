#include "enclosure_bound.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace holes3d::internal {

namespace {

// Sectors of K. Near an elongated hole's tips the distance to the nearest segment changes
// fastest with the direction; 128 sectors keep K's perimeter within a few percent there.
constexpr std::size_t sectors = 128;
// atan2 is not exact: a segment's angular interval is widened by this much on both sides.
constexpr double angle_slack = 1e-9;
// The bound is rounded down by this factor: hull points and lengths are rounded constructions.
constexpr double safety = 1 - 1e-9;

double cross(const Point_2& o, const Point_2& a, const Point_2& b)
{
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

double length(const Point_2& a, const Point_2& b)
{
  return std::sqrt(CGAL::squared_distance(a, b));
}

double squared_distance_to_segment(const Point_2& c, const Point_2& a, const Point_2& b)
{
  const double vx = b.x() - a.x(), vy = b.y() - a.y();
  const double squared = vx * vx + vy * vy;
  double t = squared > 0 ? ((c.x() - a.x()) * vx + (c.y() - a.y()) * vy) / squared : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = a.x() + t * vx - c.x(), dy = a.y() + t * vy - c.y();
  return dx * dx + dy * dy;
}

/// Andrew's monotone chain: the convex hull counter-clockwise, collinear points dropped.
std::vector<Point_2> convex_hull(std::vector<Point_2> points)
{
  std::sort(points.begin(), points.end(), [](const Point_2& a, const Point_2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3)
    return points;
  std::vector<Point_2> hull(2 * points.size());
  std::size_t h = 0;
  for (const Point_2& p : points) {
    while (h >= 2 && cross(hull[h - 2], hull[h - 1], p) <= 0)
      --h;
    hull[h++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = h + 1; i-- > 0;) {
    while (h >= lower && cross(hull[h - 2], hull[h - 1], points[i]) <= 0)
      --h;
    hull[h++] = points[i];
  }
  hull.resize(h - 1);
  return hull;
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
  std::vector<double> angle(n, 0);
  std::vector<char> has_angle(n, 0);
  const auto angle_of = [&](std::uint32_t a) {
    if (!has_angle[a]) {
      angle[a] = std::atan2(positions[a].y() - centre.y(), positions[a].x() - centre.x());
      has_angle[a] = 1;
    }
    return angle[a];
  };
  bool through_centre = false;
  for (std::uint32_t a = 0; a < n && !through_centre; ++a)
    for (std::size_t k = offsets[a]; usable[a] && k < offsets[a + 1]; ++k) {
      const std::uint32_t b = targets[k];
      if (!usable[b])
        continue;
      const double d = squared_distance_to_segment(centre, positions[a], positions[b]);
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
  hull_ = convex_hull(std::move(corners));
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
  // The hull edges x sees from outside form one run; x replaces it by two tangents.
  std::size_t runs = 0, first = 0, count = 0;
  bool previous = cross(hull_[h - 1], hull_[0], x) < 0;
  for (std::size_t i = 0; i < h; ++i) {
    const bool visible = cross(hull_[i], hull_[(i + 1) % h], x) < 0;
    if (visible && !previous) {
      ++runs;
      first = i;
    }
    count += visible;
    previous = visible;
  }
  const double perimeter = prefix_[h];
  if (count == 0 || runs != 1) // inside, or a rounding artefact: conv(K) alone still bounds
    return safety * perimeter;
  const std::size_t last = first + count; // the run's end vertex, modulo h
  const double run =
      last <= h ? prefix_[last] - prefix_[first] : perimeter - prefix_[first] + prefix_[last - h];
  return safety * (perimeter - run + length(x, hull_[first]) + length(x, hull_[last % h]));
}

} // namespace holes3d::internal
