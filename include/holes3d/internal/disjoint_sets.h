// Union-find whose roots do not depend on the order of the unions.
#ifndef HOLES3D_INTERNAL_DISJOINT_SETS_H
#define HOLES3D_INTERNAL_DISJOINT_SETS_H

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace holes3d::internal {

class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n) : parent_(n)
  {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::size_t find(std::size_t x)
  {
    while (parent_[x] != x)
      x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  /// The smaller root survives.
  void unite(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if (a != b)
      parent_[std::max(a, b)] = std::min(a, b);
  }

private:
  std::vector<std::size_t> parent_;
};

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_DISJOINT_SETS_H
