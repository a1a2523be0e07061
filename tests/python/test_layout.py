"""Architecture rules (DESIGN.md §1): oracle/ never includes float/ or exact/; exact/ never includes float/;
float/ is compiled without contraction except the named FMA variant; no -ffast-math anywhere."""
import re

from conftest import ROOT

INCLUDE = re.compile(r'#\s*include\s*"([^"]+)"')


def includes(folder):
    for p in sorted((ROOT / folder).glob('*')):
        if p.suffix in ('.cpp', '.hpp', '.inc'):
            for inc in INCLUDE.findall(p.read_text()):
                yield p.name, inc


def test_oracle_is_independent():
    bad = [(f, i) for f, i in includes('oracle') if i.startswith(('float/', 'exact/', 'harness/'))]
    assert not bad, bad


def test_exact_never_uses_float():
    bad = [(f, i) for f, i in includes('exact') if i.startswith(('float/', 'harness/'))]
    assert not bad, bad


def test_float_depends_on_model_only():
    bad = [(f, i) for f, i in includes('float') if i.startswith(('exact/', 'oracle/', 'harness/'))]
    assert not bad, bad


def test_compile_flags():
    cm = (ROOT / 'CMakeLists.txt').read_text()
    assert '-ffp-contract=off' in cm
    code = [l.split('#', 1)[0] for l in cm.splitlines()]
    assert not [l for l in code if '-ffast-math' in l or '-Ofast' in l]
    assert re.search(r'float/naive_fma\.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-mfma"', cm)


def test_every_method_file_says_what_it_implements():
    for folder in ('float', 'exact', 'oracle'):
        for p in sorted((ROOT / folder).glob('*.hpp')) + sorted((ROOT / folder).glob('*.cpp')):
            head = p.read_text().splitlines()[0]
            assert head.startswith('// %s/%s' % (folder, p.name)), (p, head)
