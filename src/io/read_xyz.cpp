// XYZ: one point per line, "x y z" or "x y z nx ny nz".
#include "reader_errors.h"
#include "readers.h"
#include "tokens.h"

namespace holes3d::io {

namespace {

// The three numbers from tokens[first] on, each checked to be a number (finite: see the callers).
Coordinates parse_three(const std::string& path, Input_location& location,
                        const std::vector<std::string_view>& tokens, std::size_t first,
                        const char* const names[3], const char* what)
{
  Coordinates values{};
  for (std::size_t c = 0; c < 3; ++c)
    if (!parse_number(tokens[first + c], values[c])) {
      location.property = names[c];
      fail_at(path, location,
              std::string(what) + " " + names[c] + " is " + quoted(tokens[first + c]) +
                  ", not a number");
    }
  location.property.clear();
  return values;
}

} // namespace

Point_cloud read_xyz(Input_bytes& bytes, bool keep_normals)
{
  const std::string& path = bytes.path();
  Point_cloud cloud;
  Normal_vectors normals;
  std::size_t columns = 0; // of the first point line
  std::string line;
  std::vector<std::string_view> tokens;
  Input_location location;
  std::size_t line_number = 0;
  bool first_content = true;
  bool has_declared_count = false;
  std::uint64_t declared_count = 0;
  for (;;) {
    location = {};
    location.line = ++line_number;
    location.byte_offset = bytes.offset();
    if (!bytes.next_line(line))
      break;
    split(line, tokens);
    if (tokens.empty() || tokens.front().front() == '#')
      continue;
    // CGAL's XYZ writer may put the point count alone on the first line.
    if (first_content && tokens.size() == 1 && parse_number(tokens.front(), declared_count)) {
      has_declared_count = true;
      first_content = false;
      continue;
    }
    first_content = false;
    location.element = "point";
    location.item = cloud.points.size();
    if (tokens.size() != 3 && tokens.size() != 6)
      fail_at(path, location,
              "expected 3 or 6 numbers (x y z [nx ny nz]), found " + std::to_string(tokens.size()) +
                  " values");
    if (columns == 0)
      columns = tokens.size();
    // A normal for some points only would pair the rest with nothing: all or none.
    if (keep_normals && tokens.size() != columns)
      fail_at(path, location,
              std::to_string(tokens.size()) + " values, the first point has " +
                  std::to_string(columns) + " (normals must be given for every point or none)");
    const Coordinates p = parse_three(path, location, tokens, 0, axis_names, "coordinate");
    check_finite(path, location, p);
    // The normal columns must be numbers even when they are not kept.
    const Coordinates n = tokens.size() == 6
                              ? parse_three(path, location, tokens, 3, normal_names, "normal")
                              : Coordinates{};
    cloud.points.push_back(p);
    check_point_count(path, cloud.points.size());
    if (keep_normals && columns == 6) {
      check_normal(path, location, n);
      normals.push_back(n);
    }
  }
  if (has_declared_count && declared_count != cloud.points.size())
    throw Input_error(path, "the first line declares " + std::to_string(declared_count) +
                                " points, the file holds " + std::to_string(cloud.points.size()));
  if (keep_normals && columns == 6)
    cloud.normals = std::move(normals);
  return cloud;
}

} // namespace holes3d::io
