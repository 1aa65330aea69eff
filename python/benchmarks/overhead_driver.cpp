// The core's detect_holes_in_coordinates alone, timed, on a cloud of raw float64 triples: the
// baseline python/benchmarks/overhead.py measures holes3d.detect against.
//
//   python_overhead_driver POINTS.f64 [--threads N]
//
// Prints one line: points, loops, boundary_points and the seconds of the call (the reading of
// the file excluded).
#include <holes3d/core/detection.h>

#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

int main(int argc, char** argv)
{
  if (argc != 2 && !(argc == 4 && std::string(argv[2]) == "--threads")) {
    std::fprintf(stderr, "usage: python_overhead_driver POINTS.f64 [--threads N]\n");
    return 2;
  }
  const int threads = argc == 4 ? std::atoi(argv[3]) : 0;
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  threads);
  std::ifstream in(argv[1], std::ios::binary | std::ios::ate);
  const auto bytes = static_cast<std::size_t>(in.tellg());
  holes3d::Point_coordinates points(bytes / sizeof(std::array<double, 3>));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(points.data()),
          static_cast<std::streamsize>(points.size() * sizeof points.front()));
  if (!in || points.size() * sizeof points.front() != bytes) {
    std::fprintf(stderr, "python_overhead_driver: %s is not a file of float64 triples\n", argv[1]);
    return 2;
  }
  const holes3d::Execution execution =
      threads == 1 ? holes3d::Execution::sequential : holes3d::Execution::parallel;
  const auto start = std::chrono::steady_clock::now();
  const holes3d::Detection detection =
      holes3d::detect_holes_in_coordinates(points, {}, nullptr, execution);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("points=%zu loops=%zu boundary_points=%zu seconds=%.4f\n", points.size(),
              detection.loops.size(), detection.per_point.boundary_points.size(), seconds);
  return 0;
}
