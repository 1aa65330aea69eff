#include <holes3d/io/read_point_cloud.h>

#include <catch2/catch.hpp>

#include <algorithm>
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

TEST_CASE("read_point_cloud: a PLY normal given as a list is refused", "[io]")
{
  const Temporary_file file(
      "list_normals.ply",
      ply_header("ascii", 1,
                 {"float x", "float y", "float z", "float nx", "list uchar float ny", "float nz"}) +
          "1 2 3 0 1 0 1\n");
  CHECK(error_of(file.path()) ==
        file.path() + ": PLY vertex property 'ny' is a list; normals must be scalars");
  CHECK(read_points(file.path()) == Point_coordinates{{1, 2, 3}});
}

TEST_CASE("read_point_cloud: a zero or non-finite PLY normal names the vertex", "[io]")
{
  const Temporary_file zero("zero_normal.ply",
                            ply_header("ascii", 2, xyz_normals) + "0 0 0 0 0 1\n1 0 0 0 0 0\n");
  CHECK(error_of(zero.path()) == zero.path() + ": vertex 1 (line 12): the normal is zero");
  const Temporary_file nan("nan_normal.ply",
                           ply_header("binary_little_endian", 1, xyz_normals) +
                               little_endian_floats({0, 0, 0, 0, std::nanf(""), 1}));
  CHECK(error_of(nan.path()) ==
        nan.path() + ": vertex 0 (byte " +
            std::to_string(ply_header("binary_little_endian", 1, xyz_normals).size()) +
            "): normal ny is NaN");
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
        file.path() +
            ": point 1 (line 2): 3 values, the first point has 6 (normals must be given for "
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

// ---------------------------------------------------------------- PLY data of every shape

namespace {

const std::vector<std::string> ply_type_names = {
    "char", "int8",  "uchar", "uint8",  "short", "int16",   "ushort", "uint16",
    "int",  "int32", "uint",  "uint32", "float", "float32", "double", "float64"};

std::size_t ply_size(const std::string& type)
{
  // In ply_type_names' order: 4 names of each size 1, 2, 4, then float, float32 and double,
  // float64.
  static const std::size_t sizes[] = {1, 1, 1, 1, 2, 2, 2, 2, 4, 4, 4, 4, 4, 4, 8, 8};
  const auto at = std::find(ply_type_names.begin(), ply_type_names.end(), type);
  REQUIRE(at != ply_type_names.end());
  return sizes[at - ply_type_names.begin()];
}

// Binary PLY values of any type, in either byte order.
class Ply_data
{
public:
  explicit Ply_data(bool little_endian) : little_endian_(little_endian) {}

  Ply_data& value(const std::string& type, double v)
  {
    std::uint64_t bits = 0;
    const std::size_t size = ply_size(type);
    if (type == "float" || type == "float32") {
      const float f = static_cast<float>(v);
      std::uint32_t narrow = 0;
      std::memcpy(&narrow, &f, 4);
      bits = narrow;
    } else if (type == "double" || type == "float64") {
      std::memcpy(&bits, &v, 8);
    } else {
      bits = static_cast<std::uint64_t>(static_cast<std::int64_t>(v));
    }
    for (std::size_t i = 0; i < size; ++i) {
      const std::size_t shift = 8 * (little_endian_ ? i : size - 1 - i);
      bytes_ += static_cast<char>((bits >> shift) & 0xff);
    }
    return *this;
  }
  const std::string& bytes() const { return bytes_; }
  std::size_t size() const { return bytes_.size(); }

private:
  bool little_endian_;
  std::string bytes_;
};

// The Input_error read_points throws, or a failed test.
Input_error read_error(const std::string& path)
{
  try {
    read_points(path);
  } catch (const Input_error& error) {
    return error;
  }
  FAIL("read_points accepted " + path);
  return Input_error(path, "");
}

} // namespace

TEST_CASE("binary PLY: a negative list count in the vertex element names vertex, list, byte",
          "[io][issue15]")
{
  // The fuzz finding of issue 15: the vertex element carries a list with a short count.
  const std::string header = "ply\nformat binary_little_endian 1.0\ncomment seed\n"
                             "element vertex 8\nproperty float x\nproperty float y\n"
                             "property float z\nproperty float nx\nproperty float ny\n"
                             "property float nz\nproperty uchar r.0\ncomment sce 1\n"
                             "property list short int vertex__indices\nend_header\n";
  Ply_data data(true);
  std::size_t count_offset = 0;
  for (int v = 0; v < 8; ++v) {
    for (double value : {double(v), 0.0, 1.0, 0.0, 0.0, 1.0})
      data.value("float", value);
    data.value("uchar", 7);
    if (v == 5)
      count_offset = header.size() + data.size();
    data.value("short", v == 5 ? -3 : 2).value("int", 0).value("int", 1);
  }
  const Temporary_file file("negative_list.ply", header + data.bytes());
  for (const bool normals : {false, true}) {
    Input_error error("", "");
    try {
      if (normals)
        read_point_cloud(file.path());
      else
        read_points(file.path());
      FAIL("accepted");
    } catch (const Input_error& caught) {
      error = caught;
    }
    CHECK(std::string(error.what()) ==
          file.path() + ": vertex 5 (byte " + std::to_string(count_offset) +
              "): list 'vertex__indices' has the count -3 (short); a count must be >= 0");
    CHECK(error.location().element == "vertex");
    CHECK(error.location().item == std::uint64_t(5));
    CHECK(error.location().property == "vertex__indices");
    CHECK(error.location().byte_offset == std::uint64_t(count_offset));
  }
}

TEST_CASE("binary PLY: a list count beyond the bytes left is refused before it is believed",
          "[io][issue15]")
{
  // Issue 15's 201-byte file: three vertices, each with 2e9 ints in a list.
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                             "property float x\nproperty float y\nproperty float z\n"
                             "property list int int l\nend_header\n";
  Ply_data data(true);
  for (int v = 0; v < 3; ++v)
    data.value("float", v).value("float", 0).value("float", 0).value("int", 2e9);
  const Temporary_file file("huge_list.ply", header + data.bytes());
  const Input_error error = read_error(file.path());
  const std::size_t at = header.size() + 12;
  CHECK(std::string(error.what()) ==
        file.path() + ": vertex 0 (byte " + std::to_string(at) +
            "): list 'l' declares 2000000000 items of 4 bytes (int), more than the " +
            std::to_string(header.size() + data.size() - at - 4) + " bytes left in the file");
  CHECK(error.location().property == "l");
}

TEST_CASE("binary PLY: lists of every count and item type, both byte orders, are skipped exactly",
          "[io]")
{
  for (const bool little : {true, false})
    for (const std::string& count_type : ply_type_names) {
      if (count_type.find("float") != std::string::npos || count_type == "double")
        continue;
      for (const std::string& item_type : ply_type_names) {
        CAPTURE(little, count_type, item_type);
        const std::string header =
            std::string("ply\nformat ") + (little ? "binary_little_endian" : "binary_big_endian") +
            " 1.0\nelement vertex 3\nproperty double x\nproperty list " + count_type + " " +
            item_type + " l\nproperty float y\nproperty " + item_type + " z\nend_header\n";
        Ply_data data(little);
        for (int v = 0; v < 3; ++v) {
          data.value("double", 0.5 + v).value(count_type, v);
          for (int i = 0; i < v; ++i)
            data.value(item_type, 100 + i);
          data.value("float", -v).value(item_type, 10 * v);
        }
        const Temporary_file file("lists.ply", header + data.bytes());
        CHECK(read_points(file.path()) ==
              Point_coordinates{{0.5, 0, 0}, {1.5, -1, 10}, {2.5, -2, 20}});
      }
    }
}

TEST_CASE("binary PLY: negative counts of signed types and the largest unsigned counts are refused",
          "[io][issue15]")
{
  for (const std::string& count_type :
       std::vector<std::string>{"char", "short", "int", "uchar", "ushort", "uint"}) {
    CAPTURE(count_type);
    const bool is_signed = count_type[0] != 'u';
    const double count = is_signed ? -1 : std::pow(2.0, 8.0 * double(ply_size(count_type))) - 1;
    const std::string header = "ply\nformat binary_big_endian 1.0\nelement vertex 2\n"
                               "property float x\nproperty float y\nproperty float z\n"
                               "property list " +
                               count_type + " int l\nend_header\n";
    Ply_data data(false);
    data.value("float", 0).value("float", 0).value("float", 0).value(count_type, 0);
    data.value("float", 1).value("float", 0).value("float", 0).value(count_type, count);
    data.value("int", 7);
    const Temporary_file file("extreme_count.ply", header + data.bytes());
    const Input_error error = read_error(file.path());
    const std::string prefix = file.path() + ": vertex 1 (byte " +
                               std::to_string(header.size() + 12 + ply_size(count_type) + 12) +
                               "): list 'l' ";
    CHECK(std::string(error.what()) ==
          prefix + (is_signed ? "has the count -1 (" + count_type + "); a count must be >= 0"
                              : "declares " + std::to_string(std::uint64_t(count)) +
                                    " items of 4 bytes (int), more than the 4 bytes left in the "
                                    "file"));
  }
}

TEST_CASE("binary PLY: a row cut by the end of the file names the property", "[io][issue15]")
{
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 2\n"
                             "property float x\nproperty list uchar int l\nproperty float y\n"
                             "property float z\nend_header\n";
  Ply_data data(true);
  data.value("float", 0).value("uchar", 2).value("int", 0).value("int", 0);
  data.value("float", 0).value("float", 0);
  data.value("float", 1).value("uchar", 0).value("float", 0); // z missing
  const Temporary_file file("cut_row.ply", header + data.bytes());
  const Input_error error = read_error(file.path());
  CHECK(std::string(error.what()) ==
        file.path() + ": vertex 1 (byte " + std::to_string(header.size() + data.size()) +
            "): property 'z' (float) runs past the end of the file (truncated binary PLY)");
  CHECK(error.location().property == "z");
  CHECK(error.location().item == std::uint64_t(1));
}

TEST_CASE("PLY: elements before the vertex element are skipped, those after it never read", "[io]")
{
  for (const bool ascii : {true, false}) {
    CAPTURE(ascii);
    const std::string header =
        std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") +
        " 1.0\nobj_info scanner 7\nelement face 2\nproperty list uchar int vertex_indices\n"
        "property uchar flags\ncomment between\nelement vertex 2\nproperty float x\n"
        "property float y\nproperty float z\nproperty list ushort double extra\n"
        "element edge 1000000000\nproperty list int int pairs\nend_header\n";
    // What follows the vertices is neither complete nor valid: it is not read.
    std::string body;
    if (ascii) {
      body = "3 0 1 2 9\n\n0 9\n1 2 3 1 0.5\n4 5 6 0\n-5 junk\n";
    } else {
      Ply_data data(true);
      data.value("uchar", 3).value("int", 0).value("int", 1).value("int", 2).value("uchar", 9);
      data.value("uchar", 0).value("uchar", 9);
      data.value("float", 1).value("float", 2).value("float", 3);
      data.value("ushort", 1).value("double", 0.5);
      data.value("float", 4).value("float", 5).value("float", 6).value("ushort", 0);
      data.value("int", -5);
      body = data.bytes();
    }
    const Temporary_file file(ascii ? "before_after.ply" : "before_after_binary.ply",
                              header + body);
    CHECK(read_points(file.path()) == Point_coordinates{{1, 2, 3}, {4, 5, 6}});
  }
}

TEST_CASE("PLY: coordinates and normals of every scalar type", "[io]")
{
  for (const std::string& format :
       std::vector<std::string>{"ascii", "binary_little_endian", "binary_big_endian"})
    for (const std::string& type : ply_type_names) {
      CAPTURE(format, type);
      const std::string header = "ply\nformat " + format + " 1.0\nelement vertex 2\nproperty " +
                                 type + " x\nproperty " + type + " y\nproperty " + type +
                                 " z\nproperty " + type + " nx\nproperty " + type +
                                 " ny\nproperty " + type + " nz\nend_header\n";
      const std::vector<double> values = {1, 2, 3, 0, 0, 1, 100, 0, 7, 1, 0, 0};
      std::string body;
      if (format == "ascii") {
        for (std::size_t i = 0; i < values.size(); ++i)
          body += std::to_string(int(values[i])) + (i % 6 == 5 ? "\n" : " ");
      } else {
        Ply_data data(format == "binary_little_endian");
        for (double value : values)
          data.value(type, value);
        body = data.bytes();
      }
      const Temporary_file file("typed.ply", header + body);
      const Point_cloud cloud = read_point_cloud(file.path());
      CHECK(cloud.points == Point_coordinates{{1, 2, 3}, {100, 0, 7}});
      REQUIRE(cloud.normals);
      CHECK(*cloud.normals == Normal_vectors{{0, 0, 1}, {1, 0, 0}});
    }
}

TEST_CASE("ascii PLY: bad list counts name the vertex, the line and the list", "[io][issue15]")
{
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                             "property float y\nproperty float z\n"
                             "property list uchar int l\nend_header\n";
  const auto message = [&](const std::string& second_row) {
    const Temporary_file file("ascii_list.ply", header + "0 0 0 1 5\n" + second_row + "\n");
    const Input_error error = read_error(file.path());
    CHECK(error.location().line == 10);
    CHECK(error.location().byte_offset == std::uint64_t(header.size() + 10));
    CHECK(error.location().property == "l");
    return error.detail();
  };
  CHECK(message("1 0 0 -1") == "vertex 1 (line 10): list 'l' has the count '-1', not an integer "
                               ">= 0 of type uchar");
  CHECK(message("1 0 0 256 1") == "vertex 1 (line 10): list 'l' has the count '256', not an "
                                  "integer >= 0 of type uchar");
  CHECK(message("1 0 0 200 1 2") ==
        "vertex 1 (line 10): too few values for the header's properties (6 on the line)");
  CHECK(message("1 0 0") == "vertex 1 (line 10): list 'l' has no count");
  CHECK(message("1 0 0 1 x") ==
        "vertex 1 (line 10): property 'l' is 'x', not an integer of type int");
}

TEST_CASE("counts beyond the file's bytes are refused before anything is allocated",
          "[io][issue15]")
{
  const auto detail = [](const std::string& name, const std::string& content) {
    const Temporary_file file(name, content);
    return read_error(file.path()).detail();
  };
  const std::string xyz = "property float x\nproperty float y\nproperty float z\n";
  CHECK(detail("huge_vertex.ply", "ply\nformat binary_little_endian 1.0\nelement vertex "
                                  "4294967295\n" +
                                      xyz + "end_header\n" + std::string(24, '\0')) ==
        "truncated binary PLY: the header declares 4294967295 vertices of 12 bytes, the file "
        "holds 24 bytes of vertex data (2 complete vertices)");
  const std::string faces_first = "ply\nformat binary_little_endian 1.0\nelement face "
                                  "18446744073709551615\nproperty list uchar int v\n"
                                  "element vertex 1\n" +
                                  xyz + "end_header\n";
  CHECK(detail("huge_faces.ply", faces_first + std::string(40, '\0')) ==
        "truncated binary PLY: element 'face' (18446744073709551615 items of at least 1 bytes) "
        "runs past the end of the file (40 bytes left at byte " +
            std::to_string(faces_first.size()) + ")");
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 4294967295\n" + xyz + "end_header\n";
  CHECK(detail("huge_vertex_ascii.ply", ascii + "0 0 0\n") ==
        "the header declares 4294967295 vertices of at least 3 values, more than the 6 bytes "
        "after byte " +
            std::to_string(ascii.size()) + " can hold");
  CHECK(detail("huge.off", "OFF\n4000000000 1 0\n0 0 0\n") ==
        "line 2: the header declares 4000000000 vertices, more than the 6 bytes after it can "
        "hold");
  CHECK(detail("more_than_ids.off", "OFF\n4294967296 1 0\n0 0 0\n") ==
        "4294967296 points: more than the 2^32 - 1 that 32-bit point ids can name");
}

TEST_CASE("PLY: a name with bytes that are not printable is refused, quoted", "[io]")
{
  // A fuzz finding: the raw name went into the message, whose NUL byte cut what().
  std::string header = ply_header("ascii", 1, {"float x", "float y", "float z", "uchar r"});
  header.replace(header.find(" r\n"), 3, std::string(" r\0\x1b\n", 5));
  const Temporary_file file("nul_name.ply", header + "0 0 0 7\n");
  const Input_error error = read_error(file.path());
  CHECK(std::string(error.what()) == file.path() + ": " + error.detail());
  CHECK(error.detail() ==
        "PLY header line 7: the property name 'r\\x00\\x1b' is not printable ASCII");
}
