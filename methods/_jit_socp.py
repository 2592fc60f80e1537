"""Compiled kernel of ``socp``'s data for one grasp: G, the constraint values, a rank bound.

Everything :func:`graspbench.methods.socp.run` needs before Clarabel, in one call (numba; not a
check): G over the wrench basis in the SOCP's column order, the values of A in the order of the
cached CSC pattern, and whether rank 6 is certified without an SVD. Imported on first use;
compiled once per machine and cached in ``__pycache__``.
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_cascade import frame_columns_one
from graspbench.methods._jit_ellipsoid import cholesky6, inverse_lower6, kernel


@kernel
def rank6_bound(g: np.ndarray, rank_certify: float) -> bool:
    """True if ``sigma_min / sigma_max`` of G (6, n) is certainly above ``rank_certify``.

    With ``M = G G^T = L L^T``: ``lam_min >= 1 / |L^-1|_F^2`` and ``lam_max <= trace M``, so
    ``sigma_min / sigma_max >= 1 / sqrt(trace M |L^-1|_F^2)``. False: not certified (the
    caller takes the SVD).
    """
    n = g.shape[1]
    mat = np.empty((6, 6))
    for i in range(6):
        for i2 in range(i + 1):
            acc = 0.0
            for j in range(n):
                acc += g[i, j] * g[i2, j]
            mat[i, i2] = mat[i2, i] = acc
    low = np.empty((6, 6))
    rec = np.empty(6)
    if not cholesky6(mat, low, rec):
        return False
    inv = np.empty((6, 6))
    inverse_lower6(low, rec, inv)
    frob2 = 0.0
    tr = 0.0
    for i in range(6):
        tr += mat[i, i]
        for j in range(i + 1):
            frob2 += inv[i, j] * inv[i, j]
    bound = tr * frob2
    return math.isfinite(bound) and bound > 0.0 and 1.0 / math.sqrt(bound) > rank_certify


@kernel
def socp_data(
    positions: np.ndarray,
    frames: np.ndarray,
    center: np.ndarray,
    gamma: float,
    friction: np.ndarray,
    torsional: np.ndarray,
    width: int,
    order: np.ndarray,
    source: np.ndarray,
    coef_base: np.ndarray,
    coef_code: np.ndarray,
    coef_contact: np.ndarray,
    rank_certify: float,
    g: np.ndarray,
    values: np.ndarray,
) -> bool:
    """Fill ``g`` (6, n) and ``values`` (nnz,); True if rank G = 6 is certified.

    ``order`` picks G's columns from every contact's frame columns (t1, t2, n[, tau]);
    ``source`` indexes ``[G row by row, coefficients]`` in A's CSC order. The coefficient of
    column j is ``coef_base[j]`` (code 0), ``-mu_i`` (1), ``-mu_i / mu_t,i`` (2) or
    ``-1 / mu_t,i`` (3) with i = ``coef_contact[j]``; one more entry (1.0) ends the list.
    Rank: :func:`rank6_bound`.
    """
    m = friction.shape[0]
    n = order.shape[0]
    full = np.empty((6, width * m))
    frame_columns_one(positions, frames, center, gamma, width, full)
    for i in range(6):
        for j in range(n):
            g[i, j] = full[i, order[j]]
    src = np.empty(6 * n + n + 1)
    for i in range(6):
        for j in range(n):
            src[i * n + j] = g[i, j]
    for j in range(n + 1):
        code = coef_code[j] if j < n else 0
        c = coef_contact[j] if j < n else 0
        if code == 0:
            src[6 * n + j] = coef_base[j]
        elif code == 1:
            src[6 * n + j] = -friction[c]
        elif code == 2:
            src[6 * n + j] = -friction[c] / torsional[c]
        else:
            src[6 * n + j] = -1.0 / torsional[c]
    for k in range(source.shape[0]):
        values[k] = src[source[k]]
    return rank6_bound(g, rank_certify)
