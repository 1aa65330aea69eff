#include "reader_errors.h"

#include <holes3d/core/types.h>

#include <cmath>
#include <limits>

namespace holes3d::io {

const char* const axis_names[3] = {"x", "y", "z"};
const char* const normal_names[3] = {"nx", "ny", "nz"};

std::string place(const Input_location& location)
{
  const std::string at = location.line > 0      ? "line " + std::to_string(location.line)
                         : location.byte_offset ? "byte " + std::to_string(*location.byte_offset)
                                                : std::string();
  if (!location.item)
    return at;
  const std::string item = std::to_string(*location.item);
  const std::string what = location.element == "vertex" || location.element == "point"
                               ? location.element + " " + item
                               : "element '" + location.element + "' item " + item;
  return at.empty() ? what : what + " (" + at + ")";
}

void fail_at(const std::string& path, const Input_location& location, const std::string& problem)
{
  const std::string where = place(location);
  throw Input_error(path, where.empty() ? problem : where + ": " + problem, location);
}

void check_finite(const std::string& path, const Input_location& location, const Coordinates& p)
{
  for (std::size_t c = 0; c < 3; ++c)
    if (!std::isfinite(p[c])) {
      Input_location named = location;
      named.property = axis_names[c];
      fail_at(path, named,
              std::string("coordinate ") + axis_names[c] + " is " +
                  (std::isnan(p[c]) ? "NaN" : "infinite"));
    }
}

void check_normal(const std::string& path, const Input_location& location, const Coordinates& n)
{
  for (std::size_t c = 0; c < 3; ++c)
    if (!std::isfinite(n[c])) {
      Input_location named = location;
      named.property = normal_names[c];
      fail_at(path, named,
              std::string("normal ") + normal_names[c] + " is " +
                  (std::isnan(n[c]) ? "NaN" : "infinite"));
    }
  if (n[0] == 0 && n[1] == 0 && n[2] == 0)
    fail_at(path, location, "the normal is zero");
}

void check_point_count(const std::string& path, std::uint64_t count)
{
  if (count > std::numeric_limits<Point_id>::max())
    throw Input_error(path, std::to_string(count) + " points: more than the 2^32 - 1 that " +
                                "32-bit point ids can name");
}

} // namespace holes3d::io
