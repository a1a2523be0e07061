"""The compiled module fcv._core through the package fcv (docs/python.md §Module), against the CLI on the same
inputs: the same verdicts, counts, JSON bytes and quadruple lists; a Python callable judged by the harness like any
method; complete's certificates checked with Fractions; errors as exceptions, never a crash."""
import json
import os
import subprocess
from fractions import Fraction

import numpy as np
import pytest

from conftest import ROOT, run

import fcv  # the build tree's package (conftest puts build/python first on sys.path)
import fcv._core  # noqa: E402

PLANAR = ['circle', 'hexagon', 'star', 'ellipse']


def planar(name):
    return ROOT / 'corpus' / '2d' / (name + '.contacts')


def sample_quads(n, k, seed):
    rng = np.random.default_rng(seed)
    q = np.sort(np.array([rng.choice(n, 4, replace=False) for _ in range(k)], dtype=np.uint32), axis=1)
    q = np.unique(q, axis=0)  # lexicographic, distinct
    return q


def test_the_compiled_module_is_this_build():
    assert fcv._core.__file__.startswith(str(ROOT / 'build' / 'python')) or os.environ.get('FCV_PYTHONPATH')
    names = [m.name for m in fcv.methods()]
    out = run(os.environ.get('FCV_BIN', ROOT / 'build' / 'fcv'), 'methods').stdout
    assert names and all(n in out for n in names)


@pytest.mark.parametrize('obj', PLANAR)
def test_decide_equals_classify(fcv_bin, tmp_path, obj):
    cs = fcv.read_contacts(planar(obj))
    q = sample_quads(len(cs), 3000, 7)
    qf = tmp_path / 'q.txt'
    qf.write_text(''.join('%d %d %d %d\n' % tuple(r) for r in q))
    for method in ('exact', 'exact-gmp', 'quickhull', 'naive', 'findints', 'findints-exact'):
        got = fcv.decide(cs, method, q)
        r = run(fcv_bin, 'classify', planar(obj), '--method', method, '--quads', qf, '--quiet')
        assert r.returncode == 0, r.stderr
        want = np.array([int(l.split()[4]) for l in r.stdout.splitlines()], dtype=np.uint8)
        assert got.dtype == np.uint8 and np.array_equal(got, want), (obj, method)
    # the same grasps given as their contacts (K x 4 x 4): the same verdicts
    rows = cs.rows
    assert np.array_equal(fcv.decide_grasps(rows[q.astype(np.int64)], 'exact'), fcv.decide(cs, 'exact', q))


def test_compare_json_and_verdicts_equal_the_cli(fcv_bin, tmp_path):
    f = tmp_path / 'hexagon67.contacts'  # every third contact of the hexagon: C(67,4) = 766480 quadruples
    fcv.contacts(fcv.read_contacts(planar('hexagon')).rows[::3], object='hexagon67').write(str(f))
    res = fcv.compare(f, ['naive', 'findints', 'qd'], timing=False)
    r = run(fcv_bin, 'compare', f, '--methods', 'naive,findints,qd', '--json', tmp_path / 'c.json', '--no-timing',
            '--verdicts', tmp_path / 'v', '--quiet')
    assert r.returncode == 0, r.stderr
    assert res.json + '\n' == (tmp_path / 'c.json').read_text()
    doc = json.loads(res.json)
    assert res.queries == doc['queries'] and res.input.n == doc['input']['n'] and res.oracle == 'exact'
    for m, d in zip(res.methods, doc['methods']):
        assert (m.name, m.fc, m.false_positive, m.false_negative) == (d['name'], d['fc'], d['false_positive'],
                                                                       d['false_negative'])
        assert m.attribution.false_positive.rounding == d['attribution']['false_positive']['rounding']
        # the per-grasp codes add up to the counts, against the oracle's codes
        v, o = m.verdicts, res.oracle_verdicts
        assert len(v) == res.queries and int((v == fcv.FC).sum()) == m.fc
        assert int(((v == fcv.FC) & (o == fcv.NOT_FC)).sum()) == m.false_positive
        assert int(((v != fcv.FC) & (o == fcv.FC)).sum()) == m.false_negative
    # whole-set verdicts are in colex order: fcv.quadruples(n) names them, and the oracle's codes there are exact's
    q = fcv.quadruples(res.input.n)
    assert len(q) == res.queries and res.quads is None
    pick = np.arange(0, len(q), 997)
    assert np.array_equal(fcv.decide(f, 'exact', q[pick]), res.oracle_verdicts[pick])


def test_spatial_compare_with_a_sample(fcv_bin, tmp_path):
    f = ROOT / 'corpus' / '3d' / 'tetrahedron.contacts'
    res = fcv.compare(f, ['nsc-filter', 'linearized-8'], sample=300, seed=5, timing=False)
    r = run(fcv_bin, 'compare', f, '--methods', 'nsc-filter,linearized-8', '--sample', '300', '--seed', '5',
            '--json', tmp_path / 'c.json', '--no-timing', '--quiet')
    assert r.returncode == 0, r.stderr
    assert res.json + '\n' == (tmp_path / 'c.json').read_text()
    assert res.quads.shape == (300, 4) and res.oracle == 'complete'
    assert res.method('nsc-filter').soundness_violations == json.loads(res.json)['methods'][0]['soundness_violations']


@pytest.mark.parametrize('method', ['exact', 'findints'])
def test_enumerate_equals_the_cli(fcv_bin, tmp_path, method):
    f = tmp_path / 'star60.contacts'  # every 4th contact of the star, 60 of them: 487635 quadruples
    fcv.contacts(fcv.read_contacts(planar('star')).rows[::4][:60], object='star60').write(str(f))
    got = fcv.enumerate(f, method)
    r = run(fcv_bin, 'enumerate', f, '--method', method, '--out', tmp_path / 'e.txt', '--quiet')
    assert r.returncode == 0, r.stderr
    want = np.array([[int(x) for x in l.split()] for l in (tmp_path / 'e.txt').read_text().splitlines()],
                    dtype=np.uint32).reshape(-1, 4)
    assert got.shape[1] == 4 and len(got) > 0 and np.array_equal(got, want)


def test_enumerate_counts_what_it_leaves_out():
    """A method that fails on some quadruples: enumerate lists its FC ones only, and a RuntimeWarning gives the
    count of the others (the CLI's stderr line)."""
    cs = fcv.contacts(fcv.read_contacts(planar('star')).rows[::8][:30], object='star30')

    def half_failing(batch):
        r = det_fc(batch).astype(np.uint8)
        r[batch[:, 0, 0] > batch[:, 1, 0]] = 2  # failed where the first contact lies right of the second
        return r
    fcv.method(half_failing, name='py-half-failing', can_fail=True)
    q = fcv.quadruples(len(cs))
    codes = fcv.decide(cs, 'py-half-failing', q)
    with pytest.warns(RuntimeWarning, match='%d quadruples undecided' % int((codes == fcv.FAILED).sum())):
        got = fcv.enumerate(cs, 'py-half-failing')
    want = q[codes == fcv.FC]
    want = want[np.lexsort(want.T[::-1])]
    assert (codes == fcv.FAILED).any() and len(want) > 0 and np.array_equal(got, want)


def det_fc(batch):
    """A float predicate in numpy: the four frictionless wrenches (n, p x n) positively span the plane's wrench
    space when the 3x3 cofactors alternate in sign (Lemma 1 style), evaluated in double."""
    p, n = batch[:, :, :2], batch[:, :, 2:]
    w = np.concatenate([n, (p[:, :, 0] * n[:, :, 1] - p[:, :, 1] * n[:, :, 0])[:, :, None]], axis=2)
    d = [np.linalg.det(np.delete(w, i, axis=1)) * (-1) ** i for i in range(4)]
    d = np.stack(d, axis=1)
    return np.all(d > 0, axis=1) | np.all(d < 0, axis=1)


def test_a_python_callable_is_judged_like_any_method():
    calls = []

    def mine(batch):
        calls.append(batch.shape)
        return det_fc(batch)

    m = fcv.method(mine, name='py-det-test')
    res = fcv.compare(planar('circle'), [m, 'naive'], sample=20000, seed=3)
    mr = res.method('py-det-test')
    assert calls and all(s[1:] == (4, 4) for s in calls) and sum(s[0] for s in calls) == 20000
    assert len(calls) < 5  # numpy batches, not one call per grasp
    q, o = res.quads, res.oracle_verdicts
    cs = fcv.read_contacts(planar('circle'))
    mine_v = det_fc(cs.rows[q.astype(np.int64)])
    assert np.array_equal(mr.verdicts == fcv.FC, mine_v)
    assert mr.fc == int(mine_v.sum())
    assert mr.false_positive == int((mine_v & (o == fcv.NOT_FC)).sum())
    assert mr.false_negative == int((~mine_v & (o == fcv.FC)).sum())
    assert mr.false_positive + mr.false_negative > 0  # a double predicate on the circle faults
    assert 'py-det-test' in [x.name for x in fcv.methods()]
    # decide and enumerate run it too; registering the name again rebinds it
    assert np.array_equal(fcv.decide(cs, 'py-det-test', q[:100]) == fcv.FC, mine_v[:100])
    fcv.method(lambda b: np.zeros(len(b), dtype=bool), name='py-det-test')
    assert not fcv.decide(cs, 'py-det-test', q[:100]).any()
    with pytest.raises(ValueError, match='taken'):
        fcv.method(det_fc, name='naive')


def test_a_python_callable_that_misbehaves_raises():
    fcv.method(lambda b: np.zeros(3), name='py-bad-shape')
    cs = fcv.read_contacts(planar('star'))
    with pytest.raises(ValueError, match='shape'):
        fcv.decide(cs, 'py-bad-shape', [[0, 1, 2, 3]] * 1 + [[0, 1, 2, 4]])

    def boom(b):
        raise ZeroDivisionError('inside')
    fcv.method(boom, name='py-boom')
    with pytest.raises(ZeroDivisionError, match='inside'):
        fcv.compare(cs, ['py-boom'], sample=50)


def test_certificates_are_fractions_that_hold():
    cs = fcv.read_contacts(ROOT / 'corpus' / '3d' / 'cube.contacts')
    q = sample_quads(len(cs), 40, 11)
    certs = fcv.certify(cs, q, max_bits=53)
    codes = fcv.decide(cs, 'complete', q)
    assert len(certs) == len(q)
    rows = cs.rows
    seen = set()
    for c in certs:
        seen.add(c.verdict)
        assert c.verdict in ('fc', 'not-fc', 'undecided')
        if c.verdict == 'fc':
            p = [[Fraction(x) for x in rows[i][:3]] for i in c.quad]
            f = c.forces
            assert all(isinstance(x, Fraction) for v in f for x in v)
            assert [sum(v[k] for v in f) for k in range(3)] == [0, 0, 0]
            torque = [sum(pi[(k + 1) % 3] * fi[(k + 2) % 3] - pi[(k + 2) % 3] * fi[(k + 1) % 3] for pi, fi in zip(p, f))
                      for k in range(3)]
            assert torque == [0, 0, 0]
        if c.verdict == 'not-fc':
            assert len(c.direction) == 6 and any(c.direction)
    fc_codes = [1 if c.verdict == 'fc' else 0 for c in certs]
    assert 'fc' in seen and 'not-fc' in seen
    assert fc_codes == [int(x == fcv.FC) for x in codes] or fcv.UNDECIDED in codes


def test_generators_are_seeded_and_named_as_fuzz():
    names = [n for n, _ in fcv.classes()]
    assert 'concurrent' in names and 'exponents' in names
    a = fcv.generate('concurrent', 42, count=5)
    b = fcv.generate('concurrent', 42, count=5)
    c = fcv.generate('concurrent', 43, count=5)
    assert [s.format() for s in a] == [s.format() for s in b] != [s.format() for s in c]
    s3 = fcv.generate('parallel-faces', 1, dim=3)[0]
    assert s3.dim == 3 and s3.rows.shape[1] == 6
    w = fcv.generate(fcv.classes(whole=True)[0][0], 9, whole=True)[0]
    assert len(w) >= 5
    with pytest.raises(ValueError, match='unknown class'):
        fcv.generate('no-such', 1)


def test_contacts_from_arrays_and_files(tmp_path):
    cs = fcv.read_contacts(planar('star'))
    again = fcv.contacts(cs.rows, object='star')
    assert again.format() == cs.format() and len(again) == len(cs)
    path = tmp_path / 's.contacts'
    again.write(str(path))
    assert fcv.read_contacts(path).format() == cs.format()
    with pytest.raises(ValueError, match='zero normal'):
        fcv.contacts([[0, 0, 1, 0]] * 3 + [[1, 1, 0, 0]])
    with pytest.raises(ValueError, match='rows of 4'):
        fcv.contacts(np.zeros((5, 5)))
    bad = tmp_path / 'bad.contacts'
    bad.write_text('fcv-contacts 1\nobject x\ndim 2\nmu 0\ncount 4\n0 0 1 0\n0 0 1 0\n0 0 1 0\n0 0 zz 0\n')
    with pytest.raises(fcv.InputError, match=r'bad.contacts:9: bad number'):
        fcv.read_contacts(bad)
    with pytest.raises(ValueError, match='i < j < k < l'):
        fcv.decide(cs, 'exact', [[3, 2, 1, 0]])
    with pytest.raises(ValueError, match='unknown method'):
        fcv.decide(cs, 'no-such-method', [[0, 1, 2, 3]])
    with pytest.raises(ValueError, match='takes spatial'):
        fcv.decide(cs, 'complete', [[0, 1, 2, 3]])
