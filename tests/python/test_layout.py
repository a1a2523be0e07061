"""Architecture rules (docs/architecture.md): every #include of ours points down the house, never up or sideways
(oracle/ sees only model/ and support/; exact/ never sees float/; model/ knows contacts and numbers only); float/
is compiled without contraction except the named FMA variant; no -ffast-math anywhere; the harness names no
method; each source file says in its first line what it is."""
import re

from conftest import ROOT

INCLUDE = re.compile(r'#\s*include\s*"([^"]+)"')

# room -> the rooms it may include (besides itself); the arrows of docs/architecture.md
ALLOWED = {
    'support': set(),
    'model': {'support'},
    'algo': {'model', 'support'},
    'float': {'algo', 'model', 'support'},
    'exact': {'algo', 'model', 'support'},
    'oracle': {'model', 'support'},
    'peers': {'float', 'exact', 'oracle', 'algo', 'model', 'support'},
    'harness': {'peers', 'float', 'exact', 'oracle', 'algo', 'model', 'support'},
    'fuzz': {'harness', 'peers', 'float', 'exact', 'oracle', 'algo', 'model', 'support'},
    'report': {'fuzz', 'harness', 'peers', 'float', 'exact', 'oracle', 'algo', 'model', 'support'},
    'gate': {'report', 'fuzz', 'harness', 'peers', 'float', 'exact', 'oracle', 'algo', 'model', 'support'},
    'cli': {'gate', 'report', 'fuzz', 'harness', 'peers', 'float', 'exact', 'oracle', 'algo', 'model', 'support'},
    'python': {'gate', 'report', 'fuzz', 'harness', 'peers', 'float', 'exact', 'oracle', 'algo', 'model', 'support'},
}


def includes(folder):
    for p in sorted((ROOT / folder).rglob('*')):
        if p.suffix in ('.cpp', '.hpp', '.inc', '.h'):
            for inc in INCLUDE.findall(p.read_text()):
                yield p.relative_to(ROOT).as_posix(), inc


def test_every_room_is_listed():
    rooms = {p.name for p in ROOT.iterdir() if p.is_dir() and any(p.glob('*.cpp')) or p.name in ALLOWED}
    code_rooms = {r for r in rooms if r not in ('tests', 'bench', 'build', 'build-fuzz', 'corpus', 'scripts', 'docs')}
    assert code_rooms <= set(ALLOWED), code_rooms - set(ALLOWED)


def upward(room, incs):
    """The includes of `room` (pairs file, include) that point to a room it may not see."""
    bad = []
    for f, inc in incs:
        target = inc.split('/', 1)[0]
        if '/' in inc and target in ALLOWED and target != room and target not in ALLOWED[room]:
            bad.append((f, inc))
    return bad


def test_includes_point_down_the_house():
    bad = [b for room in ALLOWED for b in upward(room, includes(room))]
    assert not bad, bad
    assert sum(1 for _ in includes('harness')) > 10 and sum(1 for _ in includes('float')) > 10


def test_the_rule_catches_an_upward_include():
    # the same rule on includes the house forbids
    assert upward('float', [('float/x.cpp', 'harness/compare.hpp')])
    assert upward('exact', [('exact/x.cpp', 'float/nsc_filter.hpp')])
    assert upward('oracle', [('oracle/x.cpp', 'exact/planar_fc_memo.hpp'), ('oracle/y.cpp', 'algo/angle.hpp')])
    assert upward('harness', [('harness/x.cpp', 'report/report.hpp')])
    assert upward('model', [('model/x.hpp', 'algo/box_search.hpp')])
    assert not upward('peers', [('peers/x.cpp', 'exact/facet_rule_exactly.hpp')])


def test_harness_names_no_method():
    # the harness chooses methods by what their descriptors offer, never by name (the registry lists them)
    for p in sorted((ROOT / 'harness').glob('*.cpp')):
        if p.name in ('registry.cpp', 'oracle_check.cpp'):
            continue  # the one list; the kernel checker pairs named exact paths by design
        text = p.read_text()
        for name in ('"complete"', '"naive"', '"findints"', '"nsc-filter', '"linearized'):
            assert name not in text, (p.name, name)


def test_compile_flags():
    cm = (ROOT / 'CMakeLists.txt').read_text()
    assert '-ffp-contract=off' in cm
    code = [l.split('#', 1)[0] for l in cm.splitlines()]
    assert not [l for l in code if '-ffast-math' in l or '-Ofast' in l]
    assert re.search(r'float/naive_fma\.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=fast;-mfma"', cm)


def test_every_source_file_says_what_it_implements():
    for folder in ALLOWED:
        for p in sorted((ROOT / folder).glob('*.hpp')) + sorted((ROOT / folder).glob('*.cpp')):
            head = p.read_text().splitlines()[0]
            assert head.startswith('// %s/%s' % (folder, p.name)), (p, head)


def function_lengths(path):
    """(name, lines) of every function defined at the top level of a namespace in a C++ file: a line at column 0
    that opens a body ('{' at its end, not a namespace, struct, class, enum or initializer), to its closing '}' at
    column 0."""
    lines = path.read_text().splitlines()
    out, i = [], 0
    while i < len(lines):
        l = lines[i]
        starts = l and not l[0].isspace() and l.rstrip().endswith('{') and not l.startswith(
            ('namespace', 'struct', 'class', 'enum', 'union', '//', '#', 'extern', 'template')) and '(' in ''.join(lines[max(0, i - 3):i + 1])
        if starts and '=' not in l.split('(')[0]:
            j = i + 1
            while j < len(lines) and not lines[j].startswith('}'):
                j += 1
            out.append((l.strip()[:60], j - i + 1))
            i = j
        i += 1
    return out


def test_no_long_functions_above_the_methods():
    long = []
    for folder in ('harness', 'report', 'cli', 'fuzz', 'gate'):
        for p in sorted((ROOT / folder).glob('*.cpp')):
            long += [(p.name, n, k) for n, k in function_lengths(p) if k > 80]
    assert not long, long


def test_the_length_rule_sees_functions(tmp_path):
    f = tmp_path / 'x.cpp'
    f.write_text('namespace a {\nint f(int x) {\n' + '  x++;\n' * 90 + '  return x;\n}\n}  // namespace a\n')
    assert function_lengths(f) == [('int f(int x) {', 93)]
