// The scene generator's random numbers: xoshiro256** seeded through splitmix64, with our own
// uniform and normal transforms (the standard distributions differ between standard libraries).
#ifndef HOLES3D_TOOLS_SCENE_RANDOM_H
#define HOLES3D_TOOLS_SCENE_RANDOM_H

#include <cmath>
#include <cstdint>
#include <limits>

namespace holes3d::tools::scenes {

constexpr double pi = 3.14159265358979323846;

/// low at t = 0, high at t = 1 (one formula for random draws and grid cells, so that both give
/// the same doubles).
inline double lerp(double low, double high, double t)
{
  return low + (high - low) * t;
}

class Random
{
public:
  explicit Random(std::uint64_t seed)
  {
    for (std::uint64_t& word : state_) {
      std::uint64_t z = (seed += 0x9e3779b97f4a7c15ULL);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      word = z ^ (z >> 31);
    }
  }
  std::uint64_t next()
  {
    const std::uint64_t result = rotate(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotate(state_[3], 45);
    return result;
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return lerp(low, high, uniform()); }
  /// Uniform in [0, n), without modulo bias.
  std::uint64_t below(std::uint64_t n)
  {
    const std::uint64_t limit =
        std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % n;
    std::uint64_t x = next();
    while (x >= limit)
      x = next();
    return x % n;
  }
  /// Standard normal (Box-Muller; the second value is dropped to keep the stream simple).
  double normal()
  {
    const double u = 1 - uniform(); // (0, 1]: log is finite
    return std::sqrt(-2 * std::log(u)) * std::cos(2 * pi * uniform());
  }

private:
  static std::uint64_t rotate(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4];
};

} // namespace holes3d::tools::scenes

#endif // HOLES3D_TOOLS_SCENE_RANDOM_H
