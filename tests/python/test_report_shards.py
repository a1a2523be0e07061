"""Shards of the report (docs/sharding.md §Report shards): `fcv report … --shard K/N --partial P` for every K, then
`fcv report … --merge P…` gives the unsharded report's report.md and report.json byte for byte (--no-timing), for
1 and 7 shards in any order, on two planar objects and two exact-geometry objects with their unit twins (every
all-quadruple compare of the report, the kernel checker on each shard); with the pictures, their data (plots.json)
too (2 shards). Bad partials and bad flag mixes are one line, exit 2."""
import json
import random

from conftest import ROOT, run

CORPUS = ROOT / 'corpus'


def subset(src, dst, step):
    lines = src.read_text().splitlines()
    at = next(i for i, l in enumerate(lines) if l.startswith('count '))
    body = lines[at + 1:][::step]
    dst.parent.mkdir(parents=True, exist_ok=True)
    dst.write_text('\n'.join(lines[:at] + ['count %d' % len(body)] + body) + '\n')


def inputs(tmp_path):
    # every sixth contact: 34 contacts, C(34, 4) = 46376 quadruples per object, faults of every float method
    for o in ('hexagon', 'circle'):
        subset(CORPUS / '2d' / (o + '.contacts'), tmp_path / 'c' / (o + '.contacts'), 6)
        subset(CORPUS / '2d-exact' / (o + '.contacts'), tmp_path / 'x' / (o + '.contacts'), 6)
        subset(CORPUS / '2d-exact' / 'unit' / (o + '.contacts'), tmp_path / 'x' / 'unit' / (o + '.contacts'), 6)
    return ['--corpus', tmp_path / 'c', '--exact-corpus', tmp_path / 'x', '--no-timing', '--quiet',
            '--fuzz-count', '0', '--fuzz-count-3d', '0', '--sweep-sample', '0', '--ponce-sample', '0',
            '--peer-sample', '100', '--sample', '300']


def report(fcv, opts, *extra):
    r = run(fcv, 'report', *opts, *extra)
    assert r.returncode == 0, r.stderr
    return r


def outputs(d, names):
    return {n: (d / n).read_bytes() for n in names}


def sharded(fcv, tmp_path, opts, n, tag):
    parts = []
    for k in range(n):
        p = tmp_path / ('%s-%d-of-%d.json' % (tag, k, n))
        report(fcv, opts, '--shard', '%d/%d' % (k, n), '--partial', p)
        parts.append(p)
    random.Random(n).shuffle(parts)
    out = tmp_path / ('%s-merged-%d' % (tag, n))
    report(fcv, opts, '--merge', *parts, '--out', out)
    return parts, out


def test_merged_report_shards_are_the_unsharded_report(fcv, tmp_path):
    opts = inputs(tmp_path) + ['--no-pictures']
    whole = tmp_path / 'whole'
    report(fcv, opts, '--out', whole)
    names = ('report.md', 'report.json')
    want = outputs(whole, names)
    md = want['report.md'].decode()
    assert '| hexagon-exact | exact: every orientation sign once' in md and '## Tier statistics' in md
    for n in (1, 7):
        parts, out = sharded(fcv, tmp_path, opts, n, 'r')
        doc = json.loads(parts[0].read_text())
        assert doc['format'] == 'fcv-report-partial' and doc['shard']['count'] == n
        assert [c['key'] for c in doc['compares']] == ['planar 0 circle', 'planar 1 hexagon',
                                                      'exact geometry 0 circle-exact', 'unit twin 0 circle-exact',
                                                      'exact geometry 1 hexagon-exact', 'unit twin 1 hexagon-exact']
        assert outputs(out, names) == want, '%d shards' % n


def test_merged_report_shards_with_pictures(fcv, tmp_path):
    opts = [o if o != '300' else '0' for o in inputs(tmp_path)]  # (the checker is the other test's)
    whole = tmp_path / 'whole'
    report(fcv, opts, '--out', whole)
    names = ('report.md', 'report.json', 'plots.json')
    _, out = sharded(fcv, tmp_path, opts, 2, 'p')
    assert outputs(out, names) == outputs(whole, names)


def test_report_shard_refusals(fcv, tmp_path):
    opts = inputs(tmp_path) + ['--no-pictures']
    parts, _ = sharded(fcv, tmp_path, opts, 2, 'b')

    def refused(*args, says):
        r = run(fcv, 'report', *opts, *args)
        assert r.returncode == 2 and says in r.stderr and len(r.stderr.strip().splitlines()) == 1, r.stderr

    refused('--merge', parts[0], says='is missing')
    refused('--merge', parts[0], parts[0], parts[1], says='is also in')
    other = [o if o != '300' else '301' for o in opts]  # another --sample: another report
    r = run(fcv, 'report', *other, '--merge', *parts)
    assert r.returncode == 2 and 'a partial result of another report' in r.stderr, r.stderr
    refused('--merge', tmp_path / 'c' / 'hexagon.contacts', says='not a partial result of fcv report')
    refused('--shard', '0/2', says='--partial')
    refused('--shard', '0/2', '--partial', tmp_path / 'z.json', '--out', tmp_path / 'o', says='not the report')
    refused('--shard', '0/2', '--partial', tmp_path / 'z.json', '--merge', parts[0], says='not --shard')
    refused('--shard', '2/2', '--partial', tmp_path / 'z.json', says='--shard is K/N')


def test_merged_report_shards_with_seed_000_table1(fcv, tmp_path):
    # one small planar object and two solids: Table 1 (the filters beside complete on all C(12,4) = 495 grasps of
    # each solid's subsample) is sharded with the planar run; its pipeline counts come from the comparison
    subset(CORPUS / '2d' / 'hexagon.contacts', tmp_path / 'c' / 'hexagon.contacts', 20)
    for o in ('tetrahedron', 'cube'):
        (tmp_path / 'c' / (o + '.contacts')).write_text((CORPUS / '3d' / (o + '.contacts')).read_text())
    opts = ['--corpus', tmp_path / 'c', '--no-timing', '--quiet', '--no-pictures', '--fuzz-count', '0',
            '--fuzz-count-3d', '0', '--sweep-sample', '0', '--ponce-sample', '0', '--peer-sample', '0',
            '--sample', '0', '--spatial-sample', '0', '--table1-n', '12']
    whole = tmp_path / 'whole'
    report(fcv, opts, '--out', whole)
    want = outputs(whole, ('report.md', 'report.json'))
    t1 = json.loads(want['report.json'])['spatial']['table1']
    assert [t['object'] for t in t1] == ['cube', 'tetrahedron'] and all(t['grasps'] == 495 for t in t1)
    for t in t1:  # the pipeline's counts, from the comparison (the unsharded run checked them against the pipeline)
        f = next(m for m in t['compare']['methods'] if m['name'] == 'nsc-filter')
        assert t['passes'] == f['fc'] and t['fc_kept_by_pipeline'] == t['compare']['oracle_fc'] - f['false_negative']
    parts, out = sharded(fcv, tmp_path, opts, 3, 't')
    keys = [c['key'] for c in json.loads(parts[0].read_text())['compares']]
    assert keys == ['planar 0 hexagon', 'table1 0 cube', 'table1 1 tetrahedron'], keys
    assert outputs(out, ('report.md', 'report.json')) == want
    # with timing, a merged Table 1 has no time of complete on the passes
    timed = [o for o in opts if o != '--no-timing']
    parts, out = sharded(fcv, tmp_path, timed, 2, 'tt')
    rows = json.loads((out / 'report.json').read_text())['spatial']['table1']
    assert all(r['complete_on_passes_seconds'] is None and r['unfiltered_seconds'] > 0 for r in rows)
