// The readers of each format, on a file opened at its first byte.
#ifndef HOLES3D_IO_READERS_H
#define HOLES3D_IO_READERS_H

#include "input_bytes.h"

#include <holes3d/io/read_point_cloud.h>

namespace holes3d::io {

/// The normals are read and checked only when they are kept.
Point_cloud read_ply(Input_bytes& bytes, bool keep_normals);
Point_cloud read_xyz(Input_bytes& bytes, bool keep_normals);
Point_cloud read_off(Input_bytes& bytes, bool keep_normals);

} // namespace holes3d::io

#endif // HOLES3D_IO_READERS_H
