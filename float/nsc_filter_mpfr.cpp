// float/nsc_filter_mpfr.cpp — `nsc-filter` evaluated in boost::multiprecision MPFR at 113 or 256 bits (the same
// template code as the double filter; every double input converts exactly), and at 64, 128 and 192 bits for the
// report's precision sweep (docs/cli.md §Pictures; tag "sweep"). The algorithm: algo/nsc_filter_algorithm.hpp.
#include <boost/multiprecision/mpfr.hpp>
#include <stdexcept>

#include "float/nsc_filter.hpp"
#include "algo/nsc_filter_algorithm.hpp"
#include "support/parallel.hpp"

namespace fcv::flt {

namespace {
namespace bmp = boost::multiprecision;
using Mp64 = bmp::number<bmp::mpfr_float_backend<64>, bmp::et_off>;
using Mp113 = bmp::number<bmp::mpfr_float_backend<113>, bmp::et_off>;
using Mp128 = bmp::number<bmp::mpfr_float_backend<128>, bmp::et_off>;
using Mp192 = bmp::number<bmp::mpfr_float_backend<192>, bmp::et_off>;
using Mp256 = bmp::number<bmp::mpfr_float_backend<256>, bmp::et_off>;
}  // namespace

NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits, int* ties) {
  if (bits == 64) return nsc::nsc_filter<Mp64>(cs, q, v, ties);
  if (bits == 113) return nsc::nsc_filter<Mp113>(cs, q, v, ties);
  if (bits == 128) return nsc::nsc_filter<Mp128>(cs, q, v, ties);
  if (bits == 192) return nsc::nsc_filter<Mp192>(cs, q, v, ties);
  if (bits == 256) return nsc::nsc_filter<Mp256>(cs, q, v, ties);
  throw std::invalid_argument("nsc_filter_mpfr: bits must be 64, 113, 128, 192 or 256");
}

NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits) {
  return nsc_filter_mpfr(cs, q, v, bits, nullptr);
}

Method make_nsc_filter_mpfr(int bits) {
  Method m;
  const bool sweep = bits != 113 && bits != 256;  // the sweep's: not in the default campaigns
  m.info = {bits == 113 ? "nsc-filter-mpfr" : "nsc-filter-mpfr" + std::to_string(bits), Tier::Float,
            Contract::Necessary, Domain::SpatialFrictional, "seed 000's filter at MPFR " + std::to_string(bits) + " bits",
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
