// Reading point cloud files: the best of several reads of each file, with and without normals.
//
//   read_benchmark [--repeat R] FILE...
//
// Prints one line of key=value pairs per file.
#include <holes3d/io/read_point_cloud.h>

#include "benchmark_support.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  using holes3d::benchmark::Clock;
  using holes3d::benchmark::seconds_since;
  int repeat = 5;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--repeat" && i + 1 < argc)
      repeat = std::max(1, std::atoi(argv[++i]));
    else
      files.push_back(argument);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: read_benchmark [--repeat R] FILE...\n");
    return 2;
  }
  for (const std::string& file : files) {
    double points_best = std::numeric_limits<double>::infinity(), cloud_best = points_best;
    std::size_t count = 0;
    bool normals = false;
    for (int r = 0; r < repeat; ++r) {
      Clock::time_point start = Clock::now();
      count = holes3d::read_points(file).size();
      points_best = std::min(points_best, seconds_since(start));
      start = Clock::now();
      normals = holes3d::read_point_cloud(file).normals.has_value();
      cloud_best = std::min(cloud_best, seconds_since(start));
    }
    std::printf("file=%s points=%zu normals=%s read_points_s=%.4f read_point_cloud_s=%.4f\n",
                file.c_str(), count, normals ? "yes" : "no", points_best, cloud_best);
  }
  return 0;
}
