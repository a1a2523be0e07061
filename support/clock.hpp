// support/clock.hpp — the one clock of fcv: seconds on the steady clock, for the timing fields of the outputs (left
// out with --no-timing, so runs compare byte for byte) and for progress lines.
#pragma once
#include <chrono>

namespace fcv {

inline double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Seconds since construction.
class Stopwatch {
 public:
  Stopwatch() : t0_(now_s()) {}
  double seconds() const { return now_s() - t0_; }

 private:
  double t0_;
};

}  // namespace fcv
