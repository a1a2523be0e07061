"""What fcv's corpus generators share (gen_corpus_2d.py, gen_corpus_3d.py and their exact-geometry siblings).

dbl rounds an mpmath number once, to nearest (ties to even), to a double; hexa writes a double exactly as glibc's
C99 %a prints it, so a generated file has the bytes model/contacts_io.cpp's writer (format_contacts) would produce.
The caller sets mpmath's working precision (every generator uses 256 bits) before calling dbl. The exact vector
helpers work on Fractions and mpf alike; exact_double, fmpf, circle_lattice and generator_args serve the
exact-geometry generators (docs/exact-geometry.md).
"""
import functools
import math
import os
import sys

from mpmath import mpf
from mpmath.libmp.libmpf import to_float


def dbl(x):
    """x rounded to the nearest double (ties to even)."""
    return to_float(mpf(x)._mpf_, rnd='n')


def hexa(x):
    """C99 %a as glibc prints it: 0x1.8p-1, 0x1p+0, 0x0p+0, -0x0p+0."""
    if x == 0.0:
        return '-0x0p+0' if str(x).startswith('-') else '0x0p+0'
    h = float.hex(x)  # e.g. '0x1.8000000000000p-1'
    sign = ''
    if h.startswith('-'):
        sign, h = '-', h[1:]
    mant, exp = h[2:].split('p')
    if '.' in mant:
        head, frac = mant.split('.')
        frac = frac.rstrip('0')
        mant = head + ('.' + frac if frac else '')
    e = int(exp)
    return '%s0x%sp%s%d' % (sign, mant, '+' if e >= 0 else '-', abs(e))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def vector_area(poly):
    """Newell: sum of v_i x v_(i+1); for a planar polygon, twice its area times its unit normal (right-hand rule)."""
    s = (0, 0, 0)
    for k in range(len(poly)):
        c = cross(poly[k], poly[(k + 1) % len(poly)])
        s = (s[0] + c[0], s[1] + c[1], s[2] + c[2])
    return s


def fmpf(q):
    """A Fraction as an mpf (to working precision)."""
    return mpf(q.numerator) / q.denominator


def exact_double(q, what):
    """q (a Fraction) as the double equal to it; fails loudly when q is not a double."""
    x = float(q)
    if x != q:
        raise ValueError('%s = %s is not a double' % (what, q))
    return x


@functools.lru_cache(maxsize=None)
def circle_lattice(R):
    """Every integer point (X, Y) of X^2 + Y^2 = R^2, X ascending."""
    pts = []
    for X in range(-R, R + 1):
        y2 = R * R - X * X
        Y = math.isqrt(y2)
        if Y * Y == y2:
            pts.append((X, Y))
            if Y:
                pts.append((X, -Y))
    return pts


def generator_args(argv, prog, default_out, max_count, default_count):
    """[OUTDIR] [--count N] of an exact-geometry generator: (outdir, count), or exits 2 with a usage line."""
    args = argv[1:]
    count = default_count
    if '--count' in args:
        k = args.index('--count')
        if k + 1 >= len(args) or not args[k + 1].isdigit() or not 4 <= int(args[k + 1]) <= max_count:
            sys.stderr.write('%s: --count needs a whole number in 4..%d\n' % (prog, max_count))
            sys.exit(2)
        count = int(args[k + 1])
        del args[k:k + 2]
    if len(args) > 1 or (args and args[0].startswith('-')):
        sys.stderr.write('usage: %s [OUTDIR] [--count N]\n' % prog)
        sys.exit(2)
    out = args[0] if args else default_out
    os.makedirs(os.path.join(out, 'unit'), exist_ok=True)
    return out, count
