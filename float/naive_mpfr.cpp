// float/naive_mpfr.cpp — methods `naive-p64` … `naive-p256`: thesis ch. IV §4.4.1 direct test (see
// algo/naive_algorithm.hpp) in MPFR at exactly 64, 96, 128, 192 and 256 bits of mantissa (algo/mpfr_bits.hpp), the
// same template code as `naive` (every double input converts exactly; each operation rounds to nearest at that
// precision). Contract: decides FC, planar frictionless, four contacts. They are the report's precision sweep
// (docs/cli.md §Pictures): the faults that vanish as the mantissa grows were rounding, those that stay are the
// algorithm's (their exact evaluation, exact/naive_exactly.cpp, is joined in the registry).
#include <stdexcept>
#include <string>

#include "algo/mpfr_bits.hpp"
#include "float/planar_methods.hpp"
#include "support/parallel.hpp"

namespace {
#include "algo/naive_algorithm.hpp"

template <unsigned Bits>
using Mp = fcv::MpfrBits<Bits>;

template <unsigned Bits>
bool decide(const fcv::ContactSet& cs, const fcv::Quad& q) {
  using T = Mp<Bits>;
  const auto& c = cs.contacts;
  return naive_fc<T, false>(planar_wrench<T>(c[q[0]]), planar_wrench<T>(c[q[1]]), planar_wrench<T>(c[q[2]]),
                            planar_wrench<T>(c[q[3]]));
}

template <unsigned Bits>
fcv::Method make() {
  fcv::Method m;
  m.info = {"naive-p" + std::to_string(Bits), fcv::Tier::Float, fcv::Contract::DecidesFC,
            fcv::Domain::PlanarFrictionless,
            "thesis ch. IV §4.4.1 (direct test, Prop. 2.9), MPFR " + std::to_string(Bits) + " bits",
            {"planar-float", "mpfr", "sweep"}};
  m.decide = [](const fcv::ContactSet& cs, const fcv::Quads& qs, std::vector<fcv::Verdict>& out) {
    out.assign(qs.size(), fcv::Verdict::NotFC);
    fcv::parallel_for(qs.size(), [&](std::size_t i) {
      out[i] = decide<Bits>(cs, qs[i]) ? fcv::Verdict::FC : fcv::Verdict::NotFC;
    });
  };
  return m;
}
}  // namespace

namespace fcv::flt {
Method make_naive_mpfr(unsigned bits) {
  switch (bits) {
    case 64: return make<64>();
    case 96: return make<96>();
    case 128: return make<128>();
    case 192: return make<192>();
    case 256: return make<256>();
  }
  throw std::invalid_argument("make_naive_mpfr: bits must be 64, 96, 128, 192 or 256");
}
}  // namespace fcv::flt
