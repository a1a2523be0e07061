#!/usr/bin/env python3
"""bench/bench_campaign.py — what a Dask campaign costs and gains (docs/campaigns.md), measured in one run:

    fcv fuzz ARGS --json …                                         the single-process baseline
    fcv campaign fuzz ARGS --shards S --workers 1 --checkpoint …   the shard overhead (1 worker)
    fcv campaign fuzz ARGS --shards S --workers 2 --checkpoint …   the speed-up (2 workers)

Prints the wall seconds of each, the ratios (1-worker campaign / single process; single process / 2-worker
campaign), and checks that both campaigns' fuzz.json are the single-process JSON byte for byte (--no-timing).
Nothing is asserted on time.

    .venv/bin/python bench/bench_campaign.py [--fcv build/fcv] [--shards 16] [--work build/bench-campaign] [-- ARGS]
ARGS default: --count 1024 --seed 3 --no-timing (a planar campaign with every available method).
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


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    p.add_argument('--fcv', default=os.path.join(ROOT, 'build', 'fcv'))
    p.add_argument('--shards', type=int, default=16)
    p.add_argument('--work', default=os.path.join(ROOT, 'build', 'bench-campaign'))
    p.add_argument('args', nargs='*')
    a = p.parse_args()
    args = a.args or ['--count', '1024', '--seed', '3', '--no-timing']
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    base_json = os.path.join(a.work, 'single.json')
    t_single, _ = timed([a.fcv, 'fuzz', *args, '--json', base_json, '--quiet'])
    want = open(base_json, 'rb').read()
    rows = [('single process', t_single)]
    for workers in (1, 2):
        ck, out = os.path.join(a.work, 'ck%d' % workers), os.path.join(a.work, 'out%d' % workers)
        t, _ = timed([a.fcv, 'campaign', 'fuzz', *args, '--checkpoint', ck, '--out', out, '--shards', str(a.shards),
                      '--workers', str(workers), '--quiet'])
        same = open(os.path.join(out, 'fuzz.json'), 'rb').read() == want
        rows.append(('campaign, %d shards, %d worker%s%s' % (a.shards, workers, 's' if workers > 1 else '',
                                                          '' if same else ' (JSON DIFFERS)'), t))
        if not same:
            print('bench_campaign: the %d-worker campaign does not give the single-process JSON' % workers)
    print('fcv fuzz %s' % ' '.join(args))
    for name, t in rows:
        print('  %-40s %8.1f s' % (name, t))
    print('  shard overhead (1-worker campaign / single process): %.2f' % (rows[1][1] / t_single))
    print('  speed-up (single process / 2-worker campaign):       %.2f' % (t_single / rows[2][1]))
    return 0 if all('DIFFERS' not in n for n, _ in rows) else 1


if __name__ == '__main__':
    sys.exit(main())
