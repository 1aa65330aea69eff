// NumPy arrays in and out of the core: points and normals checked and copied into the core's
// coordinates, results handed out as read-only views of the objects that own them.
#ifndef HOLES3D_PYTHON_ARRAYS_H
#define HOLES3D_PYTHON_ARRAYS_H

#include <holes3d/core/normals.h>
#include <holes3d/core/types.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <cstddef>
#include <utility>
#include <vector>

namespace holes3d::python {

namespace py = pybind11;

/// The rows of `object`, an (n, 3) C-contiguous float32 or float64 array (or anything NumPy
/// makes one of without a conversion of type, e.g. a list of float triples), copied into the
/// core's coordinates: the core owns its points (a float64 array is copied with one memcpy).
/// \throws std::invalid_argument (ValueError) naming `name` for another shape, type or layout,
///         or more than 2^32 - 1 rows.
Point_coordinates rows_from_array(py::handle object, const char* name);

/// The points of a cloud, as rows_from_array, refused as the command line refuses a file's: a
/// coordinate that is NaN or infinite, fewer than 3 points.
Point_coordinates points_from_array(py::handle object);

/// The normals of `point_count` points, as rows_from_array, refused as the command line
/// refuses a file's: a component that is NaN or infinite, a zero normal; and a row count that
/// is not `point_count`.
Normal_vectors normals_from_array(py::handle object, std::size_t point_count);

/// A read-only array of `shape` over `data`, which `owner` keeps alive.
template <class T>
py::array_t<T> read_only_view(const T* data, std::vector<py::ssize_t> shape, py::handle owner)
{
  py::array_t<T> view(std::move(shape), data, owner);
  view.attr("setflags")(py::arg("write") = false);
  return view;
}

/// The same over a vector, as a 1-D array.
template <class T>
py::array_t<T> read_only_view(const std::vector<T>& values, py::handle owner)
{
  return read_only_view(values.data(), {static_cast<py::ssize_t>(values.size())}, owner);
}

/// The same over a vector of rows, as an (n, m) array.
template <class T, std::size_t m>
py::array_t<T> read_only_view(const std::vector<std::array<T, m>>& rows, py::handle owner)
{
  return read_only_view(rows.empty() ? nullptr : rows.front().data(),
                        {static_cast<py::ssize_t>(rows.size()), static_cast<py::ssize_t>(m)},
                        owner);
}

/// The same over a 3-vector.
inline py::array_t<double> read_only_view(const std::array<double, 3>& vector, py::handle owner)
{
  return read_only_view(vector.data(), {3}, owner);
}

/// An (n, 3) array that owns `rows` (moved, not copied).
py::array_t<double> array_owning(std::vector<std::array<double, 3>>&& rows);

} // namespace holes3d::python

#endif // HOLES3D_PYTHON_ARRAYS_H
