// float/nsc_filter_mpfr.cpp — `nsc-filter` evaluated in MPFR (the same template code as the double filter; every
// double input converts exactly). The algorithm: algo/nsc_filter_algorithm.hpp.
//   nsc-filter-mpfr, nsc-filter-mpfr256  boost::multiprecision mpfr_float_backend<113> and <256>: that template
//        argument is in decimal digits, so these run at 377 and 852 bits (their names keep the numbers they have
//        always had in fcv's outputs);
//   nsc-filter-p64 … nsc-filter-p256     exactly 64, 113, 128, 192 and 256 bits (algo/mpfr_bits.hpp): the report's
//        precision sweep (docs/cli.md §Pictures; tag "sweep").
#include <boost/multiprecision/mpfr.hpp>
#include <stdexcept>

#include "float/nsc_filter.hpp"
#include "algo/mpfr_bits.hpp"
#include "algo/nsc_filter_algorithm.hpp"
#include "support/parallel.hpp"

namespace fcv::flt {

namespace {
namespace bmp = boost::multiprecision;
using Mp113 = bmp::number<bmp::mpfr_float_backend<113, bmp::allocate_stack>, bmp::et_off>;  // 113 decimal digits: 377 bits
using Mp256 = bmp::number<bmp::mpfr_float_backend<256, bmp::allocate_stack>, bmp::et_off>;  // 256 decimal digits: 852 bits
}  // namespace

NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits, int* ties) {
  if (bits == 113) return nsc::nsc_filter<Mp113>(cs, q, v, ties);
  if (bits == 256) return nsc::nsc_filter<Mp256>(cs, q, v, ties);
  if (bits == -64) return nsc::nsc_filter<MpfrBits<64>>(cs, q, v, ties);
  if (bits == -113) return nsc::nsc_filter<MpfrBits<113>>(cs, q, v, ties);
  if (bits == -128) return nsc::nsc_filter<MpfrBits<128>>(cs, q, v, ties);
  if (bits == -192) return nsc::nsc_filter<MpfrBits<192>>(cs, q, v, ties);
  if (bits == -256) return nsc::nsc_filter<MpfrBits<256>>(cs, q, v, ties);
  throw std::invalid_argument("nsc_filter_mpfr: bits must be 113 or 256 (decimal digits), or -64, -113, -128, -192, "
                              "-256 (exact bits)");
}

NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits) {
  return nsc_filter_mpfr(cs, q, v, bits, nullptr);
}

Method make_nsc_filter_mpfr(int bits) {
  Method m;
  const bool sweep = bits < 0;  // exact bits: the sweep's, not in the default campaigns
  m.info = {bits == 113   ? "nsc-filter-mpfr"
            : bits == 256 ? "nsc-filter-mpfr256"
                          : "nsc-filter-p" + std::to_string(-bits),
            Tier::Float, Contract::Necessary, Domain::SpatialFrictional,
            sweep ? "seed 000's filter at MPFR " + std::to_string(-bits) + " bits"
                  : "seed 000's filter at MPFR " + std::to_string(bits) + " decimal digits (" +
                        std::to_string(bits == 113 ? 377 : 852) + " bits)",
            {"spatial-float", "filter", "mpfr"}};
  if (sweep) m.info.tags.push_back("sweep");
  m.decide = [bits](const ContactSet& cs, const Quads& qs, std::vector<Verdict>& out) {
    out.assign(qs.size(), Verdict::NotFC);
    parallel_for(qs.size(), [&](std::size_t i) {
      out[i] = nsc_filter_mpfr(cs, qs[i], NscVariant::Faithful, bits).pass ? Verdict::FC : Verdict::NotFC;
    });
  };
  m.explain = [bits](const ContactSet& cs, const Quad& q) {
    return nsc_outcome_text(nsc_filter_mpfr(cs, q, NscVariant::Faithful, bits));
  };
  return m;
}

}  // namespace fcv::flt
