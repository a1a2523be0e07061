"""fcv compare on dim-3 files: the JSON contract of the spatial runner, certificates written by `complete` and
re-verified by scripts/check_certificates.py (sympy, no shared code), tampering detected, bad use rejected."""
import json
import subprocess
import sys

import pytest

from conftest import ROOT, run

OBJECTS = ['tetrahedron', 'cube', 'polyhedron-18', 'l-prism', 'sphere', 'cylinder']
CHECKER = ROOT / 'scripts' / 'check_certificates.py'


def compare(fcv, tmp_path, obj, methods, sample, seed=1):
    certs, js = tmp_path / (obj + '.certs.json'), tmp_path / (obj + '.json')
    r = run(fcv, 'compare', ROOT / 'corpus' / '3d' / (obj + '.contacts'), '--methods', methods, '--sample', sample,
            '--seed', seed, '--certificates', certs, '--json', js, '--quiet')
    assert r.returncode == 0, r.stderr
    return certs, json.loads(js.read_text()), r.stdout


@pytest.mark.parametrize('obj', OBJECTS)
def test_every_certificate_of_complete_is_accepted_by_the_sympy_checker(fcv, tmp_path, obj):
    certs, j, _ = compare(fcv, tmp_path, obj, 'complete,linearized-8,qhull6-8,socp-float', 120)
    assert j['queries'] == 120 and j['oracle'] == 'complete' and j['input']['dim'] == 3
    rows = {m['name']: m for m in j['methods']}
    assert set(rows) == {'complete', 'linearized-8', 'qhull6-8', 'socp-float'}
    assert 'undecided' in rows['complete']  # the oracle's own row (its FP/FN against itself are 0 by construction)
    for m in rows.values():
        for k in ('name', 'tier', 'contract', 'fc', 'false_positive', 'false_negative', 'fault_ratio', 'seconds'):
            assert k in m, (m['name'], k)
    for name in ('linearized-8', 'qhull6-8'):
        a = rows[name]['attribution']
        assert set(a['false_positive']) == {'rounding', 'linearization'}
    c = json.loads(certs.read_text())
    assert len(c['certificates']) == 120
    verdicts = [x['verdict'] for x in c['certificates']]
    assert verdicts.count('fc') == j['oracle_fc'] == rows['complete']['fc']
    assert verdicts.count('undecided') == j['oracle_undecided']
    r = run(sys.executable, CHECKER, certs, '--quiet', '--compare-json', tmp_path / (obj + '.json'),
            '--max-undecided', j['oracle_undecided'])
    assert r.returncode == 0, r.stdout + r.stderr
    assert 'invalid 0' in r.stdout


def test_tampered_certificates_are_rejected(fcv, tmp_path):
    certs, j, _ = compare(fcv, tmp_path, 'cube', 'complete', 60)
    c = json.loads(certs.read_text())
    kinds = {x['verdict'] for x in c['certificates']}
    assert {'fc', 'not-fc'} <= kinds, 'the sample should hold both kinds'
    for kind in ('fc', 'not-fc'):
        bad = json.loads(certs.read_text())
        x = next(e for e in bad['certificates'] if e['verdict'] == kind)
        if kind == 'fc':
            x['forces'][0][0] = str(-int(x['forces'][0][0].split('/')[0]) - 1) + '/1'
        else:
            x['direction'] = ['-' + v if not v.startswith('-') else v[1:] for v in x['direction']]
        p = tmp_path / ('bad-%s.json' % kind)
        p.write_text(json.dumps(bad))
        r = run(sys.executable, CHECKER, p, '--quiet')
        assert r.returncode == 1, (kind, r.stdout, r.stderr)


def test_claim_certificates_of_the_exact_sufficient_tests_pass_the_checker(fcv, tmp_path):
    # seed 004's exact sufficient tests: one file per method, one fc entry per claim (the JSON's fc count), each
    # accepted by scripts/check_certificates.py (run by --check-oracles, and here again); a tampered one is rejected
    out, js = tmp_path / 'claims', tmp_path / 'c.json'
    methods = ['ponce-concurrent-open-exact', 'ponce-prop1-inscribed-4-exact']
    r = run(fcv, 'compare', ROOT / 'corpus' / '3d' / 'sphere.contacts', '--methods', ','.join(methods),
            '--sample', 300, '--claim-certificates', out, '--check-oracles', '--json', js, '--quiet')
    assert r.returncode == 0, r.stderr
    rows = {m['name']: m for m in json.loads(js.read_text())['methods']}
    for name in methods:
        c = json.loads((out / (name + '.json')).read_text())
        assert [x['verdict'] for x in c['certificates']] == ['fc'] * rows[name]['fc']
        assert json.loads((out / (name + '.refuted.json')).read_text())['certificates'] == []
        assert '%s: %d claims of FC with certificates' % (name, rows[name]['fc']) in r.stderr
        ok = run(sys.executable, CHECKER, out / (name + '.json'), '--quiet')
        assert ok.returncode == 0 and 'invalid 0' in ok.stdout, ok.stdout + ok.stderr
    c = json.loads((out / 'ponce-prop1-inscribed-4-exact.json').read_text())
    assert c['certificates'], 'the sample should hold claims of Prop. 1'
    p1 = out / 'ponce-prop1-inscribed-4-exact.json'
    assert run(sys.executable, CHECKER, p1, '--quiet', '--expect-invalid').returncode == 1  # valid ones: not refuted
    c['certificates'][0]['forces'][1] = c['certificates'][0]['forces'][0]
    bad = tmp_path / 'bad.json'
    bad.write_text(json.dumps(c))
    assert run(sys.executable, CHECKER, bad, '--quiet').returncode == 1
    r = run(fcv, 'compare', ROOT / 'corpus' / '2d' / 'hexagon.contacts', '--methods', 'naive', '--claim-certificates',
            tmp_path / 'x', '--quiet')
    assert r.returncode == 2 and 'dim-3' in r.stderr


def test_refuted_claims_go_apart_and_every_one_fails_the_checker(fcv, tmp_path):
    # at mu = 0 the closed reading claims frictionless grasps (never FC in 3D): its soundness violations go to
    # NAME.refuted.json, and --check-oracles demands that the checker rejects every one of them
    src = (ROOT / 'corpus' / '3d' / 'sphere.contacts').read_text().splitlines()
    f = tmp_path / 'sphere0.contacts'
    f.write_text('\n'.join('mu 0x0p+0' if l.startswith('mu ') else l for l in src) + '\n')
    out, js = tmp_path / 'claims', tmp_path / 'c.json'
    r = run(fcv, 'compare', f, '--methods', 'ponce-concurrent-closed-exact', '--sample', 300, '--claim-certificates',
            out, '--check-oracles', '--json', js, '--quiet')
    assert r.returncode == 0, r.stderr
    row = json.loads(js.read_text())['methods'][0]
    refuted = json.loads((out / 'ponce-concurrent-closed-exact.refuted.json').read_text())['certificates']
    assert row['false_positive'] > 0 and len(refuted) == row['false_positive']
    assert json.loads((out / 'ponce-concurrent-closed-exact.json').read_text())['certificates'] == []
    p = out / 'ponce-concurrent-closed-exact.refuted.json'
    assert run(sys.executable, CHECKER, p, '--quiet').returncode == 1
    assert run(sys.executable, CHECKER, p, '--quiet', '--expect-invalid').returncode == 0


def test_certificates_are_deterministic(fcv, tmp_path):
    (tmp_path / 'a').mkdir()
    (tmp_path / 'b').mkdir()
    a, _, _ = compare(fcv, tmp_path / 'a', 'sphere', 'complete', 80, seed=9)
    b, _, _ = compare(fcv, tmp_path / 'b', 'sphere', 'complete', 80, seed=9)
    assert a.read_bytes() == b.read_bytes()


def test_spatial_use_errors(fcv, tmp_path):
    planar = ROOT / 'corpus' / '2d' / 'hexagon.contacts'
    r = run(fcv, 'compare', planar, '--methods', 'exact', '--certificates', tmp_path / 'c.json', '--quiet')
    assert r.returncode == 2 and 'dim-3' in r.stderr
    r = run(fcv, 'compare', planar, '--methods', 'linearized-8', '--quiet')
    assert r.returncode == 2 and 'dim 3' in r.stderr
    r = run(fcv, 'compare', ROOT / 'corpus' / '3d' / 'cube.contacts', '--methods', 'naive', '--quiet')
    assert r.returncode == 2 and 'planar' in r.stderr


def test_report_3d_sections_are_deterministic(fcv, tmp_path):
    corpus = tmp_path / 'corpus'
    corpus.mkdir()
    for obj in ('cube', 'sphere'):
        (corpus / (obj + '.contacts')).write_bytes((ROOT / 'corpus' / '3d' / (obj + '.contacts')).read_bytes())
    outs = []
    for k in range(2):
        o = tmp_path / ('out%d' % k)
        r = run(fcv, 'report', '--corpus', corpus, '--out', o, '--no-timing', '--table1-n', '14',
                '--spatial-sample', '40', '--fuzz-count', '2', '--fuzz-count-3d', '2', '--quiet')
        assert r.returncode == 0, r.stderr
        outs.append(o)
    for name in ('report.md', 'report.json'):
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes()
    md = (outs[0] / 'report.md').read_text()
    assert '3D: the certified oracle against linearized friction cones' in md
    assert 'Seed 000, Table 1' in md and '15,486.24' in md  # the paper's numbers beside ours
    d = json.loads((outs[0] / 'report.json').read_text())
    t1 = d['spatial']['table1']
    assert [t['object'] for t in t1] == ['cube', 'sphere']
    for t in t1:
        assert t['grasps'] == 1001 and t['n'] == 14  # C(14, 4)
        rows = {m['name']: m for m in t['compare']['methods']}
        assert rows['nsc-filter-corrected']['soundness_violations'] == 0
        assert rows['nsc-filter-corrected']['exact_evaluation']['soundness_violations'] == 0
        assert 0 <= rows['nsc-filter']['specificity'] <= 1
        # the pipeline keeps every FC grasp the filter passes
        assert t['fc_kept_by_pipeline'] == t['compare']['oracle_fc'] - rows['nsc-filter']['soundness_violations']
    assert len(d['spatial']['linearized']) == 2
    assert 'Fuzzing, spatial: fault ratio per degeneracy class' in md
    assert 'Shrunk spatial reproducers' in md
    assert d['fuzz_spatial']['dim'] == 3 and len(d['fuzz_spatial']['classes']) == 7


def test_compare_filters_prints_soundness_and_specificity(fcv, tmp_path):
    js = tmp_path / 'f.json'
    r = run(fcv, 'compare', ROOT / 'corpus' / '3d' / 'l-prism.contacts', '--methods',
            'nsc-filter,nsc-filter-exact,nsc-filter-mpfr,nsc-filter-corrected', '--oracle', 'complete',
            '--sample', '300', '--json', js, '--quiet')
    assert r.returncode == 0, r.stderr
    j = json.loads(js.read_text())
    rows = {m['name']: m for m in j['methods']}
    for name in ('nsc-filter', 'nsc-filter-exact', 'nsc-filter-mpfr', 'nsc-filter-corrected'):
        assert name + ': soundness_violations ' in r.stdout
        assert rows[name]['contract'] == 'necessary'
        assert 'soundness_violations' in rows[name] and 'specificity' in rows[name]
    assert rows['nsc-filter-corrected']['soundness_violations'] == 0
    # the exact tier row and the faithful filter's exact evaluation are the same computation
    assert rows['nsc-filter-exact']['soundness_violations'] == rows['nsc-filter']['exact_evaluation']['soundness_violations']


def test_fuzz_spatial_campaign(fcv, tmp_path):
    """fcv fuzz --dim 3: every spatial float method per class, undecided counted, reproducers with six numbers and mu,
    the same bytes twice; use errors exit 2 with one `fcv:` line (then the usage)."""
    outs = []
    for k in range(2):
        out = tmp_path / ('f%d.json' % k)
        reps = tmp_path / ('reps%d' % k)
        r = run(fcv, 'fuzz', '--dim', '3', '--count', '3', '--seed', '11', '--json', out, '--reproducers', reps,
                '--quiet')
        assert r.returncode == 0, r.stderr
        assert 'undecided' in r.stdout.splitlines()[1]
        outs.append(out)
    a = json.loads(outs[0].read_text())
    b = json.loads(outs[1].read_text())
    a.pop('seconds'), b.pop('seconds')
    assert a == b
    assert a['dim'] == 3
    names = [c['name'] for c in a['classes']]
    assert names == ['nudged-exact', 'concurrent', 'parallel-faces', 'mirrored-repeated', 'opposite-normals',
                     'exponents', 'rational-rotation']
    methods = {m['name'] for m in a['classes'][0]['methods']}
    assert {'linearized-4', 'linearized-8', 'linearized-16', 'qhull6-8', 'nsc-filter', 'nsc-filter-corrected'} <= methods
    for c in a['classes']:
        assert c['sets'] == 3 and 0 <= c['undecided'] <= c['queries']
        for m in c['methods']:
            assert m['faults'] == m['false_positive'] + m['false_negative']
            if 'attribution' in m:  # the non-filter float methods: every fault attributed once
                a = m['attribution']
                assert sum(a['false_positive'].values()) == m['false_positive'], (c['name'], m['name'])
                assert sum(a['false_negative'].values()) == m['false_negative'], (c['name'], m['name'])
            for rep in m['reproducers']:
                assert len(rep['contacts']) == 4 and all(len(k) == 6 for k in rep['contacts'])
                assert 'mu' in rep
            if m['name'].startswith('nsc-filter'):
                assert m['false_positive'] == 0  # a filter's faults are soundness violations only
    for f in (tmp_path / 'reps0').glob('*.contacts'):
        assert '\ndim 3\n' in f.read_text()
    for bad in (['--dim', '4'], ['--dim', '3', '--methods', 'naive'], ['--dim', '2', '--methods', 'nsc-filter']):
        r = run(fcv, 'fuzz', '--count', '1', *bad)
        assert r.returncode == 2 and r.stderr.startswith('fcv: ')  # one line, then the usage


def test_certificates_file_is_json_whatever_the_path(fcv, tmp_path):
    d = tmp_path / 'a "quoted" \\ dir'
    d.mkdir()
    f = d / 'cube.contacts'
    f.write_text((ROOT / 'corpus' / '3d' / 'cube.contacts').read_text())
    certs = tmp_path / 'c.json'
    r = run(fcv, 'compare', f, '--methods', 'linearized-4', '--sample', '12', '--certificates', certs, '--quiet')
    assert r.returncode == 0, r.stderr
    doc = json.loads(certs.read_text())
    assert doc['input']['file'] == str(f) and len(doc['certificates']) == 12
