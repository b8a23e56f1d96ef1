// Loops over independent items on `threads` OpenMP threads, each item writing only its own output.
// One thread runs a plain loop: an OpenMP region costs a team set-up even when it is one thread
// (measured: 30x the two-body path's whole step).
#pragma once

#include <algorithm>

namespace demcheck::solver::detail {

template <class Body>
void parallel_for(long count, int threads, Body&& body) {
  if (threads <= 1) {
    for (long k = 0; k < count; ++k) body(k);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long k = 0; k < count; ++k) body(k);
}

// max over k of value(k); the maximum is exact, so the result does not depend on `threads`.
template <class Value>
double parallel_max(long count, int threads, Value&& value) {
  double largest = 0.0;
  if (threads <= 1) {
    for (long k = 0; k < count; ++k) largest = std::max(largest, value(k));
    return largest;
  }
#pragma omp parallel for num_threads(threads) schedule(static) reduction(max : largest)
  for (long k = 0; k < count; ++k) largest = std::max(largest, value(k));
  return largest;
}

}  // namespace demcheck::solver::detail
