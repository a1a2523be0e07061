// algo/nsc_filter_algorithm.hpp — seed 000 (Niparnan, Sudsang & Chongstitvatana, "Positive span of force and torque
// components in three dimensional four finger force closure grasps"), §3.1, §3.2, §4 (4.1–4.3), §5 (5.1, 5.1.1–5.1.3,
// 5.2, 5.2.1–5.2.3): the necessary condition "nsc-filter", one function per section, templated on the scalar T.
//
// Contract (the paper's claim): necessary condition — a grasp it rejects is not force closure. The Faithful variant
// is the paper as written; exact evaluation (T = CORE::Expr) shows where the claim fails (its soundness violations
// are the paper's, not rounding). The Corrected variant (same code, `Ctx::corrected`) makes the claim true.
//
// The five tests of §3.1, in the paper's order, with early exit (the first failing test rejects):
//   test 0: the force cones F_1..F_4 positively span R³ (§4: 4.1 on (1,2), 4.2 on (1,2;3), 4.3 on (1,2,3;4));
//   test j = 1..4: origin at contact j; the torque sets of the other three contacts, positions p_i − p_j, in
//   increasing index order, positively span R³ (§5, §5.1).
//
// Arithmetic. T is double, long double, boost::multiprecision MPFR (et_off) or CORE::Expr, so only + − × ÷, sqrt
// (unqualified, `using std::sqrt`) and comparisons appear — no trigonometry. θ = atan μ (the paper's §4 writes
// "θ = tan(μ)", a slip: §2 defines the half angle by θ = tan⁻¹ μ): cos θ = 1/√(1+μ²), sin θ = μ/√(1+μ²),
// cos 2θ = (1−μ²)/(1+μ²), sin 2θ = 2μ/(1+μ²). Angles are compared through cosines (angle(a,b) < α ⇔ a·b > cos α for
// unit a, b, α ≤ π). Normals are normalised, n̂ = n/|n| (the files' normals are unit only to within rounding).
// Every comparison is the sign of one T value (Sign<T>, exact for CORE::Expr), so the branch taken is decided in T.
// No division by zero and no square root of a negative number can happen for any input in any T: every divisor and
// radicand is guarded by a comparison in T just before it is used.
// Exact evaluation cost. CORE::Expr decides a sign its floating-point filter cannot by computing the exact sign of
// every sub-expression, so an exact zero anywhere (a structural one such as n̂1·(n̂2 − (n̂1·n̂2) n̂1) when n3 = n1, or
// a × a for a ray fan built twice) costs a root-bound proof over all the square roots below it — seconds to minutes
// per grasp. The code therefore (i) shares one Axis between contacts with bit-identical normals and builds a ray fan's
// two boundary torques once, (ii) lets Sign<T>::identical and cross() return a × a = 0 without arithmetic, and
// (iii) decides conjunctions of strict signs (all_positive) and "v = 0" by the terms whose sign the filter already
// knows first. None of this changes a single decision in any T (same values, same conjunctions); in double and MPFR
// the decisions and the order of evaluation are exactly those of the plain code. On the corpus: Faithful exact
// ~1.5 ms per grasp, Corrected exact ~20 µs (one square root per fan, C4).
//
// READINGS (Faithful) — where the paper is silent or its construction undefined, one behaviour for every T:
//  R1 §4.1 "the angle between n_1 and −n_2 is smaller than 2θ": −n̂1·n̂2 > cos 2θ (strict).
//  R2 §4.2 r_i "lying in P, perpendicular to n_i, pointing toward the other normal": r_1 = n̂2 − (n̂1·n̂2) n̂1,
//     r_2 = n̂1 − (n̂1·n̂2) n̂2; the rotations t_1a, t_1b = n_1 rotated about r̂_1 by −2θ, +2θ (t_2a, t_2b likewise) are
//     Rodrigues' formula v cos φ + (k̂ × v) sin φ + k̂ (k̂·v)(1 − cos φ) with k̂ = r/|r| (right-hand rule). With it
//     r_1, r_2, t_2b × t_1a (upper) and t_1b × t_2a (lower) are all inward normals, and "−n_3 lies inside the
//     pyramid" is four strict dot products > 0. Parallel axes, reading (a): when n_1 × n_2 = 0 (raw normals, exact in
//     T; contacts on one face of a cube) or |r_1|² or |r_2|² is not > 0 in T, P and r_i are undefined and the pyramid
//     is skipped; the checks "inside F'_1 / F'_2" remain (they cover n_1 = n_2). The left and right planes are tested
//     with r_1, r_2 as the paper names them (the unit k̂ = r/|r| is only the rotation axis).
//  R3 §4.3 axes pyramid: order (n1, n2, n3) when (n1 × n2)·n3 > 0, otherwise (n2, n1, n3) (the paper names only the
//     two orders; when the product is 0 it is silent: we take the "otherwise"); facet normals are the cyclic cross
//     products; inside = three strict dot products > 0. The same routine decides "four vectors positively span R³"
//     by Prop. 3.2 (−v4 inside the pyramid of v1, v2, v3), as §5.1 prescribes for two fans.
//  R4 §5 torque set, reading (b): Π = {x : x·n̂ = p·n̂}, B = (p·n̂) n̂, A = p (the line through p meets Π at p),
//     r = tan θ (p·n̂) = μ (p·n̂), computed as written also when p·n̂ < 0 (origin at another contact of a convex object,
//     inward normals): r < 0 and the tangent points lie on Π ∩ (−F_i), so the fan is −T_i. That is consistent for
//     all contacts of a convex object (every fan negated) and inconsistent on a non-convex one; not fixed here.
//     f_a, f_b = B + r cos φ û ± r sin φ v̂, û = AB/|AB|, v̂ = n̂ × û; boundary torques p × f_a, p × f_b.
//     "Plane" exactly when p ∈ int(F_i): p·n̂ > |p| cos θ (the only case the paper tests).
//  R5 §5 reading (c): |AB| = 0 ⇒ û := 0 (the direction is undefined), cos φ := 1, sin φ := 0, so f_a = f_b = B.
//     p·n̂ = 0 gives r = 0, B = 0: f_a = f_b = 0 and both boundary torques are 0 (a degenerate zero fan). Whenever
//     sin φ = 0 or r = 0 the single force f_a = f_b gives one boundary torque used twice (a ray or zero fan).
//  R6 §5 reading (d): cos φ = r/|AB| is used only when |r| < |AB|; otherwise (A on or inside the circle, e.g.
//     −p ∈ int(F_i), which the paper does not test) it is clamped to ±1 (the sign of r, 1 for r = 0), sin φ = 0:
//     a ray fan. sin φ = √(1 − cos²φ).
//  R7 §5.1 "the plane containing T_i" is P_i, normal p_i (the relative position), everywhere: sides of P_i are signs
//     of dot products with p_i; "T1 and T2 lie on the same plane" (5.1.2) is p_1 × p_2 = 0 in T.
//  R8 §5.1 a plane among the sets: the first plane (in order) is "this plane"; the paper covers "the other two are
//     fans" (their four boundary dots with n_t take both strict signs) and "the other sets are planes" (a normal not
//     parallel to n_t); the mixed case (a plane and a fan) is decided by the same rule: pass iff the other sets have
//     vectors strictly on both sides (a non-parallel plane has both sides; a fan its boundary signs).
//  R9 §5.1 "two fans positively span": Prop. 3.2 with −b2 against the pyramid of (a1, b1, a2) by R3.
//  R10 "v lies (strictly) inside a fan": the paper's only test is §5.1.3's — v × l and v × r are non-zero, on one line
//     and opposite. It is used wherever the paper says inside/strictly inside a fan (5.1.1, 5.1.2, 5.1.3 case 3). It
//     also accepts v in ri of the opposite fan (it is a line test).
//  R11 §5.1.1: T1 against P2 first, then T2 against P1; "exactly one boundary vector on the plane" is exactly one
//     dot product with p_k equal to 0 in T; the half space is the side of P_k holding the other boundary vector;
//     T3 "lies outside" when a boundary vector has a strictly negative dot with that side's normal.
//  R12 §5.1.2 plane detection "one fan has its negative boundary vectors lie inside the other fan, and vice versa":
//     (−a1 or −b1 inside T2) and (−a2 or −b2 inside T1), by R10. The boundary vectors of the fan Ψ(T1 ∪ T2) (the paper
//     does not say how to find them) are the two extremes of the four about p_1: u with every other vector
//     counter-clockwise within [0°, 180°), v likewise clockwise, and u → v less than 180° (zero vectors ignored).
//     If the detection says "fan" but no such pair exists, the four vectors span at least a half plane and the
//     plane test is used (the only other case the paper names).
//  R13 §5.1.3 "the middle vector of ri(−T3)": −(t3a + t3b), unnormalised. Case 2 "B_i and T3 positively span R³" by
//     R9 with (v_i, v_{i+1}, t3a; −t3b). Case 3: "different sides of the plane through −T3" by p_3 (R7), strict.
//  R14 §5.2 exactly as printed, including 5.2.1's rule "when t1q = t2q = +1, k = 1 and l = 2, otherwise k = 2, l = 1;
//     when t1p = t2p = +1, m = 1 and n = 2, otherwise m = 2, n = 1". That rule orients the sequence clockwise when the
//     signs of t^p and t^q differ (two "parallel" fans, Fig. 11a read with both segments left to right), and then
//     every facet normal points outward: kept as printed in Faithful (a finding), fixed in Corrected (C7).
//     5.2.2: (m, n) = (1, 2) when t1p = −1 or t2p = +1, else (2, 1). 5.2.3: as printed, with t = 0 as the fallback;
//     t1p = t2p = 0 (both q on P's plane) takes the "negative side" branch (the paper names only ±1).
//  R15 Branch strings name the sub-case that decided: "4.1", "4.2-inside-F1", "4.2-inside-F2", "4.2-pyramid",
//     "4.3-pair12", "4.3-pair23", "4.3-pair31", "4.3-axes", "4.3-none" (test 0 rejected), "5.1-plane",
//     "5.1-two-fans", "5.1.1", "5.1.2-plane", "5.1.2-fan", "5.1.3-case1".."5.1.3-case3", "5.1.3-none"; Corrected adds
//     "4-wide", "4.2-overlap", "5.1-degenerate", "5.1.3-generic". A rejected torque test names the section whose
//     check failed (e.g. "5.1-plane", "5.1.2-fan", "5.1.3-none").
//  R16 A zero normal (not possible from a file) normalises to 0 (every strict test with it fails); Corrected gives
//     such a contact the zero torque set.
//
// WHAT EXACT EVALUATION SHOWS (tests/test_nsc_filter.cpp, 2000 random grasps of each corpus/3d object, μ = tan 10°,
// oracle `complete`: 1691 FC, 10309 not FC): the Faithful filter rejects 1317 of the 1691 FC grasps, in double and
// exactly alike (0 double/exact disagreements): 5 at test 0 (C2's sliver), 1312 at a torque test, all in 5.1.3
// ("5.1.3-none"). First cause per grasp: −p ∈ int(F_i) taken as a fan (R6, reading (d)) 869, p·n̂ = 0 zero fans
// (R5) 200, fans of F_i and −F_i mixed (R4, non-convex or rounding-tilted faces) 16, the printed 5.2.1 rule (R14)
// 227 (the Faithful code with only C7 rejects 1088). The Corrected filter rejects none (exactly: asserted), passes
// exactly the grasps the ideal condition of §3.1 passes, and has specificity 0.9955 (Faithful, which is unsound,
// 0.9963).
//
// CORRECTIONS (Corrected) — each with the paper's sentence it replaces; all ties go to the superset so the filter
// stays sound; degenerate configurations the paper's case analysis does not cover are decided by the definition.
//  C1 §4 "the half angle ... θ = tan(μ)": μ ≥ 1 makes 2θ ≥ 90°, F'_i is no longer a convex cone and the §4.2
//     construction does not apply; test 0 passes ("4-wide") when 4.1 does not decide (sound, not specific).
//  C2 §4.2 "we consider a four sided pyramid which is a super set of the in-between area": it is not. The planes
//     through t_2b, t_1a and t_1b, t_2a are not tangent to F'_1 and F'_2 (the double tangents do not touch the caps at
//     the points ±90° from the arc n1–n2 unless n1 = n2), so a sliver of int Ψ(F'1 ∪ F'2) between the caps lies outside
//     the pyramid. Corrected: the true tangent planes, inward normals M± = sin2θ √(1−c) (n̂1+n̂2) ± √D (n̂1 × n̂2)
//     with c = n̂1·n̂2, D = c + cos 4θ, and the chords through the true tangent points, normals
//     L1 = (1−sin²2θ) n̂2 − (c − sin²2θ) n̂1 (L2 likewise); then int Ψ(F'1 ∪ F'2) = int F'1 ∪ int F'2 ∪ int pyramid
//     exactly. When D < 0, F'1 and −F'2 overlap and Ψ(F'1 ∪ F'2) = R³: pass ("4.2-overlap"); D = 0: the open half
//     space (n̂1 + n̂2)·x > 0. (The reduction "−n_3 ∈ int Ψ(F'1 ∪ F'2)" itself is a superset of
//     int(−F_3) ∩ int Ψ(F_1 ∪ F_2) ≠ ∅ — the paper says "the same"; it is only implied — so it stays.)
//  C3 §4.3 "inside the pyramid defined by the axes of the three cones": coplanar axes ((n1 × n2)·n3 = 0) have no
//     interior; the test is skipped (R3's "otherwise" order can accept a whole half space then). The union of the
//     three pair tests and the axes pyramid covers the θ-neighbourhood of Ψ(F1 ∪ F2 ∪ F3) whenever that cone is
//     pointed (gnomonic projection: conv(E1 ∪ E2 ∪ E3) ⊆ ∪ conv(Ei ∪ Ej) ∪ triangle(e1, e2, e3)); it is not pointed
//     only when F1, F2, F3 already span R³, which the exact C2 test has accepted at 4.2.
//  C4 §5 "Π ... at the distance p_i·n_i": the fan is oriented by forces of F_i itself. With Π at x·n̂ = 1, A = p/(p·n̂)
//     (for p·n̂ < 0 still the line through the origin and p), B = n̂, r = μ, and for p·n̂ = 0 the tangent generators
//     n̂ ± μ (n̂ × p̂); cleared of denominators (a positive factor) both are, with the raw normal n and e = |n × p|² −
//     μ²(p·n)²:  τ± = −e (n × p) ± μ √(|n|² e) (|p|² n − (p·n) p)   (p·n = 0: p × n̂ ± μ|p| n̂ up to a positive factor).
//     One square root of a rational number per fan, no division.
//  C5 §5 "When p_i is in int(F_i), T_i covers the entire plane P_i": the plane case is whenever the LINE through p
//     meets int(F_i) (p or −p inside): μ²(p·n)² > |n × p|²; the tie (p on ∂F_i or −p on ∂F_i: a half plane) is taken
//     as the plane (superset). p = 0 (coincident contacts) gives the zero set.
//  C6 §5.1.1 / 5.1.3 / R10: "inside a fan" is the relative interior with the side checked ((l × v)·(l × r) > 0 and
//     (v × r)·(l × r) > 0, v coplanar), not the line test.
//  C7 §5.2.1 rule (R14): k, l follow t^p (q's side of P), m, n follow t^q: (p1, p2) when t1p = t2p = +1, else
//     (p2, p1); (q1, q2) when t1q = t2q = +1, else (q2, q1). Then every facet normal v_i × v_{i+1} points inward.
//  C8 §5.1.2 "It is a plane when ... checking whether one fan has its negative boundary vectors lie inside the other
//     fan, and vice versa": misses planes (e.g. T1 = [0°,170°], T2 = [200°,340°]: the negatives of T2 lie in T1 but not
//     those of T1 in T2). Corrected: Ψ(T1 ∪ T2) is a plane exactly when the four vectors have no extreme pair less
//     than 180° apart (R12's extremes); the half-plane tie counts as a plane (superset).
//  C9 §5.1 "Since T1 and T2 are fans, their positive span can only be a half space, a larger fan, a plane, or a
//     pyramid": also a wedge (a1 = −a2), and "pyramids" whose §5.2 hull has t = 0 (three boundary torques coplanar:
//     5.2.2/5.2.3's zero rules may keep a redundant vector on a facet). With a degenerate fan (a × b = 0: μ = 0 or
//     coincident contacts) or any t = 0, the three sets are decided by the definition: their generators (fan: a, b;
//     plane: ±u, ±w spanning it) positively span R³ iff some g_i × g_j ≠ 0 and no h = ±(g_i × g_j) ≠ 0 has g·h ≥ 0
//     for every g (an extreme ray of a non-zero dual cone is such an h) ("5.1-degenerate", "5.1.3-generic"). With
//     all t ≠ 0 and proper fans, Ψ(T1 ∪ T2) is a pointed pyramid, S is its hull (C7), and cases 1–3 (C6, strict
//     sides) are exactly "−T3 meets int 𝒯" (Lemma 5.1).
//  C10 §4.3 (R3) applied to four vectors (R9, §5.1.3 case 2): coplanar (v1, v2, v3) cannot span with v4: false.
//
// Precondition: q holds four distinct valid indices of cs (not checked). Thread-safe (no static state).
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

#include "algo/nsc_filter.hpp"
#include "model/contacts.hpp"
#include "model/quad.hpp"

namespace fcv::flt::nsc {

template <class T>
struct V3 {
  T x, y, z;
};

template <class T>
inline V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return V3<T>{T(a.x + b.x), T(a.y + b.y), T(a.z + b.z)};
}
template <class T>
inline V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return V3<T>{T(a.x - b.x), T(a.y - b.y), T(a.z - b.z)};
}
template <class T>
inline V3<T> operator-(const V3<T>& a) {
  return V3<T>{T(-a.x), T(-a.y), T(-a.z)};
}
template <class T>
inline V3<T> operator*(const V3<T>& a, const T& s) {
  return V3<T>{T(a.x * s), T(a.y * s), T(a.z * s)};
}
template <class T>
inline V3<T> operator/(const V3<T>& a, const T& s) {
  return V3<T>{T(a.x / s), T(a.y / s), T(a.z / s)};
}
template <class T>
inline T dot(const V3<T>& a, const V3<T>& b) {
  T s = a.x * b.x + a.y * b.y + a.z * b.z;
  return s;
}
template <class T>
struct Sign;
template <class T>
inline V3<T> cross(const V3<T>& a, const V3<T>& b) {
  if (Sign<T>::identical(a.x, b.x) && Sign<T>::identical(a.y, b.y) && Sign<T>::identical(a.z, b.z))
    return V3<T>{T(0), T(0), T(0)};  // a × a = 0 (what the products give in every T)
  T x = a.y * b.z - a.z * b.y;
  T y = a.z * b.x - a.x * b.z;
  T z = a.x * b.y - a.y * b.x;
  return V3<T>{x, y, z};
}
template <class T>
inline V3<T> zero3() {
  return V3<T>{T(0), T(0), T(0)};
}
template <class T>
inline V3<T> from(const std::array<double, 3>& a) {
  return V3<T>{T(a[0]), T(a[1]), T(a[2])};
}

// The sign of a T value; specialised for CORE::Expr in exact/nsc_filter_exact.cpp.
//   of(x)          the exact sign in T;
//   quick(x, s)    true when the sign is known without further work (always in double/MPFR; for CORE::Expr when its
//                  floating-point filter decides it), with the sign in s;
//   identical(a,b) a and b are known to be the same value without computing (CORE::Expr: the same node).
// quick and identical only let the code skip work whose result is already determined: every decision is the same as
// with `of` alone, in every T (CORE::Expr would otherwise prove structural zeros, e.g. n̂1·(n̂2 − (n̂1·n̂2) n̂1) = 0,
// at great cost when a conjunction is already decided by another term).
template <class T>
struct Sign {
  static int of(const T& x) { return (T(0) < x) - (x < T(0)); }
  static bool quick(const T& x, int& s) {
    s = of(x);
    return true;
  }
  static bool identical(const T&, const T&) { return false; }
};

// Run context: the variant and the number of comparisons that came out exactly 0 (ties).
struct Ctx {
  bool corrected = false;
  bool fix_521 = false;  // test knob: Faithful with only C7 applied (to attribute R14's share of its violations)
  int ties = 0;
};

template <class T>
inline int sgn(Ctx& c, const T& x) {
  const int s = Sign<T>::of(x);
  if (s == 0) ++c.ties;
  return s;
}
// For values that are 0 by construction in exact arithmetic (not a degeneracy of the input).
template <class T>
inline int sgn_quiet(const T& x) {
  return Sign<T>::of(x);
}
// "v = 0": a tie only when the answer is yes (a zero component alone decides nothing). Components whose sign is
// known cheaply are looked at first.
template <class T>
inline bool is_zero(Ctx& c, const V3<T>& v) {
  const T* comp[3] = {&v.x, &v.y, &v.z};
  bool known[3];
  for (int i = 0; i < 3; ++i) {
    int s = 0;
    known[i] = Sign<T>::quick(*comp[i], s);
    if (known[i] && s != 0) return false;
  }
  for (int i = 0; i < 3; ++i)
    if (!known[i] && sgn_quiet(*comp[i]) != 0) return false;
  ++c.ties;
  return true;
}

// All values strictly positive (a conjunction of strict signs), values with cheaply known signs first.
template <class T, int N>
inline bool all_positive(Ctx& c, const T (&v)[N]) {
  bool known[N];
  for (int i = 0; i < N; ++i) {
    int s = 0;
    known[i] = Sign<T>::quick(v[i], s);
    if (known[i] && s <= 0) {
      if (s == 0) ++c.ties;
      return false;
    }
  }
  for (int i = 0; i < N; ++i)
    if (!known[i] && sgn(c, v[i]) <= 0) return false;
  return true;
}

template <class T>
inline bool identical3(const V3<T>& a, const V3<T>& b) {
  return Sign<T>::identical(a.x, b.x) && Sign<T>::identical(a.y, b.y) && Sign<T>::identical(a.z, b.z);
}

// θ = atan μ, through rational functions of μ (cos θ, sin θ through one square root).
template <class T>
struct Friction {
  T mu, mu2, cos_t, sin_t, cos2t, sin2t, cos4t;
};
template <class T>
inline Friction<T> friction(double mu_d) {
  using std::sqrt;
  Friction<T> f;
  f.mu = T(mu_d);
  f.mu2 = f.mu * f.mu;
  const T one(1);
  const T opm = one + f.mu2;  // ≥ 1
  const T s = sqrt(opm);
  f.cos_t = one / s;
  f.sin_t = f.mu / s;
  f.cos2t = (one - f.mu2) / opm;
  f.sin2t = (f.mu + f.mu) / opm;
  f.cos4t = T(2) * f.cos2t * f.cos2t - one;
  return f;
}

// A contact's axis: the normal as given and normalised (R16: zero stays zero).
template <class T>
struct Axis {
  V3<T> raw, unit;
};
template <class T>
inline Axis<T> axis(const V3<T>& n) {
  using std::sqrt;
  const T nn = dot(n, n);
  if (sgn_quiet(nn) > 0) {
    const T l = sqrt(nn);
    return Axis<T>{n, n / l};
  }
  return Axis<T>{n, zero3<T>()};
}

struct Step {
  bool pass;
  const char* branch;
};

// ---------------------------------------------------------------------------------------------------------------------
// §4.3's pyramid of three vectors (R3, C10): x strictly inside the cone of a, b, d, facet normals the ordered
// pairwise cross products, order (a, b, d) or (b, a, d) by the sign of (a × b)·d.
template <class T>
inline bool in_pyramid_of_three(Ctx& c, const V3<T>& x, const V3<T>& a, const V3<T>& b, const V3<T>& d) {
  const int s = sgn(c, dot(cross(a, b), d));
  if (s == 0 && c.corrected) return false;  // C10: a flat pyramid has no interior
  const V3<T>& u = s > 0 ? a : b;
  const V3<T>& v = s > 0 ? b : a;
  const T d3[3] = {dot(x, cross(u, v)), dot(x, cross(v, d)), dot(x, cross(d, u))};
  return all_positive(c, d3);
}

// Prop. 3.2: four vectors positively span R³ iff −v4 lies in the interior of the pyramid of v1, v2, v3 (R9).
template <class T>
inline bool four_vectors_span(Ctx& c, const V3<T>& v1, const V3<T>& v2, const V3<T>& v3, const V3<T>& v4) {
  return in_pyramid_of_three(c, -v4, v1, v2, v3);
}

// ---------------------------------------------------------------------------------------------------------------------
// §4.1 Two force cones: they positively span R³ iff the angle between n1 and −n2 is smaller than 2θ (R1).
template <class T>
inline Step force_two_cones(Ctx& c, const Friction<T>& f, const Axis<T>& a1, const Axis<T>& a2) {
  return Step{sgn(c, T(-dot(a1.unit, a2.unit) - f.cos2t)) > 0, "4.1"};
}

// Rodrigues: v rotated about the unit axis k by the angle with cosine co and sine si.
template <class T>
inline V3<T> rotate(const V3<T>& v, const V3<T>& k, const T& co, const T& si) {
  const T one(1);
  return v * co + cross(k, v) * si + k * T(dot(k, v) * (one - co));
}

// §4.2's four-sided pyramid between F'1 and F'2, as printed (R2).
template <class T>
inline bool pyramid_between_paper(Ctx& c, const Friction<T>& f, const Axis<T>& a1, const Axis<T>& a2,
                                  const V3<T>& x) {
  using std::sqrt;
  if (is_zero(c, cross(a1.raw, a2.raw))) return false;  // (a): parallel axes, P undefined
  const V3<T>& n1 = a1.unit;
  const V3<T>& n2 = a2.unit;
  const T c12 = dot(n1, n2);
  const V3<T> r1 = n2 - n1 * c12;  // in P, ⊥ n1, toward n2
  const V3<T> r2 = n1 - n2 * c12;
  const T l1 = dot(r1, r1), l2 = dot(r2, r2);
  if (sgn(c, l1) <= 0 || sgn(c, l2) <= 0) return false;  // (a) as computed in T
  const V3<T> k1 = r1 / T(sqrt(l1));
  const V3<T> k2 = r2 / T(sqrt(l2));
  const T ms = -f.sin2t;
  const V3<T> t1a = rotate(n1, k1, f.cos2t, ms), t1b = rotate(n1, k1, f.cos2t, f.sin2t);
  const V3<T> t2a = rotate(n2, k2, f.cos2t, ms), t2b = rotate(n2, k2, f.cos2t, f.sin2t);
  const V3<T> upper = cross(t2b, t1a), lower = cross(t1b, t2a);
  // "r1 and r2 are the normal vectors of the left and the right plane": the tests use r1, r2 themselves (k1, k2 are
  // only the rotation axes).
  const T d4[4] = {dot(x, r1), dot(x, r2), dot(x, upper), dot(x, lower)};
  return all_positive(c, d4);
}

// C2: the pyramid bounded by the true double tangent planes of F'1, F'2 and the chords through the tangent points.
// Returns the branch through `why` when Ψ(F'1 ∪ F'2) is R³ or a half space.
template <class T>
inline bool pyramid_between_corrected(Ctx& c, const Friction<T>& f, const Axis<T>& a1, const Axis<T>& a2,
                                      const V3<T>& x, const char*& why) {
  using std::sqrt;
  const V3<T>& n1 = a1.unit;
  const V3<T>& n2 = a2.unit;
  const T one(1);
  const T c12 = dot(n1, n2);
  const T D = c12 + f.cos4t;
  const int sd = sgn(c, D);
  if (sd < 0) {  // F'1 and −F'2 overlap: Ψ(F'1 ∪ F'2) = R³
    why = "4.2-overlap";
    return true;
  }
  if (is_zero(c, cross(a1.raw, a2.raw))) return false;  // n1 = n2: Ψ = F'1, decided by the cone checks
  const T omc = one - c12;
  if (sgn(c, omc) <= 0) return false;  // parallel as computed in T
  if (sd == 0) {  // touching: Ψ lies in the closed half space (n̂1 + n̂2)·x ≥ 0; take its interior (superset)
    why = "4.2-overlap";
    return sgn(c, dot(x, n1 + n2)) > 0;
  }
  const V3<T> w = cross(n1, n2);
  const V3<T> A = (n1 + n2) * T(f.sin2t * sqrt(omc));
  const V3<T> B = w * T(sqrt(D));
  const V3<T> mp = A + B, mm = A - B;
  const T s2 = f.sin2t * f.sin2t;
  const T ks = one - s2, kc = c12 - s2;
  const V3<T> L1 = n2 * ks - n1 * kc, L2 = n1 * ks - n2 * kc;
  why = "4.2-pyramid";
  const T d4[4] = {dot(x, mp), dot(x, mm), dot(x, L1), dot(x, L2)};
  return all_positive(c, d4);
}

// §4.2 Three force cones: −n3 (here x) in int Ψ(F'1 ∪ F'2): inside F'1, inside F'2, or inside the pyramid between.
template <class T>
inline Step force_three_cones(Ctx& c, const Friction<T>& f, const Axis<T>& a1, const Axis<T>& a2, const V3<T>& x) {
  if (sgn(c, T(dot(x, a1.unit) - f.cos2t)) > 0) return Step{true, "4.2-inside-F1"};
  if (sgn(c, T(dot(x, a2.unit) - f.cos2t)) > 0) return Step{true, "4.2-inside-F2"};
  if (!c.corrected) return Step{pyramid_between_paper(c, f, a1, a2, x), "4.2-pyramid"};
  const char* why = "4.2-pyramid";
  const bool in = pyramid_between_corrected(c, f, a1, a2, x, why);
  return Step{in, why};
}

// §4.3 Four force cones: −n4 (here x) in int Ψ(F'1 ∪ F'2 ∪ F'3): one of the three pair regions (§4.2's method) or the
// pyramid of the axes (R3, C3).
template <class T>
inline Step force_four_cones(Ctx& c, const Friction<T>& f, const Axis<T>& a1, const Axis<T>& a2, const Axis<T>& a3,
                             const V3<T>& x) {
  if (force_three_cones(c, f, a1, a2, x).pass) return Step{true, "4.3-pair12"};
  if (force_three_cones(c, f, a2, a3, x).pass) return Step{true, "4.3-pair23"};
  if (force_three_cones(c, f, a3, a1, x).pass) return Step{true, "4.3-pair31"};
  if (in_pyramid_of_three(c, x, a1.unit, a2.unit, a3.unit)) return Step{true, "4.3-axes"};
  return Step{false, "4.3-none"};
}

// Test 0 (§4): F1..F4 positively span R³.
template <class T>
inline Step force_test(Ctx& c, const Friction<T>& f, const std::array<Axis<T>, 4>& a) {
  Step s = force_two_cones(c, f, a[0], a[1]);
  if (s.pass) return s;
  if (c.corrected && sgn(c, f.cos2t) <= 0) return Step{true, "4-wide"};  // C1: μ ≥ 1
  s = force_three_cones(c, f, a[0], a[1], -a[2].unit);
  if (s.pass) return s;
  return force_four_cones(c, f, a[0], a[1], a[2], -a[3].unit);
}

// ---------------------------------------------------------------------------------------------------------------------
// §5 A torque set: a fan (the positive span of boundary torques a, b) or the plane P (normal pn = the position).
template <class T>
struct TorqueSet {
  bool plane;
  V3<T> a, b;  // fan boundaries (unused for a plane)
  V3<T> pn;    // the normal of P_i: the position of the contact relative to the origin
};

// §5 as printed (R4–R6): p relative to the origin, nh the unit normal.
template <class T>
inline TorqueSet<T> torque_set_paper(Ctx& c, const Friction<T>& f, const V3<T>& p, const V3<T>& nh) {
  using std::sqrt;
  const T pn = dot(p, nh);
  const T plen = sqrt(T(dot(p, p)));
  if (sgn(c, T(pn - plen * f.cos_t)) > 0) return TorqueSet<T>{true, zero3<T>(), zero3<T>(), p};  // p ∈ int(F_i)
  const T r = f.mu * pn;       // radius of Π ∩ F_i (negative when p·n̂ < 0: reading (b))
  const V3<T> B = nh * pn;     // where the line through n_i meets Π
  const V3<T> AB = p - B;      // A = p
  const T d2 = dot(AB, AB);
  V3<T> u = zero3<T>();
  T cphi(1), sphi(0);
  bool ray_or_zero = true;
  if (sgn(c, d2) > 0) {
    const T d = sqrt(d2);
    u = AB / d;
    const int sr = sgn(c, r);
    if (sr == 0) {  // (c) p·n̂ = 0: r = 0, B = 0, f_a = f_b = 0 (r sin φ = 0 whatever φ)
      cphi = T(0);
    } else if (sgn(c, T(d - r)) > 0 && sgn(c, T(d + r)) > 0) {  // |r| < |AB|: φ = arccos(r/|AB|) defined
      cphi = r / d;
      sphi = sqrt(T(T(1) - cphi * cphi));
      ray_or_zero = false;
    } else if (sr < 0) {  // (d): clamp
      cphi = T(-1);
    }
  }  // |AB| = 0: (c), û = 0
  const V3<T> v = cross(nh, u);
  const V3<T> mid = B + u * T(r * cphi);
  if (!ray_or_zero) {
    const V3<T> side = v * T(r * sphi);
    return TorqueSet<T>{false, cross(p, mid + side), cross(p, mid - side), p};
  }
  const V3<T> t = cross(p, mid);  // sin φ = 0: f_a = f_b (the same value in every T, computed once)
  return TorqueSet<T>{false, t, t, p};
}

// C4, C5: the torque set of F_i itself, raw normal n, division-free.
template <class T>
inline TorqueSet<T> torque_set_corrected(Ctx& c, const Friction<T>& f, const V3<T>& p, const V3<T>& n) {
  using std::sqrt;
  const T pp = dot(p, p);
  if (sgn(c, pp) == 0 || sgn_quiet(dot(n, n)) == 0)  // coincident contacts (or a zero normal): {0}
    return TorqueSet<T>{false, zero3<T>(), zero3<T>(), p};
  const T a = dot(p, n);
  const V3<T> k = cross(n, p);
  const T e = dot(k, k) - f.mu2 * a * a;  // |n×p|² − μ²(p·n)²
  if (sgn(c, e) <= 0) return TorqueSet<T>{true, zero3<T>(), zero3<T>(), p};  // the line through p meets F_i
  const T y = f.mu * sqrt(T(dot(n, n) * e));
  const V3<T> base = k * T(-e);
  const V3<T> m = n * pp - p * a;
  const V3<T> side = m * y;
  return TorqueSet<T>{false, base + side, base - side, p};
}

// ---------------------------------------------------------------------------------------------------------------------
// "v lies inside the fan (l, r)".
// R10 (paper, §5.1.3): v × l and v × r are non-zero, lie on one line and point in different directions.
template <class T>
inline bool inside_fan_paper(Ctx& c, const V3<T>& v, const V3<T>& l, const V3<T>& r) {
  const V3<T> c1 = cross(v, l);
  const V3<T> c2 = identical3(l, r) ? c1 : cross(v, r);
  if (is_zero(c, c1) || is_zero(c, c2)) return false;
  if (!is_zero(c, cross(c1, c2))) return false;
  return sgn(c, dot(c1, c2)) < 0;
}
// C6: the relative interior, side checked. `coplanar_known`: v is in the fan's plane by construction.
template <class T>
inline bool inside_fan_ri(Ctx& c, const V3<T>& v, const V3<T>& l, const V3<T>& r, bool coplanar_known = false) {
  const V3<T> N = cross(l, r);
  if (is_zero(c, N)) return false;  // not used on improper fans (C9 routes them away)
  if (!coplanar_known && sgn(c, dot(N, v)) != 0) return false;
  return sgn(c, dot(cross(l, v), N)) > 0 && sgn(c, dot(cross(v, r), N)) > 0;
}
template <class T>
inline bool inside_fan(Ctx& c, const V3<T>& v, const V3<T>& l, const V3<T>& r, bool coplanar_known = false) {
  return c.corrected ? inside_fan_ri(c, v, l, r, coplanar_known) : inside_fan_paper(c, v, l, r);
}

// C9: the generic test — the generators of the sets positively span R³.
template <class T>
inline bool sets_span_generic(Ctx& c, const TorqueSet<T>* s, int count) {
  V3<T> g[12];
  int ng = 0;
  for (int i = 0; i < count; ++i) {
    if (!s[i].plane) {
      g[ng++] = s[i].a;
      g[ng++] = s[i].b;
      continue;
    }
    const V3<T>& p = s[i].pn;
    const V3<T> axes[3] = {V3<T>{T(1), T(0), T(0)}, V3<T>{T(0), T(1), T(0)}, V3<T>{T(0), T(0), T(1)}};
    V3<T> u = zero3<T>();
    for (const auto& e : axes) {
      u = cross(p, e);
      if (!is_zero(c, u)) break;
    }
    const V3<T> w = cross(p, u);
    g[ng++] = u;
    g[ng++] = -u;
    g[ng++] = w;
    g[ng++] = -w;
  }
  bool any = false;
  for (int i = 0; i < ng; ++i)
    for (int j = i + 1; j < ng; ++j) {
      const V3<T> h = cross(g[i], g[j]);
      if (is_zero(c, h)) continue;
      any = true;
      bool pos = true, neg = true;  // every g·h ≥ 0 / ≤ 0
      for (int k = 0; k < ng && (pos || neg); ++k) {
        if (k == i || k == j) continue;
        const int sk = sgn(c, dot(g[k], h));
        if (sk < 0) pos = false;
        if (sk > 0) neg = false;
      }
      if (pos || neg) return false;  // a closed half space holds them all
    }
  return any;
}

// §5.1 with a plane among the sets (R8).
template <class T>
inline Step plane_case(Ctx& c, const TorqueSet<T>* s, int ip) {
  const V3<T>& nt = s[ip].pn;
  bool pos = false, neg = false;
  for (int k = 0; k < 3; ++k) {
    if (k == ip) continue;
    if (s[k].plane) {
      if (!is_zero(c, cross(s[k].pn, nt))) pos = neg = true;
      continue;
    }
    for (const V3<T>* v : {&s[k].a, &s[k].b}) {
      const int sv = sgn(c, dot(*v, nt));
      pos = pos || sv > 0;
      neg = neg || sv < 0;
    }
  }
  return Step{pos && neg, "5.1-plane"};
}

// §5.1.1 The half space case. Returns false in `applies` when the configuration is not the half space.
template <class T>
inline Step half_space(Ctx& c, const TorqueSet<T>& t1, const TorqueSet<T>& t2, const TorqueSet<T>& t3,
                       bool& applies) {
  const TorqueSet<T>* pair[2][2] = {{&t1, &t2}, {&t2, &t1}};
  for (auto& xy : pair) {
    const TorqueSet<T>& X = *xy[0];
    const TorqueSet<T>& Y = *xy[1];
    const int sa = sgn(c, dot(X.a, Y.pn)), sb = sgn(c, dot(X.b, Y.pn));
    if ((sa == 0) == (sb == 0)) continue;  // not exactly one boundary vector on P_Y
    const V3<T>& on = sa == 0 ? X.a : X.b;
    const int soff = sa == 0 ? sb : sa;
    if (!inside_fan(c, -on, Y.a, Y.b, true)) continue;
    applies = true;
    const V3<T> N = soff > 0 ? Y.pn : -Y.pn;  // the half space holds the other boundary vector
    const bool out = sgn(c, dot(t3.a, N)) < 0 || sgn(c, dot(t3.b, N)) < 0;
    return Step{out, "5.1.1"};
  }
  applies = false;
  return Step{false, "5.1.1"};
}

// R12: the extreme pair (u, v) of the vectors w about N (every w within the fan from u to v, less than 180°).
template <class T>
inline bool fan_extremes(Ctx& c, const V3<T>* w, int nw, const V3<T>& N, V3<T>& u, V3<T>& v) {
  int idx[4], m = 0;
  for (int i = 0; i < nw; ++i)
    if (!is_zero(c, w[i])) idx[m++] = i;
  if (m == 0) {
    u = v = zero3<T>();
    return true;
  }
  auto ccw_within = [&](const V3<T>& from, const V3<T>& to) {  // to is counter-clockwise from `from` in [0°, 180°)
    const int s = sgn(c, dot(cross(from, to), N));
    return s > 0 || (s == 0 && sgn(c, dot(from, to)) > 0);
  };
  int is = -1, ie = -1;
  for (int a = 0; a < m && is < 0; ++a) {
    bool ok = true;
    for (int b = 0; b < m && ok; ++b)
      if (a != b) ok = ccw_within(w[idx[a]], w[idx[b]]);
    if (ok) is = idx[a];
  }
  for (int a = 0; a < m && ie < 0; ++a) {
    bool ok = true;
    for (int b = 0; b < m && ok; ++b)
      if (a != b) ok = ccw_within(w[idx[b]], w[idx[a]]);
    if (ok) ie = idx[a];
  }
  if (is < 0 || ie < 0) return false;
  u = w[is];
  v = w[ie];
  return is == ie || ccw_within(u, v);
}

// §5.1.2 The plane and fan cases (T1, T2 on one plane).
template <class T>
inline Step plane_and_fan(Ctx& c, const TorqueSet<T>& t1, const TorqueSet<T>& t2, const TorqueSet<T>& t3) {
  bool plane = false;
  if (!c.corrected)  // R12
    plane = (inside_fan(c, -t1.a, t2.a, t2.b) || inside_fan(c, -t1.b, t2.a, t2.b)) &&
            (inside_fan(c, -t2.a, t1.a, t1.b) || inside_fan(c, -t2.b, t1.a, t1.b));
  V3<T> u = zero3<T>(), v = zero3<T>();
  if (!plane) {
    const V3<T> w[4] = {t1.a, t1.b, t2.a, t2.b};
    plane = !fan_extremes(c, w, 4, t1.pn, u, v);  // C8 (Corrected: the only detection); R12 fallback (Faithful)
  }
  if (plane) return Step{sgn(c, dot(t3.a, t1.pn)) * sgn(c, dot(t3.b, t1.pn)) < 0, "5.1.2-plane"};
  return Step{four_vectors_span(c, u, v, t3.a, t3.b), "5.1.2-fan"};
}

// §5.2 The convex hull of four vectors: fans P = (p1, p2) and Q = (q1, q2) → the sequence S (3 or 4 vectors).
template <class T>
struct Hull4 {
  int count = 0;
  std::array<int, 4> idx{};  // into (p1, p2, q1, q2) = 0, 1, 2, 3
  const char* kase = "";     // "5.2.1", "5.2.2", "5.2.3"
  bool has_zero = false;     // some t is 0 (three of the four coplanar)
};
template <class T>
inline Hull4<T> hull_of_four(Ctx& c, const V3<T>& p1, const V3<T>& p2, const V3<T>& q1, const V3<T>& q2) {
  const V3<T> np = cross(p1, p2), nq = cross(q1, q2);
  const int tp1 = sgn(c, dot(np, q1)), tp2 = sgn(c, dot(np, q2));
  const int tq1 = sgn(c, dot(nq, p1)), tq2 = sgn(c, dot(nq, p2));
  Hull4<T> h;
  h.has_zero = tp1 == 0 || tp2 == 0 || tq1 == 0 || tq2 == 0;
  enum { P1, P2, Q1, Q2 };
  if (tp1 == tp2 && tq1 == tq2) {  // 5.2.1
    h.kase = "5.2.1";
    const bool fixed = c.corrected || c.fix_521;
    const bool pfirst = fixed ? tp1 == 1 : tq1 == 1;  // R14 as printed / C7
    const bool qfirst = fixed ? tq1 == 1 : tp1 == 1;
    h.count = 4;
    h.idx = {pfirst ? P1 : P2, pfirst ? P2 : P1, qfirst ? Q1 : Q2, qfirst ? Q2 : Q1};
  } else if (tp1 != tp2 && tq1 != tq2) {  // 5.2.2
    h.kase = "5.2.2";
    const bool m1 = tp1 == -1 || tp2 == 1;
    h.count = 4;
    h.idx = {P1, m1 ? Q1 : Q2, P2, m1 ? Q2 : Q1};
  } else if (tp1 == tp2) {  // 5.2.3, a q is discarded
    h.kase = "5.2.3";
    h.count = 3;
    if (tp1 == 1) {
      const int m = tq1 == -1 ? 1 : tq2 == -1 ? 2 : tq1 == 0 ? 1 : 2;
      h.idx = {P1, P2, m == 1 ? Q1 : Q2, 0};
    } else {
      const int m = tq1 == 1 ? 1 : tq2 == 1 ? 2 : tq1 == 0 ? 1 : 2;
      h.idx = {P2, P1, m == 1 ? Q1 : Q2, 0};
    }
  } else {  // 5.2.3 "the other case treated likewise", a p is discarded
    h.kase = "5.2.3";
    h.count = 3;
    if (tq1 == 1) {
      const int m = tp1 == -1 ? 1 : tp2 == -1 ? 2 : tp1 == 0 ? 1 : 2;
      h.idx = {Q1, Q2, m == 1 ? P1 : P2, 0};
    } else {
      const int m = tp1 == 1 ? 1 : tp2 == 1 ? 2 : tp1 == 0 ? 1 : 2;
      h.idx = {Q2, Q1, m == 1 ? P1 : P2, 0};
    }
  }
  return h;
}

// §5.1.3 The pyramid case: −T3 meets the interior of 𝒯 = Ψ(T1 ∪ T2), cases 1–3 (R13, C6, C9).
template <class T>
inline Step pyramid(Ctx& c, const TorqueSet<T>* s) {
  const TorqueSet<T>& t1 = s[0];
  const TorqueSet<T>& t2 = s[1];
  const TorqueSet<T>& t3 = s[2];
  const Hull4<T> h = hull_of_four(c, t1.a, t1.b, t2.a, t2.b);
  if (c.corrected && h.has_zero) return Step{sets_span_generic(c, s, 3), "5.1.3-generic"};
  const V3<T> all[4] = {t1.a, t1.b, t2.a, t2.b};
  const int L = h.count;
  V3<T> S[4];
  for (int i = 0; i < L; ++i) S[i] = all[h.idx[i]];
  const V3<T> m = -(t3.a + t3.b);
  T facet[4];  // case 1
  for (int i = 0; i < 4; ++i) facet[i] = i < L ? dot(m, cross(S[i], S[(i + 1) % L])) : T(1);
  if (all_positive(c, facet)) return Step{true, "5.1.3-case1"};
  for (int i = 0; i < L; ++i)  // case 2
    if (four_vectors_span(c, S[i], S[(i + 1) % L], t3.a, t3.b)) return Step{true, "5.1.3-case2"};
  const V3<T> ml = -t3.a;
  const V3<T> mr = identical3(t3.a, t3.b) ? ml : V3<T>(-t3.b);
  for (int i = 0; i < L; ++i) {  // case 3
    if (!inside_fan(c, S[i], ml, mr)) continue;
    const int sp = sgn(c, dot(S[(i + L - 1) % L], t3.pn)), sn = sgn(c, dot(S[(i + 1) % L], t3.pn));
    if (sp * sn < 0) return Step{true, "5.1.3-case3"};
  }
  return Step{false, "5.1.3-none"};
}

// §5.1 Three torque sets positively span R³.
template <class T>
inline Step torque_three_sets(Ctx& c, const TorqueSet<T>* s) {
  for (int i = 0; i < 3; ++i)
    if (s[i].plane) return plane_case(c, s, i);
  if (c.corrected)  // C9: degenerate fans
    for (int i = 0; i < 3; ++i)
      if (is_zero(c, cross(s[i].a, s[i].b))) return Step{sets_span_generic(c, s, 3), "5.1-degenerate"};
  if (four_vectors_span(c, s[0].a, s[0].b, s[1].a, s[1].b)) return Step{true, "5.1-two-fans"};
  bool applies = false;
  const Step hs = half_space(c, s[0], s[1], s[2], applies);
  if (applies) return hs;
  if (is_zero(c, cross(s[0].pn, s[1].pn))) return plane_and_fan(c, s[0], s[1], s[2]);
  return pyramid(c, s);
}

// ---------------------------------------------------------------------------------------------------------------------
// The four contacts in T. Contacts with bit-identical normals share one Axis (the same values in every T; for
// CORE::Expr the same expression nodes, so the structural zeros the algorithm meets on polyhedra — e.g. n̂1·r1 = 0
// when n3 = n1 — are proved over fewer square roots).
template <class T>
inline void load_contacts(const ContactSet& cs, const Quad& q, std::array<V3<T>, 4>& P, std::array<Axis<T>, 4>& A) {
  for (int i = 0; i < 4; ++i) {
    const Contact& k = cs.contacts[q[i]];
    P[i] = from<T>(k.p);
    int same = -1;
    for (int j = 0; j < i && same < 0; ++j)
      if (cs.contacts[q[j]].n == k.n) same = j;
    A[i] = same >= 0 ? A[same] : axis(from<T>(k.n));
  }
}

// ---------------------------------------------------------------------------------------------------------------------
// The filter: the five tests of §3.1 with early exit, on the friction constants and the four contacts' positions and
// axes (nsc_filter computes them per grasp; flt::NscFilterDouble once per contact set: the same values).
template <class T>
inline NscOutcome nsc_filter_on(const Friction<T>& f, const std::array<V3<T>, 4>& P, const std::array<Axis<T>, 4>& A,
                                NscVariant variant, int* ties = nullptr, bool fix_521 = false) {
  Ctx c;
  c.corrected = variant == NscVariant::Corrected;
  c.fix_521 = fix_521;
  auto done = [&](NscOutcome o) {
    if (ties) *ties = c.ties;
    return o;
  };
  Step s = force_test(c, f, A);
  if (!s.pass) return done(NscOutcome{false, 0, s.branch});
  for (int j = 0; j < 4; ++j) {
    TorqueSet<T> sets[3];
    int m = 0;
    for (int i = 0; i < 4; ++i) {
      if (i == j) continue;
      const V3<T> p = P[i] - P[j];
      sets[m++] = c.corrected ? torque_set_corrected(c, f, p, A[i].raw) : torque_set_paper(c, f, p, A[i].unit);
    }
    s = torque_three_sets(c, sets);
    if (!s.pass) return done(NscOutcome{false, static_cast<std::int8_t>(j + 1), s.branch});
  }
  return done(NscOutcome{true, -1, s.branch});
}

template <class T>
inline NscOutcome nsc_filter(const ContactSet& cs, const Quad& q, NscVariant variant, int* ties = nullptr,
                             bool fix_521 = false) {
  const Friction<T> f = friction<T>(cs.mu);
  std::array<V3<T>, 4> P;
  std::array<Axis<T>, 4> A;
  load_contacts(cs, q, P, A);
  return nsc_filter_on(f, P, A, variant, ties, fix_521);
}

// ---------------------------------------------------------------------------------------------------------------------
// Test references (not the paper's method): the ideal condition of §3.1 decided by definition.
// Four closed friction cones positively span R³ iff the closed caps {h : h·n̂_i ≥ sin θ |h|} have no common point; a
// non-empty intersection of caps (radius < 90°) contains a centre or a pairwise boundary intersection point. μ > 0.
template <class T>
inline bool force_cones_span_dual(Ctx& c, const Friction<T>& f, const std::array<Axis<T>, 4>& a) {
  using std::sqrt;
  auto in_cap = [&](const V3<T>& h, int k) { return sgn(c, T(dot(h, a[k].unit) - f.sin_t)) >= 0; };
  for (int i = 0; i < 4; ++i) {
    bool all = true;
    for (int k = 0; k < 4 && all; ++k)
      if (k != i) all = in_cap(a[i].unit, k);
    if (all) return false;
  }
  const T one(1), two(2);
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) {
      const V3<T>& ni = a[i].unit;
      const V3<T>& nj = a[j].unit;
      const V3<T> w = cross(ni, nj);
      const T s2 = dot(w, w);
      const T cij = dot(ni, nj);
      if (sgn(c, s2) <= 0 || sgn(c, T(one + cij)) <= 0) {
        if (sgn(c, cij) < 0) return true;  // antipodal caps are disjoint
        continue;                          // identical caps
      }
      const T aa = f.sin_t / (one + cij);
      const T b2 = (one - two * aa * aa * (one + cij)) / s2;
      if (sgn(c, b2) < 0) continue;  // the two circles do not meet
      const V3<T> base = (ni + nj) * aa;
      const V3<T> off = w * T(sqrt(b2));
      for (const V3<T>& h : {base + off, base - off}) {
        bool all = true;  // (a cap with the normal of i or j holds h by construction)
        for (int k = 0; k < 4 && all; ++k)
          if (k != i && k != j && !identical3(a[k].unit, ni) && !identical3(a[k].unit, nj)) all = in_cap(h, k);
        if (all) return false;
      }
    }
  return true;
}

template <class T>
inline NscIdeal ideal_condition(const ContactSet& cs, const Quad& q) {
  Ctx c;
  c.corrected = true;
  const Friction<T> f = friction<T>(cs.mu);
  std::array<V3<T>, 4> P;
  std::array<Axis<T>, 4> A;
  load_contacts(cs, q, P, A);
  NscIdeal r{};
  r.force = force_cones_span_dual(c, f, A);
  for (int j = 0; j < 4; ++j) {
    TorqueSet<T> sets[3];
    int m = 0;
    for (int i = 0; i < 4; ++i)
      if (i != j) sets[m++] = torque_set_corrected(c, f, P[i] - P[j], A[i].raw);
    r.torque[j] = sets_span_generic(c, sets, 3);
  }
  return r;
}

}  // namespace fcv::flt::nsc
