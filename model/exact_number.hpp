// model/exact_number.hpp — exact conversion of doubles (docs/numbers.md): a double is the rational it denotes.
// GMP's mpq_set_d is exact for finite doubles; no decimal strings are involved.
#pragma once
#include <gmpxx.h>

#include <string>

namespace fcv {

inline mpq_class exact_q(double x) {
  mpq_class q;
  mpq_set_d(q.get_mpq_t(), x);  // exact: every finite double is a dyadic rational
  return q;
}

// "p/q" or "p" (canonical form), for JSON and certificates.
inline std::string rational_string(const mpq_class& q) {
  mpq_class c(q);
  c.canonicalize();
  return c.get_str();
}

}  // namespace fcv
