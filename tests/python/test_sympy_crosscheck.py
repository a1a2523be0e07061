"""sympy recomputes the exact verdict of 10^4 sampled quadruples straight from the contacts files and matches fcv."""
import sys

from conftest import ROOT, run


def test_sympy_matches_exact_and_quickhull_on_10k_quadruples(fcv):
    files = sorted(str(p) for p in (ROOT / 'corpus' / '2d').glob('*.contacts'))
    out = run(sys.executable, ROOT / 'scripts' / 'sympy_check.py', fcv, *files, '--per-object', '1000')
    print(out.stdout)
    assert out.returncode == 0, out.stdout + out.stderr
    assert '10000 quadruples from 10 files' in out.stdout
    assert ': 0 mismatches' in out.stdout


def test_sympy_check_detects_a_wrong_method(fcv):
    # naive (float, faithful) is wrong on some rectangle quadruples: the checker must notice
    f = str(ROOT / 'corpus' / '2d' / 'rectangle.contacts')
    out = run(sys.executable, ROOT / 'scripts' / 'sympy_check.py', fcv, f, '--per-object', '3000',
              '--methods', 'naive')
    assert out.returncode == 1, out.stdout
    assert 'MISMATCH' in out.stdout
