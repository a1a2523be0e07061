// harness/progress.hpp — progress lines on stderr for long runs.
#pragma once
#include <string>

#include "model/quad.hpp"

namespace fcv {

class ProgressPrinter {
 public:
  ProgressPrinter(std::string label, bool enabled);
  Progress hook();

 private:
  static void cb(void* ctx, std::uint64_t done, std::uint64_t total);
  std::string label_;
  bool enabled_;
  int last_tenth_ = 0;
  double start_;  // support/clock.hpp
};

}  // namespace fcv
