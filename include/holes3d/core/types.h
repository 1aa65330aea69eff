// Identifiers and plain value types shared by the compiled core (no CGAL types here).
#ifndef HOLES3D_CORE_TYPES_H
#define HOLES3D_CORE_TYPES_H

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace holes3d {

/// A point is named by its position in the input range.
using Point_id = std::uint32_t;
/// An edge of the Rips complex is named by its position in the filtration order.
using Edge_id = std::uint32_t;

/// Coordinates copied once from the user's range into contiguous doubles.
using Point_coordinates = std::vector<std::array<double, 3>>;

/// How a stage runs. Parallel and sequential runs give identical results.
enum class Execution { sequential, parallel };

/// How a cloud's points lie in memory when the neighbour searches get them; the results do not
/// depend on it, only the time they take.
enum class Point_order {
  /// In any order (a shuffled scan): the searches query them along a Hilbert curve of their
  /// own, so that consecutive queries touch nearby memory.
  any,
  /// Already along a Hilbert curve (Spatial_order, as the pipeline runs them): queried as
  /// given, without sorting them again.
  spatial
};

/// A read-only view of consecutive ids (a CSR row).
template <class Id>
class Id_range
{
public:
  Id_range(const Id* first, const Id* last) : first_(first), last_(last) {}     ///< [first, last)
  const Id* begin() const { return first_; }                                    ///< the first id
  const Id* end() const { return last_; }                                       ///< past the last
  std::size_t size() const { return static_cast<std::size_t>(last_ - first_); } ///< the count
  bool empty() const { return first_ == last_; }                                ///< no id
  const Id& operator[](std::size_t i) const { return first_[i]; }               ///< the i-th id

private:
  const Id* first_;
  const Id* last_;
};

} // namespace holes3d

#endif // HOLES3D_CORE_TYPES_H
