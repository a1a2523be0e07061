"""A grasp planner's planar force-closure predicate, served to fcv over the subprocess protocol with the Python
reference client (clients/python/fcv_client.py; docs/external-methods.md §Subprocess protocol).

The textbook test (docs/background.md §Cofactors, Lemma 1): the four wrenches w_i = (nx, ny, px*ny - py*nx) of a
quadruple, in float64; the cofactor determinants D_i = det(the wrenches without row i); FC iff D0, -D1, D2, -D3
are all strictly positive or all strictly negative. No tolerance. Vectorised over the batch with numpy.

    fcv compare CONTACTS --method cmd:py-gate='python3 examples/python-gate/predicate.py'

FCV_EXAMPLE_WORSE=1 in the environment switches on one deliberate bug (one line, marked below): a zero cofactor
counts as a sign, so boundary grasps (and flat quadruples) are accepted as FC — the gate then fails.
FCV_CLIENT_DIR overrides where fcv_client.py is looked for (default: <repo>/clients/python).
"""
import os
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, os.environ.get('FCV_CLIENT_DIR') or str(Path(__file__).resolve().parents[2] / 'clients' / 'python'))
import fcv_client  # noqa: E402

WORSE = os.environ.get('FCV_EXAMPLE_WORSE') == '1'


def planar_wrenches(contacts):
    """(n, 4) contacts px py nx ny -> (n, 3) wrenches fx fy torque, in float64."""
    px, py, nx, ny = contacts[:, 0], contacts[:, 1], contacts[:, 2], contacts[:, 3]
    return np.column_stack([nx, ny, px * ny - py * nx])


def det3(a, b, c):
    """det of the 3x3 matrices with rows a, b, c (arrays (..., 3)), by cofactor expansion along a."""
    return (a[..., 0] * (b[..., 1] * c[..., 2] - b[..., 2] * c[..., 1])
            - a[..., 1] * (b[..., 0] * c[..., 2] - b[..., 2] * c[..., 0])
            + a[..., 2] * (b[..., 0] * c[..., 1] - b[..., 1] * c[..., 0]))


def planar_fc(contacts, quads):
    """One verdict per quadruple of the batch: True iff its four wrenches positively span R^3."""
    w = planar_wrenches(contacts)[quads]  # (count, 4, 3)
    w0, w1, w2, w3 = w[:, 0], w[:, 1], w[:, 2], w[:, 3]
    c = np.stack([det3(w1, w2, w3), -det3(w0, w2, w3), det3(w0, w1, w3), -det3(w0, w1, w2)], axis=1)
    positive = np.greater_equal if WORSE else np.greater  # the one-line switch: WORSE takes '>= 0' for '> 0'
    return positive(c, 0).all(axis=1) | positive(-c, 0).all(axis=1)


def main():
    return fcv_client.serve(planar=planar_fc, wrenches=planar_wrenches)


if __name__ == '__main__':
    sys.exit(main())
