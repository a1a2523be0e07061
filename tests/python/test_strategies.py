"""fcv.strategies (python/fcv/strategies.py, docs/python.md §Strategies): the grasps it draws carry the exact
judge's verdict (re-decided here through `fcv classify` on a contacts file), of the class asked for; the
examples/hypothesis property test finds a fault of a scipy predicate and shrinks it; bad input to `fcv decode` is
one line, exit 2."""
import json
import os
import subprocess
import sys

from hypothesis import given, settings, HealthCheck

from conftest import ROOT, run

import fcv.strategies as fs  # noqa: E402


def contacts_file(path, g):
    head = ['fcv-contacts 1', 'object strategy-%s' % g.klass, 'dim %d' % g.dim, 'mu %s' % float.hex(g.mu)]
    path.write_text('\n'.join(head + ['count 4'] + [' '.join(r) for r in g.hex]) + '\n')


def classify(fcv, tmp_path, g, method):
    f, q = tmp_path / 'g.contacts', tmp_path / 'q.txt'
    contacts_file(f, g)
    q.write_text('0 1 2 3\n')
    r = run(fcv, 'classify', f, '--method', method, '--quads', q)
    assert r.returncode == 0, r.stderr
    return r.stdout.split()[-1] == '1'


def test_drawn_grasps_carry_the_exact_verdict(fcv, tmp_path):
    os.environ['FCV_BIN'] = str(fcv)
    seen = {'planar': [], 'spatial': []}

    @settings(max_examples=25, deadline=None, database=None, suppress_health_check=list(HealthCheck))
    @given(fs.planar_grasps())
    def planar(g):
        assert g.dim == 2 and g.contacts.shape == (4, 4) and g.klass in fs.PLANAR_CLASSES
        assert classify(fcv, tmp_path, g, 'exact') == g.exact
        seen['planar'].append(g.exact)

    @settings(max_examples=10, deadline=None, database=None, suppress_health_check=list(HealthCheck))
    @given(fs.spatial_grasps(classes=['concurrent', 'rational-rotation']))
    def spatial(g):
        assert g.dim == 3 and g.contacts.shape == (4, 6) and g.klass in ('concurrent', 'rational-rotation')
        assert classify(fcv, tmp_path, g, 'complete') == g.exact
        seen['spatial'].append(g.exact)

    planar()
    spatial()
    assert len(seen['planar']) >= 25 and len(seen['spatial']) >= 10
    assert set(seen['planar']) == {True, False}, seen  # both verdicts drawn


def test_the_example_property_test_finds_a_fault_of_the_scipy_predicate(fcv, tmp_path):
    env = dict(os.environ, FCV_BIN=str(fcv), PYTHONPATH=str(ROOT / 'python'))
    r = subprocess.run([sys.executable, '-m', 'pytest', '-q', '-p', 'no:cacheprovider', '-o', 'addopts=',
                        '--hypothesis-seed=0', str(ROOT / 'examples' / 'hypothesis')], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 1, r.stdout + r.stderr
    # hypothesis names the shrunk input ("Falsifying example" before 6.1xx, "Failing test case" since)
    assert ('Falsifying example' in r.stdout or 'Failing test case' in r.stdout), r.stdout
    assert 'g=Grasp(dim=2' in r.stdout, r.stdout
    assert 'assert True == False' in r.stdout or 'assert False == True' in r.stdout, r.stdout


def test_bad_decode_input_is_one_line(fcv):
    for args, needle in ((['zz'], 'not a hexadecimal digit'), (['abc'], 'odd number'),
                         (['--class', 'teapot', '00'], "no class 'teapot'")):
        r = run(fcv, 'decode', *args)
        lines = [l for l in r.stderr.splitlines() if l.startswith('fcv:')]
        assert r.returncode == 2 and len(lines) == 1 and needle in lines[0] and not r.stdout, (args, r.stderr)
    # --lines answers each line, an error as a JSON line, and goes on
    r = subprocess.run([str(fcv), 'decode', '--lines'], input='- zz\n- 00\n', capture_output=True, text=True)
    out = [json.loads(l) for l in r.stdout.splitlines()]
    assert r.returncode == 0 and 'error' in out[0] and out[1]['class'] == 'nudged-exact', r.stdout
