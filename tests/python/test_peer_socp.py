"""The `socp-float` peer (scripts/peer_socp.py): verdicts on hand-made 3D grasps whose answers are proved in the
comments, the output format, and the error contract (bad input: a message on stderr, nothing on stdout, exit 1)."""
import importlib.util
import sys

import pytest

from conftest import ROOT, run

SCRIPT = ROOT / 'scripts' / 'peer_socp.py'

# The cube [-1, 1]^3; normals point inward. Face centres of ±x and ±y, and a ±y pair tilted by offsets ±c in z.
PX = [(1, 0, 0, -1, 0, 0), (-1, 0, 0, 1, 0, 0)]
PY = [(0, 1, 0, 0, -1, 0), (0, -1, 0, 0, 1, 0)]


def tilted_y(c):
    return [(0, 1, c, 0, -1, 0), (0, -1, -c, 0, 1, 0)]


def write_contacts(path, mu, rows, hexfloats=False):
    num = float.hex if hexfloats else repr
    lines = ['# written by test_peer_socp.py', 'fcv-contacts 1', 'object cube', 'dim 3', 'mu %s' % num(float(mu)),
             'count %d' % len(rows)]
    lines += [' '.join(num(float(x)) for x in r) for r in rows]
    path.write_text('\n'.join(lines) + '\n', encoding='utf-8')
    return path


def peer(tmp_path, mu, rows, grasps, hexfloats=False):
    cf = write_contacts(tmp_path / 'c.contacts', mu, rows, hexfloats)
    qf = tmp_path / 'q.txt'
    qf.write_text(''.join(' '.join(map(str, g)) + '\n' for g in grasps))
    of = tmp_path / 'out.txt'
    r = run(sys.executable, SCRIPT, cf, qf, of)
    assert r.returncode == 0, r.stderr
    assert r.stdout == ''
    lines = of.read_text().splitlines()
    assert len(lines) == len(grasps)
    out = []
    for line in lines:
        f = line.split()
        assert len(f) == 3, line
        status, wall, solver = int(f[0]), float(f[1]), float(f[2])
        assert status in (0, 1, 2)
        assert wall > 0 and solver > 0, line
        assert solver < wall, line  # the solve is part of the timed decision
        out.append(status)
    return out


def test_face_centres_squeeze_is_fc(tmp_path):
    # Han et al.: FC ⇔ rank G = 6 and an equilibrium with every force strictly inside its cone. f_i = n̂_i squeezes
    # two antipodal pairs: Σ f_i = 0 and p_i × n̂_i = 0 (p_i ∥ n̂_i), each force on its cone axis (interior when
    # μ > 0); the four points are not collinear, so G has rank 6.
    assert peer(tmp_path, 0.5, PX + PY, [[0, 1, 2, 3]]) == [1]


def test_tilted_pair_inside_the_cones_is_fc(tmp_path):
    # The ±y pair at (0, ±1, ±c) pushes along the line joining them, at angle atan(c) to its normals: inside the
    # μ = 0.5 cones for c = 0.25, so with the ±x squeeze this is an interior equilibrium, and rank G = 6.
    assert peer(tmp_path, 0.5, PX + tilted_y(0.25), [[0, 1, 2, 3]], hexfloats=True) == [1]


def test_tilted_pair_outside_the_cones_is_not_fc(tmp_path):
    # c = 0.75 > μ = 0.5. Torque about x: the ±x contacts give none (p × f = (0, ∓f_z, ±f_y)); the y contacts
    # A = (0, 1, c), f = (·, −a_n, a_z) and B = (0, −1, −c), f = (·, b_n, b_z) give a_z − b_z + c (a_n + b_n),
    # and |a_z − b_z| ≤ μ (a_n + b_n) < c (a_n + b_n) unless a_n = b_n = 0. So in every equilibrium both y forces
    # vanish: none is non-marginal.
    assert peer(tmp_path, 0.5, PX + tilted_y(0.75), [[0, 1, 2, 3]]) == [0]


def test_four_contacts_on_one_face_are_not_fc(tmp_path):
    # Same normal (0, 0, −1): Σ f_i = 0 forces Σ n̂·f_i = −Σ f_z = 0 ≠ 1, so no normalised equilibrium exists
    # (the program is infeasible) and nothing pulls the cube off the face.
    rows = [(0.1, 0.2, 1, 0, 0, -1), (-0.3, 0.2, 1, 0, 0, -1), (0.4, -0.5, 1, 0, 0, -1), (-0.2, -0.6, 1, 0, 0, -1)]
    assert peer(tmp_path, 0.5, rows, [[0, 1, 2, 3]]) == [0]


def test_two_antipodal_contacts_are_not_fc(tmp_path):
    # An interior equilibrium exists (squeeze), but the two points are collinear with the rotation axis through
    # them: rank G = 5, no torque about that axis.
    assert peer(tmp_path, 0.5, PX + PY, [[0, 1], [2, 3]]) == [0, 0]


def test_frictionless_is_never_fc(tmp_path):
    # μ = 0: the cones are rays, with empty interior in R^3, so no non-marginal equilibrium exists (four
    # frictionless contacts can never be force closure in 3D) — although the squeeze is an equilibrium.
    assert peer(tmp_path, 0.0, PX + PY + tilted_y(0.25), [[0, 1, 2, 3], [0, 1, 4, 5], [0, 1, 2, 3, 4, 5]]) == [0, 0, 0]


def test_mixed_batch_keeps_the_order(tmp_path):
    # [0, 1, 2] is a three-finger FC grasp: f = (−N, F, 0), (N, F, 0), (0, −2F, 0) at (±1, 0, 0), (0, 1, 0) is an
    # equilibrium (torques (0, 0, ±F) cancel), interior for 0 < F < μN, and three non-collinear points give rank 6.
    rows = PX + PY + tilted_y(0.75)
    grasps = [[0, 1, 2, 3], [0, 1], [0, 1, 4, 5], [0, 1, 2], [3, 2, 1, 0]]
    assert peer(tmp_path, 0.5, rows, grasps) == [1, 0, 0, 1, 1]


def test_one_problem_per_size_is_dpp():
    spec = importlib.util.spec_from_file_location('peer_socp', SCRIPT)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    for k in (2, 4, 6):
        assert mod.Program(k).problem.is_dpp()


GOOD = 'fcv-contacts 1\nobject cube\ndim 3\nmu 0.5\ncount 4\n' + ''.join(
    ' '.join(map(str, r)) + '\n' for r in PX + PY)


@pytest.mark.parametrize('text', [
    GOOD.replace('dim 3', 'dim 2'),
    GOOD.replace('fcv-contacts 1', 'fcv-contacts 2'),
    GOOD.replace('count 4', 'count 5'),
    GOOD.replace('mu 0.5', 'mu -1'),
    GOOD.replace('mu 0.5', 'mu nan'),
    GOOD.replace('0 -1 0 0 1 0', '0 -1 0 0 1'),
    GOOD.replace('0 -1 0 0 1 0', '0 -1 0 0 0 0'),
    GOOD.replace('0 -1 0 0 1 0', '0 -1 0 0 1 zz'),
    GOOD.replace('object cube\n', ''),
    '',
])
def test_malformed_contacts_file_fails(tmp_path, text):
    cf = tmp_path / 'c.contacts'
    cf.write_text(text, encoding='utf-8')
    qf = tmp_path / 'q.txt'
    qf.write_text('0 1 2 3\n')
    r = run(sys.executable, SCRIPT, cf, qf, tmp_path / 'out.txt')
    assert r.returncode == 1
    assert r.stdout == ''
    assert r.stderr.startswith('peer_socp: ') and len(r.stderr.splitlines()) == 1, r.stderr
    assert not (tmp_path / 'out.txt').exists()


@pytest.mark.parametrize('grasp', ['0 1 2 4', '0', '0 1 -2 3', '0 1 x 3'])
def test_bad_grasp_fails(tmp_path, grasp):
    cf = tmp_path / 'c.contacts'
    cf.write_text(GOOD, encoding='utf-8')
    qf = tmp_path / 'q.txt'
    qf.write_text(grasp + '\n')
    r = run(sys.executable, SCRIPT, cf, qf, tmp_path / 'out.txt')
    assert r.returncode == 1 and r.stdout == '' and r.stderr.startswith('peer_socp: ')


def test_wrong_usage_fails(tmp_path):
    r = run(sys.executable, SCRIPT, tmp_path / 'missing.contacts')
    assert r.returncode == 1 and r.stderr.startswith('peer_socp: ')
