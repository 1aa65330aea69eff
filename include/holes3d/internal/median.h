// The median of a set of values (the mean of the two middle ones for an even count).
#ifndef HOLES3D_INTERNAL_MEDIAN_H
#define HOLES3D_INTERNAL_MEDIAN_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace holes3d::internal {

/// \pre `values` is not empty.
inline double median(std::vector<double> values)
{
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle),
                   values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1)
    return upper;
  const double lower =
      *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(middle));
  return (lower + upper) / 2;
}

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_MEDIAN_H
