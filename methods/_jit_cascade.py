"""Compiled kernels of the cascade's certificates, one grasp at a time (numba; not a check).

The steps and numbers of :mod:`graspbench.methods.cascade` (its module docstring states them):
the grasp matrix over every contact's frame, the ellipsoid projections, the rank bound from
the Cholesky factor, and the two verified certificates. The verification (:func:`positive`,
:func:`support`) recomputes everything from G and the candidate alone, whoever found it (the
projections here, or the batched interior-point method of :mod:`graspbench.methods._ipm`).
Imported on first use; compiled once per machine and cached in ``__pycache__``.
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_linalg import (
    cholesky6,
    fast_inline,
    fast_kernel,
    kernel,
    solve6,
    trace_inverse_frob2,
)

#: the codes of ``Certificates.decided``: undecided, rank (set by the caller), positive, negative
UNDECIDED, POSITIVE, NEGATIVE = 0, 2, 3
#: scratch of the 6 x 6 systems (three matrices, four vectors) before the per-column part
WORK = 132


@kernel
def frame_columns_one(
    positions: np.ndarray,
    frames: np.ndarray,
    center: np.ndarray,
    gamma: float,
    width: int,
    g: np.ndarray,
) -> None:
    """G (6, width m) of one grasp over every contact's frame (``cascade.frame_columns``)."""
    m = positions.shape[0]
    for c in range(m):
        r0 = gamma * (positions[c, 0] - center[0])
        r1 = gamma * (positions[c, 1] - center[1])
        r2 = gamma * (positions[c, 2] - center[2])
        for j in range(3):
            u0, u1, u2 = frames[c, 0, j], frames[c, 1, j], frames[c, 2, j]
            col = c * width + j
            g[0, col] = u0
            g[1, col] = u1
            g[2, col] = u2
            g[3, col] = r1 * u2 - r2 * u1
            g[4, col] = r2 * u0 - r0 * u2
            g[5, col] = r0 * u1 - r1 * u0
        if width == 4:
            col = c * width + 3
            for i in range(3):
                g[i, col] = 0.0
                g[3 + i, col] = gamma * frames[c, i, 2]


@fast_inline
def project(
    g: np.ndarray,
    axes: np.ndarray,
    centres: np.ndarray,
    mat: np.ndarray,
    low: np.ndarray,
    rec: np.ndarray,
    y: np.ndarray,
    force: np.ndarray,
) -> bool:
    """One ellipsoid projection: ``M = G D^2 G^T``, ``M y = G c``, ``f = c - D^2 G^T y``.

    One pass over G's columns, M's 21 sums (``mij``) and G c's six (``yi``) in registers.
    ``low``/``rec`` keep M's Cholesky factor; False (``force`` not written) if M is not PD.
    """
    m00 = m01 = m02 = m03 = m04 = m05 = m11 = m12 = m13 = m14 = m15 = m22 = m23 = m24 = m25 = (
        m33
    ) = m34 = m35 = m44 = m45 = m55 = 0.0
    y0 = y1 = y2 = y3 = y4 = y5 = 0.0
    for k in range(g.shape[1]):
        a2 = axes[k] * axes[k]
        ck = centres[k]
        x0, x1, x2, x3, x4, x5 = g[0, k], g[1, k], g[2, k], g[3, k], g[4, k], g[5, k]
        y0 += x0 * ck
        y1 += x1 * ck
        y2 += x2 * ck
        y3 += x3 * ck
        y4 += x4 * ck
        y5 += x5 * ck
        s0 = a2 * x0
        s1 = a2 * x1
        s2 = a2 * x2
        s3 = a2 * x3
        s4 = a2 * x4
        s5 = a2 * x5
        m00 += s0 * x0
        m01 += s0 * x1
        m02 += s0 * x2
        m03 += s0 * x3
        m04 += s0 * x4
        m05 += s0 * x5
        m11 += s1 * x1
        m12 += s1 * x2
        m13 += s1 * x3
        m14 += s1 * x4
        m15 += s1 * x5
        m22 += s2 * x2
        m23 += s2 * x3
        m24 += s2 * x4
        m25 += s2 * x5
        m33 += s3 * x3
        m34 += s3 * x4
        m35 += s3 * x5
        m44 += s4 * x4
        m45 += s4 * x5
        m55 += s5 * x5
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
    y[0], y[1], y[2], y[3], y[4], y[5] = y0, y1, y2, y3, y4, y5
    if not cholesky6(mat, low, rec):
        return False
    solve6(low, rec, y, y)
    for k in range(g.shape[1]):
        acc = 0.0
        for i in range(6):
            acc += g[i, k] * y[i]
        force[k] = centres[k] - axes[k] * axes[k] * acc
    return True


@kernel
def positive(
    g: np.ndarray,
    force: np.ndarray,
    friction: np.ndarray,
    torsional: np.ndarray,
    soft: bool,
    sigma_lb: float,
) -> tuple[float, float, float]:
    """``(min_slack, safety, s_lower)`` of the internal force ``force`` (w m,), verified.

    The residual ``G f`` is recomputed; a correction of length at most ``|G f| / sigma_lb``
    puts f in N(G), moving each slack by at most the Lipschitz constant times that length and
    ``sum f_n`` by at most ``sqrt(m)`` times it.
    """
    m = friction.shape[0]
    w = 4 if soft else 3
    n = g.shape[1]
    res2 = 0.0
    for i in range(6):
        acc = 0.0
        for k in range(n):
            acc += g[i, k] * force[k]
        res2 += acc * acc
    min_slack = math.inf
    lipschitz = 0.0
    fn_sum = 0.0
    for c in range(m):
        mu = friction[c]
        mu1 = mu if mu > 0.0 else 1.0
        ft2 = force[c * w] ** 2 + force[c * w + 1] ** 2
        lead = 1.0
        if soft:
            tau = torsional[c]
            ratio = mu1 / tau if tau > 0.0 else 0.0
            ft2 += (ratio * force[c * w + 3]) ** 2
            lead = max(1.0, ratio)
        lipschitz = max(lipschitz, math.sqrt(mu1 * mu1 + lead * lead))
        fn = force[c * w + 2]
        fn_sum += fn
        min_slack = min(min_slack, mu1 * fn - math.sqrt(ft2))
    delta = math.sqrt(res2) / sigma_lb
    safety = lipschitz * delta
    total = fn_sum + math.sqrt(m) * delta
    s_lower = (min_slack - safety) * m / total if total > 0.0 else -math.inf
    return min_slack, safety, s_lower


@kernel
def support(
    g: np.ndarray,
    cand: np.ndarray,
    sign: float,
    friction: np.ndarray,
    torsional: np.ndarray,
    soft: bool,
    u: np.ndarray,
) -> tuple[float, float]:
    """``(max_i h_i(u), s_upper)`` of the unit direction ``u = sign cand / |cand|`` (into u).

    ``h_i(u)`` is contact i's exact support value (``DESIGN.md``) from ``q = G^T u``;
    ``s_upper = m H / sum_i (H - a_i) / mu_i`` the dual bound (``a_i`` the normal part, mu read
    as 1 without friction; ``-inf`` when the sum is not positive). ``(inf, nan)`` for cand = 0.
    """
    m = friction.shape[0]
    w = 4 if soft else 3
    norm = 0.0
    for i in range(6):
        norm += cand[i] * cand[i]
    norm = math.sqrt(norm)
    if not norm > 0.0:
        return math.inf, math.nan
    for i in range(6):
        u[i] = sign * cand[i] / norm
    hmax = -math.inf
    for c in range(m):
        q0 = q1 = q2 = q3 = 0.0
        for i in range(6):
            q0 += g[i, c * w] * u[i]
            q1 += g[i, c * w + 1] * u[i]
            q2 += g[i, c * w + 2] * u[i]
            if soft:
                q3 += g[i, c * w + 3] * u[i]
        mu = friction[c]
        quad = mu * mu * (q0 * q0 + q1 * q1)
        if soft:
            quad += (torsional[c] * q3) ** 2
        hmax = max(hmax, q2 + math.sqrt(quad))
    den = 0.0
    for c in range(m):
        a = 0.0
        for i in range(6):
            a += g[i, c * w + 2] * u[i]
        mu = friction[c]
        den += (hmax - a) / (mu if mu > 0.0 else 1.0)
    s_upper = m * hmax / den if den > 0.0 else -math.inf
    return hmax, s_upper


@kernel
def support_safety(
    positions: np.ndarray,
    friction: np.ndarray,
    torsional: np.ndarray,
    soft: bool,
    center: np.ndarray,
    gamma: float,
    relative: float,
) -> float:
    """``relative`` times a bound on |h_i(u)| over the contacts, for a unit u.

    The bound is ``(1 + gamma |p_i - c|) (1 + mu_i) (+ gamma mu_t,i)``.
    """
    out = 0.0
    for c in range(friction.shape[0]):
        d2 = 0.0
        for i in range(3):
            d2 += (positions[c, i] - center[i]) ** 2
        scale = (1.0 + math.sqrt(d2) * gamma) * (1.0 + friction[c])
        if soft:
            scale += torsional[c] * gamma
        out = max(out, scale)
    return relative * out


@fast_kernel
def _certify_grasp(
    positions: np.ndarray,
    frames: np.ndarray,
    fr: np.ndarray,
    tor: np.ndarray,
    soft: bool,
    center: np.ndarray,
    gamma: float,
    consts: np.ndarray,
    rounds: int,
    gk: np.ndarray,
    force: np.ndarray,
    direction: np.ndarray,
    scal: np.ndarray,
    work: np.ndarray,
) -> tuple[int, bool]:
    """The certificates of one grasp: ``(code, rank certified)``.

    G, force, direction and scal (see :func:`certify_many`) are filled in place; ``work`` is
    scratch of :data:`WORK` + 4 w m floats.
    """
    floor, tang, alpha, tang_later = consts[0], consts[1], consts[2], consts[3]
    rw_floor, rank_cert, supp_rel = consts[4], consts[5], consts[6]
    m = fr.shape[0]
    w = 4 if soft else 3
    n = m * w
    mat = work[0:36].reshape((6, 6))
    low = work[36:72].reshape((6, 6))
    inv = work[72:108].reshape((6, 6))
    rec = work[108:114]
    y = work[114:120]
    d = work[120:126]
    u = work[126:132]
    axes = work[WORK : WORK + n]
    centres = work[WORK + n : WORK + 2 * n]
    f = work[WORK + 2 * n : WORK + 3 * n]
    weights = work[WORK + 3 * n : WORK + 3 * n + m]
    frame_columns_one(positions, frames, center, gamma, w, gk)
    code = UNDECIDED
    certified = False
    for j in range(7):
        scal[j] = math.nan
    for j in range(6):
        direction[j] = 0.0
    safe_neg = support_safety(positions, fr, tor, soft, center, gamma, supp_rel)
    scal[4] = safe_neg
    for c in range(m):
        weights[c] = 1.0
    best_h = math.inf
    best_upper = math.nan
    sigma_lb = math.nan
    for rnd in range(rounds):
        t = tang if rnd == 0 else tang_later
        for c in range(m):
            wc = weights[c]
            axes[c * w] = t * fr[c] * wc
            axes[c * w + 1] = axes[c * w]
            axes[c * w + 2] = alpha * wc
            centres[c * w] = 0.0
            centres[c * w + 1] = 0.0
            centres[c * w + 2] = wc
            if soft:
                axes[c * w + 3] = t * tor[c] * wc
                centres[c * w + 3] = 0.0
        if not project(gk, axes, centres, mat, low, rec, y, f):
            break
        if rnd == 0:
            # rank: sigma_min(G) / sigma_max(G) >= sqrt(lam_min / lam_max) amin / amax,
            # lam_min(M) >= 1 / |L^-1|_F^2, lam_max(M) <= trace M
            tr, frob2 = trace_inverse_frob2(mat, low, rec, inv)
            amax = 0.0
            amin = math.inf
            for j in range(n):
                amax = max(amax, axes[j])
                if axes[j] > 0.0:
                    amin = min(amin, axes[j])
            if not (frob2 > 0.0 and math.isfinite(frob2)):
                break
            lb = 1.0 / (math.sqrt(frob2) * amax)
            if not lb > rank_cert * (math.sqrt(tr) / amin):
                break
            certified = True
            sigma_lb = lb
            scal[6] = lb
        for j in range(n):
            force[j] = f[j]
        slack, safety, s_lower = positive(gk, f, fr, tor, soft, sigma_lb)
        scal[0], scal[1], scal[2] = slack, safety, s_lower
        # separating directions: -y of every round, and -d (= -G c) in round 0
        h, upper = support(gk, y, -1.0, fr, tor, soft, u)
        if h < best_h:
            best_h, best_upper = h, upper
            for j in range(6):
                direction[j] = u[j]
        if rnd == 0:
            for i in range(6):
                acc = 0.0
                for c in range(m):
                    acc += gk[i, c * w + 2]
                d[i] = acc
            h, upper = support(gk, d, -1.0, fr, tor, soft, u)
            if h < best_h:
                best_h, best_upper = h, upper
                for j in range(6):
                    direction[j] = u[j]
        scal[3] = best_h
        if s_lower > floor:
            code = POSITIVE
            break
        if best_h < -safe_neg:
            code = NEGATIVE
            scal[5] = best_upper
            break
        # re-centre each ellipsoid at the normal force just found (affine scaling)
        total = 0.0
        for c in range(m):
            total += f[c * w + 2]
        least = rw_floor * total / m
        wsum = 0.0
        for c in range(m):
            weights[c] = max(f[c * w + 2], least)
            wsum += weights[c]
        for c in range(m):
            weights[c] *= m / wsum
    return code, certified


@fast_kernel
def certify_many(
    positions: np.ndarray,
    frames: np.ndarray,
    friction: np.ndarray,
    torsional: np.ndarray,
    soft: bool,
    center: np.ndarray,
    gamma: np.ndarray,
    consts: np.ndarray,
    rounds: int,
    decided: np.ndarray,
    rank_certified: np.ndarray,
    g: np.ndarray,
    force: np.ndarray,
    scal: np.ndarray,
    direction: np.ndarray,
) -> None:
    """The cascade's certificates of b grasps (``cascade.certify``; outputs filled in place).

    ``consts`` = (floor, tangential, alpha, tangential of the later rounds, reweight floor,
    rank certify, support safety). ``scal`` (b, 7) receives ``min_slack, safety, s_lower,
    max_support, support_safety, s_upper, sigma_lb`` (s_upper nan unless decided negative,
    sigma_lb nan unless rank 6 is certified).
    """
    b, m = friction.shape
    w = 4 if soft else 3
    work = np.empty(WORK + 4 * w * m)
    for k in range(b):
        code, certified = _certify_grasp(
            positions[k],
            frames[k],
            friction[k],
            torsional[k] if soft else torsional[0],
            soft,
            center[k],
            gamma[k],
            consts,
            rounds,
            g[k],
            force[k],
            direction[k],
            scal[k],
            work,
        )
        decided[k] = code
        rank_certified[k] = certified


@fast_kernel
def certify_one(
    positions: np.ndarray,
    frames: np.ndarray,
    friction: np.ndarray,
    torsional: np.ndarray,
    soft: bool,
    center: np.ndarray,
    gamma: float,
    consts: np.ndarray,
    rounds: int,
    out: np.ndarray,
) -> None:
    """:func:`certify_many` for one grasp, every answer in ``out`` (one array, few allocations).

    ``out`` (9 + 6 + w m,): code, rank certified (1.0 or 0.0), the seven values of ``scal``,
    the direction, the force.
    """
    m = friction.shape[0]
    w = 4 if soft else 3
    work = np.empty(WORK + 4 * w * m)
    gk = np.empty((6, w * m))
    code, certified = _certify_grasp(
        positions,
        frames,
        friction,
        torsional,
        soft,
        center,
        gamma,
        consts,
        rounds,
        gk,
        out[15:],
        out[9:15],
        out[2:9],
        work,
    )
    out[0] = code
    out[1] = 1.0 if certified else 0.0
