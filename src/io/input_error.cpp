#include <holes3d/io/input_error.h>

#include <utility>

namespace holes3d {

Input_error::Input_error(const std::string& path, const std::string& detail,
                         Input_location location)
    : std::runtime_error(path + ": " + detail), path_(path), detail_(detail),
      location_(std::move(location))
{
}

} // namespace holes3d
