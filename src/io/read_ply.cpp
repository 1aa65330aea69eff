// PLY data: the elements up to the vertex element, item by item, every count checked against the
// bytes left before it is believed; nothing after the vertex element is read.
#include "ply_header.h"
#include "reader_errors.h"
#include "readers.h"
#include "tokens.h"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

namespace holes3d::io {

namespace {

// What each vertex property becomes: a coordinate (0, 1, 2), a normal component (3, 4, 5) or
// nothing.
constexpr int unused = -1;

struct Vertex_roles
{
  std::vector<int> of_property;
  bool normals = false;
};

// Whether the vertex element carries normals: all of nx, ny, nz as scalars, or none.
bool has_normals(const std::string& path, const Ply_element& vertex)
{
  std::string present, missing;
  Input_location location;
  location.element = "vertex";
  location.line = vertex.line;
  for (const char* name : normal_names) {
    const std::optional<std::size_t> found = find_property(vertex, name);
    (found ? present : missing) += std::string(" ") + name;
    if (found && vertex.properties[*found].is_list()) {
      location.property = name;
      throw Input_error(path,
                        "PLY vertex property '" + std::string(name) +
                            "' is a list; normals must be scalars",
                        location);
    }
  }
  if (!present.empty() && !missing.empty())
    throw Input_error(path,
                      "malformed PLY header: the vertex element has the normal properties" +
                          present + " but not" + missing + " (normals need all three or none)",
                      location);
  return missing.empty();
}

Vertex_roles vertex_roles(const std::string& path, const Ply_element& vertex, bool keep_normals)
{
  Vertex_roles roles;
  roles.of_property.assign(vertex.properties.size(), unused);
  roles.normals = keep_normals && has_normals(path, vertex);
  for (int c = 0; c < 3; ++c) {
    roles.of_property[*find_property(vertex, axis_names[c])] = c;
    if (roles.normals)
      roles.of_property[*find_property(vertex, normal_names[c])] = 3 + c;
  }
  return roles;
}

// Adds the vertex whose values, by role, are `row`: checked first.
void add_vertex(const std::string& path, const Input_location& location,
                const std::array<double, 6>& row, bool normals, Point_cloud& cloud)
{
  const Coordinates p = {row[0], row[1], row[2]};
  check_finite(path, location, p);
  cloud.points.push_back(p);
  if (normals) {
    const Coordinates n = {row[3], row[4], row[5]};
    check_normal(path, location, n);
    cloud.normals->push_back(n);
  }
}

void reserve_vertices(Point_cloud& cloud, std::uint64_t count, bool normals)
{
  cloud.points.reserve(static_cast<std::size_t>(count));
  if (normals) {
    cloud.normals.emplace();
    cloud.normals->reserve(static_cast<std::size_t>(count));
  }
}

// ------------------------------------------------------------------ binary

// Values in the file's byte order.
class Binary_decoder
{
public:
  explicit Binary_decoder(bool little_endian) : little_endian_(little_endian) {}

  double number(const unsigned char* bytes, Ply_type type) const
  {
    const std::uint64_t value = bits(bytes, size_of(type));
    if (type == Ply_type::float32) {
      const auto narrow = static_cast<std::uint32_t>(value);
      float f = 0;
      std::memcpy(&f, &narrow, sizeof f);
      return f;
    }
    if (type == Ply_type::float64) {
      double d = 0;
      std::memcpy(&d, &value, sizeof d);
      return d;
    }
    return static_cast<double>(integer(value, type));
  }

  std::int64_t integer(const unsigned char* bytes, Ply_type type) const
  {
    return integer(bits(bytes, size_of(type)), type);
  }

private:
  std::uint64_t bits(const unsigned char* bytes, std::size_t size) const
  {
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < size; ++i)
      value = value << 8 | bytes[little_endian_ ? size - 1 - i : i];
    return value;
  }

  static std::int64_t integer(std::uint64_t value, Ply_type type)
  {
    switch (type) {
    case Ply_type::int8:
      return static_cast<std::int8_t>(static_cast<std::uint8_t>(value));
    case Ply_type::int16:
      return static_cast<std::int16_t>(static_cast<std::uint16_t>(value));
    case Ply_type::int32:
      return static_cast<std::int32_t>(static_cast<std::uint32_t>(value));
    default:
      return static_cast<std::int64_t>(value); // unsigned, at most 32 bits
    }
  }

  bool little_endian_;
};

class Binary_reader
{
public:
  Binary_reader(Input_bytes& bytes, const Ply_header& header)
      : bytes_(bytes), path_(bytes.path()),
        decoder_(header.format == Ply_format::binary_little_endian)
  {
  }

  // Every item must have at least min_binary_size() bytes.
  void check_count(const Ply_element& element, bool is_vertex) const
  {
    const std::uint64_t row = element.min_binary_size();
    const std::uint64_t left = bytes_.left();
    if (row == 0 || element.count <= left / row)
      return;
    Input_location location;
    location.element = is_vertex ? "vertex" : element.name;
    location.line = element.line;
    location.byte_offset = bytes_.offset();
    if (is_vertex && !element.has_lists())
      throw Input_error(path_,
                        "truncated binary PLY: the header declares " +
                            std::to_string(element.count) + " vertices of " + std::to_string(row) +
                            " bytes, the file holds " + std::to_string(left) +
                            " bytes of vertex data (" + std::to_string(left / row) +
                            " complete vertices)",
                        location);
    throw Input_error(path_,
                      "truncated binary PLY: element '" + element.name + "' (" +
                          std::to_string(element.count) + " items of at least " +
                          std::to_string(row) + " bytes) runs past the end of the file (" +
                          std::to_string(left) + " bytes left at byte " +
                          std::to_string(bytes_.offset()) + ")",
                      location);
  }

  // The next value, of the scalar `property`.
  double scalar(const Ply_property& property, Input_location& location)
  {
    const std::size_t size = size_of(property.type);
    need(size, property, location);
    return decoder_.number(bytes_.take(size), property.type);
  }

  // The count of the list `property`, checked against the bytes left, then its items skipped.
  void skip_list(const Ply_property& property, Input_location& location)
  {
    const std::size_t size = size_of(*property.count_type);
    need(size, property, location);
    const std::uint64_t at = bytes_.offset();
    const std::int64_t count = decoder_.integer(bytes_.take(size), *property.count_type);
    const std::size_t item = size_of(property.type);
    if (count < 0 || static_cast<std::uint64_t>(count) > bytes_.left() / item) {
      location.property = property.name;
      location.byte_offset = at;
      const std::string list = "list '" + property.name + "'";
      fail_at(path_, location,
              count < 0 ? list + " has the count " + std::to_string(count) + " (" +
                              property.count_type_name + "); a count must be >= 0"
                        : list + " declares " + std::to_string(count) + " items of " +
                              std::to_string(item) + " bytes (" + property.type_name +
                              "), more than the " + std::to_string(bytes_.left()) +
                              " bytes left in the file");
    }
    bytes_.skip(static_cast<std::uint64_t>(count) * item);
  }

  void skip_element(const Ply_element& element)
  {
    check_count(element, false);
    if (!element.has_lists()) {
      bytes_.skip(element.count * element.min_binary_size());
      return;
    }
    Input_location location;
    location.element = element.name;
    for (std::uint64_t item = 0; item < element.count; ++item) {
      location.item = item;
      for (const Ply_property& property : element.properties)
        if (property.is_list())
          skip_list(property, location);
        else
          scalar(property, location);
    }
  }

  void read_vertices(const Ply_element& vertex, const Vertex_roles& roles, Point_cloud& cloud)
  {
    check_count(vertex, true);
    reserve_vertices(cloud, vertex.count, roles.normals);
    const std::uint64_t row_size = vertex.min_binary_size();
    if (!vertex.has_lists() && row_size <= Input_bytes::max_take)
      read_fixed_rows(vertex, roles, cloud, static_cast<std::size_t>(row_size));
    else
      read_any_rows(vertex, roles, cloud);
  }

private:
  // Rows of one size, whole rows checked to be there: each taken at once, the used fields
  // decoded at their offsets.
  void read_fixed_rows(const Ply_element& vertex, const Vertex_roles& roles, Point_cloud& cloud,
                       std::size_t row_size)
  {
    struct Field
    {
      std::size_t offset;
      Ply_type type;
      std::size_t role;
    };
    std::vector<Field> fields;
    std::size_t offset = 0;
    for (std::size_t k = 0; k < vertex.properties.size(); ++k) {
      if (roles.of_property[k] != unused)
        fields.push_back(
            {offset, vertex.properties[k].type, static_cast<std::size_t>(roles.of_property[k])});
      offset += size_of(vertex.properties[k].type);
    }
    Input_location location;
    location.element = "vertex";
    std::array<double, 6> row{};
    for (std::uint64_t item = 0; item < vertex.count; ++item) {
      location.item = item;
      location.byte_offset = bytes_.offset();
      const unsigned char* bytes = bytes_.take(row_size);
      for (const Field& field : fields)
        row[field.role] = decoder_.number(bytes + field.offset, field.type);
      add_vertex(path_, location, row, roles.normals, cloud);
    }
  }

  void read_any_rows(const Ply_element& vertex, const Vertex_roles& roles, Point_cloud& cloud)
  {
    Input_location location;
    location.element = "vertex";
    std::array<double, 6> row{};
    for (std::uint64_t item = 0; item < vertex.count; ++item) {
      location.item = item;
      const std::uint64_t start = bytes_.offset();
      for (std::size_t k = 0; k < vertex.properties.size(); ++k) {
        const Ply_property& property = vertex.properties[k];
        if (property.is_list()) {
          skip_list(property, location);
          continue;
        }
        const double value = scalar(property, location);
        if (roles.of_property[k] != unused)
          row[static_cast<std::size_t>(roles.of_property[k])] = value;
      }
      location.property.clear();
      location.byte_offset = start;
      add_vertex(path_, location, row, roles.normals, cloud);
    }
  }

  void need(std::size_t size, const Ply_property& property, Input_location& location) const
  {
    if (bytes_.left() >= size)
      return;
    location.property = property.name;
    location.byte_offset = bytes_.offset();
    fail_at(path_, location,
            "property '" + property.name + "' (" +
                (property.is_list() ? property.count_type_name : property.type_name) +
                ") runs past the end of the file (truncated binary PLY)");
  }

  Input_bytes& bytes_;
  const std::string& path_;
  Binary_decoder decoder_;
};

// ------------------------------------------------------------------ ascii

class Ascii_reader
{
public:
  Ascii_reader(Input_bytes& bytes, const Ply_header& header)
      : bytes_(bytes), path_(bytes.path()), line_number_(header.lines)
  {
  }

  // Every item needs a line of at least one byte and a blank per value.
  void check_count(const Ply_element& element, bool is_vertex) const
  {
    const std::uint64_t values = element.properties.size();
    const std::uint64_t left = bytes_.left();
    if (values == 0 || element.count <= (left + 1) / (2 * values))
      return;
    Input_location location;
    location.element = is_vertex ? "vertex" : element.name;
    location.line = element.line;
    location.byte_offset = bytes_.offset();
    throw Input_error(path_,
                      "the header declares " + std::to_string(element.count) +
                          (is_vertex ? " vertices" : " items of element '" + element.name + "'") +
                          " of at least " + std::to_string(values) + " values, more than the " +
                          std::to_string(left) + " bytes after byte " +
                          std::to_string(bytes_.offset()) + " can hold",
                      location);
  }

  // Items of the element up to the vertex element: checked and dropped.
  void skip_element(const Ply_element& element)
  {
    check_count(element, false);
    std::array<double, 6> row{};
    const std::vector<int> roles(element.properties.size(), unused);
    for (std::uint64_t item = 0; item < element.count; ++item)
      read_item(element, false, item, roles, row);
  }

  void read_vertices(const Ply_element& vertex, const Vertex_roles& roles, Point_cloud& cloud)
  {
    check_count(vertex, true);
    reserve_vertices(cloud, vertex.count, roles.normals);
    std::array<double, 6> row{};
    for (std::uint64_t item = 0; item < vertex.count; ++item) {
      const Input_location location = read_item(vertex, true, item, roles.of_property, row);
      add_vertex(path_, location, row, roles.normals, cloud);
    }
  }

  // Only blank lines may follow the last element.
  void check_end(std::uint64_t vertex_count)
  {
    while (bytes_.left() > 0) {
      Input_location location = next_location();
      bytes_.next_line(line_);
      split(line_, tokens_);
      if (!tokens_.empty())
        fail_at(path_, location,
                "data after the " + std::to_string(vertex_count) + " declared vertices");
    }
  }

private:
  Input_location next_location() const
  {
    Input_location location;
    location.line = line_number_ + 1;
    location.byte_offset = bytes_.offset();
    return location;
  }

  // One item per line, each with exactly the values its properties call for, each a number of
  // its type; the values of scalar properties with a role go to row.
  Input_location read_item(const Ply_element& element, bool is_vertex, std::uint64_t item,
                           const std::vector<int>& roles, std::array<double, 6>& row)
  {
    Input_location location;
    do {
      location = next_location();
      if (!bytes_.next_line(line_)) {
        location.line = line_number_;
        if (is_vertex)
          throw Input_error(path_,
                            "the header declares " + std::to_string(element.count) +
                                " vertices, the file ends after " + std::to_string(item) +
                                " (line " + std::to_string(line_number_) + ")",
                            location);
        throw Input_error(path_,
                          "the file ends inside element '" + element.name + "' (" +
                              std::to_string(item) + " of " + std::to_string(element.count) +
                              " items)",
                          location);
      }
      ++line_number_;
      split(line_, tokens_);
    } while (tokens_.empty());
    location.element = is_vertex ? "vertex" : element.name;
    location.item = item;

    std::size_t t = 0;
    for (std::size_t k = 0; k < element.properties.size(); ++k) {
      const Ply_property& property = element.properties[k];
      location.property = property.name;
      std::uint64_t items = 1;
      if (property.is_list()) {
        std::int64_t count = 0;
        if (t == tokens_.size())
          fail_at(path_, location, "list '" + property.name + "' has no count");
        if (!parse_number(tokens_[t], count) || count < 0 ||
            count > integer_range(*property.count_type).second)
          fail_at(path_, location,
                  "list '" + property.name + "' has the count " + quoted(tokens_[t]) +
                      ", not an integer >= 0 of type " + property.count_type_name);
        ++t;
        items = static_cast<std::uint64_t>(count);
      }
      if (items > tokens_.size() - t)
        fail_at(path_, location,
                "too few values for the header's properties (" + std::to_string(tokens_.size()) +
                    " on the line)");
      for (std::uint64_t i = 0; i < items; ++i, ++t) {
        const double value = number(property, tokens_[t], is_vertex, location);
        if (!property.is_list() && roles[k] != unused)
          row[static_cast<std::size_t>(roles[k])] = value;
      }
    }
    location.property.clear();
    if (t != tokens_.size())
      fail_at(path_, location,
              std::to_string(tokens_.size()) + " values, the header declares fewer (one " +
                  (is_vertex ? "vertex" : "item") + " per line expected)");
    return location;
  }

  double number(const Ply_property& property, std::string_view token, bool is_vertex,
                const Input_location& location) const
  {
    const auto fail = [&](const std::string& problem) {
      std::string name = "property '" + property.name + "'";
      for (const char* axis : axis_names)
        if (is_vertex && property.name == axis)
          name = "coordinate " + property.name;
      fail_at(path_, location, name + " is " + problem);
    };
    if (is_float(property.type)) {
      double value = 0;
      if (!parse_number(token, value) || !std::isfinite(value))
        fail(number_problem(token));
      if (property.type == Ply_type::float32 &&
          std::fabs(value) > std::numeric_limits<float>::max())
        fail(quoted(token) + ", out of the range of float");
      return value;
    }
    std::int64_t value = 0;
    const auto [low, high] = integer_range(property.type);
    if (!parse_number(token, value) || value < low || value > high)
      fail(quoted(token) + ", not an integer of type " + property.type_name);
    return static_cast<double>(value);
  }

  Input_bytes& bytes_;
  const std::string& path_;
  std::size_t line_number_;
  std::string line_;
  std::vector<std::string_view> tokens_;
};

template <class Reader>
void read_elements(Reader& reader, const Ply_header& header, const Vertex_roles& roles,
                   Point_cloud& cloud)
{
  for (std::size_t e = 0; e < header.vertex; ++e)
    reader.skip_element(header.elements[e]);
  reader.read_vertices(header.elements[header.vertex], roles, cloud);
}

} // namespace

Point_cloud read_ply(Input_bytes& bytes, bool keep_normals)
{
  const Ply_header header = read_ply_header(bytes);
  const Ply_element& vertex = header.elements[header.vertex];
  const Vertex_roles roles = vertex_roles(bytes.path(), vertex, keep_normals);
  const bool vertex_is_last = header.vertex + 1 == header.elements.size();
  Point_cloud cloud;
  if (header.format == Ply_format::ascii) {
    Ascii_reader reader(bytes, header);
    read_elements(reader, header, roles, cloud);
    if (vertex_is_last)
      reader.check_end(vertex.count);
  } else {
    Binary_reader reader(bytes, header);
    read_elements(reader, header, roles, cloud);
    if (vertex_is_last && bytes.left() > 0) {
      Input_location location;
      location.byte_offset = bytes.offset();
      throw Input_error(bytes.path(),
                        std::to_string(bytes.left()) + " bytes follow the " +
                            std::to_string(vertex.count) +
                            " declared vertices: the header's vertex count or properties do not "
                            "describe the data",
                        location);
    }
  }
  return cloud;
}

} // namespace holes3d::io
