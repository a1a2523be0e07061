"""Shards of a compare (docs/sharding.md): `compare --shard K/N --partial` and `fcv merge` give the unsharded JSON
byte for byte (--no-timing) for 1, 2 and 7 shards in any order, planar (with the kernel checker too) and spatial
(7 shards of every corpus object and 64 of three: tests/test_shards.cpp); a compare over --max-memory runs in
chunks with the same JSON; every refusal is one line with exit 2."""
import json
import random

from conftest import ROOT, run

HEX = ROOT / 'corpus' / '2d' / 'hexagon.contacts'
CIRCLE = ROOT / 'corpus' / '2d' / 'circle.contacts'
TETRA = ROOT / 'corpus' / '3d' / 'tetrahedron.contacts'


def compare(fcv, f, methods, *extra, oracle=None):
    args = ['compare', f, '--methods', methods, '--quiet'] + (['--oracle', oracle] if oracle else []) + list(extra)
    r = run(fcv, *args)
    assert r.returncode == 0, r.stderr
    return r


def shards_merged(fcv, tmp_path, f, methods, n, oracle=None, tag='', extra=()):
    parts = []
    for k in range(n):
        p = tmp_path / ('%s%d-of-%d.json' % (tag, k, n))
        compare(fcv, f, methods, '--shard', '%d/%d' % (k, n), '--partial', p, *extra, oracle=oracle)
        parts.append(str(p))
    random.Random(n).shuffle(parts)  # any order
    out = tmp_path / ('%smerged-%d.json' % (tag, n))
    r = run(fcv, 'merge', *parts, '--json', out, '--no-timing')
    assert r.returncode == 0, r.stderr
    assert 'oracle' in r.stdout and 'method' in r.stdout  # the compare table
    return out.read_bytes()


def test_merged_shards_are_the_unsharded_compare(fcv, tmp_path):
    methods = 'findints,exact'
    whole = tmp_path / 'whole.json'
    compare(fcv, HEX, methods, '--json', whole, '--no-timing', oracle='findints-exact')
    doc = json.loads(whole.read_text())
    assert sum(m['false_positive'] for m in doc['methods']) > 0  # faults to merge, examples to choose
    assert 'stages' not in doc
    # (7 shards of every corpus object and 64 of three, in-process: tests/test_shards.cpp)
    for n in (1, 2, 7):
        assert shards_merged(fcv, tmp_path, HEX, methods, n, oracle='findints-exact') == whole.read_bytes(), n


def test_merged_shards_with_the_default_judge_and_a_chunked_run(fcv, tmp_path):
    # naive: a shard run attributed quadruple by quadruple; qd: batches
    whole = tmp_path / 'whole.json'
    compare(fcv, HEX, 'naive,qd', '--json', whole, '--no-timing')
    assert all(m['false_positive'] > 0 for m in json.loads(whole.read_text())['methods'])
    assert shards_merged(fcv, tmp_path, HEX, 'naive,qd', 2) == whole.read_bytes()
    # over --max-memory: chunks of the same run, same bytes
    chunked = tmp_path / 'chunked.json'
    r = run(fcv, 'compare', HEX, '--methods', 'naive,qd', '--json', chunked, '--no-timing', '--max-memory', '40M')
    assert r.returncode == 0, r.stderr
    assert ' chunks: ' in r.stderr  # it did run in chunks (the progress line names them)
    assert chunked.read_bytes() == whole.read_bytes()


def subset3d(tmp_path, count):
    lines = [l for l in TETRA.read_text().splitlines() if not l.startswith('#')]
    head = [l.replace('count 100', 'count %d' % count) for l in lines[:5]]
    p = tmp_path / 'tetra.contacts'
    p.write_text('\n'.join(head + lines[5:5 + count]) + '\n')
    return p


def test_spatial_shards_merge(fcv, tmp_path):
    f = subset3d(tmp_path, 14)
    methods = 'nsc-filter,linearized-8,ponce-prop1-inscribed-4-exact'
    whole = tmp_path / 'whole3.json'
    compare(fcv, f, methods, '--json', whole, '--no-timing')
    assert json.loads(whole.read_text())['queries'] == 1001
    assert shards_merged(fcv, tmp_path, f, methods, 3, tag='s') == whole.read_bytes()


def test_checked_shards_merge(fcv, tmp_path):
    # the kernel checker on each shard (every path on the 4845 quadruples of 20 hexagon contacts), merged: the
    # unsharded check's JSON block, byte for byte with the rest
    lines = HEX.read_text().splitlines()
    at = next(i for i, l in enumerate(lines) if l.startswith('count '))
    f = tmp_path / 'hexagon-20.contacts'
    f.write_text('\n'.join(lines[:at] + ['count 20'] + lines[at + 1:][::10]) + '\n')
    whole = tmp_path / 'checked.json'
    compare(fcv, f, 'findints,naive', '--check-oracles', '--json', whole, '--no-timing')
    doc = json.loads(whole.read_text())
    assert doc['oracle_check']['queries'] == 4845 and doc['oracle_check']['disagreements'] == 0
    assert shards_merged(fcv, tmp_path, f, 'findints,naive', 2, tag='c', extra=['--check-oracles']) == \
        whole.read_bytes()


def test_shard_and_merge_refusals(fcv, tmp_path):
    def fails(*args, want):
        r = run(fcv, *args)
        assert r.returncode == 2 and want in r.stderr and r.stderr.count('\n') <= 2, r.stderr
    fails('compare', HEX, '--methods', 'findints', '--shard', '3/3', want='--shard is K/N')
    fails('compare', HEX, '--methods', 'findints', '--shard', '0/2', '--verdicts', tmp_path / 'v',
          want='does not take --verdicts')
    fails('compare', HEX, '--methods', 'findints', '--shard', '0/2', '--sample', '10', want='does not take --sample')
    fails('compare', subset3d(tmp_path, 8), '--methods', 'nsc-filter', '--shard', '0/2', '--check-oracles',
          want='on spatial contacts')
    fails('compare', HEX, '--methods', 'findints', '--verdicts', tmp_path / 'v', '--max-memory', '12M',
          want='per-grasp outputs')
    p = {}
    for k in range(3):
        p[k] = tmp_path / ('h%d.json' % k)
        compare(fcv, HEX, 'findints', '--shard', '%d/3' % k, '--partial', p[k])
    c1 = tmp_path / 'c1.json'
    compare(fcv, CIRCLE, 'findints', '--shard', '1/3', '--partial', c1)
    fails('merge', p[0], p[2], want='shard 1/3 is missing')
    fails('merge', p[0], p[1], p[1], p[2], want='is also in')
    fails('merge', p[0], c1, p[2], want='the input differs')
    junk = tmp_path / 'junk.json'
    junk.write_text('{"format": "something else"}')
    fails('merge', junk, want='not a partial result')
    r = run(fcv, 'merge', p[2], p[0], p[1])
    assert r.returncode == 0, r.stderr
