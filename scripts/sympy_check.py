#!/usr/bin/env python3
"""Independent cross-check of fcv's exact verdicts with sympy (shares no code with the C++ tiers).

Reads contacts files itself (hex floats with float.fromhex, decimals with Python's correctly rounded float()),
turns every double into the exact rational it denotes, builds the planar wrenches (n_x, n_y, p_x n_y − p_y n_x)
in sympy Rationals, and decides force closure as linear algebra: the 3×4 wrench matrix has rank 3 and its
one-dimensional null space is spanned by a vector whose entries are all non-zero and of one sign.  The model is
frictionless, so only dim 2 files with mu 0 are accepted.
Then it runs `fcv classify FILE --method M --quads Q` for each method M of --methods on K sampled quadruples per
file and compares verdict by verdict.

With --enumerate-methods M1,M2 it also runs `fcv enumerate FILE --method M --out OUT` for each of those methods
and compares the FC quadruples listed in OUT (one "i j k l" line per FC quadruple, 0 <= i < j < k < l < n, in
lexicographic order) with sympy's verdict on EVERY one of the C(n, 4) quadruples of the file: a quadruple listed
but not FC, one FC but not listed, a malformed line or a line out of lexicographic order (a repeated quadruple
included) is a mismatch, printed as `MISMATCH FILE enumerate METHOD ...`.  Every file must then have n <=
--enumerate-max-n (default 14, C(14, 4) = 1001 quadruples); a larger file is bad usage.

usage: sympy_check.py FCV_BIN [--per-object K] [--seed S] [--methods exact,quickhull]
                      [--enumerate-methods M1,M2] [--enumerate-max-n N] FILE...
exit status 0 when every verdict matches, 1 on any mismatch, 2 on bad usage or input (or when fcv fails).
"""
import argparse
import itertools
import math
import os
import random
import re
import subprocess
import sys
import tempfile
from fractions import Fraction

import sympy


ENUMERATE_MAX_N = 14
_INDEX = re.compile(r'(?:0|[1-9][0-9]*)\Z')  # a 0-based index as fcv writes it (%u)
MAX_MISMATCH_LINES = 10


class InputError(Exception):
    """Bad usage or a malformed contacts file: exit status 2."""


def parse_double(tok):
    x = float.fromhex(tok) if 'x' in tok.lower() else float(tok)
    return Fraction(x)  # exact: the double's own rational value (ValueError/OverflowError on nan, inf, junk)


def read_contacts(path):
    try:
        with open(path, encoding='utf-8') as f:
            rows = []
            header = {}
            for lineno, raw in enumerate(f, 1):
                line = raw.split('#', 1)[0].split()
                if not line:
                    continue
                if line[0] in ('fcv-contacts', 'object', 'dim', 'mu', 'count') and 'count' not in header:
                    if len(line) != 2:
                        raise InputError('%s:%d: expected "%s VALUE"' % (path, lineno, line[0]))
                    header[line[0]] = line[1]
                    if line[0] == 'dim' and line[1] != '2':
                        raise InputError('%s:%d: dim %s: expected a dim 2 file' % (path, lineno, line[1]))
                    continue
                try:
                    vals = [parse_double(tok) for tok in line]
                except (ValueError, OverflowError) as e:
                    raise InputError('%s:%d: %s' % (path, lineno, e))
                if len(vals) != 4:
                    raise InputError('%s:%d: expected 4 numbers (px py nx ny), got %d' % (path, lineno, len(vals)))
                rows.append(vals)
    except OSError as e:
        raise InputError('%s: cannot read: %s' % (path, e))
    if header.get('dim') != '2' or 'count' not in header or not header['count'].isdigit() \
            or len(rows) != int(header['count']):
        raise InputError('%s: expected a dim 2 file with count rows' % path)
    try:
        mu = parse_double(header.get('mu', ''))
    except (ValueError, OverflowError):
        raise InputError('%s: bad or missing mu' % path)
    if mu != 0:
        raise InputError('%s: mu %s: the sympy model is frictionless (mu 0 only)' % (path, header['mu']))
    return rows


def wrench(c):
    px, py, nx, ny = (sympy.Rational(v.numerator, v.denominator) for v in c)
    return [nx, ny, px * ny - py * nx]


def exact_fc(ws):
    m = sympy.Matrix(3, 4, lambda r, c: ws[c][r])
    if m.rank() != 3:
        return False
    (v,) = m.nullspace()
    signs = {sympy.sign(x) for x in v}
    return signs == {1} or signs == {-1}


class Truth:
    """sympy's verdict per quadruple of one file, computed once per quadruple."""

    def __init__(self, rows):
        self.ws = [wrench(c) for c in rows]
        self.memo = {}

    def __call__(self, q):
        t = self.memo.get(q)
        if t is None:
            t = self.memo[q] = exact_fc([self.ws[i] for i in q])
        return t


def parse_quad_list(text, n):
    """The quadruples of an enumerate output, in file order, and the problems of its lines.

    (quads, problems): quads holds every well-formed line's quadruple; problems names each malformed line, each
    line not strictly after the previous well-formed one in lexicographic order (so a repeated quadruple too)."""
    quads, problems = [], []
    prev = None
    lines = text.split('\n')
    if lines[-1] == '':
        lines.pop()  # after the final newline
    for lineno, raw in enumerate(lines, 1):
        tok = raw.split()
        if len(tok) != 4 or not all(_INDEX.match(t) for t in tok):
            problems.append('line %d: %r is not a quadruple "i j k l"' % (lineno, raw[:60]))
            continue
        q = tuple(int(t) for t in tok)
        if not (q[0] < q[1] < q[2] < q[3] < n):
            problems.append('line %d: %s is not 0 <= i < j < k < l < n = %d' % (lineno, q, n))
            continue
        if prev is not None and q <= prev:
            problems.append('line %d: %s %s %s' % (lineno, q, 'repeats' if q == prev else 'is not after', prev))
        else:
            prev = q
        quads.append(q)
    return quads, problems


def enumerate_mismatches(text, n, truth):
    """Every disagreement between an `fcv enumerate` output and sympy's verdict on all C(n, 4) quadruples.

    text: the OUT file's content; truth(q) -> bool: sympy's verdict on the sorted quadruple q.  Returns a list
    of lines, each naming the quadruple (or the output line) at fault; empty when the output is exactly the
    lexicographic list of sympy's FC quadruples."""
    listed, out = parse_quad_list(text, n)
    listed = set(listed)
    for q in itertools.combinations(range(n), 4):
        t = truth(q)
        if q in listed and not t:
            out.append('%s listed as FC, sympy says not FC' % (q,))
        elif t and q not in listed:
            out.append('%s not listed, sympy says FC' % (q,))
    return out


def method_list(text, option):
    ms = text.split(',') if text else []
    if any(not m for m in ms):
        raise InputError('%s: empty method name in %r' % (option, text))
    return ms


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument('fcv')
    ap.add_argument('files', nargs='+')
    ap.add_argument('--per-object', type=int, default=1000)
    ap.add_argument('--seed', type=int, default=2026)
    ap.add_argument('--methods', default='exact,quickhull')
    ap.add_argument('--enumerate-methods', default='',
                    help='also compare `fcv enumerate --method M` on all quadruples of each file, for these methods')
    ap.add_argument('--enumerate-max-n', type=int, default=ENUMERATE_MAX_N,
                    help='largest n of a file given with --enumerate-methods (default %d)' % ENUMERATE_MAX_N)
    a = ap.parse_args(argv[1:])
    try:
        return check(a)
    except InputError as e:
        print('sympy_check: %s' % e, file=sys.stderr)
        return 2


def check(a):
    methods = method_list(a.methods, '--methods')
    enum_methods = method_list(a.enumerate_methods, '--enumerate-methods')
    contacts = {path: read_contacts(path) for path in sorted(a.files)}
    if enum_methods:
        big = [(path, len(rows)) for path, rows in contacts.items() if len(rows) > a.enumerate_max_n]
        if big:
            raise InputError('%s: n = %d > %d: too many quadruples for the all-quadruple enumerate check '
                             '(--enumerate-max-n)' % (big[0][0], big[0][1], a.enumerate_max_n))
    rng = random.Random(a.seed)
    total = fc = mismatches = enum_total = 0
    for path, rows in contacts.items():
        n = len(rows)
        sympy_fc = Truth(rows)
        quads = sorted(tuple(sorted(rng.sample(range(n), 4))) for _ in range(a.per_object))
        truth = [sympy_fc(q) for q in quads]
        with tempfile.NamedTemporaryFile('w', suffix='.quads', delete=False) as qf:
            qf.write(''.join('%d %d %d %d\n' % q for q in quads))
        try:
            for method in methods:
                out = subprocess.run([a.fcv, 'classify', path, '--method', method, '--quads', qf.name],
                                     capture_output=True, text=True)
                if out.returncode != 0:
                    sys.stderr.write(out.stderr)
                    return 2
                got = [line.split() for line in out.stdout.splitlines()]
                for q, t, g in zip(quads, truth, got):
                    if tuple(int(x) for x in g[:4]) != q or (g[4] == '1') != t:
                        mismatches += 1
                        if mismatches <= MAX_MISMATCH_LINES:
                            print('MISMATCH %s %s %s: sympy %s, fcv %s' % (path, method, q, t, g))
                if len(got) != len(quads):
                    mismatches += 1
                    print('MISMATCH %s %s: %d verdicts for %d quadruples' % (path, method, len(got), len(quads)))
        finally:
            os.unlink(qf.name)
        total += len(quads)
        fc += sum(truth)
        print('sympy_check: %-40s %5d quadruples, %5d FC' % (path, len(quads), sum(truth)))
        for method in enum_methods:
            fd, out_path = tempfile.mkstemp(suffix='.quads')
            os.close(fd)
            try:
                out = subprocess.run([a.fcv, 'enumerate', path, '--method', method, '--out', out_path, '--quiet'],
                                     capture_output=True, text=True)
                if out.returncode != 0:
                    sys.stderr.write(out.stderr)
                    return 2
                with open(out_path, encoding='utf-8', errors='replace') as f:
                    text = f.read()
            finally:
                os.unlink(out_path)
            bad = enumerate_mismatches(text, n, sympy_fc)
            for line in bad:
                mismatches += 1
                if mismatches <= MAX_MISMATCH_LINES:
                    print('MISMATCH %s enumerate %s: %s' % (path, method, line))
            every = math.comb(n, 4)
            print('sympy_check: %-40s enumerate %s: all %d quadruples, %d FC by sympy, %d lines, %d mismatches'
                  % (path, method, every, sum(map(sympy_fc, itertools.combinations(range(n), 4))),
                     text.count('\n'), len(bad)))
            enum_total += every
    enum = (', enumerate %s on all quadruples of each file (%d verdicts)' % (a.enumerate_methods, enum_total)
            if enum_methods else '')
    print('sympy_check: %d quadruples from %d files, %d FC by sympy, methods %s%s: %d mismatches'
          % (total, len(a.files), fc, a.methods, enum, mismatches))
    return 1 if mismatches else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
