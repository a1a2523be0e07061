"""Hypothesis strategies: degenerate planar and spatial grasps with fcv's exact verdict attached (docs/python.md).

    from hypothesis import given
    import fcv.strategies

    @given(fcv.strategies.planar_grasps())
    def test_mine(g):
        assert my_fc(g.contacts) == g.exact

Each example is drawn as 64-bit words and decoded by the degeneracy-making decoders of ``fcv fuzz`` and the
libFuzzer targets (``fcv decode``, the words as big-endian bytes): nudged-exact, concurrent, parallel,
mirrored/repeated, opposite normals, extreme exponents, rational rotations, exact geometry nudged by 0–4 ulps.
Hypothesis's shrinking of the words (fewer, smaller) gives simpler degenerate sets. The verdict is the exact
judge's: ``exact`` for planar quadruples; ``complete`` (certified, capped at double precision) for spatial ones,
whose undecided grasps are filtered out.

The strategies run one long-lived ``fcv decode --lines`` per dimension: $FCV_BIN, else ``fcv`` on PATH.
"""
import atexit
import json
import os
import shutil
import subprocess
import threading
from dataclasses import dataclass, field

import numpy as np
from hypothesis import assume, strategies as st

PLANAR_CLASSES = ('nudged-exact', 'concurrent', 'parallel-sides', 'mirrored-repeated', 'opposite-normals',
                  'exponents', 'rational-rotation', 'exact-geometry', 'exact-geometry-1ulp', 'exact-geometry-2ulp',
                  'exact-geometry-3ulp', 'exact-geometry-4ulp')
SPATIAL_CLASSES = ('nudged-exact', 'concurrent', 'parallel-faces', 'mirrored-repeated', 'opposite-normals',
                   'exponents', 'rational-rotation')


@dataclass(frozen=True)
class Grasp:
    """Four contacts and the exact verdict. ``contacts`` rows are (px, py, nx, ny) in 2D, (px, py, pz, nx, ny, nz) in
    3D (inward normals, any length); ``mu`` the friction coefficient (0 in 2D); ``exact`` True iff force closure;
    ``hex`` the same numbers as C99 hexadecimal floats (exact), for a contacts file (docs/formats.md §Contacts)."""
    dim: int
    klass: str
    mu: float
    exact: bool
    contacts: np.ndarray = field(repr=False, compare=False)
    hex: tuple = ()

    def __repr__(self):
        return 'Grasp(dim=%d, klass=%r, mu=%s, exact=%r, contacts=%r)' % (
            self.dim, self.klass, float.hex(self.mu), self.exact, [list(r) for r in self.hex])


class _Decoder:
    def __init__(self, dim):
        self.dim = dim
        self.lock = threading.Lock()
        self.proc = None

    def _start(self):
        exe = os.environ.get('FCV_BIN') or shutil.which('fcv')
        if not exe:
            raise RuntimeError('fcv.strategies needs the fcv executable: set FCV_BIN or put fcv on PATH')
        self.proc = subprocess.Popen([exe, 'decode', '--dim', str(self.dim), '--lines'], stdin=subprocess.PIPE,
                                     stdout=subprocess.PIPE, text=True, bufsize=1)

    def __call__(self, klass, data):
        with self.lock:
            if self.proc is None or self.proc.poll() is not None:
                self._start()
            self.proc.stdin.write('%s %s\n' % (klass, data.hex()))
            self.proc.stdin.flush()
            line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError('fcv decode ended')
        d = json.loads(line)
        if 'error' in d:
            raise ValueError('fcv decode: %s' % d['error'])
        return d

    def close(self):
        if self.proc is not None and self.proc.poll() is None:
            self.proc.stdin.close()
            self.proc.wait()


_decoders = {2: _Decoder(2), 3: _Decoder(3)}
atexit.register(lambda: [d.close() for d in _decoders.values()])


def decode(dim, data, klass=None):
    """The grasp that ``data`` (bytes) decodes to, of ``klass`` (default: the first word picks the class); None
    for a spatial grasp ``complete`` leaves undecided."""
    d = _decoders[dim](klass or '-', data)
    if d['exact'] == 'undecided':
        return None
    rows = tuple(tuple(r) for r in d['contacts'])
    return Grasp(dim=dim, klass=d['class'], mu=float.fromhex(d['mu']), exact=d['exact'] == 'fc',
                 contacts=np.array([[float.fromhex(x) for x in r] for r in rows]), hex=rows)


@st.composite
def _draw(draw, dim, classes, max_words):
    klass = draw(st.sampled_from(list(classes))) if classes else None
    # 64-bit words (big-endian, as the decoders read bytes): hypothesis draws full-range words as often as small
    # ones, which finds the decoders' rarer nudges far sooner than raw bytes do, and shrinks words toward 0
    words = draw(st.lists(st.integers(min_value=0, max_value=2 ** 64 - 1), max_size=max_words))
    g = decode(dim, b''.join(w.to_bytes(8, 'big') for w in words), klass)
    assume(g is not None)
    return g


def _grasps(dim, classes, known, max_words):
    if classes is not None:
        for c in classes:
            if c not in known:
                raise ValueError('no class %r in dim %d (one of %s)' % (c, dim, ', '.join(known)))
    return _draw(dim, classes, max_words)


def planar_grasps(classes=None, max_words=12):
    """Planar frictionless four-contact grasps of the degeneracy classes (default: any, the first word picks)."""
    return _grasps(2, classes, PLANAR_CLASSES, max_words)


def spatial_grasps(classes=None, max_words=12):
    """Spatial frictional four-contact grasps (μ from the decoders' list), without the undecided ones."""
    return _grasps(3, classes, SPATIAL_CLASSES, max_words)
