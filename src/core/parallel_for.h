// A loop over [0, n) and a sort that run on TBB when asked and available. Bodies write disjoint
// slots, and sorts take total orders, so the result does not depend on the schedule.
#ifndef HOLES3D_SRC_CORE_PARALLEL_FOR_H
#define HOLES3D_SRC_CORE_PARALLEL_FOR_H

#include <holes3d/core/types.h>

#include <algorithm>
#include <cstddef>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/partitioner.h>
#endif

namespace holes3d::internal {

/// `uneven`: few bodies of very different lengths (patches, searches) get one index per task,
/// so that a run of long bodies is not left to one thread.
enum class Body_lengths { even, uneven };

template <class Body>
void parallel_for(std::size_t n, Execution execution, const Body& body,
                  Body_lengths lengths = Body_lengths::even)
{
#ifdef CGAL_LINKED_WITH_TBB
  if (execution == Execution::parallel) {
    const auto run = [&](const tbb::blocked_range<std::size_t>& range) {
      for (std::size_t i = range.begin(); i != range.end(); ++i)
        body(i);
    };
    if (lengths == Body_lengths::uneven)
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), run, tbb::simple_partitioner());
    else
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), run);
    return;
  }
#else
  (void)execution;
  (void)lengths;
#endif
  for (std::size_t i = 0; i < n; ++i)
    body(i);
}

/// Sorts [first, last) by `less`, which must be a total order: any sort then gives the same
/// sequence, on any number of threads.
template <class Iterator, class Less>
void parallel_sort(Iterator first, Iterator last, const Less& less, Execution execution)
{
#ifdef CGAL_LINKED_WITH_TBB
  if (execution == Execution::parallel) {
    tbb::parallel_sort(first, last, less);
    return;
  }
#else
  (void)execution;
#endif
  std::sort(first, last, less);
}

#ifdef CGAL_LINKED_WITH_TBB
/// Scratch space for the bodies: one T per thread that asks for it, made by the given function
/// the first time (`local()`); iterating visits every thread's T.
template <class T>
using Per_thread = tbb::enumerable_thread_specific<T>;
#else
/// Without TBB everything runs on one thread.
template <class T>
class Per_thread
{
public:
  template <class Make>
  explicit Per_thread(Make make) : value_(make())
  {
  }
  T& local() { return value_; }
  T* begin() { return &value_; }
  T* end() { return &value_ + 1; }

private:
  T value_;
};
#endif

} // namespace holes3d::internal

#endif // HOLES3D_SRC_CORE_PARALLEL_FOR_H
