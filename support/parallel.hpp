// support/parallel.hpp — the one parallel loop of fcv, on oneTBB's work-stealing pool (Debian libtbb-dev).
// parallel_for(n, f) calls f(i) once for every i < n, on up to threads() threads. Callers write each result into
// slot i of an output sized n and reduce serially afterwards, so every output is the same for any thread count
// (fcv --threads K; the default is the hardware's concurrency). Small loops run on the calling thread.
#pragma once
#include <cstddef>
#include <functional>

namespace fcv {

// The number of threads parallel loops use (>= 1). set_threads(0) restores the default (hardware concurrency).
void set_threads(unsigned k);
unsigned threads();

// Runs body(begin, end) over a partition of [0, n) into ranges of at least `grain` indices.
void parallel_ranges(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& body);

template <class F>
void parallel_for(std::size_t n, F&& f, std::size_t grain = 16) {
  if (n < 2 * grain || threads() == 1) {
    for (std::size_t i = 0; i < n; ++i) f(i);
    return;
  }
  parallel_ranges(n, grain, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) f(i);
  });
}

}  // namespace fcv
