#!/usr/bin/env python3
"""Independent exact re-verification of the force-closure certificates written by
`fcv compare FILE3D --methods complete ... --certificates C.json`.

Shares no code with the C++ project: it reads the contacts file with its own parser (hex floats with
float.fromhex, decimals with Python's correctly rounded float(); every double is then taken as the exact
rational it denotes, fractions.Fraction(x), never through a decimal string) and it does all arithmetic in
exact rationals (fractions.Fraction); linear algebra (the rank of the grasp map) is exact as well, see RANK.

usage: check_certificates.py C.json [--contacts PATH] [--compare-json PATH] [--max-undecided N] [--quiet]
                             [--sympy-rank]

Exit status 0 when every "fc" and "not-fc" certificate is valid, the certificate file describes the contacts file,
there are at most N "undecided" entries (--max-undecided N, default 0: by default any undecided entry fails) and,
with --compare-json, the certificates cover exactly the compared queries; 1 otherwise: any certificate is invalid,
the certificate file does not describe the contacts file (its "mu" differs from the exact rational of the
contacts file's mu, or input.dim / input.n / input.object disagree with the file), more than N entries are
undecided, or the certificates disagree with the compare JSON (see COVERAGE); 2 on a missing or malformed
certificate file, contacts file or compare JSON (one line `check_certificates: ...` on stderr).  stdout gets the
summary
    checked N certificates: fc A, not-fc B, undecided U; invalid X
(A, B, U count the claimed verdicts; an entry without a known verdict counts only in N and X; X counts the
invalid entries) followed by the lines `invalid: file: reason` and (at most 20) `invalid: compare: reason`
(descriptions that disagree), at most 20 lines `invalid: quad [i, j, k, l]: reason` (or `invalid: entry K: reason`
for an entry without a usable quad), and, when U > N, the line
    too many undecided: U > N (--max-undecided)
Progress goes to stderr every 10^4 certificates unless --quiet.  The contacts file is --contacts PATH if given,
else input.file as given (relative to the current directory), else input.file relative to the directory of C.json.
input.mu (a double) is not used: the exact "mu" string is the authority and must equal the contacts file's mu
exactly (on a mismatch the certificates are still checked, with the contacts file's mu, and the mismatch is
reported as `invalid: file: ...`).

COVERAGE (--compare-json PATH, the JSON that the same `fcv compare FILE3D --methods complete,... --certificates
C.json --json PATH` run wrote).  Each disagreement is one `invalid: compare: ...` line:
  * its input.n equals the contacts file's count, its input.dim is 3, its input.object and input.file equal those
    of C.json, and its input.mu (a double, written so that it reads back exactly) is the contacts file's mu;
  * the number of certificates equals its "queries" (and its sample.count when there is a "sample" object);
  * no quadruple (as a set of indices) has two certificates;
  * without a "sample" object the run was on all quadruples: every one of the C(n, 4) quadruples of the n contacts
    has a certificate (with the count and no duplicates: each exactly once).  With a "sample" object the sampled
    quadruples are drawn inside fcv and not listed, so only the count and the duplicates are checked;
  * its "oracle" is "complete" (fcv writes certificates only for that oracle), and the numbers of "fc",
    "not-fc" and "undecided" certificates equal its oracle_fc, oracle_not_fc and oracle_undecided (the last two
    when present).

THE MATHEMATICS.  mu >= 0 is rational.  Contact i has point p_i and inward normal n_i (any length); its friction
cone is K_i = {f : mu (f.n_i) >= |f x n_i|} when mu > 0 and the ray K_i = {t n_i : t >= 0} when mu = 0.  A force
f at p gives the wrench w = (f, p x f) in R^6.  The grasp of a quad is force closure (FC) when the wrenches of
all forces of all its cones positively span R^6, i.e. W = {sum_i (f_i, p_i x f_i) : f_i in K_i} = R^6.

"fc" certificate: forces f_i, one per contact of the quad in the same order.  Valid iff
  (a) each f_i is strictly inside its cone:  mu > 0:  f_i.n_i > 0 and mu^2 (f_i.n_i)^2 - |f_i x n_i|^2 > 0,
      where |f x n|^2 = |f|^2 |n|^2 - (f.n)^2;   mu = 0:  f_i x n_i = 0 and f_i.n_i > 0;
  (b) equilibrium:  sum_i f_i = 0 and sum_i p_i x f_i = 0 exactly;
  (c) the grasp map has rank 6:  mu > 0: the 6 x 3k matrix G whose block for contact i is [[I_3], [[p_i]_x]]
      (the map f_i -> (f_i, p_i x f_i));  mu = 0: the 6 x k matrix with columns (n_i, p_i x n_i).
  Why this proves FC (seed 004, Prop. 1: a non-marginal equilibrium with a full-rank grasp map):
  mu > 0: the product cone K = K_1 x ... x K_k has non-empty interior and f* = (f_1, ..., f_k) lies in it by
  (a); G f* = 0 by (b).  G is linear and onto R^6 by (c), hence an open map, so G maps a neighbourhood of f*
  inside K onto a neighbourhood of G f* = 0.  W = G K is therefore a convex cone containing a ball around 0,
  so W = R^6.  mu = 0: write f_i = l_i n_i with l_i > 0 by (a); then sum_i l_i w_i = 0 with w_i = (n_i,
  p_i x n_i).  For any w in R^6, (c) gives w = sum_i c_i w_i; adding t sum_i l_i w_i = 0 with t large makes
  every coefficient c_i + t l_i positive, so w is in W.

"not-fc" certificate: a direction v = (a, b) in R^6 (a, b in R^3).  Valid iff v != 0 and for every contact i of
the quad, with u_i = a + b x p_i:
      u_i.n_i <= 0   and   mu^2 (|u_i|^2 |n_i|^2 - (u_i.n_i)^2) <= (u_i.n_i)^2.
  Why this proves not-FC: for the wrench of a force f at p_i,
      v.(f, p_i x f) = a.f + b.(p_i x f) = a.f + f.(b x p_i) = f.u_i
  (the scalar triple product is cyclic).  The two conditions say g = -u_i satisfies g.n_i >= 0 and
  mu^2 |g x n_i|^2 <= (g.n_i)^2, i.e. mu |g x n_i| <= g.n_i: g lies in the dual cone
  K_i* = {g : g.f >= 0 for all f in K_i} = {g : mu |g x n_i| <= g.n_i} (for mu = 0 this is the half-space
  g.n_i >= 0, the dual of the ray).  Hence f.u_i = -(f.g) <= 0 for every f in K_i, so v.w <= 0 for every wrench
  w in W: W lies in the closed half-space {w : v.w <= 0}, and v itself is not in W since v.v = |v|^2 > 0 (here
  v != 0 is needed): the wrenches do not positively span R^6.

"undecided": nothing to verify; counted (and more than --max-undecided of them fail the run).  Every certificate
must also have a verdict of the three, and a quad of exactly 4 distinct in-range 0-based indices (ints), as fcv
writes them.  Extra keys anywhere are ignored.

RANK.  By default the rank (c) is computed by this script's own exact elimination: every row of the rational
matrix is scaled by the positive lcm of its denominators (row scaling keeps the rank), then fraction-free
Gaussian elimination over Python integers (rows divided by their content to keep entries small).  As a guard,
the first 100 distinct quads are also ranked with sympy.Matrix(...).rank() over sympy Rationals, and a
disagreement is an internal error (exit 2).  --sympy-rank ranks every quad with sympy instead (slower, about
2 ms per quad).  Ranks are cached per quad (as a set of contact indices).

SPEED (Python 3.11, one core, certificates on 4 contacts each): about 4000 "fc" and 8000 "not-fc" certificates
per second once the files are read; with --sympy-rank about 600 "fc" per second.
"""
import argparse
import itertools
import json
import math
import os
import re
import sys
from fractions import Fraction

PROGRESS_EVERY = 10000
MAX_INVALID_LINES = 20
MAX_COMPARE_LINES = 20
MAX_MISSING_SCAN = 10 ** 7  # name missing quadruples only when C(n, 4) is at most this (they are always counted)
QUAD_LEN = 4
VERDICTS = ('fc', 'not-fc', 'undecided')
SYMPY_GUARD_QUADS = 100

_DEC = re.compile(r'[+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?\Z')
_HEX = re.compile(r'[+-]?0[xX](?:[0-9a-fA-F]+\.?[0-9a-fA-F]*|\.[0-9a-fA-F]+)(?:[pP][+-]?[0-9]+)?\Z')
_RAT = re.compile(r'-?[0-9]+(?:/[0-9]+)?\Z')
_NAME = re.compile(r'[A-Za-z0-9_.-]+\Z')


class InputError(Exception):
    """A missing or malformed input file: exit status 2."""


class InternalError(Exception):
    """The two rank computations disagree: exit status 2."""


# ---------------------------------------------------------------- contacts file

def parse_double(tok):
    """The exact rational value of a C99 hex float or a decimal token (rounded to nearest double)."""
    if _HEX.match(tok):
        try:
            x = float.fromhex(tok)
        except OverflowError:
            raise ValueError('overflow in %r' % tok)
    elif _DEC.match(tok):
        x = float(tok)
    else:
        raise ValueError('not a number: %r' % tok)
    if not math.isfinite(x):
        raise ValueError('not finite (overflow): %r' % tok)
    return Fraction(x)  # exact: the double's own value, not its decimal rendering


class Contacts:
    def __init__(self, name, dim, mu, points, normals):
        self.name, self.dim, self.mu = name, dim, mu
        self.points, self.normals = points, normals
        self.nn = [dot(n, n) for n in normals]

    def __len__(self):
        return len(self.points)


def read_contacts(path):
    try:
        with open(path, encoding='utf-8') as f:
            text = f.read()
    except FileNotFoundError:
        raise InputError('%s: no such contacts file' % path)
    except (OSError, UnicodeDecodeError) as e:
        raise InputError('%s: cannot read: %s' % (path, e))
    keys = ('fcv-contacts', 'object', 'dim', 'mu', 'count')
    header = {}
    points, normals = [], []
    count = None
    for lineno, raw in enumerate(text.splitlines(), 1):
        tok = raw.split('#', 1)[0].split()
        if not tok:
            continue
        where = '%s:%d' % (path, lineno)
        if len(header) < len(keys):
            want = keys[len(header)]
            if tok[0] != want or len(tok) != 2:
                raise InputError('%s: expected "%s VALUE"' % (where, want))
            val = tok[1]
            if want == 'fcv-contacts' and val != '1':
                raise InputError('%s: unsupported version %r' % (where, val))
            if want == 'object' and not _NAME.match(val):
                raise InputError('%s: bad object name %r' % (where, val))
            if want == 'dim' and val != '3':
                raise InputError('%s: dim %s: this checker handles dim 3 files only' % (where, val))
            if want == 'mu':
                try:
                    val = parse_double(val)
                except ValueError as e:
                    raise InputError('%s: mu: %s' % (where, e))
                if val < 0:
                    raise InputError('%s: negative mu' % where)
            if want == 'count':
                if not re.match(r'[0-9]+\Z', val):
                    raise InputError('%s: bad count %r' % (where, val))
                count = int(val)
            header[want] = val
            continue
        if len(points) == count:
            raise InputError('%s: more contact lines than count %d' % (where, count))
        if len(tok) != 6:
            raise InputError('%s: expected 6 numbers (px py pz nx ny nz), got %d' % (where, len(tok)))
        try:
            vals = [parse_double(t) for t in tok]
        except ValueError as e:
            raise InputError('%s: %s' % (where, e))
        p, n = tuple(vals[:3]), tuple(vals[3:])
        if not any(n):
            raise InputError('%s: zero normal' % where)
        points.append(p)
        normals.append(n)
    if len(header) < len(keys):
        raise InputError('%s: incomplete header (missing "%s")' % (path, keys[len(header)]))
    if len(points) != count:
        raise InputError('%s: count %d but %d contact lines' % (path, count, len(points)))
    return Contacts(header['object'], 3, header['mu'], points, normals)


# ---------------------------------------------------------------- exact vector algebra

def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def parse_rational(s):
    """An exact rational string "p/q" or "p" (p possibly negative, q > 0)."""
    if not isinstance(s, str) or not _RAT.match(s):
        raise ValueError('not an exact rational string: %s' % json.dumps(s)[:40])
    num, _, den = s.partition('/')
    if den:
        d = int(den)
        if d == 0:
            raise ValueError('zero denominator: %s' % s)
        return Fraction(int(num), d)
    return Fraction(int(num))


def parse_vector(x, length, what):
    if not isinstance(x, list) or len(x) != length:
        raise ValueError('%s is not a list of %d rationals' % (what, length))
    return tuple(parse_rational(c) for c in x)


# ---------------------------------------------------------------- rank

def _int_rows(rows):
    """Scale each rational row by the lcm of its denominators: an integer matrix of the same rank."""
    out = []
    for row in rows:
        den = 1
        for x in row:
            den = den * x.denominator // math.gcd(den, x.denominator)
        out.append([x.numerator * (den // x.denominator) for x in row])
    return out


def rank_integer(rows):
    """Exact rank by fraction-free Gaussian elimination over Python integers."""
    m = [r for r in _int_rows(rows) if any(r)]
    rank = 0
    ncols = len(m[0]) if m else 0
    for c in range(ncols):
        piv = next((i for i in range(rank, len(m)) if m[i][c]), None)
        if piv is None:
            continue
        m[rank], m[piv] = m[piv], m[rank]
        pr = m[rank]
        pv = pr[c]
        for i in range(rank + 1, len(m)):
            r = m[i]
            x = r[c]
            if x:
                r = [pv * a - x * b for a, b in zip(r, pr)]
                g = 0
                for a in r:
                    g = math.gcd(g, a)
                m[i] = [a // g for a in r] if g > 1 else r
        rank += 1
        if rank == len(m):
            break
    return rank


def rank_sympy(rows):
    import sympy
    return sympy.Matrix([[sympy.Rational(x.numerator, x.denominator) for x in row] for row in rows]).rank()


def grasp_rows(contacts, quad, frictionless):
    """The 6 x 3k (mu > 0) or 6 x k (mu = 0) grasp matrix of the quad, as rows of exact rationals."""
    cols = []
    for i in quad:
        p = contacts.points[i]
        if frictionless:
            n = contacts.normals[i]
            cols.append(n + cross(p, n))
        else:  # (e_c, p x e_c) for the unit vectors e_c
            px, py, pz = p
            cols += [(1, 0, 0, 0, pz, -py), (0, 1, 0, -pz, 0, px), (0, 0, 1, py, -px, 0)]
    return [[col[r] for col in cols] for r in range(6)]


class RankCache:
    def __init__(self, contacts, frictionless, use_sympy):
        self.contacts, self.frictionless, self.use_sympy = contacts, frictionless, use_sympy
        self.cache = {}
        self.guarded = 0

    def rank(self, quad):
        key = frozenset(quad)
        r = self.cache.get(key)
        if r is None:
            rows = grasp_rows(self.contacts, sorted(key), self.frictionless)
            if self.use_sympy:
                r = rank_sympy(rows)
            else:
                r = rank_integer(rows)
                if self.guarded < SYMPY_GUARD_QUADS:
                    self.guarded += 1
                    rs = rank_sympy(rows)
                    if rs != r:
                        raise InternalError('rank of quad %s: elimination says %d, sympy says %d'
                                            % (sorted(key), r, rs))
            self.cache[key] = r
        return r


# ---------------------------------------------------------------- certificates

def check_fc(cert, quad, contacts, mu2, ranks):
    """None when the fc certificate is valid, else the reason."""
    forces = cert.get('forces')
    if not isinstance(forces, list):
        return 'no "forces" list'
    if len(forces) != len(quad):
        return '%d forces for %d contacts' % (len(forces), len(quad))
    try:
        fs = [parse_vector(f, 3, 'force %d' % k) for k, f in enumerate(forces)]
    except ValueError as e:
        return str(e)
    frictionless = mu2 == 0
    sf = [0, 0, 0]
    st = [0, 0, 0]
    for k, (i, f) in enumerate(zip(quad, fs)):
        n = contacts.normals[i]
        d = dot(f, n)
        if d <= 0:
            return 'force %d (contact %d) has f.n = %s <= 0' % (k, i, d)
        if frictionless:
            if any(cross(f, n)):
                return 'force %d (contact %d) is not along the normal (mu = 0)' % (k, i)
        else:
            dd = d * d
            if mu2 * dd - (dot(f, f) * contacts.nn[i] - dd) <= 0:  # mu^2 (f.n)^2 - |f x n|^2
                return 'force %d (contact %d) is not strictly inside its friction cone' % (k, i)
        fx, fy, fz = f
        px, py, pz = contacts.points[i]
        sf[0] += fx
        sf[1] += fy
        sf[2] += fz
        st[0] += py * fz - pz * fy  # p x f
        st[1] += pz * fx - px * fz
        st[2] += px * fy - py * fx
    if any(sf):
        return 'no equilibrium: sum of forces = (%s)' % ', '.join(str(x) for x in sf)
    if any(st):
        return 'no equilibrium: sum of torques = (%s)' % ', '.join(str(x) for x in st)
    r = ranks.rank(quad)
    if r != 6:
        return 'grasp map has rank %d < 6' % r
    return None


def check_not_fc(cert, quad, contacts, mu2):
    try:
        v = parse_vector(cert.get('direction'), 6, '"direction"')
    except ValueError as e:
        return str(e)
    if not any(v):
        return 'direction is zero'
    ax, ay, az, bx, by, bz = v
    for i in quad:
        px, py, pz = contacts.points[i]
        u = (ax + by * pz - bz * py, ay + bz * px - bx * pz, az + bx * py - by * px)  # a + b x p
        d = dot(u, contacts.normals[i])
        if d > 0:
            return 'contact %d: u.n = %s > 0' % (i, d)
        dd = d * d
        if mu2 * (dot(u, u) * contacts.nn[i] - dd) > dd:
            return 'contact %d: -u is outside the dual friction cone' % i
    return None


def check_one(cert, contacts, mu2, ranks):
    """(verdict or None, quad or None, reason or None)."""
    if not isinstance(cert, dict):
        return None, None, 'entry is not an object'
    quad = cert.get('quad')
    verdict = cert.get('verdict')
    known = verdict if verdict in VERDICTS else None
    if not isinstance(quad, list) or not all(isinstance(i, int) and not isinstance(i, bool) for i in quad):
        return known, None, '"quad" is not a list of %d integers' % QUAD_LEN
    if len(quad) != QUAD_LEN:
        return known, (quad if len(quad) <= 2 * QUAD_LEN else None), \
            '"quad" has %d %s, not %d' % (len(quad), 'index' if len(quad) == 1 else 'indices', QUAD_LEN)
    if verdict not in VERDICTS:
        return None, quad, 'unknown verdict %s' % json.dumps(verdict)[:40]
    bad = [i for i in quad if not 0 <= i < len(contacts)]
    if bad:
        return verdict, quad, 'index %d out of range 0..%d' % (bad[0], len(contacts) - 1)
    if len(set(quad)) != len(quad):
        return verdict, quad, 'repeated index'
    if verdict == 'undecided':
        return verdict, quad, None
    if verdict == 'fc':
        return verdict, quad, check_fc(cert, quad, contacts, mu2, ranks)
    return verdict, quad, check_not_fc(cert, quad, contacts, mu2)


def load_certificates(path):
    try:
        with open(path, encoding='utf-8') as f:
            doc = json.load(f)
    except FileNotFoundError:
        raise InputError('%s: no such certificate file' % path)
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise InputError('%s: malformed JSON: %s' % (path, e))
    if not isinstance(doc, dict):
        raise InputError('%s: top level is not an object' % path)
    if not isinstance(doc.get('certificates'), list):
        raise InputError('%s: no "certificates" list' % path)
    if not isinstance(doc.get('input'), dict):
        raise InputError('%s: no "input" object' % path)
    try:
        doc['_mu'] = parse_rational(doc.get('mu'))
    except ValueError as e:
        raise InputError('%s: "mu": %s' % (path, e))
    if doc['_mu'] < 0:
        raise InputError('%s: negative "mu"' % path)
    return doc


def locate_contacts(doc, json_path, override):
    if override is not None:
        return override
    name = doc['input'].get('file')
    if not isinstance(name, str) or not name:
        raise InputError('%s: no input.file (give --contacts PATH)' % json_path)
    if os.path.isfile(name):
        return name
    beside = os.path.join(os.path.dirname(os.path.abspath(json_path)), name)
    if os.path.isfile(beside):
        return beside
    raise InputError('contacts file %s not found (as given, nor beside %s)' % (name, json_path))


def file_mismatches(doc, contacts, contacts_path):
    out = []
    if doc['_mu'] != contacts.mu:
        out.append('certificate mu %s differs from the contacts file mu %s = %s (%s)'
                   % (doc.get('mu'), float(contacts.mu).hex(), contacts.mu, contacts_path))
    inp = doc['input']
    if 'dim' in inp and inp['dim'] != 3:
        out.append('input.dim is %s, the contacts file has dim 3' % json.dumps(inp['dim']))
    if 'n' in inp and (not isinstance(inp['n'], int) or isinstance(inp['n'], bool) or inp['n'] != len(contacts)):
        out.append('input.n is %s, the contacts file has %d contacts' % (json.dumps(inp['n']), len(contacts)))
    if 'object' in inp and inp['object'] != contacts.name:
        out.append('input.object is %s, the contacts file has object %s' % (json.dumps(inp['object']), contacts.name))
    return out


def _is_count(x):
    return isinstance(x, int) and not isinstance(x, bool) and x >= 0


def load_compare_json(path):
    """The JSON of `fcv compare ... --json PATH`, with the keys the coverage check needs."""
    try:
        with open(path, encoding='utf-8') as f:
            doc = json.load(f)
    except FileNotFoundError:
        raise InputError('%s: no such compare JSON' % path)
    except (OSError, UnicodeDecodeError, ValueError) as e:
        raise InputError('%s: malformed compare JSON: %s' % (path, e))
    if not isinstance(doc, dict):
        raise InputError('%s: compare JSON top level is not an object' % path)
    inp = doc.get('input')
    if not isinstance(inp, dict) or not _is_count(inp.get('n')):
        raise InputError('%s: compare JSON has no "input" object with an integer "n"' % path)
    if not _is_count(doc.get('queries')):
        raise InputError('%s: compare JSON has no integer "queries"' % path)
    if not isinstance(doc.get('oracle'), str):
        raise InputError('%s: compare JSON has no "oracle" name' % path)
    for k in ('oracle_fc', 'oracle_not_fc', 'oracle_undecided'):
        if (k == 'oracle_fc' or k in doc) and not _is_count(doc.get(k)):
            raise InputError('%s: compare JSON has no integer "%s"' % (path, k))
    if 'sample' in doc and not isinstance(doc['sample'], dict):
        raise InputError('%s: compare JSON "sample" is not an object' % path)
    return doc


def quad_key(quad, n):
    """The quad as a sorted tuple when it is 4 distinct in-range indices, else None."""
    if quad is None or len(quad) != QUAD_LEN or len(set(quad)) != QUAD_LEN or not all(0 <= i < n for i in quad):
        return None
    return tuple(sorted(quad))


def _fmt_quad(key):
    return '[%s]' % ', '.join(str(i) for i in key)


def compare_mismatches(cmp, doc, contacts, keys, counts, total):
    """Disagreements between the certificates and the compare JSON of the same run (see COVERAGE).

    keys: the sorted-tuple key (or None) of every certificate, in file order; counts: claimed verdict counts."""
    out = []
    n = len(contacts)
    ci, di = cmp['input'], doc['input']
    if ci['n'] != n:
        out.append('compare JSON input.n is %d, the contacts file has %d contacts' % (ci['n'], n))
    if 'dim' in ci and ci['dim'] != 3:
        out.append('compare JSON input.dim is %s, not 3' % json.dumps(ci['dim']))
    for k in ('object', 'file'):
        if k in ci and k in di and ci[k] != di[k]:
            out.append('compare JSON input.%s is %s, the certificate file has %s'
                       % (k, json.dumps(ci[k]), json.dumps(di[k])))
    if 'mu' in ci:
        want = float(contacts.mu)  # the double the file holds; fcv writes it so that it reads back exactly
        if not isinstance(ci['mu'], (int, float)) or isinstance(ci['mu'], bool) or float(ci['mu']) != want:
            out.append('compare JSON input.mu is %s, the contacts file mu is %s' % (json.dumps(ci['mu']), repr(want)))
    if cmp['queries'] != total:
        out.append('compare JSON has %d queries, the certificate file has %d certificates' % (cmp['queries'], total))
    sample = cmp.get('sample')
    if sample is not None and 'count' in sample and sample['count'] != total:
        out.append('compare JSON sample.count is %s, the certificate file has %d certificates'
                   % (json.dumps(sample['count']), total))
    seen = {}
    for key in keys:
        if key is not None:
            seen[key] = seen.get(key, 0) + 1
    dups = [(key, c) for key, c in seen.items() if c > 1]
    if dups:
        out.append('%d quadruples have more than one certificate (%d certificates too many)'
                   % (len(dups), sum(c - 1 for _, c in dups)))
        for key, c in dups[:5]:
            out.append('quadruple %s has %d certificates' % (_fmt_quad(key), c))
    if sample is None:  # all C(n, 4) quadruples were compared: each needs exactly one certificate
        every = math.comb(n, QUAD_LEN)
        missing = every - len(seen)  # seen holds only 4-subsets of range(n)
        if missing:
            out.append('%d of the C(%d, 4) = %d quadruples have no certificate (the compare JSON has no "sample": '
                       'all quadruples were compared)' % (missing, n, every))
            if every <= MAX_MISSING_SCAN:
                shown = 0
                for key in itertools.combinations(range(n), QUAD_LEN):
                    if key not in seen:
                        out.append('quadruple %s has no certificate' % _fmt_quad(key))
                        shown += 1
                        if shown == 5:
                            break
    if cmp['oracle'] != 'complete':
        out.append('compare JSON oracle is %s; fcv writes certificates only for the oracle "complete"'
                   % json.dumps(cmp['oracle']))
    else:
        for verdict, k in (('fc', 'oracle_fc'), ('not-fc', 'oracle_not_fc'), ('undecided', 'oracle_undecided')):
            if k in cmp and cmp[k] != counts[verdict]:
                out.append('compare JSON has %s %d, the certificate file has %d "%s" certificates'
                           % (k, cmp[k], counts[verdict], verdict))
    return out


def run(json_path, contacts_override=None, quiet=False, use_sympy=False, out=sys.stdout, err=sys.stderr,
        max_undecided=0, compare_json=None, expect_invalid=False):
    doc = load_certificates(json_path)
    cmp = load_compare_json(compare_json) if compare_json is not None else None
    cpath = locate_contacts(doc, json_path, contacts_override)
    contacts = read_contacts(cpath)
    mismatches = file_mismatches(doc, contacts, cpath)
    mu = contacts.mu  # equal to doc['_mu'] unless reported as a mismatch
    mu2 = mu * mu
    ranks = RankCache(contacts, mu == 0, use_sympy)
    counts = {'fc': 0, 'not-fc': 0, 'undecided': 0}
    invalid = []
    keys = []
    certs = doc['certificates']
    total = len(certs)
    for k, cert in enumerate(certs, 1):
        verdict, quad, reason = check_one(cert, contacts, mu2, ranks)
        if verdict is not None:
            counts[verdict] += 1
        if cmp is not None:
            keys.append(quad_key(quad, len(contacts)))
        if reason is not None:
            invalid.append((k - 1, quad, reason))
        if not quiet and k % PROGRESS_EVERY == 0:
            print('check_certificates: %d/%d certificates, %d invalid' % (k, total, len(invalid)),
                  file=err, flush=True)
    print('checked %d certificates: fc %d, not-fc %d, undecided %d; invalid %d'
          % (total, counts['fc'], counts['not-fc'], counts['undecided'], len(invalid)), file=out)
    cmp_mismatches = compare_mismatches(cmp, doc, contacts, keys, counts, total) if cmp is not None else []
    for m in mismatches:
        print('invalid: file: %s' % m, file=out)
    for m in cmp_mismatches[:MAX_COMPARE_LINES]:
        print('invalid: compare: %s' % m, file=out)
    for idx, quad, reason in ([] if expect_invalid else invalid[:MAX_INVALID_LINES]):
        if quad is None:
            print('invalid: entry %d: %s' % (idx, reason), file=out)
        else:
            print('invalid: quad [%s]: %s' % (', '.join(str(i) for i in quad), reason), file=out)
    too_many = counts['undecided'] > max_undecided
    if too_many:
        print('too many undecided: %d > %d (--max-undecided)' % (counts['undecided'], max_undecided), file=out)
    if expect_invalid:
        # claims the oracle refuted: every certificate must fail (a valid one would prove the oracle wrong)
        valid = total - len(invalid)
        if valid:
            print('expected every certificate to be invalid: %d of %d are valid' % (valid, total), file=out)
        return 1 if valid or mismatches or cmp_mismatches else 0
    return 1 if invalid or mismatches or cmp_mismatches or too_many else 0


def _count_arg(text):
    try:
        v = int(text)
    except ValueError:
        v = -1
    if v < 0:
        raise argparse.ArgumentTypeError('not a non-negative integer: %r' % text)
    return v


def main(argv=None):
    ap = argparse.ArgumentParser(description='Exact re-verification of fcv force-closure certificates.')
    ap.add_argument('certificates', help='certificate JSON written by fcv compare --certificates')
    ap.add_argument('--contacts', help='the contacts file (default: input.file of the JSON)')
    ap.add_argument('--compare-json', metavar='PATH',
                    help='the JSON of the same fcv compare run (--json PATH): check that the certificates cover '
                         'exactly its queries')
    ap.add_argument('--max-undecided', metavar='N', type=_count_arg, default=0,
                    help='fail when more than N certificates are "undecided" (default 0)')
    ap.add_argument('--expect-invalid', action='store_true',
                    help='succeed only when every certificate is invalid (claims the oracle refuted)')
    ap.add_argument('--quiet', action='store_true', help='no progress on stderr')
    ap.add_argument('--sympy-rank', action='store_true', help='rank every quad with sympy.Matrix.rank')
    args = ap.parse_args(argv)
    if hasattr(sys, 'set_int_max_str_digits'):
        sys.set_int_max_str_digits(0)  # exact rationals may have long numerators
    try:
        return run(args.certificates, args.contacts, args.quiet, args.sympy_rank,
                   max_undecided=args.max_undecided, compare_json=args.compare_json,
                   expect_invalid=args.expect_invalid)
    except (InputError, InternalError) as e:
        print('check_certificates: %s' % e, file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
