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
#: the small finding helpers are inlined into their callers (numba's IR inlining; the caller's
#: compile settings then apply): a call passing a dozen arrays costs more than a 6 x 6 solve.
#: Only for helpers that every caller may compile with fastmath; the verification kernels are
#: never inlined into a finding kernel.
fast_inline = njit(
    cache=True,
    nogil=True,
    error_model="numpy",
    fastmath={"contract", "reassoc", "arcp", "nsz"},
    inline="always",
)


@fast_inline
def cholesky6(mat: np.ndarray, low: np.ndarray, rec: np.ndarray) -> bool:
    """Lower Cholesky factor of the symmetric 6 x 6 ``mat`` (its lower part) into ``low``.

    ``rec`` receives the reciprocals of the pivots (so that the solves multiply). False if
    ``mat`` is not positive definite (a pivot not > 0; ``low`` and ``rec`` are then not
    written). Written out entry by entry in local variables (``mij``, ``lij``, pivots ``pj``,
    reciprocals ``qj``): generated, kept as source.
    """
    m00 = mat[0, 0]
    m01, m11 = mat[1, 0], mat[1, 1]
    m02, m12, m22 = mat[2, 0], mat[2, 1], mat[2, 2]
    m03, m13, m23, m33 = mat[3, 0], mat[3, 1], mat[3, 2], mat[3, 3]
    m04, m14, m24, m34, m44 = mat[4, 0], mat[4, 1], mat[4, 2], mat[4, 3], mat[4, 4]
    m05, m15, m25, m35, m45, m55 = mat[5, 0], mat[5, 1], mat[5, 2], mat[5, 3], mat[5, 4], mat[5, 5]
    p0 = m00
    l00 = math.sqrt(p0)
    q0 = 1.0 / l00
    l10 = (m01) * q0
    l20 = (m02) * q0
    l30 = (m03) * q0
    l40 = (m04) * q0
    l50 = (m05) * q0
    p1 = m11 - l10 * l10
    l11 = math.sqrt(p1)
    q1 = 1.0 / l11
    l21 = (m12 - l20 * l10) * q1
    l31 = (m13 - l30 * l10) * q1
    l41 = (m14 - l40 * l10) * q1
    l51 = (m15 - l50 * l10) * q1
    p2 = m22 - l20 * l20 - l21 * l21
    l22 = math.sqrt(p2)
    q2 = 1.0 / l22
    l32 = (m23 - l30 * l20 - l31 * l21) * q2
    l42 = (m24 - l40 * l20 - l41 * l21) * q2
    l52 = (m25 - l50 * l20 - l51 * l21) * q2
    p3 = m33 - l30 * l30 - l31 * l31 - l32 * l32
    l33 = math.sqrt(p3)
    q3 = 1.0 / l33
    l43 = (m34 - l40 * l30 - l41 * l31 - l42 * l32) * q3
    l53 = (m35 - l50 * l30 - l51 * l31 - l52 * l32) * q3
    p4 = m44 - l40 * l40 - l41 * l41 - l42 * l42 - l43 * l43
    l44 = math.sqrt(p4)
    q4 = 1.0 / l44
    l54 = (m45 - l50 * l40 - l51 * l41 - l52 * l42 - l53 * l43) * q4
    p5 = m55 - l50 * l50 - l51 * l51 - l52 * l52 - l53 * l53 - l54 * l54
    l55 = math.sqrt(p5)
    q5 = 1.0 / l55
    if not (p0 > 0.0 and p1 > 0.0 and p2 > 0.0 and p3 > 0.0 and p4 > 0.0 and p5 > 0.0):
        return False
    low[0, 0] = l00
    low[1, 0], low[1, 1] = l10, l11
    low[2, 0], low[2, 1], low[2, 2] = l20, l21, l22
    low[3, 0], low[3, 1], low[3, 2], low[3, 3] = l30, l31, l32, l33
    low[4, 0], low[4, 1], low[4, 2], low[4, 3], low[4, 4] = l40, l41, l42, l43, l44
    low[5, 0], low[5, 1], low[5, 2], low[5, 3], low[5, 4], low[5, 5] = l50, l51, l52, l53, l54, l55
    rec[0], rec[1], rec[2], rec[3], rec[4], rec[5] = q0, q1, q2, q3, q4, q5
    return True


@fast_inline
def solve6(low: np.ndarray, rec: np.ndarray, rhs: np.ndarray, out: np.ndarray) -> None:
    """``out`` with ``L L^T out = rhs`` (the factor of :func:`cholesky6`); ``out`` may be ``rhs``.

    In local variables (``rhs`` is read in full before ``out`` is written).
    """
    l10 = low[1, 0]
    l20, l21 = low[2, 0], low[2, 1]
    l30, l31, l32 = low[3, 0], low[3, 1], low[3, 2]
    l40, l41, l42, l43 = low[4, 0], low[4, 1], low[4, 2], low[4, 3]
    l50, l51, l52, l53, l54 = low[5, 0], low[5, 1], low[5, 2], low[5, 3], low[5, 4]
    q0, q1, q2, q3, q4, q5 = rec[0], rec[1], rec[2], rec[3], rec[4], rec[5]
    y0 = (rhs[0]) * q0
    y1 = (rhs[1] - l10 * y0) * q1
    y2 = (rhs[2] - l20 * y0 - l21 * y1) * q2
    y3 = (rhs[3] - l30 * y0 - l31 * y1 - l32 * y2) * q3
    y4 = (rhs[4] - l40 * y0 - l41 * y1 - l42 * y2 - l43 * y3) * q4
    y5 = (rhs[5] - l50 * y0 - l51 * y1 - l52 * y2 - l53 * y3 - l54 * y4) * q5
    z5 = (y5) * q5
    z4 = (y4 - l54 * z5) * q4
    z3 = (y3 - l43 * z4 - l53 * z5) * q3
    z2 = (y2 - l32 * z3 - l42 * z4 - l52 * z5) * q2
    z1 = (y1 - l21 * z2 - l31 * z3 - l41 * z4 - l51 * z5) * q1
    z0 = (y0 - l10 * z1 - l20 * z2 - l30 * z3 - l40 * z4 - l50 * z5) * q0
    out[0], out[1], out[2], out[3], out[4], out[5] = z0, z1, z2, z3, z4, z5


@fast_inline
def inverse_lower6(low: np.ndarray, rec: np.ndarray, inv: np.ndarray) -> None:
    """``inv = L^-1`` (lower part only) of the factor of :func:`cholesky6`."""
    for i in range(6):
        inv[i, i] = rec[i]
        for j in range(i - 1, -1, -1):
            acc = 0.0
            for k in range(j, i):
                acc += low[i, k] * inv[k, j]
            inv[i, j] = -acc * rec[i]


@fast_inline
def gram6(x: np.ndarray, mat: np.ndarray) -> None:
    """``mat = X X^T`` (6 x 6) of X (6, n): one pass over the columns, 21 sums in registers."""
    m00 = m01 = m02 = m03 = m04 = m05 = m11 = m12 = m13 = m14 = m15 = m22 = m23 = m24 = m25 = (
        m33
    ) = m34 = m35 = m44 = m45 = m55 = 0.0
    for k in range(x.shape[1]):
        x0, x1, x2, x3, x4, x5 = x[0, k], x[1, k], x[2, k], x[3, k], x[4, k], x[5, k]
        m00 += x0 * x0
        m01 += x0 * x1
        m02 += x0 * x2
        m03 += x0 * x3
        m04 += x0 * x4
        m05 += x0 * x5
        m11 += x1 * x1
        m12 += x1 * x2
        m13 += x1 * x3
        m14 += x1 * x4
        m15 += x1 * x5
        m22 += x2 * x2
        m23 += x2 * x3
        m24 += x2 * x4
        m25 += x2 * x5
        m33 += x3 * x3
        m34 += x3 * x4
        m35 += x3 * x5
        m44 += x4 * x4
        m45 += x4 * x5
        m55 += x5 * x5
    mat[0, 0] = m00
    mat[0, 1] = mat[1, 0] = m01
    mat[0, 2] = mat[2, 0] = m02
    mat[0, 3] = mat[3, 0] = m03
    mat[0, 4] = mat[4, 0] = m04
    mat[0, 5] = mat[5, 0] = m05
    mat[1, 1] = m11
    mat[1, 2] = mat[2, 1] = m12
    mat[1, 3] = mat[3, 1] = m13
    mat[1, 4] = mat[4, 1] = m14
    mat[1, 5] = mat[5, 1] = m15
    mat[2, 2] = m22
    mat[2, 3] = mat[3, 2] = m23
    mat[2, 4] = mat[4, 2] = m24
    mat[2, 5] = mat[5, 2] = m25
    mat[3, 3] = m33
    mat[3, 4] = mat[4, 3] = m34
    mat[3, 5] = mat[5, 3] = m35
    mat[4, 4] = m44
    mat[4, 5] = mat[5, 4] = m45
    mat[5, 5] = m55


@fast_inline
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
