"""The stored 3D corpus is exactly what scripts/gen_corpus_3d.py writes (byte for byte), and is well formed: six
objects, 100 contacts each, mu = tan(10 degrees), inward unit normals, every point on the surface it claims; the
generator's OFF reader rejects malformed meshes."""
import math
import subprocess
import sys
from fractions import Fraction

import pytest

from conftest import ROOT

sys.path.insert(0, str(ROOT / 'scripts'))
import gen_corpus_3d  # noqa: E402

CORPUS = ROOT / 'corpus' / '3d'
NAMES = ['tetrahedron', 'cube', 'polyhedron-18', 'l-prism', 'sphere', 'cylinder']
FACES = {'tetrahedron': 4, 'cube': 6, 'polyhedron-18': 18, 'l-prism': 8}
EPS = 1e-15


def read(name, folder=CORPUS):
    """(mu, rows) of a stored file, after checking its header; rows are 6-tuples of floats."""
    lines = [l.split('#', 1)[0].split() for l in (folder / (name + '.contacts')).read_text().splitlines()]
    lines = [t for t in lines if t]
    assert lines[0] == ['fcv-contacts', '1'] and lines[1] == ['object', name] and lines[2] == ['dim', '3']
    assert lines[3][0] == 'mu' and lines[4][0] == 'count' and len(lines[3]) == len(lines[4]) == 2
    rows = [tuple(float.fromhex(x) for x in t) for t in lines[5:]]
    assert int(lines[4][1]) == len(rows) and all(len(r) == 6 for r in rows)
    return float.fromhex(lines[3][1]), rows


def test_regenerated_corpus_is_byte_identical(tmp_path):
    subprocess.run([sys.executable, str(ROOT / 'scripts' / 'gen_corpus_3d.py'), str(tmp_path)], check=True)
    stored = sorted(p.name for p in CORPUS.glob('*.contacts'))
    fresh = sorted(p.name for p in tmp_path.glob('*.contacts'))
    assert stored == fresh == sorted(n + '.contacts' for n in NAMES)
    for name in stored:
        assert (CORPUS / name).read_bytes() == (tmp_path / name).read_bytes(), name


def test_a_smaller_count_gives_the_first_contacts_in_sampling_order(tmp_path):
    subprocess.run([sys.executable, str(ROOT / 'scripts' / 'gen_corpus_3d.py'), str(tmp_path), '--count', '7'],
                   check=True)
    for name in NAMES:
        assert read(name, tmp_path)[1] == read(name)[1][:7], name


def test_headers_count_and_friction():
    tan10 = math.tan(math.radians(10))
    for name in NAMES:
        mu, rows = read(name)
        assert len(rows) == 100, name
        assert abs(mu - tan10) <= math.ulp(tan10), name
        assert mu == read(NAMES[0])[0]


def test_unit_inward_normals_and_points_in_the_unit_ball():
    for name in NAMES:
        for r in read(name)[1]:
            assert r[0] ** 2 + r[1] ** 2 + r[2] ** 2 <= 1.0, (name, r)
            assert abs(math.sqrt(r[3] ** 2 + r[4] ** 2 + r[5] ** 2) - 1.0) <= EPS, (name, r)


def faces_of(name):
    """[(unit outward normal as floats, exact vector area, exact first vertex)] of a stored mesh."""
    verts, faces = gen_corpus_3d.read_off(str(CORPUS / 'meshes' / (name + '.off')))
    out = []
    for f in faces:
        vec = gen_corpus_3d.vector_area([verts[i] for i in f])
        length = math.sqrt(sum(c * c for c in vec))
        out.append((tuple(float(c) / length for c in vec), vec, verts[f[0]]))
    return out


def signed_distance(face, p):
    _, vec, v0 = face
    return float(sum(vec[i] * (Fraction(p[i]) - v0[i]) for i in range(3))) / math.sqrt(sum(c * c for c in vec))


@pytest.mark.parametrize('name', sorted(FACES))
def test_polyhedron_points_lie_on_a_face_with_that_normal(name):
    faces = faces_of(name)
    assert len(faces) == FACES[name]
    used = set()
    for r in read(name)[1]:
        p, n = r[:3], r[3:]
        hits = [k for k, f in enumerate(faces) if max(abs(n[i] + f[0][i]) for i in range(3)) <= EPS
                and abs(signed_distance(f, p)) <= EPS]
        assert hits, (name, r)
        used.update(hits)
        if name != 'l-prism':  # convex: inside every face plane too
            assert all(signed_distance(f, p) <= EPS for f in faces), (name, r)
    assert len(used) > len(faces) // 2, (name, used)


def test_l_prism_points_avoid_the_notch():
    for x, y, z, *_ in read('l-prism')[1]:
        assert max(abs(x), abs(y)) <= 0.25 + EPS and abs(z) <= 0.125 + EPS
        assert not (x > EPS and y > EPS), (x, y, z)  # the L misses the square (0, 1/4]^2


def test_sphere_points_and_normals_point_at_the_off_origin_centre():
    c = (Fraction(1, 10), Fraction(-7, 100), Fraction(1, 20))
    for r in read('sphere')[1]:
        p = [Fraction(x) for x in r[:3]]
        assert abs(math.sqrt(float(sum((p[i] - c[i]) ** 2 for i in range(3)))) - 0.5) <= EPS, r
        assert all(abs(float(p[i] + Fraction(r[3 + i]) / 2 - c[i])) <= EPS for i in range(3)), r


def test_cylinder_points_on_the_side_or_a_cap():
    pieces = set()
    for x, y, z, nx, ny, nz in read('cylinder')[1]:
        if abs(z) == 0.5 and (nx, ny, nz) == (0.0, 0.0, -2 * z):
            assert x * x + y * y < 0.16, (x, y, z)
            pieces.add(z)
        else:
            assert abs(math.hypot(x, y) - 0.4) <= EPS and abs(z) <= 0.5 and nz == 0.0, (x, y, z)
            assert abs(nx + x / 0.4) <= EPS and abs(ny + y / 0.4) <= EPS, (x, y, nx, ny)
            pieces.add('side')
    assert pieces == {0.5, -0.5, 'side'}


CUBE = (ROOT / 'corpus' / '3d' / 'meshes' / 'cube.off').read_text()


def test_off_reader_accepts_the_meshes_exactly():
    verts, faces = gen_corpus_3d.read_off(str(CORPUS / 'meshes' / 'polyhedron-18.off'))
    assert len(verts) == 14 and len(faces) == 18
    assert Fraction('0.43301270189221932338') in {v[1] for v in verts}  # the decimal itself, not a double
    assert sorted(len(f) for f in gen_corpus_3d.read_off(str(CORPUS / 'meshes' / 'l-prism.off'))[1]) == [4] * 6 + [6] * 2


@pytest.mark.parametrize('edit, message', [
    (lambda s: s.replace('4 1 3 7 5', '4 1 3 7 8'), 'out of range'),
    (lambda s: s.replace('OFF', 'OF', 1), "header line 'OFF'"),
    (lambda s: s.replace('8 6 0', '8 7 0'), 'unexpected end of file'),
    (lambda s: s.replace('4 1 3 7 5', '3 1 3 7 5'), 'announces 3 vertices'),
    (lambda s: s.replace('\n0.5 0.5 0.5\n', '\n0.5 0.5 0.6\n'), 'not planar'),
    (lambda s: s.replace('\n0.5 0.5 0.5\n', '\n0.5 0.5 x\n'), '3 decimal numbers'),
    (lambda s: s.replace('8 6 0', '8 5 0').replace('4 1 3 7 5\n', ''), 'not closed'),
    (lambda s: s.replace('4 1 3 7 5', '4 5 7 3 1'), 'same direction'),
    (lambda s: s.replace('4 0 2 3 1', '4 0 3 2 1'), 'degenerate face'),  # a symmetric bow tie: zero area
    (lambda s: s + '3 0 1 2\n', 'data after the last face'),
])
def test_off_reader_rejects_malformed_off(edit, message):
    bad = edit(CUBE)
    assert bad != CUBE
    with pytest.raises(gen_corpus_3d.OffError, match=message):
        gen_corpus_3d.parse_off(bad, 'bad.off')


def test_off_reader_rejects_self_intersecting_faces():
    q = [(Fraction(0), Fraction(0), Fraction(0)), (Fraction(3), Fraction(1), Fraction(0)),
         (Fraction(3), Fraction(0), Fraction(0)), (Fraction(0), Fraction(2), Fraction(0))]  # a lopsided bow tie
    assert gen_corpus_3d.vector_area(q) != (0, 0, 0)
    assert not gen_corpus_3d._is_simple(q, gen_corpus_3d.vector_area(q))
    assert gen_corpus_3d._is_simple([q[0], q[2], q[1], q[3]], gen_corpus_3d.vector_area([q[0], q[2], q[1], q[3]]))


def test_off_reader_rejects_faces_clockwise_from_outside():
    lines = CUBE.splitlines()
    flipped = [l if not l.startswith('4 ') else ' '.join(['4'] + l.split()[1:][::-1]) for l in lines]
    with pytest.raises(gen_corpus_3d.OffError, match='clockwise'):
        gen_corpus_3d.parse_off('\n'.join(flipped) + '\n', 'flipped.off')
