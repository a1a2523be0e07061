// bench/naive_plugin.cpp — fcv's own `naive` (thesis ch. IV §4.4.1, algo/naive_algorithm.hpp) behind the plugin
// ABI of include/fcv/predicate.h: the plugin path's reference. tests/python/test_external.py checks that its
// verdicts equal the in-tree method's on every quadruple of the planar corpus; bench/bench_external.sh measures the
// plugin path against the in-tree method on all C(200,4) quadruples of the hexagon.
// Contract: decides FC (the same code as `naive`, compiled with the same flags: -ffp-contract=off).
#include <cstdint>
#include <vector>

#include "fcv/predicate.h"
#include "model/contacts.hpp"

namespace {
#include "algo/naive_algorithm.hpp"

struct State {
  std::vector<Vec3<double>> w;
};
}  // namespace

extern "C" {

FCV_EXPORT uint32_t fcv_predicate_abi(void) { return FCV_PREDICATE_ABI_VERSION; }

FCV_EXPORT int fcv_begin_set(fcv_contact_set* s) {
  if (s->dim != 2) return 1;
  auto* st = new State;
  for (uint64_t i = 0; i < s->n; ++i) {
    fcv::Contact c;
    const double* x = s->contacts + 4 * i;
    c.p = {x[0], x[1], 0.0};
    c.n = {x[2], x[3], 0.0};
    st->w.push_back(planar_wrench<double>(c));
  }
  s->user = st;
  return 0;
}

FCV_EXPORT void fcv_end_set(fcv_contact_set* s) { delete static_cast<State*>(s->user); }

FCV_EXPORT int fcv_decide_planar(const fcv_contact_set* s, uint64_t count, const uint32_t* q, uint8_t* out) {
  const auto& w = static_cast<const State*>(s->user)->w;
  for (uint64_t i = 0; i < count; ++i, q += 4) out[i] = naive_fc<double, false>(w[q[0]], w[q[1]], w[q[2]], w[q[3]]) ? 1 : 0;
  return 0;
}

FCV_EXPORT int fcv_planar_wrenches(const fcv_contact_set* s, double* out) {
  const auto& w = static_cast<const State*>(s->user)->w;
  for (std::size_t i = 0; i < w.size(); ++i) out[3 * i] = w[i].x, out[3 * i + 1] = w[i].y, out[3 * i + 2] = w[i].z;
  return 0;
}

}  // extern "C"
