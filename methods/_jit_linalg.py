"""Shared pieces of the compiled kernels: how they are compiled, and 6 x 6 linear algebra.

numba; not a check. Imported by the ``_jit_*`` modules on first use.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

#: how every kernel is compiled: cached on disk, without the GIL, and with numpy's semantics for
#: a division by zero or the square root of a negative number (inf or nan, never an exception)
kernel = njit(cache=True, nogil=True, error_model="numpy")
#: the kernels that compute (rather than verify) may also reassociate sums, contract to fused
#: multiply-adds and divide by reciprocals (about 1.7x faster here); infinities and nan keep their
#: IEEE meaning, so every finiteness test stays. The verification kernels (the certificates'
#: slacks and support values) are compiled with :data:`kernel`, IEEE arithmetic as written.
fast_kernel = njit(
    cache=True, nogil=True, error_model="numpy", fastmath={"contract", "reassoc", "arcp", "nsz"}
)


@fast_kernel
def cholesky6(mat: np.ndarray, low: np.ndarray, rec: np.ndarray) -> bool:
    """Lower Cholesky factor of the symmetric 6 x 6 ``mat`` into ``low``; False if not PD.

    ``rec`` receives the reciprocals of the pivots (so that the solves multiply).
    """
    for j in range(6):
        acc = mat[j, j]
        for k in range(j):
            acc -= low[j, k] * low[j, k]
        if not acc > 0.0:
            return False
        piv = math.sqrt(acc)
        low[j, j] = piv
        r = 1.0 / piv
        rec[j] = r
        for i in range(j + 1, 6):
            e = mat[i, j]
            for k in range(j):
                e -= low[i, k] * low[j, k]
            low[i, j] = e * r
    return True


@fast_kernel
def inverse_lower6(low: np.ndarray, rec: np.ndarray, inv: np.ndarray) -> None:
    """``inv = L^-1`` (lower part only) of the factor of :func:`cholesky6`."""
    for i in range(6):
        inv[i, i] = rec[i]
        for j in range(i - 1, -1, -1):
            acc = 0.0
            for k in range(j, i):
                acc += low[i, k] * inv[k, j]
            inv[i, j] = -acc * rec[i]


@fast_kernel
def gram6(x: np.ndarray, mat: np.ndarray) -> None:
    """``mat = X X^T`` (6 x 6) of X (6, n)."""
    n = x.shape[1]
    for i in range(6):
        for i2 in range(i + 1):
            acc = 0.0
            for j in range(n):
                acc += x[i, j] * x[i2, j]
            mat[i, i2] = mat[i2, i] = acc


@fast_kernel
def trace_inverse_frob2(
    mat: np.ndarray, low: np.ndarray, rec: np.ndarray, inv: np.ndarray
) -> tuple[float, float]:
    """``(trace M, |L^-1|_F^2)`` of M and its factor (:func:`cholesky6`); ``inv`` is scratch.

    ``lam_max(M) <= trace M`` and ``lam_min(M) >= 1 / |L^-1|_F^2``: the rank bounds' parts.
    """
    inverse_lower6(low, rec, inv)
    frob2 = 0.0
    tr = 0.0
    for i in range(6):
        tr += mat[i, i]
        for j in range(i + 1):
            frob2 += inv[i, j] * inv[i, j]
    return tr, frob2


@kernel
def rank6_bound(g: np.ndarray, rank_certify: float) -> bool:
    """True if ``sigma_min / sigma_max`` of G (6, n) is certainly above ``rank_certify``.

    With ``M = G G^T = L L^T``: ``lam_min >= 1 / |L^-1|_F^2`` and ``lam_max <= trace M``, so
    ``sigma_min / sigma_max >= 1 / sqrt(trace M |L^-1|_F^2)``. False: not certified (the
    caller takes the SVD).
    """
    mat = np.empty((6, 6))
    gram6(g, mat)
    low = np.empty((6, 6))
    rec = np.empty(6)
    if not cholesky6(mat, low, rec):
        return False
    tr, frob2 = trace_inverse_frob2(mat, low, rec, np.empty((6, 6)))
    bound = tr * frob2
    return math.isfinite(bound) and bound > 0.0 and 1.0 / math.sqrt(bound) > rank_certify
