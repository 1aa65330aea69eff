// Reading point clouds from PLY, XYZ and OFF files, with the checks CGAL's lax readers leave out.
#ifndef HOLES3D_IO_READ_POINT_CLOUD_H
#define HOLES3D_IO_READ_POINT_CLOUD_H

#include <holes3d/core/normals.h>
#include <holes3d/core/types.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace holes3d {

/// A file that cannot be read as a point cloud. what() is "path: detail", where the detail names
/// the line or element when it is known.
class Input_error : public std::runtime_error
{
public:
  /// what() is "path: detail".
  Input_error(const std::string& path, const std::string& detail);
  /// The file.
  const std::string& path() const { return path_; }
  /// What is wrong with it.
  const std::string& detail() const { return detail_; }

private:
  std::string path_;
  std::string detail_;
};

/// The file extensions read_points understands, lower case, without the dot: ply, xyz, off.
const std::vector<std::string>& supported_point_extensions();

/// Reads the point positions of a file, in file order; the format comes from the extension
/// (case-insensitive):
/// - `.ply`: ascii, binary_little_endian or binary_big_endian; the `vertex` element with float or
///   double properties x, y, z (other properties and other elements are ignored). The data must
///   match the header exactly: the declared vertex count, one vertex per line in ascii, no bytes
///   after the vertices in binary when the vertex element is the last one.
/// - `.xyz`: one point per line, `x y z` or `x y z nx ny nz` (normals ignored); blank lines and
///   `#` comments are skipped; an optional first line holding only the point count is checked.
/// - `.off`: the vertices of an OFF / NOFF / COFF / CNOFF file (faces ignored).
/// Duplicate points are kept.
/// \throws Input_error if the path is missing, not a regular file, unreadable or empty, the
///         extension is unknown, the content is malformed or truncated, a coordinate is NaN or
///         infinite, there are no points, or more than 2^32 - 1 of them.
Point_coordinates read_points(const std::string& path);

/// Point positions, and the normals when the file holds them (one per point, as written: not
/// normalised, not oriented).
struct Point_cloud
{
  Point_coordinates points;              ///< in file order
  std::optional<Normal_vectors> normals; ///< one per point, when the file has them
};

/// As read_points, and the normals the file gives: the PLY vertex properties nx, ny, nz (float
/// or double), the last three columns of a 6-column XYZ file, the normals of a NOFF / CNOFF
/// file; none otherwise.
/// \throws Input_error as read_points does, and if a PLY vertex element has some but not all of
///         nx, ny, nz or an integer one, an XYZ file mixes 3- and 6-column lines, or a normal is
///         zero, NaN or infinite (naming the point).
Point_cloud read_point_cloud(const std::string& path);

} // namespace holes3d

#endif // HOLES3D_IO_READ_POINT_CLOUD_H
