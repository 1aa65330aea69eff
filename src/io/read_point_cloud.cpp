// The public readers: the file checked and opened, the format chosen by the extension.
#include <holes3d/io/read_point_cloud.h>

#include "input_bytes.h"
#include "readers.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace holes3d {

const std::vector<std::string>& supported_point_extensions()
{
  static const std::vector<std::string> extensions = {"ply", "xyz", "off"};
  return extensions;
}

namespace {

std::string lower_extension(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  if (!extension.empty())
    extension.erase(0, 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

std::string supported_list()
{
  std::string list;
  for (const std::string& extension : supported_point_extensions())
    list += (list.empty() ? "." : ", .") + extension;
  return list;
}

// Missing files and directories are reported before the extension: the likelier slip.
void check_regular_file(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code error;
  const fs::file_status status = fs::status(path, error);
  if (status.type() == fs::file_type::not_found)
    throw Input_error(path, "no such file");
  if (error)
    throw Input_error(path, "cannot access: " + error.message());
  if (fs::is_directory(status))
    throw Input_error(path, "is a directory, not a point cloud file");
  if (!fs::is_regular_file(status))
    throw Input_error(path, "not a regular file");
}

// Opens the file in binary mode and returns its size, which must not be 0.
std::uint64_t open_nonempty(const std::string& path, std::ifstream& in)
{
  in.open(path, std::ios::binary);
  if (!in)
    throw Input_error(path, std::string("cannot open: ") + std::strerror(errno));
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (error)
    throw Input_error(path, "cannot read the file size: " + error.message());
  if (size == 0)
    throw Input_error(path, "the file is empty");
  return size;
}

Point_cloud read_cloud(const std::string& path, bool keep_normals)
{
  if (path.empty())
    throw Input_error(path, "empty file name");
  check_regular_file(path);
  const std::string extension = lower_extension(path);
  const auto& supported = supported_point_extensions();
  if (std::find(supported.begin(), supported.end(), extension) == supported.end())
    throw Input_error(path, (extension.empty() ? std::string("no file extension")
                                               : "unknown extension '." + extension + "'") +
                                "; supported: " + supported_list());
  std::ifstream in;
  const std::uint64_t size = open_nonempty(path, in);
  io::Input_bytes bytes(path, in, size);
  Point_cloud cloud = extension == "ply"   ? io::read_ply(bytes, keep_normals)
                      : extension == "xyz" ? io::read_xyz(bytes, keep_normals)
                                           : io::read_off(bytes, keep_normals);
  if (cloud.points.empty())
    throw Input_error(path, "the file holds no points");
  return cloud;
}

} // namespace

Point_coordinates read_points(const std::string& path)
{
  return read_cloud(path, false).points;
}

Point_cloud read_point_cloud(const std::string& path)
{
  return read_cloud(path, true);
}

} // namespace holes3d
