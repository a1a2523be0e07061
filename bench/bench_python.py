"""The Python module's costs, measured in one run (docs/python.md §Measured): the import time of the package and
of its compiled module, and one numpy batch of 10^6 planar quadruples through `exact` against `fcv classify` on the
same quadruples (the issue's goal: at most 1.5x the CLI's time). Ratios are printed, never asserted.

    PYTHONPATH=build/python .venv/bin/python bench/bench_python.py [--quads 1000000] [--object circle] [--reps 3]

The quadruples: distinct, drawn with numpy's default_rng(1) from the object's C(n,4), lexicographic. The CLI reads
them from a binary quadruple list (docs/formats.md §Quadruple lists) and writes its verdicts to /dev/null; the
module takes the array. Both times include reading the quadruples and the contacts file.
"""
import argparse
import os
import pathlib
import statistics
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[1]


def import_seconds(path):
    code = ('import time; t = time.perf_counter(); import fcv; a = time.perf_counter(); fcv.FC; '
            'b = time.perf_counter(); print(a - t, b - a)')
    env = dict(os.environ, PYTHONPATH=str(path))
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, env=env, check=True).stdout
    return [float(x) for x in out.split()]


def draw(n, k):
    rng = np.random.default_rng(1)
    q = np.unique(np.sort(rng.integers(0, n, size=(int(k * 1.3), 4)), axis=1), axis=0)
    q = q[(q[:, 0] < q[:, 1]) & (q[:, 1] < q[:, 2]) & (q[:, 2] < q[:, 3])]
    pick = np.sort(rng.choice(len(q), size=min(k, len(q)), replace=False))
    return q[pick].astype(np.uint32)


def write_bin(path, q, n):
    w = 2 if n <= 65536 else 4
    with open(path, 'wb') as f:
        f.write(b'FCVQUAD1' + struct.pack('<IIQQ', 1, w, n, len(q)))
        f.write(q.astype('<u2' if w == 2 else '<u4').tobytes())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--quads', type=int, default=1000000)
    ap.add_argument('--object', default='circle')
    ap.add_argument('--reps', type=int, default=3)
    ap.add_argument('--fcv', default=os.environ.get('FCV_BIN', str(ROOT / 'build' / 'fcv')))
    a = ap.parse_args()
    import fcv
    pkg = pathlib.Path(fcv.__file__).parent.parent
    imports = [import_seconds(pkg) for _ in range(5)]
    print('import fcv: %.1f ms (package), first API use (loads fcv._core): %.1f ms  [median of 5, %s]' % (
        1e3 * statistics.median(x[0] for x in imports), 1e3 * statistics.median(x[1] for x in imports), pkg))
    f = ROOT / 'corpus' / '2d' / (a.object + '.contacts')
    n = len(fcv.read_contacts(f))
    q = draw(n, a.quads)
    with tempfile.TemporaryDirectory() as d:
        qb = pathlib.Path(d) / 'q.bin'
        write_bin(qb, q, n)
        cli, mod = [], []
        for _ in range(a.reps):
            t = time.perf_counter()
            subprocess.run([a.fcv, 'classify', str(f), '--method', 'exact', '--quads', str(qb), '--out', os.devnull,
                            '--quiet'], check=True)
            cli.append(time.perf_counter() - t)
            t = time.perf_counter()
            v = fcv.decide(fcv.read_contacts(f), 'exact', q)
            mod.append(time.perf_counter() - t)
        c, m = min(cli), min(mod)
        print('%d quadruples of %s (n = %d) through exact, best of %d: fcv classify %.3f s, fcv.decide %.3f s, '
              'ratio module/CLI %.2f (goal <= 1.5); %d FC' % (len(q), a.object, n, a.reps, c, m, m / c,
                                                              int((v == fcv.FC).sum())))


if __name__ == '__main__':
    main()
