// PCL's boundary estimator on a cloud, the peer benchmarks/quality compares with:
// pcl::NormalEstimation and pcl::BoundaryEstimation (PCL's default angle criterion, pi / 2),
// both over the k = 24 nearest neighbours (the k holes3d detect uses), writing the boundary
// points' 0-based indices one per line and one JSON line with the time on stdout.
//   pcl_boundary CLOUD BOUNDARY.txt
#include <holes3d/io/read_point_cloud.h>

#include <pcl/features/boundary.h>
#include <pcl/features/normal_3d.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include <chrono>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>

int main(int argc, char** argv)
{
  if (argc != 3) {
    std::cerr << "usage: pcl_boundary CLOUD BOUNDARY.txt" << std::endl;
    return 2;
  }
  try {
    const holes3d::Point_coordinates points = holes3d::read_points(argv[1]);
    const auto start = std::chrono::steady_clock::now();
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    cloud->reserve(points.size());
    for (const auto& p : points)
      cloud->push_back(pcl::PointXYZ(static_cast<float>(p[0]), static_cast<float>(p[1]),
                                     static_cast<float>(p[2])));
    const int k = 24;
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> normal_estimation;
    normal_estimation.setInputCloud(cloud);
    normal_estimation.setSearchMethod(tree);
    normal_estimation.setKSearch(k);
    normal_estimation.compute(*normals);

    pcl::PointCloud<pcl::Boundary> boundaries;
    pcl::BoundaryEstimation<pcl::PointXYZ, pcl::Normal, pcl::Boundary> boundary_estimation;
    boundary_estimation.setInputCloud(cloud);
    boundary_estimation.setInputNormals(normals);
    boundary_estimation.setSearchMethod(tree);
    boundary_estimation.setKSearch(k);
    boundary_estimation.compute(boundaries);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    std::ofstream out(argv[2]);
    std::size_t count = 0;
    for (std::size_t i = 0; i < boundaries.size(); ++i)
      if (boundaries[i].boundary_point) {
        out << i << '\n';
        ++count;
      }
    out.close();
    if (!out) {
      std::cerr << "pcl_boundary: cannot write " << argv[2] << std::endl;
      return 2;
    }
    std::printf("{\"points\":%zu,\"boundary_points\":%zu,\"k\":%d,\"seconds\":%.6f}\n",
                points.size(), count, k, seconds);
    return 0;
  } catch (const std::exception& error) {
    std::cerr << "pcl_boundary: " << error.what() << std::endl;
    return 2;
  }
}
