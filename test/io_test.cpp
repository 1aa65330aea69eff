#include <holes3d/io/read_point_cloud.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using namespace holes3d;

// A file under the system's temporary directory (the process id in its name: builds may run
// the tests at the same time), removed at the end of the test.
class Temporary_file
{
public:
  Temporary_file(const std::string& name, const std::string& content)
      : path_((std::filesystem::temp_directory_path() /
               ("holes3d_io_test_" + std::to_string(::getpid()) + "_" + name))
                  .string())
  {
    std::ofstream(path_, std::ios::binary) << content;
  }
  ~Temporary_file() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

private:
  std::string path_;
};

std::string ply_header(const std::string& format, std::size_t count,
                       const std::vector<std::string>& properties)
{
  std::string text =
      "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(count) + "\n";
  for (const std::string& property : properties)
    text += "property " + property + "\n";
  return text + "end_header\n";
}

std::string little_endian_floats(const std::vector<float>& values)
{
  std::string bytes(4 * values.size(), '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &values[i], 4);
    for (std::size_t b = 0; b < 4; ++b)
      bytes[4 * i + b] = static_cast<char>((bits >> (8 * b)) & 0xff);
  }
  return bytes;
}

const std::vector<std::string> xyz_normals = {"float x",  "float y",  "float z",
                                              "float nx", "float ny", "float nz"};

std::string error_of(const std::string& path)
{
  try {
    read_point_cloud(path);
  } catch (const Input_error& error) {
    return error.what();
  }
  return "no error";
}

} // namespace

TEST_CASE("read_point_cloud: ascii PLY with nx ny nz keeps the normals", "[io]")
{
  const Temporary_file file("normals_ascii.ply",
                            ply_header("ascii", 2, xyz_normals) + "0 0 0 0 0 1\n1 2 3 0.5 0 -2\n");
  const Point_cloud cloud = read_point_cloud(file.path());
  REQUIRE(cloud.points == Point_coordinates{{0, 0, 0}, {1, 2, 3}});
  REQUIRE(cloud.normals);
  CHECK(*cloud.normals == Normal_vectors{{0, 0, 1}, {0.5, 0, -2}});
  CHECK(read_points(file.path()) == cloud.points);
}

TEST_CASE("read_point_cloud: binary PLY with normals between other properties", "[io]")
{
  const Temporary_file file(
      "normals_binary.ply",
      ply_header("binary_little_endian", 2,
                 {"float nx", "float x", "float y", "float intensity", "float z", "float ny",
                  "float nz"}) +
          little_endian_floats({1, 10, 11, 7, 12, 0, 0, 0, 20, 21, 7, 22, 0, 1}));
  const Point_cloud cloud = read_point_cloud(file.path());
  REQUIRE(cloud.points == Point_coordinates{{10, 11, 12}, {20, 21, 22}});
  REQUIRE(cloud.normals);
  CHECK(*cloud.normals == Normal_vectors{{1, 0, 0}, {0, 0, 1}});
}

TEST_CASE("read_point_cloud: PLY without normal properties has none", "[io]")
{
  const Temporary_file file(
      "no_normals.ply", ply_header("ascii", 1, {"double x", "double y", "double z"}) + "1 2 3\n");
  const Point_cloud cloud = read_point_cloud(file.path());
  CHECK(cloud.points == Point_coordinates{{1, 2, 3}});
  CHECK_FALSE(cloud.normals);
}

TEST_CASE("read_point_cloud: PLY with some of nx ny nz is an Input_error", "[io]")
{
  const Temporary_file file(
      "partial_normals.ply",
      ply_header("ascii", 1, {"float x", "float y", "float z", "float nx", "float nz"}) +
          "1 2 3 0 1\n");
  CHECK(error_of(file.path()) ==
        file.path() + ": malformed PLY header: the vertex element has the normal properties nx "
                      "nz but not ny (normals need all three or none)");
  // read_points does not look at normals.
  CHECK(read_points(file.path()) == Point_coordinates{{1, 2, 3}});
}

TEST_CASE("read_point_cloud: integer PLY normals are refused", "[io]")
{
  const Temporary_file file(
      "int_normals.ply",
      ply_header("ascii", 1, {"float x", "float y", "float z", "int nx", "int ny", "int nz"}) +
          "1 2 3 0 0 1\n");
  CHECK(error_of(file.path()) == file.path() +
                                     ": PLY vertex property 'nx' is of type int; only float and "
                                     "double normals are supported");
}

TEST_CASE("read_point_cloud: a zero or non-finite PLY normal names the vertex", "[io]")
{
  const Temporary_file zero("zero_normal.ply",
                            ply_header("ascii", 2, xyz_normals) + "0 0 0 0 0 1\n1 0 0 0 0 0\n");
  CHECK(error_of(zero.path()) == zero.path() + ": vertex 1: the normal is zero");
  const Temporary_file nan("nan_normal.ply",
                           ply_header("binary_little_endian", 1, xyz_normals) +
                               little_endian_floats({0, 0, 0, 0, std::nanf(""), 1}));
  CHECK(error_of(nan.path()) == nan.path() + ": vertex 0: normal ny is NaN");
}

TEST_CASE("read_point_cloud: XYZ with 6 columns keeps the normals, 3 columns has none", "[io]")
{
  const Temporary_file six("six.xyz", "# x y z nx ny nz\n0 0 0 0 0 1\n\n1 1 1 1 0 0\n");
  const Point_cloud cloud = read_point_cloud(six.path());
  CHECK(cloud.points == Point_coordinates{{0, 0, 0}, {1, 1, 1}});
  REQUIRE(cloud.normals);
  CHECK(*cloud.normals == Normal_vectors{{0, 0, 1}, {1, 0, 0}});

  const Temporary_file three("three.xyz", "2\n0 0 0\n1 1 1\n");
  const Point_cloud plain = read_point_cloud(three.path());
  CHECK(plain.points.size() == 2);
  CHECK_FALSE(plain.normals);
}

TEST_CASE("read_point_cloud: XYZ mixing 3 and 6 columns is an Input_error", "[io]")
{
  const Temporary_file file("mixed.xyz", "0 0 0 0 0 1\n1 1 1\n");
  CHECK(error_of(file.path()) ==
        file.path() + ": line 2: 3 values, the first point has 6 (normals must be given for "
                      "every point or none)");
  CHECK(read_points(file.path()).size() == 2);
}

TEST_CASE("read_point_cloud: a bad XYZ normal names the point and the line", "[io]")
{
  const Temporary_file zero("zero_normal.xyz", "0 0 0 0 0 1\n1 1 1 0 0 0\n");
  CHECK(error_of(zero.path()) == zero.path() + ": point 1 (line 2): the normal is zero");
  const Temporary_file inf("inf_normal.xyz", "0 0 0 0 0 1\n\n1 1 1 inf 0 0\n");
  CHECK(error_of(inf.path()) == inf.path() + ": point 1 (line 3): normal nx is infinite");
  // read_points keeps ignoring normals.
  CHECK(read_points(zero.path()).size() == 2);
}

TEST_CASE("read_point_cloud: NOFF normals, plain OFF none", "[io]")
{
  const Temporary_file noff("normals.off", "NOFF\n2 0 0\n0 0 0 0 1 0\n1 0 0 0 0 1\n");
  const Point_cloud cloud = read_point_cloud(noff.path());
  CHECK(cloud.points == Point_coordinates{{0, 0, 0}, {1, 0, 0}});
  REQUIRE(cloud.normals);
  CHECK(*cloud.normals == Normal_vectors{{0, 1, 0}, {0, 0, 1}});

  const Temporary_file off("plain.off", "OFF\n1 0 0\n1 2 3\n");
  CHECK_FALSE(read_point_cloud(off.path()).normals);

  const Temporary_file zero("zero_normal.off", "NOFF\n1 0 0\n0 0 0 0 0 0\n");
  CHECK(error_of(zero.path()) == zero.path() + ": vertex 0 (line 3): the normal is zero");
}
