#!/usr/bin/env python3
"""Peer `socp-float`: the complete 3D frictional force-closure test of Han, Trinkle & Li (2000) — reference [24] of
seed 000, summarised in its §7.1 — solved in float64 as a second-order cone program with cvxpy and Clarabel.

What it implements. Han et al. state force closure as a convex feasibility problem: a grasp is force closure iff
its grasp matrix has full rank and there is a *non-marginal* equilibrium, i.e. contact forces in the interiors of the
friction cones whose net wrench is zero. They write each Coulomb cone as an LMI P(x) ≻ 0; for a hard point contact
in 3D that LMI is exactly the second-order (Lorentz) cone ||f_tangential|| ≤ μ f_normal, so here it is written as
an SOC and handed to a conic solver, not an SDP one. The interior is measured by a margin t pushed along each
normal: with variables f_i ∈ R^3 (one per contact) and t ∈ R, and n̂_i = n_i / |n_i| rounded in float64,

    maximize    t
    subject to  Σ f_i = 0,   Σ p_i × f_i = 0,   Σ n̂_i·f_i = 1,
                g_i = f_i − t n̂_i,   s_i = n̂_i·g_i,   s_i ≥ 0,
                ||(I − n̂_i n̂_iᵀ) g_i|| ≤ μ s_i                      for every contact i,

so every f_i − t n̂_i lies in the i-th friction cone and t* > 0 iff an equilibrium with all forces strictly inside
the cones exists. The auxiliaries g_i, s_i only keep the program DPP (disciplined parametrized: no product of two
parameters); s_i ≥ 0 is implied by the cone when μ > 0 and is what makes μ = 0 a ray rather than a line. The problem
is always bounded (Σ s_i + k t = 1 gives t ≤ 1/k).

Decision rule, per grasp of k ≥ 2 contacts (G is the 6×3k grasp matrix with blocks [I; [p_i]×]):
    status 1 (FC)      Clarabel status `optimal`, t* > 0, numpy.linalg.matrix_rank(G) == 6, and μ > 0;
    status 0 (not FC)  status `optimal` with t* ≤ 0 or rank(G) < 6 or μ = 0, or status `infeasible` (a certificate
                       that no normalised equilibrium inside the cones exists);
    status 2 (failed)  a parameter value that is not finite (cvxpy refuses it: |n| or p overflowed in float), or
                       any other outcome: `optimal_inaccurate`, `infeasible_inaccurate`, `unbounded*`, `user_limit`,
                       or cvxpy's SolverError (Clarabel NumericalError / InsufficientProgress). Inaccurate answers
                       are not trusted either way; the harness answers "not FC" and counts these apart.
The solver status is looked at first, so a rank-deficient grasp on which the solver failed is still reported 2.
Why μ > 0 is part of the rule: the margin t certifies "f_i strictly inside the cone" only for a solid cone. With
μ = 0 the hard-finger cone is the ray {s n̂_i}, whose interior in R^3 is empty, so no non-marginal equilibrium
exists and Han et al.'s criterion says "not FC"; yet the program still reaches t* = 1/k on, e.g., two squeezing
antipodal pairs (f_i = n̂_i / k). The program is solved anyway, so every grasp has a solver time.
The test t* > 0 has no margin: on a marginal grasp (true t* = 0, e.g. a force that must vanish in every
equilibrium) the returned t* is solver noise of either sign (~1e-9 with the default tolerances), so such grasps can
come out FC. That is the float behaviour this peer stands for, and is left as it is.
Tolerances: all at their defaults — Clarabel's DefaultSettings() (as cvxpy passes them: no options given), the
strict comparison t* > 0 on the returned float, and matrix_rank's default tolerance
(σ_max · max(6, 3k) · machine epsilon).

Speed, as a competent user would do it: one parametrized cvxpy problem per grasp size k (parameters: the
cross-product matrices [p_i]×, the unit normals n̂_i, the projectors I − n̂_i n̂_iᵀ and μ), canonicalised once and
re-solved with new parameter values; problem.is_dpp() is asserted. The first grasp of each size k therefore also
pays for building and canonicalising its problem (its WALL_SECONDS is some milliseconds larger). The per-contact parameter values (n̂_i, [p_i]×,
projectors) are computed once for the whole contact set before any grasp is timed.

usage: peer_socp.py CONTACTS QUADS OUT
       peer_socp.py --serve   (fcv's long-lived form: one request per line on stdin, see serve())
    CONTACTS  an fcv contacts file (docs/formats.md); only `dim 3` is accepted.
    QUADS     one grasp per line: whitespace-separated 0-based contact indices (normally 4; any k ≥ 2).
    OUT       written with one line per grasp: `STATUS WALL_SECONDS SOLVER_SECONDS`, where WALL_SECONDS is the
              wall time in Python of the whole per-grasp decision (parameter update + problem.solve + rank test)
              and SOLVER_SECONDS is Clarabel's own solve time (problem.solver_stats.solve_time; when cvxpy raised
              SolverError and has no stats, the wall time of the problem.solve call instead).
Prints nothing on success; on bad input or any other error prints one message on stderr and exits with status 1.
"""
import math
import re
import time
import warnings
import os
import sys

# Every problem here is tiny: BLAS worker threads would only spin beside fcv's own threads (a user's setting wins).
for _var in ('OPENBLAS_NUM_THREADS', 'OMP_NUM_THREADS', 'MKL_NUM_THREADS'):
    os.environ.setdefault(_var, '1')

import clarabel  # noqa: F401  (the solver cvxpy is asked for: a missing one fails the start, as fcv's probe expects)
import cvxpy as cp
import numpy as np

_HEX = re.compile(r'[+-]?0[xX]([0-9a-fA-F]+\.?[0-9a-fA-F]*|\.[0-9a-fA-F]+)([pP][+-]?[0-9]+)?')
_DEC = re.compile(r'[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?')
_NAME = re.compile(r'[A-Za-z0-9_.-]{1,200}')


class InputError(Exception):
    pass


def parse_number(tok):
    """A C99 hex float or a decimal, the whole token, finite (the same language as model/contacts_io.cpp)."""
    try:
        if _HEX.fullmatch(tok):
            v = float.fromhex(tok)
        elif _DEC.fullmatch(tok):
            v = float(tok)
        else:
            raise ValueError
    except (ValueError, OverflowError):
        raise InputError("bad number '%s'" % tok[:40]) from None
    if not math.isfinite(v):
        raise InputError("number out of range '%s'" % tok[:40])
    return v


def read_contacts(path):
    """Returns (mu, points (N,3), normals (N,3)) of a dim-3 contacts file; raises InputError 'FILE:LINE: msg'."""
    with open(path, 'rb') as f:
        data = f.read()
    try:
        text = data.decode('utf-8')
    except UnicodeDecodeError as e:
        raise InputError('%s: not UTF-8 text (%s)' % (path, e.reason)) from None
    header = ['fcv-contacts', 'object', 'dim', 'mu', 'count']
    stage, mu, count, rows = 0, None, None, []
    lineno = 0
    for lineno, raw in enumerate(text.split('\n'), 1):
        try:
            if '\0' in raw:
                raise InputError('NUL byte in text')
            tok = raw.split('#', 1)[0].replace('\r', ' ').replace('\t', ' ').split(' ')
            tok = [t for t in tok if t]
            if not tok:
                continue
            if stage < len(header):
                key = header[stage]
                if tok[0] != key or len(tok) != 2:
                    raise InputError("expected '%s' line, got '%s'" % (key, raw.strip()[:40]))
                if key == 'fcv-contacts' and tok[1] != '1':
                    raise InputError("unsupported format version, expected 'fcv-contacts 1'")
                if key == 'object' and not _NAME.fullmatch(tok[1]):
                    raise InputError("bad object name '%s'" % tok[1][:40])
                if key == 'dim' and tok[1] != '3':
                    raise InputError('dim %s: the socp-float peer takes dim 3 only' % tok[1][:40])
                if key == 'mu':
                    mu = parse_number(tok[1])
                    if mu < 0:
                        raise InputError('mu must be >= 0')
                if key == 'count':
                    if not re.fullmatch(r'[0-9]{1,9}', tok[1]):
                        raise InputError("bad count '%s'" % tok[1][:40])
                    count = int(tok[1])
                    if count < 4 or count > 100000:
                        raise InputError('count %d out of range 4..100000' % count)
                stage += 1
                continue
            if len(rows) >= count:
                raise InputError('more contact lines than count %d' % count)
            if len(tok) != 6:
                raise InputError('contact line has %d numbers, dim 3 needs 6' % len(tok))
            v = [parse_number(t) for t in tok]
            if v[3] == 0 and v[4] == 0 and v[5] == 0:
                raise InputError('zero normal')
            rows.append(v)
        except InputError as e:
            raise InputError('%s:%d: %s' % (path, lineno, e)) from None
    if stage < len(header):
        raise InputError("%s:%d: missing '%s' line" % (path, lineno, header[stage]))
    if len(rows) != count:
        raise InputError('%s:%d: %d contact lines, count says %d' % (path, lineno, len(rows), count))
    a = np.array(rows, dtype=np.float64)
    return mu, a[:, :3], a[:, 3:]


def read_grasps(path, n):
    grasps = []
    with open(path, encoding='utf-8') as f:
        for lineno, line in enumerate(f, 1):
            tok = line.split()
            if not tok:
                continue
            if not all(t.isdigit() for t in tok):
                raise InputError('%s:%d: grasp indices must be non-negative integers' % (path, lineno))
            g = [int(t) for t in tok]
            if len(g) < 2:
                raise InputError('%s:%d: a grasp needs at least 2 contacts' % (path, lineno))
            if max(g) >= n:
                raise InputError('%s:%d: contact index %d out of range (count %d)' % (path, lineno, max(g), n))
            grasps.append(g)
    return grasps


def cross_matrix(p):
    """[p]× for each row of p (N,3) → (N,3,3), so that [p]× f = p × f."""
    z = np.zeros(len(p))
    return np.stack([np.stack([z, -p[:, 2], p[:, 1]], axis=1),
                     np.stack([p[:, 2], z, -p[:, 0]], axis=1),
                     np.stack([-p[:, 1], p[:, 0], z], axis=1)], axis=1)


class Program:
    """The parametrized SOCP for grasps of k contacts, canonicalised on its first solve and reused after."""

    def __init__(self, k):
        self.k = k
        self.mu = cp.Parameter(nonneg=True, name='mu')
        self.cross = [cp.Parameter((3, 3), name='cross%d' % i) for i in range(k)]
        self.normal = [cp.Parameter(3, name='normal%d' % i) for i in range(k)]
        self.proj = [cp.Parameter((3, 3), name='proj%d' % i) for i in range(k)]
        f = [cp.Variable(3, name='f%d' % i) for i in range(k)]
        g = [cp.Variable(3, name='g%d' % i) for i in range(k)]
        s = cp.Variable(k, name='s')
        self.t = cp.Variable(name='t')
        cons = [sum(f) == 0,
                sum(self.cross[i] @ f[i] for i in range(k)) == 0,
                sum(self.normal[i] @ f[i] for i in range(k)) == 1,
                s >= 0]
        for i in range(k):
            cons += [g[i] == f[i] - self.t * self.normal[i],
                     s[i] == self.normal[i] @ g[i],
                     cp.SOC(self.mu * s[i], self.proj[i] @ g[i])]
        self.problem = cp.Problem(cp.Maximize(self.t), cons)
        if not self.problem.is_dpp():
            raise RuntimeError('internal error: the SOCP for k=%d is not DPP' % k)


def decide(prog, idx, mu, normal, cross, proj, top):
    """Status 0/1/2 and Clarabel's solve time for the grasp idx (see the module docstring for the rule)."""
    try:
        prog.mu.value = mu
        for j, c in enumerate(idx):
            prog.normal[j].value = normal[c]
            prog.cross[j].value = cross[c]
            prog.proj[j].value = proj[c]
    except ValueError:  # a non-finite value (|n| or p × overflowed in float): cvxpy refuses it; the peer failed
        return 2, 0.0
    t0 = time.perf_counter()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter('ignore')  # cvxpy warns on inaccurate solutions; those are status 2 here
            prog.problem.solve(solver=cp.CLARABEL)
    except cp.error.SolverError:
        return 2, time.perf_counter() - t0
    solver_seconds = prog.problem.solver_stats.solve_time
    status = prog.problem.status
    if status == cp.INFEASIBLE:
        return 0, solver_seconds
    if status != cp.OPTIMAL:
        return 2, solver_seconds
    grasp_matrix = np.concatenate([top[:, :3 * len(idx)], np.concatenate(cross[idx], axis=1)], axis=0)
    fc = mu > 0 and prog.t.value > 0 and np.linalg.matrix_rank(grasp_matrix) == 6
    return (1 if fc else 0), solver_seconds


def main(argv):
    # The peer computes in float as it is: overflow and 0/0 on extreme inputs are its answers (a non-finite parameter
    # is then a failure, status 2), not something to print on every call.
    warnings.simplefilter('ignore', RuntimeWarning)
    np.seterr(all='ignore')
    if len(argv) != 4:
        raise InputError('usage: peer_socp.py CONTACTS QUADS OUT')
    mu, points, normals = read_contacts(argv[1])
    grasps = read_grasps(argv[2], len(points))
    normal = normals / np.linalg.norm(normals, axis=1)[:, None]
    cross = cross_matrix(points)
    proj = np.eye(3)[None, :, :] - normal[:, :, None] * normal[:, None, :]
    top = np.tile(np.eye(3), (1, max([len(g) for g in grasps], default=2)))
    programs = {}
    out = []
    for g in grasps:
        k = len(g)
        if k not in programs:
            programs[k] = Program(k)
        idx = np.array(g, dtype=np.intp)
        w0 = time.perf_counter()
        status, solver_seconds = decide(programs[k], idx, mu, normal, cross, proj, top)
        wall = time.perf_counter() - w0
        out.append('%d %.9e %.9e' % (status, wall, solver_seconds))
    with open(argv[3], 'w', encoding='utf-8') as f:
        f.write('\n'.join(out) + ('\n' if out else ''))
    return 0


if __name__ == '__main__':
    if sys.argv[1:] == ['--serve']:
        from peer_serve import serve
        sys.exit(serve('peer_socp', lambda args: main([sys.argv[0]] + args)))
    try:
        sys.exit(main(sys.argv))
    except (InputError, OSError) as e:
        print('peer_socp: %s' % e, file=sys.stderr)
        sys.exit(1)
    except Exception as e:  # anything unexpected: still one message and status 1, never a traceback on stdout
        print('peer_socp: %s: %s' % (type(e).__name__, e), file=sys.stderr)
        sys.exit(1)
