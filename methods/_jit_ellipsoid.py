"""Compiled kernel of the ellipsoid check's batch form, variant one (numba; not a check).

Imported on the first batch call only (numba's import and, without a cache, its compilation
are paid then, not by ``import graspbench.methods``); compiled once per machine and cached in
``__pycache__`` (``cache=True``).
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_linalg import cholesky6, fast_kernel, inverse_lower6


@fast_kernel
def ellipsoid_one(
    positions: np.ndarray,
    normals: np.ndarray,
    center: np.ndarray,
    gamma: np.ndarray,
    friction: np.ndarray,
    torsion: np.ndarray,
    soft: bool,
    fm: np.ndarray,
    alpha: float,
    tangential: float,
    wrench: np.ndarray,
    has_wrench: bool,
    certify: float,
    rank6: np.ndarray,
    values: np.ndarray,
) -> None:
    """Rank-6 certificates and f(w) of variant one, per grasp (the numbers of the numpy form).

    ``M = sum_i a_t,i^2 W_i W_i^T + (a_n^2 - a_t,i^2) u_i u_i^T [+ a_tau,i^2 t_i t_i^T]``
    with ``W_i = [I; [r_i]x]``, ``r_i = gamma (p_i - c)``, ``u_i = W_i n_i``, ``t_i = [0; gamma
    n_i]``; ``d = -fmax sum_i u_i`` (less the gamma-scaled ``wrench``); Cholesky ``M = L L^T``,
    ``f = |L^-1 d|^2``, ``trace(M^-1) = |L^-1|_F^2``. Rank 6 is certified when
    ``(min positive semi-axis / max semi-axis) / sqrt(trace M trace M^-1) > certify``; a grasp
    not certified gets ``rank6`` False and ``values`` nan (the caller decides it by the SVD).
    """
    b, m = friction.shape
    mat = np.empty((6, 6))
    low = np.empty((6, 6))
    inv = np.empty((6, 6))
    rec = np.empty(6)
    d = np.empty(6)
    u = np.empty(6)
    for k in range(b):
        fmk = fm[k]
        g = gamma[k]
        a_n = alpha * fmk
        an2 = a_n * a_n
        amin = a_n
        amax = a_n
        for i in range(6):
            d[i] = 0.0
            for j in range(6):
                mat[i, j] = 0.0
        for c in range(m):
            r0 = g * (positions[k, c, 0] - center[k, 0])
            r1 = g * (positions[k, c, 1] - center[k, 1])
            r2 = g * (positions[k, c, 2] - center[k, 2])
            n0, n1, n2 = normals[k, c, 0], normals[k, c, 1], normals[k, c, 2]
            a_t = tangential * friction[k, c] * fmk
            at2 = a_t * a_t
            if a_t > 0.0:
                amin = min(amin, a_t)
            amax = max(amax, a_t)
            u[0], u[1], u[2] = n0, n1, n2
            u[3] = r1 * n2 - r2 * n1
            u[4] = r2 * n0 - r0 * n2
            u[5] = r0 * n1 - r1 * n0
            cc = an2 - at2
            for i in range(6):
                d[i] += u[i]
                for j in range(i, 6):
                    mat[i, j] += cc * u[i] * u[j]
            # a_t^2 W W^T = a_t^2 [[I, -S], [S, |r|^2 I - r r^T]] (S = [r]x)
            rr = r0 * r0 + r1 * r1 + r2 * r2
            mat[0, 0] += at2
            mat[1, 1] += at2
            mat[2, 2] += at2
            # the top right block -S = [[0, r2, -r1], [-r2, 0, r0], [r1, -r0, 0]]
            mat[0, 4] += at2 * r2
            mat[0, 5] -= at2 * r1
            mat[1, 3] -= at2 * r2
            mat[1, 5] += at2 * r0
            mat[2, 3] += at2 * r1
            mat[2, 4] -= at2 * r0
            mat[3, 3] += at2 * (rr - r0 * r0)
            mat[3, 4] -= at2 * r0 * r1
            mat[3, 5] -= at2 * r0 * r2
            mat[4, 4] += at2 * (rr - r1 * r1)
            mat[4, 5] -= at2 * r1 * r2
            mat[5, 5] += at2 * (rr - r2 * r2)
            if soft:
                a_tau = tangential * torsion[k, c] * fmk
                if a_tau > 0.0:
                    amin = min(amin, a_tau)
                amax = max(amax, a_tau)
                ta = a_tau * a_tau * g * g
                mat[3, 3] += ta * n0 * n0
                mat[3, 4] += ta * n0 * n1
                mat[3, 5] += ta * n0 * n2
                mat[4, 4] += ta * n1 * n1
                mat[4, 5] += ta * n1 * n2
                mat[5, 5] += ta * n2 * n2
        for i in range(6):
            d[i] *= -fmk
            for j in range(i):
                mat[i, j] = mat[j, i]
        if has_wrench:
            for i in range(6):
                d[i] -= wrench[i] * (1.0 if i < 3 else g)
        rank6[k] = False
        values[k] = np.nan
        if not cholesky6(mat, low, rec):
            continue
        inverse_lower6(low, rec, inv)
        tr = 0.0
        tr_inv = 0.0
        value = 0.0
        for i in range(6):
            tr += mat[i, i]
            y = 0.0
            for j in range(i + 1):
                y += inv[i, j] * d[j]
                tr_inv += inv[i, j] * inv[i, j]
            value += y * y
        if not (math.isfinite(tr_inv) and tr_inv > 0.0 and tr > 0.0):
            continue
        if (amin / amax) / math.sqrt(tr * tr_inv) > certify:
            rank6[k] = True
            values[k] = value
