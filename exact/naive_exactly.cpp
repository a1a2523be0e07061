// exact/naive_exactly.cpp — methods `naive`, `naive-ld`, `naive-fma` and `naive-corrected` (float/naive*.cpp)
// evaluated exactly: the same code (algo/naive_algorithm.hpp) on CGAL::Mpzf, exact multiprecision dyadic floats
// (every double is one). The algorithm uses +, −, × and comparisons only, so nothing is rounded. Contract: decides
// FC (the algorithm's answer, evaluated exactly; attribution of the naive variants' faults).
#include <CGAL/Mpzf.h>

#include "exact/planar_exactly.hpp"

namespace {
#include "algo/naive_algorithm.hpp"

template <bool Corrected>
bool exactly(const fcv::ContactSet& cs, const fcv::Quad& q) {
  using E = CGAL::Mpzf;
  const auto& c = cs.contacts;
  return naive_fc<E, Corrected>(planar_wrench<E>(c[q[0]]), planar_wrench<E>(c[q[1]]), planar_wrench<E>(c[q[2]]),
                                planar_wrench<E>(c[q[3]]));
}
}  // namespace

namespace fcv::ex {
bool naive_exactly(const ContactSet& cs, const Quad& q) { return exactly<false>(cs, q); }
bool naive_corrected_exactly(const ContactSet& cs, const Quad& q) { return exactly<true>(cs, q); }
}  // namespace fcv::ex
