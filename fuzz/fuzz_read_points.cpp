// libFuzzer target: the bytes as a point cloud file of one format (HOLES3D_FUZZ_EXTENSION, with
// the dot). An Input_error is the expected answer to bad bytes; a crash, a sanitizer report,
// any other exception, an allocation beyond -malloc_limit_mb, or a cloud or an error that
// breaks the readers' promises is a finding.
#include <holes3d/io/read_point_cloud.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include <unistd.h>

#ifndef HOLES3D_FUZZ_EXTENSION
#error "define HOLES3D_FUZZ_EXTENSION, e.g. \".ply\""
#endif

namespace {

// The readers take a path (they check the extension and the file size): one file per process,
// rewritten for each input, removed at exit.
class Input_file
{
public:
  Input_file()
      : path_((std::filesystem::temp_directory_path() /
               ("holes3d-fuzz-" + std::to_string(::getpid()) + HOLES3D_FUZZ_EXTENSION))
                  .string())
  {
  }
  ~Input_file() { std::remove(path_.c_str()); }
  const std::string& write(const std::uint8_t* data, std::size_t size)
  {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out.flush())
      std::abort();
    return path_;
  }

private:
  std::string path_;
};

bool is_finite(const std::array<double, 3>& v)
{
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

void require(bool condition, const char* promise)
{
  if (!condition) {
    std::fprintf(stderr, "broken promise: %s\n", promise);
    std::abort();
  }
}

// An error names the file and, when it gives a byte offset, one inside the file.
void check_error(const holes3d::Input_error& error, const std::string& path, std::size_t size)
{
  require(error.path() == path, "an Input_error names the file");
  require(std::string(error.what()) == path + ": " + error.detail(), "what() is path: detail");
  const std::optional<std::uint64_t>& offset = error.location().byte_offset;
  require(!offset || *offset <= size, "an error's byte offset lies in the file");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  static Input_file file;
  const std::string& path = file.write(data, size);

  std::optional<holes3d::Point_coordinates> points;
  try {
    points = holes3d::read_points(path);
  } catch (const holes3d::Input_error& error) {
    check_error(error, path, size);
  }
  try {
    const holes3d::Point_cloud cloud = holes3d::read_point_cloud(path);
    // read_point_cloud checks everything read_points does, and the normals.
    require(points && cloud.points == *points, "read_point_cloud's points are read_points'");
    require(!cloud.points.empty(), "a cloud has points");
    for (const auto& p : cloud.points)
      require(is_finite(p), "coordinates are finite");
    if (cloud.normals) {
      require(cloud.normals->size() == cloud.points.size(), "one normal per point");
      for (const auto& n : *cloud.normals)
        require(is_finite(n) && (n[0] != 0 || n[1] != 0 || n[2] != 0),
                "normals are finite and not zero");
    }
  } catch (const holes3d::Input_error& error) {
    check_error(error, path, size);
  }
  return 0;
}
