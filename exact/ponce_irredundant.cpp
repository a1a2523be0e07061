// exact/ponce_irredundant.cpp — the final step of seed 004 §4.1.1 ("reject hyper-planes such that the distance found
// is negative or zero": a candidate is kept when it is violated somewhere in the region of the others), decided
// exactly for every candidate, by Clarkson's output-sensitive method (docs/ponce.md §Projection, "Exact tier").
// It computes the same predicate as algo/ponce_projection.hpp's `irredundant` over Q — the kept set is identical —
// with linear programs over the facets found so far instead of over all the other candidates:
//   z — a point strictly inside every candidate (checked exactly; a float LP proposes it);
//   for each candidate h, while undecided: maximise h over the facets F found so far (and h ≤ 1);
//     h ≤ 0 there — h is redundant: certified exactly by multipliers μ ≥ 0 with h = Σ μ_g g + slack, g ∈ F
//       (Farkas), solved over Q from the LP's active rows;
//     else, at the optimum y, the ray from z to y is shot exactly against every candidate: its first hyperplane,
//       when unique, is a facet (the hit point lies on it and strictly inside every other candidate). It is h, or a
//       facet not yet in F (the open segment lies strictly inside F), which joins F.
// The float LP (GLPK) only proposes y and μ. A proposal that fails its exact check is replaced by CGAL's exact LP
// over F; a tie of the ray, by the LP of h against all the other candidates. So each round decides h or adds a
// facet, and no answer depends on rounding.
#include <CGAL/Gmpz.h>
#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>
#include <glpk.h>

#include <cstdio>
#include <chrono>
#include <mutex>
#include <random>
#include <set>

#include "exact/glpk_row.hpp"
#include "exact/integer_rows.hpp"
#include "exact/ponce.hpp"

namespace fcv::ex {

namespace {

std::mutex clarkson_mutex;

// GLPK problem over the candidates of F (rows 2…), row 1 the candidate under test (h ≤ 1 in its scaled units).
struct FloatLp {
  glp_prob* lp;
  int n;
  std::vector<int> ind;
  std::vector<double> val;
  explicit FloatLp(int n_) : lp(glp_create_prob()), n(n_), ind(static_cast<std::size_t>(n_) + 1), val(static_cast<std::size_t>(n_) + 1) {
    glp_set_obj_dir(lp, GLP_MAX);
    glp_add_cols(lp, n);
    for (int j = 1; j <= n; ++j) glp_set_col_bnds(lp, j, GLP_FR, 0.0, 0.0);
    glp_add_rows(lp, 1);
  }
  ~FloatLp() { glp_delete_prob(lp); }
  FloatLp(const FloatLp&) = delete;
  FloatLp& operator=(const FloatLp&) = delete;
  void set_row(int ri, const std::vector<double>& a, double ub) { set_glpk_row(lp, ri, a, ub); }
  void add_row(const std::vector<double>& a, double ub) { set_row(glp_add_rows(lp, 1), a, ub); }
  bool solve() {
    glp_smcp parm;
    glp_init_smcp(&parm);
    parm.msg_lev = GLP_MSG_OFF;
    parm.presolve = GLP_OFF;
    int rc = glp_simplex(lp, &parm);
    if (rc == GLP_EBADB || rc == GLP_ESING || rc == GLP_ECOND) {
      glp_std_basis(lp);
      rc = glp_simplex(lp, &parm);
    }
    return rc == 0 && glp_get_status(lp) == GLP_OPT;
  }
};

// Solves Σ_s μ_s g_s = h over Q (m equations, |S| unknowns; free unknowns set to 0). False: inconsistent.
bool solve_combination(const std::vector<const IRow*>& S, const IRow& h, std::vector<mpq_class>& mu) {
  const std::size_t m = h.a.size(), k = S.size();
  std::vector<std::vector<mpq_class>> M(m, std::vector<mpq_class>(k + 1));
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < k; ++j) M[i][j] = S[j]->a[i];
    M[i][k] = h.a[i];
  }
  std::vector<std::size_t> pivcol;
  std::size_t r = 0;
  for (std::size_t c = 0; c < k && r < m; ++c) {
    std::size_t p = r;
    while (p < m && sgn(M[p][c]) == 0) ++p;
    if (p == m) continue;
    std::swap(M[p], M[r]);
    for (std::size_t i = 0; i < m; ++i) {
      if (i == r || sgn(M[i][c]) == 0) continue;
      const mpq_class f = M[i][c] / M[r][c];
      for (std::size_t j = c; j <= k; ++j) M[i][j] -= f * M[r][j];
    }
    pivcol.push_back(c);
    ++r;
  }
  for (std::size_t i = r; i < m; ++i)
    if (sgn(M[i][k]) != 0) return false;
  mu.assign(k, mpq_class(0));
  for (std::size_t i = 0; i < r; ++i) mu[pivcol[i]] = M[i][k] / M[i][pivcol[i]];
  return true;
}

}  // namespace

std::vector<ponce::Halfspace<mpq_class>> irredundant_exactly(const std::vector<ponce::Halfspace<mpq_class>>& cand,
                                                             IrredundantStats* stats) {
  std::lock_guard<std::mutex> lock(clarkson_mutex);
  IrredundantStats st;
  LpFilterStats st_lp;
  // distinct candidates, first of each, as primitive integer rows (the canonical form of a half-space)
  std::vector<ponce::Halfspace<mpq_class>> d;
  std::vector<IRow> H;
  {
    std::set<IRow> seen;
    for (const auto& h : cand) {
      IRow r = primitive_row(h);
      if (seen.insert(r).second) {
        d.push_back(h);
        H.push_back(std::move(r));
      }
    }
  }
  const std::size_t N = H.size();
  if (N == 0) return {};
  const int n = static_cast<int>(H[0].a.size());
  std::vector<std::vector<double>> Ad(N);
  std::vector<double> bd(N);
  std::vector<char> has(N);
  for (std::size_t i = 0; i < N; ++i) has[i] = scaled_double_row(H[i], Ad[i], bd[i]) ? 1 : 0;

  std::vector<std::size_t> F;  // facets found, in the order found
  // the old test of h against every other candidate, exactly (the last resort)
  auto against_all = [&](std::size_t i) {
    ++st.full_lps;
    std::vector<ponce::Halfspace<mpq_class>> others;
    for (std::size_t j = 0; j < N; ++j)
      if (j != i) others.push_back(d[j]);
    const auto r = ponce_lp_filtered(others, d[i].a, &st_lp);
    return r.status == ponce::LpAnswer<mpq_class>::Unbounded ||
           (r.status == ponce::LpAnswer<mpq_class>::Optimal && r.value + d[i].b > 0);
  };
  auto fallback_all = [&] {
    std::vector<ponce::Halfspace<mpq_class>> out;
    for (std::size_t i = 0; i < N; ++i)
      if (against_all(i)) out.push_back(d[i]);
    if (stats) *stats = st;
    return out;
  };
  for (std::size_t i = 0; i < N; ++i)
    if (!has[i]) return fallback_all();  // a constant row: left to the plain method

  std::mt19937_64 rng(0x5eed0004);
  auto jitter = [&] { return std::uniform_real_distribution<double>(-1.0, 1.0)(rng); };
  std::vector<double> zd;
  // z: the centre of the largest L∞-ball (scaled rows), checked exactly to be strictly inside every candidate
  IPoint z;
  {
    FloatLp c(n + 1);
    glp_set_col_bnds(c.lp, n + 1, GLP_UP, 0.0, 1.0);
    glp_set_obj_coef(c.lp, n + 1, 1.0);
    glp_del_rows(c.lp, 1, std::vector<int>{0, 1}.data());
    for (std::size_t i = 0; i < N; ++i) {
      std::vector<double> a = Ad[i];
      a.push_back(1.0);
      c.add_row(a, -bd[i]);
    }
    if (!c.solve() || glp_get_obj_val(c.lp) <= 0) return fallback_all();
    // moved off the centre by a fixed pseudo-random offset inside the ball: a symmetric object puts the centre on
    // its planes of symmetry, where rays hit mirror-image candidates at once
    const double s = glp_get_obj_val(c.lp);
    std::vector<double> y;
    for (int j = 1; j <= n; ++j) y.push_back(glp_get_col_prim(c.lp, j) + 0.5 * s / n * jitter());
    z = exact_point(y);
    zd = y;
  }
  std::vector<mpz_class> gz(N);
  for (std::size_t i = 0; i < N; ++i) {
    gz[i] = eval(H[i], z);
    if (sgn(gz[i]) >= 0) return fallback_all();
  }

  enum : char { Unknown, Facet, Redundant };
  std::vector<char> status(N, Unknown);
  FloatLp lp(n);

  // The first hyperplane on the ray from z towards y: its index, or N when the first hit is not unique or none.
  auto shoot = [&](const IPoint& y) -> std::size_t {
    ++st.rays;
    std::size_t best = N;
    mpz_class bn, bdn;  // best t = bn / bdn
    bool tie = false;
    for (std::size_t i = 0; i < N; ++i) {
      const mpz_class gy = eval(H[i], y);
      const mpz_class slope = gy * z.den - gz[i] * y.den;  // ∝ g(y) − g(z)
      if (sgn(slope) <= 0) continue;
      const mpz_class num = -gz[i] * y.den;  // t = num / slope > 0
      if (best == N) {
        best = i, bn = num, bdn = slope, tie = false;
        continue;
      }
      const int c = cmp(num * bdn, bn * slope);
      if (c < 0)
        best = i, bn = num, bdn = slope, tie = false;
      else if (c == 0)
        tie = true;
    }
    return tie ? N : best;
  };
  auto add_facet = [&](std::size_t g) {
    status[g] = Facet;
    F.push_back(g);
    lp.add_row(Ad[g], -bd[g]);
  };
  // h touches the region of F at (about) y, a vertex of the projection where many candidates meet (the common case
  // of a candidate that is a combination of rows tight at one vertex of P). The vertex v is computed exactly (eight
  // independent candidates nearly tight at y, h first), checked to lie in every candidate; T = the candidates tight
  // at v exactly. Near v the region of the others is { g ≤ 0 : g ∈ T∖h }, so h is redundant exactly when h·a lies in
  // the cone of their normals (then h = Σ μ_g g with g(v) = 0, μ ≥ 0), and otherwise a direction d with g·a d ≤ 0
  // (g ∈ T∖h) and h·a d > 0 gives a point v + εd of the others' region where h > 0 (ε halved until every candidate
  // holds, exactly). Unknown when y is not near a vertex of the projection.
  // True: h·a = Σ μ_g g·a with μ ≥ 0 (g ∈ T). False: `dir` is a d with g·a d ≤ 0 (g ∈ T) and h·a d > 0, from the
  // solver's Farkas certificate, checked exactly (empty when the check fails).
  auto in_cone = [&](const std::vector<std::size_t>& T, std::size_t h, std::vector<mpq_class>& dir) {
    dir.clear();
    CGAL::Quadratic_program<CGAL::Gmpz> qp(CGAL::EQUAL, true, CGAL::Gmpz(0), false, CGAL::Gmpz(0));
    for (std::size_t t = 0; t < T.size(); ++t)
      for (int i = 0; i < n; ++i)
        if (sgn(H[T[t]].a[static_cast<std::size_t>(i)]) != 0)
          qp.set_a(static_cast<int>(t), i, CGAL::Gmpz(H[T[t]].a[static_cast<std::size_t>(i)].get_mpz_t()));
    for (int i = 0; i < n; ++i) qp.set_b(i, CGAL::Gmpz(H[h].a[static_cast<std::size_t>(i)].get_mpz_t()));
    if (T.empty()) qp.set_c(0, CGAL::Gmpz(0));
    CGAL::Quadratic_program_options qopt;
    qopt.set_pricing_strategy(CGAL::QP_BLAND);  // the default pricing stalls on these degenerate programs
    const auto sol = CGAL::solve_linear_program(qp, CGAL::Gmpz(), qopt);
    if (!sol.is_infeasible()) return true;
    std::vector<mpz_class> lam;
    for (auto it = sol.infeasibility_certificate_begin(); it != sol.infeasibility_certificate_end(); ++it)
      lam.push_back(mpz_class(it->mpz()));
    lam.resize(static_cast<std::size_t>(n));
    for (const int sign : {-1, 1}) {
      auto dotv = [&](const IRow& g) {
        mpz_class s = 0;
        for (int i = 0; i < n; ++i) mpz_addmul(s.get_mpz_t(), g.a[static_cast<std::size_t>(i)].get_mpz_t(), lam[static_cast<std::size_t>(i)].get_mpz_t());
        return sign * s;
      };
      bool ok = sgn(dotv(H[h])) > 0;
      for (std::size_t t = 0; t < T.size() && ok; ++t) ok = sgn(dotv(H[T[t]])) <= 0;
      if (ok) {
        for (const auto& x : lam) dir.push_back(mpq_class(sign * x));
        return false;
      }
    }
    return false;
  };
  auto decide_at_vertex = [&](std::size_t h, const std::vector<double>& y) -> char {
    ++st.vertex_tests;
    std::vector<std::size_t> near = {h};
    for (std::size_t g = 0; g < N; ++g) {
      if (g == h) continue;
      double s = bd[g];
      for (int j = 0; j < n; ++j) s += Ad[g][static_cast<std::size_t>(j)] * y[static_cast<std::size_t>(j)];
      if (std::fabs(s) <= 1e-7) near.push_back(g);
    }
    // eight independent rows among them, exactly (greedy elimination), then v
    std::vector<std::vector<mpq_class>> basis;  // reduced rows (a | b), for the independence test
    std::vector<std::size_t> pick;
    for (const std::size_t g : near) {
      std::vector<mpq_class> r(H[g].a.begin(), H[g].a.end());
      for (std::size_t k = 0; k < basis.size(); ++k) {
        std::size_t p = 0;
        while (sgn(basis[k][p]) == 0) ++p;
        if (sgn(r[p]) == 0) continue;
        const mpq_class f = r[p] / basis[k][p];
        for (int j = 0; j < n; ++j) r[static_cast<std::size_t>(j)] -= f * basis[k][static_cast<std::size_t>(j)];
      }
      bool zero = true;
      for (const auto& x : r) zero = zero && sgn(x) == 0;
      if (zero) continue;
      basis.push_back(r);
      pick.push_back(g);
      if (static_cast<int>(pick.size()) == n) break;
    }
    if (static_cast<int>(pick.size()) < n || pick[0] != h) return Unknown;
    std::vector<std::vector<mpq_class>> M;
    std::vector<mpq_class> rhs;
    for (const std::size_t g : pick) {
      M.emplace_back(H[g].a.begin(), H[g].a.end());
      rhs.push_back(mpq_class(-H[g].b));
    }
    std::vector<mpq_class> vx;
    if (!solve_square_q(M, rhs, vx)) return Unknown;
    const IPoint v = exact_point(vx);
    std::vector<std::size_t> T;
    std::vector<mpz_class> gv(N);
    for (std::size_t g = 0; g < N; ++g) {
      gv[g] = eval(H[g], v);
      if (sgn(gv[g]) > 0) return Unknown;  // v is not in the projection
      if (sgn(gv[g]) == 0 && g != h) T.push_back(g);
    }
    if (sgn(gv[h]) != 0) return Unknown;
    // h·a ∈ cone{ g·a : g ∈ T }? (eight equations, |T| nonnegative unknowns: few constraints, which CGAL's solver
    // favours; the homogeneous form over d is degenerate at d = 0 with every row tight)
    std::vector<mpq_class> dir;
    if (in_cone(T, h, dir)) {
      ++st.vertex_redundant;
      return Redundant;
    }
    if (dir.empty()) return Unknown;
    const IPoint dd = exact_point(dir);  // p = v + ε d, ε = 2^-k
    for (int k = 0; k < 400; ++k) {
      IPoint p;
      p.den = v.den * dd.den;
      mpz_mul_2exp(p.den.get_mpz_t(), p.den.get_mpz_t(), static_cast<mp_bitcnt_t>(k));
      for (int j = 0; j < n; ++j) {
        mpz_class a = v.y[static_cast<std::size_t>(j)] * dd.den;
        mpz_mul_2exp(a.get_mpz_t(), a.get_mpz_t(), static_cast<mp_bitcnt_t>(k));
        p.y.push_back(a + dd.y[static_cast<std::size_t>(j)] * v.den);
      }
      bool ok = sgn(eval(H[h], p)) > 0;
      for (std::size_t g = 0; g < N && ok; ++g)
        if (g != h && sgn(eval(H[g], p)) > 0) ok = false;
      if (ok) {
        ++st.vertex_facets;
        return Facet;
      }
    }
    return Unknown;
  };
  // prime F with the facets hit along the ± coordinate directions
  for (int j = 0; j < n; ++j)
    for (int s : {1, -1}) {
      IPoint y = z;
      mpz_class step = z.den;
      y.y[static_cast<std::size_t>(j)] += s * step * 1024;
      const std::size_t g = shoot(y);
      if (g < N && status[g] == Unknown) add_facet(g);
    }

  for (std::size_t h = 0; h < N; ++h) {
    while (status[h] == Unknown) {
      ++st.rounds;
      lp.set_row(1, Ad[h], 1.0 - bd[h]);
      for (int j = 1; j <= n; ++j) glp_set_obj_coef(lp.lp, j, Ad[h][static_cast<std::size_t>(j - 1)]);
      bool decided = false;
      if (lp.solve()) {
        const double top = glp_get_obj_val(lp.lp) + bd[h];  // max of h (scaled) over F, capped at 1
        if (top > 1e-9) {
          std::vector<double> yv;
          for (int j = 1; j <= n; ++j) yv.push_back(glp_get_col_prim(lp.lp, j));
          // the optimum, then the optimum moved by pseudo-random offsets (a tie needs a special direction)
          double span = 0;
          for (int j = 0; j < n; ++j) span = std::max(span, std::fabs(yv[static_cast<std::size_t>(j)] - zd[static_cast<std::size_t>(j)]));
          for (int attempt = 0; attempt < 4 && !decided; ++attempt) {
            std::vector<double> yt = yv;
            if (attempt > 0)
              for (auto& x : yt) x += 1e-6 * span * jitter();
            const std::size_t g = shoot(exact_point(yt));
            if (g < N && status[g] == Unknown) {
              ++st.float_rays;
              add_facet(g);
              decided = true;
            }
          }
        } else {
          // Farkas from the active rows' duals: h·a = Σ μ_g g·a, h·b ≤ Σ μ_g g·b, μ ≥ 0
          std::vector<const IRow*> S;
          for (std::size_t r = 0; r < F.size(); ++r)
            if (glp_get_row_stat(lp.lp, static_cast<int>(r) + 2) != GLP_BS) S.push_back(&H[F[r]]);
          std::vector<mpq_class> mu;
          if (solve_combination(S, H[h], mu)) {
            bool ok = true;
            mpq_class rhs = 0;
            for (std::size_t s = 0; s < S.size(); ++s) {
              ok = ok && sgn(mu[s]) >= 0;
              rhs += mu[s] * S[s]->b;
            }
            if (ok && H[h].b <= rhs) {
              ++st.float_certificates;
              status[h] = Redundant;
              decided = true;
            }
          }
          if (!decided) {
            std::vector<double> yv;
            for (int j = 1; j <= n; ++j) yv.push_back(glp_get_col_prim(lp.lp, j));
            const char v = decide_at_vertex(h, yv);
            if (v == Facet) {
              F.push_back(h);
              status[h] = Facet;
              lp.add_row(Ad[h], -bd[h]);
            } else if (v == Redundant) {
              status[h] = Redundant;
            }
            decided = v != Unknown;
          }
        }
      }
      if (decided) continue;
      // exact LP over F and h ≤ 1 (integer units)
      ++st.exact_lps;
      std::vector<ponce::Halfspace<mpq_class>> rows;
      for (const std::size_t g : F) rows.push_back(d[g]);
      ponce::Halfspace<mpq_class> cap{std::vector<mpq_class>(H[h].a.begin(), H[h].a.end()), mpq_class(H[h].b - 1)};
      rows.push_back(cap);
      std::vector<mpq_class> obj(H[h].a.begin(), H[h].a.end());
      const auto r = ponce_lp_filtered(rows, obj, &st_lp);
      if (r.status == ponce::LpAnswer<mpq_class>::Optimal && r.value + mpq_class(H[h].b) <= 0) {
        status[h] = Redundant;
        continue;
      }
      if (r.status == ponce::LpAnswer<mpq_class>::Optimal) {
        const std::size_t g = shoot(exact_point(r.x));
        if (g < N && status[g] == Unknown) {
          add_facet(g);
          continue;
        }
      }
      status[h] = against_all(h) ? Facet : Redundant;
      if (status[h] == Facet) {
        F.push_back(h);
        lp.add_row(Ad[h], -bd[h]);
      }
    }
  }
  std::vector<ponce::Halfspace<mpq_class>> out;
  for (std::size_t i = 0; i < N; ++i)
    if (status[i] == Facet) out.push_back(d[i]);
  st.candidates = N;
  st.facets = F.size();
  if (stats) *stats = st;
  return out;
}

}  // namespace fcv::ex
