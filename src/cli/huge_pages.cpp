// The command's large blocks on transparent huge pages. A 1M-point detect fills arrays of tens
// to hundreds of MB (nearest neighbours, graph rows, complex edges, columns) and walks them
// once or twice: on 4 KB pages it spends about a tenth of its time on page faults and TLB
// misses. Linux backs memory with 2 MB pages where it is advised to (`madvise`, Debian's
// default policy); glibc's own switch is a tunable of the environment (glibc.malloc.hugetlb),
// which a process cannot set for itself. So the command replaces the global allocation
// functions: malloc as before, and advice on every block of at least one huge page.
// The library leaves its users' allocator alone; under AddressSanitizer, which replaces these
// functions itself, they are left out.
#if defined(__SANITIZE_ADDRESS__)
#define HOLES3D_ADDRESS_SANITIZER
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HOLES3D_ADDRESS_SANITIZER
#endif
#endif

#if defined(__linux__) && !defined(HOLES3D_ADDRESS_SANITIZER)

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#ifdef MADV_HUGEPAGE

namespace {

constexpr std::uintptr_t huge_page = std::uintptr_t(2) << 20;

/// Advises the huge pages that lie wholly inside the block (a failure only costs speed).
void advise_huge_pages(void* block, std::size_t size)
{
  if (size < huge_page)
    return;
  const auto begin = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t first = (begin + huge_page - 1) & ~(huge_page - 1);
  const std::uintptr_t last = (begin + size) & ~(huge_page - 1);
  if (first < last)
    madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
}

} // namespace

void* operator new(std::size_t size)
{
  if (size == 0)
    size = 1;
  for (;;) {
    if (void* block = std::malloc(size)) {
      advise_huge_pages(block, size);
      return block;
    }
    const std::new_handler handler = std::get_new_handler();
    if (!handler)
      throw std::bad_alloc();
    handler();
  }
}

void operator delete(void* block) noexcept
{
  std::free(block);
}

void operator delete(void* block, std::size_t) noexcept
{
  std::free(block);
}

#endif // MADV_HUGEPAGE
#endif // __linux__ && !HOLES3D_ADDRESS_SANITIZER
