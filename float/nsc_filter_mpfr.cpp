// float/nsc_filter_mpfr.cpp — `nsc-filter` evaluated in boost::multiprecision MPFR at 113 or 256 bits (the same
// template code as the double filter; every double input converts exactly). The algorithm:
// float/nsc_filter_algorithm.hpp.
#include <boost/multiprecision/mpfr.hpp>
#include <stdexcept>

#include "float/nsc_filter.hpp"
#include "float/nsc_filter_algorithm.hpp"

namespace fcv::flt {

namespace {
namespace bmp = boost::multiprecision;
using Mp113 = bmp::number<bmp::mpfr_float_backend<113>, bmp::et_off>;
using Mp256 = bmp::number<bmp::mpfr_float_backend<256>, bmp::et_off>;
}  // namespace

NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits, int* ties) {
  if (bits == 113) return nsc::nsc_filter<Mp113>(cs, q, v, ties);
  if (bits == 256) return nsc::nsc_filter<Mp256>(cs, q, v, ties);
  throw std::invalid_argument("nsc_filter_mpfr: bits must be 113 or 256");
}

NscOutcome nsc_filter_mpfr(const ContactSet& cs, const Quad& q, NscVariant v, int bits) {
  return nsc_filter_mpfr(cs, q, v, bits, nullptr);
}

}  // namespace fcv::flt
