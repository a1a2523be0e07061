#!/usr/bin/env python3
"""scripts/fcv_verdicts.py — reads the per-grasp answers of `fcv compare --verdicts OUT` (docs/formats.md
§Verdicts) into numpy arrays.

    import fcv_verdicts
    v = fcv_verdicts.read('out.bin')
    v.names            # ['exact', 'naive', ...]: the oracle first, then each method
    v.verdicts['naive']  # uint8 array, one per query: 0 not FC, 1 FC, 2 failed, 3 undecided (the oracle only)
    v.quads            # (queries, 4) uint32 array of contact indices (all-quadruple runs: generated, colex order)

It also reads the binary quadruple lists of `fcv enumerate --format bin` (docs/formats.md §Quadruple lists):

    q = fcv_verdicts.read_quads('fc.bin')   # QuadList: .n, and .quads, a (count, 4) uint16/uint32 array (memory-mapped)

As a command: `fcv_verdicts.py FILE` prints one line per column with its counts (a quadruple list: n and the
count). Errors: `fcv: FILE:0: message` on stderr, exit 2.
"""
import struct
import sys
from dataclasses import dataclass, field

import numpy as np

MAGIC = b'FCVVERD1'
QUADS_MAGIC = b'FCVQUAD1'
INCOMPLETE = 2 ** 64 - 1
NAMES = {0: 'not-fc', 1: 'fc', 2: 'failed', 3: 'undecided'}


@dataclass
class Verdicts:
    dim: int
    n: int
    queries: int
    names: list
    roles: list                      # 'oracle' or 'method', per name
    verdicts: dict = field(default_factory=dict)
    quad_list: np.ndarray = None     # the explicit list, or None: every quadruple in colex order

    @property
    def quads(self):
        return self.quad_list if self.quad_list is not None else colex_quads(self.n)


def colex_quads(n):
    """Every 4-subset of range(n) in colex order (l outermost, then k, j, i), as a (C(n,4), 4) uint32 array."""
    parts = []
    for l in range(3, n):
        tri = np.array([(i, j, k) for k in range(2, l) for j in range(1, k) for i in range(j)], dtype=np.uint32)
        if len(tri):
            parts.append(np.column_stack([tri, np.full(len(tri), l, dtype=np.uint32)]))
    return np.concatenate(parts) if parts else np.zeros((0, 4), dtype=np.uint32)


class FormatError(ValueError):
    pass


def read(path):
    with open(path, 'rb') as f:
        data = f.read()
    if data[:8] != MAGIC:
        raise FormatError('not an fcv verdicts file (no FCVVERD1 magic)')
    try:
        version, dim, n, queries, columns, flags = struct.unpack_from('<IIQQII', data, 8)
    except struct.error:
        raise FormatError('truncated header')
    if version != 1:
        raise FormatError('version %d (this reader knows 1)' % version)
    off = 8 + 32
    names, roles = [], []
    for _ in range(columns):
        (length,) = struct.unpack_from('<I', data, off)
        off += 4
        names.append(data[off:off + length].decode('utf-8'))
        off += length
        roles.append('oracle' if data[off] == 0 else 'method')
        off += 1
    v = Verdicts(dim, n, queries, names, roles)
    if flags & 1:
        v.quad_list = np.frombuffer(data, dtype='<u4', count=4 * queries, offset=off).reshape(queries, 4).copy()
        off += 16 * queries
    per = (queries + 3) // 4
    if len(data) != off + per * columns:
        raise FormatError('%d bytes; the header announces %d' % (len(data), off + per * columns))
    for c, name in enumerate(names):
        packed = np.frombuffer(data, dtype=np.uint8, count=per, offset=off + c * per)
        codes = (packed[:, None] >> np.array([0, 2, 4, 6], dtype=np.uint8)) & 3
        v.verdicts[name] = codes.reshape(-1)[:queries].copy()
    return v


@dataclass
class QuadList:
    n: int
    quads: np.ndarray  # (count, 4), i < j < k < l per row, rows in lexicographic order


def read_quads(path):
    """A binary quadruple list, its quadruples memory-mapped (no copy of a file of billions of rows)."""
    with open(path, 'rb') as f:
        head = f.read(32)
    if head[:8] != QUADS_MAGIC:
        raise FormatError('not a binary quadruple list (no FCVQUAD1 magic)')
    if len(head) < 32:
        raise FormatError('truncated header')
    version, width, n, count = struct.unpack_from('<IIQQ', head, 8)
    if version != 1:
        raise FormatError('version %d (this reader knows 1)' % version)
    if width not in (2, 4):
        raise FormatError('index width %d (2 or 4)' % width)
    if count == INCOMPLETE:
        raise FormatError('incomplete file (its writer did not finish)')
    import os
    size = os.path.getsize(path)
    if size != 32 + 4 * width * count:
        raise FormatError('%d bytes; the header announces %d' % (size, 32 + 4 * width * count))
    if count == 0:
        return QuadList(n, np.zeros((0, 4), dtype='<u%d' % width))
    q = np.memmap(path, dtype='<u%d' % width, mode='r', offset=32, shape=(count, 4))
    return QuadList(n, q)


def main(argv):
    if len(argv) != 2:
        print('usage: fcv_verdicts.py FILE', file=sys.stderr)
        return 2
    try:
        with open(argv[1], 'rb') as f:
            is_quads = f.read(8) == QUADS_MAGIC
        if is_quads:
            q = read_quads(argv[1])
            print('%s: quadruple list, n %d, %d quadruples' % (argv[1], q.n, len(q.quads)))
            return 0
        v = read(argv[1])
    except (OSError, FormatError) as e:
        print('fcv: %s:0: %s' % (argv[1], e), file=sys.stderr)
        return 2
    print('%s: dim %d, n %d, %d queries' % (argv[1], v.dim, v.n, v.queries))
    for name, role in zip(v.names, v.roles):
        counts = np.bincount(v.verdicts[name], minlength=4)
        print('%-20s %-6s ' % (name, role) + ' '.join('%s %d' % (NAMES[k], counts[k]) for k in range(4)))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
