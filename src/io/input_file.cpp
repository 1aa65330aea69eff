#include <holes3d/io/input_file.h>

#include <holes3d/io/read_point_cloud.h>

#include <filesystem>
#include <system_error>

namespace holes3d {

std::ifstream open_input_file(const std::string& path)
{
  std::error_code error;
  if (!std::filesystem::exists(path, error))
    throw Input_error(path, "no such file");
  if (!std::filesystem::is_regular_file(path, error))
    throw Input_error(path, "not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw Input_error(path, "cannot be opened");
  return in;
}

} // namespace holes3d
