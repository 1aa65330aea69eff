#include "result_view_layout.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace holes3d::cli::view {

namespace {

// splitmix64's finaliser: consecutive ids get unrelated values.
std::uint64_t mix(std::uint64_t x)
{
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// The sign that makes the largest component positive.
Vector_3 canonical_sign(const Vector_3& v)
{
  std::size_t largest = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::abs(v[i]) > std::abs(v[largest]))
      largest = i;
  return v[largest] < 0 ? Vector_3{-v[0], -v[1], -v[2]} : v;
}

// The length of the UTF-8 sequence a lead byte starts (0: no lead byte).
std::size_t utf8_sequence_length(unsigned char lead)
{
  if (lead >= 0xc2 && lead <= 0xdf)
    return 2;
  if (lead >= 0xe0 && lead <= 0xef)
    return 3;
  if (lead >= 0xf0 && lead <= 0xf4)
    return 4;
  return 0;
}

void check_ids(const std::vector<Point_id>& ids, std::size_t count, const char* what)
{
  for (Point_id p : ids)
    if (p >= count)
      throw std::invalid_argument(std::string("view: ") + what + " id " + std::to_string(p) +
                                  " is not a point of the cloud (" + std::to_string(count) +
                                  " points)");
}

} // namespace

Loop_kind loop_kind(const View_loop& loop)
{
  if (loop.rimless)
    return Loop_kind::rimless;
  switch (loop.type) {
  case Loop_type::surface:
    return Loop_kind::surface;
  case Loop_type::physical:
    return Loop_kind::physical;
  case Loop_type::outer:
    return Loop_kind::outer;
  case Loop_type::unknown:
    break;
  }
  return Loop_kind::unknown;
}

const Loop_kind_style& style_of(Loop_kind kind)
{
  return *std::find_if(loop_kind_styles.begin(), loop_kind_styles.end(),
                       [kind](const Loop_kind_style& style) { return style.kind == kind; });
}

Principal_frame principal_frame(const Point_coordinates& points)
{
  Principal_frame frame;
  if (points.empty())
    return frame;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points)
    mean += Eigen::Vector3d(p[0], p[1], p[2]);
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d d = Eigen::Vector3d(p[0], p[1], p[2]) - mean;
    covariance += d * d.transpose();
  }
  frame.centre = {mean.x(), mean.y(), mean.z()};
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  if (solver.info() != Eigen::Success)
    return frame;
  // Eigen sorts the eigenvalues ascending: column 0 is the smallest axis.
  const Eigen::Vector3d smallest = solver.eigenvectors().col(0).normalized();
  const Vector_3 towards_viewer = canonical_sign({smallest.x(), smallest.y(), smallest.z()});
  // cos 25 degrees: z is up unless the view is within 25 degrees of it.
  const Vector_3 world_up =
      std::abs(towards_viewer[2]) < 0.9063 ? Vector_3{0, 0, 1} : Vector_3{0, 1, 0};
  const double along = internal::dot(world_up, towards_viewer);
  frame.axes[2] = towards_viewer;
  frame.axes[1] = internal::normalized({world_up[0] - along * towards_viewer[0],
                                        world_up[1] - along * towards_viewer[1],
                                        world_up[2] - along * towards_viewer[2]});
  frame.axes[0] = internal::cross(frame.axes[1], frame.axes[2]);
  return frame;
}

Vector_3 local_coordinates(const Principal_frame& frame, const std::array<double, 3>& point)
{
  const Vector_3 d = {point[0] - frame.centre[0], point[1] - frame.centre[1],
                      point[2] - frame.centre[2]};
  return {internal::dot(d, frame.axes[0]), internal::dot(d, frame.axes[1]),
          internal::dot(d, frame.axes[2])};
}

Local_bounds local_bounds(const Principal_frame& frame, const Point_coordinates& points)
{
  Local_bounds bounds;
  for (std::size_t p = 0; p < points.size(); ++p) {
    const Vector_3 local = local_coordinates(frame, points[p]);
    for (std::size_t i = 0; i < 3; ++i) {
      bounds.min[i] = p == 0 ? local[i] : std::min(bounds.min[i], local[i]);
      bounds.max[i] = p == 0 ? local[i] : std::max(bounds.max[i], local[i]);
    }
  }
  return bounds;
}

std::vector<Point_id> thinned(const std::vector<Point_id>& ids, std::size_t budget)
{
  if (ids.size() <= budget)
    return ids;
  std::vector<std::pair<std::uint64_t, Point_id>> ranked;
  ranked.reserve(ids.size());
  for (Point_id p : ids)
    ranked.emplace_back(mix(p), p);
  // (hash, id) pairs are distinct: the budget smallest are one set whatever the algorithm.
  std::nth_element(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(budget),
                   ranked.end());
  std::vector<Point_id> kept;
  kept.reserve(budget);
  for (std::size_t i = 0; i < budget; ++i)
    kept.push_back(ranked[i].second);
  std::sort(kept.begin(), kept.end());
  return kept;
}

std::vector<Point_id> complement(std::size_t count, const std::vector<Point_id>& excluded)
{
  std::vector<char> is_excluded(count, 0);
  for (Point_id p : excluded)
    is_excluded[p] = 1;
  std::vector<Point_id> ids;
  ids.reserve(count);
  for (std::size_t p = 0; p < count; ++p)
    if (is_excluded[p] == 0)
      ids.push_back(static_cast<Point_id>(p));
  return ids;
}

std::string xml_escaped(const std::string& text)
{
  static const std::string replacement = "\xef\xbf\xbd"; // U+FFFD
  std::string escaped;
  escaped.reserve(text.size());
  const auto byte = [&text](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned char c = byte(i);
    if (c < 0x80) {
      switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&#39;";
        break;
      default:
        // XML 1.0 allows no control character but tab, line feed and carriage return.
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r')
          escaped += replacement;
        else
          escaped += static_cast<char>(c);
      }
      ++i;
      continue;
    }
    // A well-formed UTF-8 sequence (RFC 3629: no overlong form, no surrogate, at most U+10FFFF).
    const std::size_t length = utf8_sequence_length(c);
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k)
      valid = (byte(i + k) & 0xc0) == 0x80;
    if (valid && length >= 3) {
      const unsigned char second = byte(i + 1);
      valid = !(c == 0xe0 && second < 0xa0) && !(c == 0xed && second > 0x9f) &&
              !(c == 0xf0 && second < 0x90) && !(c == 0xf4 && second > 0x8f);
      // U+FFFE and U+FFFF are no XML characters.
      valid = valid && !(c == 0xef && second == 0xbf && byte(i + 2) >= 0xbe);
    }
    if (valid) {
      escaped.append(text, i, length);
      i += length;
    } else {
      escaped += replacement;
      ++i;
    }
  }
  return escaped;
}

void check_scene(const View_scene& scene)
{
  if (scene.points == nullptr)
    throw std::invalid_argument("view: the scene has no points");
  const std::size_t count = scene.points->size();
  check_ids(scene.boundary_points, count, "boundary point");
  for (const View_loop& loop : scene.loops)
    check_ids(loop.vertices, count, "loop vertex");
}

} // namespace holes3d::cli::view
