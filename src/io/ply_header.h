// The header of a PLY file: its format, elements and properties, read and checked.
#ifndef HOLES3D_IO_PLY_HEADER_H
#define HOLES3D_IO_PLY_HEADER_H

#include "input_bytes.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace holes3d::io {

enum class Ply_format { ascii, binary_little_endian, binary_big_endian };

/// The PLY scalar types (each with two names: char and int8, ..., double and float64).
enum class Ply_type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

std::size_t size_of(Ply_type type);
bool is_float(Ply_type type);
/// The range of an integer type.
std::pair<std::int64_t, std::int64_t> integer_range(Ply_type type);

struct Ply_property
{
  std::string name;
  Ply_type type = Ply_type::float32; // the scalar's, or the items' of a list
  std::string type_name;             // as written, for messages
  std::optional<Ply_type> count_type;
  std::string count_type_name;
  bool is_list() const { return count_type.has_value(); }
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<Ply_property> properties;
  /// Bytes of one binary item, lists taken as empty.
  std::uint64_t min_binary_size() const;
  /// Whether every item has min_binary_size() bytes (no lists).
  bool has_lists() const;
};

struct Ply_header
{
  Ply_format format = Ply_format::ascii;
  std::vector<Ply_element> elements;
  std::size_t vertex = 0; // index of the vertex element
  std::size_t lines = 0;  // header lines, end_header included
};

/// Reads the header from the start of the file up to and including end_header. It must have a
/// format line, one vertex element ("vertex" or "vertices") with x, y, z scalars, each once, and
/// before that element only elements with properties (or no items).
/// \throws Input_error naming the line.
Ply_header read_ply_header(Input_bytes& bytes);

/// The index of the vertex property called `name`, or none.
std::optional<std::size_t> find_property(const Ply_element& element, const std::string& name);

} // namespace holes3d::io

#endif // HOLES3D_IO_PLY_HEADER_H
