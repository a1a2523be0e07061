"""scripts/sympy_check.py --enumerate-methods: `fcv enumerate` output against sympy's verdict on every quadruple."""
import importlib.util
import itertools
import os
import stat
import sys

import pytest

from conftest import ROOT, run

SCRIPT = ROOT / 'scripts' / 'sympy_check.py'

_spec = importlib.util.spec_from_file_location('sympy_check', SCRIPT)
sc = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(sc)


def header(path):
    """The header values of a contacts file (dim, mu, count, ...)."""
    h = {}
    for line in path.read_text().splitlines():
        tok = line.split('#', 1)[0].split()
        if tok and tok[0] in ('fcv-contacts', 'object', 'dim', 'mu', 'count'):
            h[tok[0]] = tok[1]
            if tok[0] == 'count':
                break
    return h


def planar_regressions():
    """The regression files that sympy_check's frictionless planar model applies to: dim 2, mu 0."""
    out = []
    for p in sorted((ROOT / 'corpus' / 'regressions').glob('*.contacts')):
        h = header(p)
        if h['dim'] == '2' and float.fromhex(h['mu']) == 0:
            out.append(p)
    return out


def spread_subset(tmp_path, name, k):
    """k contacts spread around corpus/2d/NAME.contacts (every (200 // k)-th one), as a file of their own."""
    head, rows = [], []
    for line in (ROOT / 'corpus' / '2d' / (name + '.contacts')).read_text().splitlines():
        tok = line.split('#', 1)[0].split()
        if not tok:
            continue
        if tok[0] in ('fcv-contacts', 'object', 'dim', 'mu'):
            head.append(line)
        elif tok[0] != 'count':
            rows.append(line)
    rows = rows[::len(rows) // k][:k]
    path = tmp_path / ('%s-%d.contacts' % (name, k))
    path.write_text('\n'.join(head + ['count %d' % k] + rows) + '\n')
    return path


def quad_text(quads):
    return ''.join('%d %d %d %d\n' % q for q in quads)


# ---------------------------------------------------------------- the comparison itself, on a known truth

N = 6
FC = {(0, 1, 2, 3), (0, 2, 4, 5), (1, 2, 3, 5)}


def truth(q):
    return q in FC


def test_exact_list_has_no_mismatch():
    assert sc.enumerate_mismatches(quad_text(sorted(FC)), N, truth) == []
    assert sc.enumerate_mismatches('', N, lambda q: False) == []


def test_dropped_line_is_a_mismatch():
    got = sc.enumerate_mismatches(quad_text(sorted(FC)[1:]), N, truth)
    assert got == ['(0, 1, 2, 3) not listed, sympy says FC']


def test_added_line_is_a_mismatch():
    got = sc.enumerate_mismatches(quad_text(sorted(FC | {(0, 1, 2, 4)})), N, truth)
    assert got == ['(0, 1, 2, 4) listed as FC, sympy says not FC']


def test_repeated_and_unordered_lines_are_mismatches():
    fc = sorted(FC)
    got = sc.enumerate_mismatches(quad_text([fc[0], fc[0]] + fc[1:]), N, truth)
    assert got == ['line 2: (0, 1, 2, 3) repeats (0, 1, 2, 3)']
    got = sc.enumerate_mismatches(quad_text([fc[1], fc[0], fc[2]]), N, truth)
    assert got == ['line 2: (0, 1, 2, 3) is not after (0, 2, 4, 5)']


@pytest.mark.parametrize('line, problem', [
    ('0 1 2', "line 1: '0 1 2' is not a quadruple \"i j k l\""),
    ('0 1 2 3 4', "line 1: '0 1 2 3 4' is not a quadruple \"i j k l\""),
    ('0 1 2 -3', "line 1: '0 1 2 -3' is not a quadruple \"i j k l\""),
    ('0 1 2 x', "line 1: '0 1 2 x' is not a quadruple \"i j k l\""),
    ('', "line 1: '' is not a quadruple \"i j k l\""),
    ('0 2 1 3', 'line 1: (0, 2, 1, 3) is not 0 <= i < j < k < l < n = 6'),
    ('0 1 2 6', 'line 1: (0, 1, 2, 6) is not 0 <= i < j < k < l < n = 6'),
])
def test_malformed_lines_are_mismatches(line, problem):
    got = sc.enumerate_mismatches(line + '\n' + quad_text(sorted(FC)), N, truth)
    assert got == [problem]


def test_every_quadruple_is_asked_once():
    asked = []
    sc.enumerate_mismatches('', N, lambda q: asked.append(q) or False)
    assert asked == list(itertools.combinations(range(N), 4))


# ---------------------------------------------------------------- against real fcv enumerate output

@pytest.mark.parametrize('method', ['exact', 'findints-exact'])
def test_real_enumerate_output_matches_and_corruptions_do_not(fcv, tmp_path, method):
    f = spread_subset(tmp_path, 'circle', 12)
    sympy_fc = sc.Truth(sc.read_contacts(str(f)))
    every = list(itertools.combinations(range(12), 4))
    fc = [q for q in every if sympy_fc(q)]
    assert 0 < len(fc) < len(every), 'the subset should hold FC and non-FC quadruples'
    out = tmp_path / 'fc.quads'
    r = run(fcv, 'enumerate', f, '--method', method, '--out', out, '--quiet')
    assert r.returncode == 0, r.stderr
    text = out.read_text()
    assert sc.enumerate_mismatches(text, 12, sympy_fc) == []
    lines = text.splitlines(keepends=True)
    assert len(lines) == len(fc)
    # drop one line
    dropped = sc.enumerate_mismatches(''.join(lines[:3] + lines[4:]), 12, sympy_fc)
    assert dropped == ['%s not listed, sympy says FC' % (fc[3],)]
    # add one line (a non-FC quadruple, in its lexicographic place)
    extra = next(q for q in every if not sympy_fc(q))
    added = sc.enumerate_mismatches(quad_text(sorted(fc + [extra])), 12, sympy_fc)
    assert added == ['%s listed as FC, sympy says not FC' % (extra,)]


# ---------------------------------------------------------------- the command line

def sympy_check(fcv, *args):
    return run(sys.executable, SCRIPT, fcv, *args)


def test_enumerate_check_on_the_planar_regressions(fcv):
    files = planar_regressions()
    assert len(files) >= 10
    out = sympy_check(fcv, *files, '--per-object', '100', '--enumerate-methods', 'exact,findints-exact')
    print(out.stdout)
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.count(' enumerate exact: all 1 quadruples') == len(files)
    assert out.stdout.count(' enumerate findints-exact: all 1 quadruples') == len(files)
    assert out.stdout.splitlines()[-1].endswith(
        'enumerate exact,findints-exact on all quadruples of each file (%d verdicts): 0 mismatches' % (2 * len(files)))


def test_enumerate_check_on_a_spread_subset(fcv, tmp_path):
    files = [spread_subset(tmp_path, name, 14) for name in ('circle', 'star', 'donut')]
    out = sympy_check(fcv, *files, '--per-object', '200', '--enumerate-methods', 'exact,findints-exact')
    assert out.returncode == 0, out.stdout + out.stderr
    assert out.stdout.count('enumerate exact: all 1001 quadruples') == 3
    assert ': 0 mismatches' in out.stdout.splitlines()[-1]


def test_enumerate_check_detects_a_wrong_method(fcv):
    # corpus/regressions/findints-*.contacts: the float FINDINTS calls the not-FC quadruple 0 1 2 3 FC
    f = next(p for p in planar_regressions() if p.name.startswith('findints-') and 'corrected' not in p.name)
    out = sympy_check(fcv, f, '--per-object', '10', '--methods', 'exact', '--enumerate-methods', 'exact,findints')
    assert out.returncode == 1, out.stdout
    assert 'MISMATCH %s enumerate findints: (0, 1, 2, 3) listed as FC, sympy says not FC' % f in out.stdout
    assert 'enumerate exact: all 1 quadruples, 0 FC by sympy, 0 lines, 0 mismatches' in out.stdout


def fake_fcv(tmp_path, text):
    """A stand-in for fcv whose `enumerate` writes TEXT to --out, whatever the file."""
    p = tmp_path / 'fake-fcv'
    p.write_text('#!%s\nimport sys\na = sys.argv\nassert a[1] == "enumerate"\n'
                 'open(a[a.index("--out") + 1], "w").write(%r)\n' % (sys.executable, text))
    p.chmod(p.stat().st_mode | stat.S_IXUSR)
    return p


def test_cli_reports_a_corrupted_enumerate_output(tmp_path):
    f = spread_subset(tmp_path, 'circle', 10)
    sympy_fc = sc.Truth(sc.read_contacts(str(f)))
    fc = [q for q in itertools.combinations(range(10), 4) if sympy_fc(q)]
    good = fake_fcv(tmp_path, quad_text(fc))
    out = run(sys.executable, SCRIPT, good, f, '--methods', '', '--per-object', '0', '--enumerate-methods', 'm')
    assert out.returncode == 0, out.stdout + out.stderr
    bad = fake_fcv(tmp_path, quad_text(fc[1:]))
    out = run(sys.executable, SCRIPT, bad, f, '--methods', '', '--per-object', '0', '--enumerate-methods', 'm')
    assert out.returncode == 1, out.stdout
    assert 'MISMATCH %s enumerate m: %s not listed, sympy says FC' % (f, fc[0],) in out.stdout


def test_enumerate_check_refuses_large_and_unsuitable_files(fcv, tmp_path):
    big = ROOT / 'corpus' / '2d' / 'circle.contacts'
    out = sympy_check(fcv, big, '--enumerate-methods', 'exact')
    assert out.returncode == 2 and 'n = 200 > 14' in out.stderr and out.stdout == ''
    out = sympy_check(fcv, spread_subset(tmp_path, 'circle', 16), '--enumerate-methods', 'exact',
                      '--enumerate-max-n', '15')
    assert out.returncode == 2 and 'n = 16 > 15' in out.stderr
    spatial = next(p for p in sorted((ROOT / 'corpus' / 'regressions').glob('*.contacts')) if header(p)['dim'] == '3')
    out = sympy_check(fcv, spatial, '--enumerate-methods', 'exact')
    assert out.returncode == 2 and 'expected a dim 2 file' in out.stderr
    friction = tmp_path / 'mu.contacts'
    friction.write_text(spread_subset(tmp_path, 'circle', 6).read_text().replace('mu 0x0p+0', 'mu 0x1p-2'))
    assert 'mu 0x1p-2' in friction.read_text()
    out = sympy_check(fcv, friction, '--enumerate-methods', 'exact')
    assert out.returncode == 2 and 'frictionless' in out.stderr
    out = sympy_check(fcv, spread_subset(tmp_path, 'circle', 6), '--enumerate-methods', 'exact,')
    assert out.returncode == 2 and 'empty method name' in out.stderr
