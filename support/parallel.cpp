// support/parallel.cpp — see parallel.hpp.
#include "support/parallel.hpp"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <memory>
#include <mutex>
#include <thread>

namespace fcv {

namespace {
unsigned hardware() {
  const unsigned h = std::thread::hardware_concurrency();
  return h ? h : 1;
}
unsigned g_threads = 0;  // 0: hardware
std::unique_ptr<tbb::global_control> g_control;
std::mutex g_mutex;
}  // namespace

void set_threads(unsigned k) {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_threads = k;
  g_control.reset();
  if (k) g_control = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, k);
}

unsigned threads() { return g_threads ? g_threads : hardware(); }

void parallel_ranges(std::size_t n, std::size_t grain, const std::function<void(std::size_t, std::size_t)>& body) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
}

}  // namespace fcv
