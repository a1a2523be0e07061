// harness/progress.cpp — see progress.hpp. Prints a line per 10% of runs over 2·10^6 quadruples.
#include "harness/progress.hpp"

#include "support/clock.hpp"

#include <cstdio>

namespace fcv {

ProgressPrinter::ProgressPrinter(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), start_(now_s()) {}

Progress ProgressPrinter::hook() {
  Progress p;
  if (enabled_) {
    p.fn = &ProgressPrinter::cb;
    p.ctx = this;
  }
  return p;
}

void ProgressPrinter::cb(void* ctx, std::uint64_t done, std::uint64_t total) {
  auto* self = static_cast<ProgressPrinter*>(ctx);
  if (total < 2000000 || total == 0) return;
  const int tenth = static_cast<int>(done * 10 / total);
  if (tenth <= self->last_tenth_) return;
  self->last_tenth_ = tenth;
  const double s = now_s() - self->start_;
  std::fprintf(stderr, "fcv: %s: %d%% (%llu/%llu quadruples, %.1f s)\n", self->label_.c_str(), tenth * 10,
               static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), s);
}

}  // namespace fcv
