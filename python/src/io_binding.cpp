// holes3d.read_point_cloud: the command line's reader (PLY, XYZ, OFF), its arrays handed over
// without a copy.
#include "arrays.h"
#include "bindings.h"

#include <holes3d/io/read_point_cloud.h>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>

namespace holes3d::python {

void bind_io(py::module_& m)
{
  m.def(
      "read_point_cloud",
      [](const std::filesystem::path& path) {
        Point_cloud cloud = [&] {
          py::gil_scoped_release release;
          return holes3d::read_point_cloud(path.string());
        }();
        py::object normals = py::none();
        if (cloud.normals)
          normals = array_owning(std::move(*cloud.normals));
        return py::make_tuple(array_owning(std::move(cloud.points)), normals);
      },
      R"doc(The points of a .ply (ascii or binary), .xyz or .off file, and its normals when it has
them (PLY nx ny nz, 6-column XYZ, NOFF), as `holes3d detect` reads them.

  path  str or os.PathLike; the format comes from the extension (case-insensitive).

Returns (points, normals): float64 arrays (n, 3), normals None when the file has none.
Raises holes3d.InputError (a ValueError) naming the file and the problem (the command line's
message) for a missing, malformed or truncated file, a coordinate that is NaN or infinite, or
a file without points.)doc",
      py::arg("path"));
}

} // namespace holes3d::python
