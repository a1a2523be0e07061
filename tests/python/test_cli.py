"""The fcv command line: exit codes and one-line errors, the compare JSON contract, enumerate, classify, report."""
import json
import pathlib
import re

import pytest

from conftest import ROOT, run

ERR = re.compile(r'^fcv: (.+):(\d+): (.+)$')
HEAD = 'fcv-contacts 1\nobject t\ndim 2\nmu 0\ncount 4\n'
ROWS = '0 -1 0 1\n0.5 1 0 -1\n-1 0.25 1 0\n1 -0.5 -1 0\n'


def subset(tmp_path, name, step, count):
    """Every step-th contact of a corpus object, as a new contacts file."""
    lines = (ROOT / 'corpus' / '2d' / (name + '.contacts')).read_text().splitlines()
    rows = [l for l in lines if l and not l.startswith('#')][5:]
    picked = rows[::step][:count]
    p = tmp_path / ('%s-%d.contacts' % (name, count))
    p.write_text('fcv-contacts 1\nobject %s-sub\ndim 2\nmu 0x0p+0\ncount %d\n%s\n' % (name, len(picked), '\n'.join(picked)))
    return p


@pytest.mark.parametrize('text,line,msg', [
    ('', 1, 'missing'),
    ('fcv-contacts 9\n', 1, 'version'),
    ('bogus 1\n', 1, 'unknown header'),
    (HEAD.replace('dim 2', 'dim 5'), 3, 'dim must be 2 or 3'),
    (HEAD.replace('count 4', 'count 2'), 5, 'at least 4'),
    (HEAD + ROWS.replace('0.5 1 0 -1', '0.5 1 0'), 7, 'numbers'),
    (HEAD + ROWS.replace('0.5', 'nan'), 7, 'bad number'),
    (HEAD + ROWS.replace('0.5', 'inf'), 7, 'bad number'),
    (HEAD + ROWS.replace('0.5', '1e999'), 7, 'out of range'),
    (HEAD + ROWS.replace('0 -1 0 1', '0 -1 0 0'), 6, 'zero normal'),
    (HEAD + ROWS + '1 1 1 1\n', 10, 'more contact lines'),
    (HEAD + ROWS[:-12], 5, 'count says 4'),
    ('\x00\xff\xfe garbage', 1, 'NUL'),
])
@pytest.mark.parametrize('cmd', [['compare', '--methods', 'exact'], ['enumerate', '--method', 'exact', '--out', '/dev/null']])
def test_bad_input_is_one_line_and_exit_2(tmp_path, fcv, text, line, msg, cmd):
    f = tmp_path / 'bad.contacts'
    f.write_bytes(text.encode('latin-1'))
    out = run(fcv, cmd[0], f, *cmd[1:])
    assert out.returncode == 2, out
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1, out.stderr
    m = ERR.match(lines[0])
    assert m, lines[0]
    assert m.group(1) == str(f) and int(m.group(2)) == line and msg in m.group(3), lines[0]
    assert out.stdout == ''


def test_usage_errors_exit_2(fcv, tmp_path):
    f = tmp_path / 'ok.contacts'
    f.write_text(HEAD + ROWS)
    for args in (['compare', f], ['compare', f, '--methods', 'nope'], ['frobnicate'], [],
                 ['enumerate', f, '--method', 'exact'], ['compare', f, '--methods', 'exact', '--bogus']):
        out = run(fcv, *args)
        assert out.returncode == 2, args
        assert out.stderr.startswith('fcv: '), out.stderr


def test_compare_json_contract(fcv, tmp_path):
    f = subset(tmp_path, 'hexagon', 7, 24)
    js = tmp_path / 'c.json'
    out = run(fcv, 'compare', f, '--methods', 'naive,naive-fma,exact,quickhull,exact-gmp,lp', '--json', js)
    assert out.returncode == 0, out.stderr
    d = json.loads(js.read_text())
    assert set(d['input']) >= {'file', 'object', 'dim', 'n', 'mu'}
    assert d['input']['n'] == 24 and d['input']['dim'] == 2 and d['input']['mu'] == 0
    assert d['queries'] == 10626 and d['oracle'] == 'exact'
    rows = {m['name']: m for m in d['methods']}
    assert list(rows) == ['naive', 'naive-fma', 'exact', 'quickhull', 'exact-gmp', 'lp']
    for m in d['methods']:
        assert set(m) >= {'name', 'tier', 'contract', 'fc', 'false_positive', 'false_negative', 'fault_ratio', 'seconds'}
        assert m['fault_ratio'] == pytest.approx((m['false_positive'] + m['false_negative']) / d['queries'])
    for exact_tier in ('exact', 'quickhull', 'exact-gmp', 'lp'):
        assert rows[exact_tier]['fc'] == rows['exact']['fc']
        assert rows[exact_tier]['false_positive'] == rows[exact_tier]['false_negative'] == 0
    assert rows['exact']['fc'] > 0
    a = rows['naive']['attribution']
    assert sum(a['false_positive'].values()) == rows['naive']['false_positive']
    assert sum(a['false_negative'].values()) == rows['naive']['false_negative']
    assert rows['naive']['tier'] == 'float' and rows['quickhull']['tier'] == 'oracle'
    assert rows['naive']['contract'] == 'decides-FC'
    assert 'queries' in out.stdout and 'quickhull' in out.stdout


def test_compare_with_quickhull_as_oracle(fcv, tmp_path):
    f = subset(tmp_path, 'rectangle', 9, 20)
    js = tmp_path / 'c.json'
    assert run(fcv, 'compare', f, '--methods', 'exact,naive', '--oracle', 'quickhull', '--json', js).returncode == 0
    d = json.loads(js.read_text())
    assert d['oracle'] == 'quickhull'
    assert d['methods'][0]['false_positive'] == d['methods'][0]['false_negative'] == 0


def test_enumerate_exact_equals_quickhull_and_is_sorted(fcv, tmp_path):
    f = subset(tmp_path, 'star', 6, 30)
    a, b = tmp_path / 'a.quads', tmp_path / 'b.quads'
    assert run(fcv, 'enumerate', f, '--method', 'exact', '--out', a).returncode == 0
    assert run(fcv, 'enumerate', f, '--method', 'quickhull', '--out', b).returncode == 0
    assert a.read_bytes() == b.read_bytes()
    quads = [tuple(map(int, l.split())) for l in a.read_text().splitlines()]
    assert quads and quads == sorted(quads)
    assert all(len(q) == 4 and 0 <= q[0] < q[1] < q[2] < q[3] < 30 for q in quads)
    # classify agrees with enumerate on every quadruple
    allq = tmp_path / 'all.quads'
    allq.write_text(''.join('%d %d %d %d\n' % (i, j, k, l) for i in range(30) for j in range(i + 1, 30)
                            for k in range(j + 1, 30) for l in range(k + 1, 30)))
    out = run(fcv, 'classify', f, '--method', 'exact', '--quads', allq)
    assert out.returncode == 0
    fc = {tuple(map(int, l.split()[:4])) for l in out.stdout.splitlines() if l.endswith(' 1')}
    assert fc == set(quads)


def test_classify_rejects_bad_quadruples(fcv, tmp_path):
    f = tmp_path / 'ok.contacts'
    f.write_text(HEAD + ROWS)
    for body, msg in (('0 1 2 9\n', 'out of range'), ('1 0 2 3\n', 'i < j < k < l'), ('0 1 2\n', '4 indices'),
                      ('0 1 x 3\n', 'bad index')):
        q = tmp_path / 'q.quads'
        q.write_text('0 1 2 3\n' + body)
        out = run(fcv, 'classify', f, '--method', 'exact', '--quads', q)
        assert out.returncode == 2
        m = ERR.match(out.stderr.strip())
        assert m and m.group(1) == str(q) and m.group(2) == '2' and msg in m.group(3), out.stderr


def test_report_is_deterministic_without_timing(fcv, tmp_path):
    corpus = tmp_path / 'corpus'
    corpus.mkdir()
    for name in ('hexagon', 'rectangle', 'circle'):
        p = subset(tmp_path, name, 8, 25)
        (corpus / p.name).write_bytes(p.read_bytes())
    (corpus / 'readme.txt').write_text('not a contacts file')
    outs = []
    for k in range(2):
        o = tmp_path / ('out%d' % k)
        r = run(fcv, 'report', '--corpus', corpus, '--out', o, '--no-timing', '--sample', '300', '--peer-sample', '3000',
                '--fuzz-count', '16')
        assert r.returncode == 0, r.stderr
        outs.append(o)
    for name in ('report.md', 'report.json', 'plots.json', 'report.html', 'precision-sweep.png', 'fuzz-classes.png'):
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes(), name
    # the pictures beside report.md: a failure map per object and method with faults, the sweep, the fuzz classes
    maps = sorted(p.name for p in outs[0].glob('failure-map-*.png'))
    assert 'failure-map-circle-sub-naive.png' in maps, maps
    md = (outs[0] / 'report.md').read_text()
    assert '## Precision sweep' in md
    sweep = json.loads((outs[0] / 'report.json').read_text())['sweep'][0]
    assert sweep['method'] == 'naive' and [p['bits'] for p in sweep['points']] == [53, 64, 64, 96, 128, 192, 256]
    # rounding faults vanish at 256 bits on these inputs (wrench products of doubles need fewer bits); what stays is
    # the algorithm's (flat cones)
    assert sweep['points'][-1]['rounding'] == 0
    assert sweep['points'][-1]['faults'] == sweep['points'][-1]['algorithmic'] <= sweep['points'][0]['faults']
    # MPFR at exactly 64 bits (algo/mpfr_bits.hpp) rounds as x87 long double does: the same counts
    ld, p64 = sweep['points'][1], sweep['points'][2]
    assert (ld['precision'], p64['precision']) == ('long double', 'mpfr-64')
    assert [ld[k] for k in ('faults', 'rounding', 'algorithmic')] == [p64[k] for k in ('faults', 'rounding', 'algorithmic')]
    for heading in ('Table 4.1', 'Table 4.2', 'Table 4.3', 'Faults in detail', 'Oracle cross-check',
                    "The field's own float tests", 'Fuzzing: fault ratio per degeneracy class', 'Shrunk reproducers'):
        assert heading in md
    d = json.loads((outs[0] / 'report.json').read_text())
    assert len(d['objects']) == 3
    for o in d['objects']:
        assert o['oracle_check']['quickhull_agrees'] == o['oracle_check']['sample'] == 300
        names = [m['name'] for m in o['compare']['methods']]
        assert names == ['exact', 'findints', 'findints-corrected', 'findints-exact', 'naive', 'naive-fma',
                         'naive-corrected', 'qd']
        peers = [m['name'] for m in o['peers']['methods']]
        assert peers == ['naive', 'qd', 'qhull-graspit', 'qhull-openrave', 'qhull-simox', 'scipy-hull']


def test_report_rejects_a_bad_corpus_file(fcv, tmp_path):
    corpus = tmp_path / 'corpus'
    corpus.mkdir()
    (corpus / 'bad.contacts').write_text(HEAD + ROWS.replace('0.5', 'zz'))
    r = run(fcv, 'report', '--corpus', corpus, '--out', tmp_path / 'o')
    assert r.returncode == 2 and ERR.match(r.stderr.strip()), r.stderr


@pytest.mark.parametrize('name', ['circle', 'donut', 'ellipse', 'hexagon', 'l-shape', 'random-polygon', 'rectangle',
                                  'rectangle-tilted', 'star', 'superellipse'])
def test_enumerate_findints_exact_equals_exact_byte_for_byte(fcv, tmp_path, name):
    f = subset(tmp_path, name, 3, 64)
    a, b = tmp_path / 'fx.quads', tmp_path / 'ex.quads'
    assert run(fcv, 'enumerate', f, '--method', 'findints-exact', '--out', a, '--quiet').returncode == 0
    assert run(fcv, 'enumerate', f, '--method', 'exact', '--out', b, '--quiet').returncode == 0
    assert a.stat().st_size > 0
    assert a.read_bytes() == b.read_bytes()


def test_enumerate_findints_exact_equals_exact_on_a_full_corpus_object(fcv, tmp_path):
    f = ROOT / 'corpus' / '2d' / 'rectangle-tilted.contacts'
    a, b = tmp_path / 'fx.quads', tmp_path / 'ex.quads'
    assert run(fcv, 'enumerate', f, '--method', 'findints-exact', '--out', a, '--quiet').returncode == 0
    assert run(fcv, 'enumerate', f, '--method', 'exact', '--out', b, '--quiet').returncode == 0
    assert a.read_bytes() == b.read_bytes()
    assert sum(1 for _ in a.open()) == 2671288


def test_compare_findints_rows_have_attribution(fcv, tmp_path):
    f = subset(tmp_path, 'rectangle', 4, 50)
    js = tmp_path / 'c.json'
    assert run(fcv, 'compare', f, '--methods', 'findints,findints-corrected,findints-exact', '--json', js,
               '--quiet').returncode == 0
    rows = {m['name']: m for m in json.loads(js.read_text())['methods']}
    assert rows['findints-exact']['false_positive'] == rows['findints-exact']['false_negative'] == 0
    for name in ('findints', 'findints-corrected'):
        a = rows[name]['attribution']
        assert sum(a['false_positive'].values()) == rows[name]['false_positive']
        assert sum(a['false_negative'].values()) == rows[name]['false_negative']
    assert rows['findints']['false_positive'] > 0  # three contacts on a side: rounding faults, as the thesis reports


def test_compare_peers_json_rows(fcv, tmp_path):
    f = subset(tmp_path, 'rectangle', 8, 24)
    js = tmp_path / 'p.json'
    methods = ['naive', 'qd', 'qhull-graspit', 'qhull-openrave', 'qhull-simox', 'scipy-hull']
    out = run(fcv, 'compare', f, '--methods', ','.join(methods), '--json', js, '--quiet')
    assert out.returncode == 0, out.stderr
    d = json.loads(js.read_text())
    rows = {m['name']: m for m in d['methods']}
    assert list(rows) == methods
    for m in d['methods']:
        assert set(m) >= {'fc', 'false_positive', 'false_negative', 'fault_ratio', 'hull_failed'}
    # flat wrench sets (contacts on two parallel sides only) make qhull fail: counted, not hidden
    assert rows['qhull-graspit']['hull_failed'] > 0 and rows['scipy-hull']['hull_failed'] > 0
    assert rows['naive']['hull_failed'] == 0 and rows['qd']['hull_failed'] == 0
    assert rows['qhull-simox']['hull_failed'] == 0  # joggled
    # scipy and OpenRAVE judge the origin strictly inside: on this input they agree with each other
    assert rows['scipy-hull']['fc'] == rows['qhull-openrave']['fc']


def test_compare_sampled_on_a_full_object(fcv, tmp_path):
    js = tmp_path / 's.json'
    f = ROOT / 'corpus' / '2d' / 'hexagon.contacts'
    out = run(fcv, 'compare', f, '--methods', 'naive,qd,qhull-graspit,scipy-hull', '--sample', '2000', '--seed', '9',
              '--json', js, '--quiet')
    assert out.returncode == 0, out.stderr
    d = json.loads(js.read_text())
    assert d['queries'] == 2000 and d['sample'] == {'count': 2000, 'seed': 9}
    again = tmp_path / 's2.json'
    run(fcv, 'compare', f, '--methods', 'naive,qd,qhull-graspit,scipy-hull', '--sample', '2000', '--seed', '9',
        '--json', again, '--quiet')
    strip = lambda x: [{k: v for k, v in m.items() if k != 'seconds'} for m in x['methods']]
    assert strip(d) == strip(json.loads(again.read_text()))


def test_fuzz_json_contract_and_determinism(fcv, tmp_path):
    a, b = tmp_path / 'a.json', tmp_path / 'b.json'
    for out in (a, b):
        r = run(fcv, 'fuzz', '--count', '32', '--seed', '5', '--json', out, '--quiet')
        assert r.returncode == 0, r.stderr
    da, db = json.loads(a.read_text()), json.loads(b.read_text())
    da.pop('seconds'), db.pop('seconds')
    assert da == db
    assert da['seed'] == 5
    names = [c['name'] for c in da['classes']]
    assert names == ['nudged-exact', 'concurrent', 'parallel-sides', 'mirrored-repeated', 'opposite-normals',
                     'exponents', 'rational-rotation', 'exact-geometry', 'exact-geometry-1ulp', 'exact-geometry-2ulp',
                     'exact-geometry-3ulp', 'exact-geometry-4ulp']
    for c in da['classes']:
        assert c['queries'] > 0
        for m in c['methods']:
            assert set(m) >= {'name', 'faults', 'fault_ratio', 'reproducers'}
            assert m['fault_ratio'] == pytest.approx(m['faults'] / c['queries'])
            for rep in m['reproducers']:
                assert len(rep['contacts']) == 4 and rep['exact'] != rep['said']
    methods = {m['name'] for m in da['classes'][0]['methods']}
    assert {'naive', 'naive-fma', 'findints', 'qd', 'qhull-graspit', 'scipy-hull'} <= methods
    total = {m: sum(x['faults'] for c in da['classes'] for x in c['methods'] if x['name'] == m) for m in methods}
    assert total['naive'] > 0 and total['qhull-simox'] > 0
    # per class, each attributed method's faults split into input / rounding / algorithmic
    kinds = {}
    for c in da['classes']:
        for m in c['methods']:
            if m['name'] in ('naive', 'findints', 'qd'):
                assert 'attribution' in m, (c['name'], m['name'])
            if 'attribution' in m:
                a = m['attribution']
                assert sum(a['false_positive'].values()) == m['false_positive'], (c['name'], m['name'])
                assert sum(a['false_negative'].values()) == m['false_negative'], (c['name'], m['name'])
                for side in a.values():
                    for k, v in side.items():
                        kinds[k] = kinds.get(k, 0) + v
    assert kinds['rounding'] > 0 and kinds['algorithmic'] > 0  # naive's flat cones


def test_shrink_writes_a_minimal_regression(fcv, tmp_path):
    # three contacts on one side of a rectangle and one on a side: the faithful naive's flat-cone gap
    f = tmp_path / 'gap.contacts'
    f.write_text(HEAD + '-0.5 -1 0 1\n0.25 -1 0 1\n0.75 -1 0 1\n1 0.5 -1 0\n')
    out = run(fcv, 'shrink', f, '--method', 'naive', '--out', tmp_path / 'reg')
    assert out.returncode == 0, out.stderr
    files = list((tmp_path / 'reg').glob('naive-*.contacts'))
    assert len(files) == 1
    text = files[0].read_text()
    assert '# expected-exact: not-fc' in text and '# method-verdict-when-shrunk: fc' in text
    # the shrunk set still disagrees
    q = tmp_path / 'q.quads'
    q.write_text('0 1 2 3\n')
    said = run(fcv, 'classify', files[0], '--method', 'naive', '--quads', q).stdout.split()[-1]
    truth = run(fcv, 'classify', files[0], '--method', 'exact', '--quads', q).stdout.split()[-1]
    assert said == '1' and truth == '0'
    # a method that agrees everywhere cannot be shrunk
    ok = run(fcv, 'shrink', f, '--method', 'naive-corrected', '--out', tmp_path / 'reg2')
    assert ok.returncode == 2 and 'agrees with exact' in ok.stderr


@pytest.mark.parametrize('cmd', ['compare', 'enumerate', 'classify', 'report', 'fuzz', 'shrink', 'gate', 'import',
                                 'methods'])
def test_every_command_has_help(fcv, cmd):
    out = run(fcv, cmd, '--help')
    assert out.returncode == 0, out.stderr
    assert 'Usage: fcv %s' % cmd in out.stdout, out.stdout
    if cmd not in ('methods', 'import'):  # import computes nothing in parallel
        assert '--threads' in out.stdout, out.stdout


def test_option_forms_and_repeats(fcv, tmp_path):
    f = subset(tmp_path, 'hexagon', 9, 14)
    a, b = tmp_path / 'a.json', tmp_path / 'b.json'
    r1 = run(fcv, 'compare', f, '--methods', 'naive,qd', '--json', a, '--no-timing', '--quiet')
    r2 = run(fcv, 'compare', f, '--methods=naive,qd', '--json=%s' % b, '--no-timing', '--quiet')
    assert r1.returncode == 0 and r2.returncode == 0, (r1.stderr, r2.stderr)
    assert a.read_bytes() == b.read_bytes()
    for twice in (['--methods', 'naive', '--methods', 'qd'], ['--methods', 'naive', '--quiet', '--quiet'],
                  ['--methods', 'naive', '--seed', '1', '--seed=2']):
        out = run(fcv, 'compare', f, *twice)
        assert out.returncode == 2 and out.stderr.startswith('fcv: '), (twice, out.stderr)
    out = run(fcv, 'frobnicate')
    assert out.returncode == 2 and "unknown command 'frobnicate'" in out.stderr


def test_no_timing_leaves_times_out(fcv, tmp_path):
    f = subset(tmp_path, 'star', 11, 12)
    js = tmp_path / 'c.json'
    out = run(fcv, 'compare', f, '--methods', 'naive', '--json', js, '--no-timing', '--quiet')
    assert out.returncode == 0, out.stderr
    d = json.loads(js.read_text())
    assert 'oracle_seconds' not in d and d['methods'][0]['seconds'] is None


@pytest.mark.parametrize('dim', [2, 3])
def test_threads_do_not_change_outputs(fcv, tmp_path, dim):
    if dim == 2:
        f = subset(tmp_path, 'hexagon', 7, 20)
        args = ['--methods', 'naive,findints,qhull-graspit,exact-gmp,quickhull', '--check-oracles']
    else:
        f = ROOT / 'corpus' / '3d' / 'cube.contacts'
        args = ['--methods', 'linearized-4,qhull6-8,nsc-filter,nsc-filter-exact', '--sample', '300']
    docs = []
    for k in ('1', '2', '3'):
        js = tmp_path / ('t%s.json' % k)
        out = run(fcv, 'compare', f, *args, '--json', js, '--no-timing', '--quiet', '--threads', k)
        assert out.returncode == 0, out.stderr
        docs.append(js.read_bytes())
    assert docs[0] == docs[1] == docs[2]


def test_json_doubles_round_trip(fcv, tmp_path):
    f = ROOT / 'corpus' / '3d' / 'sphere.contacts'
    js = tmp_path / 's.json'
    out = run(fcv, 'compare', f, '--methods', 'linearized-4', '--sample', '40', '--json', js, '--quiet')
    assert out.returncode == 0, out.stderr
    mu_text = re.search(r'"mu":([^,}]+)', js.read_text()).group(1)
    header_mu = [l.split()[1] for l in f.read_text().splitlines() if l.startswith('mu ')][0]
    expected = float.fromhex(header_mu) if header_mu.startswith(('0x', '-0x')) else float(header_mu)
    assert float(mu_text) == expected, (mu_text, header_mu)  # 17 significant digits at most, read back exactly
