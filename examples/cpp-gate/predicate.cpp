// examples/cpp-gate/predicate.cpp — a grasp planner's planar force-closure predicate as an fcv plugin
// (include/fcv/predicate.h; docs/external-methods.md §Plugin ABI).
//
// The textbook test (docs/background.md §Cofactors, Lemma 1): the wrenches w_i = (nx, ny, px*ny - py*nx) in
// double, precomputed per contact set in fcv_begin_set; per quadruple the cofactor determinants
// D_i = det(the wrenches without row i); FC iff D0, -D1, D2, -D3 are all strictly positive or all strictly
// negative. No tolerance. fcv_planar_wrenches reports the doubles used, for fcv's attribution of faults.
//
//   g++ -O2 -shared -fPIC -ffp-contract=off -I include examples/cpp-gate/predicate.cpp -o libcpp_gate.so
//   fcv compare CONTACTS --method plugin:cpp-gate=./libcpp_gate.so
//
// -DFCV_EXAMPLE_WORSE switches on one deliberate bug (one line, in positive() below): a zero cofactor counts as a
// sign, so boundary grasps (and flat quadruples) are accepted as FC — the gate then fails.
#include <fcv/predicate.h>

#include <new>

namespace {

thread_local const char* last_error = "";

struct Wrench {
  double fx, fy, t;
};

struct SetState {
  uint64_t n;
  Wrench* w;
};

inline bool positive(double c) {
#ifdef FCV_EXAMPLE_WORSE
  return c >= 0;  // the deliberate bug: '>=' takes a zero cofactor (a boundary grasp) for a sign
#else
  return c > 0;  // the textbook test: strictly positive
#endif
}

// det of the 3x3 matrix with rows a, b, c, by cofactor expansion along a.
inline double det3(const Wrench& a, const Wrench& b, const Wrench& c) {
  return a.fx * (b.fy * c.t - b.t * c.fy) - a.fy * (b.fx * c.t - b.t * c.fx) + a.t * (b.fx * c.fy - b.fy * c.fx);
}

inline bool planar_fc(const Wrench& w0, const Wrench& w1, const Wrench& w2, const Wrench& w3) {
  double c0 = det3(w1, w2, w3), c1 = -det3(w0, w2, w3), c2 = det3(w0, w1, w3), c3 = -det3(w0, w1, w2);
  return (positive(c0) && positive(c1) && positive(c2) && positive(c3)) ||
         (positive(-c0) && positive(-c1) && positive(-c2) && positive(-c3));
}

}  // namespace

extern "C" {

FCV_EXPORT uint32_t fcv_predicate_abi(void) { return FCV_PREDICATE_ABI_VERSION; }

FCV_EXPORT const char* fcv_last_error(void) { return last_error; }

FCV_EXPORT int fcv_begin_set(fcv_contact_set* set) {
  if (set->dim != 2) {
    last_error = "cpp-gate decides planar sets only (dim 2)";
    return 1;
  }
  Wrench* w = new (std::nothrow) Wrench[set->n ? set->n : 1];
  SetState* s = w ? new (std::nothrow) SetState{set->n, w} : nullptr;
  if (!s) {
    delete[] w;
    last_error = "cpp-gate: out of memory for the wrenches";
    return 1;
  }
  for (uint64_t i = 0; i < set->n; ++i) {
    const double* k = set->contacts + 4 * i;  // px py nx ny
    s->w[i] = {k[2], k[3], k[0] * k[3] - k[1] * k[2]};
  }
  set->user = s;
  return 0;
}

FCV_EXPORT void fcv_end_set(fcv_contact_set* set) {
  SetState* s = static_cast<SetState*>(set->user);
  if (s) {
    delete[] s->w;
    delete s;
  }
  set->user = nullptr;
}

FCV_EXPORT int fcv_decide_planar(const fcv_contact_set* set, uint64_t count, const uint32_t* quads,
                                 uint8_t* verdicts) {
  const SetState* s = static_cast<const SetState*>(set->user);
  if (!s) {
    last_error = "cpp-gate: fcv_decide_planar before fcv_begin_set";
    return 1;
  }
  const Wrench* w = s->w;
  for (uint64_t q = 0; q < count; ++q) {
    const uint32_t* k = quads + 4 * q;
    verdicts[q] = planar_fc(w[k[0]], w[k[1]], w[k[2]], w[k[3]]) ? FCV_FC : FCV_NOT_FC;
  }
  return 0;
}

FCV_EXPORT int fcv_planar_wrenches(const fcv_contact_set* set, double* wrenches) {
  const SetState* s = static_cast<const SetState*>(set->user);
  if (!s) return 1;
  for (uint64_t i = 0; i < s->n; ++i) {
    wrenches[3 * i] = s->w[i].fx;
    wrenches[3 * i + 1] = s->w[i].fy;
    wrenches[3 * i + 2] = s->w[i].t;
  }
  return 0;
}

}  // extern "C"
