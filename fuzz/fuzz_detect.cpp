// libFuzzer target: the detection pipeline on a small cloud decoded from the bytes.
//   byte 0: method (mod 3) and boundary kind (/ 3, mod 4); byte 1: k = 1 + (byte mod 32);
//   byte 2: radius factor 0.25 + byte / 32 (x the average spacing); byte 3: threshold / 255;
//   then up to 200 points of three little-endian float32 (inputs with a non-finite one are
//   skipped: the readers refuse them).
// std::invalid_argument is the library's documented answer to unusable inputs; a crash, a
// sanitizer report, any other exception or an inconsistent Detection is a finding.
#include <holes3d/core/detection.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace {

constexpr std::size_t header_bytes = 4;
constexpr std::size_t max_points = 200;

float little_endian_float(const std::uint8_t* bytes)
{
  const std::uint32_t bits = std::uint32_t(bytes[0]) | std::uint32_t(bytes[1]) << 8 |
                             std::uint32_t(bytes[2]) << 16 | std::uint32_t(bytes[3]) << 24;
  float value = 0;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

void require(bool condition, const char* promise)
{
  if (!condition) {
    std::fprintf(stderr, "broken promise: %s\n", promise);
    std::abort();
  }
}

void check(const holes3d::Detection& detection, std::size_t n)
{
  require(detection.per_point.loop_of_point.size() == n, "loop_of_point has one entry per point");
  require(std::is_sorted(detection.per_point.boundary_points.begin(),
                         detection.per_point.boundary_points.end()) &&
              std::adjacent_find(detection.per_point.boundary_points.begin(),
                                 detection.per_point.boundary_points.end()) ==
                  detection.per_point.boundary_points.end(),
          "boundary points ascending, unique");
  for (holes3d::Point_id p : detection.per_point.boundary_points)
    require(p < n, "boundary points are point ids");
  for (const holes3d::Detected_loop& hole : detection.loops) {
    const std::vector<holes3d::Point_id>& loop = hole.boundary().vertices;
    require(loop.size() >= 3, "a loop has at least 3 vertices");
    for (holes3d::Point_id p : loop)
      require(p < n, "loop vertices are point ids");
  }
  for (std::int32_t loop : detection.per_point.loop_of_point)
    require(loop >= -1 && loop < static_cast<std::int32_t>(detection.loops.size()),
            "loop_of_point names a hole");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < header_bytes)
    return 0;
  holes3d::Detection_options options;
  options.method = static_cast<holes3d::Detection_method>(data[0] % 3);
  options.boundary = static_cast<holes3d::Boundary_kind>((data[0] / 3) % 4);
  options.neighborhood.k = 1 + data[1] % 32;
  options.neighborhood.epsilon_factor = 0.25 + data[2] / 32.0;
  options.threshold = data[3] / 255.0;

  holes3d::Point_coordinates points;
  for (std::size_t at = header_bytes; at + 12 <= size && points.size() < max_points; at += 12) {
    const std::array<double, 3> p = {little_endian_float(data + at),
                                     little_endian_float(data + at + 4),
                                     little_endian_float(data + at + 8)};
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return 0;
    points.push_back(p);
  }
  try {
    check(holes3d::detect_holes_in_coordinates(points, options), points.size());
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
