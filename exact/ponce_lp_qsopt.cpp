// exact/ponce_lp_qsopt.cpp — the exact linear program of seed 004's independent contact regions (§3.3, docs/ponce.md
// §Independent contact regions, "The exact LP"): max c·x over { A x + b ≤ 0 }, x free, decided exactly by QSopt_ex
// (Applegate, Cook, Dash and Espinoza's exact rational simplex: double, then extended precision, then a rational
// basis check), and certified here before it is believed:
//   primal — every row holds exactly at QSopt_ex's x;
//   dual   — its row multipliers y are ≥ 0, Σ y_i a_i = c, and Σ y_i (−b_i) = c·x (weak duality, equality).
// QSopt_ex is given the dual program (below). Any other outcome (not optimal, a failed check, a library error) goes
// to CGAL's exact solver (ponce_lp_exact), so no
// answer depends on QSopt_ex being right. Contract: the exact optimum (or infeasible/unbounded, from CGAL).
// Why not ponce_lp_filtered (GLPK's basis, certified): on the regions' LP, thousands of rows of large integers with a
// degenerate optimum, GLPK's double basis fails the exact check, and CGAL from scratch then takes minutes.
// QSopt_ex runs in a forked child process: its start-up replaces GMP's memory functions for the whole process by
// EGlib's slab allocator, which cannot free or grow what malloc allocated (fcv's numbers crashed in mpz_realloc).
// The child solves, writes x and the nonzero multipliers as text to a pipe, and ends with _exit (no destructor
// touches a number allocated before the fork).
#include <gmp.h>  // before QSopt_ex's C headers, so that gmp.h's C++ parts are outside the extern "C" block

extern "C" {
#include <qsopt_ex/QSopt_ex.h>
}

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cfenv>
#include <sstream>
#include <stdexcept>
#include <string>

#include "exact/ponce.hpp"

namespace fcv::ex {

namespace {

struct MpqArray {  // n mpq_t, initialised (in the child: with EGlib's allocator) and never cleared (_exit)
  std::vector<mpq_t> v;
  explicit MpqArray(std::size_t n) : v(n) {
    for (auto& x : v) mpq_init(x);
  }
};

bool write_all(int fd, const std::string& s) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t w = ::write(fd, s.data() + off, s.size() - off);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    off += static_cast<std::size_t>(w);
  }
  return true;
}

// In the child: solve the dual program, min Σ y_i (−b_i) over y ≥ 0 with Σ y_i a_i = c, and write "optimal\n", the
// multipliers of its n equality rows (QSopt_ex's pi: the primal point x itself) one per line, then
// "i y_i" for the nonzero y; anything else writes nothing. The dual has n rows where the primal has m: QSopt_ex's
// basis is n × n, which is what makes its rational phase cheap on thousands of rows. Never returns.
[[noreturn]] void child_solve(int fd, const std::vector<ponce::Halfspace<mpq_class>>& rows,
                              const std::vector<mpq_class>& c) {
  QSexactStart();
  const std::size_t n = c.size(), m = rows.size();
  mpq_QSprob p = mpq_QScreate_prob("fcv-regions-dual", QS_MIN);
  bool ok = p != nullptr;
  MpqArray cost(1);
  for (std::size_t i = 0; ok && i < m; ++i) {
    mpq_neg(cost.v[0], rows[i].b.get_mpq_t());
    ok = mpq_QSnew_col(p, cost.v[0], mpq_zeroLpNum, mpq_ILL_MAXDOUBLE, nullptr) == 0;
  }
  std::vector<int> ind;
  MpqArray val(m), rhs(1);
  for (std::size_t j = 0; ok && j < n; ++j) {  // Σ_i y_i a_ij = c_j
    ind.clear();
    for (std::size_t i = 0; i < m; ++i)
      if (mpq_sgn(rows[i].a[j].get_mpq_t()) != 0) {
        mpq_set(val.v[ind.size()], rows[i].a[j].get_mpq_t());
        ind.push_back(static_cast<int>(i));
      }
    mpq_set(rhs.v[0], c[j].get_mpq_t());
    ok = mpq_QSadd_row(p, static_cast<int>(ind.size()), ind.data(), val.v.data(), rhs.v.data(), 'E', nullptr) == 0;
  }
  int status = 0;
  if (ok) {
    mpq_QSset_param(p, QS_PARAM_SIMPLEX_DISPLAY, 0);
    MpqArray ys(m + n), xs(n);  // QSopt_ex writes its internal columns: the m structural, then a logical per row
    if (QSexact_solver(p, ys.v.data(), xs.v.data(), nullptr, PRIMAL_SIMPLEX, &status) == 0 && status == QS_LP_OPTIMAL) {
      std::string out = "optimal\n";
      for (std::size_t j = 0; j < n; ++j) {
        char* t = mpq_get_str(nullptr, 10, xs.v[j]);
        out += t, out += '\n';
      }
      for (std::size_t i = 0; i < m; ++i)
        if (mpq_sgn(ys.v[i]) != 0) {
          char* t = mpq_get_str(nullptr, 10, ys.v[i]);
          out += std::to_string(i) + ' ' + t + '\n';
        }
      write_all(fd, out);
    }
  }
  ::_exit(0);
}

// QSopt_ex's optimum and multipliers, from a child process; false when it reported no optimum or the child failed
bool qsopt_solve(const std::vector<ponce::Halfspace<mpq_class>>& rows, const std::vector<mpq_class>& c,
                 std::vector<mpq_class>& x, std::vector<mpq_class>& y) {
  int fd[2];
  if (::pipe(fd) != 0) return false;
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd[0]), ::close(fd[1]);
    return false;
  }
  if (pid == 0) {
    ::close(fd[0]);
    child_solve(fd[1], rows, c);
  }
  ::close(fd[1]);
  std::string text;
  char buf[1 << 16];
  for (;;) {
    const ssize_t r = ::read(fd[0], buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    text.append(buf, static_cast<std::size_t>(r));
  }
  ::close(fd[0]);
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) return false;
  std::istringstream in(text);
  std::string word;
  if (!(in >> word) || word != "optimal") return false;
  x.assign(c.size(), mpq_class(0));
  y.assign(rows.size(), mpq_class(0));
  try {
    for (auto& v : x) {
      if (!(in >> word)) return false;
      v = mpq_class(word);
      v.canonicalize();
    }
    std::size_t i = 0;
    while (in >> i >> word) {
      if (i >= y.size()) return false;
      y[i] = mpq_class(word);
      y[i].canonicalize();
    }
  } catch (const std::invalid_argument&) {
    return false;
  }
  return true;
}

}  // namespace

bool ponce_lp_certified(const std::vector<ponce::Halfspace<mpq_class>>& rows, const std::vector<mpq_class>& c,
                        const std::vector<mpq_class>& x, const std::vector<mpq_class>& y) {
  if (x.size() != c.size() || y.size() != rows.size()) return false;
  const std::size_t n = c.size();
  std::vector<mpq_class> combo(n, mpq_class(0));
  mpq_class dual(0), primal(0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    mpq_class s = rows[i].b;
    for (std::size_t j = 0; j < n; ++j) s += rows[i].a[j] * x[j];
    if (sgn(s) > 0 || sgn(y[i]) < 0) return false;
    if (sgn(y[i]) == 0) continue;
    for (std::size_t j = 0; j < n; ++j) combo[j] += y[i] * rows[i].a[j];
    dual -= y[i] * rows[i].b;
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (combo[j] != c[j]) return false;
    primal += c[j] * x[j];
  }
  return primal == dual;
}

ponce::LpAnswer<mpq_class> ponce_lp_qsopt(const std::vector<ponce::Halfspace<mpq_class>>& rows,
                                          const std::vector<mpq_class>& c, LpFilterStats* stats) {
  std::vector<mpq_class> x, y;
  if (qsopt_solve(rows, c, x, y) && ponce_lp_certified(rows, c, x, y)) {
    if (stats) ++stats->certified;
    ponce::LpAnswer<mpq_class> a;
    a.status = ponce::LpAnswer<mpq_class>::Optimal;
    for (std::size_t j = 0; j < c.size(); ++j) a.value += c[j] * x[j];
    a.x = x;
    return a;
  }
  if (stats) ++stats->fallbacks;
  return ponce_lp_exact(rows, c);
}

}  // namespace fcv::ex
