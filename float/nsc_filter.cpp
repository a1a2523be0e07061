// float/nsc_filter.cpp — `nsc-filter` in IEEE double (the global -ffp-contract=off applies): seed 000's necessary
// condition, faithful and corrected. The algorithm: float/nsc_filter_algorithm.hpp.
#include "float/nsc_filter.hpp"

#include "float/nsc_filter_algorithm.hpp"

namespace fcv::flt {

NscOutcome nsc_filter_double(const ContactSet& cs, const Quad& q, NscVariant v) {
  return nsc::nsc_filter<double>(cs, q, v);
}

}  // namespace fcv::flt
