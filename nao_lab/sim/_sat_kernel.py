"""The referee's hot path compiled with numba: broad phase plus the 15-axis test for every pair.

``sat_depth`` in ``referee.py`` is the readable, vectorised reference (used for allowances
and in tests, which check that both agree); this loop does the same arithmetic per pair
without numpy's per-call overhead (a few microseconds a cycle instead of ~100).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, fastmath=False)
def judge_pairs(pos, rot, half, ia, ib, tolerance, normalise, allowance, depth, colliding):
    """Fill ``depth`` (exact penetration, -inf if the bounding boxes do not meet) and ``colliding``;
    return the largest depth beyond ``allowance`` over the pairs (-inf if no boxes meet).

    pos (n,3), rot (n,3,3) with box axes as columns, half (n,3); pairs ia[k], ib[k].
    normalise=True: colliding when depth > tolerance + allowance[k]; False: the server's test
    (separated on an axis L when |T.L| + tolerance > projected half extents; L not normalised).
    """
    axes = np.empty((15, 3))
    deepest = -np.inf
    for k in range(ia.shape[0]):
        a, b = ia[k], ib[k]
        T0 = pos[b, 0] - pos[a, 0]
        T1 = pos[b, 1] - pos[a, 1]
        T2 = pos[b, 2] - pos[a, 2]
        # broad phase: world-axis bounding boxes
        apart = False
        for d in range(3):
            ea = 0.0
            eb = 0.0
            for i in range(3):
                ea += abs(rot[a, d, i]) * half[a, i]
                eb += abs(rot[b, d, i]) * half[b, i]
            t = T0 if d == 0 else (T1 if d == 1 else T2)
            if abs(t) >= ea + eb:
                apart = True
        if apart:
            depth[k] = -np.inf
            colliding[k] = False
            continue
        for i in range(3):
            for d in range(3):
                axes[i, d] = rot[a, d, i]
                axes[3 + i, d] = rot[b, d, i]
        n = 6
        for i in range(3):
            for j in range(3):
                axes[n, 0] = rot[a, 1, i] * rot[b, 2, j] - rot[a, 2, i] * rot[b, 1, j]
                axes[n, 1] = rot[a, 2, i] * rot[b, 0, j] - rot[a, 0, i] * rot[b, 2, j]
                axes[n, 2] = rot[a, 0, i] * rot[b, 1, j] - rot[a, 1, i] * rot[b, 0, j]
                n += 1
        best = np.inf
        separated = False
        for m in range(15):
            L0, L1, L2 = axes[m, 0], axes[m, 1], axes[m, 2]
            dist = abs(T0 * L0 + T1 * L1 + T2 * L2)
            r = 0.0
            for i in range(3):
                r += half[a, i] * abs(rot[a, 0, i] * L0 + rot[a, 1, i] * L1 + rot[a, 2, i] * L2)
                r += half[b, i] * abs(rot[b, 0, i] * L0 + rot[b, 1, i] * L1 + rot[b, 2, i] * L2)
            if dist + tolerance > r:
                separated = True
            norm = np.sqrt(L0 * L0 + L1 * L1 + L2 * L2)
            if norm > 1e-9:
                overlap = (r - dist) / norm
                if overlap < best:
                    best = overlap
        depth[k] = best
        if best - allowance[k] > deepest:
            deepest = best - allowance[k]
        if normalise:
            colliding[k] = best > tolerance + allowance[k]
        else:
            colliding[k] = not separated
    return deepest
