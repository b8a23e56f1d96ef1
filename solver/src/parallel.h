// Loops over independent items on `threads` OpenMP threads, each item writing only its own output.
// One thread runs a plain loop: an OpenMP region costs a team set-up even when it is one thread
// (measured: 30x the two-body path's whole step). So do loops too short to pay for the threads' wake-up
// (a 30-bead bed ran 6x slower on 2 threads than on 1). Each item's result does not depend on which
// thread computes it, so this changes no bit.
#pragma once

#include <algorithm>

#include <omp.h>

#include "demcheck/solver/team_split.h"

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

// One parallel region for several loops (one fork and join instead of one a loop): `phases()` runs
// on each thread of a team sized for `items` (or alone, without a region, on one thread), and
// calls team_for for its loops.
template <class Phases>
void in_one_region(long items, int threads, Phases&& phases) {
  threads = threads_for(items, threads);
  if (threads <= 1) {
    phases();
    return;
  }
#pragma omp parallel num_threads(threads)
  phases();
}

// Inside in_one_region: after a barrier, the split's new cuts from what each thread took (on one
// thread; no thread reads the split again before the next barrier).
inline void settle(TeamSplit& split) {
#pragma omp master
  split.update(omp_get_num_threads());
}

// Inside in_one_region: this thread's share of 0 .. count by `split` (measured shares,
// team_split.h), timed; then a barrier and settle(split), unless `wait` is false (the next loop
// writes other items): then the caller settles the split after a later barrier. Outside a region:
// every k.
template <class Body>
void team_for(long count, TeamSplit& split, Body&& body, bool wait = true) {
  const int thread = omp_get_thread_num(), team = omp_get_num_threads();
  if (team == 1) {
    for (long k = 0; k < count; ++k) body(k);
    return;
  }
  const TeamSplit::Share share = split.share(count, thread, team);
  const double start = omp_get_wtime();
  for (long k = share.begin; k < share.end; ++k) body(k);
  split.record(thread, share.end - share.begin, omp_get_wtime() - start);
  if (!wait) return;
#pragma omp barrier
  settle(split);
}

// Inside in_one_region: the max over k of value(k) on this thread's share of 0 .. count (by
// `split`, as team_for), kept in partial[thread], then the max of every thread's (exact: it does
// not depend on the split), to every thread. Outside a region: the max over every k. partial has a
// slot per thread of the team.
template <class Value>
double team_max(long count, TeamSplit& split, double* partial, Value&& value) {
  double largest = 0.0;
  team_for(count, split, [&](long k) { largest = std::max(largest, value(k)); }, false);
  partial[omp_get_thread_num()] = largest;
#pragma omp barrier
  settle(split);
  for (int t = 0; t < omp_get_num_threads(); ++t) largest = std::max(largest, partial[t]);
  return largest;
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
