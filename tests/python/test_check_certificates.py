"""scripts/check_certificates.py re-verifies force-closure certificates exactly; hand-made dim-3 cases."""
import importlib.util
import itertools
import json
import random
import sys
from fractions import Fraction

import pytest
import sympy

from conftest import ROOT, run

SCRIPT = ROOT / 'scripts' / 'check_certificates.py'

_spec = importlib.util.spec_from_file_location('check_certificates', SCRIPT)
cc = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(cc)

X01 = '0x1.999999999999ap-4'  # the double nearest 0.1


# ---------------------------------------------------------------- helpers

def q(x):
    """Exact rational string "p/q" or "p"."""
    x = Fraction(x)
    return str(x.numerator) if x.denominator == 1 else '%d/%d' % (x.numerator, x.denominator)


def num(x):
    """A contacts-file token: strings pass through, numbers must be exact doubles (written as hex)."""
    if isinstance(x, str):
        return x
    f = float(x)
    assert Fraction(f) == Fraction(x), 'not a double: %r' % (x,)
    return f.hex()


def write_contacts(path, rows, mu='0x1p-1', name='obj', count=None, dim=3):
    lines = ['# test contacts  (comment)', 'fcv-contacts 1', 'object %s' % name, 'dim %d' % dim,
             'mu %s   # friction' % mu, '', 'count %d' % (len(rows) if count is None else count)]
    lines += [' '.join(num(x) for x in r) for r in rows]
    path.write_text('\n'.join(lines) + '\n', encoding='utf-8')
    return path


def write_certs(path, certs, mu, contacts_file, n=None, obj='obj', extra=None):
    doc = {'input': {'file': str(contacts_file), 'object': obj, 'dim': 3, 'mu': float(Fraction(mu))},
           'mu': mu, 'certificates': certs}
    if n is not None:
        doc['input']['n'] = n
    if extra:
        doc.update(extra)
    path.write_text(json.dumps(doc), encoding='utf-8')
    return path


def check(cert_path, *args, **kw):
    return run(sys.executable, SCRIPT, cert_path, *args, **kw)


def vec(v):
    return [q(x) for x in v]


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def sympy_grasp_rank(points):
    cols = []
    for p in points:
        P = sympy.Matrix([[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])
        cols.append(sympy.Matrix.vstack(sympy.eye(3), P))
    return sympy.Matrix.hstack(*cols).rank()


# tetrahedral grasp: lines of action through the origin, normals along the unperturbed forces
TET_N = [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)]
TET_P = [tuple(-c for c in n) for n in TET_N]


def tet_forces(eps):
    """Forces n_i with +-eps (0,1,1) added to the first two: sum f = 0 and sum p x f = 0 for every eps."""
    t = (0, Fraction(eps), Fraction(eps))
    f = [tuple(Fraction(c) for c in n) for n in TET_N]
    f[0] = tuple(a + b for a, b in zip(f[0], t))
    f[1] = tuple(a - b for a, b in zip(f[1], t))
    return f


def tet_contacts(tmp_path, mu='0x1p-1'):
    return write_contacts(tmp_path / 'tet.contacts', [p + n for p, n in zip(TET_P, TET_N)], mu=mu)


def fc_cert(quad, forces, **extra):
    c = {'quad': list(quad), 'verdict': 'fc', 'forces': [vec(f) for f in forces]}
    c.update(extra)
    return c


def nfc_cert(quad, v):
    return {'quad': list(quad), 'verdict': 'not-fc', 'direction': vec(v)}


# ---------------------------------------------------------------- 1. valid fc

def test_tetrahedral_construction_is_an_fc_witness():
    """The test's own sympy check that the construction below is what the checker is asked to accept."""
    f = tet_forces(Fraction(1, 10))
    mu = sympy.Rational(1, 2)
    assert sympy_grasp_rank(TET_P) == 6
    assert [sum(c) for c in zip(*f)] == [0, 0, 0]
    assert [sum(c) for c in zip(*(cross(p, fi) for p, fi in zip(TET_P, f)))] == [0, 0, 0]
    for n, fi in zip(TET_N, f):
        fn = sum(a * b for a, b in zip(fi, n))
        fxn = cross(fi, n)
        assert fn > 0 and mu ** 2 * fn ** 2 > sum(c * c for c in fxn)


@pytest.mark.parametrize('eps', [0, Fraction(1, 10), Fraction(-1, 3)])
def test_valid_fc_certificate(tmp_path, eps):
    c = tet_contacts(tmp_path)
    j = write_certs(tmp_path / 'c.json', [fc_cert(range(4), tet_forces(eps))], '1/2', c, n=4)
    out = check(j)
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.splitlines() == ['checked 1 certificates: fc 1, not-fc 0, undecided 0; invalid 0']
    same = check(j, '--sympy-rank', '--quiet')
    assert same.returncode == 0 and same.stdout == out.stdout


def test_fc_forces_follow_the_quad_order(tmp_path):
    c = tet_contacts(tmp_path)
    f = tet_forces(Fraction(1, 10))
    order = [2, 0, 3, 1]
    good = fc_cert(order, [f[i] for i in order])
    bad = fc_cert(order, f)  # forces in the file's order, not the quad's
    out = check(write_certs(tmp_path / 'c.json', [good, bad], '1/2', c))
    assert out.returncode == 1
    assert 'invalid 1' in out.stdout
    assert 'invalid: quad [2, 0, 3, 1]:' in out.stdout


# ---------------------------------------------------------------- 2. invalid fc

def test_fc_nudged_force_breaks_equilibrium(tmp_path):
    c = tet_contacts(tmp_path)
    f = tet_forces(Fraction(1, 10))
    f[2] = (f[2][0] + Fraction(1, 10 ** 12), f[2][1], f[2][2])
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(range(4), f)], '1/2', c))
    assert out.returncode == 1, out.stdout
    assert 'invalid: quad [0, 1, 2, 3]: no equilibrium: sum of forces' in out.stdout


def test_fc_torque_imbalance(tmp_path):
    # same forces, contact 0 moved along x: the forces still sum to zero but the torques do not
    rows = [p + n for p, n in zip(TET_P, TET_N)]
    rows[0] = (-2, -1, -1) + TET_N[0]
    c = write_contacts(tmp_path / 't.contacts', rows)
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(range(4), tet_forces(Fraction(1, 10)))], '1/2', c))
    assert out.returncode == 1
    assert 'sum of torques' in out.stdout


def test_fc_force_outside_its_cone(tmp_path):
    c = tet_contacts(tmp_path)
    f = tet_forces(10)  # still in equilibrium, but the first two forces are ~31.6 deg off their normals
    assert [sum(x) for x in zip(*f)] == [0, 0, 0]
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(range(4), f)], '1/2', c))
    assert out.returncode == 1
    assert 'force 0 (contact 0) is not strictly inside its friction cone' in out.stdout


def test_fc_force_on_the_cone_boundary_is_not_strictly_inside(tmp_path):
    rows = [(0, 0, 0, 0, 0, 1)] * 4
    c = write_contacts(tmp_path / 'b.contacts', rows, mu='1')
    f = [(1, 0, 1), (-1, 0, 1), (0, 0, 1), (0, 0, 1)]  # |f_t| = mu f_n on the first two
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(range(4), f)], '1', c))
    assert out.returncode == 1
    assert 'force 0 (contact 0) is not strictly inside' in out.stdout


def test_fc_pulling_force_is_rejected(tmp_path):
    # -n is inside mu^2 (f.n)^2 > |f x n|^2 but points outward: f.n < 0
    c = tet_contacts(tmp_path)
    f = [tuple(-x for x in fi) for fi in tet_forces(0)]
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(range(4), f)], '1/2', c))
    assert out.returncode == 1
    assert 'f.n = -3 <= 0' in out.stdout


def test_fc_with_mu_zero(tmp_path):
    c = tet_contacts(tmp_path, mu='0')
    off_normal = fc_cert(range(4), tet_forces(Fraction(1, 10)))
    along_normal = fc_cert(range(4), tet_forces(0))
    out = check(write_certs(tmp_path / 'c.json', [off_normal, along_normal], '0', c))
    assert out.returncode == 1
    lines = out.stdout.splitlines()
    assert lines[0] == 'checked 2 certificates: fc 2, not-fc 0, undecided 0; invalid 2'
    assert lines[1] == 'invalid: quad [0, 1, 2, 3]: force 0 (contact 0) is not along the normal (mu = 0)'
    # columns (n_i, p_i x n_i) = (n_i, 0): rank 3 (and with four contacts it could never reach 6)
    assert lines[2] == 'invalid: quad [0, 1, 2, 3]: grasp map has rank 3 < 6'


def test_fc_two_point_squeeze_has_rank_5(tmp_path):
    # antipodal squeeze (each of the two points holds two identical contacts of the quad): in equilibrium,
    # strictly inside the cones, but it cannot resist torque about the axis
    c = write_contacts(tmp_path / 'a.contacts', [(1, 0, 0, -1, 0, 0), (-1, 0, 0, 1, 0, 0)] * 2)
    cert = fc_cert(range(4), [(-1, 0, 0), (1, 0, 0)] * 2)
    out = check(write_certs(tmp_path / 'c.json', [cert], '1/2', c))
    assert out.returncode == 1
    assert out.stdout.splitlines()[1] == 'invalid: quad [0, 1, 2, 3]: grasp map has rank 5 < 6'
    assert check(write_certs(tmp_path / 'c.json', [cert], '1/2', c), '--sympy-rank').stdout == out.stdout


def test_fc_wrong_number_of_forces_and_bad_numbers(tmp_path):
    c = tet_contacts(tmp_path)
    f = [vec(x) for x in tet_forces(0)]
    certs = [{'quad': [0, 1, 2, 3], 'verdict': 'fc', 'forces': f[:3]},
             {'quad': [0, 1, 2, 3], 'verdict': 'fc', 'forces': [[1, 1, 1]] + f[1:]},
             {'quad': [0, 1, 2, 3], 'verdict': 'fc', 'forces': [['1.0', '1', '1']] + f[1:]},
             {'quad': [0, 1, 2, 3], 'verdict': 'fc', 'forces': [['1/0', '1', '1']] + f[1:]},
             {'quad': [0, 1, 2, 3], 'verdict': 'fc'}]
    out = check(write_certs(tmp_path / 'c.json', certs, '1/2', c))
    assert out.returncode == 1
    assert 'invalid 5' in out.stdout
    assert '3 forces for 4 contacts' in out.stdout
    assert 'zero denominator' in out.stdout


# ---------------------------------------------------------------- 3. not-fc on a face

FACE = [(1, 1, 0, 0, 0, 1), (-1, 1, 0, 0, 0, 1), (-1, -1, 0, 0, 0, 1), (1, -1, 0, 0, 0, 1)]


@pytest.mark.parametrize('v', [(0, 0, -1, 0, 0, 0), (0, 0, -3, Fraction(1, 2), 0, 0), (1, 0, -1, 0, 0, 0)])
def test_valid_not_fc_face(tmp_path, v):
    c = write_contacts(tmp_path / 'face.contacts', FACE, mu='0x1p-2')
    out = check(write_certs(tmp_path / 'c.json', [nfc_cert(range(4), v)], '1/4', c))
    assert out.returncode == 0, out.stdout
    assert 'not-fc 1' in out.stdout and 'invalid 0' in out.stdout


@pytest.mark.parametrize('v, reason', [
    ((0, 0, 1, 0, 0, 0), 'contact 0: u.n = 1 > 0'),
    ((5, 0, -1, 0, 0, 0), 'contact 0: -u is outside the dual friction cone'),
    ((0, 0, 0, 0, 0, 0), 'direction is zero'),
    ((0, 0, -1, 0, 0), '"direction" is not a list of 6 rationals'),
])
def test_invalid_not_fc_face(tmp_path, v, reason):
    c = write_contacts(tmp_path / 'face.contacts', FACE, mu='0x1p-2')
    out = check(write_certs(tmp_path / 'c.json', [nfc_cert(range(4), v)], '1/4', c))
    assert out.returncode == 1
    assert out.stdout.splitlines()[1] == 'invalid: quad [0, 1, 2, 3]: ' + reason


def test_not_fc_mu_zero_only_needs_the_half_space(tmp_path):
    # frictionless: u = (1, 0, -1) has u.n < 0, enough for mu = 0; the same direction fails for large mu
    c = write_contacts(tmp_path / 'face.contacts', FACE, mu='0')
    assert check(write_certs(tmp_path / 'c.json', [nfc_cert(range(4), (1, 0, -1, 0, 0, 0))], '0', c)).returncode == 0
    c = write_contacts(tmp_path / 'face2.contacts', FACE, mu='2')
    assert check(write_certs(tmp_path / 'd.json', [nfc_cert(range(4), (1, 0, -1, 0, 0, 0))], '2', c)).returncode == 1


# ---------------------------------------------------------------- 4. antipodal pair

def test_two_point_antipodal_not_fc(tmp_path):
    p1, p2 = (Fraction(1), Fraction(0), Fraction(0)), (Fraction(-1), Fraction(1), Fraction(0))
    b = tuple(y - x for x, y in zip(p1, p2))
    rows = [p1 + b, p2 + tuple(-x for x in b)] * 2  # inward normals along the line through both points
    c = write_contacts(tmp_path / 'pair.contacts', rows, mu='0x1p-1')
    a = tuple(-x for x in cross(b, p1))
    out = check(write_certs(tmp_path / 'c.json', [nfc_cert(range(4), a + b)], '1/2', c))
    assert out.returncode == 0, out.stdout
    # u_i = 0 at every contact, so -v is a certificate as well
    minus = tuple(-x for x in a + b)
    assert check(write_certs(tmp_path / 'd.json', [nfc_cert(range(4), minus)], '1/2', c)).returncode == 0
    # moving a off the line: u = (1, 0, 0) at every contact, and u.n_1 = 2 > 0
    a2 = (a[0] + 1, a[1], a[2])
    out = check(write_certs(tmp_path / 'e.json', [nfc_cert(range(4), a2 + b)], '1/2', c))
    assert out.returncode == 1
    assert 'invalid: quad [0, 1, 2, 3]: contact 1: u.n = 2 > 0' in out.stdout


# ---------------------------------------------------------------- 5. bookkeeping and input errors

def test_undecided_is_counted_and_fails_beyond_max_undecided(tmp_path):
    c = tet_contacts(tmp_path)
    certs = [{'quad': [0, 1, 2, 3], 'verdict': 'undecided', 'why': 'budget'},
             fc_cert(range(4), tet_forces(0), note='extra keys are ignored'),
             {'quad': [3, 2, 1, 0], 'verdict': 'undecided'}]
    j = write_certs(tmp_path / 'c.json', certs, '1/2', c, extra={'version': 7})
    summary = 'checked 3 certificates: fc 1, not-fc 0, undecided 2; invalid 0'
    out = check(j)  # default --max-undecided 0
    assert out.returncode == 1, out.stdout
    assert out.stdout.splitlines() == [summary, 'too many undecided: 2 > 0 (--max-undecided)']
    out = check(j, '--max-undecided', '1')
    assert out.returncode == 1, out.stdout
    assert out.stdout.splitlines() == [summary, 'too many undecided: 2 > 1 (--max-undecided)']
    for k in ('2', '3'):
        out = check(j, '--max-undecided', k)
        assert out.returncode == 0, out.stdout
        assert out.stdout.splitlines() == [summary]


def test_one_undecided_fails_by_default(tmp_path):
    c = tet_contacts(tmp_path)
    j = write_certs(tmp_path / 'c.json', [{'quad': [0, 1, 2, 3], 'verdict': 'undecided'}], '1/2', c)
    out = check(j)
    assert out.returncode == 1, out.stdout
    assert out.stdout.splitlines() == ['checked 1 certificates: fc 0, not-fc 0, undecided 1; invalid 0',
                                       'too many undecided: 1 > 0 (--max-undecided)']
    out = check(j, '--max-undecided', '1')
    assert out.returncode == 0, out.stdout
    assert out.stdout.splitlines() == ['checked 1 certificates: fc 0, not-fc 0, undecided 1; invalid 0']
    assert cc.main([str(j), '--quiet']) == 1 and cc.main([str(j), '--quiet', '--max-undecided', '1']) == 0


def test_too_many_undecided_is_reported_beside_invalid_certificates(tmp_path):
    c = tet_contacts(tmp_path)
    certs = [{'quad': [0, 1, 2, 3], 'verdict': 'undecided'}, nfc_cert(range(4), (0,) * 6)]
    out = check(write_certs(tmp_path / 'c.json', certs, '1/2', c))
    assert out.returncode == 1
    assert out.stdout.splitlines() == ['checked 2 certificates: fc 0, not-fc 1, undecided 1; invalid 1',
                                       'invalid: quad [0, 1, 2, 3]: direction is zero',
                                       'too many undecided: 1 > 0 (--max-undecided)']
    # allowing the undecided one does not excuse the invalid one
    assert check(write_certs(tmp_path / 'c.json', certs, '1/2', c), '--max-undecided', '1').returncode == 1


@pytest.mark.parametrize('bad', ['-1', 'x', '1.5'])
def test_max_undecided_must_be_a_count(tmp_path, bad):
    c = tet_contacts(tmp_path)
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(range(4), tet_forces(0))], '1/2', c), '--max-undecided', bad)
    assert out.returncode == 2 and out.stdout == ''
    assert '--max-undecided' in out.stderr


def test_mu_mismatch_exits_1(tmp_path):
    c = tet_contacts(tmp_path, mu='0x1.8p-1')
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(range(4), tet_forces(0))], '1/2', c))
    assert out.returncode == 1
    assert 'invalid: file: certificate mu 1/2 differs from the contacts file mu 0x1.8000000000000p-1 = 3/4' \
        in out.stdout


def test_mu_must_be_the_exact_double(tmp_path):
    c = tet_contacts(tmp_path, mu='0.1')
    cert = [fc_cert(range(4), tet_forces(0))]
    assert check(write_certs(tmp_path / 'c.json', cert, '1/10', c)).returncode == 1
    out = check(write_certs(tmp_path / 'd.json', cert, q(Fraction(0.1)), c))
    assert out.returncode == 0, out.stdout


def test_header_mismatches_exit_1(tmp_path):
    c = tet_contacts(tmp_path)
    cert = [fc_cert(range(4), tet_forces(0))]
    out = check(write_certs(tmp_path / 'c.json', cert, '1/2', c, n=5))
    assert out.returncode == 1 and 'input.n is 5' in out.stdout
    out = check(write_certs(tmp_path / 'd.json', cert, '1/2', c, obj='other'))
    assert out.returncode == 1 and 'input.object' in out.stdout


@pytest.mark.parametrize('quad, reason', [
    ([0, 1, 2, 4], 'index 4 out of range 0..3'),
    ([0, 1, 2, -1], 'index -1 out of range 0..3'),
    ([0, 1, 1, 2], 'repeated index'),
    ([3, 0, 3, 3], 'repeated index'),
    ([0, 1, 2], '"quad" has 3 indices, not 4'),
    ([0, 1], '"quad" has 2 indices, not 4'),
    ([0], '"quad" has 1 index, not 4'),
    ([0, 1, 2, 3, 0], '"quad" has 5 indices, not 4'),
])
def test_bad_indices_exit_1(tmp_path, quad, reason):
    c = tet_contacts(tmp_path)
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(quad, tet_forces(0))], '1/2', c))
    assert out.returncode == 1
    assert out.stdout.splitlines()[1] == 'invalid: quad [%s]: %s' % (', '.join(map(str, quad)), reason)


@pytest.mark.parametrize('verdict', ['fc', 'not-fc', 'undecided'])
@pytest.mark.parametrize('quad, reason', [
    ([0, 1, 2], '"quad" has 3 indices, not 4'),
    ([0, 1, 2, 3, 4], '"quad" has 5 indices, not 4'),
    ([0, 1, 2, 2], 'repeated index'),
    ([0, 1, 2, 5], 'index 5 out of range 0..4'),
])
def test_quads_need_four_distinct_in_range_indices_for_every_verdict(tmp_path, verdict, quad, reason):
    # five contacts on the face z = 0: the not-fc direction (0, 0, -1, 0, 0, 0) is sound for every subset of them,
    # so only the quad's shape can make the not-fc and undecided entries invalid
    c = write_contacts(tmp_path / 'face5.contacts', FACE + [(0, 0, 0, 0, 0, 1)], mu='0x1p-2')
    cert = {'fc': fc_cert(quad, [(0, 0, 1)] * len(quad)), 'not-fc': nfc_cert(quad, (0, 0, -1, 0, 0, 0)),
            'undecided': {'quad': quad, 'verdict': 'undecided'}}[verdict]
    out = check(write_certs(tmp_path / 'c.json', [cert], '1/4', c), '--max-undecided', '1')
    assert out.returncode == 1, out.stdout
    lines = out.stdout.splitlines()
    assert lines[0] == 'checked 1 certificates: fc %d, not-fc %d, undecided %d; invalid 1' \
        % tuple(int(verdict == v) for v in ('fc', 'not-fc', 'undecided'))
    assert lines[1:] == ['invalid: quad [%s]: %s' % (', '.join(map(str, quad)), reason)]
    # the same entry on a well-formed quad: not-fc and undecided pass
    if verdict != 'fc':
        cert['quad'] = [0, 1, 2, 4]
        assert check(write_certs(tmp_path / 'd.json', [cert], '1/4', c), '--max-undecided', '1').returncode == 0


def test_two_index_quads_are_rejected_even_when_the_certificate_is_sound(tmp_path):
    # the antipodal pair's not-fc direction is a sound certificate for the quad [0, 1] (see above), but fcv writes
    # quads of four contacts: a two-index quad is malformed
    p1, p2 = (Fraction(1), Fraction(0), Fraction(0)), (Fraction(-1), Fraction(1), Fraction(0))
    b = tuple(y - x for x, y in zip(p1, p2))
    c = write_contacts(tmp_path / 'pair.contacts', [p1 + b, p2 + tuple(-x for x in b)] * 2, mu='0x1p-1')
    a = tuple(-x for x in cross(b, p1))
    assert check(write_certs(tmp_path / 'c.json', [nfc_cert(range(4), a + b)], '1/2', c)).returncode == 0
    out = check(write_certs(tmp_path / 'd.json', [nfc_cert([0, 1], a + b)], '1/2', c))
    assert out.returncode == 1
    assert out.stdout.splitlines()[1] == 'invalid: quad [0, 1]: "quad" has 2 indices, not 4'


def test_bad_entries_exit_1(tmp_path):
    c = tet_contacts(tmp_path)
    certs = [{'quad': [0, 1, 2, 3], 'verdict': 'maybe'},
             {'quad': [0], 'verdict': 'undecided'},
             {'quad': [0, 1, '2', 3], 'verdict': 'undecided'},
             {'quad': [0, 1, True, 3], 'verdict': 'undecided'},
             'not an object']
    out = check(write_certs(tmp_path / 'c.json', certs, '1/2', c))
    assert out.returncode == 1
    lines = out.stdout.splitlines()
    assert lines[0] == 'checked 5 certificates: fc 0, not-fc 0, undecided 3; invalid 5'
    assert lines[1] == 'invalid: quad [0, 1, 2, 3]: unknown verdict "maybe"'
    assert lines[2] == 'invalid: quad [0]: "quad" has 1 index, not 4'
    assert lines[3] == 'invalid: entry 2: "quad" is not a list of 4 integers'
    assert lines[4] == 'invalid: entry 3: "quad" is not a list of 4 integers'
    assert lines[5] == 'invalid: entry 4: entry is not an object'
    assert lines[6:] == ['too many undecided: 3 > 0 (--max-undecided)']


def test_at_most_20_invalid_lines(tmp_path):
    c = tet_contacts(tmp_path)
    out = check(write_certs(tmp_path / 'c.json', [nfc_cert(range(4), (0,) * 6)] * 30, '1/2', c))
    assert out.returncode == 1
    lines = out.stdout.splitlines()
    assert lines[0].endswith('invalid 30') and len(lines) == 21


@pytest.mark.parametrize('text', ['{"input": {', '[]', '{"input": {"file": "x"}, "mu": "1/2"}',
                                  '{"input": {"file": "x"}, "mu": 0.5, "certificates": []}',
                                  '{"input": {"file": "x"}, "mu": "-1/2", "certificates": []}'])
def test_malformed_json_exits_2(tmp_path, text):
    tet_contacts(tmp_path)
    j = tmp_path / 'c.json'
    j.write_text(text.replace('"x"', json.dumps(str(tmp_path / 'tet.contacts'))))
    out = check(j)
    assert out.returncode == 2
    assert out.stdout == ''
    assert len(out.stderr.splitlines()) == 1 and out.stderr.startswith('check_certificates: ')


def test_missing_files_exit_2(tmp_path):
    out = check(tmp_path / 'nope.json')
    assert out.returncode == 2 and 'no such certificate file' in out.stderr
    j = write_certs(tmp_path / 'c.json', [], '1/2', tmp_path / 'nope.contacts')
    out = check(j)
    assert out.returncode == 2 and 'not found' in out.stderr


@pytest.mark.parametrize('mutate', [
    lambda rows: (rows[:-1], {}),                                     # count mismatch
    lambda rows: (rows + [rows[0]], {}),                              # too many lines
    lambda rows: ([('nan',) + rows[0][1:]] + rows[1:], {}),           # NaN
    lambda rows: ([('inf',) + rows[0][1:]] + rows[1:], {}),           # infinity
    lambda rows: ([('1e400',) + rows[0][1:]] + rows[1:], {}),         # decimal overflow
    lambda rows: ([('0x1p2000',) + rows[0][1:]] + rows[1:], {}),      # hex overflow
    lambda rows: ([('1_0',) + rows[0][1:]] + rows[1:], {}),           # not a C number
    lambda rows: ([rows[0][:3] + (0, 0, '-0x0p+0')] + rows[1:], {}),  # zero normal
    lambda rows: ([rows[0][:5]] + rows[1:], {}),                      # arity
    lambda rows: (rows, {'dim': 2}),
    lambda rows: (rows, {'mu': '-0x1p-1'}),
    lambda rows: (rows, {'name': 'bad name!'}),
])
def test_malformed_contacts_exit_2(tmp_path, mutate):
    rows, kw = mutate([p + n for p, n in zip(TET_P, TET_N)])
    kw.setdefault('count', 4)
    c = write_contacts(tmp_path / 'bad.contacts', rows, **kw)
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(range(4), tet_forces(0))], '1/2', c))
    assert out.returncode == 2, out.stdout
    assert len(out.stderr.splitlines()) == 1 and out.stderr.startswith('check_certificates: ')


def test_header_out_of_order_exits_2(tmp_path):
    c = tmp_path / 'h.contacts'
    c.write_text('fcv-contacts 1\ndim 3\nobject obj\nmu 0\ncount 0\n')
    out = check(write_certs(tmp_path / 'c.json', [], '0', c))
    assert out.returncode == 2 and 'expected "object VALUE"' in out.stderr


def test_contacts_location(tmp_path):
    sub = tmp_path / 'sub'
    sub.mkdir()
    tet_contacts(sub)
    cert = [fc_cert(range(4), tet_forces(0))]
    # input.file relative to the JSON's directory (the current directory is elsewhere)
    j = write_certs(sub / 'c.json', cert, '1/2', 'tet.contacts')
    assert check(j, cwd=str(tmp_path)).returncode == 0
    # input.file as given, relative to the current directory
    j2 = write_certs(tmp_path / 'd.json', cert, '1/2', 'sub/tet.contacts')
    assert check(j2, cwd=str(tmp_path)).returncode == 0
    # --contacts wins over a bogus input.file
    j3 = write_certs(tmp_path / 'e.json', cert, '1/2', 'nowhere.contacts')
    assert check(j3).returncode == 2
    assert check(j3, '--contacts', sub / 'tet.contacts').returncode == 0


def test_progress_on_stderr(tmp_path):
    c = tet_contacts(tmp_path)
    j = write_certs(tmp_path / 'c.json', [{'quad': [0, 1, 2, 3], 'verdict': 'undecided'}] * 20000, '1/2', c)
    out = check(j, '--max-undecided', '20000')
    assert out.returncode == 0
    assert out.stderr.splitlines() == ['check_certificates: 10000/20000 certificates, 0 invalid',
                                       'check_certificates: 20000/20000 certificates, 0 invalid']
    out = check(j, '--quiet', '--max-undecided', '20000')
    assert out.returncode == 0 and out.stderr == ''
    assert out.stdout.startswith('checked 20000 certificates: fc 0, not-fc 0, undecided 20000; invalid 0')


# ---------------------------------------------------------------- 5b. coverage of the compared queries (--compare-json)

FACE5 = FACE + [(0, 0, 0, 0, 0, 1)]  # five contacts on the face z = 0: (0, 0, -1, 0, 0, 0) is not-fc for every quad
ALL5 = [list(x) for x in itertools.combinations(range(5), 4)]


def face5(tmp_path):
    return write_contacts(tmp_path / 'face5.contacts', FACE5, mu='0x1p-2')


def write_compare(path, contacts_file, n, queries, oracle='complete', counts=(0, None, None), sample=None,
                  obj='obj', dim=3, mu=0.25):
    """A compare JSON shaped like the one of `fcv compare FILE3D --json PATH` (harness/compare_render.cpp, the spatial layout)."""
    doc = {'input': {'file': str(contacts_file), 'object': obj, 'dim': dim, 'n': n, 'mu': mu}, 'queries': queries}
    if sample is not None:
        doc['sample'] = sample
    doc['oracle'] = oracle
    for k, v in zip(('oracle_fc', 'oracle_not_fc', 'oracle_undecided'), counts):
        if v is not None:
            doc[k] = v
    doc['methods'] = [{'name': oracle, 'fc': counts[0]}]
    path.write_text(json.dumps(doc), encoding='utf-8')
    return path


def face5_run(tmp_path, quads, sample=None, queries=None, counts=None, **kw):
    """Certificates (not-fc) on the given quads and the matching compare JSON: (certificate path, compare path)."""
    c = face5(tmp_path)
    certs = [nfc_cert(qd, (0, 0, -1, 0, 0, 0)) for qd in quads]
    j = write_certs(tmp_path / 'c.json', certs, '1/4', c, n=5)
    cmp = write_compare(tmp_path / 'cmp.json', c, 5, len(quads) if queries is None else queries, sample=sample,
                        counts=(0, len(quads), 0) if counts is None else counts, **kw)
    return j, cmp


def compare_lines(out):
    return [x for x in out.stdout.splitlines() if x.startswith('invalid: compare: ')]


def test_compare_json_all_quadruples_exactly_once(tmp_path):
    j, cmp = face5_run(tmp_path, ALL5)
    out = check(j, '--compare-json', cmp)
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.splitlines() == ['checked 5 certificates: fc 0, not-fc 5, undecided 0; invalid 0']
    # any order of the quads and of the indices inside a quad is the same coverage
    j, cmp = face5_run(tmp_path, [list(reversed(x)) for x in reversed(ALL5)])
    assert check(j, '--compare-json', cmp).returncode == 0
    assert check(j).returncode == 0  # without --compare-json nothing is asked of the coverage


def test_compare_json_queries_count_differs(tmp_path):
    j, cmp = face5_run(tmp_path, ALL5, queries=6)
    out = check(j, '--compare-json', cmp)
    assert out.returncode == 1, out.stdout
    assert out.stdout.splitlines()[0] == 'checked 5 certificates: fc 0, not-fc 5, undecided 0; invalid 0'
    assert compare_lines(out) == ['invalid: compare: compare JSON has 6 queries, the certificate file has 5 '
                                  'certificates']
    j, cmp = face5_run(tmp_path, ALL5[:3], queries=4, sample={'count': 4, 'seed': 1})
    out = check(j, '--compare-json', cmp)
    assert out.returncode == 1
    assert 'invalid: compare: compare JSON has 4 queries, the certificate file has 3 certificates' in out.stdout
    assert 'invalid: compare: compare JSON sample.count is 4, the certificate file has 3 certificates' in out.stdout


def test_compare_json_missing_quadruple(tmp_path):
    # the count agrees (queries 4) but the run was on all C(5, 4) = 5 quadruples: [0, 1, 3, 4] has no certificate
    j, cmp = face5_run(tmp_path, [x for x in ALL5 if x != [0, 1, 3, 4]])
    out = check(j, '--compare-json', cmp)
    assert out.returncode == 1, out.stdout
    assert compare_lines(out) == [
        'invalid: compare: 1 of the C(5, 4) = 5 quadruples have no certificate (the compare JSON has no "sample": '
        'all quadruples were compared)',
        'invalid: compare: quadruple [0, 1, 3, 4] has no certificate']
    # with a "sample" object the same certificates are a complete answer to a sample of 4 quadruples
    j, cmp = face5_run(tmp_path, [x for x in ALL5 if x != [0, 1, 3, 4]], sample={'count': 4, 'seed': 7})
    out = check(j, '--compare-json', cmp)
    assert out.returncode == 0, out.stdout


@pytest.mark.parametrize('sample', [None, {'count': 5, 'seed': 1}])
@pytest.mark.parametrize('dup', [[0, 1, 2, 3], [3, 1, 0, 2]])
def test_compare_json_duplicated_quadruple(tmp_path, sample, dup):
    # five certificates, as many as the queries, but [0, 1, 2, 3] twice (as given or permuted) and [1, 2, 3, 4] never
    quads = [x for x in ALL5 if x != [1, 2, 3, 4]] + [dup]
    j, cmp = face5_run(tmp_path, quads, sample=sample)
    out = check(j, '--compare-json', cmp)
    assert out.returncode == 1, out.stdout
    lines = compare_lines(out)
    assert lines[:2] == ['invalid: compare: 1 quadruples have more than one certificate (1 certificates too many)',
                         'invalid: compare: quadruple [0, 1, 2, 3] has 2 certificates']
    if sample is None:
        assert lines[2:] == ['invalid: compare: 1 of the C(5, 4) = 5 quadruples have no certificate (the compare '
                             'JSON has no "sample": all quadruples were compared)',
                             'invalid: compare: quadruple [1, 2, 3, 4] has no certificate']
    else:
        assert lines[2:] == []


def test_compare_json_oracle_counts(tmp_path):
    # an fc certificate: the tetrahedral grasp (mu 1/2)
    t = tet_contacts(tmp_path)
    certs = [fc_cert(range(4), tet_forces(0))]
    j = write_certs(tmp_path / 't.json', certs, '1/2', t, n=4)
    ok = write_compare(tmp_path / 'ok.json', t, 4, 1, counts=(1, 0, 0), mu=0.5)
    assert check(j, '--compare-json', ok).returncode == 0
    for counts, line in [((0, 0, 0), 'compare JSON has oracle_fc 0, the certificate file has 1 "fc" certificates'),
                         ((1, 1, 0), 'compare JSON has oracle_not_fc 1, the certificate file has 0 "not-fc" '
                                     'certificates'),
                         ((1, 0, 1), 'compare JSON has oracle_undecided 1, the certificate file has 0 "undecided" '
                                     'certificates')]:
        bad = write_compare(tmp_path / 'bad.json', t, 4, 1, counts=counts, mu=0.5)
        out = check(j, '--compare-json', bad)
        assert out.returncode == 1, (counts, out.stdout)
        assert compare_lines(out) == ['invalid: compare: ' + line]
    # only oracle_fc is required: without oracle_not_fc / oracle_undecided those are not compared
    assert check(j, '--compare-json', write_compare(tmp_path / 'fc.json', t, 4, 1, counts=(1, None, None),
                                                    mu=0.5)).returncode == 0
    # the undecided count of the JSON is compared as well as limited by --max-undecided
    j2, cmp2 = face5_run(tmp_path, ALL5, counts=(0, 5, 0))
    doc = json.loads(j2.read_text())
    doc['certificates'][4] = {'quad': ALL5[4], 'verdict': 'undecided'}
    j2.write_text(json.dumps(doc))
    out = check(j2, '--compare-json', cmp2, '--max-undecided', '1')
    assert out.returncode == 1
    assert compare_lines(out) == [
        'invalid: compare: compare JSON has oracle_not_fc 5, the certificate file has 4 "not-fc" certificates',
        'invalid: compare: compare JSON has oracle_undecided 0, the certificate file has 1 "undecided" certificates']
    write_compare(cmp2, tmp_path / 'face5.contacts', 5, 5, counts=(0, 4, 1))
    assert check(j2, '--compare-json', cmp2, '--max-undecided', '1').returncode == 0
    assert check(j2, '--compare-json', cmp2).returncode == 1  # --max-undecided 0 still applies


@pytest.mark.parametrize('kw, line', [
    ({'n': 6}, 'compare JSON input.n is 6, the contacts file has 5 contacts'),
    ({'obj': 'other'}, 'compare JSON input.object is "other", the certificate file has "obj"'),
    ({'dim': 2}, 'compare JSON input.dim is 2, not 3'),
    ({'mu': 0.5}, 'compare JSON input.mu is 0.5, the contacts file mu is 0.25'),
    ({'oracle': 'exact'}, 'compare JSON oracle is "exact"; fcv writes certificates only for the oracle "complete"'),
])
def test_compare_json_describes_another_run(tmp_path, kw, line):
    c = face5(tmp_path)
    j = write_certs(tmp_path / 'c.json', [nfc_cert(x, (0, 0, -1, 0, 0, 0)) for x in ALL5], '1/4', c, n=5)
    args = dict(n=5, queries=5, counts=(0, 5, 0))
    args.update(kw)
    cmp = write_compare(tmp_path / 'cmp.json', c, args.pop('n'), args.pop('queries'), **args)
    out = check(j, '--compare-json', cmp)
    assert out.returncode == 1, out.stdout
    assert 'invalid: compare: ' + line in compare_lines(out)


def test_compare_json_other_file(tmp_path):
    c = face5(tmp_path)
    j = write_certs(tmp_path / 'c.json', [nfc_cert(x, (0, 0, -1, 0, 0, 0)) for x in ALL5], '1/4', c, n=5)
    cmp = write_compare(tmp_path / 'cmp.json', tmp_path / 'other.contacts', 5, 5, counts=(0, 5, 0))
    out = check(j, '--compare-json', cmp)
    assert out.returncode == 1
    assert compare_lines(out) == ['invalid: compare: compare JSON input.file is %s, the certificate file has %s'
                                  % (json.dumps(str(tmp_path / 'other.contacts')), json.dumps(str(c)))]


@pytest.mark.parametrize('text', ['{"input": {', '[]', '{"queries": 5, "oracle": "complete", "oracle_fc": 0}',
                                  '{"input": {"n": 5}, "oracle": "complete", "oracle_fc": 0}',
                                  '{"input": {"n": 5}, "queries": "5", "oracle": "complete", "oracle_fc": 0}',
                                  '{"input": {"n": 5}, "queries": 5, "oracle_fc": 0}',
                                  '{"input": {"n": 5}, "queries": 5, "oracle": "complete"}',
                                  '{"input": {"n": 5}, "queries": 5, "oracle": "complete", "oracle_fc": 0, '
                                  '"oracle_not_fc": null}',
                                  '{"input": {"n": 5}, "queries": 5, "oracle": "complete", "oracle_fc": 0, '
                                  '"sample": 5}'])
def test_malformed_compare_json_exits_2(tmp_path, text):
    j, _ = face5_run(tmp_path, ALL5)
    bad = tmp_path / 'bad.json'
    bad.write_text(text)
    out = check(j, '--compare-json', bad)
    assert out.returncode == 2, out.stdout
    assert out.stdout == '' and len(out.stderr.splitlines()) == 1 and out.stderr.startswith('check_certificates: ')
    out = check(j, '--compare-json', tmp_path / 'nope.json')
    assert out.returncode == 2 and 'no such compare JSON' in out.stderr


def small_spatial_file(tmp_path, k):
    """The first k contacts of corpus/3d/sphere.contacts, as a contacts file of its own."""
    rows, head = [], []
    for line in (ROOT / 'corpus' / '3d' / 'sphere.contacts').read_text().splitlines():
        tok = line.split('#', 1)[0].split()
        if not tok:
            continue
        if tok[0] in ('fcv-contacts', 'object', 'dim', 'mu'):
            head.append(line)
        elif tok[0] != 'count':
            rows.append(line)
    path = tmp_path / ('sphere%d.contacts' % k)
    path.write_text('\n'.join(head + ['count %d' % k] + rows[:k]) + '\n')
    return path


def fcv_compare(fcv, tmp_path, contacts, *extra):
    certs, js = tmp_path / 'certs.json', tmp_path / 'compare.json'
    r = run(fcv, 'compare', contacts, '--methods', 'complete', '--certificates', certs, '--json', js, '--quiet',
            *extra)
    assert r.returncode == 0, r.stderr
    return certs, js


def test_compare_json_of_a_real_run(fcv, tmp_path):
    # all C(9, 4) = 126 quadruples: every quad fcv writes has four distinct indices, and the coverage is exact
    contacts = small_spatial_file(tmp_path, 9)
    certs, js = fcv_compare(fcv, tmp_path, contacts)
    doc = json.loads(certs.read_text())
    assert len(doc['certificates']) == 126 == json.loads(js.read_text())['queries']
    assert all(len(x['quad']) == 4 == len(set(x['quad'])) for x in doc['certificates'])
    und = str(json.loads(js.read_text())['oracle_undecided'])
    out = check(certs, '--compare-json', js, '--max-undecided', und)
    assert out.returncode == 0, out.stdout + out.stderr
    # dropping one certificate, or doubling one, is noticed
    for k, mutate in enumerate([lambda cs: cs[:-1], lambda cs: cs[:-1] + cs[:1], lambda cs: cs + cs[:1]]):
        bad = dict(doc, certificates=mutate(doc['certificates']))
        p = tmp_path / ('bad%d.json' % k)
        p.write_text(json.dumps(bad))
        out = check(p, '--compare-json', js, '--max-undecided', und)
        assert out.returncode == 1, (k, out.stdout)
        assert compare_lines(out), (k, out.stdout)
    # a fixed-seed sample of 40 of the C(30, 4) quadruples: the count and the duplicates are checked
    contacts = small_spatial_file(tmp_path, 30)
    certs, js = fcv_compare(fcv, tmp_path, contacts, '--sample', '40', '--seed', '5')
    assert 'sample' in json.loads(js.read_text())
    und = str(json.loads(js.read_text())['oracle_undecided'])
    out = check(certs, '--compare-json', js, '--max-undecided', und)
    assert out.returncode == 0, out.stdout + out.stderr


# ---------------------------------------------------------------- 6. exact doubles

def test_parser_takes_the_exact_double():
    assert cc.parse_double(X01) == Fraction(0.1) != Fraction(1, 10)
    assert cc.parse_double('0.1') == Fraction(0.1)
    assert cc.parse_double('1e-1') == Fraction(0.1)
    assert cc.parse_double('-0x1.8p-1') == Fraction(-3, 4)
    assert cc.parse_double('0X.8P1') == 1
    assert cc.parse_double('0x10') == 16
    assert cc.parse_double('4.9406564584124654e-324') == Fraction(1, 2 ** 1074)
    for bad in ('nan', 'inf', '1.8p-1', '0x', '', '--1', '1e', '0x1p'):
        with pytest.raises(ValueError):
            cc.parse_double(bad)


@pytest.mark.parametrize('xtok', [X01, '0.1', '1e-1'])
def test_certificate_valid_only_with_the_exact_double(tmp_path, xtok):
    # p1 = (x, 1, 0), p2 = (x, -1, 0), normals along the line through them: the direction
    # v = (-b x p1, b) with b = p2 - p1 = (0, -2, 0) is (0, 0, -2x, 0, -2, 0), exact only for x = double(0.1)
    rows = [(xtok, 1, 0, 0, -1, 0), (xtok, -1, 0, 0, 1, 0)] * 2  # a quad of the two points, each twice
    c = write_contacts(tmp_path / 'x.contacts', rows, mu='0x1p-1')
    x = Fraction(0.1)
    out = check(write_certs(tmp_path / 'c.json', [nfc_cert(range(4), (0, 0, -2 * x, 0, -2, 0))], '1/2', c))
    assert out.returncode == 0, out.stdout
    out = check(write_certs(tmp_path / 'd.json', [nfc_cert(range(4), (0, 0, Fraction(-1, 5), 0, -2, 0))], '1/2', c))
    assert out.returncode == 1
    assert 'outside the dual friction cone' in out.stdout


def balanced_forces(points, normals):
    """Forces n_i plus the least-norm exact correction (sympy) that puts them in equilibrium at the points."""
    G = sympy.Matrix.hstack(*(sympy.Matrix.vstack(sympy.eye(3), sympy.Matrix(
        [[0, -p[2], p[1]], [p[2], 0, -p[0]], [-p[1], p[0], 0]])) for p in points))
    f0 = sympy.Matrix([sympy.Rational(c) for n in normals for c in n])
    f = f0 - G.T * (G * G.T).inv() * (G * f0)
    assert G * f == sympy.zeros(6, 1)
    return [tuple(Fraction(int(c.p), int(c.q)) for c in f[3 * i:3 * i + 3]) for i in range(len(points))]


def test_fc_certificate_valid_only_with_the_exact_double(tmp_path):
    # the tetrahedral grasp with contact 0 moved to (x, -1, -1), x = double(0.1); forces re-balanced exactly
    rows = [(X01, -1, -1) + TET_N[0]] + [p + n for p, n in zip(TET_P[1:], TET_N[1:])]
    c = write_contacts(tmp_path / 's.contacts', rows)
    exact = balanced_forces([(Fraction(0.1), -1, -1)] + TET_P[1:], TET_N)
    out = check(write_certs(tmp_path / 'c.json', [fc_cert(range(4), exact)], '1/2', c))
    assert out.returncode == 0, out.stdout
    tenth = balanced_forces([(Fraction(1, 10), -1, -1)] + TET_P[1:], TET_N)
    out = check(write_certs(tmp_path / 'd.json', [fc_cert(range(4), tenth)], '1/2', c))
    assert out.returncode == 1
    assert 'sum of torques' in out.stdout


# ---------------------------------------------------------------- rank and random certificates

def test_rank_integer_matches_sympy():
    rs = random.Random(4)
    for _ in range(200):
        r, k = rs.randint(1, 6), rs.randint(1, 9)
        basis = [[Fraction(rs.randint(-4, 4), rs.choice([1, 2, 3, 8])) for _ in range(k)]
                 for _ in range(rs.randint(0, r))]
        rows = []
        for _ in range(r):
            coef = [rs.randint(-2, 2) for _ in basis]
            rows.append([sum((c * b[j] for c, b in zip(coef, basis)), Fraction(0)) for j in range(k)])
        assert cc.rank_integer(rows) == cc.rank_sympy(rows)


def random_valid_certificates(k, seed=1):
    """k fc and k not-fc certificates, each on 4 fresh contacts, mu = 1/2: (contact rows, certificates)."""
    rs = random.Random(seed)
    rows, certs = [], []

    def ivec(lo, hi):
        return tuple(Fraction(rs.randint(lo, hi)) for _ in range(3))

    while len(certs) < k:
        fs = [ivec(-5, 5) for _ in range(3)]
        fs.append(tuple(-sum(c) for c in zip(*fs)))
        if any(not any(f) for f in fs):
            continue
        centre = tuple(x / 8 for x in ivec(-16, 16))
        scale = [Fraction(rs.choice([1, 2, 3]), 4) for _ in fs]
        ps = [tuple(c - s * x for c, x in zip(centre, f)) for s, f in zip(scale, fs)]
        d = [tuple(a - b for a, b in zip(p, ps[0])) for p in ps[1:]]
        if not any(any(cross(d[0], e)) for e in d[1:]):
            continue  # collinear lines of action: rank 5
        ns = [tuple(8 * x + rs.randint(-1, 1) for x in f) for f in fs]
        base = len(rows)
        rows += [p + n for p, n in zip(ps, ns)]
        certs.append(fc_cert(range(base, base + 4), fs))
    while len(certs) < 2 * k:
        a, b = ivec(-3, 3), ivec(-3, 3)
        if not any(a + b):
            continue
        base = len(rows)
        for _ in range(4):
            p = tuple(x / 8 for x in ivec(-16, 16))
            u = tuple(x + y for x, y in zip(a, cross(b, p)))
            n = tuple(-64 * x + rs.randint(-1, 1) for x in u) if any(u) else ivec(-3, 3)
            if not any(n):
                n = (0, 0, 1)
            rows.append(p + n)
        certs.append(nfc_cert(range(base, base + 4), a + b))
    return rows, certs


def test_random_valid_certificates(tmp_path):
    rows, certs = random_valid_certificates(150)
    c = write_contacts(tmp_path / 'r.contacts', rows)
    j = write_certs(tmp_path / 'c.json', certs, '1/2', c, n=len(rows))
    out = check(j)
    assert out.returncode == 0, out.stdout
    assert out.stdout.splitlines() == ['checked 300 certificates: fc 150, not-fc 150, undecided 0; invalid 0']
    assert check(j, '--sympy-rank').stdout == out.stdout
    # any change of one force component breaks equilibrium (or the cone): every fc certificate fails
    rs = random.Random(2)
    for cert in certs[:150]:
        f = cert['forces'][rs.randrange(4)]
        i = rs.randrange(3)
        f[i] = q(Fraction(f[i]) + Fraction(rs.choice([-1, 1]), rs.choice([1, 3, 2 ** 60])))
    out = check(write_certs(tmp_path / 'd.json', certs, '1/2', c))
    assert out.returncode == 1
    assert out.stdout.splitlines()[0] == 'checked 300 certificates: fc 150, not-fc 150, undecided 0; invalid 150'


def test_rank_guard_compares_with_sympy(tmp_path, monkeypatch, capsys):
    c = tet_contacts(tmp_path)
    j = write_certs(tmp_path / 'c.json', [fc_cert(range(4), tet_forces(0))], '1/2', c)
    assert cc.main([str(j), '--quiet']) == 0
    monkeypatch.setattr(cc, 'rank_sympy', lambda rows: 5)  # a disagreeing second opinion is an internal error
    assert cc.main([str(j), '--quiet']) == 2
    assert 'elimination says 6, sympy says 5' in capsys.readouterr().err
