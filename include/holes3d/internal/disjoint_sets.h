// Union-find whose roots do not depend on the order of the unions.
#ifndef HOLES3D_INTERNAL_DISJOINT_SETS_H
#define HOLES3D_INTERNAL_DISJOINT_SETS_H

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace holes3d::internal {

/// `Index` is the element type (std::uint32_t halves the memory of large forests).
template <class Index = std::size_t>
class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n) : parent_(n)
  {
    std::iota(parent_.begin(), parent_.end(), Index(0));
  }
  Index find(Index x)
  {
    while (parent_[x] != x)
      x = parent_[x] = parent_[parent_[x]]; // path halving
    return x;
  }
  /// The smaller root survives. Returns false when a and b were already in one set.
  bool unite(Index a, Index b)
  {
    a = find(a);
    b = find(b);
    if (a == b)
      return false;
    parent_[std::max(a, b)] = std::min(a, b);
    return true;
  }

private:
  std::vector<Index> parent_;
};

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_DISJOINT_SETS_H
