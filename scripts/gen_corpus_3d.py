#!/usr/bin/env python3
"""Generate fcv's 3D corpus: six solids, 100 contacts each, friction coefficient tan(10 degrees), as hex-float
contacts files (format: model/contacts_io.hpp).

It follows the experiment of the source paper: 100 contact points per object, chosen at random; on a polyhedron a
face is chosen, then points are drawn from a rectangle bounding the face until one lies inside it; a curved object
is sampled in its parameter space; mu = tan(10 degrees). fcv fixes the details the paper leaves open:

- Polyhedra (tetrahedron, cube, polyhedron-18, l-prism) are read from corpus/3d/meshes/NAME.off by the exact OFF
  reader below (coordinates are decimals, read as exact rationals: those decimals ARE the definition). A face is
  chosen with probability proportional to its area (Newell's vector area, sum of v_i x v_(i+1), exact; its length
  taken in mpmath). The face frame is e1 = unit vector along the face's first edge v0->v1, n = outward unit normal
  (from the counter-clockwise vertex order), e2 = n x e1, so (e1, e2) sees the face counter-clockwise. Points are
  drawn uniformly from the face's axis-aligned bounding rectangle in (e1, e2) until one is inside the polygon
  (even-odd crossing rule, right for the non-convex L faces), then mapped back: p = v0 + a e1 + b e2. Normal -n.
  This sampler (and SplitMix64) lives in scripts/surface_sampler.py, shared with `fcv import` of meshes
  (scripts/import_contacts.py), which therefore samples an OFF or OBJ mesh exactly as the corpus samples its polyhedra.
- sphere: p = c + r (cos u sin v, sin u sin v, cos v), u uniform in [0, 2pi), v uniform in [0, pi): uniform in the
  parameters, as the paper did, so NOT uniform in area (the poles are denser). Normal (c - p) / r.
- cylinder: the side (area 2 pi r h) or a cap (pi r^2 each) chosen by area; the side sampled in its parameters
  (angle and z uniform), a cap by rejection from its bounding square.

Random numbers: SplitMix64 (the generator in model/sample.hpp), one fixed seed per object (20261213 + index), a
uniform number in [0, 1) being (next() >> 11) * 2^-53 taken exactly into mpmath. Draw order: face or piece first,
then the point's parameters in the order written above (a then b for each rejection try; u then v; angle then z;
x then y). Everything is computed in mpmath at 256 bits and every output number is rounded once, to nearest, to a
double, so the script writes the same bytes on any machine; tests/python/test_corpus_3d.py regenerates the files
and compares them byte for byte. Contacts stay in sampling order. The stored files, not this script, are the corpus.

usage: gen_corpus_3d.py [OUTDIR] [--count N]   (default: corpus/3d next to this script's parent, N = 100;
       other counts are for benchmarks; the meshes are always read from corpus/3d/meshes)
"""
import os
import re
import sys
from fractions import Fraction

import mpmath
from mpmath import mp, mpf

from corpus_common import cross, dbl, dot, hexa, sub, vector_area
from surface_sampler import MASK64, SplitMix64, inside, polyhedron_sampler, to_mpf  # noqa: F401 (re-exported)
from surface_sampler import is_simple as _is_simple

mp.prec = 256  # surface_sampler.PREC
N = 100
SEED = 20261213
HERE = os.path.dirname(os.path.abspath(__file__))
MESHES = os.path.join(HERE, '..', 'corpus', '3d', 'meshes')


# ---------------------------------------------------------------------------------------------------------------
# OFF reader: exact, small, strict

class OffError(ValueError):
    """A malformed or unusable OFF file; the message starts with FILE:LINE where it helps."""


DECIMAL = re.compile(r'[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z')
INTEGER = re.compile(r'\d+\Z')


def parse_off(text, name='<off>'):
    """Returns (vertices, faces): vertices as triples of Fractions (the decimals read exactly), faces as tuples of
    vertex indices. '#' starts a comment. Checks: the OFF header, the counts, 3 decimals per vertex line, one face
    per line as 'k i0 ... i(k-1)' (k >= 3, distinct indices in range), nothing after the last face, every vertex
    used, each face planar, non-degenerate and simple, the surface closed with every edge shared by two faces in
    opposite directions, and a positive volume (faces counter-clockwise seen from outside). Raises OffError."""
    lines = []
    for no, raw in enumerate(text.splitlines(), 1):
        tok = raw.split('#', 1)[0].split()
        if tok:
            lines.append((no, tok))

    def fail(no, msg):
        raise OffError('%s:%s: %s' % (name, no, msg) if no else '%s: %s' % (name, msg))

    if not lines or lines[0][1] != ['OFF']:
        fail(lines[0][0] if lines else 0, "expected the header line 'OFF'")
    if len(lines) < 2:
        fail(0, 'unexpected end of file: missing the counts line')
    no, tok = lines[1]
    if len(tok) != 3 or not all(INTEGER.match(t) for t in tok):
        fail(no, "expected the counts line 'VERTICES FACES EDGES'")
    nv, nf = int(tok[0]), int(tok[1])
    if nv < 4 or nf < 4:
        fail(no, 'a closed polyhedron needs at least 4 vertices and 4 faces, got %d and %d' % (nv, nf))
    if len(lines) < 2 + nv + nf:
        fail(0, 'unexpected end of file: %d vertices and %d faces announced, %d data lines found'
             % (nv, nf, len(lines) - 2))
    if len(lines) > 2 + nv + nf:
        fail(lines[2 + nv + nf][0], 'data after the last face')
    verts = []
    for no, tok in lines[2:2 + nv]:
        if len(tok) != 3 or not all(DECIMAL.match(t) for t in tok):
            fail(no, 'a vertex line needs 3 decimal numbers, got %r' % ' '.join(tok))
        verts.append(tuple(Fraction(t) for t in tok))
    faces, face_lines = [], []
    for no, tok in lines[2 + nv:]:
        if not all(INTEGER.match(t) for t in tok):
            fail(no, 'a face line holds non-negative integers only, got %r' % ' '.join(tok))
        k = int(tok[0])
        if k < 3:
            fail(no, 'a face needs at least 3 vertices, got %d' % k)
        if len(tok) != k + 1:
            fail(no, 'face announces %d vertices but lists %d' % (k, len(tok) - 1))
        idx = tuple(int(t) for t in tok[1:])
        for i in idx:
            if i >= nv:
                fail(no, 'vertex index %d out of range (%d vertices)' % (i, nv))
        if len(set(idx)) != k:
            fail(no, 'a face repeats a vertex')
        faces.append(idx)
        face_lines.append(no)
    used = set(i for f in faces for i in f)
    if len(used) != nv:
        fail(0, 'vertex %d is used by no face' % min(set(range(nv)) - used))
    volume6 = Fraction(0)
    for f, no in zip(faces, face_lines):
        poly = [verts[i] for i in f]
        normal = vector_area(poly)
        if normal == (0, 0, 0):
            fail(no, 'degenerate face (zero area)')
        if any(dot(normal, sub(v, poly[0])) != 0 for v in poly):
            fail(no, 'face is not planar')
        if not _is_simple(poly, normal):
            fail(no, 'face is not a simple polygon (edges cross or fold back)')
        for k in range(1, len(poly) - 1):
            volume6 += dot(poly[0], cross(poly[k], poly[k + 1]))
    edges = {}
    for f, no in zip(faces, face_lines):
        for k in range(len(f)):
            e = (f[k], f[(k + 1) % len(f)])
            if e in edges:
                fail(no, 'edge %d->%d is used twice in the same direction (faces not consistently oriented, or more '
                     'than two faces meet at an edge)' % e)
            edges[e] = no
    for (a, b), no in edges.items():
        if (b, a) not in edges:
            fail(no, 'the surface is not closed: edge %d->%d has no opposite edge %d->%d' % (a, b, b, a))
    if volume6 <= 0:
        fail(0, 'the faces are clockwise seen from outside (volume %s <= 0); OFF faces must be counter-clockwise'
             % (volume6 / 6))
    return verts, faces


def read_off(path):
    with open(path, encoding='utf-8') as f:
        return parse_off(f.read(), path)


# ---------------------------------------------------------------------------------------------------------------
# Samplers: sample(rng) -> (p, n) with mpf triples, n the inward unit normal

def sphere_sampler(c, r):
    def sample(rng):
        u = 2 * mp.pi * rng.unit()
        v = mp.pi * rng.unit()
        d = (mpmath.cos(u) * mpmath.sin(v), mpmath.sin(u) * mpmath.sin(v), mpmath.cos(v))
        return tuple(c[i] + r * d[i] for i in range(3)), tuple(-x for x in d)
    return sample


def cylinder_sampler(r, z0, z1):
    side, cap = 2 * mp.pi * r * (z1 - z0), mp.pi * r * r

    def sample(rng):
        pick = rng.unit() * (side + 2 * cap)
        if pick < side:
            t = 2 * mp.pi * rng.unit()
            z = z0 + rng.unit() * (z1 - z0)
            c, s = mpmath.cos(t), mpmath.sin(t)
            return (r * c, r * s, z), (-c, -s, mpf(0))
        top = pick < side + cap
        while True:
            x = -r + 2 * r * rng.unit()
            y = -r + 2 * r * rng.unit()
            if x * x + y * y < r * r:
                break
        return (x, y, z1 if top else z0), (mpf(0), mpf(0), mpf(-1) if top else mpf(1))
    return sample


POLY_SAMPLING = ('face chosen by area; point uniform on it, by rejection from its bounding rectangle in the face '
                 'frame (e1 along edge v0->v1, e2 = n_out x e1).')


def mesh(name):
    verts, faces = read_off(os.path.join(MESHES, name + '.off'))
    return ('Mesh corpus/3d/meshes/%s.off: %d vertices, %d faces, counter-clockwise from outside; its decimals are '
            'the definition.' % (name, len(verts), len(faces)), polyhedron_sampler(verts, faces))


def objects():
    """[(name, definition lines, sampling, sampler)] in seed order; the meshes are read here."""
    out = []
    for name, definition in (
            ('tetrahedron', 'Regular tetrahedron, vertices (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1) times 1/2'),
            ('cube', 'Cube [-1/2, 1/2]^3'),
            ('polyhedron-18', 'Hexagonal prism (hexagon of circumradius 1/2 in the xy-plane, vertices at 0, 60, ..., '
             '300 degrees, z in [-1/4, 1/4]) capped by hexagonal pyramids with apexes (0, 0, +-1/2): 6 rectangles + '
             '12 triangles'),
            ('l-prism', 'Non-convex L prism: the L polygon (0,0) (2,0) (2,1) (1,1) (1,2) (0,2) times 1/4, bounding box '
             'centred at the origin, extruded over z in [-1/8, 1/8]: 2 L faces + 6 rectangles')):
        text, sampler = mesh(name)
        out.append((name, [definition + '.', text], POLY_SAMPLING, sampler))
    out.append(('sphere', ['Sphere of radius 1/2, centre (1/10, -7/100, 1/20) off the origin (lines of action nearly, '
                'not exactly, concurrent).'],
                'p = c + r (cos u sin v, sin u sin v, cos v), u uniform in [0, 2pi), v uniform in [0, pi): uniform in '
                'the parameters, not in area.',
                sphere_sampler((mpf(1) / 10, mpf(-7) / 100, mpf(1) / 20), mpf(1) / 2)))
    out.append(('cylinder', ['Solid cylinder, axis z, radius 2/5, z in [-1/2, 1/2], centred at the origin.'],
                'side or top or bottom cap chosen with probability proportional to area; side: angle uniform in '
                '[0, 2pi), z uniform; cap: rejection from its bounding square.',
                cylinder_sampler(mpf(2) / 5, mpf(-1) / 2, mpf(1) / 2)))
    return out


MU = mpmath.tan(mp.pi / 18)  # tan(10 degrees)


def render(index, name, definition, sampling, sampler, count=N):
    seed = SEED + index
    rng = SplitMix64(seed)
    lines = ['# fcv 3D corpus object %r, generated by scripts/gen_corpus_3d.py (mpmath, 256 bits, rounded to nearest)'
             % name,
             *('# ' + line for line in definition),
             '# Sampling: ' + sampling,
             '# Seed: SplitMix64(%d), uniform (next() >> 11) * 2^-53; contacts in sampling order; mu = tan(10 degrees).'
             % seed,
             '# %d contacts: px py pz nx ny nz (inward unit normals, rounded)' % count,
             'fcv-contacts 1', 'object ' + name, 'dim 3', 'mu ' + hexa(dbl(MU)), 'count %d' % count]
    for _ in range(count):
        p, n = sampler(rng)
        lines.append(' '.join(hexa(dbl(v)) for v in p + n))
    return '\n'.join(lines) + '\n'


def main(argv):
    args = argv[1:]
    count = N
    if '--count' in args:
        k = args.index('--count')
        if k + 1 >= len(args) or not INTEGER.match(args[k + 1]) or int(args[k + 1]) < 4:
            sys.stderr.write('gen_corpus_3d.py: --count needs a whole number >= 4\n')
            return 2
        count = int(args[k + 1])
        del args[k:k + 2]
    if len(args) > 1 or (args and args[0].startswith('-')):
        sys.stderr.write('usage: gen_corpus_3d.py [OUTDIR] [--count N]\n')
        return 2
    out = args[0] if args else os.path.join(HERE, '..', 'corpus', '3d')
    try:
        objs = objects()
    except OffError as e:
        sys.stderr.write('gen_corpus_3d.py: %s\n' % e)
        return 1
    os.makedirs(out, exist_ok=True)
    for i, (name, definition, sampling, sampler) in enumerate(objs):
        with open(os.path.join(out, name + '.contacts'), 'w', encoding='utf-8', newline='\n') as f:
            f.write(render(i, name, definition, sampling, sampler, count))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
