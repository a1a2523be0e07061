#!/usr/bin/env python3
"""Generate fcv's exact-geometry 3D corpus (docs/exact-geometry.md): the six solids of corpus/3d with every
contact point exactly on the solid's boundary as stored and every normal exactly its inward normal direction there
(not unit length), checked in rational arithmetic (scripts/check_exact_geometry.py's rules) before a file is written.
100 contacts each, mu = tan(10 degrees) rounded to nearest (corpus/3d's mu).

For each solid two files, at the same parameters:
  OUTDIR/NAME.contacts       object NAME-exact: exact points, exact non-unit normals;
  OUTDIR/unit/NAME.contacts  object NAME-exact-unit: the same points, each normal divided by its length in mpmath
                             (256 bits) and rounded once to nearest.

How each solid is made exact:
- polyhedra (tetrahedron, cube, l-prism, polyhedron-18; corpus/3d/meshes/NAME.off): every vertex rounded to the
  2^-24 grid (the first three are dyadic already; polyhedron-18's sqrt(3)/4 is not, and rounding keeps its faces
  planar: the rectangles are vertical, the rest triangles). A face is chosen by area as in corpus/3d; a point is
  v0 + a (v1 - v0) + b (vk - v0) for the face's first vertex v0, its second v1 and the vertex vk that makes the
  largest cross product (an affine frame of two edges, exact), a and b drawn uniformly from the face's bounding
  box in that frame and rounded to the 2^-26 grid, by rejection until the point is strictly inside the face (on no
  edge): p is then on the 2^-50 grid, a double. Normal = minus the face's Newell vector area, scaled by a power of
  two into [1/2, 1) in its largest component (exact).
- sphere: a point of a sphere with dyadic coordinates is, scaled by 2^12, an integer point of X^2 + Y^2 + Z^2 = R^2;
  R = 2047 (odd: an even R has only the points of R/2) gives radius R / 2^12 = 0.49976 and 13,350 lattice points. The
  centre is corpus/3d's (1/10, -7/100, 1/20) rounded to the 2^-12 grid, off the origin. A sampled direction takes the
  nearest lattice point not yet taken (largest dot product in IEEE double; deterministic). Normal = centre - point.
- cylinder: axis z, z in [-1/2, 1/2]; radius R / 2^20 with R = 416585 = 5 * 13^2 * 17 * 29 (0.39729; a product of
  primes = 1 mod 4: 540 integer points on X^2 + Y^2 = R^2); the side's points at the nearest free lattice angle with z on the 2^-27 grid, strictly between the caps; a cap's
  points by rejection on the 2^-26 grid, strictly inside its disc. Normals: -(X, Y, 0) / 2^20 on the side,
  (0, 0, -1) on the top cap, (0, 0, 1) on the bottom one.
Random numbers: corpus/3d's SplitMix64 seeds (20261213 + index) and draw order where the construction allows.

usage: gen_corpus_3d_exact.py [OUTDIR] [--count N]   (default: corpus/3d-exact; N = 100; others for tests)
"""
import functools
import math
import os
import sys
from fractions import Fraction as F

import mpmath
from mpmath import mp, mpf

import check_exact_geometry
from corpus_common import (circle_lattice, cross, dbl, dot, exact_double, exact_header, fmpf, generator_args, hexa,
                           pick, sub, vector_area)
from gen_corpus_3d import MESHES, MU, SEED, SplitMix64, read_off

mp.prec = 256
N = 100
GRID = 24
ABITS = 26


def on_grid(q, bits):
    return F(round(q * 2 ** bits), 2 ** bits)


def pow2_scaled(v):
    """v (Fractions, not all 0) times the power of two that puts its largest |component| into [1/2, 1)."""
    m = max(abs(x) for x in v)
    e = 0
    while m * F(2) ** e >= 1:
        e -= 1
    while m * F(2) ** e < F(1, 2):
        e += 1
    return tuple(x * F(2) ** e for x in v)


def grid_draw(rng, lo, hi, bits):
    """lo + u (hi - lo), u uniform (SplitMix64), rounded down to the 2^-bits grid (exact Fractions)."""
    u = F(rng.next() >> 11, 2 ** 53)
    return F(math.floor((lo + u * (hi - lo)) * 2 ** bits), 2 ** bits)


def polyhedron_exact(verts, faces):
    prepared = []
    for f in faces:
        poly = [verts[i] for i in f]
        out = vector_area(poly)
        v0 = poly[0]
        e1 = sub(poly[1], v0)
        k = max(range(2, len(poly)), key=lambda j: (dot(cross(e1, sub(poly[j], v0)), cross(e1, sub(poly[j], v0))), -j))
        e2 = sub(poly[k], v0)
        # affine coordinates (a, b) of each vertex: solve v - v0 = a e1 + b e2 in the face's plane (exact)
        g11, g12, g22 = dot(e1, e1), dot(e1, e2), dot(e2, e2)
        det = g11 * g22 - g12 * g12
        q = []
        for v in poly:
            d = sub(v, v0)
            r1, r2 = dot(d, e1), dot(d, e2)
            q.append(((r1 * g22 - r2 * g12) / det, (r2 * g11 - r1 * g12) / det))
        box = (min(a for a, _ in q), max(a for a, _ in q), min(b for _, b in q), max(b for _, b in q))
        area = mpmath.sqrt(fmpf(dot(out, out))) / 2
        prepared.append((area, v0, e1, e2, q, box, pow2_scaled(tuple(-x for x in out))))
    total = sum(p[0] for p in prepared)

    def sample(rng):
        _, v0, e1, e2, q, (amin, amax, bmin, bmax), n = prepared[pick(rng.unit() * total, [f[0] for f in prepared])]
        while True:
            a = grid_draw(rng, amin, amax, ABITS)
            b = grid_draw(rng, bmin, bmax, ABITS)
            if check_exact_geometry.inside_polygon_2d(q, (a, b)):
                break
        return tuple(v0[i] + a * e1[i] + b * e2[i] for i in range(3)), n
    return sample


@functools.lru_cache(maxsize=None)
def lattice3(R):
    pts = []
    for X in range(-R, R + 1):
        r1 = R * R - X * X
        ymax = math.isqrt(r1)
        for Y in range(-ymax, ymax + 1):
            z2 = r1 - Y * Y
            Z = math.isqrt(z2)
            if Z * Z == z2:
                pts.append((X, Y, Z))
                if Z:
                    pts.append((X, Y, -Z))
    return pts


def nearest_free(pts, taken, d):
    """The point of pts (integer tuples) with the largest dot product with direction d (floats), not yet taken;
    ties broken by the point itself (deterministic)."""
    best = max((p for p in pts if p not in taken),
               key=lambda p: (sum(float(x) * y for x, y in zip(p, d)) / math.sqrt(sum(x * x for x in p)), p))
    taken.add(best)
    return best


def sphere_exact(c, R, m):
    taken, s = set(), F(1, 2 ** m)

    def sample(rng):
        u = 2 * mp.pi * rng.unit()
        v = mp.pi * rng.unit()
        d = (float(mpmath.cos(u) * mpmath.sin(v)), float(mpmath.sin(u) * mpmath.sin(v)), float(mpmath.cos(v)))
        X = nearest_free(lattice3(R), taken, d)
        return tuple(c[i] + X[i] * s for i in range(3)), tuple(-x * s for x in X)
    return sample


def cylinder_exact(R, m, z0, z1):
    taken, s = set(), F(1, 2 ** m)
    r = R / mpf(2 ** m)
    side, cap = 2 * mp.pi * r * fmpf(z1 - z0), mp.pi * r * r

    def sample(rng):
        pick = rng.unit() * (side + 2 * cap)
        if pick < side:
            t = 2 * mp.pi * rng.unit()
            z = grid_draw(rng, z0, z1, 27)
            if z == z0:
                z += F(1, 2 ** 27)  # strictly between the caps
            X, Y = nearest_free(circle_lattice(R), taken, (float(mpmath.cos(t)), float(mpmath.sin(t))))
            return (X * s, Y * s, z), (-X * s, -Y * s, F(0))
        top = pick < side + cap
        rr = F(R, 2 ** m)
        while True:
            x = grid_draw(rng, -rr, rr, ABITS)
            y = grid_draw(rng, -rr, rr, ABITS)
            if x * x + y * y < rr * rr:
                break
        return (x, y, z1 if top else z0), (F(0), F(0), F(-1) if top else F(1))
    return sample


def mesh(name):
    verts, faces = read_off(os.path.join(MESHES, name + '.off'))
    grid = [tuple(on_grid(x, GRID) for x in v) for v in verts]
    for f in faces:  # rounding must keep every face planar (and non-degenerate)
        poly = [grid[i] for i in f]
        nrm = vector_area(poly)
        if nrm == (0, 0, 0) or any(dot(nrm, sub(v, poly[0])) != 0 for v in poly):
            raise ValueError('%s: a face is not planar on the 2^-%d grid' % (name, GRID))
    return grid, faces


def objects():
    out = []
    for name in ('tetrahedron', 'cube', 'polyhedron-18', 'l-prism'):
        verts, faces = mesh(name)
        geometry = ('polyhedron', verts, faces)
        out.append((name, 'Mesh corpus/3d/meshes/%s.off, vertices rounded to the 2^-24 grid (%s); points strictly '
                    'inside faces in an affine frame of two edges, on the 2^-50 grid; normal = -(Newell vector area), '
                    'scaled by a power of two.' % (name, 'exact already' if verts == read_off(
                        os.path.join(MESHES, name + '.off'))[0] else 'sqrt(3)/4 rounded'),
                    geometry, polyhedron_exact(verts, faces)))
    c = tuple(on_grid(F(x), 12) for x in (F(1, 10), F(-7, 100), F(1, 20)))
    out.append(('sphere', 'Sphere of radius 2047/2^12 = 0.49976, centre (1/10, -7/100, 1/20) rounded to the 2^-12 grid; '
                'points: integer points of X^2 + Y^2 + Z^2 = 2047^2, scaled; normal = centre - point.',
                ('sphere',) + c + (F(2047, 2 ** 12) ** 2,), sphere_exact(c, 2047, 12)))
    out.append(('cylinder', 'Solid cylinder, axis z, radius 416585/2^20 = 0.39729, z in [-1/2, 1/2]; side points on '
                'the integer points of X^2 + Y^2 = 416585^2, scaled; normals -(x, y, 0) (side), -e_z (top), +e_z '
                '(bottom).', ('cylinder', F(416585, 2 ** 20) ** 2, F(-1, 2), F(1, 2)),
                cylinder_exact(416585, 20, F(-1, 2), F(1, 2))))
    return out


def geometry_line(geometry):
    if geometry[0] == 'polyhedron':
        _, verts, faces = geometry
        return ('# geometry polyhedron V ' + ' '.join(hexa(exact_double(x, 'vertex')) for v in verts for x in v) +
                ' F ' + ' '.join('%d %s' % (len(f), ' '.join(str(i) for i in f)) for f in faces))
    return '# geometry ' + geometry[0] + ''.join(' ' + hexa(exact_double(v, geometry[0])) for v in geometry[1:])


def checker_geometry(geometry):
    if geometry[0] == 'polyhedron':
        return ('polyhedron', (geometry[1], geometry[2]))
    return (geometry[0], tuple(geometry[1:]))


def render(index, name, definition, geometry, sampler, unit, count):
    seed = SEED + index
    rng = SplitMix64(seed)
    obj = name + ('-exact-unit' if unit else '-exact')
    lines = exact_header('gen_corpus_3d_exact.py', 3, name, unit, definition, geometry_line(geometry), count,
                         "# Seed: SplitMix64(%d) (corpus/3d's for %s); mu = tan(10 degrees), rounded." % (seed, name))
    lines += ['fcv-contacts 1', 'object ' + obj, 'dim 3', 'mu ' + hexa(dbl(MU)), 'count %d' % count]
    cg = checker_geometry(geometry)
    for _ in range(count):
        p, n = sampler(rng)
        check_exact_geometry.check_contact(cg, p, n)
        x = [exact_double(v, name) for v in p + n]
        if unit:
            r = mpmath.sqrt(fmpf(dot(n, n)))
            x[3:] = [dbl(fmpf(c) / r) for c in n]
        lines.append(' '.join(hexa(v) for v in x))
    return '\n'.join(lines) + '\n'


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    out, count = generator_args(argv, 'gen_corpus_3d_exact.py', os.path.join(here, '..', 'corpus', '3d-exact'), 100, N)
    for unit in (False, True):
        for index, (name, definition, geometry, sampler) in enumerate(objects()):  # fresh samplers per pass
            path = os.path.join(out, 'unit' if unit else '', name + '.contacts')
            with open(path, 'w', encoding='utf-8', newline='\n') as f:
                f.write(render(index, name, definition, geometry, sampler, unit, count))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
