"""Shards of a gate (docs/gate.md §Shards): `fcv gate CONFIG --shard K/N --partial P` for every K, then
`fcv gate CONFIG --merge P…` gives the unsharded gate's JSON, JUnit and reproducer files byte for byte
(--no-timing), for 2 and 5 shards in any order, with a built-in and an external (subprocess) method, an
all-quadruple planar object cut into the shards (the kernel checker on each) beside a sampled spatial one (shard 0's)
and fuzzing; bad partials are one line, exit 2."""
import json
import random
import sys

from conftest import ROOT, run

PREDICATE = ROOT / 'examples' / 'python-gate' / 'predicate.py'


def small_object(tmp_path):
    # every fourth contact of the hexagon: 50 contacts, all C(50, 4) = 230300 quadruples, faults of both methods
    lines = (ROOT / 'corpus' / '2d' / 'hexagon.contacts').read_text().splitlines()
    at = next(i for i, l in enumerate(lines) if l.startswith('count '))
    head = [l.replace('object hexagon', 'object hexagon-50') for l in lines[:at]] + ['count 50']
    f = tmp_path / 'hexagon-50.contacts'
    f.write_text('\n'.join(head + lines[at + 1:][::4]) + '\n')
    return f


def config(tmp_path):
    obj = small_object(tmp_path)
    c = tmp_path / 'gate.toml'
    c.write_text('''name = "shards"
[[method]]
name = "naive"
builtin = "naive"
[[method]]
name = "mine"
cmd = "%s %s"
[[method]]
name = "nsc-filter"
builtin = "nsc-filter"
[corpus]
embedded = ["3d"]
objects = ["tetrahedron", "hexagon-50"]
files = ["%s"]
sample = 0
sample_3d = 40
[fuzz]
count = 2
classes = ["nudged-exact"]
[thresholds]
fault_ratio = 0.001
''' % (sys.executable, PREDICATE, obj))
    return c


def outputs(d):
    # every file of the run's output directory, its own path replaced (the reproducers' paths name it)
    files = {p.relative_to(d).as_posix(): p.read_bytes().replace(str(d).encode(), b'OUT')
             for p in sorted(d.rglob('*')) if p.is_file()}
    assert 'gate.json' in files and 'junit.xml' in files
    return files


def test_merged_gate_shards_are_the_unsharded_gate(fcv, tmp_path):
    c = config(tmp_path)
    whole = tmp_path / 'whole'
    whole.mkdir()
    r = run(fcv, 'gate', c, '--json', whole / 'gate.json', '--junit', whole / 'junit.xml', '--no-timing', '--quiet')
    assert r.returncode == 1, r.stderr  # the bound 0.001 fails cases: reproducers to compare
    want = outputs(whole)
    doc = json.loads(want['gate.json'])
    objects = {k['object'] for k in doc['cases']}
    assert {'3d/tetrahedron', 'file/hexagon-50', '2d/nudged-exact'} <= objects, objects
    assert {k['method'] for k in doc['cases']} == {'naive', 'mine', 'nsc-filter'}
    assert any(k['reproducers'] for k in doc['cases']) and any('reproducers/' in f for f in want)
    assert all(k['queries'] == 230300 for k in doc['cases'] if k['object'] == 'file/hexagon-50')
    for n in (2, 5):
        parts = []
        for k in range(n):
            p = tmp_path / ('part-%d-of-%d.json' % (k, n))
            r = run(fcv, 'gate', c, '--shard', '%d/%d' % (k, n), '--partial', p, '--quiet')
            assert r.returncode == 0, r.stderr
            parts.append(str(p))
        random.Random(n).shuffle(parts)
        out = tmp_path / ('merged-%d' % n)
        out.mkdir()
        r = run(fcv, 'gate', c, '--merge', *parts, '--json', out / 'gate.json', '--junit', out / 'junit.xml',
                '--no-timing', '--quiet')
        assert r.returncode == 1, r.stderr
        assert outputs(out) == want, n


def test_bad_gate_partials_are_one_line(fcv, tmp_path):
    c = config(tmp_path)
    c.write_text(c.read_text().replace('objects = ["tetrahedron", "hexagon-50"]', 'objects = ["hexagon-50"]'))
    parts = []
    for k in range(2):
        p = tmp_path / ('p%d.json' % k)
        assert run(fcv, 'gate', c, '--shard', '%d/2' % k, '--partial', p, '--quiet').returncode == 0
        parts.append(str(p))

    def refused(*args, says):
        r = run(fcv, 'gate', c, *args, '--quiet')
        assert r.returncode == 2, (args, r.stdout, r.stderr)
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith('fcv: ') and says in lines[0], r.stderr

    refused('--merge', parts[0], says='shard 1/2 is missing')
    refused('--merge', parts[0], parts[0], says='is also in')
    refused('--shard', '0/2', says='go together')
    refused('--shard', '0/2', '--partial', tmp_path / 'x.json', '--junit', tmp_path / 'j.xml', says='--merge run')
    other = tmp_path / 'other.toml'
    other.write_text(c.read_text().replace('count = 2', 'count = 3'))
    r = run(fcv, 'gate', other, '--merge', *parts, '--quiet')
    assert r.returncode == 2 and 'another config' in r.stderr, r.stderr
    bad = tmp_path / 'bad.json'
    bad.write_text('{"format": "fcv-gate-partial", "version": 1}\n')
    refused('--merge', bad, says='not a partial result of fcv gate')
