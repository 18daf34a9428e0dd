#pragma once
// When a particle loop is worth running on several OpenMP threads. Below
// this many items a loop takes tens of microseconds, less than what a
// parallel region costs when a core is busy with another process: then every
// barrier waits a scheduler time slice for the descheduled thread, and a step
// with twenty regions (and one per CG iteration) slows down a hundredfold.
#include <omp.h>

#include <cstddef>

namespace smps {

inline constexpr std::size_t kParallelMinItems = 16384;

// The OpenMP threads a loop over n items runs on: all of them from
// kParallelMinItems on, else one.
inline int threads_for(std::size_t n) { return n >= kParallelMinItems ? omp_get_max_threads() : 1; }

// body(i) for i in [0, n): on the OpenMP threads from kParallelMinItems items
// on, else on the calling thread without entering the OpenMP runtime. A
// region serialised by an if() clause still costs libgomp a futex wake on
// every call, 2-3 µs on a shared 2-core machine: at a few hundred particles,
// with one region per CG iteration, that was a third of the pressure solve.
template <class Index, class Body>
void parallel_for(Index n, Body&& body) {
  if (static_cast<std::size_t>(n) < kParallelMinItems) {
    for (Index i = 0; i < n; ++i) body(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) body(i);
}

// The sum of body(i) over [0, n), threaded as parallel_for is; on one thread
// the terms are added in index order. T: the sum's type (a count, a double).
template <class T = double, class Index, class Body>
T parallel_sum(Index n, Body&& body) {
  T sum = 0;
  if (static_cast<std::size_t>(n) < kParallelMinItems) {
    for (Index i = 0; i < n; ++i) sum += body(i);
    return sum;
  }
#pragma omp parallel for schedule(static) reduction(+ : sum)
  for (Index i = 0; i < n; ++i) sum += body(i);
  return sum;
}

// region() on `threads` OpenMP threads, or called directly for one (an
// orphaned barrier or omp_get_num_threads() inside it then sees a team of one).
template <class Region>
void parallel_region(int threads, Region&& region) {
  if (threads <= 1) {
    region();
    return;
  }
#pragma omp parallel num_threads(threads)
  region();
}

}  // namespace smps
