// algo/mpfr_bits.hpp — a floating-point scalar of exactly Bits bits of mantissa (MPFR, round to nearest on every
// operation), for running one algorithm template at a chosen precision (the report's precision sweep). Written by
// hand because boost::multiprecision's mpfr_float_backend<N> takes N in *decimal digits* (N = 113 is 377 bits), so
// it cannot name a binary precision such as IEEE quad's 113 bits. Only what the templates of algo/ use: construction
// from double and int (exact for Bits ≥ 53), + − × ÷, unary −, sqrt, comparisons, conversion to double.
#pragma once
#include <mpfr.h>

namespace fcv {

template <unsigned Bits>
class MpfrBits {
  static_assert(Bits >= 53, "a double converts exactly only with at least 53 bits");

 public:
  MpfrBits() { mpfr_init2(v_, Bits), mpfr_set_zero(v_, 1); }
  MpfrBits(double d) { mpfr_init2(v_, Bits), mpfr_set_d(v_, d, MPFR_RNDN); }  // NOLINT: implicit, like a double
  MpfrBits(int i) { mpfr_init2(v_, Bits), mpfr_set_si(v_, i, MPFR_RNDN); }     // NOLINT
  MpfrBits(const MpfrBits& o) { mpfr_init2(v_, Bits), mpfr_set(v_, o.v_, MPFR_RNDN); }
  MpfrBits& operator=(const MpfrBits& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~MpfrBits() { mpfr_clear(v_); }
  explicit operator double() const { return mpfr_get_d(v_, MPFR_RNDN); }

  friend MpfrBits operator+(const MpfrBits& a, const MpfrBits& b) { return op(mpfr_add, a, b); }
  friend MpfrBits operator-(const MpfrBits& a, const MpfrBits& b) { return op(mpfr_sub, a, b); }
  friend MpfrBits operator*(const MpfrBits& a, const MpfrBits& b) { return op(mpfr_mul, a, b); }
  friend MpfrBits operator/(const MpfrBits& a, const MpfrBits& b) { return op(mpfr_div, a, b); }
  friend MpfrBits operator-(const MpfrBits& a) {
    MpfrBits r;
    mpfr_neg(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  friend MpfrBits sqrt(const MpfrBits& a) {
    MpfrBits r;
    mpfr_sqrt(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  friend bool operator<(const MpfrBits& a, const MpfrBits& b) { return mpfr_less_p(a.v_, b.v_) != 0; }
  friend bool operator>(const MpfrBits& a, const MpfrBits& b) { return mpfr_greater_p(a.v_, b.v_) != 0; }
  friend bool operator<=(const MpfrBits& a, const MpfrBits& b) { return mpfr_lessequal_p(a.v_, b.v_) != 0; }
  friend bool operator>=(const MpfrBits& a, const MpfrBits& b) { return mpfr_greaterequal_p(a.v_, b.v_) != 0; }
  friend bool operator==(const MpfrBits& a, const MpfrBits& b) { return mpfr_equal_p(a.v_, b.v_) != 0; }
  friend bool operator!=(const MpfrBits& a, const MpfrBits& b) { return mpfr_equal_p(a.v_, b.v_) == 0; }

 private:
  template <class F>
  static MpfrBits op(F f, const MpfrBits& a, const MpfrBits& b) {
    MpfrBits r;
    f(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  mpfr_t v_;
};

}  // namespace fcv
