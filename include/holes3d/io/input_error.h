// The one exception for input files that cannot be read: the message names the file and, when it
// is known, the place in the file (line, byte, element, item, property).
#ifndef HOLES3D_IO_INPUT_ERROR_H
#define HOLES3D_IO_INPUT_ERROR_H

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace holes3d {

/// Where in a file a problem lies, as far as it is known (empty fields: not known or not
/// applicable).
struct Input_location
{
  /// The element: a PLY element ("vertex", "face"), "vertex" in OFF, "point" in XYZ.
  std::string element;
  /// The item of the element (0-based), such as the vertex index.
  std::optional<std::uint64_t> item;
  /// The property: a PLY property name ("x", "nz", "vertex_indices").
  std::string property;
  /// The 1-based text line (header lines, ascii data); 0 in binary data.
  std::size_t line = 0;
  /// Offset from the start of the file of the value, item or line concerned.
  std::optional<std::uint64_t> byte_offset;
};

/// A file that cannot be read. what() is "path: detail", where the detail names the line or the
/// element and byte when they are known; location() has them one by one.
class Input_error : public std::runtime_error
{
public:
  /// what() is "path: detail".
  Input_error(const std::string& path, const std::string& detail, Input_location location = {});
  /// The file.
  const std::string& path() const { return path_; }
  /// What is wrong with it, with the place when it is known.
  const std::string& detail() const { return detail_; }
  /// The place in the file, field by field.
  const Input_location& location() const { return location_; }

private:
  std::string path_;
  std::string detail_;
  Input_location location_;
};

} // namespace holes3d

#endif // HOLES3D_IO_INPUT_ERROR_H
