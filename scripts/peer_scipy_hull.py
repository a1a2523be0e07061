#!/usr/bin/env python3
"""Peer `scipy-hull`: force closure as scipy users decide it — scipy.spatial.ConvexHull with its default options on
the four wrench points, FC iff the origin is strictly inside every facet (hull.equations[:, :3]·0 + offset < 0).
A QhullError (flat or repeated wrench sets) is "hull failed": answered "not FC", reported apart (status 2).

Driven by fcv's harness: reads a contacts file and a quadruple list, computes the planar wrenches
(n_x, n_y, p_x n_y − p_y n_x) in numpy float64, and writes one status per quadruple (0 not FC, 1 FC, 2 failed).

usage: peer_scipy_hull.py CONTACTS QUADS OUT
       peer_scipy_hull.py --serve   (fcv's long-lived form: one request per line on stdin, see serve())
"""
import os
import sys

# Every problem here is tiny: BLAS worker threads would only spin beside fcv's own threads (a user's setting wins).
for _var in ('OPENBLAS_NUM_THREADS', 'OMP_NUM_THREADS', 'MKL_NUM_THREADS'):
    os.environ.setdefault(_var, '1')

import numpy as np
from scipy.spatial import ConvexHull, QhullError


def read_contacts(path):
    rows, count = [], None
    with open(path, encoding='utf-8') as f:
        for raw in f:
            tok = raw.split('#', 1)[0].split()
            if not tok:
                continue
            if count is None:
                if tok[0] == 'count':
                    count = int(tok[1])
                continue
            rows.append([float.fromhex(t) if 'x' in t.lower() else float(t) for t in tok])
    return np.array(rows, dtype=np.float64)


def main(argv):
    contacts = read_contacts(argv[1])
    px, py, nx, ny = contacts[:, 0], contacts[:, 1], contacts[:, 2], contacts[:, 3]
    wrenches = np.stack([nx, ny, px * ny - py * nx], axis=1)
    out = []
    with open(argv[2], encoding='utf-8') as f:
        for line in f:
            if not line.strip():
                continue
            q = [int(x) for x in line.split()]
            try:
                hull = ConvexHull(wrenches[q])
                out.append('1' if bool(np.all(hull.equations[:, -1] < 0)) else '0')
            except QhullError:
                out.append('2')
    with open(argv[3], 'w', encoding='utf-8') as f:
        f.write('\n'.join(out) + ('\n' if out else ''))
    return 0


if __name__ == '__main__':
    if sys.argv[1:] == ['--serve']:
        from peer_serve import serve
        sys.exit(serve('peer_scipy_hull', lambda args: main([sys.argv[0]] + args)))
    sys.exit(main(sys.argv))
