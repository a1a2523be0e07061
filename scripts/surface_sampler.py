"""The surface sampler of fcv's 3D corpus, shared by scripts/gen_corpus_3d.py (the polyhedra of corpus/3d) and
scripts/import_contacts.py (`fcv import` of OFF and OBJ meshes): one sampler, so an imported mesh is sampled exactly
as the corpus samples its polyhedra, draw for draw.

- SplitMix64 is the generator of model/sample.hpp, bit for bit: next() the 64-bit output, below(n) = next() % n
  (model/sample.hpp's below), unit() = (next() >> 11) * 2^-53 as an exact mpf in [0, 1).
- polyhedron_sampler(verts, faces) draws contacts on a polyhedral surface given as exact vertices (triples of
  Fractions) and faces (tuples of vertex indices, counter-clockwise seen from outside, planar, simple, non-zero
  area). A face is chosen with probability proportional to its area (Newell's vector area V = sum v_i x v_(i+1),
  exact; |V| / 2 taken in mpmath); in the frame e1 = unit vector along the face's first edge v0 -> v1,
  n = V / |V| (outward), e2 = n x e1, points are drawn uniformly from the face's bounding rectangle (a first, then
  b) until one lies inside the polygon (even-odd rule, right for non-convex faces); the contact is
  p = v0 + a e1 + b e2 with normal -n (inward, unit at working precision).
- subsample_indices(size, n, seed) is model/sample.hpp's subsample: the indices of a Fisher-Yates shuffle by
  SplitMix64(seed), the first n kept, sorted.

The caller sets mpmath's working precision (both callers use 256 bits, PREC) before building a sampler, and rounds
the returned mpf coordinates itself (corpus_common.dbl). The face is looked up by bisection in the running sums of
the areas and a face's frame is prepared when it is first drawn; both give exactly the draws of the plain linear
scan (corpus_common.pick) over fully prepared faces, which is what the stored corpus was written with.
"""
import bisect

import mpmath
from mpmath import mpf

from corpus_common import cross, dot, sub, vector_area

PREC = 256
MASK64 = (1 << 64) - 1


class SplitMix64:
    """SplitMix64 exactly as model/sample.hpp has it; unit() is an mpf, exact."""

    def __init__(self, seed):
        self.state = seed & MASK64

    def next(self):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK64
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
        return z ^ (z >> 31)

    def below(self, n):
        """model/sample.hpp's below(n): next() % n (n < 2^32)."""
        return self.next() % n

    def unit(self):
        return mpmath.ldexp(mpf(self.next() >> 11), -53)  # in [0, 1), a multiple of 2^-53


def subsample_indices(size, n, seed):
    """model/sample.hpp's subsample(cs, n, seed) as indices: all of range(size) when n >= size, else the first n
    of a Fisher-Yates shuffle of 0..size-1 by SplitMix64(seed), sorted. (Positions below n are final after n
    swaps, so the remaining swaps of the C++ loop, which cannot change them, are skipped.)"""
    if n >= size:
        return list(range(size))
    idx = list(range(size))
    rng = SplitMix64(seed)
    for i in range(n):
        j = i + rng.below(size - i)
        idx[i], idx[j] = idx[j], idx[i]
    return sorted(idx[:n])


def to_mpf(q):
    return mpf(q.numerator) / q.denominator


# ---------------------------------------------------------------------------------------------------------------
# Exact polygon predicates (vertices as Fractions)

def _orient2(a, b, c):
    d = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return (d > 0) - (d < 0)


def _on_segment(a, b, c):  # c collinear with a-b: is it within the segment's box?
    return min(a[0], b[0]) <= c[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= c[1] <= max(a[1], b[1])


def _segments_meet(a, b, c, d):
    o1, o2, o3, o4 = _orient2(a, b, c), _orient2(a, b, d), _orient2(c, d, a), _orient2(c, d, b)
    if o1 != o2 and o3 != o4 and 0 not in (o1, o2, o3, o4):
        return True
    return ((o1 == 0 and _on_segment(a, b, c)) or (o2 == 0 and _on_segment(a, b, d)) or
            (o3 == 0 and _on_segment(c, d, a)) or (o4 == 0 and _on_segment(c, d, b)))


def is_simple(poly, normal):
    """poly planar with vector area `normal` != 0: no two edges meet except neighbours at their shared vertex."""
    drop = max(range(3), key=lambda i: abs(normal[i]))  # project on the other two axes: exact, keeps simplicity
    q = [tuple(v[i] for i in range(3) if i != drop) for v in poly]
    k = len(q)
    for i in range(k):
        a, b = q[i], q[(i + 1) % k]
        for j in range(i + 1, k):
            c, d = q[j], q[(j + 1) % k]
            if j == i + 1 or (i == 0 and j == k - 1):  # neighbours: they share one vertex; no folding back
                shared, p, r = (b, a, d) if j == i + 1 else (a, b, c)
                if _orient2(p, shared, r) == 0 and (
                        (p[0] - shared[0]) * (r[0] - shared[0]) + (p[1] - shared[1]) * (r[1] - shared[1]) > 0):
                    return False
            elif _segments_meet(a, b, c, d):
                return False
    return True


def is_planar(poly, normal):
    """Every vertex of poly on the plane through poly[0] with normal `normal` (exact)."""
    return all(dot(normal, sub(v, poly[0])) == 0 for v in poly)


# ---------------------------------------------------------------------------------------------------------------
# The sampler

def inside(q, a, b):
    """Even-odd crossing test of (a, b) against the polygon q (list of 2D points); non-convex polygons are fine."""
    odd = False
    k = len(q)
    for i in range(k):
        (x0, y0), (x1, y1) = q[i], q[(i + 1) % k]
        if (y0 > b) != (y1 > b) and a < x0 + (b - y0) * (x1 - x0) / (y1 - y0):
            odd = not odd
    return odd


def _frame(v, n):
    """The face frame of the mpf polygon v with outward unit normal n: (e1, e2, q, box)."""
    d = sub(v[1], v[0])
    e1 = tuple(c / mpmath.sqrt(dot(d, d)) for c in d)
    e2 = cross(n, e1)
    q = [(dot(sub(p, v[0]), e1), dot(sub(p, v[0]), e2)) for p in v]
    box = (min(x for x, _ in q), max(x for x, _ in q), min(y for _, y in q), max(y for _, y in q))
    return e1, e2, q, box


def polyhedron_sampler(verts, faces, rotate=False, vector_areas=None):
    """sample(rng) -> (p, n), mpf triples: a point drawn uniformly (by area) on the surface, and minus the outward
    unit normal of its face. verts: exact coordinates (Fractions); faces: index tuples, each planar, simple, of
    non-zero area, counter-clockwise from outside.

    rotate=False is the corpus' sampler. With rotate=True (fcv import), a face on which the first-edge frame accepts
    less than a quarter of the bounding rectangle (area / rectangle area < 1/4, computed at working precision: an
    obtuse sliver triangle can make it arbitrarily small) starts instead at the vertex whose frame accepts the most
    (the earliest among equals); a triangle then accepts half. The same face, so the same distribution, with fewer
    rejected tries. The corpus' faces all accept at least half, so both settings draw the same contacts on them.

    vector_areas, when given, holds per face (V, V.V), exact (Fractions or ints), as the sampler would compute them
    from verts; a caller with faster exact arithmetic (fcv import scales a mesh to integers) passes them in."""
    vecs, prefix = [], []
    acc = 0
    for k, f in enumerate(faces):
        if vector_areas is None:
            vec = vector_area([verts[i] for i in f])  # exact
            sq = dot(vec, vec)
        else:
            vec, sq = vector_areas[k]
        length = mpmath.sqrt(to_mpf(sq))
        vecs.append((vec, length))
        acc = acc + length / 2  # the running sums corpus_common.pick forms, addition for addition
        prefix.append(acc)
    total = acc
    prepared = {}

    def prepare(k):
        vec, length = vecs[k]
        n = tuple(to_mpf(c) / length for c in vec)  # outward unit normal
        v = [tuple(to_mpf(c) for c in verts[i]) for i in faces[k]]
        e1, e2, q, box = _frame(v, n)
        if rotate:
            area = length / 2

            def rate(b):
                return area / ((b[1] - b[0]) * (b[3] - b[2]))
            best = rate(box)
            if best < mpf(1) / 4:
                v0 = v
                for s in range(1, len(v0)):
                    vs = v0[s:] + v0[:s]
                    fr = _frame(vs, n)
                    r = rate(fr[3])
                    if r > best:
                        best, v, (e1, e2, q, box) = r, vs, fr
        prepared[k] = (v[0], e1, e2, n, q, box)
        return prepared[k]

    def sample(rng):
        k = min(bisect.bisect_right(prefix, rng.unit() * total), len(prefix) - 1)
        v0, e1, e2, n, q, (amin, amax, bmin, bmax) = prepared[k] if k in prepared else prepare(k)
        while True:
            a = amin + rng.unit() * (amax - amin)
            b = bmin + rng.unit() * (bmax - bmin)
            if inside(q, a, b):
                break
        p = tuple(v0[i] + a * e1[i] + b * e2[i] for i in range(3))
        return p, tuple(-c for c in n)
    return sample
