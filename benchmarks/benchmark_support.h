// What the benchmarks share: the clock, the peak resident memory of the measured part, and the
// benchmark cloud.
#ifndef HOLES3D_BENCHMARKS_BENCHMARK_SUPPORT_H
#define HOLES3D_BENCHMARKS_BENCHMARK_SUPPORT_H

#include "support/clouds.h"

#include <chrono>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace holes3d::benchmark {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

inline void reset_peak_memory()
{
  std::ofstream("/proc/self/clear_refs") << "5";
}

inline double peak_memory_mb()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0)
      return std::stod(line.substr(6)) / 1024.0;
  return -1;
}

// A jittered unit grid with five round holes, about `n` points.
inline holes3d::Point_coordinates plane(std::size_t n)
{
  const double side = std::sqrt(static_cast<double>(n) * 1.03);
  std::vector<holes3d::test::Disc> holes;
  for (int i = 0; i < 5; ++i)
    holes.push_back({side * (0.15 + 0.17 * i), side * (0.25 + 0.12 * i), side * 0.03 + 3});
  return holes3d::test::plane_with_holes(side, 1.0, holes, 42);
}

} // namespace holes3d::benchmark

#endif // HOLES3D_BENCHMARKS_BENCHMARK_SUPPORT_H
