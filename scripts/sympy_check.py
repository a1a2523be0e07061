#!/usr/bin/env python3
"""Independent cross-check of fcv's exact verdicts with sympy (shares no code with the C++ tiers).

Reads contacts files itself (hex floats with float.fromhex, decimals with Python's correctly rounded float()),
turns every double into the exact rational it denotes, builds the planar wrenches (n_x, n_y, p_x n_y − p_y n_x)
in sympy Rationals, and decides force closure as linear algebra: the 3×4 wrench matrix has rank 3 and its
one-dimensional null space is spanned by a vector whose entries are all non-zero and of one sign.
Then it runs `fcv classify FILE --method M --quads Q` for each method M and compares verdict by verdict.

usage: sympy_check.py FCV_BIN [--per-object K] [--seed S] [--methods exact,quickhull] FILE...
exit status 0 when every verdict matches, 1 on any mismatch, 2 on bad usage or input.
"""
import argparse
import os
import random
import subprocess
import sys
import tempfile
from fractions import Fraction

import sympy


def read_contacts(path):
    with open(path, encoding='utf-8') as f:
        rows = []
        header = {}
        for lineno, raw in enumerate(f, 1):
            line = raw.split('#', 1)[0].split()
            if not line:
                continue
            if line[0] in ('fcv-contacts', 'object', 'dim', 'mu', 'count') and 'count' not in header:
                header[line[0]] = line[1]
                continue
            vals = []
            for tok in line:
                x = float.fromhex(tok) if 'x' in tok.lower() else float(tok)
                vals.append(Fraction(x))  # exact: the double's own rational value
            rows.append(vals)
    if header.get('dim') != '2' or len(rows) != int(header['count']):
        sys.exit('sympy_check: %s: expected a dim 2 file with count rows' % path)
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


def main(argv):
    ap = argparse.ArgumentParser()
    ap.add_argument('fcv')
    ap.add_argument('files', nargs='+')
    ap.add_argument('--per-object', type=int, default=1000)
    ap.add_argument('--seed', type=int, default=2026)
    ap.add_argument('--methods', default='exact,quickhull')
    a = ap.parse_args(argv[1:])
    rng = random.Random(a.seed)
    total = fc = mismatches = 0
    for path in sorted(a.files):
        rows = read_contacts(path)
        n = len(rows)
        ws = [wrench(c) for c in rows]
        quads = sorted(tuple(sorted(rng.sample(range(n), 4))) for _ in range(a.per_object))
        truth = [exact_fc([ws[i] for i in q]) for q in quads]
        with tempfile.NamedTemporaryFile('w', suffix='.quads', delete=False) as qf:
            qf.write(''.join('%d %d %d %d\n' % q for q in quads))
        try:
            for method in a.methods.split(','):
                out = subprocess.run([a.fcv, 'classify', path, '--method', method, '--quads', qf.name],
                                     capture_output=True, text=True)
                if out.returncode != 0:
                    sys.stderr.write(out.stderr)
                    return 2
                got = [line.split() for line in out.stdout.splitlines()]
                for q, t, g in zip(quads, truth, got):
                    if tuple(int(x) for x in g[:4]) != q or (g[4] == '1') != t:
                        mismatches += 1
                        if mismatches <= 10:
                            print('MISMATCH %s %s %s: sympy %s, fcv %s' % (path, method, q, t, g))
                if len(got) != len(quads):
                    mismatches += 1
                    print('MISMATCH %s %s: %d verdicts for %d quadruples' % (path, method, len(got), len(quads)))
        finally:
            os.unlink(qf.name)
        total += len(quads)
        fc += sum(truth)
        print('sympy_check: %-40s %5d quadruples, %5d FC' % (path, len(quads), sum(truth)))
    print('sympy_check: %d quadruples from %d files, %d FC by sympy, methods %s: %d mismatches'
          % (total, len(a.files), fc, a.methods, mismatches))
    return 1 if mismatches else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
