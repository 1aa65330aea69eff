#include "arrays.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace holes3d::python {

namespace {

std::string shape_text(const py::array& array)
{
  std::string text = "(";
  for (py::ssize_t axis = 0; axis < array.ndim(); ++axis)
    text += (axis == 0 ? "" : ", ") + std::to_string(array.shape(axis));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

constexpr const char* axis_names[] = {"x", "y", "z"};

std::string non_finite_name(double value)
{
  return std::isnan(value) ? "NaN" : "infinite";
}

template <class Float>
void copy_rows(const py::array& array, Point_coordinates& rows)
{
  const auto* values = static_cast<const Float*>(array.data());
  if constexpr (std::is_same_v<Float, double>) {
    // std::array<double, 3> has no padding: the rows are the array's bytes.
    static_assert(sizeof(std::array<double, 3>) == 3 * sizeof(double));
    if (!rows.empty())
      std::memcpy(rows.data(), values, rows.size() * sizeof rows.front());
  } else {
    for (std::size_t i = 0; i < rows.size(); ++i)
      for (std::size_t j = 0; j < 3; ++j)
        rows[i][j] = values[3 * i + j];
  }
}

} // namespace

Point_coordinates rows_from_array(py::handle object, const char* name)
{
  const std::string what(name);
  py::array array = py::array::ensure(object);
  if (!array) {
    PyErr_Clear();
    throw std::invalid_argument(what + ": expected an (n, 3) array of float32 or float64, got " +
                                std::string(py::str(py::type::of(object).attr("__name__"))));
  }
  if (array.ndim() != 2 || array.shape(1) != 3)
    throw std::invalid_argument(what + ": expected shape (n, 3), got " + shape_text(array));
  const bool is_double = py::isinstance<py::array_t<double, 0>>(array);
  if (!is_double && !py::isinstance<py::array_t<float, 0>>(array))
    throw std::invalid_argument(what + ": dtype " + std::string(py::str(array.dtype())) +
                                "; expected float32 or float64 (convert with .astype(float))");
  if (!(array.flags() & py::array::c_style))
    throw std::invalid_argument(what + ": not C-contiguous; pass np.ascontiguousarray(" + what +
                                ")");
  const auto n = static_cast<std::size_t>(array.shape(0));
  if (n > std::numeric_limits<Point_id>::max())
    throw std::invalid_argument(what + ": " + std::to_string(n) +
                                " rows; at most 2^32 - 1 points are supported");
  Point_coordinates rows(n);
  if (is_double)
    copy_rows<double>(array, rows);
  else
    copy_rows<float>(array, rows);
  return rows;
}

// The checks and words of the command line's reader (read_point_cloud.cpp), "points" or
// "normals" in place of the file's name, without its line numbers.
Point_coordinates points_from_array(py::handle object)
{
  Point_coordinates points = rows_from_array(object, "points");
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t c = 0; c < 3; ++c)
      if (!std::isfinite(points[i][c]))
        throw std::invalid_argument("points: point " + std::to_string(i) + ": coordinate " +
                                    axis_names[c] + " is " + non_finite_name(points[i][c]));
  if (points.size() < 3)
    throw std::invalid_argument("points: only " + std::to_string(points.size()) +
                                (points.size() == 1 ? " point" : " points") +
                                "; at least 3 are needed");
  return points;
}

Normal_vectors normals_from_array(py::handle object, std::size_t point_count)
{
  Normal_vectors normals = rows_from_array(object, "normals");
  if (normals.size() != point_count)
    throw std::invalid_argument("normals: " + std::to_string(normals.size()) + " rows for " +
                                std::to_string(point_count) + " points");
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const std::array<double, 3>& n = normals[i];
    for (std::size_t c = 0; c < 3; ++c)
      if (!std::isfinite(n[c]))
        throw std::invalid_argument("normals: point " + std::to_string(i) + ": normal n" +
                                    axis_names[c] + " is " + non_finite_name(n[c]));
    if (n[0] == 0 && n[1] == 0 && n[2] == 0)
      throw std::invalid_argument("normals: point " + std::to_string(i) + ": the normal is zero");
  }
  return normals;
}

py::array_t<double> array_owning(std::vector<std::array<double, 3>>&& rows)
{
  auto owned = std::make_unique<std::vector<std::array<double, 3>>>(std::move(rows));
  const auto n = static_cast<py::ssize_t>(owned->size());
  const double* data = owned->empty() ? nullptr : owned->front().data();
  py::capsule owner(owned.get(), [](void* pointer) {
    delete static_cast<std::vector<std::array<double, 3>>*>(pointer);
  });
  owned.release();
  return py::array_t<double>({n, py::ssize_t{3}}, data, owner);
}

} // namespace holes3d::python
