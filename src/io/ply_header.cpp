#include "ply_header.h"

#include "reader_errors.h"
#include "tokens.h"

#include <algorithm>
#include <string_view>

namespace holes3d::io {

namespace {

std::optional<Ply_type> type_named(std::string_view name)
{
  static const std::pair<std::string_view, Ply_type> types[] = {
      {"char", Ply_type::int8},      {"int8", Ply_type::int8},       {"uchar", Ply_type::uint8},
      {"uint8", Ply_type::uint8},    {"short", Ply_type::int16},     {"int16", Ply_type::int16},
      {"ushort", Ply_type::uint16},  {"uint16", Ply_type::uint16},   {"int", Ply_type::int32},
      {"int32", Ply_type::int32},    {"uint", Ply_type::uint32},     {"uint32", Ply_type::uint32},
      {"float", Ply_type::float32},  {"float32", Ply_type::float32}, {"double", Ply_type::float64},
      {"float64", Ply_type::float64}};
  for (const auto& [type_name, type] : types)
    if (type_name == name)
      return type;
  return std::nullopt;
}

// Names end up in messages: printable ASCII only (blanks already split them).
bool is_printable(std::string_view name)
{
  return std::all_of(name.begin(), name.end(), [](char c) { return c > 0x20 && c < 0x7f; });
}

bool is_vertex_element(const std::string& name)
{
  return name == "vertex" || name == "vertices";
}

// Header lines are capped so that a binary file given a .ply name cannot be slurped whole.
constexpr std::size_t max_line_length = 1 << 16;
constexpr std::size_t max_header_lines = 100000;

} // namespace

std::size_t size_of(Ply_type type)
{
  switch (type) {
  case Ply_type::int8:
  case Ply_type::uint8:
    return 1;
  case Ply_type::int16:
  case Ply_type::uint16:
    return 2;
  case Ply_type::int32:
  case Ply_type::uint32:
  case Ply_type::float32:
    return 4;
  case Ply_type::float64:
    return 8;
  }
  return 0;
}

bool is_float(Ply_type type)
{
  return type == Ply_type::float32 || type == Ply_type::float64;
}

std::pair<std::int64_t, std::int64_t> integer_range(Ply_type type)
{
  const std::size_t bits = 8 * size_of(type);
  if (type == Ply_type::uint8 || type == Ply_type::uint16 || type == Ply_type::uint32)
    return {0, (std::int64_t(1) << bits) - 1};
  return {-(std::int64_t(1) << (bits - 1)), (std::int64_t(1) << (bits - 1)) - 1};
}

std::uint64_t Ply_element::min_binary_size() const
{
  std::uint64_t size = 0;
  for (const Ply_property& property : properties)
    size += size_of(property.is_list() ? *property.count_type : property.type);
  return size;
}

bool Ply_element::has_lists() const
{
  return std::any_of(properties.begin(), properties.end(),
                     [](const Ply_property& property) { return property.is_list(); });
}

std::optional<std::size_t> find_property(const Ply_element& element, const std::string& name)
{
  for (std::size_t k = 0; k < element.properties.size(); ++k)
    if (element.properties[k].name == name)
      return k;
  return std::nullopt;
}

Ply_header read_ply_header(Input_bytes& bytes)
{
  const std::string& path = bytes.path();
  Ply_header header;
  std::string line;
  std::vector<std::string_view> tokens;
  Input_location location;
  const auto fail = [&](const std::string& problem) {
    throw Input_error(path, "PLY header line " + std::to_string(header.lines) + ": " + problem,
                      location);
  };
  const auto next = [&] {
    location.line = header.lines + 1;
    location.byte_offset = bytes.offset();
    if (!bytes.next_line(line, max_line_length))
      return false;
    ++header.lines;
    split(line, tokens);
    return true;
  };

  if (!next() || tokens.size() != 1 || tokens.front() != "ply")
    throw Input_error(path, "not a PLY file: the first line is not 'ply'", location);
  bool has_format = false;
  bool has_end = false;
  while (!has_end && header.lines < max_header_lines && next()) {
    if (tokens.empty())
      continue;
    const std::string_view keyword = tokens.front();
    if (keyword == "comment" || keyword == "obj_info")
      continue;
    if (keyword == "end_header") {
      has_end = true;
    } else if (keyword == "format") {
      if (has_format || !header.elements.empty())
        fail("unexpected 'format' line");
      if (tokens.size() != 3)
        fail("expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (tokens[1] == "ascii")
        header.format = Ply_format::ascii;
      else if (tokens[1] == "binary_little_endian")
        header.format = Ply_format::binary_little_endian;
      else if (tokens[1] == "binary_big_endian")
        header.format = Ply_format::binary_big_endian;
      else
        fail("unknown format " + quoted(tokens[1]) +
             " (expected ascii, binary_little_endian or binary_big_endian)");
      if (tokens[2] != "1.0")
        fail("unsupported PLY version " + quoted(tokens[2]) + " (expected 1.0)");
      has_format = true;
    } else if (keyword == "element") {
      if (!has_format)
        fail("'element' before the 'format' line");
      Ply_element element;
      if (tokens.size() != 3 || !parse_number(tokens[2], element.count))
        fail("expected 'element <name> <count>' with a non-negative integer count");
      if (!is_printable(tokens[1]))
        fail("the element name " + quoted(tokens[1]) + " is not printable ASCII");
      element.name = std::string(tokens[1]);
      element.line = header.lines;
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty())
        fail("'property' before any 'element'");
      Ply_property property;
      const bool is_list = tokens.size() >= 2 && tokens[1] == "list";
      if (is_list && tokens.size() != 5)
        fail("expected 'property list <count type> <item type> <name>'");
      if (!is_list && tokens.size() != 3)
        fail("expected 'property <type> <name>'");
      const std::string_view type_name = tokens[is_list ? 3 : 1];
      const std::optional<Ply_type> type = type_named(type_name);
      if (is_list) {
        property.count_type = type_named(tokens[2]);
        if (!property.count_type || is_float(*property.count_type))
          fail("list count type " + quoted(tokens[2]) + " is not a PLY integer type");
        property.count_type_name = std::string(tokens[2]);
      }
      if (!type)
        fail("unknown property type " + quoted(type_name));
      property.type = *type;
      property.type_name = std::string(type_name);
      if (!is_printable(tokens.back()))
        fail("the property name " + quoted(tokens.back()) + " is not printable ASCII");
      property.name = std::string(tokens.back());
      header.elements.back().properties.push_back(std::move(property));
    } else {
      fail("unknown keyword " + quoted(keyword));
    }
  }
  location = {};
  location.byte_offset = bytes.offset();
  if (!has_end)
    throw Input_error(path,
                      "malformed PLY header: no 'end_header' line (read " +
                          std::to_string(header.lines) + " lines)",
                      location);
  if (!has_format)
    throw Input_error(path, "malformed PLY header: no 'format' line", location);

  std::size_t vertex_elements = 0;
  for (std::size_t e = 0; e < header.elements.size(); ++e)
    if (is_vertex_element(header.elements[e].name)) {
      header.vertex = e;
      ++vertex_elements;
    }
  if (vertex_elements != 1)
    throw Input_error(path,
                      vertex_elements == 0 ? "malformed PLY header: no 'vertex' element"
                                           : "malformed PLY header: more than one 'vertex' element",
                      location);
  const Ply_element& vertex = header.elements[header.vertex];
  location.element = vertex.name;
  location.line = vertex.line;
  for (const char* axis : axis_names) {
    location.property = axis;
    const std::optional<std::size_t> found = find_property(vertex, axis);
    if (!found)
      throw Input_error(path,
                        "malformed PLY header: the vertex element has no '" + std::string(axis) +
                            "' property",
                        location);
    if (vertex.properties[*found].is_list())
      throw Input_error(path,
                        "PLY vertex property '" + std::string(axis) +
                            "' is a list; coordinates must be scalars",
                        location);
  }
  // Each property the readers use must be named once.
  for (const char* name : {"x", "y", "z", "nx", "ny", "nz"})
    if (std::count_if(vertex.properties.begin(), vertex.properties.end(),
                      [name](const Ply_property& property) { return property.name == name; }) > 1) {
      location.property = name;
      throw Input_error(path,
                        "malformed PLY header: the vertex element has more than one '" +
                            std::string(name) + "' property",
                        location);
    }
  // An item without properties would take no bytes: its count could not be checked.
  for (std::size_t e = 0; e < header.vertex; ++e)
    if (header.elements[e].properties.empty() && header.elements[e].count > 0) {
      location = {};
      location.element = header.elements[e].name;
      location.line = header.elements[e].line;
      throw Input_error(path,
                        "malformed PLY header: element '" + header.elements[e].name + "' (line " +
                            std::to_string(header.elements[e].line) + ") has no properties",
                        location);
    }
  check_point_count(path, vertex.count);
  return header;
}

} // namespace holes3d::io
