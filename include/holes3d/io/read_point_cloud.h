// Reading point clouds from PLY, XYZ and OFF files: strict readers, bounded by the file's size.
#ifndef HOLES3D_IO_READ_POINT_CLOUD_H
#define HOLES3D_IO_READ_POINT_CLOUD_H

#include <holes3d/core/normals.h>
#include <holes3d/core/types.h>
#include <holes3d/io/input_error.h>

#include <optional>
#include <string>
#include <vector>

namespace holes3d {

/// The file extensions read_points understands, lower case, without the dot: ply, xyz, off.
const std::vector<std::string>& supported_point_extensions();

/// Reads the point positions of a file, in file order; the format comes from the extension
/// (case-insensitive):
/// - `.ply`: ascii, binary_little_endian or binary_big_endian; the `vertex` element with
///   properties x, y, z of any PLY scalar type (other properties, lists and other elements, before
///   or after it, are skipped; `comment` and `obj_info` lines are ignored). The data must match
///   the header exactly: the declared vertex count, one item per line in ascii, no bytes after the
///   vertices when the vertex element is the last one. Nothing after the vertex element is read.
/// - `.xyz`: one point per line, `x y z` or `x y z nx ny nz` (normals ignored); blank lines and
///   `#` comments are skipped; an optional first line holding only the point count is checked.
/// - `.off`: the vertices of an OFF / NOFF / COFF / CNOFF file (faces not read).
/// Duplicate points are kept. Every count in a file (PLY element sizes and list lengths, the OFF
/// vertex count) is checked against the bytes left in the file before anything is allocated for
/// it, so memory stays within a small multiple of the file's size whatever its bytes.
/// \throws Input_error if the path is missing, not a regular file, unreadable or empty, the
///         extension is unknown, the content is malformed or truncated (location() names the
///         line or byte, the element, item and property), a coordinate is NaN or infinite, there
///         are no points, or more than 2^32 - 1 of them. No other exception escapes but
///         std::bad_alloc.
Point_coordinates read_points(const std::string& path);

/// Point positions, and the normals when the file holds them (one per point, as written: not
/// normalised, not oriented).
struct Point_cloud
{
  Point_coordinates points;              ///< in file order
  std::optional<Normal_vectors> normals; ///< one per point, when the file has them
};

/// As read_points, and the normals the file gives: the PLY vertex properties nx, ny, nz (any
/// scalar type), the last three columns of a 6-column XYZ file, the normals of a NOFF / CNOFF
/// file; none otherwise.
/// \throws Input_error as read_points does, and if a PLY vertex element has some but not all of
///         nx, ny, nz or one of them is a list, an XYZ file mixes 3- and 6-column lines, or a
///         normal is zero, NaN or infinite (naming the point).
Point_cloud read_point_cloud(const std::string& path);

} // namespace holes3d

#endif // HOLES3D_IO_READ_POINT_CLOUD_H
