"""A batched interior-point method for many force-closure SOCPs at once, with certified answers.

The SOCP is that of :mod:`graspbench.methods.socp` (Murray, Li & Sastry 1994, Prop. 5.2):

    s* = max s  s.t.  G f = 0,  sum_i f_n,i = m,  |f_t,i| <= mu_i f_n,i - s

(soft finger ``|(f_t,i, (mu_i / mu_t,i) tau_i)| <= mu_i f_n,i - s``; without friction ``mu_i``
is read as 1, as in ``socp``). Every grasp of a batch gets the same cone structure: one Lorentz
cone of dimension w (3 for point contacts, 4 for soft fingers) per contact, with cone variables
``z_i = (f_t,i, mu_i f_n,i - s[, (mu_i / mu_t,i) tau_i])`` (the cone's axis third, as
the frame coordinates ``t1, t2, n[, tau]``). A component outside the contact's
wrench basis (the tangential force of a frictionless contact, the torsion without torsional
friction) keeps its cone coordinate but has a zero column in the constraints: it only enlarges
the cone, and shrinking it to 0 keeps any feasible point feasible, so s* is unchanged. With
``s`` eliminated through ``sum f_n = m`` (``s = (m - c^T z) / sum_i 1/mu_i``) the problem is
``min c^T z  s.t.  A z = b, z in K`` with A of 6 rows (the rows of ``G f = 0``).

Nothing of the iteration is trusted: an answer is certified from its end points alone, with the
verified certificates of :mod:`graspbench.methods.cascade`:

- the primal point gives an internal force whose residual ``G f`` is recomputed, corrected into
  N(G) with a bound from ``sigma_min(G)`` (bounded from below through the eigenvalues of
  ``G G^T``, less ``1e-12 trace``) and whose verified smallest cone slack gives ``s_lower <= s*``;
- the dual point y gives the wrench direction u = +-y / |y| and the dual bound
  ``s_upper = m H / sum_i (H - a_i) / mu_i >= s*`` (weak duality at the dual point optimal along
  u, valid for every sign of ``H = max_i h_i(u)``); ``H < -safety`` (the support margin of
  ``cascade``) proves that no internal force exists at all.

A grasp counts as decided when ``s_lower > floor`` (force closure), or ``H < -safety`` and
``s_upper < -floor`` (no force closure); the iteration stops there (the verdict needs no more),
unless a ``gap`` is asked for (then also ``s_upper - s_lower <= gap``). Everything else (no
certificate within the iterations, a stalled gap, |s*| within the band, singular systems, a
rank question: ``sigma_min(G)`` not bounded away from 0) is left undecided, for the caller to
hand to Clarabel. The step is Mehrotra's predictor-corrector with Nesterov-Todd scaling (as in
CVXOPT, Vandenberghe 2010), started from a strictly feasible primal point (the least-norm
internal force with ``sum f_n = m`` and a low enough s) and the dual point ``y = 0`` (the dual
slack is then c, inside every cone); each step solves one 6 x 6 system per grasp (the normal
equations ``A W^2 A^T``), all with one batched inverse.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import NDArray

from graspbench.methods import cascade as _cascade

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: a grasp whose duality gap (in units of s) is this small and still uncertified is handed on
STALL = 1e-12
#: Newton iterations at most
MAX_ITER = 40
#: the fraction of the step to the cone boundary
TO_BOUNDARY = 0.99
#: the cone's axis coordinate in a cone vector (the frame coordinates t1, t2, n[, tau])
AXIS = 2
#: the eigenvalue bound for sigma_min(G) loses this times trace(G G^T) to rounding
EIG_SAFETY = 1e-12


class IpmAnswer:
    """Certified answers for b grasps (every array has leading dimension b).

    Attributes
    ----------
    decided : (b,) a certificate holds (else: hand the grasp on).
    force_closure : (b,) the certified verdict where ``decided``.
    s_star : (b,) the primal value s of the last iterate, clipped to ``[s_lower, s_upper]``.
    s_lower, s_upper : (b,) the verified bounds on s* (-inf / +inf where none was found).
    iterations : (b,) Newton iterations spent.
    force : (b, w m) the last primal point's internal force in frame coordinates ``(f_t1, f_t2,
        f_n[, tau])`` per contact, scaled to ``sum f_n = m`` (uncorrected; ``s_lower`` allows
        for its residual).
    direction : (b, 6) the unit wrench direction u of the dual bound (``h_i(u) < 0`` for all i
        where the verdict is a certified "no").
    """

    decided: BoolArray
    force_closure: BoolArray
    s_star: FloatArray
    s_lower: FloatArray
    s_upper: FloatArray
    iterations: NDArray[np.int64]
    force: FloatArray
    direction: FloatArray


class _Problem:
    """``min c^T z  s.t.  A z = b, z in K`` of b grasps; z (b, m, w), A (b, 6, m, w)."""

    def __init__(
        self,
        g: FloatArray,
        friction: FloatArray,
        torsional: FloatArray | None,
    ) -> None:
        nb, m = friction.shape
        w = 3 if torsional is None else 4
        self.nb, self.m, self.w = nb, m, w
        self.mu1 = np.where(friction > 0, friction, 1.0)
        self.total = np.sum(1.0 / self.mu1, axis=1)  # S = sum 1 / mu_i
        keep = np.ones((nb, m, w))
        keep[:, :, 0] = keep[:, :, 1] = friction > 0
        inv_r = np.ones((nb, m))
        if torsional is not None:
            has_tau = torsional > 0
            keep[:, :, 3] = has_tau
            inv_r = np.where(has_tau, np.where(has_tau, torsional, 1.0) / self.mu1, 1.0)
        self.keep = keep
        # the masked G over the frame columns (t1, t2, n[, tau]) of every contact
        self.g = g * keep.reshape(nb, 1, m * w)
        g4 = self.g.reshape(nb, 6, m, w)
        # f = P z + p0: f_t = z_t, f_n = (z_n + s) / mu, tau = z_tau / r, s = (m - c^T z) / S
        self.p_scale = np.ones((nb, m, w))  # f component per z component (f_n apart)
        self.p_scale[:, :, 2] = 0.0
        if torsional is not None:
            self.p_scale[:, :, 3] = inv_r
        self.c = np.zeros((nb, m, w))
        self.c[:, :, 2] = 1.0 / self.mu1
        gn = g4[:, :, :, 2] / self.mu1[:, None, :]  # (b, 6, m): G_n,i / mu_i
        ghat = gn.sum(axis=2)  # (b, 6)
        a = g4 * self.p_scale[:, None, :, :]
        a[:, :, :, 2] = gn
        a -= ghat[:, :, None, None] * self.c[:, None, :, :] / self.total[:, None, None, None]
        self.a = a
        self.b = -(m / self.total)[:, None] * ghat
        self.a_t = np.ascontiguousarray(a.transpose(0, 2, 1, 3))  # (b, m, 6, w)
        # A^T (A A^T)^-1: puts a step back onto A dz = r_p (the normal equations lose that
        # precision as the scaling grows ill-conditioned near the optimum)
        a2 = a.reshape(nb, 6, m * w)
        self.pinv = a2.transpose(0, 2, 1) @ _inverse(a2 @ a2.transpose(0, 2, 1))
        jsign = -np.ones(w)
        jsign[AXIS] = 1.0
        self.jsign = jsign

    def take(self, idx: NDArray[np.intp]) -> _Problem:
        out = object.__new__(_Problem)
        out.nb, out.m, out.w = idx.size, self.m, self.w
        for name in ("mu1", "total", "keep", "g", "p_scale", "c", "a", "a_t", "pinv", "b"):
            setattr(out, name, getattr(self, name)[idx])
        out.jsign = self.jsign
        return out

    def objective(self, z: FloatArray) -> FloatArray:
        return np.asarray(np.sum(self.c * z, axis=(1, 2)))

    def s_of(self, z: FloatArray) -> FloatArray:
        return (self.m - self.objective(z)) / self.total

    def force(self, z: FloatArray) -> FloatArray:
        """(b, m w) frame forces ``(f_t1, f_t2, f_n[, tau])`` of cone points z."""
        f = z * self.p_scale
        f[:, :, 2] = (z[:, :, 2] + self.s_of(z)[:, None]) / self.mu1
        return np.asarray((f * self.keep).reshape(self.nb, -1))


def _start(pr: _Problem) -> FloatArray:
    """A strictly feasible z: the least-norm solution of A z = b, moved along the cone axes."""
    a2 = pr.a.reshape(pr.nb, 6, -1)
    gram = a2 @ a2.transpose(0, 2, 1)
    y = _solve(gram, pr.b)
    z = (a2.transpose(0, 2, 1) @ y[:, :, None]).reshape(pr.nb, pr.m, pr.w)
    # lowering s by beta raises every axis coordinate by beta and keeps A z = b
    need = np.sqrt(np.sum(z * z, axis=2) - z[:, :, 2] ** 2) - z[:, :, 2]
    beta = need.max(axis=1) + 1.0
    z[:, :, 2] += beta[:, None]
    return z


def _solve(mat: FloatArray, rhs: FloatArray) -> FloatArray:
    """(b, k) solutions of b k x k systems; nan for a singular one."""
    try:
        return np.asarray(np.linalg.solve(mat, rhs[:, :, None])[:, :, 0])
    except np.linalg.LinAlgError:
        out = np.full(rhs.shape, np.nan)
        for k in range(mat.shape[0]):
            try:
                out[k] = np.linalg.solve(mat[k], rhs[k])
            except np.linalg.LinAlgError:
                continue
        return out


def _max_step(z: FloatArray, dz: FloatArray, jsign: FloatArray) -> FloatArray:
    """(b,) the largest alpha with z + alpha dz in every cone (inf if unbounded)."""
    qa = _jdot(dz, dz, jsign)
    qb = _jdot(z, dz, jsign)
    qc = _jdot(z, z, jsign)
    disc = qb * qb - qa * qc
    with np.errstate(invalid="ignore", divide="ignore"):
        den = -qb + np.sqrt(np.maximum(disc, 0.0))
        alpha = np.where((disc >= 0) & (den > 0), qc / den, np.inf)
    return np.asarray(alpha.min(axis=1))


def _dot(x: FloatArray, y: FloatArray) -> FloatArray:
    """(b, m) ``x^T y`` per cone (einsum: a sum over a short last axis is slow in numpy)."""
    return np.asarray(np.einsum("bmw,bmw->bm", x, y))


def _jdot(x: FloatArray, y: FloatArray, jsign: FloatArray) -> FloatArray:
    """(b, m) ``x^T J y`` per cone."""
    return _dot(x * jsign, y)


def _circ(x: FloatArray, y: FloatArray) -> FloatArray:
    """The Jordan product ``x o y`` per cone (axis coordinate ``x^T y``)."""
    out = x[:, :, AXIS, None] * y + y[:, :, AXIS, None] * x
    out[:, :, AXIS] = _dot(x, y)
    return np.asarray(out)


def _uncirc(lam: FloatArray, r: FloatArray, jsign: FloatArray) -> FloatArray:
    """The solution x of ``lam o x = r`` per cone (lam in the cone's interior)."""
    a = lam[:, :, AXIS]
    r0 = r[:, :, AXIS]
    ur = _dot(lam, r) - a * r0
    x0 = (a * r0 - ur) / _jdot(lam, lam, jsign)
    x = (r - lam * x0[:, :, None]) / a[:, :, None]
    x[:, :, AXIS] = x0
    return np.asarray(x)


class _Scaling:
    """Nesterov-Todd scaling per cone, ``W = beta (2 v v^T - J)`` with ``W w = W^-1 z``.

    Kept as ``(v, beta)`` (b, m, w) and (b, m, 1): every product is a few elementwise operations.
    """

    def __init__(self, z: FloatArray, w: FloatArray, jsign: FloatArray) -> None:
        dz = np.sqrt(_jdot(z, z, jsign))
        dw = np.sqrt(_jdot(w, w, jsign))
        zb = z / dz[:, :, None]
        wb = w / dw[:, :, None]
        gamma = np.sqrt(0.5 * (1.0 + _dot(zb, wb)))
        v = (zb + wb * jsign) / (2.0 * gamma[:, :, None])  # the scaling point, det 1
        v[:, :, AXIS] += 1.0
        self.v = v / np.sqrt(2.0 * v[:, :, AXIS, None])
        self.jv = self.v * jsign
        self.beta = np.sqrt(dz / dw)[:, :, None]
        self.jsign = jsign

    def times(self, x: FloatArray) -> FloatArray:
        """W x per cone."""
        vx = _dot(self.v, x)[:, :, None]
        return np.asarray(self.beta * (2.0 * vx * self.v - self.jsign * x))

    def solve(self, x: FloatArray) -> FloatArray:
        """W^-1 x per cone."""
        vx = _dot(self.jv, x)[:, :, None]
        return np.asarray((2.0 * vx * self.jv - self.jsign * x) / self.beta)

    def columns(self, a_t: FloatArray) -> FloatArray:
        """(b, m, 6, w) A_i W_i from A_i (b, m, 6, w)."""
        av = np.einsum("bmkw,bmw->bmk", a_t, self.v)
        beta = self.beta[:, :, :, None]
        return np.asarray(
            beta * (2.0 * av[:, :, :, None] * self.v[:, :, None, :] - a_t * self.jsign)
        )


def _certify(
    pr: _Problem,
    gr: Any,
    z: FloatArray,
    y: FloatArray,
    sigma_lb: FloatArray,
    support_safety: FloatArray,
    floor: float,
    gap: float | None,
) -> tuple[BoolArray, BoolArray, FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]:
    """``(decided, force_closure, s, s_lower, s_upper, force, direction)`` of z, y, verified."""
    force = pr.force(z)
    _, _, s_lower = _cascade._positive(gr, force, sigma_lb)
    h, u, s_upper = _cascade._negative(gr, (y, -y))
    s = np.clip(pr.s_of(z), s_lower, s_upper)
    positive = s_lower > floor
    negative = (h < -support_safety) & (s_upper < -floor)
    if gap is not None:
        tight = s_upper - s_lower <= gap
        positive &= tight
        negative &= tight
    fn = force.reshape(pr.nb, pr.m, pr.w)[:, :, AXIS].sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        force = force * (pr.m / fn)[:, None]
    return positive | negative, positive, s, s_lower, s_upper, force, u


def solve_certified(
    positions: FloatArray,
    frames: FloatArray,
    friction: FloatArray,
    torsional: FloatArray | None,
    center: FloatArray,
    gamma: FloatArray,
    *,
    floor: float,
    gap: float | None = None,
    max_iter: int = MAX_ITER,
) -> IpmAnswer:
    """Certified s* of b grasps of m contacts (arrays as :func:`cascade.certify`).

    Parameters
    ----------
    positions : (b, m, 3) [m]; frames : (b, m, 3, 3) columns t1 t2 n; friction : (b, m);
    torsional : (b, m) torsional friction [m] of soft fingers, or None for point contacts;
    center : (b, 3) [m]; gamma : (b,) torque scale [1/m];
    floor : the band: a verdict needs ``s_lower > floor`` or ``s_upper < -floor``;
    gap : if given, a verdict also needs ``s_upper - s_lower <= gap`` (s* to that accuracy);
        by default the iteration stops at the first certificate;
    max_iter : Newton iterations at most.
    """
    nb, m = friction.shape
    g = _cascade.frame_columns(positions, frames, center, gamma, torsional is not None)
    pr = _Problem(g, friction, torsional)
    gr = _cascade._Grasps(pr.g, friction, torsional)
    # sigma_min(G) from below: the smallest eigenvalue of G G^T less a rounding allowance
    gram = pr.g @ pr.g.transpose(0, 2, 1)
    lam = np.linalg.eigvalsh(gram)
    low = lam[:, 0] - EIG_SAFETY * np.trace(gram, axis1=1, axis2=2)
    sigma_lb = np.where(low > 0, np.sqrt(np.maximum(low, 0.0)), np.nan)
    support_safety = _cascade.support_safety(positions, friction, torsional, center, gamma)

    out = IpmAnswer()
    out.decided = np.zeros(nb, dtype=bool)
    out.force_closure = np.zeros(nb, dtype=bool)
    out.s_star = np.full(nb, np.nan)
    out.s_lower = np.full(nb, -np.inf)
    out.s_upper = np.full(nb, np.inf)
    out.iterations = np.zeros(nb, dtype=np.int64)
    out.force = np.full((nb, m * (3 if torsional is None else 4)), np.nan)
    out.direction = np.full((nb, 6), np.nan)

    active = np.flatnonzero(np.isfinite(sigma_lb))
    if active.size == 0:
        return out
    pr = pr.take(active) if active.size < nb else pr
    z = _start(pr)
    w = np.array(pr.c)  # y = 0: the dual slack c, inside every cone
    y = np.zeros((active.size, 6))
    for it in range(1, max_iter + 1):
        z, w, y, ok = _iterate(pr, z, w, y)
        out.iterations[active] = it
        duality = np.einsum("bmw,bmw->b", z, w) / pr.total
        # a certificate can hold once the gap is below |s|; past STALL it will not get better
        near = ok & (duality < np.abs(pr.s_of(z)))
        last = it == max_iter
        stalled = duality <= STALL
        check = np.flatnonzero(near | last | ~ok | stalled)
        if check.size == 0:
            continue
        where = active[check]
        dec, fc, s, lo, hi, force, u = _certify(
            pr.take(check),
            gr.take(where),
            z[check],
            y[check],
            sigma_lb[where],
            support_safety[where],
            floor,
            gap,
        )
        out.force[where], out.direction[where] = force, u
        out.decided[where], out.force_closure[where] = dec, fc
        out.s_star[where], out.s_lower[where], out.s_upper[where] = s, lo, hi
        # decided grasps leave; so do broken ones; undecided near ones go on refining
        keep = np.ones(active.size, dtype=bool)
        keep[check[dec]] = False
        keep &= ok & ~stalled
        if last or not keep.any():
            break
        if not keep.all():
            idx = np.flatnonzero(keep)
            pr, z, w, y, active = pr.take(idx), z[idx], w[idx], y[idx], active[idx]
    return out


def _directions(
    pr: _Problem,
    sc: _Scaling,
    minv: FloatArray,
    r_p: FloatArray,
    r_d: FloatArray,
    q: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(dz, dw, dy)`` of ``A dz = r_p``, ``A^T dy + dw = r_d``, ``W^-1 dz + W dw = q``."""
    nb, m, wd = q.shape
    a2 = pr.a.reshape(nb, 6, m * wd)
    wq = sc.times(q)
    w2rd = sc.times(sc.times(r_d))
    rhs = r_p + (a2 @ (w2rd - wq).reshape(nb, -1, 1))[:, :, 0]
    dy = (minv @ rhs[:, :, None])[:, :, 0]
    dw = r_d - (a2.transpose(0, 2, 1) @ dy[:, :, None]).reshape(nb, m, wd)
    dz = wq - sc.times(sc.times(dw))
    miss = r_p - (a2 @ dz.reshape(nb, -1, 1))[:, :, 0]
    dz = dz + (pr.pinv @ miss[:, :, None]).reshape(nb, m, wd)
    return dz, dw, dy


def _iterate(
    pr: _Problem, z: FloatArray, w: FloatArray, y: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, BoolArray]:
    """One Mehrotra predictor-corrector step with Nesterov-Todd scaling; ``ok``: finite."""
    nb, m, wd = z.shape
    jsign = pr.jsign
    a2 = pr.a.reshape(nb, 6, m * wd)
    r_p = pr.b - (a2 @ z.reshape(nb, -1, 1))[:, :, 0]
    r_d = pr.c - w - (a2.transpose(0, 2, 1) @ y[:, :, None]).reshape(nb, m, wd)
    with np.errstate(invalid="ignore", divide="ignore"):
        sc = _Scaling(z, w, jsign)
        lam = sc.times(w)
        x = sc.columns(pr.a_t).transpose(0, 2, 1, 3).reshape(nb, 6, m * wd)
        minv = _inverse(x @ x.transpose(0, 2, 1))
        mu = np.einsum("bmw,bmw->b", lam, lam) / m
        # predictor: dz~ + dw~ = -lam; step lengths in the scaled space (lam is far better
        # conditioned than z or w)
        dz_a, dw_a, _ = _directions(pr, sc, minv, r_p, r_d, -lam)
        dza_s, dwa_s = sc.solve(dz_a), sc.times(dw_a)
        alpha_a = np.minimum(
            1.0, np.minimum(_max_step(lam, dza_s, jsign), _max_step(lam, dwa_s, jsign))
        )
        za = lam + alpha_a[:, None, None] * dza_s
        wa = lam + alpha_a[:, None, None] * dwa_s
        sigma = np.clip(np.einsum("bmw,bmw->b", za, wa) / m / mu, 0.0, 1.0) ** 3
        # corrector: lam o (dz~ + dw~) = -lam o lam - dz_a~ o dw_a~ + sigma mu e
        rc = -_circ(lam, lam) - _circ(dza_s, dwa_s)
        rc[:, :, AXIS] += (sigma * mu)[:, None]
        dz, dw, dy = _directions(pr, sc, minv, r_p, r_d, _uncirc(lam, rc, jsign))
        reach = np.minimum(_max_step(lam, sc.solve(dz), jsign), _max_step(lam, sc.times(dw), jsign))
        alpha = np.minimum(1.0, TO_BOUNDARY * reach)
    ok = np.isfinite(alpha) & np.all(np.isfinite(dz), axis=(1, 2))
    ok &= np.all(np.isfinite(dw), axis=(1, 2)) & np.all(np.isfinite(dy), axis=1)
    step = np.where(ok, alpha, 0.0)
    z = z + step[:, None, None] * np.where(ok[:, None, None], dz, 0.0)
    w = w + step[:, None, None] * np.where(ok[:, None, None], dw, 0.0)
    y = y + step[:, None] * np.where(ok[:, None], dy, 0.0)
    return z, w, y, ok


def _inverse(mat: FloatArray) -> FloatArray:
    """(b, k, k) inverses; nan for a singular matrix."""
    try:
        return np.asarray(np.linalg.inv(mat))
    except np.linalg.LinAlgError:
        out = np.full(mat.shape, np.nan)
        for k in range(mat.shape[0]):
            try:
                out[k] = np.linalg.inv(mat[k])
            except np.linalg.LinAlgError:
                continue
        return out
