// Emptying a vector so that its memory goes back: `v = {}` assigns from an empty initializer
// list and keeps the capacity, `v.clear()` too.
#ifndef HOLES3D_SRC_CORE_RELEASE_MEMORY_H
#define HOLES3D_SRC_CORE_RELEASE_MEMORY_H

#include <vector>

namespace holes3d::internal {

/// Empties `values` and frees its storage.
template <class T>
void release_memory(std::vector<T>& values)
{
  std::vector<T>().swap(values);
}

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_RELEASE_MEMORY_H
