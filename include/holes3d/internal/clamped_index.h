// A computed double as a count or an index. Converting a value the integer type cannot hold (or
// NaN) is undefined behaviour, and any finite input can make such values (a loop as long as the
// coordinates' range, an option of 1e300): every conversion of the kind goes through here.
#ifndef HOLES3D_INTERNAL_CLAMPED_INDEX_H
#define HOLES3D_INTERNAL_CLAMPED_INDEX_H

#include <cstddef>

namespace holes3d::internal {

/// `value` rounded down, clamped to [0, limit]; NaN gives 0.
inline std::size_t clamped_index(double value, std::size_t limit)
{
  if (!(value > 0))
    return 0;
  if (value >= static_cast<double>(limit))
    return limit;
  return static_cast<std::size_t>(value);
}

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_CLAMPED_INDEX_H
