#!/usr/bin/env python3
"""Check an exact-geometry contacts file in rational arithmetic (docs/exact-geometry.md).

Every number of a contacts file is a double and is taken as the rational it is (fractions.Fraction). The file's
geometry comment line (one of the forms below) states the object; every contact must then lie *exactly* on its
boundary and carry *exactly* its inward normal direction there (any positive length):

  # geometry circle CX CY R2                 (x-CX)^2 + (y-CY)^2 = R2; normal a positive multiple of centre - p
  # geometry annulus CX CY R2OUT R2IN        the outer circle as above; the inner one (the hole): of p - centre
  # geometry ellipse A2 B2                   x^2/A2 + y^2/B2 = 1; normal along -(x/A2, y/B2)
  # geometry polygon X0 Y0 X1 Y1 ...         counter-clockwise; p strictly inside a side [a, b] (cross product 0),
                                             normal along the side's left perpendicular (-(b_y-a_y), b_x-a_x)
  # geometry sphere CX CY CZ R2              |p - c|^2 = R2; normal along c - p
  # geometry cylinder R2 Z0 Z1               axis z: side x^2+y^2 = R2, Z0 < z < Z1, normal along -(x, y, 0);
                                             caps z = Z1 (normal along -e_z) and z = Z0 (along +e_z), x^2+y^2 < R2
  # geometry polyhedron V X Y Z ... F K I0 .. I(K-1) ...   vertices, then faces counter-clockwise seen from
                                             outside; p strictly inside a face (on its plane, inside the polygon, on
                                             no edge), normal along minus the face's Newell vector area

Numbers are hex floats (or decimals, read exactly). "Along v" means n = lambda v with lambda > 0 exactly: the cross
product of n and v is zero and their dot product positive.

usage: check_exact_geometry.py FILE...   exit 0 if every file passes; 1 with one line "FILE:LINE: what is wrong"
       per failing file; 2 on a usage error or a file that cannot be read.
"""
import sys
from fractions import Fraction as F

from corpus_common import cross, dot, sub, vector_area


class GeometryError(ValueError):
    pass


def num(tok):
    t = tok.lower()
    if 'x' in t:
        return F(float.fromhex(tok))
    return F(tok)


def cross2(ax, ay, bx, by):
    return ax * by - ay * bx




def along(n, v):
    """n is a positive multiple of v (v != 0)."""
    if all(x == 0 for x in v):
        raise GeometryError('the boundary has no normal direction here')
    if len(n) == 2:
        par = cross2(n[0], n[1], v[0], v[1]) == 0
    else:
        par = cross(n, v) == (0, 0, 0)
    return par and dot(n, v) > 0


def parse_geometry(tokens):
    """('kind', data) from the tokens after '# geometry'."""
    kind, rest = tokens[0], tokens[1:]
    if kind == 'polyhedron':
        if not rest or rest[0] != 'V' or 'F' not in rest:
            raise GeometryError("polyhedron geometry needs 'V x y z ... F k i0 ...'")
        k = rest.index('F')
        coords = [num(t) for t in rest[1:k]]
        if len(coords) % 3:
            raise GeometryError('polyhedron vertices need 3 numbers each')
        verts = [tuple(coords[i:i + 3]) for i in range(0, len(coords), 3)]
        faces, i, f = [], k + 1, rest
        while i < len(f):
            c = int(f[i])
            face = tuple(int(x) for x in f[i + 1:i + 1 + c])
            if len(face) != c or c < 3 or any(v >= len(verts) for v in face):
                raise GeometryError('malformed polyhedron face')
            faces.append(face)
            i += 1 + c
        return kind, (verts, faces)
    arity = {'circle': 3, 'annulus': 4, 'ellipse': 2, 'sphere': 4, 'cylinder': 3}
    if kind == 'polygon':
        if len(rest) < 6 or len(rest) % 2:
            raise GeometryError('polygon geometry needs at least 3 vertices (x y pairs)')
    elif kind in arity:
        if len(rest) != arity[kind]:
            raise GeometryError('%s geometry takes %d numbers, got %d' % (kind, arity[kind], len(rest)))
    else:
        raise GeometryError('unknown geometry %r' % kind)
    return kind, tuple(num(t) for t in rest)


def inside_polygon_2d(q, p):
    """p strictly inside the simple polygon q (2D, Fractions): even-odd rule, and on no edge."""
    odd = False
    for i in range(len(q)):
        a, b = q[i], q[(i + 1) % len(q)]
        if cross2(b[0] - a[0], b[1] - a[1], p[0] - a[0], p[1] - a[1]) == 0 and \
                min(a[0], b[0]) <= p[0] <= max(a[0], b[0]) and min(a[1], b[1]) <= p[1] <= max(a[1], b[1]):
            return False  # on an edge
        if (a[1] > p[1]) != (b[1] > p[1]) and p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]):
            odd = not odd
    return odd


def inward_normal(geometry, p):
    """The inward normal direction of the object at p; raises GeometryError when p is not exactly on the boundary
    (or is on an edge or a vertex, where the normal is not defined)."""
    kind, g = geometry
    if kind in ('circle', 'annulus'):
        if len(p) != 2:
            raise GeometryError('a planar geometry needs dim 2')
        c = (g[0], g[1])
        d2 = (p[0] - c[0]) ** 2 + (p[1] - c[1]) ** 2
        if d2 == g[2]:
            return sub(c, p)
        if kind == 'annulus' and d2 == g[3]:
            return sub(p, c)
        raise GeometryError('point not on the %s' % ('circle' if kind == 'circle' else 'annulus boundary'))
    if kind == 'ellipse':
        if p[0] * p[0] / g[0] + p[1] * p[1] / g[1] != 1:
            raise GeometryError('point not on the ellipse')
        return (-p[0] / g[0], -p[1] / g[1])
    if kind == 'polygon':
        vs = list(zip(g[0::2], g[1::2]))
        for k in range(len(vs)):
            a, b = vs[k], vs[(k + 1) % len(vs)]
            e = sub(b, a)
            if cross2(e[0], e[1], p[0] - a[0], p[1] - a[1]) == 0 and 0 < dot(sub(p, a), e) < dot(e, e):
                return (-e[1], e[0])
        raise GeometryError('point on no side of the polygon (strictly between its vertices)')
    if len(p) != 3:
        raise GeometryError('a spatial geometry needs dim 3')
    if kind == 'sphere':
        c = g[:3]
        if dot(sub(p, c), sub(p, c)) != g[3]:
            raise GeometryError('point not on the sphere')
        return sub(c, p)
    if kind == 'cylinder':
        r2, z0, z1 = g
        rho2 = p[0] * p[0] + p[1] * p[1]
        if rho2 == r2 and z0 < p[2] < z1:
            return (-p[0], -p[1], 0)
        if p[2] in (z0, z1) and rho2 < r2:
            return (0, 0, -1 if p[2] == z1 else 1)
        raise GeometryError('point not on the cylinder (side strictly between the caps, or a cap strictly inside)')
    verts, faces = g
    for face in faces:
        poly = [verts[i] for i in face]
        out = vector_area(poly)
        if dot(out, sub(p, poly[0])) != 0:
            continue
        drop = max(range(3), key=lambda i: abs(out[i]))
        q = [tuple(v[i] for i in range(3) if i != drop) for v in poly]
        if inside_polygon_2d(q, tuple(p[i] for i in range(3) if i != drop)):
            return tuple(-x for x in out)
    raise GeometryError('point strictly inside no face of the polyhedron')


def check_contact(geometry, p, n):
    """Raises GeometryError unless p is exactly on the boundary and n exactly along its inward normal."""
    if all(x == 0 for x in n):
        raise GeometryError('zero normal')
    if not along(n, inward_normal(geometry, p)):
        raise GeometryError('normal is not along the inward normal of the boundary there')


def check_text(text, name):
    """Returns None, or 'NAME:LINE: what is wrong' for the first fault."""
    geometry, dim, count, rows = None, None, None, 0
    header_done = False
    for no, raw in enumerate(text.splitlines(), 1):
        s = raw.strip()
        if s.startswith('# geometry '):
            if geometry is not None:
                return '%s:%d: a second geometry line' % (name, no)
            try:
                geometry = parse_geometry(s.split()[2:])
            except (GeometryError, ValueError, IndexError) as e:
                return '%s:%d: %s' % (name, no, e)
            continue
        tok = s.split('#', 1)[0].split()
        if not tok:
            continue
        if not header_done:
            if tok[0] == 'dim':
                dim = int(tok[1])
            elif tok[0] == 'count':
                count = int(tok[1])
                header_done = True
            continue
        if geometry is None:
            return '%s:%d: no "# geometry" line before the contacts' % (name, no)
        if len(tok) != 2 * dim:
            return '%s:%d: expected %d numbers' % (name, no, 2 * dim)
        try:
            x = [num(t) for t in tok]
            check_contact(geometry, tuple(x[:dim]), tuple(x[dim:]))
        except (GeometryError, ValueError) as e:
            return '%s:%d: contact %d: %s' % (name, no, rows, e)
        rows += 1
    if geometry is None:
        return '%s: no "# geometry" line' % name
    if count is None or rows != count:
        return '%s: %s contacts announced, %d found' % (name, count, rows)
    return None


def main(argv):
    if len(argv) < 2 or any(a.startswith('-') for a in argv[1:]):
        sys.stderr.write('usage: check_exact_geometry.py FILE...\n')
        return 2
    bad = 0
    for path in argv[1:]:
        try:
            with open(path, encoding='utf-8') as f:
                text = f.read()
        except OSError as e:
            sys.stderr.write('check_exact_geometry.py: %s: %s\n' % (path, e.strerror))
            return 2
        err = check_text(text, path)
        if err:
            print(err)
            bad += 1
    return 1 if bad else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
