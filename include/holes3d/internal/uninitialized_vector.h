// Vectors of plain values that a parallel pass fills after they are sized.
#ifndef HOLES3D_INTERNAL_UNINITIALIZED_VECTOR_H
#define HOLES3D_INTERNAL_UNINITIALIZED_VECTOR_H

#include <memory>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace holes3d::internal {

/// std::allocator whose resize leaves new elements default-initialised: a plain value is then
/// not written before the pass that fills it. Sizing a 100 MB array of zeros costs the main
/// thread two passes over fresh memory (the kernel's zeroed pages, then the zeros); sized
/// so, the filling threads take the kernel's pass between them.
template <class T>
struct Default_init_allocator : std::allocator<T>
{
  static_assert(std::is_trivially_default_constructible_v<T>,
                "left unwritten, only a plain value is safe to fill later");
  template <class U>
  struct rebind
  {
    using other = Default_init_allocator<U>;
  };
  Default_init_allocator() = default;
  template <class U>
  Default_init_allocator(const Default_init_allocator<U>&) noexcept
  {
  }
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>)
  {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// A vector of trivially constructible values sized without being written.
template <class T>
using Uninitialized_vector = std::vector<T, Default_init_allocator<T>>;

} // namespace holes3d::internal

#endif // HOLES3D_INTERNAL_UNINITIALIZED_VECTOR_H
