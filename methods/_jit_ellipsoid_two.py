"""Compiled kernel of the ellipsoid check's batch form, variant two (numba; not a check).

The authors' plugin as :mod:`graspbench.methods.ellipsoid` restates it: per grasp, every one of
the 2^m choices of E1 or E2 per contact, eq. (10) by Cholesky, and the deciding choice under
the rule. Rank 6 is certified from G over the wrench basis (:func:`rank6_bound`); a grasp not
certified is left to the numpy form (the SVD decides its rank there).
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_cascade import frame_columns_one
from graspbench.methods._jit_linalg import cholesky6, fast_kernel, rank6_bound


@fast_kernel
def ellipsoid_two(
    positions: np.ndarray,
    frames: np.ndarray,
    center: np.ndarray,
    gamma: np.ndarray,
    friction: np.ndarray,
    torsion: np.ndarray,
    soft: bool,
    fm: np.ndarray,
    plugin: np.ndarray,
    wrench: np.ndarray,
    has_wrench: bool,
    rule_all: bool,
    certify: float,
    rank6: np.ndarray,
    values: np.ndarray,
    pick: np.ndarray,
    outside: np.ndarray,
) -> None:
    """Variant two of b grasps; outputs filled in place.

    ``plugin`` (2, 4): per ellipsoid (E1, E2) its tangential semi-axis over mu fmax (E1) or
    fmax (E2), normal over fmax, centre height over fmax, torsion over mu fmax mu_t (E1) or
    fmax mu_t (E2). ``values`` receives the deciding f_c (the largest under rule "all", the
    smallest under "any"), ``pick`` its choice (bit m-1-i is contact i's: 0 = E1, 1 = E2),
    ``outside`` how many choices have ``f_c >= m``. ``rank6`` False: rank 6 not certified, or
    some choice's system not positive definite in floating point (the caller decides that
    grasp; its other outputs are then meaningless).
    """
    b, m = friction.shape
    w = 4 if soft else 3
    gk = np.empty((6, w * m))
    gu = np.empty((6, w * m))
    per = np.zeros((m, 2, 6, 6))
    mat = np.empty((6, 6))
    low = np.empty((6, 6))
    rec = np.empty(6)
    d = np.empty(6)
    target = np.empty(6)
    combos = 1 << m
    for k in range(b):
        g = gamma[k]
        fmk = fm[k]
        frame_columns_one(positions[k], frames[k], center[k], g, w, gk)
        for c in range(m):  # G over the wrench basis: the rank question
            for i in range(6):
                for j in range(w):
                    keep = j == 2 or (j < 2 and friction[k, c] > 0.0)
                    if j == 3:
                        keep = torsion[k, c] > 0.0
                    gu[i, c * w + j] = gk[i, c * w + j] if keep else 0.0
        rank6[k] = rank6_bound(gu, certify)
        if not rank6[k]:
            continue
        for i in range(6):
            target[i] = 0.0
            if has_wrench:
                target[i] = -wrench[i] * (1.0 if i < 3 else g)
        for c in range(m):
            mu = friction[k, c]
            for e in range(2):
                at = plugin[e, 0] * (mu * fmk if e == 0 else fmk)
                an = plugin[e, 1] * fmk
                atau = 0.0
                if soft:
                    en = torsion[k, c] * fmk
                    atau = plugin[e, 3] * (mu * en if e == 0 else en)
                for i in range(6):
                    for j in range(i + 1):
                        o = c * w
                        acc = (gk[i, o] * gk[j, o] + gk[i, o + 1] * gk[j, o + 1]) * at * at
                        acc += gk[i, o + 2] * gk[j, o + 2] * an * an
                        if soft:
                            acc += gk[i, o + 3] * gk[j, o + 3] * atau * atau
                        per[c, e, i, j] = acc
        best = -math.inf if rule_all else math.inf
        best_c = 0
        count = 0
        for combo in range(combos):
            for i in range(6):
                d[i] = target[i]
                for j in range(i + 1):
                    mat[i, j] = 0.0
            for c in range(m):
                e = (combo >> (m - 1 - c)) & 1
                h = plugin[e, 2] * fmk
                for i in range(6):
                    d[i] -= h * gk[i, c * w + 2]
                    for j in range(i + 1):
                        mat[i, j] += per[c, e, i, j]
            for i in range(6):
                for j in range(i):
                    mat[j, i] = mat[i, j]
            if not cholesky6(mat, low, rec):
                rank6[k] = False  # a choice numerically singular: left to the numpy form
                break
            value = 0.0
            for i in range(6):
                acc = d[i]
                for j in range(i):
                    acc -= low[i, j] * d[j]
                d[i] = acc * rec[i]
                value += d[i] * d[i]
            if value >= m:
                count += 1
            if (rule_all and value > best) or (not rule_all and value < best):
                best = value
                best_c = combo
        values[k] = best
        pick[k] = best_c
        outside[k] = count
