"""A planar force-closure predicate as a scipy user writes it: the convex hull of the four wrenches
(n_x, n_y, p_x n_y - p_y n_x), FC iff the origin is strictly inside every facet; a flat set (QhullError) is not FC."""
import numpy as np
from scipy.spatial import ConvexHull, QhullError


def scipy_fc(contacts):
    px, py, nx, ny = np.asarray(contacts, dtype=np.float64).T
    wrenches = np.stack([nx, ny, px * ny - py * nx], axis=1)
    try:
        hull = ConvexHull(wrenches)
    except QhullError:
        return False
    return bool(np.all(hull.equations[:, -1] < 0))
