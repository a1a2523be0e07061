#!/usr/bin/env python3
"""Generate fcv's exact-geometry 2D corpus (docs/exact-geometry.md): the objects of corpus/2d with every contact
point exactly on the object's boundary as stored and every normal exactly the boundary's inward normal direction
there (not unit length), checked in rational arithmetic (fractions.Fraction) before a file is written.

For each object two files are written, 200 contacts each, at the same boundary parameters:
  OUTDIR/NAME.contacts       object NAME-exact: the exact geometry (exact points, exact non-unit normals);
  OUTDIR/unit/NAME.contacts  object NAME-exact-unit: the same points, each normal divided by its length in mpmath
                             (256 bits) and rounded once to nearest: what a planner storing unit normals holds.
The judge on the first file is the physical truth; the judge on the second counts what rounding the unit normals
alone changes (the input faults of docs/exact-geometry.md).

Why the objects differ from corpus/2d by a few 1e-7 at most (the "exact variant"):
- circle, donut, ellipse: a point of a circle x^2 + y^2 = r^2 with dyadic coordinates is, after scaling by a power of
  two, an integer point of X^2 + Y^2 = R^2. If R is a power of two times primes = 3 (mod 4) only (r = 3/4: R = 3 * 2^k)
  the only such points are the four axis points; R must be a product of primes = 1 (mod 4) (then there are
  4 * prod(2 e_i + 1) of them). So the circle's radius is R / 2^21 with R = 1575425 = 5^2 * 29 * 41 * 53 (540 lattice
  points, radius 0.75121), the donut's radii R / 2^21 and R / 2^22 with R = 1887925 = 5^2 * 13 * 37 * 157 (540 each,
  0.90023 and 0.45011), and the ellipse is x = 9 X / 2^24, y = 5 Y / 2^24 on the circle of R = 1676285
  = 5 * 13 * 17 * 37 * 41 (972 points): semi-axes 9R/2^24 = 0.89923 and 5R/2^24 = 0.49957, ratio exactly 9/5 as
  corpus/2d's 0.9 : 0.5. (Power-of-two semi-axes, as first asked, admit only the four vertices as dyadic points:
  x^2/4^i + y^2/4^j = 1 scales to U^2 + V^2 = 4^k, whose integer solutions are trivial.) A sampled angle takes the
  nearest lattice point not yet taken (angles in mpmath); normal = centre - point (circle, outer donut boundary),
  point - centre (the hole), -(5X, 9Y) = -(x / a^2, y / b^2) * (45 R^2 / 2^24) for the ellipse (its exact gradient
  direction). The circle's centre is corpus/2d's (1/10, -7/100) rounded to the 2^-21 grid, so it stays off the origin.
- polygons: the vertices are rounded to the 2^-24 grid (exact ones stay), which keeps the mirror and central
  symmetries of the ideal shapes (opposite sides of the hexagon and rectangle stay exactly parallel). The tilted
  rectangle is the exact similarity (x, y) -> s (x - y, x + y), s = 2896 / 4096 (so a rotation by exactly 45 degrees
  and a scaling by sqrt(2) s = 0.99989) of [-a, a] x [-1/2, 1/2], a = 3277 / 4096: its sides are exactly
  perpendicular. A point is a + t (b - a) on a side [a, b] with t = (2k + 1) / 2^27 (never a vertex), so it is on the
  2^-51 grid and a double; the normal is the side's left perpendicular (-(b_y - a_y), b_x - a_x) (sides
  counter-clockwise), exactly, its length the side's.
- superellipse: left out. |x/a|^4 + |y/b|^4 = 1 has no rational point but its four vertices for any rational a, b
  (x/a, y/b rational would solve u^4 + v^4 = 1, which Fermat proved has only the trivial solutions), so no contact
  point can lie on it exactly.
Sampling: corpus/2d's seeds and draws (random.Random(20261213 + index), the same index per object), an edge by
length and t uniform along it for polygons, an angle uniform for curves; contacts sorted by boundary parameter.

Each file's header carries its geometry as one machine-readable comment line (docs/exact-geometry.md), which
scripts/check_exact_geometry.py states the forms and re-checks the stored files; the same check runs on every
contact here before it is written.

usage: gen_corpus_2d_exact.py [OUTDIR] [--count N]   (default: corpus/2d-exact next to this script's parent,
       N = 200; smaller counts are for tests)
"""
import functools
import math
import os
import random
import sys
from fractions import Fraction as F

import mpmath
from mpmath import mp, mpf

import check_exact_geometry
from corpus_common import circle_lattice, dbl, exact_double, exact_header, fmpf, generator_args, hexa, pick

mp.prec = 256
N = 200
SEED = 20261213
GRID = 24  # polygon vertices on the 2^-GRID grid
TBITS = 27  # t = (2k + 1) / 2^TBITS


@functools.lru_cache(maxsize=None)
def lattice(R):
    """Every integer point of X^2 + Y^2 = R^2 as (angle in [0, 2pi), X, Y), sorted by angle (angles in mpmath)."""
    return sorted((mpmath.atan2(Y, X) % (2 * mp.pi), X, Y) for X, Y in circle_lattice(R))


def nearest_free(points, taken, theta):
    """The lattice point (angle, X, Y) nearest to angle theta (mpf) that is not taken yet."""
    def dist(a):
        d = abs(a - theta) % (2 * mp.pi)
        return min(d, 2 * mp.pi - d)
    best = min((p for p in points if (p[1], p[2]) not in taken), key=lambda p: dist(p[0]))
    taken.add((best[1], best[2]))
    return best


# ---- samplers: sample(rng) -> (param, px, py, nx, ny), Fractions; every one draws as corpus/2d's does ----

def curve_exact(R, m, alpha=1, beta=1, cx=F(0), cy=F(0)):
    """The circle (alpha = beta = 1) or ellipse x = cx + alpha X / 2^m, y = cy + beta Y / 2^m over the integer points
    of X^2 + Y^2 = R^2. -(x / A^2, y / B^2) with A = alpha R / 2^m, B = beta R / 2^m (the inward gradient direction) is a
    positive multiple of -(beta X, alpha Y): that is the normal (centre - point for the circle)."""
    pts, taken, s = lattice(R), set(), F(1, 2 ** m)

    def sample(rng):
        u = mpf(rng.random())
        a, X, Y = nearest_free(pts, taken, 2 * mp.pi * u)
        return (float(a), cx + alpha * X * s, cy + beta * Y * s, -beta * X * s, -alpha * Y * s)
    return sample


def donut_exact(R, m):
    outer_pts, inner_pts = lattice(R), lattice(R)
    t_out, t_in = set(), set()
    ro, ri = R / mpf(2 ** m), R / mpf(2 ** (m + 1))

    def sample(rng):
        pick = mpf(rng.random()) * (ro + ri)  # boundary chosen by length, as corpus/2d
        outer = pick < ro
        u = mpf(rng.random())
        a, X, Y = nearest_free(outer_pts if outer else inner_pts, t_out if outer else t_in, 2 * mp.pi * u)
        if outer:
            s = F(1, 2 ** m)
            return (float(a), X * s, Y * s, -X * s, -Y * s)
        s = F(1, 2 ** (m + 1))
        return (1 + float(a), X * s, Y * s, X * s, Y * s)
    return sample


def polygon_exact(verts):
    """verts counter-clockwise, Fractions on a dyadic grid."""
    edges = []
    for k in range(len(verts)):
        (ax, ay), (bx, by) = verts[k], verts[(k + 1) % len(verts)]
        length = mpmath.sqrt(fmpf((bx - ax) ** 2 + (by - ay) ** 2))
        edges.append((ax, ay, bx, by, length))
    total = sum(e[4] for e in edges)

    def sample(rng):
        u = mpf(rng.random()) * total
        r = rng.random()
        t = F(2 * math.floor(r * 2 ** (TBITS - 1)) + 1, 2 ** TBITS)
        k = pick(u, [e[4] for e in edges])
        ax, ay, bx, by, _ = edges[k]
        return (k + float(t), ax + t * (bx - ax), ay + t * (by - ay), -(by - ay), bx - ax)
    return sample


def on_grid(x, bits=GRID):
    """x (mpf or Fraction) rounded to the nearest multiple of 2^-bits (ties to even: symmetric in x -> -x)."""
    q = F(int(mpmath.nint(mpf(x) * 2 ** bits))) if not isinstance(x, F) else F(round(x * 2 ** bits))
    return q / 2 ** bits


def grid_poly(verts):
    return [(on_grid(x), on_grid(y)) for x, y in verts]


def regular(nv, radius):
    return [(radius * mpmath.cos(2 * mp.pi * k / nv), radius * mpmath.sin(2 * mp.pi * k / nv)) for k in range(nv)]


def star(points, r_out, r_in):
    return [((r_out if k % 2 == 0 else r_in) * mpmath.cos(mp.pi / 2 + mp.pi * k / points),
             (r_out if k % 2 == 0 else r_in) * mpmath.sin(mp.pi / 2 + mp.pi * k / points)) for k in range(2 * points)]


def random_polygon(seed, nv):  # corpus/2d's 9-gon: vertices rounded to doubles there, to the grid here
    rng = random.Random(seed)
    angles = sorted(rng.random() for _ in range(nv))
    return [(dbl(r * mpmath.cos(2 * mp.pi * a)), dbl(r * mpmath.sin(2 * mp.pi * a)))
            for a, r in ((a, mpf(0.5) + mpf(rng.random()) / 2) for a in angles)]


def tilted_rectangle():
    a, b, s = F(3277, 4096), F(1, 2), F(2896, 4096)
    rect = [(-a, -b), (a, -b), (a, b), (-a, b)]
    return [(s * (x - y), s * (x + y)) for x, y in rect]


RECT = [('-0.8', '-0.5'), ('0.8', '-0.5'), ('0.8', '0.5'), ('-0.8', '0.5')]
L_SHAPE = [('-0.6', '-0.6'), ('0.6', '-0.6'), ('0.6', '-0.1'), ('-0.1', '-0.1'), ('-0.1', '0.6'), ('-0.6', '0.6')]


def dec(verts):
    return [(mpf(x), mpf(y)) for x, y in verts]


# (name, index into corpus/2d's seed order, definition, geometry, sampler); the superellipse (index 8) is left out
def objects():
    ccx, ccy = on_grid(mpf(1) / 10, 21), on_grid(mpf(-7) / 100, 21)
    out = [
        ('circle', 0, 'Circle of radius R/2^21, R = 1575425 = 5^2*29*41*53 (0.75121), centre (1/10, -7/100) rounded '
         'to the 2^-21 grid; points: the 540 integer points of X^2 + Y^2 = R^2, scaled; normal = centre - point.',
         ('circle', ccx, ccy, F(1575425, 2 ** 21) ** 2), curve_exact(1575425, 21, cx=ccx, cy=ccy)),
        ('ellipse', 1, 'Ellipse x = 9X/2^24, y = 5Y/2^24 over the 972 integer points of X^2 + Y^2 = R^2, R = 1676285 '
         '= 5*13*17*37*41: semi-axes 9R/2^24 = 0.89923, 5R/2^24 = 0.49957; normal = -(5X, 9Y)/2^24, the exact '
         'inward gradient direction.',
         ('ellipse', F(9 * 1676285, 2 ** 24) ** 2, F(5 * 1676285, 2 ** 24) ** 2), curve_exact(1676285, 24, alpha=9, beta=5)),
        ('donut', 2, 'Annulus centred at the origin, radii R/2^21 and R/2^22, R = 1887925 = 5^2*13*37*157 (0.90023 '
         'and 0.45011); points on each: its 540 integer points, scaled; normals: centre - point (outer), point - '
         'centre (the hole); boundary chosen by length.',
         ('annulus', F(0), F(0), F(1887925, 2 ** 21) ** 2, F(1887925, 2 ** 22) ** 2), donut_exact(1887925, 21)),
        ('hexagon', 3, 'Regular hexagon on the unit circle, vertices at 0, 60, ..., 300 degrees rounded to the '
         '2^-24 grid (opposite sides exactly parallel).', grid_poly(regular(6, mpf(1))), None),
        ('rectangle', 4, 'Axis-aligned rectangle [-0.8, 0.8] x [-0.5, 0.5], vertices rounded to the 2^-24 grid.',
         grid_poly(dec(RECT)), None),
        ('rectangle-tilted', 5, 'The rectangle [-a, a] x [-1/2, 1/2], a = 3277/4096, mapped by (x, y) -> s (x - y, '
         'x + y), s = 2896/4096: rotated by exactly 45 degrees, scaled by sqrt(2) s = 0.99989; sides exactly '
         'perpendicular.', tilted_rectangle(), None),
        ('star', 6, 'Five-pointed star polygon, outer radius 1, inner 0.4, a point at 90 degrees; vertices rounded to '
         'the 2^-24 grid (mirror symmetric).', grid_poly(star(5, mpf(1), mpf('0.4'))), None),
        ('l-shape', 7, 'L-shaped hexagon (-0.6,-0.6) (0.6,-0.6) (0.6,-0.1) (-0.1,-0.1) (-0.1,0.6) (-0.6,0.6), '
         'vertices rounded to the 2^-24 grid.', grid_poly(dec(L_SHAPE)), None),
        ('random-polygon', 9, "corpus/2d's star-shaped 9-gon (random.Random(77)), vertices rounded to the 2^-24 grid.",
         [(on_grid(F(x)), on_grid(F(y))) for x, y in random_polygon(77, 9)], None),
    ]
    res = []
    for name, index, definition, geometry, sampler in out:
        if sampler is None:  # a polygon: geometry is its vertex list
            sampler = polygon_exact(geometry)
            geometry = ('polygon',) + tuple(c for v in geometry for c in v)
        res.append((name, index, definition, geometry, sampler))
    return res


# ---- the rational check: scripts/check_exact_geometry.py's rules, on every contact before it is written ----

def check_contact(geometry, p, n):
    kind, *g = geometry
    check_exact_geometry.check_contact((kind, tuple(g)), p, n)


def unit_rounded(nx, ny):
    r = mpmath.sqrt(fmpf(nx * nx + ny * ny))
    return dbl(fmpf(nx) / r), dbl(fmpf(ny) / r)


def geometry_line(geometry):
    return '# geometry ' + geometry[0] + ''.join(' ' + hexa(exact_double(v, geometry[0])) for v in geometry[1:])


def render(name, index, definition, geometry, sampler, unit, count=N):
    seed = SEED + index
    rng = random.Random(seed)
    samples = sorted(sampler(rng) for _ in range(count))
    obj = name + ('-exact-unit' if unit else '-exact')
    lines = exact_header('gen_corpus_2d_exact.py', 2, name, unit, definition, geometry_line(geometry), count,
                         "# sampling seed random.Random(%d) (corpus/2d's for %s)" % (seed, name))
    lines += ['fcv-contacts 1', 'object ' + obj, 'dim 2', 'mu 0x0p+0', 'count %d' % count]
    for _, px, py, nx, ny in samples:
        check_contact(geometry, (px, py), (nx, ny))
        x = [exact_double(v, name) for v in (px, py, nx, ny)]
        if unit:
            x[2:] = unit_rounded(nx, ny)
        lines.append(' '.join(hexa(v) for v in x))
    return '\n'.join(lines) + '\n'


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    out, count = generator_args(argv, 'gen_corpus_2d_exact.py', os.path.join(here, '..', 'corpus', '2d-exact'), 540, N)
    for unit in (False, True):
        for name, index, definition, geometry, sampler in objects():  # fresh samplers per file (they remember)
            path = os.path.join(out, 'unit' if unit else '', name + '.contacts')
            with open(path, 'w', encoding='utf-8', newline='\n') as f:
                f.write(render(name, index, definition, geometry, sampler, unit, count))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
