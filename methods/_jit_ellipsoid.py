"""Compiled kernel of the ellipsoid check's batch form, variant one (numba; not a check).

Imported on the first batch call only (numba's import and, without a cache, its compilation
are paid then, not by ``import graspbench.methods``); compiled once per machine and cached in
``__pycache__`` (``cache=True``). The 6 x 6 system, its Cholesky factor, the solve and the
inverse factor's norm are written out entry by entry in local variables (the 21 entries of M
stay in registers; generated, then kept as source).
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_linalg import fast_kernel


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
    M's entries are ``mij`` (i <= j), L's ``lij``, L^-1's ``vij`` (i >= j), the pivots'
    reciprocals ``qj``.
    """
    b, m = friction.shape
    for k in range(b):
        fmk = fm[k]
        g = gamma[k]
        cx, cy, cz = center[k, 0], center[k, 1], center[k, 2]
        a_n = alpha * fmk
        an2 = a_n * a_n
        amin = a_n
        amax = a_n
        m00 = m01 = m02 = m03 = m04 = m05 = 0.0
        m11 = m12 = m13 = m14 = m15 = 0.0
        m22 = m23 = m24 = m25 = 0.0
        m33 = m34 = m35 = 0.0
        m44 = m45 = 0.0
        m55 = 0.0
        d0 = d1 = d2 = d3 = d4 = d5 = 0.0
        for c in range(m):
            r0 = g * (positions[k, c, 0] - cx)
            r1 = g * (positions[k, c, 1] - cy)
            r2 = g * (positions[k, c, 2] - cz)
            u0, u1, u2 = normals[k, c, 0], normals[k, c, 1], normals[k, c, 2]
            a_t = tangential * friction[k, c] * fmk
            at2 = a_t * a_t
            if a_t > 0.0:
                amin = min(amin, a_t)
            amax = max(amax, a_t)
            u3 = r1 * u2 - r2 * u1
            u4 = r2 * u0 - r0 * u2
            u5 = r0 * u1 - r1 * u0
            d0 += u0
            d1 += u1
            d2 += u2
            d3 += u3
            d4 += u4
            d5 += u5
            cc = an2 - at2
            m00 += cc * u0 * u0
            m01 += cc * u0 * u1
            m02 += cc * u0 * u2
            m03 += cc * u0 * u3
            m04 += cc * u0 * u4
            m05 += cc * u0 * u5
            m11 += cc * u1 * u1
            m12 += cc * u1 * u2
            m13 += cc * u1 * u3
            m14 += cc * u1 * u4
            m15 += cc * u1 * u5
            m22 += cc * u2 * u2
            m23 += cc * u2 * u3
            m24 += cc * u2 * u4
            m25 += cc * u2 * u5
            m33 += cc * u3 * u3
            m34 += cc * u3 * u4
            m35 += cc * u3 * u5
            m44 += cc * u4 * u4
            m45 += cc * u4 * u5
            m55 += cc * u5 * u5
            # a_t^2 W W^T = a_t^2 [[I, -S], [S, |r|^2 I - r r^T]] (S = [r]x)
            m00 += at2
            m11 += at2
            m22 += at2
            m04 += at2 * r2
            m05 -= at2 * r1
            m13 -= at2 * r2
            m15 += at2 * r0
            m23 += at2 * r1
            m24 -= at2 * r0
            m33 += at2 * (r1 * r1 + r2 * r2)
            m34 -= at2 * r0 * r1
            m35 -= at2 * r0 * r2
            m44 += at2 * (r0 * r0 + r2 * r2)
            m45 -= at2 * r1 * r2
            m55 += at2 * (r0 * r0 + r1 * r1)
            if soft:
                a_tau = tangential * torsion[k, c] * fmk
                if a_tau > 0.0:
                    amin = min(amin, a_tau)
                amax = max(amax, a_tau)
                ta = a_tau * a_tau * g * g
                m33 += ta * u0 * u0
                m34 += ta * u0 * u1
                m35 += ta * u0 * u2
                m44 += ta * u1 * u1
                m45 += ta * u1 * u2
                m55 += ta * u2 * u2
        d0 *= -fmk
        d1 *= -fmk
        d2 *= -fmk
        d3 *= -fmk
        d4 *= -fmk
        d5 *= -fmk
        if has_wrench:
            d0 -= wrench[0]
            d1 -= wrench[1]
            d2 -= wrench[2]
            d3 -= wrench[3] * g
            d4 -= wrench[4] * g
            d5 -= wrench[5] * g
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
        y0 = (d0) * q0
        y1 = (d1 - l10 * y0) * q1
        y2 = (d2 - l20 * y0 - l21 * y1) * q2
        y3 = (d3 - l30 * y0 - l31 * y1 - l32 * y2) * q3
        y4 = (d4 - l40 * y0 - l41 * y1 - l42 * y2 - l43 * y3) * q4
        y5 = (d5 - l50 * y0 - l51 * y1 - l52 * y2 - l53 * y3 - l54 * y4) * q5
        value = y0 * y0 + y1 * y1 + y2 * y2 + y3 * y3 + y4 * y4 + y5 * y5
        v00 = q0
        v11 = q1
        v22 = q2
        v33 = q3
        v44 = q4
        v55 = q5
        v10 = -(l10 * v00) * q1
        v21 = -(l21 * v11) * q2
        v20 = -(l20 * v00 + l21 * v10) * q2
        v32 = -(l32 * v22) * q3
        v31 = -(l31 * v11 + l32 * v21) * q3
        v30 = -(l30 * v00 + l31 * v10 + l32 * v20) * q3
        v43 = -(l43 * v33) * q4
        v42 = -(l42 * v22 + l43 * v32) * q4
        v41 = -(l41 * v11 + l42 * v21 + l43 * v31) * q4
        v40 = -(l40 * v00 + l41 * v10 + l42 * v20 + l43 * v30) * q4
        v54 = -(l54 * v44) * q5
        v53 = -(l53 * v33 + l54 * v43) * q5
        v52 = -(l52 * v22 + l53 * v32 + l54 * v42) * q5
        v51 = -(l51 * v11 + l52 * v21 + l53 * v31 + l54 * v41) * q5
        v50 = -(l50 * v00 + l51 * v10 + l52 * v20 + l53 * v30 + l54 * v40) * q5
        tr_inv = (
            v00 * v00
            + v10 * v10
            + v11 * v11
            + v20 * v20
            + v21 * v21
            + v22 * v22
            + v30 * v30
            + v31 * v31
            + v32 * v32
            + v33 * v33
            + v40 * v40
            + v41 * v41
            + v42 * v42
            + v43 * v43
            + v44 * v44
            + v50 * v50
            + v51 * v51
            + v52 * v52
            + v53 * v53
            + v54 * v54
            + v55 * v55
        )
        tr = m00 + m11 + m22 + m33 + m44 + m55
        pivots = p0 > 0.0 and p1 > 0.0 and p2 > 0.0 and p3 > 0.0 and p4 > 0.0 and p5 > 0.0
        rank6[k] = False
        values[k] = np.nan
        if not (pivots and math.isfinite(tr_inv) and tr_inv > 0.0 and tr > 0.0):
            continue
        if (amin / amax) / math.sqrt(tr * tr_inv) > certify:
            rank6[k] = True
            values[k] = value
