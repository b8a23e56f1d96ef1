// Loops over independent items on `threads` OpenMP threads, each item writing only its own output.
// One thread runs a plain loop: an OpenMP region costs a team set-up even when it is one thread
// (measured: 30x the two-body path's whole step). So do loops too short to pay for the threads' wake-up
// (a 30-bead bed ran 6x slower on 2 threads than on 1). Each item's result does not depend on which
// thread computes it, so this changes no bit.
#pragma once

#include <algorithm>

namespace demcheck::solver::detail {

constexpr long kMinItemsPerThread = 256;

inline int threads_for(long count, int threads) {
  return static_cast<int>(std::clamp(count / kMinItemsPerThread, 1L, static_cast<long>(std::max(1, threads))));
}

template <class Body>
void parallel_for(long count, int threads, Body&& body) {
  threads = threads_for(count, threads);
  if (threads <= 1) {
    for (long k = 0; k < count; ++k) body(k);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long k = 0; k < count; ++k) body(k);
}

// Two independent loops over blocks of work that together hold `items` items, in one parallel
// region (one fork and one barrier instead of two each) on as many threads as the items pay for:
// first(0 .. count_first), then second(0 .. count_second), with no barrier between them (they
// write different items).
template <class First, class Second>
void parallel_blocks_then(long count_first, long count_second, long items, int threads, First&& first,
                          Second&& second) {
  threads = std::min(static_cast<long>(threads_for(items, threads)), std::max(1L, count_first + count_second));
  if (threads <= 1) {
    for (long k = 0; k < count_first; ++k) first(k);
    for (long k = 0; k < count_second; ++k) second(k);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
#pragma omp for schedule(static) nowait
    for (long k = 0; k < count_first; ++k) first(k);
#pragma omp for schedule(static)
    for (long k = 0; k < count_second; ++k) second(k);
  }
}

// max over k of value(k); the maximum is exact, so the result does not depend on `threads`.
template <class Value>
double parallel_max(long count, int threads, Value&& value) {
  double largest = 0.0;
  threads = threads_for(count, threads);
  if (threads <= 1) {
    for (long k = 0; k < count; ++k) largest = std::max(largest, value(k));
    return largest;
  }
#pragma omp parallel for num_threads(threads) schedule(static) reduction(max : largest)
  for (long k = 0; k < count; ++k) largest = std::max(largest, value(k));
  return largest;
}

}  // namespace demcheck::solver::detail
