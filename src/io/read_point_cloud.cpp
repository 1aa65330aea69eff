#include <holes3d/io/read_point_cloud.h>

#include <CGAL/IO/read_ply_points.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <streambuf>
#include <string_view>
#include <system_error>
#include <tuple>

namespace holes3d {

Input_error::Input_error(const std::string& path, const std::string& detail)
    : std::runtime_error(path + ": " + detail), path_(path), detail_(detail)
{
}

const std::vector<std::string>& supported_point_extensions()
{
  static const std::vector<std::string> extensions = {"ply", "xyz", "off"};
  return extensions;
}

namespace {

using Coordinates = std::array<double, 3>;

constexpr std::uint64_t max_points = std::numeric_limits<Point_id>::max();
constexpr const char* axis_names[] = {"x", "y", "z"};
constexpr const char* normal_names[] = {"nx", "ny", "nz"};

// ------------------------------------------------------------------ text helpers

// A token as it appears in a message: printable ASCII kept, other bytes as \xNN, long ones cut,
// so that binary garbage cannot wreck the terminal.
std::string quoted(std::string_view token)
{
  constexpr std::size_t limit = 24;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", static_cast<unsigned int>(c));
      out += escaped;
    }
  }
  if (token.size() > limit)
    out += "...";
  return out + "'";
}

std::string at_line(std::size_t line)
{
  return "line " + std::to_string(line);
}

bool is_blank(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

void split(std::string_view line, std::vector<std::string_view>& tokens)
{
  tokens.clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i]))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i]))
      ++i;
    if (i > start)
      tokens.push_back(line.substr(start, i - start));
  }
}

// A number filling the whole token: a decimal floating-point number for double (from_chars
// also accepts nan and inf, which the callers then reject by name), an integer otherwise.
template <class Number>
bool parse_number(std::string_view token, Number& value)
{
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  const char* last = token.data() + token.size();
  const auto [end, error] = std::from_chars(token.data(), last, value);
  return error == std::errc() && end == last;
}

std::string number_problem(std::string_view token)
{
  double value = 0;
  if (!parse_number(token, value))
    return quoted(token) + ", not a number";
  return std::isnan(value) ? std::string("NaN") : std::string("infinite");
}

// "point 7 (line 9): coordinate y is NaN" unless all three are finite.
void check_finite(const std::string& path, const char* kind, std::size_t index,
                  const Coordinates& p, std::size_t line)
{
  for (std::size_t c = 0; c < 3; ++c)
    if (!std::isfinite(p[c]))
      throw Input_error(path, std::string(kind) + " " + std::to_string(index) +
                                  (line ? " (" + at_line(line) + ")" : std::string()) +
                                  ": coordinate " + axis_names[c] + " is " +
                                  (std::isnan(p[c]) ? "NaN" : "infinite"));
}

// A normal must give a direction: finite and not zero.
void check_normal(const std::string& path, const char* kind, std::size_t index,
                  const Coordinates& n, std::size_t line)
{
  const std::string where = std::string(kind) + " " + std::to_string(index) +
                            (line ? " (" + at_line(line) + ")" : std::string()) + ": ";
  for (std::size_t c = 0; c < 3; ++c)
    if (!std::isfinite(n[c]))
      throw Input_error(path, where + "normal " + normal_names[c] + " is " +
                                  (std::isnan(n[c]) ? "NaN" : "infinite"));
  if (n[0] == 0 && n[1] == 0 && n[2] == 0)
    throw Input_error(path, where + "the normal is zero");
}

// The three values from tokens[first] on, already checked to be numbers.
Coordinates parse_normal(const std::vector<std::string_view>& tokens, std::size_t first)
{
  Coordinates n{};
  for (std::size_t c = 0; c < 3; ++c)
    parse_number(tokens[first + c], n[c]);
  return n;
}

// Parses the coordinate tokens of one point; a token that is no number is named.
Coordinates parse_coordinates(const std::string& path, const char* kind, std::size_t index,
                              const std::vector<std::string_view>& tokens, std::size_t line)
{
  Coordinates p{};
  for (std::size_t c = 0; c < 3; ++c)
    if (!parse_number(tokens[c], p[c]))
      throw Input_error(path, at_line(line) + ": coordinate " + axis_names[c] + " of " + kind +
                                  " " + std::to_string(index) + ": " + quoted(tokens[c]) +
                                  " is not a number");
  check_finite(path, kind, index, p, line);
  return p;
}

void check_numbers(const std::string& path, const std::vector<std::string_view>& tokens,
                   std::size_t first, std::size_t line)
{
  double value = 0;
  for (std::size_t t = first; t < tokens.size(); ++t)
    if (!parse_number(tokens[t], value))
      throw Input_error(path, at_line(line) + ": value " + std::to_string(t + 1) + ": " +
                                  quoted(tokens[t]) + " is not a number");
}

void check_point_count(const std::string& path, std::uint64_t count)
{
  if (count > max_points)
    throw Input_error(path, std::to_string(count) + " points: more than the 2^32 - 1 that " +
                                "32-bit point ids can name");
}

// ------------------------------------------------------------------ opening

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

void check_stream(const std::string& path, const std::ifstream& in)
{
  if (in.bad())
    throw Input_error(path, "read error");
}

// ------------------------------------------------------------------ XYZ

Point_cloud read_xyz(const std::string& path, std::ifstream& in, bool keep_normals)
{
  Point_cloud cloud;
  Point_coordinates& points = cloud.points;
  Normal_vectors normals;
  std::size_t columns = 0; // of the first point line
  std::string line;
  std::vector<std::string_view> tokens;
  std::size_t line_number = 0;
  bool first_content = true;
  bool has_declared_count = false;
  std::uint64_t declared_count = 0;
  while (std::getline(in, line)) {
    ++line_number;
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
    if (tokens.size() != 3 && tokens.size() != 6)
      throw Input_error(path, at_line(line_number) +
                                  ": expected 3 or 6 numbers (x y z [nx ny nz]), found " +
                                  std::to_string(tokens.size()) + " values");
    if (columns == 0)
      columns = tokens.size();
    // A normal for some points only would pair the rest with nothing: all or none.
    if (keep_normals && tokens.size() != columns)
      throw Input_error(path, at_line(line_number) + ": " + std::to_string(tokens.size()) +
                                  " values, the first point has " + std::to_string(columns) +
                                  " (normals must be given for every point or none)");
    const std::size_t index = points.size();
    points.push_back(parse_coordinates(path, "point", index, tokens, line_number));
    check_numbers(path, tokens, 3, line_number);
    check_point_count(path, points.size());
    if (keep_normals && columns == 6) {
      normals.push_back(parse_normal(tokens, 3));
      check_normal(path, "point", index, normals.back(), line_number);
    }
  }
  check_stream(path, in);
  if (has_declared_count && declared_count != points.size())
    throw Input_error(path, "the first line declares " + std::to_string(declared_count) +
                                " points, the file holds " + std::to_string(points.size()));
  if (keep_normals && columns == 6)
    cloud.normals = std::move(normals);
  return cloud;
}

// ------------------------------------------------------------------ OFF

Point_cloud read_off(const std::string& path, std::ifstream& in, bool keep_normals)
{
  std::string line;
  std::vector<std::string_view> tokens;
  std::size_t line_number = 0;
  // The next line with content, '#' comments removed.
  const auto next_line = [&]() {
    while (std::getline(in, line)) {
      ++line_number;
      const std::size_t comment = line.find('#');
      if (comment != std::string::npos)
        line.erase(comment);
      split(line, tokens);
      if (!tokens.empty())
        return true;
    }
    return false;
  };

  if (!next_line())
    throw Input_error(path, "no OFF header: the file holds only blank lines or comments");
  // Geomview's [ST][C][N]OFF: texture coordinates, colours and normals follow x y z.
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
    throw Input_error(path, at_line(line_number) + ": " + quoted(tokens.front()) +
                                ": only 3D OFF files are supported");
  if (keyword != "OFF")
    throw Input_error(path, at_line(line_number) + ": not an OFF file: the header is " +
                                quoted(tokens.front()) + ", expected OFF, NOFF, COFF or CNOFF");
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (!counts.empty() && counts.front() == "BINARY")
    throw Input_error(path, at_line(line_number) + ": binary OFF is not supported");
  if (counts.empty()) {
    if (!next_line())
      throw Input_error(path, "the file ends after the OFF header, before the vertex count");
    counts = tokens;
  }
  std::uint64_t vertex_count = 0, face_count = 0, edge_count = 0;
  if ((counts.size() != 3 && counts.size() != 2) || !parse_number(counts[0], vertex_count) ||
      !parse_number(counts[1], face_count) ||
      (counts.size() == 3 && !parse_number(counts[2], edge_count)))
    throw Input_error(path, at_line(line_number) +
                                ": expected the counts 'vertices faces edges' (non-negative "
                                "integers)");
  check_point_count(path, vertex_count);

  const std::size_t needed = has_normals ? 6 : 3;
  Point_cloud cloud;
  Point_coordinates& points = cloud.points;
  Normal_vectors normals;
  points.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(vertex_count, 1u << 20)));
  while (points.size() < vertex_count) {
    if (!next_line())
      throw Input_error(path, "the header declares " + std::to_string(vertex_count) +
                                  " vertices, the file ends after " +
                                  std::to_string(points.size()) + " (" + at_line(line_number) +
                                  ")");
    if (tokens.size() < needed)
      throw Input_error(path, at_line(line_number) + ": vertex " + std::to_string(points.size()) +
                                  " has " + std::to_string(tokens.size()) + " values, expected " +
                                  (has_normals ? "6 (x y z nx ny nz)" : "at least 3 (x y z)"));
    const std::size_t index = points.size();
    points.push_back(parse_coordinates(path, "vertex", index, tokens, line_number));
    check_numbers(path, tokens, 3, line_number);
    if (keep_normals && has_normals) {
      // Geomview's order: x y z, the normal, then colour and texture coordinates.
      normals.push_back(parse_normal(tokens, 3));
      check_normal(path, "vertex", index, normals.back(), line_number);
    }
  }
  check_stream(path, in);
  if (keep_normals && has_normals)
    cloud.normals = std::move(normals);
  return cloud;
}

// ------------------------------------------------------------------ PLY

enum class Ply_format { ascii, binary_little_endian, binary_big_endian };

struct Ply_property
{
  std::string name;
  std::string type;       // scalar type, or the item type of a list
  std::string count_type; // empty for a scalar
  bool is_list() const { return !count_type.empty(); }
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<Ply_property> properties;
};

struct Ply_header
{
  Ply_format format = Ply_format::ascii;
  std::string format_name;
  std::vector<Ply_element> elements;
  std::size_t vertex = 0; // index of the vertex element
  std::size_t lines = 0;  // header lines, end_header included
  std::uint64_t data_offset = 0;
};

// The PLY scalar types CGAL's reader knows, with their size in bytes (0: unknown).
std::size_t ply_type_size(std::string_view type)
{
  static const std::pair<std::string_view, std::size_t> types[] = {
      {"char", 1},   {"int8", 1},    {"uchar", 1},  {"uint8", 1},  {"short", 2}, {"int16", 2},
      {"ushort", 2}, {"uint16", 2},  {"int", 4},    {"int32", 4},  {"uint", 4},  {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  for (const auto& [name, size] : types)
    if (name == type)
      return size;
  return 0;
}

bool is_ply_float(std::string_view type)
{
  return type == "float" || type == "float32" || type == "double" || type == "float64";
}

// The range of a PLY integer type (callers check ply_type_size first).
std::pair<std::int64_t, std::int64_t> ply_integer_range(std::string_view type)
{
  const bool is_unsigned = type.front() == 'u';
  const std::size_t bits = 8 * ply_type_size(type);
  if (is_unsigned)
    return {0, (std::int64_t(1) << bits) - 1};
  return {-(std::int64_t(1) << (bits - 1)), (std::int64_t(1) << (bits - 1)) - 1};
}

bool is_vertex_element(const std::string& name)
{
  return name == "vertex" || name == "vertices";
}

// One header line, without its '\n' and trailing '\r'; false at the end of the file. Lines are
// capped so that a binary file given a .ply name cannot be slurped whole.
bool read_header_line(std::istream& in, std::string& line)
{
  constexpr std::size_t max_length = 1 << 16;
  line.clear();
  for (int c = in.get(); c != std::char_traits<char>::eof(); c = in.get()) {
    if (c == '\n') {
      if (!line.empty() && line.back() == '\r')
        line.pop_back();
      return true;
    }
    if (line.size() == max_length)
      return true;
    line += static_cast<char>(c);
  }
  return !line.empty();
}

// Whether the vertex element carries normals: all of nx, ny, nz as float or double, or none.
bool has_ply_normals(const std::string& path, const Ply_element& vertex)
{
  std::string present, missing;
  for (const char* name : normal_names) {
    const auto found =
        std::find_if(vertex.properties.begin(), vertex.properties.end(),
                     [name](const Ply_property& property) { return property.name == name; });
    (found == vertex.properties.end() ? missing : present) += std::string(" ") + name;
    if (found != vertex.properties.end() && (found->is_list() || !is_ply_float(found->type)))
      throw Input_error(path, "PLY vertex property '" + std::string(name) + "' is " +
                                  (found->is_list() ? "a list" : "of type " + found->type) +
                                  "; only float and double normals are supported");
  }
  if (!present.empty() && !missing.empty())
    throw Input_error(path, "malformed PLY header: the vertex element has the normal "
                            "properties" +
                                present + " but not" + missing +
                                " (normals need all three or none)");
  return missing.empty();
}

Ply_header read_ply_header(const std::string& path, std::ifstream& in)
{
  constexpr std::size_t max_header_lines = 100000;
  Ply_header header;
  std::string line;
  std::vector<std::string_view> tokens;
  const auto error = [&](const std::string& detail) {
    return Input_error(path, "PLY header " + at_line(header.lines) + ": " + detail);
  };

  header.lines = 1;
  if (!read_header_line(in, line) || (split(line, tokens), tokens.size() != 1) ||
      tokens.front() != "ply")
    throw Input_error(path, "not a PLY file: the first line is not 'ply'");

  bool has_format = false;
  bool has_end = false;
  while (!has_end && header.lines < max_header_lines && read_header_line(in, line)) {
    ++header.lines;
    split(line, tokens);
    if (tokens.empty())
      continue;
    const std::string_view keyword = tokens.front();
    if (keyword == "comment" || keyword == "obj_info")
      continue;
    if (keyword == "end_header") {
      has_end = true;
    } else if (keyword == "format") {
      if (has_format || !header.elements.empty())
        throw error("unexpected 'format' line");
      if (tokens.size() != 3)
        throw error("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (tokens[1] == "ascii")
        header.format = Ply_format::ascii;
      else if (tokens[1] == "binary_little_endian")
        header.format = Ply_format::binary_little_endian;
      else if (tokens[1] == "binary_big_endian")
        header.format = Ply_format::binary_big_endian;
      else
        throw error("unknown format " + quoted(tokens[1]) +
                    " (expected ascii, binary_little_endian or binary_big_endian)");
      if (tokens[2] != "1.0")
        throw error("unsupported PLY version " + quoted(tokens[2]) + " (expected 1.0)");
      header.format_name = std::string(tokens[1]);
      has_format = true;
    } else if (keyword == "element") {
      if (!has_format)
        throw error("'element' before the 'format' line");
      Ply_element element;
      if (tokens.size() != 3 || !parse_number(tokens[2], element.count))
        throw error("expected 'element <name> <count>' with a non-negative integer count");
      element.name = std::string(tokens[1]);
      element.line = header.lines;
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty())
        throw error("'property' before any 'element'");
      Ply_property property;
      if (tokens.size() >= 2 && tokens[1] == "list") {
        if (tokens.size() != 5)
          throw error("expected 'property list <count type> <item type> <name>'");
        const std::size_t count_size = ply_type_size(tokens[2]);
        if (count_size == 0 || is_ply_float(tokens[2]))
          throw error("list count type " + quoted(tokens[2]) + " is not a PLY integer type");
        if (ply_type_size(tokens[3]) == 0)
          throw error("unknown property type " + quoted(tokens[3]));
        property.count_type = std::string(tokens[2]);
        property.type = std::string(tokens[3]);
        property.name = std::string(tokens[4]);
      } else {
        if (tokens.size() != 3)
          throw error("expected 'property <type> <name>'");
        if (ply_type_size(tokens[1]) == 0)
          throw error("unknown property type " + quoted(tokens[1]));
        property.type = std::string(tokens[1]);
        property.name = std::string(tokens[2]);
      }
      header.elements.back().properties.push_back(std::move(property));
    } else {
      throw error("unknown keyword " + quoted(keyword));
    }
  }
  if (!has_end)
    throw Input_error(path, "malformed PLY header: no 'end_header' line (read " +
                                std::to_string(header.lines) + " lines)");
  if (!has_format)
    throw Input_error(path, "malformed PLY header: no 'format' line");
  header.data_offset = static_cast<std::uint64_t>(in.tellg());

  std::size_t vertex_elements = 0;
  for (std::size_t e = 0; e < header.elements.size(); ++e)
    if (is_vertex_element(header.elements[e].name)) {
      header.vertex = e;
      ++vertex_elements;
    }
  if (vertex_elements != 1)
    throw Input_error(path, vertex_elements == 0
                                ? "malformed PLY header: no 'vertex' element"
                                : "malformed PLY header: more than one 'vertex' element");
  const Ply_element& vertex = header.elements[header.vertex];
  for (const char* axis : axis_names) {
    const auto found =
        std::find_if(vertex.properties.begin(), vertex.properties.end(),
                     [axis](const Ply_property& property) { return property.name == axis; });
    if (found == vertex.properties.end())
      throw Input_error(path, "malformed PLY header: the vertex element has no '" +
                                  std::string(axis) + "' property");
    if (found->is_list() || !is_ply_float(found->type))
      throw Input_error(path, "PLY vertex property '" + std::string(axis) + "' is " +
                                  (found->is_list() ? "a list" : "of type " + found->type) +
                                  "; only float and double coordinates are supported");
  }
  for (std::size_t e = 0; e < header.vertex; ++e)
    if (header.elements[e].properties.empty() && header.elements[e].count > 0)
      throw Input_error(path, "malformed PLY header: element '" + header.elements[e].name + "' (" +
                                  at_line(header.elements[e].line) + ") has no properties");
  check_point_count(path, vertex.count);
  return header;
}

// The header CGAL is given: ours, cut after the vertex element, so that CGAL reads no further
// than the data we checked.
std::string cgal_header(const Ply_header& header)
{
  std::string text = "ply\nformat " + header.format_name + " 1.0\n";
  for (std::size_t e = 0; e <= header.vertex; ++e) {
    const Ply_element& element = header.elements[e];
    text += "element " + element.name + " " + std::to_string(element.count) + "\n";
    for (const Ply_property& property : element.properties)
      text += property.is_list() ? "property list " + property.count_type + " " + property.type +
                                       " " + property.name + "\n"
                                 : "property " + property.type + " " + property.name + "\n";
  }
  return text + "end_header\n";
}

// Binary data: the elements up to the vertex element must fit in the file; when the vertex
// element is last, nothing may follow it. Elements with lists have no fixed size and are left
// to the reader's own end-of-file check.
void check_ply_binary_size(const std::string& path, const Ply_header& header,
                           std::uint64_t file_size)
{
  const std::uint64_t available = file_size - header.data_offset;
  std::uint64_t needed = 0;
  for (std::size_t e = 0; e <= header.vertex; ++e) {
    const Ply_element& element = header.elements[e];
    std::uint64_t row = 0;
    for (const Ply_property& property : element.properties) {
      if (property.is_list())
        return;
      row += ply_type_size(property.type);
    }
    const std::uint64_t left = available - needed;
    if (row > 0 && element.count > left / row) {
      if (e == header.vertex)
        throw Input_error(path, "truncated binary PLY: the header declares " +
                                    std::to_string(element.count) + " vertices of " +
                                    std::to_string(row) + " bytes, the file holds " +
                                    std::to_string(left) + " bytes of vertex data (" +
                                    std::to_string(left / row) + " complete vertices)");
      throw Input_error(path, "truncated binary PLY: element '" + element.name + "' (" +
                                  std::to_string(element.count) +
                                  " items) runs past the end of the file");
    }
    needed += element.count * row;
  }
  if (header.vertex + 1 == header.elements.size() && available > needed)
    throw Input_error(path, std::to_string(available - needed) + " bytes follow the " +
                                std::to_string(header.elements[header.vertex].count) +
                                " declared vertices: the header's vertex count or properties do "
                                "not describe the data");
}

// Ascii data: one item per line, each with exactly the values its properties call for, each a
// number of its type; the coordinates finite. CGAL reads value after value whatever the line
// breaks, so a wrong count would silently shift every later vertex.
void check_ply_ascii(const std::string& path, const Ply_header& header, std::istream& in)
{
  std::string line;
  std::vector<std::string_view> tokens;
  std::size_t line_number = header.lines;
  const Ply_element& vertex = header.elements[header.vertex];
  std::array<std::size_t, 3> axis_property{};
  for (std::size_t c = 0; c < 3; ++c)
    axis_property[c] = static_cast<std::size_t>(
        std::find_if(vertex.properties.begin(), vertex.properties.end(),
                     [c](const Ply_property& p) { return p.name == axis_names[c]; }) -
        vertex.properties.begin());

  for (std::size_t e = 0; e <= header.vertex; ++e) {
    const Ply_element& element = header.elements[e];
    const bool is_vertex = e == header.vertex;
    const std::string kind = is_vertex ? "vertex" : "element '" + element.name + "' item";
    for (std::uint64_t item = 0; item < element.count; ++item) {
      do {
        if (!std::getline(in, line)) {
          if (is_vertex)
            throw Input_error(path, "the header declares " + std::to_string(element.count) +
                                        " vertices, the file ends after " + std::to_string(item) +
                                        " (" + at_line(line_number) + ")");
          throw Input_error(path, "the file ends inside element '" + element.name + "' (" +
                                      std::to_string(item) + " of " +
                                      std::to_string(element.count) + " items)");
        }
        ++line_number;
        split(line, tokens);
      } while (tokens.empty());
      const std::string where =
          at_line(line_number) + ": " + kind + " " + std::to_string(item) + ": ";
      std::size_t t = 0;
      for (std::size_t k = 0; k < element.properties.size(); ++k) {
        const Ply_property& property = element.properties[k];
        std::uint64_t items = 1;
        if (property.is_list()) {
          std::int64_t count = 0;
          if (t == tokens.size() || !parse_number(tokens[t], count) || count < 0 ||
              count > ply_integer_range(property.count_type).second)
            throw Input_error(path, where + "list '" + property.name + "' needs a count (" +
                                        property.count_type + ")");
          ++t;
          items = static_cast<std::uint64_t>(count);
        }
        if (items > tokens.size() - t)
          throw Input_error(path, where + "too few values for the header's properties (" +
                                      std::to_string(tokens.size()) + " on the line)");
        for (std::uint64_t i = 0; i < items; ++i, ++t) {
          const std::string_view token = tokens[t];
          const auto fail = [&](const std::string& problem) {
            std::string name = "property '" + property.name + "'";
            for (std::size_t c = 0; c < 3; ++c)
              if (is_vertex && k == axis_property[c])
                name = "coordinate " + std::string(axis_names[c]);
            return Input_error(path, where + name + " is " + problem);
          };
          if (is_ply_float(property.type)) {
            double number = 0;
            if (!parse_number(token, number) || !std::isfinite(number))
              throw fail(number_problem(token));
            if (ply_type_size(property.type) == 4 &&
                std::fabs(number) > std::numeric_limits<float>::max())
              throw fail(quoted(token) + ", out of the range of float");
          } else {
            std::int64_t number = 0;
            const auto [low, high] = ply_integer_range(property.type);
            if (!parse_number(token, number) || number < low || number > high)
              throw fail(quoted(token) + ", not an integer of type " + property.type);
          }
        }
      }
      if (t != tokens.size())
        throw Input_error(path, where + std::to_string(tokens.size()) + " values, the header " +
                                    "declares fewer (one " + (is_vertex ? "vertex" : "item") +
                                    " per line expected)");
    }
  }
  if (header.vertex + 1 == header.elements.size())
    while (std::getline(in, line)) {
      ++line_number;
      split(line, tokens);
      if (!tokens.empty())
        throw Input_error(path, at_line(line_number) + ": data after the " +
                                    std::to_string(vertex.count) + " declared vertices");
    }
}

// Serves a text prefix, then the rest of a file: CGAL parses our checked header, then the data.
class Prefixed_file_buffer : public std::streambuf
{
public:
  Prefixed_file_buffer(std::string prefix, std::istream& file)
      : prefix_(std::move(prefix)), file_(file), buffer_(1 << 16)
  {
    setg(prefix_.data(), prefix_.data(), prefix_.data() + prefix_.size());
  }

protected:
  int_type underflow() override
  {
    if (gptr() < egptr())
      return traits_type::to_int_type(*gptr());
    file_.read(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    const std::streamsize got = file_.gcount();
    if (got <= 0)
      return traits_type::eof();
    setg(buffer_.data(), buffer_.data(), buffer_.data() + got);
    return traits_type::to_int_type(*gptr());
  }

private:
  std::string prefix_;
  std::istream& file_;
  std::vector<char> buffer_;
};

struct Make_coordinates
{
  Coordinates operator()(double x, double y, double z) const { return {x, y, z}; }
};

using Point_and_normal = std::array<double, 6>;

struct Make_point_and_normal
{
  Point_and_normal operator()(double x, double y, double z, double nx, double ny, double nz) const
  {
    return {x, y, z, nx, ny, nz};
  }
};

// CGAL reads the data; `Row` is what one vertex becomes.
template <class Row, class Make, class... Properties>
std::vector<Row> read_ply_rows(const std::string& path, const Ply_header& header, std::ifstream& in,
                               Properties... properties)
{
  const std::uint64_t vertex_count = header.elements[header.vertex].count;
  std::vector<Row> rows;
  // Capped: a binary file with list elements before the vertices is not size-checked, and its
  // vertex count may be a lie.
  rows.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(vertex_count, 1u << 20)));
  Prefixed_file_buffer buffer(cgal_header(header), in);
  std::istream stream(&buffer);
  const bool ok = CGAL::IO::read_PLY_with_properties<Row>(
      stream, std::back_inserter(rows),
      std::make_tuple(CGAL::Identity_property_map<Row>(), Make(),
                      CGAL::IO::PLY_property<double>(properties)...));
  check_stream(path, in);
  if (!ok || rows.size() != vertex_count)
    throw Input_error(path, "the header declares " + std::to_string(vertex_count) +
                                " vertices, CGAL's PLY reader stopped after " +
                                std::to_string(rows.size()) + " (truncated or malformed data)");
  return rows;
}

Point_cloud read_ply(const std::string& path, std::ifstream& in, std::uint64_t file_size,
                     bool keep_normals)
{
  const Ply_header header = read_ply_header(path, in);
  const bool with_normals = keep_normals && has_ply_normals(path, header.elements[header.vertex]);
  if (header.format == Ply_format::ascii) {
    check_ply_ascii(path, header, in);
    check_stream(path, in);
    in.clear();
    in.seekg(static_cast<std::streamoff>(header.data_offset));
  } else {
    check_ply_binary_size(path, header, file_size);
  }

  Point_cloud cloud;
  if (!with_normals) {
    cloud.points = read_ply_rows<Coordinates, Make_coordinates>(path, header, in, "x", "y", "z");
  } else {
    const std::vector<Point_and_normal> rows =
        read_ply_rows<Point_and_normal, Make_point_and_normal>(path, header, in, "x", "y", "z",
                                                               "nx", "ny", "nz");
    cloud.points.reserve(rows.size());
    cloud.normals.emplace();
    cloud.normals->reserve(rows.size());
    for (const Point_and_normal& row : rows) {
      cloud.points.push_back({row[0], row[1], row[2]});
      cloud.normals->push_back({row[3], row[4], row[5]});
    }
  }
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    check_finite(path, "vertex", i, cloud.points[i], 0);
    if (cloud.normals)
      check_normal(path, "vertex", i, (*cloud.normals)[i], 0);
  }
  return cloud;
}

// The normals are read and checked only when they are kept.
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
  const std::uint64_t file_size = open_nonempty(path, in);
  Point_cloud cloud = extension == "ply"   ? read_ply(path, in, file_size, keep_normals)
                      : extension == "xyz" ? read_xyz(path, in, keep_normals)
                                           : read_off(path, in, keep_normals);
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
