// OFF: Geomview's [ST][C][N]OFF header, the counts, then the vertices (the faces are not read).
#include "reader_errors.h"
#include "readers.h"
#include "tokens.h"

namespace holes3d::io {

Point_cloud read_off(Input_bytes& bytes, bool keep_normals)
{
  const std::string& path = bytes.path();
  std::string line;
  std::vector<std::string_view> tokens;
  Input_location location;
  std::size_t line_number = 0;
  // The next line with content, '#' comments removed; location is its start.
  const auto next_line = [&]() {
    for (;;) {
      location = {};
      location.line = line_number + 1;
      location.byte_offset = bytes.offset();
      if (!bytes.next_line(line))
        return false;
      ++line_number;
      const std::size_t comment = line.find('#');
      if (comment != std::string::npos)
        line.erase(comment);
      split(line, tokens);
      if (!tokens.empty())
        return true;
    }
  };

  if (!next_line())
    throw Input_error(path, "no OFF header: the file holds only blank lines or comments");
  // Texture coordinates, colours and normals follow x y z.
  std::string_view keyword = tokens.front();
  const auto drop = [&keyword](std::string_view prefix) {
    const bool found = keyword.substr(0, prefix.size()) == prefix;
    if (found)
      keyword.remove_prefix(prefix.size());
    return found;
  };
  drop("ST");
  drop("C");
  const bool has_normals = drop("N");
  if (drop("4") || drop("n"))
    fail_at(path, location, quoted(tokens.front()) + ": only 3D OFF files are supported");
  if (keyword != "OFF")
    fail_at(path, location,
            "not an OFF file: the header is " + quoted(tokens.front()) +
                ", expected OFF, NOFF, COFF or CNOFF");
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (!counts.empty() && counts.front() == "BINARY")
    fail_at(path, location, "binary OFF is not supported");
  if (counts.empty()) {
    if (!next_line())
      throw Input_error(path, "the file ends after the OFF header, before the vertex count",
                        location);
    counts = tokens;
  }
  std::uint64_t vertex_count = 0, face_count = 0, edge_count = 0;
  if ((counts.size() != 3 && counts.size() != 2) || !parse_number(counts[0], vertex_count) ||
      !parse_number(counts[1], face_count) ||
      (counts.size() == 3 && !parse_number(counts[2], edge_count)))
    fail_at(path, location, "expected the counts 'vertices faces edges' (non-negative integers)");
  check_point_count(path, vertex_count);
  const std::size_t needed = has_normals ? 6 : 3;
  // A vertex line holds at least `needed` numbers and a blank after each but the last.
  if (vertex_count > (bytes.left() + 1) / (2 * needed))
    fail_at(path, location,
            "the header declares " + std::to_string(vertex_count) + " vertices, more than the " +
                std::to_string(bytes.left()) + " bytes after it can hold");

  Point_cloud cloud;
  Normal_vectors normals;
  cloud.points.reserve(static_cast<std::size_t>(vertex_count));
  if (keep_normals && has_normals)
    normals.reserve(static_cast<std::size_t>(vertex_count));
  while (cloud.points.size() < vertex_count) {
    if (!next_line())
      throw Input_error(path,
                        "the header declares " + std::to_string(vertex_count) +
                            " vertices, the file ends after " +
                            std::to_string(cloud.points.size()) + " (line " +
                            std::to_string(line_number) + ")",
                        location);
    location.element = "vertex";
    location.item = cloud.points.size();
    if (tokens.size() < needed)
      fail_at(path, location,
              std::to_string(tokens.size()) + " values, expected " +
                  (has_normals ? "6 (x y z nx ny nz)" : "at least 3 (x y z)"));
    Coordinates p{}, n{};
    for (std::size_t t = 0; t < tokens.size(); ++t) {
      double value = 0;
      if (!parse_number(tokens[t], value)) {
        location.property = t < 3 ? axis_names[t] : t < needed ? normal_names[t - 3] : "";
        fail_at(path, location,
                (t < 3 ? std::string("coordinate ") + axis_names[t]
                       : "value " + std::to_string(t + 1)) +
                    " is " + quoted(tokens[t]) + ", not a number");
      }
      // Geomview's order: x y z, the normal, then colour and texture coordinates.
      if (t < 3)
        p[t] = value;
      else if (t < needed)
        n[t - 3] = value;
    }
    check_finite(path, location, p);
    cloud.points.push_back(p);
    if (keep_normals && has_normals) {
      check_normal(path, location, n);
      normals.push_back(n);
    }
  }
  if (keep_normals && has_normals)
    cloud.normals = std::move(normals);
  return cloud;
}

} // namespace holes3d::io
