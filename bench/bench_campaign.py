#!/usr/bin/env python3
"""bench/bench_campaign.py — what a Dask campaign costs and gains (docs/campaigns.md), measured in one run:

    fcv CMD ARGS …                                                the single-process baseline
    fcv campaign CMD ARGS --shards S --workers 1 --checkpoint …   the shard overhead (1 worker)
    fcv campaign CMD ARGS --shards S --workers 2 --checkpoint …   the speed-up (2 workers)

Prints the wall seconds of each, the ratios (1-worker campaign / single process; 1-worker / 2-worker campaign,
and single process / 2-worker campaign), and checks that both campaigns' JSON (fuzz.json, report.json) is the
single-process JSON byte for byte (--no-timing). Nothing is asserted on time.

    .venv/bin/python bench/bench_campaign.py [--command fuzz|table1] [--fcv build/fcv] [--shards 16]
                                             [--work build/bench-campaign] [-- ARGS]
fuzz: ARGS default --count 1024 --seed 3 --no-timing (a planar campaign with every available method).
table1: seed 000's Table 1 at n = 40 (`fcv report --table1-n 40`) on the six solids of corpus/3d, every other part
of the report off, each process on one thread (--threads 1): the campaign's shards are Table 1's compares.
"""
import argparse
import os
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def timed(cmd):
    t0 = time.monotonic()
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if r.returncode != 0:
        sys.exit('bench_campaign: %s failed (%d): %s' % (' '.join(cmd), r.returncode, r.stderr.strip()[-500:]))
    return time.monotonic() - t0, r.stdout


def table1_args(work):
    solids = os.path.join(work, 'solids')
    os.makedirs(solids)
    for f in sorted(os.listdir(os.path.join(ROOT, 'corpus', '3d'))):
        if f.endswith('.contacts'):
            shutil.copy(os.path.join(ROOT, 'corpus', '3d', f), solids)
    return ['--corpus', solids, '--table1-n', '40', '--sample', '0', '--peer-sample', '0', '--fuzz-count', '0',
            '--fuzz-count-3d', '0', '--spatial-sample', '0', '--sweep-sample', '0', '--ponce-sample', '0',
            '--no-pictures', '--no-timing', '--threads', '1']


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    p.add_argument('--command', choices=['fuzz', 'table1'], default='fuzz')
    p.add_argument('--fcv', default=os.path.join(ROOT, 'build', 'fcv'))
    p.add_argument('--shards', type=int, default=16)
    p.add_argument('--work', default=os.path.join(ROOT, 'build', 'bench-campaign'))
    p.add_argument('args', nargs='*')
    a = p.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    if a.command == 'fuzz':
        cmd, args, result = 'fuzz', a.args or ['--count', '1024', '--seed', '3', '--no-timing'], 'fuzz.json'
        base = os.path.join(a.work, 'single.json')
        t_single, _ = timed([a.fcv, 'fuzz', *args, '--json', base, '--quiet'])
    else:
        cmd, args, result = 'report', a.args or table1_args(a.work), 'report.json'
        base = os.path.join(a.work, 'single', 'report.json')
        t_single, _ = timed([a.fcv, 'report', *args, '--out', os.path.dirname(base), '--quiet'])
    want = open(base, 'rb').read()
    rows = [('single process', t_single)]
    for workers in (1, 2):
        ck, out = os.path.join(a.work, 'ck%d' % workers), os.path.join(a.work, 'out%d' % workers)
        t, _ = timed([a.fcv, 'campaign', cmd, *args, '--checkpoint', ck, '--out', out, '--shards', str(a.shards),
                      '--workers', str(workers), '--quiet'])
        same = open(os.path.join(out, result), 'rb').read() == want
        rows.append(('campaign, %d shards, %d worker%s%s' % (a.shards, workers, 's' if workers > 1 else '',
                                                          '' if same else ' (JSON DIFFERS)'), t))
        if not same:
            print('bench_campaign: the %d-worker campaign does not give the single-process JSON' % workers)
    print('fcv %s %s' % (cmd, ' '.join(args)))
    for name, t in rows:
        print('  %-40s %8.1f s' % (name, t))
    print('  shard overhead (1-worker campaign / single process): %.2f' % (rows[1][1] / t_single))
    print('  speed-up (1-worker / 2-worker campaign):             %.2f' % (rows[1][1] / rows[2][1]))
    print('  speed-up (single process / 2-worker campaign):       %.2f' % (t_single / rows[2][1]))
    return 0 if all('DIFFERS' not in n for n, _ in rows) else 1


if __name__ == '__main__':
    sys.exit(main())
