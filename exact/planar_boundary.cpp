// exact/planar_boundary.cpp — see planar_boundary.hpp.
#include "exact/planar_boundary.hpp"

#include <CGAL/Mpzf.h>

#include <array>

#include "exact/planar_fc_memo.hpp"

namespace fcv::ex {

namespace {

using M = CGAL::Mpzf;
using V = std::array<M, 3>;

V vec(const PlanarWrenchExpr& w) { return {M(w.fx), M(w.fy), M(w.a) * M(w.b) - M(w.c) * M(w.d)}; }
V cross(const V& a, const V& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
M dot(const V& a, const V& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
bool is_zero(const V& a) { return CGAL::sign(a[0]) == 0 && CGAL::sign(a[1]) == 0 && CGAL::sign(a[2]) == 0; }

// 0 ∈ conv(a, b, c) for three wrenches with det(a, b, c) = 0 (the caller knows the sign).
bool triple_contains_origin(const PlanarWrenchExpr& wa, const PlanarWrenchExpr& wb, const PlanarWrenchExpr& wc) {
  const V a = vec(wa), b = vec(wb), c = vec(wc);
  const V ab = cross(a, b), bc = cross(b, c), ca = cross(c, a);
  auto antiparallel = [](const V& x, const V& y, const V& xy) { return is_zero(xy) && CGAL::sign(dot(x, y)) < 0; };
  if (antiparallel(a, b, ab) || antiparallel(b, c, bc) || antiparallel(c, a, ca)) return true;
  const V s = {ab[0] + bc[0] + ca[0], ab[1] + bc[1] + ca[1], ab[2] + bc[2] + ca[2]};
  if (is_zero(s)) return false;  // a degenerate triangle: its hull is a segment between two of them (tested above)
  return CGAL::sign(dot(bc, s)) >= 0 && CGAL::sign(dot(ca, s)) >= 0 && CGAL::sign(dot(ab, s)) >= 0;
}

// From the four cofactor signs and, when all vanish, the containment of the four triples.
inline bool in_hull(int s123, int s023, int s013, int s012, bool t123, bool t023, bool t013, bool t012) {
  const int c[4] = {s123, -s023, s013, -s012};
  bool pos = false, neg = false;
  for (int x : c) pos |= x > 0, neg |= x < 0;
  if (pos || neg) return !(pos && neg);
  return t123 || t023 || t013 || t012;
}

}  // namespace

bool planar_in_hull(const ContactSet& cs, const Quad& q) {
  const auto& k = cs.contacts;
  const PlanarWrenchExpr w[4] = {exact_wrench_expr(k[q[0]]), exact_wrench_expr(k[q[1]]), exact_wrench_expr(k[q[2]]),
                                 exact_wrench_expr(k[q[3]])};
  auto tri = [&](int i, int j, int l, int& s) {
    s = orientation(w[i], w[j], w[l]);
    return s == 0 && triple_contains_origin(w[i], w[j], w[l]);
  };
  int s123, s023, s013, s012;
  const bool t123 = tri(1, 2, 3, s123), t023 = tri(0, 2, 3, s023), t013 = tri(0, 1, 3, s013),
             t012 = tri(0, 1, 2, s012);
  return in_hull(s123, s023, s013, s012, t123, t023, t013, t012);
}

namespace {

// The judge's signs of every triple and, for the triples with det 0, whether their hull holds the origin (colex
// layout: triple (i, j, k), i < j < k, at C(k,3) + C(j,2) + i).
struct HullTables {
  std::vector<PlanarWrenchExpr> w;
  SignTable t;
  std::vector<std::uint64_t> c2, c3;
  std::vector<std::uint8_t> contains;
  explicit HullTables(const ContactSet& cs) : w(exact_wrench_exprs(cs)), t(w) {
    const auto n = static_cast<std::uint32_t>(cs.size());
    c2.resize(n + 1), c3.resize(n + 1);
    for (std::uint32_t i = 0; i <= n; ++i) c2[i] = binom(i, 2), c3[i] = binom(i, 3);
    contains.assign(binom(n, 3), 0);
    for (std::uint32_t k = 2; k < n; ++k)
      for (std::uint32_t j = 1; j < k; ++j)
        for (std::uint32_t i = 0; i < j; ++i)
          if (t.sign(i, j, k) == 0) contains[c3[k] + c2[j] + i] = triple_contains_origin(w[i], w[j], w[k]);
  }
  bool holds(std::uint32_t i, std::uint32_t j, std::uint32_t k) const { return contains[c3[k] + c2[j] + i]; }
  bool in_hull_of(std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) const {
    return in_hull(t.sign(j, k, l), t.sign(i, k, l), t.sign(i, j, l), t.sign(i, j, k), holds(j, k, l), holds(i, k, l),
                   holds(i, j, l), holds(i, j, k));
  }
};

}  // namespace

void planar_in_hull_all(const ContactSet& cs, BitVec& out, const Progress& progress) {
  const HullTables h(cs);
  const auto n = static_cast<std::uint32_t>(cs.size());
  BitWriter bits(out);
  for (std::uint32_t l = 3; l < n; ++l) {
    for (std::uint32_t k = 2; k < l; ++k)
      for (std::uint32_t j = 1; j < k; ++j)
        for (std::uint32_t i = 0; i < j; ++i) bits.push(h.in_hull_of(i, j, k, l));
    progress(quad_count(l + 1), quad_count(n));
  }
}

void planar_in_hull_shard(const ContactSet& cs, Shard shard, BitVec& out, const Progress& progress) {
  const HullTables h(cs);
  for_each_quad_lex(static_cast<std::uint32_t>(cs.size()), shard, out, progress,
                    [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, std::uint32_t l) { return h.in_hull_of(i, j, k, l); });
}

}  // namespace fcv::ex
