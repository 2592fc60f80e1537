"""Compiled kernel of the batched interior-point method, one grasp at a time (numba; not a check).

The iteration, the start and the certificates of :mod:`graspbench.methods._ipm` (its module
docstring states them), written per grasp: cone vectors are flat ``(w m,)`` arrays, contact c's
cone at ``[c w, (c + 1) w)`` with its axis at offset :data:`AXIS`; A is (6, w m). Every grasp
iterates on its own until a verified certificate holds, its step breaks down, its gap stalls or
``max_iter`` is reached; the certificates are checked by the verification kernels of
:mod:`graspbench.methods._jit_cascade`, from G and the end points alone.
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_cascade import positive, support, support_safety
from graspbench.methods._jit_linalg import (
    cholesky6,
    fast_inline,
    fast_kernel,
    gram6,
    kernel,
    solve6,
)

#: the cone's axis coordinate within a contact's block (the frame coordinates t1, t2, n[, tau])
AXIS = 2


@fast_inline
def _cone_dot(x: np.ndarray, y: np.ndarray, o: int, w: int) -> float:
    acc = 0.0
    for k in range(w):
        acc += x[o + k] * y[o + k]
    return acc


@fast_inline
def _cone_jdot(x: np.ndarray, y: np.ndarray, o: int, w: int) -> float:
    """``x^T J y`` of one cone (J: +1 on the axis, -1 elsewhere)."""
    acc = x[o + AXIS] * y[o + AXIS]
    for k in range(w):
        if k != AXIS:
            acc -= x[o + k] * y[o + k]
    return acc


@fast_inline
def _scale(
    v: np.ndarray, beta: np.ndarray, x: np.ndarray, out: np.ndarray, m: int, w: int, inverse: bool
) -> None:
    """``out = W x`` (or ``W^-1 x``), ``W = beta (2 v v^T - J)`` per cone (Nesterov-Todd)."""
    for c in range(m):
        o = c * w
        vx = v[o + AXIS] * x[o + AXIS]
        for k in range(w):
            if k != AXIS:
                vx += (-v[o + k] if inverse else v[o + k]) * x[o + k]
        vx2 = 2.0 * vx
        f = 1.0 / beta[c] if inverse else beta[c]
        for k in range(w):
            if k == AXIS:
                out[o + k] = (vx2 * v[o + k] - x[o + k]) * f
            else:
                vk = -v[o + k] if inverse else v[o + k]
                out[o + k] = (vx2 * vk + x[o + k]) * f


@fast_inline
def _times(a: np.ndarray, z: np.ndarray, out: np.ndarray) -> None:
    """``out = A z`` (6,)."""
    for i in range(6):
        acc = 0.0
        for j in range(a.shape[1]):
            acc += a[i, j] * z[j]
        out[i] = acc


@fast_inline
def _transposed(a: np.ndarray, y: np.ndarray, out: np.ndarray) -> None:
    """``out = A^T y`` (w m,)."""
    for j in range(a.shape[1]):
        acc = 0.0
        for i in range(6):
            acc += a[i, j] * y[i]
        out[j] = acc


@fast_inline
def _max_step(z: np.ndarray, dz: np.ndarray, m: int, w: int) -> float:
    """The largest alpha with ``z + alpha dz`` in every cone (inf if unbounded)."""
    out = math.inf
    for c in range(m):
        o = c * w
        qa = _cone_jdot(dz, dz, o, w)
        qb = _cone_jdot(z, dz, o, w)
        qc = _cone_jdot(z, z, o, w)
        disc = qb * qb - qa * qc
        den = -qb + math.sqrt(max(disc, 0.0))
        if disc >= 0.0 and den > 0.0:
            out = min(out, qc / den)
    return out


@fast_inline
def _circ(x: np.ndarray, y: np.ndarray, out: np.ndarray, m: int, w: int) -> None:
    """``out -= x o y``, the Jordan product per cone (axis coordinate ``x^T y``)."""
    for c in range(m):
        o = c * w
        xa, ya = x[o + AXIS], y[o + AXIS]
        for k in range(w):
            if k != AXIS:
                out[o + k] -= xa * y[o + k] + ya * x[o + k]
        out[o + AXIS] -= _cone_dot(x, y, o, w)


@fast_inline
def _uncirc(lam: np.ndarray, r: np.ndarray, out: np.ndarray, m: int, w: int) -> None:
    """``out``: the solution x of ``lam o x = r`` per cone (lam in the cone's interior)."""
    for c in range(m):
        o = c * w
        a = lam[o + AXIS]
        r0 = r[o + AXIS]
        ur = _cone_dot(lam, r, o, w) - a * r0
        x0 = (a * r0 - ur) / _cone_jdot(lam, lam, o, w)
        for k in range(w):
            if k != AXIS:
                out[o + k] = (r[o + k] - lam[o + k] * x0) / a
        out[o + AXIS] = x0


@fast_kernel
def _directions(
    a: np.ndarray,
    v: np.ndarray,
    beta: np.ndarray,
    low: np.ndarray,
    rec: np.ndarray,
    low_aa: np.ndarray,
    rec_aa: np.ndarray,
    r_p: np.ndarray,
    r_d: np.ndarray,
    q: np.ndarray,
    dz: np.ndarray,
    dw: np.ndarray,
    dy: np.ndarray,
    t1: np.ndarray,
    t2: np.ndarray,
    s6: np.ndarray,
    m: int,
    w: int,
) -> None:
    """``(dz, dw, dy)`` of ``A dz = r_p``, ``A^T dy + dw = r_d``, ``W^-1 dz + W dw = q``."""
    n = m * w
    _scale(v, beta, q, dz, m, w, False)  # dz holds W q for now
    _scale(v, beta, r_d, t1, m, w, False)
    _scale(v, beta, t1, t2, m, w, False)  # W^2 r_d
    for j in range(n):
        t2[j] -= dz[j]
    _times(a, t2, s6)
    for i in range(6):
        s6[i] += r_p[i]
    solve6(low, rec, s6, dy)
    _transposed(a, dy, dw)
    for j in range(n):
        dw[j] = r_d[j] - dw[j]
    _scale(v, beta, dw, t1, m, w, False)
    _scale(v, beta, t1, t2, m, w, False)  # W^2 dw
    for j in range(n):
        dz[j] -= t2[j]
    # put the step back onto A dz = r_p (the normal equations lose that near the optimum)
    _times(a, dz, s6)
    for i in range(6):
        s6[i] = r_p[i] - s6[i]
    solve6(low_aa, rec_aa, s6, s6)
    _transposed(a, s6, t1)
    for j in range(n):
        dz[j] += t1[j]


@kernel
def _certify(
    g: np.ndarray,
    fr: np.ndarray,
    tor: np.ndarray,
    soft: bool,
    z: np.ndarray,
    y: np.ndarray,
    p_scale: np.ndarray,
    keep: np.ndarray,
    inv_mu: np.ndarray,
    total: float,
    sigma_lb: float,
    safe_neg: float,
    floor: float,
    gap: float,
    band: float,
    force: np.ndarray,
    u: np.ndarray,
    u2: np.ndarray,
) -> tuple[bool, bool, float, float, float]:
    """``(decided, force_closure, s, s_lower, s_upper)`` of the end points z, y, verified.

    ``force`` receives the internal force scaled to ``sum f_n = m``, ``u`` the direction.
    """
    m = fr.shape[0]
    w = 4 if soft else 3
    s = float(m)
    for c in range(m):
        s -= inv_mu[c] * z[c * w + AXIS]
    s /= total
    fn = 0.0
    for c in range(m):
        for k in range(w):
            j = c * w + k
            if k == AXIS:
                force[j] = (z[j] + s) * inv_mu[c] * keep[j]
                fn += force[j]
            else:
                force[j] = z[j] * p_scale[j] * keep[j]
    _, _, s_lower = positive(g, force, fr, tor, soft, sigma_lb)
    h, s_upper = support(g, y, 1.0, fr, tor, soft, u)
    h2, upper2 = support(g, y, -1.0, fr, tor, soft, u2)
    if h2 < h:
        h, s_upper = h2, upper2
        for i in range(6):
            u[i] = u2[i]
    if math.isnan(s_upper):  # y = 0 (no step taken yet): no dual bound
        s_upper = math.inf
    s = min(max(s, s_lower), s_upper)
    pos = s_lower > floor
    neg = (h < -safe_neg and s_upper < -floor) or (band >= 0.0 and s_upper <= band)
    if gap >= 0.0:
        tight = s_upper - s_lower <= gap
        pos = pos and tight
        neg = neg and tight
    for j in range(m * w):
        force[j] *= m / fn
    return pos or neg, pos, s, s_lower, s_upper


@fast_kernel
def solve_many(
    positions: np.ndarray,
    friction: np.ndarray,
    torsional: np.ndarray,
    soft: bool,
    center: np.ndarray,
    gamma: np.ndarray,
    g: np.ndarray,
    sigma_lb: np.ndarray,
    consts: np.ndarray,
    max_iter: int,
    rows: np.ndarray,
    decided: np.ndarray,
    force_closure: np.ndarray,
    scal: np.ndarray,
    iterations: np.ndarray,
    force: np.ndarray,
    direction: np.ndarray,
) -> None:
    """Certified answers of the grasps ``rows`` (``_ipm.solve_certified``; outputs in place).

    The inputs hold every grasp, the outputs one row per entry of ``rows``. ``g`` (B, 6, w m)
    the grasp matrices over every frame (unmasked); ``consts`` = (floor, gap (negative: none),
    stall, to-boundary fraction, support safety, band (negative: none), the start's shift);
    ``scal`` (len(rows), 3) receives ``s, s_lower, s_upper``. Grasps whose ``sigma_lb`` is not
    finite are left undecided.
    """
    floor, gap, stall, to_boundary, supp_rel = consts[0], consts[1], consts[2], consts[3], consts[4]
    band, shift = consts[5], consts[6]
    m = friction.shape[1]
    b = rows.shape[0]
    w = 4 if soft else 3
    n = m * w
    gm = np.empty((6, n))
    a = np.empty((6, n))
    x = np.empty((6, n))
    keep = np.empty(n)
    p_scale = np.empty(n)
    cvec = np.empty(n)
    inv_mu = np.empty(m)
    bvec = np.empty(6)
    ghat = np.empty(6)
    mat = np.empty((6, 6))
    low = np.empty((6, 6))
    rec = np.empty(6)
    low_aa = np.empty((6, 6))
    rec_aa = np.empty(6)
    z = np.empty(n)
    wv = np.empty(n)
    y = np.empty(6)
    v = np.empty(n)
    beta = np.empty(m)
    lam = np.empty(n)
    r_p = np.empty(6)
    r_d = np.empty(n)
    q = np.empty(n)
    dz = np.empty(n)
    dw = np.empty(n)
    dy = np.empty(6)
    dza = np.empty(n)
    dwa = np.empty(n)
    t1 = np.empty(n)
    t2 = np.empty(n)
    t3 = np.empty(n)
    s6 = np.empty(6)
    u2 = np.empty(6)
    for k in range(b):
        decided[k] = False
        force_closure[k] = False
        scal[k, 0], scal[k, 1], scal[k, 2] = math.nan, -math.inf, math.inf
        iterations[k] = 0
        for j in range(n):
            force[k, j] = math.nan
        for i in range(6):
            direction[k, i] = math.nan
        r = rows[k]
        if not math.isfinite(sigma_lb[r]):
            continue
        fr = friction[r]
        tor = torsional[r] if soft else torsional[0]
        # the problem min c^T z s.t. A z = b, z in K (the _ipm module docstring)
        total = 0.0
        for c in range(m):
            mu1 = fr[c] if fr[c] > 0.0 else 1.0
            inv_mu[c] = 1.0 / mu1
            total += inv_mu[c]
            for kk in range(w):
                j = c * w + kk
                keep[j] = 1.0
                p_scale[j] = 1.0
                cvec[j] = 0.0
            keep[c * w] = keep[c * w + 1] = 1.0 if fr[c] > 0.0 else 0.0
            p_scale[c * w + AXIS] = 0.0
            cvec[c * w + AXIS] = inv_mu[c]
            if soft:
                has_tau = tor[c] > 0.0
                keep[c * w + 3] = 1.0 if has_tau else 0.0
                p_scale[c * w + 3] = tor[c] / mu1 if has_tau else 1.0
        for i in range(6):
            acc = 0.0
            for c in range(m):
                acc += g[r, i, c * w + AXIS] * inv_mu[c]
            ghat[i] = acc
            bvec[i] = -(m / total) * acc
            for j in range(n):
                gm[i, j] = g[r, i, j] * keep[j]
                a[i, j] = gm[i, j] * p_scale[j]
            for c in range(m):
                a[i, c * w + AXIS] = gm[i, c * w + AXIS] * inv_mu[c]
            for j in range(n):
                a[i, j] -= acc * cvec[j] / total
        gram6(a, mat)
        if not cholesky6(mat, low_aa, rec_aa):
            continue
        # start: the least-norm solution of A z = b, moved along the cone axes
        solve6(low_aa, rec_aa, bvec, s6)
        _transposed(a, s6, z)
        need = -math.inf
        for c in range(m):
            o = c * w
            za = z[o + AXIS]
            need = max(need, math.sqrt(_cone_dot(z, z, o, w) - za * za) - za)
        for c in range(m):
            z[c * w + AXIS] += need + shift
        for j in range(n):
            wv[j] = cvec[j]
        for i in range(6):
            y[i] = 0.0
        safe_neg = support_safety(positions[r], fr, tor, soft, center[r], gamma[r], supp_rel)
        for it in range(1, max_iter + 1):
            # ---- one Mehrotra predictor-corrector step with Nesterov-Todd scaling
            _times(a, z, r_p)
            for i in range(6):
                r_p[i] = bvec[i] - r_p[i]
            _transposed(a, y, r_d)
            for j in range(n):
                r_d[j] = cvec[j] - wv[j] - r_d[j]
            for c in range(m):
                o = c * w
                dzn = math.sqrt(_cone_jdot(z, z, o, w))
                dwn = math.sqrt(_cone_jdot(wv, wv, o, w))
                zw = 0.0
                for kk in range(w):
                    zw += (z[o + kk] / dzn) * (wv[o + kk] / dwn)
                gamma2 = 2.0 * math.sqrt(0.5 * (1.0 + zw))
                for kk in range(w):
                    zb = z[o + kk] / dzn
                    wb = wv[o + kk] / dwn
                    v[o + kk] = (zb + wb if kk == AXIS else zb - wb) / gamma2
                v[o + AXIS] += 1.0
                norm = math.sqrt(2.0 * v[o + AXIS])
                for kk in range(w):
                    v[o + kk] /= norm
                beta[c] = math.sqrt(dzn / dwn)
            _scale(v, beta, wv, lam, m, w, False)
            for i in range(6):  # the rows of A W
                for c in range(m):
                    o = c * w
                    vx2 = 0.0
                    for kk in range(w):
                        vx2 += a[i, o + kk] * v[o + kk]
                    vx2 *= 2.0
                    for kk in range(w):
                        if kk == AXIS:
                            x[i, o + kk] = (vx2 * v[o + kk] - a[i, o + kk]) * beta[c]
                        else:
                            x[i, o + kk] = (vx2 * v[o + kk] + a[i, o + kk]) * beta[c]
            gram6(x, mat)
            ok = cholesky6(mat, low, rec)
            alpha = 0.0
            if ok:
                mu = 0.0
                for j in range(n):
                    mu += lam[j] * lam[j]
                mu /= m
                for j in range(n):
                    q[j] = -lam[j]
                _directions(
                    a, v, beta, low, rec, low_aa, rec_aa, r_p, r_d, q, dz, dw, dy, t1, t2, s6, m, w
                )
                _scale(v, beta, dz, dza, m, w, True)
                _scale(v, beta, dw, dwa, m, w, False)
                alpha_a = min(1.0, min(_max_step(lam, dza, m, w), _max_step(lam, dwa, m, w)))
                acc = 0.0
                for j in range(n):
                    acc += (lam[j] + alpha_a * dza[j]) * (lam[j] + alpha_a * dwa[j])
                sigma = min(max(acc / m / mu, 0.0), 1.0) ** 3
                for j in range(n):
                    t3[j] = 0.0
                _circ(lam, lam, t3, m, w)
                _circ(dza, dwa, t3, m, w)
                for c in range(m):
                    t3[c * w + AXIS] += sigma * mu
                _uncirc(lam, t3, q, m, w)
                _directions(
                    a, v, beta, low, rec, low_aa, rec_aa, r_p, r_d, q, dz, dw, dy, t1, t2, s6, m, w
                )
                _scale(v, beta, dz, dza, m, w, True)
                _scale(v, beta, dw, dwa, m, w, False)
                reach = min(_max_step(lam, dza, m, w), _max_step(lam, dwa, m, w))
                alpha = min(1.0, to_boundary * reach)
                ok = math.isfinite(alpha)
                for j in range(n):
                    ok = ok and math.isfinite(dz[j]) and math.isfinite(dw[j])
                for i in range(6):
                    ok = ok and math.isfinite(dy[i])
            if ok:
                for j in range(n):
                    z[j] += alpha * dz[j]
                    wv[j] += alpha * dw[j]
                for i in range(6):
                    y[i] += alpha * dy[i]
            iterations[k] = it
            # ---- a certificate can hold once the gap is below |s|; past stall it will not
            duality = 0.0
            for j in range(n):
                duality += z[j] * wv[j]
            duality /= total
            s = float(m)
            for c in range(m):
                s -= inv_mu[c] * z[c * w + AXIS]
            s /= total
            near = ok and duality < abs(s)
            stalled = duality <= stall
            last = it == max_iter
            if not (near or last or not ok or stalled):
                continue
            dec, fc, s_c, lo, hi = _certify(
                gm,
                fr,
                tor,
                soft,
                z,
                y,
                p_scale,
                keep,
                inv_mu,
                total,
                sigma_lb[r],
                safe_neg,
                floor,
                gap,
                band,
                force[k],
                direction[k],
                u2,
            )
            decided[k], force_closure[k] = dec, fc
            scal[k, 0], scal[k, 1], scal[k, 2] = s_c, lo, hi
            if dec or not ok or stalled:
                break
