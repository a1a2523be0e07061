"""scripts/import_contacts.py (fcv import): CSV, NPY, OFF and OBJ in, contacts files out, written as fcv writes them
and read back by fcv; every number round-trips bit for bit; meshes are sampled by the 3D corpus' own sampler
(scripts/surface_sampler.py), deterministically, on the surface, with inward unit normals; every error is one line
'fcv: FILE:LINE: message' and exit 2."""
import math
import random
import re
import struct
import subprocess
import sys

import numpy as np
import pytest

from conftest import ROOT, run

SCRIPT = ROOT / 'scripts' / 'import_contacts.py'
sys.path.insert(0, str(ROOT / 'scripts'))
import gen_corpus_3d  # noqa: E402
import surface_sampler  # noqa: E402

ERR = re.compile(r'fcv: (.+):(\d+): (.+)\n\Z')
MESHES = ROOT / 'corpus' / '3d' / 'meshes'
CORPUS_MESHES = ['tetrahedron', 'cube', 'polyhedron-18', 'l-prism']  # seeds 20261213 + index, as gen_corpus_3d.py


def imp(*args):
    return subprocess.run([sys.executable, str(SCRIPT)] + [str(a) for a in args], capture_output=True, text=True)


def ok(*args):
    r = imp(*args)
    assert r.returncode == 0 and r.stderr == '', r.stderr
    return r


def bits(x):
    return struct.pack('<d', x)


def read_contacts(path):
    """(comments, object, dim, mu, rows) of a file in fcv's canonical form, checked strictly."""
    text = path.read_bytes().decode('ascii')
    assert text.endswith('\n') and '\r' not in text and '\n\n' not in text
    lines = text[:-1].split('\n')
    comments = []
    while lines[0].startswith('#'):
        assert lines[0].startswith('# ')
        comments.append(lines.pop(0)[2:])
    assert lines[0] == 'fcv-contacts 1'
    obj = lines[1].split(' ')[1]
    assert lines[1] == 'object ' + obj and lines[2] in ('dim 2', 'dim 3')
    dim = int(lines[2][4:])
    assert lines[3].startswith('mu ') and lines[4].startswith('count ')
    mu = float.fromhex(lines[3][3:])
    rows = [[float.fromhex(t) for t in l.split(' ')] for l in lines[5:]]
    assert int(lines[4][6:]) == len(rows) and all(len(r) == 2 * dim for r in rows)
    for line, r in zip(lines[5:], rows):  # written as glibc's %a: corpus_common.hexa, re-read gives the same text
        assert line == ' '.join(gen_corpus_3d.hexa(x) for x in r)
    return comments, obj, dim, mu, rows


def fcv_reads(fcv, path, dim):
    method = 'naive' if dim == 2 else 'nsc-filter'
    r = run(fcv, 'compare', path, '--methods', method, '--sample', 10, '--no-timing')
    assert r.returncode == 0, r.stderr


def random_doubles(rng, n):
    """Finite doubles of every kind: random bit patterns (all exponents, subnormals), signed zeros, small ones."""
    out = []
    while len(out) < n:
        kind = rng.randrange(4)
        if kind == 0:
            x = struct.unpack('<d', struct.pack('<Q', rng.getrandbits(64)))[0]
        elif kind == 1:
            x = rng.choice([0.0, -0.0, 5e-324, -2.2250738585072014e-308, 1.7976931348623157e308, 0.1, 1.0])
        else:
            x = rng.uniform(-2, 2) * 2.0 ** rng.randrange(-60, 60)
        if math.isfinite(x):
            out.append(x)
    return out


def spellings(rng, x):
    """Texts that denote the double x, as a user's tool might write it (each read back as fcv reads numbers)."""
    return rng.choice([repr(x), x.hex(), '%.17g' % x, '%.25e' % x, gen_corpus_3d.hexa(x)])


# ---------------------------------------------------------------------------------------------------------------
# CSV and NPY

@pytest.mark.parametrize('dim', [2, 3])
def test_csv_round_trips_every_double_bit_for_bit(tmp_path, fcv, dim):
    rng = random.Random(20260 + dim)
    rows = []
    for _ in range(40):
        r = random_doubles(rng, 2 * dim)
        if all(v == 0 for v in r[dim:]):
            r[-1] = 1.0
        rows.append(r)
    names = 'px,py,nx,ny' if dim == 2 else 'px,py,pz,nx,ny,nz'
    text = '# a comment line\n' + names + '\n\n' + ''.join(
        ' , '.join(spellings(rng, v) for v in r) + ('  # trailing comment\n' if i % 7 == 0 else '\r\n')
        for i, r in enumerate(rows))
    src = tmp_path / 'points.csv'
    src.write_text(text, newline='')
    out = tmp_path / 'out.contacts'
    ok(src, '--out', out, *(['--mu', '0.5'] if dim == 3 else []))
    _, obj, d, mu, got = read_contacts(out)
    assert (obj, d) == ('points', dim)
    assert bits(mu) == bits(0.5 if dim == 3 else 0.0)
    assert [[bits(v) for v in r] for r in got] == [[bits(v) for v in r] for r in rows]


@pytest.mark.parametrize('dim', [2, 3])
def test_csv_plain_objects_are_read_by_fcv(tmp_path, fcv, dim):
    if dim == 2:  # the square of docs/formats.md, decimals and hex floats mixed
        rows = ['-1,0.5,1,0', '-1,-0.5,1,0', '1,0.5,-1,0', '0.5,1,0,-1', '-0.5,-1,0,1', '0x1p-1,-0x1p+0,0x0p+0,0x1p+0']
    else:  # the box of docs/formats.md
        rows = ['-1,0,0,1,0,0', '1,0,0,-1,0,0', '0,0,1,0,0,-1', '0,0,-1,0,0,1', '0.5,0,-1,0,0,1', '0,0.5,-1,0,0,1',
                '-0.5,-0.5,-1,0,0,1']
    src = tmp_path / ('box%d.csv' % dim)
    src.write_text('\n'.join(rows) + '\n')
    out = tmp_path / 'box.contacts'
    ok(src, '--out', out, '--object', 'box', *(['--mu', '0x1p-1'] if dim == 3 else []))
    _, obj, d, mu, got = read_contacts(out)
    assert (obj, d, len(got)) == ('box', dim, len(rows))
    assert got == [[float.fromhex(t) if 'x' in t else float(t) for t in r.split(',')] for r in rows]
    fcv_reads(fcv, out, dim)


def test_csv_normals_are_kept_not_normalised(tmp_path):
    src = tmp_path / 'n.csv'
    src.write_text('0,0,3,4\n1,0,0,0.1\n0,1,-7,0\n1,1,1e-300,-1e300\n')
    out = tmp_path / 'n.contacts'
    ok(src, '--out', out)
    assert [r[2:] for r in read_contacts(out)[4]] == [[3.0, 4.0], [0.0, 0.1], [-7.0, 0.0], [1e-300, -1e300]]


@pytest.mark.parametrize('dtype', [np.float64, np.float32])
@pytest.mark.parametrize('dim', [2, 3])
def test_npy_round_trips_exactly(tmp_path, fcv, dtype, dim):
    rng = np.random.default_rng(7)
    a = rng.normal(size=(30, 2 * dim)).astype(dtype)
    if dtype == np.float64:  # extreme doubles too
        a[0, 0], a[1, 1], a[2, 0], a[3, 1] = 5e-324, -0.0, 1.7976931348623157e308, -2.2250738585072014e-308
    src = tmp_path / 'a.npy'
    np.save(src, a)
    out = tmp_path / 'a.contacts'
    ok(src, '--out', out, *(['--mu', '1'] if dim == 3 else []))
    _, obj, d, _, got = read_contacts(out)
    assert (obj, d) == ('a', dim)
    want = a.astype(np.float64).tolist()  # float32 -> float64 is exact
    assert [[bits(v) for v in r] for r in got] == [[bits(v) for v in r] for r in want]
    if dtype == np.float32:
        fcv_reads(fcv, out, dim)


def splitmix_subsample(size, n, seed):
    """model/sample.hpp's subsample, written out again here: Fisher-Yates over all indices by SplitMix64."""
    mask = (1 << 64) - 1
    state = seed

    def nxt():
        nonlocal state
        state = (state + 0x9E3779B97F4A7C15) & mask
        z = state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & mask
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & mask
        return z ^ (z >> 31)
    idx = list(range(size))
    for i in range(size - 1):
        j = i + nxt() % (size - i)
        idx[i], idx[j] = idx[j], idx[i]
    return sorted(idx[:n])


def test_csv_subsample_is_the_fixed_seed_subsample_in_file_order(tmp_path, fcv):
    src = tmp_path / 'many.csv'
    rows = [[float(i), 0.25 * i, 1.0, -float(i % 3)] for i in range(200)]
    src.write_text(''.join('%r,%r,%r,%r\n' % tuple(r) for r in rows))
    outs = {}
    for seed in (3, 3, 4):
        out = tmp_path / ('s%d.contacts' % len(outs))
        ok(src, '--out', out, '--count', 17, '--seed', seed)
        outs[len(outs)] = out
        got = read_contacts(out)[4]
        assert got == [rows[i] for i in splitmix_subsample(200, 17, seed)]
        assert [r[0] for r in got] == sorted(r[0] for r in got)  # file order
    assert outs[0].read_bytes() == outs[1].read_bytes() != outs[2].read_bytes()
    assert surface_sampler.subsample_indices(200, 17, 3) == splitmix_subsample(200, 17, 3)
    ok(src, '--out', tmp_path / 'all.contacts', '--count', 200, '--seed', 9)  # N = all rows: every row, in order
    assert read_contacts(tmp_path / 'all.contacts')[4] == rows
    fcv_reads(fcv, outs[0], 2)


# ---------------------------------------------------------------------------------------------------------------
# Meshes

CUBE_OFF = '''OFF
# the cube [-1/2, 1/2]^3, faces counter-clockwise from outside
8 6 0
-0.5 -0.5 -0.5
0.5 -0.5 -0.5
-0.5 0.5 -0.5
0.5 0.5 -0.5
-0.5 -0.5 0.5
0.5 -0.5 0.5
-0.5 0.5 0.5
0.5 0.5 0.5
4 0 2 3 1
4 4 5 7 6
4 0 1 5 4
4 2 6 7 3
4 0 4 6 2
4 1 3 7 5
'''

# a tetrahedron with its faces clockwise seen from outside (oriented inward: the importer must flip it), with the
# v/vt/vn reference forms, negative indices and a continued line
TET_V = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)]
TET_OBJ = '''# tetrahedron, faces clockwise seen from outside
mtllib none.mtl
o tet
v 0 0 0
v 1 0 0
v 0 1 0
v 0 0 1
vt 0 0
vn 0 0 1
s off
f 1/1/1 2/1/1 3/1/1
f 1//1 4//1 2//1
f -4 -2 -1
f 2 4 \\
  3
'''


def check_on_surface_inward(rows, planes, centroid, tol=1e-15):
    """Every point on one of the planes (u.x = d, u outward unit), with the inward unit normal -u of that plane (up
    to rounding), pointing into the solid."""
    for r in rows:
        p, n = r[:3], r[3:]
        assert abs(math.sqrt(sum(c * c for c in n)) - 1) <= 4e-16
        dist = [abs(sum(a * b for a, b in zip(u, p)) - d) for u, d in planes]
        k = min(range(len(planes)), key=lambda i: dist[i])
        assert dist[k] <= tol
        u = planes[k][0]
        assert all(abs(a + b) <= tol for a, b in zip(n, u))
        assert sum(a * (c - b) for a, b, c in zip(n, p, centroid)) > 0  # points into the solid


def test_off_cube_sampled_on_the_surface_with_inward_unit_normals(tmp_path, fcv):
    src = tmp_path / 'cube.off'
    src.write_text(CUBE_OFF)
    out = tmp_path / 'cube.contacts'
    ok(src, '--out', out, '--count', 300, '--seed', 11, '--mu', '0.3')
    comments, obj, dim, mu, rows = read_contacts(out)
    assert (obj, dim, mu, len(rows)) == ('cube', 3, 0.3, 300)
    planes = [((s * (i == 0), s * (i == 1), s * (i == 2)), 0.5) for i in range(3) for s in (1, -1)]
    planes = [(tuple(float(c) for c in u), d) for u, d in planes]
    check_on_surface_inward(rows, planes, (0, 0, 0))
    for r in rows:
        assert max(abs(c) for c in r[:3]) == 0.5 and all(abs(c) <= 0.5 for c in r[:3])
    assert len(set(tuple(r[3:]) for r in rows)) == 6  # every face drawn
    assert any('SplitMix64(11)' in c for c in comments)
    fcv_reads(fcv, out, 3)


def test_obj_tetrahedron_oriented_inward_is_flipped(tmp_path, fcv):
    src = tmp_path / 'tet.obj'
    src.write_text(TET_OBJ)
    out = tmp_path / 'tet.contacts'
    ok(src, '--out', out, '--count', 200, '--seed', 5, '--mu', '0.5')
    comments, obj, dim, mu, rows = read_contacts(out)
    assert (obj, dim, mu, len(rows)) == ('tet', 3, 0.5, 200)
    s = 1 / math.sqrt(3)
    planes = [((-1.0, 0.0, 0.0), 0.0), ((0.0, -1.0, 0.0), 0.0), ((0.0, 0.0, -1.0), 0.0), ((s, s, s), s)]
    check_on_surface_inward(rows, planes, (0.25, 0.25, 0.25))
    for r in rows:  # inside the triangle: all coordinates >= 0, sum <= 1
        assert min(r[:3]) >= 0 and sum(r[:3]) <= 1 + 1e-15
    assert any('faces reversed' in c for c in comments)
    # the same solid listed counter-clockwise: no flip, the normals still point inward
    ccw = tmp_path / 'tet-ccw.obj'
    ccw.write_text(''.join('v %r %r %r\n' % v for v in TET_V) + 'f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n')
    ok(ccw, '--out', tmp_path / 'ccw.contacts', '--count', 50, '--mu', '0.5')
    c2, _, _, _, rows2 = read_contacts(tmp_path / 'ccw.contacts')
    check_on_surface_inward(rows2, planes, (0.25, 0.25, 0.25))
    assert not any('faces reversed' in c for c in c2)
    fcv_reads(fcv, out, 3)


@pytest.mark.parametrize('name,fmt', [('cube.off', 'off'), ('tet.obj', 'obj')])
def test_mesh_sampling_is_deterministic(tmp_path, name, fmt):
    src = tmp_path / name
    src.write_text(CUBE_OFF if fmt == 'off' else TET_OBJ)
    outs = []
    for k, seed in enumerate((7, 7, 8)):
        outs.append(tmp_path / ('o%d.contacts' % k))
        ok(src, '--out', outs[-1], '--count', 40, '--seed', seed, '--mu', '0.25')
    a, b, c = (o.read_bytes() for o in outs)
    assert a == b and a != c
    ok(src, '--out', tmp_path / 'short.contacts', '--count', 9, '--seed', 7, '--mu', '0.25')  # a prefix, in order
    assert read_contacts(tmp_path / 'short.contacts')[4] == read_contacts(outs[0])[4][:9]


@pytest.mark.parametrize('index,name', list(enumerate(CORPUS_MESHES)))
def test_corpus_meshes_import_to_the_corpus_contacts(tmp_path, index, name):
    """The same sampler as the 3D corpus: importing a corpus mesh with its seed gives its stored contacts."""
    out = tmp_path / (name + '.contacts')
    ok(MESHES / (name + '.off'), '--out', out, '--count', 100, '--seed', 20261213 + index,
       '--mu', '0x1.691e1ebc5cbbcp-3')
    strip = [l for l in out.read_text().splitlines() if not l.startswith('#')]
    stored = [l for l in (ROOT / 'corpus' / '3d' / (name + '.contacts')).read_text().splitlines()
              if not l.startswith('#')]
    assert strip == stored


def test_the_corpus_generator_uses_the_shared_sampler():
    assert gen_corpus_3d.polyhedron_sampler is surface_sampler.polyhedron_sampler
    assert gen_corpus_3d.SplitMix64 is surface_sampler.SplitMix64


def triangle_planes(verts, tris):
    planes = []
    for a, b, c in tris:
        a, b, c = verts[a], verts[b], verts[c]
        u = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1]), \
            (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2]), \
            (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        length = math.sqrt(sum(x * x for x in u))
        u = tuple(x / length for x in u)
        planes.append((u, sum(x * y for x, y in zip(u, a))))
    return planes


# a bipyramid over a skew square (equator at z = +-1/8 alternately): its faces as four non-planar quadrilaterals,
# which the importer fans from their first vertex into the eight triangles below
BI_V = [(0.0, 0.0, 1.0), (0.0, 0.0, -1.0), (1.0, 0.0, 0.125), (0.0, 1.0, -0.125), (-1.0, 0.0, 0.125),
        (0.0, -1.0, -0.125)]
BI_QUADS = [(0, 2, 3, 4), (0, 4, 5, 2), (1, 3, 2, 5), (1, 5, 4, 3)]
BI_TRIS = [(q[0], q[k], q[k + 1]) for q in BI_QUADS for k in (1, 2)]


def test_non_planar_faces_are_fanned(tmp_path, fcv):
    src = tmp_path / 'bi.off'
    src.write_text('OFF\n6 4 0\n' + ''.join('%r %r %r\n' % v for v in BI_V) +
                   ''.join('4 %d %d %d %d\n' % q for q in BI_QUADS))
    out = tmp_path / 'bi.contacts'
    ok(src, '--out', out, '--count', 200, '--mu', '0.2')
    comments, _, _, _, rows = read_contacts(out)
    assert any('4 non-planar faces fanned into triangles' in c for c in comments)
    check_on_surface_inward(rows, triangle_planes(BI_V, BI_TRIS), (0, 0, 0), tol=4e-16 * 16)
    assert len(set(tuple(r[3:]) for r in rows)) == 8
    fcv_reads(fcv, out, 3)


def test_duplicate_vertices_are_welded(tmp_path):
    """The bipyramid as 8 triangles in OBJ, every vertex listed twice and the faces using both copies: one closed
    surface, sampled as the triangles over the first copies."""
    faces = [tuple(i + 6 * (k % 2 and j == 1) for j, i in enumerate(t)) for k, t in enumerate(BI_TRIS)]
    src = tmp_path / 'bi.obj'
    src.write_text(''.join('v %r %r %r\n' % v for v in BI_V * 2) +
                   ''.join('f %d %d %d\n' % tuple(i + 1 for i in f) for f in faces))
    out = tmp_path / 'bi.contacts'
    ok(src, '--out', out, '--count', 100, '--mu', '0.2')
    comments, _, _, _, rows = read_contacts(out)
    assert any('6 duplicate vertices merged' in c for c in comments)
    check_on_surface_inward(rows, triangle_planes(BI_V, BI_TRIS), (0, 0, 0), tol=4e-16 * 16)
    plain = tmp_path / 'plain.obj'  # the same triangles without the copies: the same contacts
    plain.write_text(''.join('v %r %r %r\n' % v for v in BI_V) +
                     ''.join('f %d %d %d\n' % tuple(i + 1 for i in f) for f in BI_TRIS))
    ok(plain, '--out', tmp_path / 'plain.contacts', '--count', 100, '--mu', '0.2')
    assert read_contacts(tmp_path / 'plain.contacts')[4] == rows


def test_sliver_faces_are_sampled_without_endless_rejection():
    """An obtuse sliver triangle listed from its shortest edge: the first-edge frame accepts one try in two million;
    the importer's setting of the shared sampler (rotate=True) starts it at a better vertex, where a triangle accepts
    half of the tries. The points stay on the triangle."""
    from fractions import Fraction
    from mpmath import mp
    mp.prec = surface_sampler.PREC
    verts = [(Fraction(0), Fraction(0), Fraction(0)), (Fraction(1, 10 ** 6), Fraction(0), Fraction(0)),
             (Fraction(1), Fraction(1), Fraction(0))]
    sample = surface_sampler.polyhedron_sampler(verts, [(0, 1, 2)], rotate=True)
    rng = surface_sampler.SplitMix64(3)
    draws = 0
    nxt = rng.next

    def counting():
        nonlocal draws
        draws += 1
        return nxt()
    rng.next = counting
    for _ in range(200):
        p, n = sample(rng)
        x, y, z = (float(c) for c in p)
        assert z == 0 and [float(c) for c in n] == [0.0, 0.0, -1.0]
        assert -1e-15 <= y <= x + 1e-15 and y >= x - 1e-6 - 1e-15 and x <= 1 + 1e-15  # inside the triangle
    assert draws < 200 * 12  # one for the face, two per try, half of the tries accepted on average


def test_output_is_replaced_atomically(tmp_path):
    src = tmp_path / 'c.csv'
    src.write_text('0,0,1,0\n1,0,-1,0\n0,1,0,-1\n0,-1,0,1\n')
    out = tmp_path / 'o.contacts'
    out.write_text('old')
    ok(src, '--out', out)
    assert out.read_text().count('\n') == 4 + 5 + 3
    assert sorted(p.name for p in tmp_path.iterdir()) == ['c.csv', 'o.contacts']  # no temporary left behind
    bad = tmp_path / 'bad.csv'
    bad.write_text('0,0,1,0\n1,0,-1,0\n0,1,0,-1\n0,-1,0,0\n')
    before = out.read_bytes()
    assert imp(bad, '--out', out).returncode == 2
    assert out.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ['bad.csv', 'c.csv', 'o.contacts']


# ---------------------------------------------------------------------------------------------------------------
# Errors: one line 'fcv: FILE:LINE: message', exit 2, nothing written

GOOD2 = '0,0,1,0\n1,0,-1,0\n0,1,0,-1\n0,-1,0,1\n'
GOOD3 = '0,0,0,1,0,0\n1,0,0,-1,0,0\n0,1,0,0,-1,0\n0,-1,0,0,1,0\n'
OPEN_BOX = CUBE_OFF.replace('8 6 0', '8 5 0').replace('4 1 3 7 5\n', '')
FLAT = 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 0 2 1\n'
COLLINEAR = 'OFF\n3 2 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n3 0 2 1\n'


@pytest.mark.parametrize('name,content,args,line,message', [
    ('missing.csv', None, [], 0, 'cannot open file'),
    ('points.xyz', GOOD2, [], 0, "unknown extension '.xyz'"),
    ('cols.csv', GOOD2 + '1,2,3\n', [], 5, 'row has 3 fields, dim 2 needs 4'),
    ('first.csv', '1,2,3,4,5\n', [], 1, 'row has 5 fields, expected 4'),
    ('inf.csv', GOOD2.replace('0,1,0,-1', '0,inf,0,-1'), [], 3, "non-finite number 'inf'"),
    ('nan.csv', '# c\n' + GOOD2.replace('1,0,-1,0', 'nan,0,-1,0'), [], 3, "non-finite number 'nan'"),
    ('range.csv', GOOD2.replace('0,-1,0,1', '1e400,-1,0,1'), [], 4, "number out of range '1e400'"),
    ('word.csv', GOOD2 + '1,2,x3,4\n', [], 5, "bad number 'x3'"),
    ('zero.csv', 'px,py,nx,ny\n' + GOOD2.replace('0,-1,0,1', '0,-1,-0,0x0p+0'), [], 5, 'zero normal'),
    ('few.csv', '0,0,1,0\n1,0,-1,0\n', [], 0, '2 contacts: at least 4 are needed'),
    ('count0.csv', GOOD2, ['--count', '0'], 0, '--count 0: at least 4'),
    ('count3.csv', GOOD2, ['--count', '3'], 0, '--count 3: at least 4'),
    ('countbig.csv', GOOD2, ['--count', '5'], 0, '--count 5 exceeds the 4 contacts'),
    ('countx.csv', GOOD2, ['--count', 'many'], 0, "--count: bad whole number 'many'"),
    ('mu2.csv', GOOD2, ['--mu', '0.5'], 0, 'dim 2 takes no friction'),
    ('muneg.csv', GOOD2, ['--mu', '-1'], 0, '--mu must be >= 0'),
    ('mubad.csv', GOOD2, ['--mu', 'lots'], 0, "--mu: bad number 'lots'"),
    ('mu3.csv', GOOD3, [], 0, 'dim 3 needs --mu'),
    ('name.csv', GOOD2, ['--object', 'a/b'], 0, "bad object name 'a/b'"),
    ('nul.csv', GOOD2.replace('1,0,-1,0', '1,0\x00,-1,0'), [], 2, 'NUL byte'),
    ('open.off', OPEN_BOX, ['--count', '10', '--mu', '0.5'], 12, 'the mesh is not closed: edge 3->1'),
    ('flat.off', FLAT, ['--count', '10', '--mu', '0.5'], 0, 'encloses no volume'),
    ('line.off', COLLINEAR, ['--count', '10', '--mu', '0.5'], 0, 'degenerate mesh: zero area'),
    ('nocount.off', CUBE_OFF, ['--mu', '0.5'], 0, 'a mesh needs --count N'),
    ('nomu.off', CUBE_OFF, ['--count', '10'], 0, 'dim 3 needs --mu'),
    ('index.off', CUBE_OFF.replace('4 0 4 6 2', '4 0 4 6 8'), ['--count', '10', '--mu', '0.5'], 16,
     'vertex index 8 out of range'),
    ('twice.off', CUBE_OFF.replace('4 0 4 6 2', '4 2 6 4 0'), ['--count', '10', '--mu', '0.5'], 16,
     'used twice in the same direction'),
    ('vertex.off', CUBE_OFF.replace('\n0.5 0.5 0.5', '\n0.5 0.5 inf'), ['--count', '10', '--mu', '0.5'], 11,
     "non-finite number 'inf'"),
    ('short.off', CUBE_OFF.replace('8 6 0', '8 7 0'), ['--count', '10', '--mu', '0.5'], 0, 'unexpected end of file'),
    ('zero.obj', TET_OBJ.replace('f -4 -2 -1', 'f 0 2 3'), ['--count', '10', '--mu', '0.5'], 13, 'vertex index 0'),
    ('neg.obj', TET_OBJ.replace('f -4 -2 -1', 'f -9 -2 -1'), ['--count', '10', '--mu', '0.5'], 13,
     'vertex index -9 out of range'),
    ('ref.obj', TET_OBJ.replace('f -4 -2 -1', 'f 1/a 2 3'), ['--count', '10', '--mu', '0.5'], 13, 'bad face vertex'),
    ('noface.obj', 'v 0 0 0\nv 1 0 0\nv 0 1 0\n', ['--count', '10', '--mu', '0.5'], 0, 'no faces'),
])
def test_errors_are_one_line_with_file_and_line(tmp_path, name, content, args, line, message):
    src = tmp_path / name
    if content is not None:
        src.write_bytes(content.encode('latin-1'))
    out = tmp_path / 'out.contacts'
    r = imp(src, '--out', out, *args)
    assert r.returncode == 2
    m = ERR.fullmatch(r.stderr)
    assert m, r.stderr
    assert m.group(1) == str(src) and int(m.group(2)) == line, r.stderr
    assert message in m.group(3), r.stderr
    assert r.stdout == '' and not out.exists()


@pytest.mark.parametrize('make,message', [
    (lambda p: np.save(p, np.zeros((5, 5))), 'array of shape (5, 5)'),
    (lambda p: np.save(p, np.zeros((5, 4), dtype=np.int64)), 'dtype int64'),
    (lambda p: np.save(p, np.array([[1, 0, 1, 0]] * 3 + [[0, 0, 0, 0]], dtype=float)), 'row 3: zero normal'),
    (lambda p: np.save(p, np.array([[1, 0, 1, 0]] * 3 + [[0, np.nan, 0, 1]])), 'row 3: non-finite number'),
    (lambda p: np.save(p, np.array([[1, 0, 1, 0]] * 4, dtype=object), allow_pickle=True), 'not a NumPy .npy array'),
    (lambda p: p.write_text('1,2,3,4\n'), 'not a NumPy .npy array'),
])
def test_npy_errors(tmp_path, make, message):
    src = tmp_path / 'a.npy'
    make(src)
    r = imp(src, '--out', tmp_path / 'o.contacts')
    assert r.returncode == 2
    m = ERR.fullmatch(r.stderr)
    assert m and m.group(1) == str(src) and m.group(2) == '0' and message in m.group(3), r.stderr


def test_unwritable_output_and_usage_errors(tmp_path):
    src = tmp_path / 'g.csv'
    src.write_text(GOOD2)
    out = tmp_path / 'no-such-dir' / 'o.contacts'
    r = imp(src, '--out', out)
    assert r.returncode == 2 and r.stderr == 'fcv: %s:0: cannot write file\n' % out
    for args, message in ([[src], 'missing --out OUT'], [[src, '--out', 'x', '--bogus', '1'], "unknown option '--bogus'"],
                          [[src, '--out', 'x', '--out', 'y'], '--out given twice'],
                          [[src, '--out', 'x', '--seed', str(1 << 64)], "--seed: bad whole number"]):
        r = imp(*args)
        assert r.returncode == 2
        m = ERR.fullmatch(r.stderr)
        assert m and m.group(1) == str(src) and m.group(2) == '0' and message in m.group(3), r.stderr
    r = imp('--out', 'x')
    assert r.returncode == 2 and r.stderr.startswith('fcv: import: missing FILE') and r.stderr.count('\n') == 1
