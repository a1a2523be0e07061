#!/usr/bin/env python3
"""Generate fcv's 2D corpus (docs/corpus.md): ten planar objects, 200 contacts each, as hex-float contacts files.

Every coordinate is computed in mpmath at 256 bits and rounded once, to nearest, to a double; Python's
random.Random (Mersenne Twister, fixed seeds) draws the boundary parameters. So the same script writes the same
bytes on any machine; tests/python/test_corpus.py regenerates the files and compares them byte for byte.
The stored files, not this script, are the corpus.

Sampling: a polygon's edge is chosen with probability proportional to its length and the point is uniform along it;
a curved boundary is sampled uniformly in its parameter. Normals are inward unit normals (rounded, so not exactly
unit). Contacts are sorted by boundary parameter. Each object's definition is written into its file's header.

usage: gen_corpus_2d.py [OUTDIR] [--count N]   (default: corpus/2d next to this script's parent, N = 200;
       other counts are for benchmarks, e.g. n = 400 for the FINDINTS growth runs)
"""
import os
import random
import sys

import mpmath
from mpmath import mp, mpf

from corpus_common import dbl, hexa

mp.prec = 256
N = 200


def unit(x, y):
    r = mpmath.sqrt(x * x + y * y)
    return x / r, y / r


def polygon_sampler(verts):
    """verts counter-clockwise (mpf pairs). Returns sample(rng) -> (param, px, py, nx, ny)."""
    edges = []
    for k in range(len(verts)):
        (ax, ay), (bx, by) = verts[k], verts[(k + 1) % len(verts)]
        length = mpmath.sqrt((bx - ax) ** 2 + (by - ay) ** 2)
        nx, ny = unit(-(by - ay), bx - ax)  # left normal of a CCW edge points inside
        edges.append((ax, ay, bx, by, length, nx, ny))
    total = sum(e[4] for e in edges)

    def sample(rng):
        u = mpf(rng.random()) * total
        t = mpf(rng.random())
        acc = mpf(0)
        for k, (ax, ay, bx, by, length, nx, ny) in enumerate(edges):
            if u < acc + length or k == len(edges) - 1:
                return (k + float(t), ax + t * (bx - ax), ay + t * (by - ay), nx, ny)
            acc += length
    return sample


def circle_sampler(cx, cy, r, inward=True, tag=0):
    def sample(rng):
        u = mpf(rng.random())
        th = 2 * mp.pi * u
        c, s = mpmath.cos(th), mpmath.sin(th)
        sgn = -1 if inward else 1
        return (tag + float(u), cx + r * c, cy + r * s, sgn * c, sgn * s)
    return sample


def ellipse_sampler(a, b):
    def sample(rng):
        u = mpf(rng.random())
        t = 2 * mp.pi * u
        c, s = mpmath.cos(t), mpmath.sin(t)
        nx, ny = unit(-b * c, -a * s)
        return (float(u), a * c, b * s, nx, ny)
    return sample


def donut_sampler(R, r):
    outer = circle_sampler(0, 0, R, inward=True, tag=0)
    inner = circle_sampler(0, 0, r, inward=False, tag=1)

    def sample(rng):
        pick = mpf(rng.random()) * (R + r)  # boundary chosen by length
        return outer(rng) if pick < R else inner(rng)
    return sample


def superellipse_sampler(a, b):
    # |x/a|^4 + |y/b|^4 = 1: x = a sgn(c)|c|^(1/2), y = b sgn(s)|s|^(1/2); normal ∝ −∇ = −(x³/a⁴, y³/b⁴)
    def sample(rng):
        u = mpf(rng.random())
        t = 2 * mp.pi * u
        c, s = mpmath.cos(t), mpmath.sin(t)
        x = a * mpmath.sign(c) * mpmath.sqrt(abs(c))
        y = b * mpmath.sign(s) * mpmath.sqrt(abs(s))
        nx, ny = unit(-(x ** 3) / a ** 4, -(y ** 3) / b ** 4)
        return (float(u), x, y, nx, ny)
    return sample


def rot(verts, deg):
    th = mpmath.radians(deg)
    c, s = mpmath.cos(th), mpmath.sin(th)
    return [(c * x - s * y, s * x + c * y) for x, y in verts]


def regular(nv, radius, phase_deg=0):
    return [(radius * mpmath.cos(mpmath.radians(phase_deg + 360 * mpf(k) / nv)),
             radius * mpmath.sin(mpmath.radians(phase_deg + 360 * mpf(k) / nv))) for k in range(nv)]


def star(points, r_out, r_in):
    v = []
    for k in range(2 * points):
        rad = r_out if k % 2 == 0 else r_in
        th = mp.pi / 2 + mp.pi * k / points
        v.append((rad * mpmath.cos(th), rad * mpmath.sin(th)))
    return v


def random_polygon(seed, nv):
    rng = random.Random(seed)
    angles = sorted(rng.random() for _ in range(nv))
    # vertices rounded to doubles first, so the polygon's edges are exact data
    return [(mpf(dbl(r * mpmath.cos(2 * mp.pi * a))), mpf(dbl(r * mpmath.sin(2 * mp.pi * a))))
            for a, r in ((a, mpf(0.5) + mpf(rng.random()) / 2) for a in angles)]


RECT = [(mpf('-0.8'), mpf('-0.5')), (mpf('0.8'), mpf('-0.5')), (mpf('0.8'), mpf('0.5')), (mpf('-0.8'), mpf('0.5'))]
L_SHAPE = [(mpf(x), mpf(y)) for x, y in (('-0.6', '-0.6'), ('0.6', '-0.6'), ('0.6', '-0.1'), ('-0.1', '-0.1'),
                                          ('-0.1', '0.6'), ('-0.6', '0.6'))]

OBJECTS = [
    ('circle', 'thesis (a). Circle of radius 3/4, centre (1/10, -7/100) off the origin; theta uniform in [0, 2pi).',
     circle_sampler(mpf(1) / 10, mpf(-7) / 100, mpf(3) / 4)),
    ('ellipse', 'Ellipse x = 0.9 cos t, y = 0.5 sin t, centred at the origin; t uniform in [0, 2pi).',
     ellipse_sampler(mpf('0.9'), mpf('0.5'))),
    ('donut', 'thesis (c). Annulus centred at the origin, outer radius 0.9 (normals inward), inner radius 0.45 '
     '(the hole; normals point away from the centre); boundary chosen by length, angle uniform.',
     donut_sampler(mpf('0.9'), mpf('0.45'))),
    ('hexagon', 'thesis (h). Regular hexagon, vertices on the unit circle at angles 0, 60, ..., 300 degrees.',
     polygon_sampler(regular(6, mpf(1)))),
    ('rectangle', 'thesis (i). Axis-aligned rectangle [-0.8, 0.8] x [-0.5, 0.5].', polygon_sampler(RECT)),
    ('rectangle-tilted', 'thesis (j), Fig. 4.5. The rectangle [-0.8, 0.8] x [-0.5, 0.5] rotated by 45 degrees.',
     polygon_sampler(rot(RECT, 45))),
    ('star', "fcv's stand-in for an unnamed thesis object. Five-pointed star polygon, outer radius 1, inner 0.4, "
     'a point at 90 degrees.', polygon_sampler(star(5, mpf(1), mpf('0.4')))),
    ('l-shape', "fcv's stand-in for an unnamed thesis object. L-shaped hexagon (-0.6,-0.6) (0.6,-0.6) (0.6,-0.1) "
     '(-0.1,-0.1) (-0.1,0.6) (-0.6,0.6).', polygon_sampler(L_SHAPE)),
    ('superellipse', "fcv's stand-in for an unnamed thesis object. |x/0.9|^4 + |y/0.6|^4 = 1, "
     'x = 0.9 sgn(cos t)|cos t|^(1/2), y = 0.6 sgn(sin t)|sin t|^(1/2); t uniform in [0, 2pi).',
     superellipse_sampler(mpf('0.9'), mpf('0.6'))),
    ('random-polygon', "fcv's stand-in for an unnamed thesis object. Star-shaped 9-gon around the origin: sorted "
     'random angles, radii uniform in [0.5, 1] (random.Random(77)), vertices rounded to doubles.',
     polygon_sampler(random_polygon(77, 9))),
]


def render(index, name, definition, sampler, count=N):
    rng = random.Random(20261213 + index)
    samples = sorted(sampler(rng) for _ in range(count))
    lines = ['# fcv 2D corpus object %r, generated by scripts/gen_corpus_2d.py (mpmath, 256 bits, rounded to nearest)'
             % name,
             '# ' + definition,
             '# %d contacts: px py nx ny (inward normals); sampling seed random.Random(%d).' % (count, 20261213 + index),
             'fcv-contacts 1', 'object ' + name, 'dim 2', 'mu 0x0p+0', 'count %d' % count]
    for _, px, py, nx, ny in samples:
        lines.append(' '.join(hexa(dbl(v)) for v in (px, py, nx, ny)))
    return '\n'.join(lines) + '\n'


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    args = argv[1:]
    count = N
    if '--count' in args:
        k = args.index('--count')
        count = int(args[k + 1])
        del args[k:k + 2]
    out = args[0] if args else os.path.join(here, '..', 'corpus', '2d')
    os.makedirs(out, exist_ok=True)
    for i, (name, definition, sampler) in enumerate(OBJECTS):
        with open(os.path.join(out, name + '.contacts'), 'w', encoding='utf-8', newline='\n') as f:
            f.write(render(i, name, definition, sampler, count))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
