// Open3D's boundary estimator on a cloud, the second peer benchmarks/quality compares with:
// open3d::t::geometry::PointCloud::EstimateNormals then ComputeBoundaryPoints (Open3D's port of
// PCL's BoundaryEstimation, default angle criterion 90 degrees), writing the boundary points'
// 0-based indices one per line and one JSON line with the time on stdout, as pcl_boundary does.
//   open3d_boundary CLOUD BOUNDARY.txt
// Both steps use the k = 24 nearest neighbours, as pcl_boundary and holes3d detect do. Open3D's
// boundary search is hybrid (at most max_nn neighbours within a radius); the radius is set to
// 8 median nearest-neighbour spacings so that, on these surface samplings (24 neighbours lie
// within about 3 spacings on a grid, 5.5 on uniform random samples), the 24 neighbours are the
// binding limit and the search matches PCL's k-nearest one. The spacing estimate is timed too.
#include <holes3d/io/read_point_cloud.h>

#include <open3d/core/Tensor.h>
#include <open3d/core/nns/NearestNeighborSearch.h>
#include <open3d/t/geometry/PointCloud.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <vector>

namespace {

// Median distance from a point to its nearest other point.
double median_spacing(const open3d::core::Tensor& positions)
{
  open3d::core::nns::NearestNeighborSearch search(positions);
  search.KnnIndex();
  const open3d::core::Tensor squared =
      search.KnnSearch(positions, 2).second.Slice(1, 1, 2).To(open3d::core::Float64).Contiguous();
  const double* first = squared.GetDataPtr<double>();
  std::vector<double> values(first, first + squared.NumElements());
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return std::sqrt(*middle);
}

} // namespace

int main(int argc, char** argv)
{
  if (argc != 3) {
    std::cerr << "usage: open3d_boundary CLOUD BOUNDARY.txt" << std::endl;
    return 2;
  }
  try {
    const holes3d::Point_coordinates points = holes3d::read_points(argv[1]);
    if (points.size() < 2) {
      std::cerr << "open3d_boundary: " << argv[1] << ": fewer than 2 points" << std::endl;
      return 2;
    }
    const auto start = std::chrono::steady_clock::now();
    std::vector<float> coordinates;
    coordinates.reserve(3 * points.size());
    for (const auto& p : points)
      for (int axis = 0; axis < 3; ++axis)
        coordinates.push_back(static_cast<float>(p[static_cast<std::size_t>(axis)]));
    const open3d::core::Tensor positions(coordinates, {static_cast<std::int64_t>(points.size()), 3},
                                         open3d::core::Float32);
    open3d::t::geometry::PointCloud cloud(positions);

    const int k = 24;
    const double radius = 8.0 * median_spacing(positions);
    if (!(radius > 0)) {
      std::cerr << "open3d_boundary: " << argv[1] << ": most points are duplicates" << std::endl;
      return 2;
    }
    cloud.EstimateNormals(k);
    const open3d::core::Tensor mask =
        std::get<1>(cloud.ComputeBoundaryPoints(radius, k)).To(open3d::core::Bool).Contiguous();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    const bool* is_boundary = mask.GetDataPtr<bool>();
    std::ofstream out(argv[2]);
    std::size_t count = 0;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (is_boundary[i]) {
        out << i << '\n';
        ++count;
      }
    out.close();
    if (!out) {
      std::cerr << "open3d_boundary: cannot write " << argv[2] << std::endl;
      return 2;
    }
    std::printf("{\"points\":%zu,\"boundary_points\":%zu,\"k\":%d,\"radius\":%.9g,"
                "\"seconds\":%.6f}\n",
                points.size(), count, k, radius, seconds);
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "open3d_boundary: " << error.what() << std::endl;
    return 2;
  }
}
