"""The wheel (scripts/build_wheel.sh, docs/python.md §Wheel): built here from this build, installed into an empty
directory, imported by a Python that sees nothing else of the repository; it decides the corpus with the CLI's
counts, and carries the fcv executable."""
import json
import os
import subprocess
import sys
import zipfile

from conftest import ROOT, run

CHECK = r'''
import json, sys
import fcv, fcv._core
assert fcv.__file__.startswith(sys.argv[1]), fcv.__file__
assert fcv._core.__file__.startswith(sys.argv[1]), fcv._core.__file__
out = {}
for path in sys.argv[2:]:
    dim3 = '/3d/' in path
    r = fcv.compare(path, ['nsc-filter', 'linearized-8'] if dim3 else ['naive', 'findints', 'qd'],
                    sample=150 if dim3 else 4000, seed=2, timing=False)
    out[path] = [r.oracle_fc] + [[m.name, m.fc, m.false_positive, m.false_negative] for m in r.methods]
print(json.dumps(out))
'''


def test_the_wheel_installs_and_matches_the_cli(fcv, tmp_path):
    dist, target = tmp_path / 'dist', tmp_path / 'site'
    r = subprocess.run(['bash', str(ROOT / 'scripts' / 'build_wheel.sh'), str(dist)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr[-3000:]
    wheels = list(dist.glob('fcv-*.whl'))
    assert len(wheels) == 1, wheels
    names = zipfile.ZipFile(wheels[0]).namelist()
    assert any(n.startswith('fcv/_core') and n.endswith('.so') for n in names), names
    assert {'fcv/__init__.py', 'fcv/_api.py', 'fcv/strategies.py', 'fcv/campaign.py', 'fcv/_core.pyi',
            'fcv/py.typed'} <= set(names), names
    assert any(n.endswith('/scripts/fcv') for n in names), names  # the executable, on the environment's PATH
    r = subprocess.run([sys.executable, '-m', 'pip', 'install', '-q', '--no-deps', '--disable-pip-version-check',
                        '--target', str(target), str(wheels[0])], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    files = [str(p) for p in sorted((ROOT / 'corpus' / '2d').glob('*.contacts'))]
    files += [str(ROOT / 'corpus' / '3d' / o) for o in ('tetrahedron.contacts', 'cube.contacts')]
    env = {k: v for k, v in os.environ.items() if k not in ('PYTHONPATH', 'FCV_PYTHONPATH')}
    env['PYTHONPATH'] = str(target)
    r = subprocess.run([sys.executable, '-c', CHECK, str(target)] + files, capture_output=True, text=True,
                       cwd=tmp_path, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    got = json.loads(r.stdout)
    for f in files:
        dim3 = '/3d/' in f
        methods = 'nsc-filter,linearized-8' if dim3 else 'naive,findints,qd'
        c = run(fcv, 'compare', f, '--methods', methods, '--sample', 150 if dim3 else 4000, '--seed', 2, '--json',
                tmp_path / 'c.json', '--no-timing', '--quiet')
        assert c.returncode == 0, c.stderr
        d = json.loads((tmp_path / 'c.json').read_text())
        want = [d['oracle_fc']] + [[m['name'], m['fc'], m['false_positive'], m['false_negative']] for m in d['methods']]
        assert got[f] == want, f
    exe = target / 'bin' / 'fcv'
    assert os.access(exe, os.X_OK) and 'naive' in run(exe, 'methods').stdout
