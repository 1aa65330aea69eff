// Writing a point cloud with per-point properties as a binary little-endian PLY file: the one
// PLY writer of the command line (detect's points.ply, generate's clouds) and the tools.
#ifndef HOLES3D_IO_PLY_WRITER_H
#define HOLES3D_IO_PLY_WRITER_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace holes3d {

/// The bytes of a PLY file with one `vertex` element, appended row by row in the order of the
/// declared properties. Little-endian whatever the host.
class Ply_writer
{
public:
  /// The PLY scalar types it writes (float, uchar, int).
  enum class Type { float32, uint8, int32 };
  /// One property of the vertex element.
  struct Property
  {
    std::string name; ///< as in the header
    Type type;        ///< its scalar type
  };

  /// The header: `comments` (one line each, no newlines), `vertices` rows of `properties`.
  Ply_writer(std::size_t vertices, const std::vector<std::string>& comments,
             std::vector<Property> properties);

  /// The next value, of a `float32` property. \throws std::logic_error if it is not one.
  void add_float(float value);
  /// The next value, of a `uint8` property. \throws std::logic_error if it is not one.
  void add_uint8(std::uint8_t value);
  /// The next value, of an `int32` property. \throws std::logic_error if it is not one.
  void add_int32(std::int32_t value);

  /// The whole file. \throws std::logic_error unless exactly `vertices` rows were added.
  std::string bytes() const;

private:
  void check_next(Type type);

  std::vector<Property> properties_;
  std::size_t vertices_;
  std::size_t values_ = 0;
  std::string data_;
};

} // namespace holes3d

#endif // HOLES3D_IO_PLY_WRITER_H
