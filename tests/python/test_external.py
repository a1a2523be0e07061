"""External methods (docs/external-methods.md) and the gate (docs/gate.md), through the fcv binary: plugins and
subprocess clients in `fcv compare`, `fuzz`, `shrink` and `classify`; every malformed plugin, command, declaration,
config and answer gives one clear `fcv: ` line and exit 2 (or 1 for a predicate failing mid-run, its batch named);
the per-grasp verdicts file and its reader; `fcv gate` with thresholds, baselines, JUnit, GitHub annotations and
pictures; the shipped examples (the GitHub workflow's and the GitLab job's gate steps, the C++ ctest gate through
find_package(fcv)), one of them shown failing when its predicate is made worse by one line."""
import json
import os
import shutil
import struct
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import yaml

from conftest import ROOT, run

sys.path.insert(0, str(ROOT / 'scripts'))
import fcv_verdicts  # noqa: E402

VENV_BIN = Path(sys.executable).parent
HEXAGON = ROOT / 'corpus' / '2d' / 'hexagon.contacts'
CUBE = ROOT / 'corpus' / '3d' / 'cube.contacts'
PY_PREDICATE = ROOT / 'examples' / 'python-gate' / 'predicate.py'


def env_with_venv(**extra):
    e = dict(os.environ)
    e['PATH'] = str(VENV_BIN) + os.pathsep + e.get('PATH', '')
    e.pop('GITHUB_ACTIONS', None)
    e.pop('FCV_EXAMPLE_WORSE', None)
    e.update(extra)
    return e


def compare_doc(fcv, *args, env=None):
    """`fcv compare ARGS --json F`: the JSON document."""
    import tempfile
    with tempfile.TemporaryDirectory() as d:
        f = Path(d) / 'c.json'
        r = run(fcv, 'compare', *args, '--json', f, '--quiet', env=env)
        assert r.returncode == 0, r.stderr
        return json.loads(f.read_text())


def fcv_lines(stderr):
    return [l for l in stderr.splitlines() if l.startswith('fcv: ')]


def compile_plugin(tmp, name, body):
    src = tmp / (name + '.c')
    src.write_text('#include "fcv/predicate.h"\n#include <stdint.h>\n' + textwrap.dedent(body))
    out = tmp / ('lib' + name + '.so')
    subprocess.run(['gcc', '-O1', '-shared', '-fPIC', '-I', str(ROOT / 'include'), str(src), '-o', str(out)],
                   check=True)
    return out


# a plugin that accepts everything (a valid skeleton the faulty ones start from)
OK_PLUGIN = '''
uint32_t fcv_predicate_abi(void) { return FCV_PREDICATE_ABI_VERSION; }
int fcv_decide_planar(const fcv_contact_set* s, uint64_t n, const uint32_t* q, uint8_t* v) {
  for (uint64_t i = 0; i < n; ++i) v[i] = FCV_FC;
  return 0;
}
'''


@pytest.fixture(scope='session')
def plugins(tmp_path_factory):
    tmp = tmp_path_factory.mktemp('plugins')
    p = {}
    p['ok'] = compile_plugin(tmp, 'ok', OK_PLUGIN)
    p['noabi'] = compile_plugin(tmp, 'noabi', OK_PLUGIN.replace('fcv_predicate_abi', 'other_name'))
    p['badabi'] = compile_plugin(tmp, 'badabi', OK_PLUGIN.replace('return FCV_PREDICATE_ABI_VERSION', 'return 7'))
    p['nodecide'] = compile_plugin(tmp, 'nodecide', OK_PLUGIN.replace('fcv_decide_planar', 'decide_other'))
    p['initfail'] = compile_plugin(tmp, 'initfail', OK_PLUGIN + '''
int fcv_init(const char* arg) { return 3; }
const char* fcv_last_error(void) { return "licence file missing"; }
''')
    p['decidefail'] = compile_plugin(tmp, 'decidefail', OK_PLUGIN.replace('return 0;', 'return q[0] == 0 ? 5 : 0;'))
    p['badbyte'] = compile_plugin(tmp, 'badbyte', OK_PLUGIN.replace('v[i] = FCV_FC;', 'v[i] = i == 17 ? 7 : FCV_FC;'))
    p['textbook'] = tmp / 'libtextbook.so'
    p['worse'] = tmp / 'libtextbook-worse.so'
    for out, flags in ((p['textbook'], []), (p['worse'], ['-DFCV_EXAMPLE_WORSE'])):
        subprocess.run(['g++', '-O2', '-shared', '-fPIC', '-ffp-contract=off', '-I', str(ROOT / 'include')] + flags +
                       [str(ROOT / 'examples' / 'cpp-gate' / 'predicate.cpp'), '-o', str(out)], check=True)
    p['text'] = tmp / 'notalib.so'
    p['text'].write_text('not a shared library\n')
    return p


@pytest.fixture(scope='session')
def build_dir(fcv):
    return Path(fcv).parent


# --- subprocess clients that misbehave (raw protocol, no client library) -------------------------------------
CLIENT_HEAD = '''
import struct, sys, time
out = sys.stdout.buffer
inp = sys.stdin.buffer
def read(n):
    b = inp.read(n)
    if len(b) < n: sys.exit(0)
    return b
def hello(version=1):
    out.write(b'FCVH' + struct.pack('<IIII', version, 1, 0, 0)); out.flush()
def answer_set():
    tag = read(4); dim, _, n = struct.unpack('<IIQ', read(16)); read(8); read(n * 2 * dim * 8)
    out.write(b'FCVA' + struct.pack('<QQ', n, 0)); out.flush()
def read_batch():
    tag = read(4)
    if tag == b'FCVE': sys.exit(0)
    if tag == b'FCVS':
        dim, _, n = struct.unpack('<IIQ', read(16)); read(8); read(n * 2 * dim * 8)
        out.write(b'FCVA' + struct.pack('<QQ', n, 0)); out.flush()
        tag = read(4)
    b, c = struct.unpack('<QQ', read(16)); read(16 * c)
    return b, c
'''

CLIENTS = {
    'garbage': 'print("hello, I am not an fcv client")\nsys.stdout.flush()\ntime.sleep(5)\n',
    'version': 'hello(2)\ntime.sleep(5)\n',
    'crash': 'hello()\nanswer_set()\nread_batch()\nsys.exit(3)\n',
    'hang': 'hello()\nanswer_set()\nread_batch()\ntime.sleep(60)\n',
    'echo': 'hello()\nanswer_set()\nb, c = read_batch()\nout.write(b"FCVR" + struct.pack("<QQ", b + 5, c) + bytes(c)); out.flush()\ntime.sleep(5)\n',
    'fcvx': 'hello()\nanswer_set()\nread_batch()\nm = b"model file not found"\nout.write(b"FCVX" + struct.pack("<I", len(m)) + m); out.flush()\nsys.exit(1)\n',
    'badbyte': 'hello()\nanswer_set()\nb, c = read_batch()\nout.write(b"FCVR" + struct.pack("<QQ", b, c) + bytes([9]) * c); out.flush()\ntime.sleep(5)\n',
}


@pytest.fixture(scope='session')
def clients(tmp_path_factory):
    tmp = tmp_path_factory.mktemp('clients')
    out = {}
    for name, body in CLIENTS.items():
        f = tmp / (name + '.py')
        f.write_text(CLIENT_HEAD + body)
        out[name] = '%s %s' % (sys.executable, f)
    return out


# --- external methods in compare ---------------------------------------------------------------------------------
def test_the_three_paths_give_the_same_verdicts_and_the_reader_reads_them(fcv, plugins, build_dir, tmp_path):
    """The example predicate as a plugin, as the Python numpy client and the same test as the C++ client give the
    same verdict on every sampled quadruple; the verdicts file's columns match the compare JSON's counts."""
    out, js = tmp_path / 'v.bin', tmp_path / 'c.json'
    r = run(fcv, 'compare', HEXAGON, '--methods', 'naive', '--method', 'plugin:tb-plugin=%s' % plugins['textbook'],
            '--method', 'cmd:tb-py=%s %s' % (sys.executable, PY_PREDICATE),
            '--method', 'cmd:tb-cxx=%s' % (build_dir / 'fcv_external_client'),
            '--sample', '30000', '--verdicts', out, '--json', js, '--quiet')
    assert r.returncode == 0, r.stderr
    v = fcv_verdicts.read(out)
    assert v.names == ['exact', 'naive', 'tb-plugin', 'tb-py', 'tb-cxx']
    assert v.quads.shape == (30000, 4)
    assert (v.verdicts['tb-plugin'] == v.verdicts['tb-py']).all()
    assert (v.verdicts['tb-plugin'] == v.verdicts['tb-cxx']).all()
    doc = json.loads(js.read_text())
    for m in doc['methods']:
        assert int((v.verdicts[m['name']] == 1).sum()) == m['fc']
    assert int((v.verdicts['exact'] == 1).sum()) == doc['oracle_fc']
    ext = {m['name']: m for m in doc['methods']}['tb-py']
    # boundary grasps judged apart: the FC answers on them are boundary faults (convention not-fc), not FPs
    assert ext['boundary']['grasps'] > 0
    assert ext['boundary']['faults'] == ext['boundary']['fc']
    assert set(ext['attribution']['false_positive']) == {'input', 'rest'}
    assert ext['float_wrench_reference']['fc'] >= 0  # it reported its wrenches


def test_boundary_convention_changes_what_is_a_fault(fcv, plugins):
    counts = {}
    for conv in ('not-fc', 'fc', 'either'):
        doc = compare_doc(fcv, HEXAGON, '--method', 'plugin:tb=%s' % plugins['textbook'], '--declare',
                          'tb:boundary=%s' % conv, '--sample', '20000')
        b = doc['methods'][0]['boundary']
        counts[conv] = b
    g = counts['fc']['grasps']
    assert g == counts['not-fc']['grasps'] == counts['either']['grasps'] > 0
    assert counts['not-fc']['faults'] == counts['not-fc']['fc']
    assert counts['fc']['faults'] == g - counts['fc']['fc']
    assert counts['either']['faults'] == 0


def test_external_methods_in_fuzz_shrink_and_classify(fcv, plugins, tmp_path):
    r = run(fcv, 'fuzz', '--count', '16', '--methods', 'naive', '--method', 'plugin:tb=%s' % plugins['worse'],
            '--quiet', '--no-timing', '--json', tmp_path / 'f.json')
    assert r.returncode == 0, r.stderr
    doc = json.loads((tmp_path / 'f.json').read_text())
    tb = [m for c in doc['classes'] for m in c['methods'] if m['name'] == 'tb']
    assert tb and all('boundary_faults' in m for m in tb)
    assert sum(m['faults'] + m['boundary_faults'] for m in tb) > 0
    # a reproducer of the worse plugin, shrunk through the plugin path
    rep = next(m['reproducers'][0] for c in doc['classes'] for m in c['methods'] if m['name'] == 'tb' and m['reproducers'])
    lines = ['fcv-contacts 1', 'object r', 'dim 2', 'mu 0', 'count 4'] + [' '.join(c) for c in rep['contacts']]
    f = tmp_path / 'r.contacts'
    f.write_text('\n'.join(lines) + '\n')
    s = run(fcv, 'shrink', f, '--method', 'plugin:tb=%s' % plugins['worse'], '--out', tmp_path / 'reg')
    assert s.returncode == 0, s.stderr
    assert list((tmp_path / 'reg').glob('*.contacts'))
    q = tmp_path / 'q.txt'
    q.write_text('0 1 2 3\n')
    c = run(fcv, 'classify', f, '--method', 'plugin:tb=%s' % plugins['worse'], '--quads', q)
    assert c.returncode == 0 and c.stdout.strip() in ('0 1 2 3 0', '0 1 2 3 1')


# --- one clear line per mistake ----------------------------------------------------------------------------------
def plugin_case(key, code, *needles):
    return ('plugin', key, code, needles)


ERROR_CASES = [
    # plugins
    ('plugin', 'missing', 2, ("method 'x'", 'does not exist')),
    ('plugin', 'text', 2, ("method 'x'", 'cannot load plugin')),
    ('plugin', 'noabi', 2, ("method 'x'", 'no fcv_predicate_abi')),
    ('plugin', 'badabi', 2, ("method 'x'", 'ABI version 7')),
    ('plugin', 'nodecide', 2, ("method 'x'", 'neither planar nor spatial')),
    ('plugin', 'initfail', 2, ("method 'x'", 'fcv_init returned 3: licence file missing')),
    ('plugin', 'decidefail', 1, ("method 'x'", 'batch 0', 'decide returned 5')),
    ('plugin', 'badbyte', 1, ("method 'x'", 'batch 0', 'verdict byte 7')),
    # commands
    ('cmd', 'notfound', 2, ("method 'x'", 'cannot start')),
    ('cmd', 'garbage', 2, ("method 'x'", 'no hello', "got 'hell'")),
    ('cmd', 'version', 2, ("method 'x'", 'protocol version 2')),
    ('cmd', 'crash', 1, ("method 'x'", 'batch 0', 'exited with status 3')),
    ('cmd', 'hang', 1, ("method 'x'", 'batch 0', 'no answer within 2 s')),
    ('cmd', 'echo', 1, ("method 'x'", 'batch 0', 'FCVR echoes batch 5')),
    ('cmd', 'fcvx', 1, ("method 'x'", 'batch 0', 'model file not found')),
    ('cmd', 'badbyte', 1, ("method 'x'", 'batch 0', 'verdict byte 9')),
]


@pytest.mark.parametrize('kind,key,code,needles', ERROR_CASES, ids=['%s-%s' % (c[0], c[1]) for c in ERROR_CASES])
def test_a_faulty_external_method_is_one_clear_error(fcv, plugins, clients, kind, key, code, needles):
    if kind == 'plugin':
        spec = 'plugin:x=%s' % (plugins[key] if key in plugins else '/nonexistent/libx.so')
    else:
        spec = 'cmd:x=%s' % (clients[key] if key in clients else 'no-such-program-fcv')
    r = run(fcv, 'compare', HEXAGON, '--method', spec, '--sample', '5000', '--quiet', '--timeout', '2', timeout=60)
    assert r.returncode == code, (r.returncode, r.stderr)
    lines = fcv_lines(r.stderr)
    assert len(lines) == 1, r.stderr
    for n in needles:
        assert n in lines[0], lines[0]
    assert 'Traceback' not in r.stderr


@pytest.mark.parametrize('args,needle', [
    (['--method', 'x'], 'expected plugin:NAME=PATH or cmd:NAME=COMMAND'),
    (['--method', 'dll:x=y'], "unknown kind 'dll'"),
    (['--method', 'plugin:b@d=y'], "the name 'b@d'"),
    (['--method', 'plugin:naive=%s' % HEXAGON], "'naive': the name is taken"),
    (['--method', 'cmd:x=true', '--declare', 'x:colour=red'], "unknown key 'colour'"),
    (['--method', 'cmd:x=true', '--declare', 'y:contract=necessary'], "no --method declares 'y'"),
    (['--method', 'cmd:x=true', '--declare', 'x:contract=always'], "contract 'always'"),
    (['--method', "cmd:x='unterminated"], 'unterminated'),
], ids=['spec', 'kind', 'name', 'taken', 'key', 'undeclared', 'contract', 'quote'])
def test_a_bad_declaration_is_one_clear_error(fcv, args, needle):
    r = run(fcv, 'compare', HEXAGON, '--sample', '100', '--quiet', *args)
    assert r.returncode == 2, r.stderr
    lines = fcv_lines(r.stderr)
    assert len(lines) == 1 and needle in lines[0], r.stderr


# --- the gate ------------------------------------------------------------------------------------------------------
def small_config(plugin, **over):
    c = {
        'name': 'small',
        'method': [{'name': 'tb', 'plugin': str(plugin)}],
        'corpus': {'embedded': ['2d'], 'objects': ['hexagon', 'star'], 'sample': 3000},
        'fuzz': {'classes': ['parallel-sides'], 'count': 16},
        'thresholds': {'fault_ratio': 0.01, 'boundary_faults': 100},
    }
    c.update(over)
    return c


@pytest.mark.parametrize('text,suffix,needle', [
    ('name = "x"\n[[method]\nname = "y"\n', '.toml', ':2:'),
    ('name = "x"\ncolour = 3\n[[method]]\nname = "m"\nbuiltin = "naive"\n', '.toml', ':2: colour: unknown key'),
    ('name = "x"\n', '.toml', 'at least one method'),
    ('[[method]]\nname = "nope"\nbuiltin = "nope"\n', '.toml', "no such built-in method"),
    ('[[method]]\nname = "m"\nplugin = "x.so"\ncontract = "mostly"\n', '.toml', ":4: method.0.contract: method 'm': contract 'mostly'"),
    ('[[method]]\nname = "m"\nplugin = "${FCV_TEST_UNSET_VARIABLE}"\n', '.toml', 'FCV_TEST_UNSET_VARIABLE is not set'),
    ('{"method": [{"name": "naive", "builtin": "naive"}],\n "fuzz": {"count": -1}}', '.json', 'fuzz.count: must be a whole number'),
    ('{"method": [{"name": "naive", "builtin": "naive"}],\n "corpus": {"sample": }}', '.json', ':2: JSON'),
    ('[[method]]\nname = "naive"\nbuiltin = "naive"\n[fuzz]\nclasses = ["no-such-class"]\n', '.toml', ":5: fuzz.classes.0: no class 'no-such-class'"),
    ('[[method]]\nname = "naive"\nbuiltin = "naive"\n[corpus]\nobjects = ["teapot"]\n', '.toml', "no object 'teapot'"),
    ('[[method]]\nname = "naive"\nbuiltin = "naive"\n[thresholds]\nfault_ratio = 2\n', '.toml', 'thresholds.fault_ratio: is a ratio'),
], ids=['toml-syntax', 'unknown-key', 'no-method', 'builtin', 'contract', 'env', 'json-type', 'json-syntax',
        'fuzz-class', 'object', 'ratio'])
def test_a_bad_gate_config_is_one_clear_error(fcv, tmp_path, text, suffix, needle):
    f = tmp_path / ('gate' + suffix)
    f.write_text(text)
    env = env_with_venv()
    env.pop('FCV_TEST_UNSET_VARIABLE', None)
    r = run(fcv, 'gate', f, '--quiet', env=env)
    assert r.returncode == 2, (r.stdout, r.stderr)
    lines = fcv_lines(r.stderr)
    assert len(lines) == 1 and needle in lines[0], r.stderr
    assert lines[0].startswith('fcv: %s:' % f) or 'method' in lines[0]


def test_gate_thresholds_junit_json_annotations_and_baseline(fcv, plugins, tmp_path):
    cfg = tmp_path / 'gate.json'
    cfg.write_text(json.dumps(small_config(plugins['textbook'])))
    junit, js = tmp_path / 'j.xml', tmp_path / 'g.json'
    r = run(fcv, 'gate', cfg, '--junit', junit, '--json', js, '--quiet', '--no-timing', env=env_with_venv())
    assert r.returncode == 0, r.stdout + r.stderr
    suites = ET.parse(junit).getroot()
    cases = suites.findall('.//testcase')
    assert len(cases) == 3 and int(suites.get('failures')) == 0
    assert {c.get('classname') for c in cases} == {'fcv.corpus.2d/hexagon', 'fcv.corpus.2d/star',
                                                   'fcv.fuzz.2d/parallel-sides'}
    doc = json.loads(js.read_text())
    assert doc['status'] == 'pass' and len(doc['cases']) == 3
    # same input, same bytes
    r2 = run(fcv, 'gate', cfg, '--json', tmp_path / 'g2.json', '--quiet', '--no-timing', env=env_with_venv())
    assert (tmp_path / 'g2.json').read_bytes() == js.read_bytes()
    # the baseline of the good plugin; the worse one is a regression against it, named with a reproducer
    base = tmp_path / 'baseline.json'
    r = run(fcv, 'gate', cfg, '--baseline', base, '--update-baseline', '--quiet', env=env_with_venv())
    assert r.returncode == 0 and base.exists(), r.stderr
    r = run(fcv, 'gate', cfg, '--baseline', base, '--quiet', env=env_with_venv())
    assert r.returncode == 0, r.stdout
    worse = tmp_path / 'worse.json'
    worse.write_text(json.dumps(small_config(plugins['worse'])))
    r = run(fcv, 'gate', worse, '--baseline', base, '--junit', tmp_path / 'w.xml', '--github', '--quiet',
            env=env_with_venv())
    assert r.returncode == 1, r.stdout
    assert 'baseline' in r.stdout and '::error file=' in r.stdout
    fails = ET.parse(tmp_path / 'w.xml').getroot().findall('.//failure')
    assert fails and all(f.get('type') == 'regression' for f in fails)
    assert 'reproducer' in fails[0].text and 'fcv shrink' in fails[0].text
    repro = [l.split(': ', 1)[1] for l in fails[0].text.splitlines() if l.startswith('reproducer (')]
    assert repro and Path(repro[0]).exists()
    # a broken baseline file: exit 2
    (tmp_path / 'bad.json').write_text('{"x": 1}')
    r = run(fcv, 'gate', cfg, '--baseline', tmp_path / 'bad.json', '--quiet', env=env_with_venv())
    assert r.returncode == 2 and 'not a gate baseline' in r.stderr


def test_gate_pictures(fcv, plugins, tmp_path):
    cfg = tmp_path / 'gate.json'
    cfg.write_text(json.dumps(small_config(plugins['worse'], thresholds={})))
    r = run(fcv, 'gate', cfg, '--plots', tmp_path / 'plots', '--quiet', env=env_with_venv())
    assert r.returncode == 0, r.stderr
    files = {p.name for p in (tmp_path / 'plots').iterdir()}
    assert 'report.html' in files and 'fuzz-classes.png' in files
    assert any(f.startswith('failure-map-2d-hexagon-tb') for f in files), files
    for f in (tmp_path / 'plots').glob('*.png'):
        assert f.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'


# --- the shipped examples ----------------------------------------------------------------------------------------
def workflow_gate_step():
    wf = yaml.safe_load((ROOT / 'examples' / 'python-gate' / 'github-workflow.yml').read_text())
    steps = wf['jobs']['fcv-gate']['steps']
    step = next(s for s in steps if s.get('name') == 'fcv gate')
    return ROOT / step['working-directory'].replace('examples/', 'examples/', 1), step['run']


def test_github_workflow_gate_step_passes(fcv, tmp_path):
    """The workflow's gate step, as GitHub runs it (bash in its working directory, fcv and the venv's python on
    PATH); GITHUB_ACTIONS=true turns the annotations on (none: it passes)."""
    wd, cmd = workflow_gate_step()
    work = tmp_path / 'python-gate'
    shutil.copytree(wd, work)
    env = env_with_venv(GITHUB_ACTIONS='true', FCV_CLIENT_DIR=str(ROOT / 'clients' / 'python'))
    env['PATH'] = str(Path(fcv).parent) + os.pathsep + env['PATH']
    r = subprocess.run(['bash', '-e', '-c', cmd], cwd=work, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert '::error' not in r.stdout
    suites = ET.parse(work / 'fcv-junit.xml').getroot()
    assert int(suites.get('tests')) == 8 and int(suites.get('failures')) == 0


def test_gitlab_job_fails_when_the_predicate_gets_worse_by_one_line(fcv, tmp_path):
    """The GitLab job's script with FCV_EXAMPLE_WORSE=1 (the one-line change in predicate.py: >= for >): exit 1, a
    JUnit failure naming the object and carrying the reproducer, which fcv compare confirms."""
    job = yaml.safe_load((ROOT / 'examples' / 'python-gate' / 'gitlab-ci.yml').read_text())['fcv-gate']
    work = tmp_path / 'repo'
    (work / 'examples').mkdir(parents=True)
    shutil.copytree(ROOT / 'examples' / 'python-gate', work / 'examples' / 'python-gate')
    env = env_with_venv(FCV_EXAMPLE_WORSE='1', FCV_CLIENT_DIR=str(ROOT / 'clients' / 'python'))
    env['PATH'] = str(Path(fcv).parent) + os.pathsep + env['PATH']
    r = subprocess.run(['bash', '-e', '-c', '\n'.join(job['script'])], cwd=work, env=env, capture_output=True,
                       text=True)
    assert r.returncode == 1, r.stdout + r.stderr
    junit = work / job['artifacts']['reports']['junit']
    failures = ET.parse(junit).getroot().findall('.//testcase/failure/..')
    names = {c.get('classname') for c in failures}
    assert 'fcv.corpus.2d/hexagon' in names, names
    hexa = next(c for c in failures if c.get('classname') == 'fcv.corpus.2d/hexagon').find('failure')
    assert 'boundary faults' in hexa.get('message') or 'fault ratio' in hexa.get('message')
    repro = [l.split(': ', 1)[1] for l in hexa.text.splitlines() if l.startswith('reproducer (')]
    path = work / 'examples' / 'python-gate' / repro[0]
    assert path.exists()
    doc = compare_doc(fcv, path, '--method', 'cmd:w=%s %s' % (sys.executable, PY_PREDICATE), env=env)
    m = doc['methods'][0]
    assert m['false_positive'] + m['false_negative'] + m['boundary']['faults'] == 1


def test_cpp_ctest_gate_through_find_package(fcv, build_dir, tmp_path):
    """cmake --install of fcv, then examples/cpp-gate configured with find_package(fcv) and run by ctest."""
    prefix = tmp_path / 'prefix'
    subprocess.run(['cmake', '--install', str(build_dir), '--prefix', str(prefix)], check=True, capture_output=True)
    assert (prefix / 'include' / 'fcv' / 'predicate.h').exists()
    b = tmp_path / 'b'
    r = subprocess.run(['cmake', '-S', str(ROOT / 'examples' / 'cpp-gate'), '-B', str(b), '-G', 'Ninja',
                        '-DCMAKE_PREFIX_PATH=%s' % prefix], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    subprocess.run(['cmake', '--build', str(b)], check=True, capture_output=True)
    r = subprocess.run(['ctest', '--output-on-failure'], cwd=b, capture_output=True, text=True, env=env_with_venv())
    assert r.returncode == 0, r.stdout + r.stderr
    suites = ET.parse(b / 'textbook-gate-junit.xml').getroot()
    assert int(suites.get('tests')) == 8 and int(suites.get('failures')) == 0


def test_import_through_fcv(fcv, tmp_path):
    csv = tmp_path / 'pts.csv'
    csv.write_text('px,py,nx,ny\n1,0,-1,0\n-1,0,1,0\n0,1,0,-1\n0,-1,0,1\n0.5,1,0,-1\n')
    out = tmp_path / 'pts.contacts'
    r = run(fcv, 'import', csv, '--out', out)
    assert r.returncode == 0, r.stderr
    c = run(fcv, 'compare', out, '--methods', 'naive', '--quiet')
    assert c.returncode == 0, c.stderr
    r = run(fcv, 'import', tmp_path / 'missing.csv', '--out', out)
    assert r.returncode == 2 and len(fcv_lines(r.stderr)) == 1
