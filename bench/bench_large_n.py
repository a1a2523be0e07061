#!/usr/bin/env python3
"""bench/bench_large_n.py — all-quadruple compares at large n, in bounded memory (docs/sharding.md).

For each n (default 200, 400, 700, 1000, 2000) and object (hexagon, circle; scripts/gen_corpus_2d.py --count n), runs

    fcv compare OBJ --methods findints --oracle findints-exact --max-memory 4G
    fcv compare OBJ --methods naive    --oracle findints-exact --max-memory 4G   (n <= --naive-max)

(above n = --big-n, only the --big-objects: the hexagon at n = 2000)
and prints, per run: wall seconds, peak resident memory (GNU time's %M), the chunks, and from the JSON the
oracle's FC count, each method's FC/FP/FN, attribution and `seconds` (summed over the chunks: CPU seconds when
chunks run side by side). Then the growth exponent of each time over the n measured (least squares of log t on
log n). With --shards N1,N2,… it also checks at the largest n that merging N shards (compare --shard K/N
--partial, fcv merge) gives the unsharded JSON byte for byte (--no-timing). Nothing is asserted on time.

    .venv/bin/python bench/bench_large_n.py [--n 200,400,700,1000,2000] [--objects hexagon,circle] [--naive-max 1000]
                                            [--big-n 1000] [--big-objects hexagon]
                                            [--shards 2,7,64] [--fcv build/fcv] [--work build/bench-large]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd):
    """Runs cmd under GNU time; returns (wall seconds, peak resident set in MiB, stderr)."""
    t0 = time.monotonic()
    p = subprocess.run(['/usr/bin/time', '-f', 'fcv-bench-maxrss %M'] + cmd, stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE, text=True)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        sys.exit('bench_large_n: %s failed (%d): %s' % (' '.join(cmd), p.returncode, p.stderr.strip()[-500:]))
    rss = float('nan')
    for line in p.stderr.splitlines():
        if line.startswith('fcv-bench-maxrss '):
            rss = int(line.split()[1]) / 1024.0
    return wall, rss, p.stderr


def corpus(fcv_work, n):
    d = os.path.join(fcv_work, 'n%d' % n)
    if not os.path.isdir(d):
        subprocess.run([os.path.join(ROOT, '.venv/bin/python'), os.path.join(ROOT, 'scripts/gen_corpus_2d.py'),
                        d, '--count', str(n)], check=True, stdout=subprocess.DEVNULL)
    return d


def exponent(points):
    pts = [(math.log(n), math.log(t)) for n, t in points if t > 0]
    if len(pts) < 2:
        return float('nan')
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sxx


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--n', default='200,400,700,1000,2000')
    ap.add_argument('--objects', default='hexagon,circle')
    ap.add_argument('--naive-max', type=int, default=1000)
    ap.add_argument('--big-n', type=int, default=1000, help='above this n, run only --big-objects')
    ap.add_argument('--big-objects', default='hexagon')
    ap.add_argument('--shards', default='')
    ap.add_argument('--max-memory', default='4G')
    ap.add_argument('--fcv', default=os.path.join(ROOT, 'build/fcv'))
    ap.add_argument('--work', default=os.path.join(ROOT, 'build/bench-large'))
    a = ap.parse_args()
    ns = [int(x) for x in a.n.split(',')]
    objects = a.objects.split(',')
    os.makedirs(a.work, exist_ok=True)
    growth = {}
    print('%-8s %5s %-9s %8s %9s %7s %12s %12s %11s %11s %9s  %s' % (
        'object', 'n', 'method', 'wall s', 'RSS MiB', 'chunks', 'oracle FC', 'method FC', 'FP', 'FN', 'method s',
        'attribution FP i/r/a'))
    for n in ns:
        d = corpus(a.work, n)
        for obj in objects:
            if n > a.big_n and obj not in a.big_objects.split(','):
                continue
            f = os.path.join(d, obj + '.contacts')
            for method in ('findints', 'naive'):
                if method == 'naive' and n > a.naive_max:
                    continue
                js = os.path.join(a.work, '%s-%d-%s.json' % (obj, n, method))
                wall, rss, err = run([a.fcv, 'compare', f, '--methods', method, '--oracle', 'findints-exact',
                                      '--max-memory', a.max_memory, '--json', js])
                chunks = '-'
                for line in err.splitlines():
                    if 'chunks:' in line:
                        chunks = line.split('compare, ')[1].split(' chunks')[0]
                j = json.load(open(js))
                m = j['methods'][0]
                fp = m['attribution']['false_positive']
                print('%-8s %5d %-9s %8.1f %9.0f %7s %12d %12d %11d %11d %9.1f  %d/%d/%d' % (
                    obj, n, method, wall, rss, chunks, j['oracle_fc'], m['fc'], m['false_positive'],
                    m['false_negative'], m['seconds'], fp['input'], fp['rounding'], fp['algorithmic']), flush=True)
                growth.setdefault((obj, method), []).append((n, m['seconds']))
                growth.setdefault((obj, 'findints-exact'), [])
                if method == 'findints':
                    growth[(obj, 'findints-exact')].append((n, j['oracle_seconds']))
                    growth.setdefault((obj, 'compare wall'), []).append((n, wall))
    print('\ngrowth exponents (time ~ n^e, least squares over n = %s):' % a.n)
    for (obj, what), pts in sorted(growth.items()):
        if len(pts) >= 2:
            print('  %-8s %-15s e = %.2f' % (obj, what, exponent(pts)))
    if a.shards:
        n = ns[-1]
        f = os.path.join(corpus(a.work, n), objects[0] + '.contacts')
        base = [a.fcv, 'compare', f, '--methods', 'findints', '--oracle', 'findints-exact', '--max-memory',
                a.max_memory, '--quiet']
        whole = os.path.join(a.work, 'whole.json')
        run(base + ['--json', whole, '--no-timing'])
        want = open(whole, 'rb').read()
        for N in [int(x) for x in a.shards.split(',')]:
            parts = []
            t0 = time.monotonic()
            for k in range(N):
                p = os.path.join(a.work, 'part-%d-of-%d.json' % (k, N))
                run(base + ['--shard', '%d/%d' % (k, N), '--partial', p])
                parts.append(p)
            merged = os.path.join(a.work, 'merged-%d.json' % N)
            run([a.fcv, 'merge'] + parts[::-1] + ['--json', merged, '--no-timing'])
            same = open(merged, 'rb').read() == want
            print('%s n = %d, %d shards merged: %s (%.0f s)' % (objects[0], n, N,
                                                                'identical to the unsharded JSON' if same else
                                                                'DIFFERENT from the unsharded JSON',
                                                                time.monotonic() - t0), flush=True)
            if not same:
                sys.exit(1)


if __name__ == '__main__':
    main()
