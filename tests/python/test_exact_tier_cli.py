"""The judge is right on every double, seen from the command line (docs/exact-tier.md): --check-oracles, --oracle
tiers, stages, the sign table vs the per-quadruple route, enumerate on spatial methods, CORE's fatal error
contained, whole-set fuzzing."""
import itertools
import json
import os

import pytest

from conftest import ROOT, run

UNDERFLOW = ROOT / 'corpus' / 'regressions' / 'exact-sign-table-underflow.contacts'


def test_check_oracles_on_the_underflow_regression(fcv, tmp_path):
    js = tmp_path / 'c.json'
    r = run(fcv, 'compare', UNDERFLOW, '--methods', 'exact-gmp,naive', '--check-oracles', '--json', js, '--quiet')
    assert r.returncode == 0, r.stderr
    assert 'oracle check: 1 queries, 0 disagreements' in r.stdout
    j = json.loads(js.read_text())
    assert j['oracle_fc'] == 1  # the sign table says FC (before the fix: 0, and exact-gmp was charged with an FP)
    c = j['oracle_check']
    assert c['disagreements'] == 0 and c['queries'] == 1 and c['reference'] == 'exact-gmp'
    names = [p['name'] for p in c['paths']]
    # the judge's bits are the sign table's here (judge exact, no sample): the table is not run a second time
    assert any(n.startswith('exact (sign table): the judge') for n in c['notes'])
    for want in ('judge (exact)', 'findints-exact (pencils)', 'exact (per quadruple)',
                 'findints-exact (per quadruple)', 'quickhull', 'lp', 'exact-gmp (rational reference)'):
        assert want in names
    assert all(p['decided'] == 1 and p['disagreements'] == 0 for p in c['paths'])
    rows = {m['name']: m for m in j['methods']}
    assert rows['exact-gmp']['false_positive'] == 0
    # the stages of the judge: 4 orientation signs, two of them left by the equal-force rule to Mpzf
    st = j['stages']['exact']
    assert st['interval'] + st['error_free'] + st['mpzf'] == 4 and st['mpzf'] >= 2
    assert j['stages']['exact-gmp']['gmp'] >= 1


def test_enumerate_and_sample_agree_with_the_sign_table(fcv, tmp_path):
    out = tmp_path / 'e.txt'
    for m in ('exact', 'findints-exact'):
        r = run(fcv, 'enumerate', UNDERFLOW, '--method', m, '--out', out, '--quiet')
        assert r.returncode == 0, r.stderr
        assert out.read_text() == '0 1 2 3\n', m
    js1, js2 = tmp_path / 'a.json', tmp_path / 'b.json'
    assert run(fcv, 'compare', UNDERFLOW, '--methods', 'naive', '--json', js1, '--quiet').returncode == 0
    assert run(fcv, 'compare', UNDERFLOW, '--methods', 'naive', '--sample', 1, '--json', js2, '--quiet').returncode == 0
    a, b = json.loads(js1.read_text()), json.loads(js2.read_text())
    assert a['oracle_fc'] == b['oracle_fc'] == 1
    assert a['methods'][0]['fc'] == b['methods'][0]['fc']


def test_oracle_must_be_exact_or_oracle_tier(fcv):
    r = run(fcv, 'compare', UNDERFLOW, '--methods', 'exact', '--oracle', 'naive')
    assert r.returncode == 2
    assert r.stderr.strip() == "fcv: --oracle takes a method of tier exact or oracle; 'naive' is a float method"
    assert run(fcv, 'compare', UNDERFLOW, '--methods', 'naive', '--oracle', 'quickhull', '--quiet').returncode == 0


def small_3d(tmp_path, name, k):
    lines = (ROOT / 'corpus' / '3d' / (name + '.contacts')).read_text().splitlines()
    body = [l for l in lines if not l.startswith('#')]
    head = body[:4]
    rows = body[5:5 + k]
    p = tmp_path / (name + '-%d.contacts' % k)
    p.write_text('\n'.join(head + ['count %d' % k] + rows) + '\n')
    return p


def test_enumerate_a_spatial_method_lists_what_compare_counts(fcv, tmp_path):
    # `fcv enumerate corpus/3d/tetrahedron.contacts --method complete` ended with a segmentation fault
    f = small_3d(tmp_path, 'tetrahedron', 7)
    out, js = tmp_path / 'e.txt', tmp_path / 'c.json'
    r = run(fcv, 'enumerate', f, '--method', 'complete', '--out', out, '--quiet')
    assert r.returncode == 0, r.stderr
    listed = [tuple(map(int, l.split())) for l in out.read_text().splitlines()]
    assert listed == sorted(listed) and all(len(set(q)) == 4 for q in listed)
    r = run(fcv, 'compare', f, '--methods', 'linearized-8', '--json', js, '--quiet')
    assert r.returncode == 0, r.stderr
    assert len(listed) == json.loads(js.read_text())['oracle_fc']


def test_core_failure_is_undecided_and_leaves_no_file(fcv, tmp_path):
    work = tmp_path / 'work'
    work.mkdir()
    js = tmp_path / 'c.json'
    r = run(fcv, 'compare', ROOT / 'tests' / 'data' / 'core-zero-divisor.contacts', '--methods', 'nsc-filter',
            '--json', js, '--quiet', cwd=work)
    assert r.returncode == 0, r.stderr  # before: status 1 and no output ("BigFloat error: possible zero divisor")
    assert os.listdir(work) == []       # before: a Core_Diagnostics file here
    assert 'CORE' not in r.stderr
    ev = json.loads(js.read_text())['methods'][0]['exact_evaluation']
    assert ev['undecided'] >= 1 and ev['stages']['undecided'] == ev['undecided']
    assert ev['stages']['interval'] + ev['stages']['core'] + ev['stages']['undecided'] == 70


def test_fuzz_whole_sets(fcv, tmp_path):
    js = tmp_path / 'f.json'
    r = run(fcv, 'fuzz', '--count', 4, '--whole-sets', 2, '--seed', 5, '--json', js, '--quiet')
    assert r.returncode == 0, r.stderr
    assert 'whole contact sets' in r.stdout
    w = json.loads(js.read_text())['whole_sets']
    assert [c['name'] for c in w['classes']] == ['whole-exact', 'whole-scaled-positions', 'whole-scaled-normals',
                                                 'whole-mixed-exponents', 'whole-all']
    assert all(c['sets'] == 2 and c['queries'] > 0 for c in w['classes'])
    assert w['checked_decisions'] > sum(c['queries'] for c in w['classes'])
    names = {m['name'] for m in w['classes'][0]['methods']}
    assert 'naive' in names and 'findints' in names and not any(n.startswith('qhull') for n in names)
    assert run(fcv, 'fuzz', '--dim', 3, '--whole-sets', 1).returncode == 2
    assert run(fcv, 'fuzz', '--whole-max-contacts', 41).returncode == 2
