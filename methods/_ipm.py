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
  N(G) with a bound from ``sigma_min(G)`` (the caller's bound, such as ``cascade``'s rank
  certificate, or else the smallest eigenvalue of ``G G^T`` less ``1e-12 trace``), and whose
  verified smallest cone slack gives ``s_lower <= s*``;
- the dual point y gives the wrench direction u = +-y / |y| and the dual bound
  ``s_upper = m H / sum_i (H - a_i) / mu_i >= s*`` (weak duality at the dual point optimal along
  u, valid for every sign of ``H = max_i h_i(u)``); ``H < -safety`` (the support margin of
  ``cascade``) proves that no internal force exists at all.

A grasp counts as decided when ``s_lower > floor`` (force closure), or ``H < -safety`` and
``s_upper < -floor`` (no force closure); the iteration stops there (the verdict needs no more),
unless a ``gap`` is asked for (then also ``s_upper - s_lower <= gap``). Everything else (no
certificate within the iterations, a stalled gap, |s*| within the band, singular systems, a
rank question: ``sigma_min(G)`` not bounded away from 0, the last few grasps of a batch after
:data:`TAIL_AFTER` iterations) is left undecided, for the caller to hand to Clarabel. The
step is Mehrotra's predictor-corrector with Nesterov-Todd scaling (as in CVXOPT, Vandenberghe
2010), started from a strictly feasible primal point (the least-norm
internal force with ``sum f_n = m`` and a low enough s) and the dual point ``y = 0`` (the dual
slack is then c, inside every cone); each step solves one 6 x 6 system per grasp (the normal
equations ``A W^2 A^T``), factored once by an unrolled Cholesky across the batch and used for
both the predictor and the corrector.

Layout: the iteration keeps every array with the grasps on its last, contiguous axis (a cone
vector is ``(w, m, b)``, A is ``(6, w m, b)``), and writes each cone operation out per
component, so every numpy call is one plain vector operation over the grasps (numpy's
broadcasting and ``einsum`` over short trailing axes cost several times more per element).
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
#: after TAIL_AFTER iterations, once fewer than TAIL of the batch are still undecided, the
#: rest is handed on: an iteration costs some 600 numpy calls whatever the number of grasps,
#: more than Clarabel takes for a handful of them
TAIL = 0.05
TAIL_AFTER = 3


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


# ------------------------------------------------ 6 x 6 systems, unrolled across the batch
def _gram(x: FloatArray) -> FloatArray:
    """(6, 6, b) ``X X^T`` of b matrices X given as (6, k, b)."""
    out = np.empty((6, 6, x.shape[2]))
    for i in range(6):
        for j in range(i + 1):
            out[i, j] = out[j, i] = np.einsum("kb,kb->b", x[i], x[j])
    return out


def _cholesky(mat: FloatArray) -> FloatArray:
    """(6, 6, b) lower Cholesky factors of b symmetric matrices (6, 6, b); nan if not PD."""
    low = np.zeros_like(mat)
    for j in range(6):
        acc = mat[j, j].copy()
        for k in range(j):
            acc -= low[j, k] * low[j, k]
        piv = np.sqrt(np.where(acc > 0, acc, np.nan))
        low[j, j] = piv
        rec = 1.0 / piv
        for i in range(j + 1, 6):
            acc = mat[i, j].copy()
            for k in range(j):
                acc -= low[i, k] * low[j, k]
            low[i, j] = acc * rec
    return low


def _chol_solve(low: FloatArray, rhs: FloatArray) -> FloatArray:
    """(6, b) solutions of ``L L^T x = rhs`` for the factors of :func:`_cholesky`."""
    z = np.empty_like(rhs)
    for i in range(6):
        acc = rhs[i].copy()
        for k in range(i):
            acc -= low[i, k] * z[k]
        z[i] = acc / low[i, i]
    x = np.empty_like(rhs)
    for i in range(5, -1, -1):
        acc = z[i].copy()
        for k in range(i + 1, 6):
            acc -= low[k, i] * x[k]
        x[i] = acc / low[i, i]
    return x


# ------------------------------------------------ cone vectors (w, m, b), per component
def _dot(x: FloatArray, y: FloatArray) -> FloatArray:
    """(m, b) ``x^T y`` per cone."""
    out = x[0] * y[0]
    for k in range(1, x.shape[0]):
        out += x[k] * y[k]
    return out


def _jdot(x: FloatArray, y: FloatArray) -> FloatArray:
    """(m, b) ``x^T J y`` per cone (J: +1 on the axis, -1 elsewhere)."""
    out = x[AXIS] * y[AXIS]
    for k in range(x.shape[0]):
        if k != AXIS:
            out -= x[k] * y[k]
    return out


def _circ(x: FloatArray, y: FloatArray) -> FloatArray:
    """The Jordan product ``x o y`` per cone (axis coordinate ``x^T y``)."""
    out = np.empty_like(x)
    xa, ya = x[AXIS], y[AXIS]
    for k in range(x.shape[0]):
        if k != AXIS:
            out[k] = xa * y[k] + ya * x[k]
    out[AXIS] = _dot(x, y)
    return out


def _uncirc(lam: FloatArray, r: FloatArray) -> FloatArray:
    """The solution x of ``lam o x = r`` per cone (lam in the cone's interior)."""
    a = lam[AXIS]
    r0 = r[AXIS]
    ur = _dot(lam, r) - a * r0
    x0 = (a * r0 - ur) / _jdot(lam, lam)
    x = np.empty_like(r)
    for k in range(r.shape[0]):
        if k != AXIS:
            x[k] = (r[k] - lam[k] * x0) / a
    x[AXIS] = x0
    return x


def _max_step(z: FloatArray, dz: FloatArray) -> FloatArray:
    """(b,) the largest alpha with z + alpha dz in every cone (inf if unbounded)."""
    qa = _jdot(dz, dz)
    qb = _jdot(z, dz)
    qc = _jdot(z, z)
    disc = qb * qb - qa * qc
    with np.errstate(invalid="ignore", divide="ignore"):
        den = -qb + np.sqrt(np.maximum(disc, 0.0))
        alpha = np.where((disc >= 0) & (den > 0), qc / den, np.inf)
    return np.asarray(alpha.min(axis=0))


def _reflect(out: FloatArray, vx2: FloatArray, v: FloatArray, x: FloatArray) -> None:
    """``out = vx2 v - J x`` per component (the shared form of W x and W^-1 x)."""
    for k in range(x.shape[0]):
        if k == AXIS:
            np.subtract(vx2 * v[k], x[k], out=out[k])
        else:
            np.add(vx2 * v[k], x[k], out=out[k])


class _Scaling:
    """Nesterov-Todd scaling per cone, ``W = beta (2 v v^T - J)`` with ``W w = W^-1 z``.

    Kept as ``v`` (w, m, b) and ``beta`` (m, b): every product is a few vector operations.
    """

    def __init__(self, z: FloatArray, w: FloatArray) -> None:
        dz = np.sqrt(_jdot(z, z))
        dw = np.sqrt(_jdot(w, w))
        zb = z / dz
        wb = w / dw
        gamma2 = 2.0 * np.sqrt(0.5 * (1.0 + _dot(zb, wb)))
        v = np.empty_like(z)
        for k in range(z.shape[0]):
            v[k] = (zb[k] - wb[k] if k != AXIS else zb[k] + wb[k]) / gamma2
        v[AXIS] += 1.0
        v /= np.sqrt(2.0 * v[AXIS])
        self.v = v  # the scaling point, det 1
        self.jv = -v
        self.jv[AXIS] = v[AXIS]
        self.beta = np.sqrt(dz / dw)

    def times(self, x: FloatArray) -> FloatArray:
        """W x per cone."""
        out = np.empty_like(x)
        _reflect(out, 2.0 * _dot(self.v, x), self.v, x)
        out *= self.beta
        return out

    def solve(self, x: FloatArray) -> FloatArray:
        """W^-1 x per cone."""
        out = np.empty_like(x)
        _reflect(out, 2.0 * _dot(self.jv, x), self.jv, x)
        out /= self.beta
        return out

    def columns(self, a: FloatArray) -> FloatArray:
        """(6, w, m, b) the rows of A W from those of A (6, w, m, b)."""
        v = self.v
        vx2 = a[:, 0] * v[0]
        for k in range(1, v.shape[0]):
            vx2 += a[:, k] * v[k]
        vx2 *= 2.0
        out = np.empty_like(a)
        for k in range(v.shape[0]):
            if k == AXIS:
                np.subtract(vx2 * v[k], a[:, k], out=out[:, k])
            else:
                np.add(vx2 * v[k], a[:, k], out=out[:, k])
        out *= self.beta
        return out


class _Problem:
    """``min c^T z  s.t.  A z = b, z in K`` of b grasps, grasps last: z (w, m, b), A (6, w m, b).

    ``g`` keeps the masked G in the certificates' layout (b, 6, w m).
    """

    def __init__(
        self,
        g: FloatArray,
        friction: FloatArray,
        torsional: FloatArray | None,
    ) -> None:
        nb, m = friction.shape
        w = 3 if torsional is None else 4
        self.nb, self.m, self.w = nb, m, w
        mu1 = np.where(friction > 0, friction, 1.0)
        self.total = np.sum(1.0 / mu1, axis=1)  # S = sum 1 / mu_i
        keep = np.ones((nb, m, w))
        keep[:, :, 0] = keep[:, :, 1] = friction > 0
        inv_r = np.ones((nb, m))
        if torsional is not None:
            has_tau = torsional > 0
            keep[:, :, 3] = has_tau
            inv_r = np.where(has_tau, np.where(has_tau, torsional, 1.0) / mu1, 1.0)
        # the masked G over the frame columns (t1, t2, n[, tau]) of every contact
        self.g = g * keep.reshape(nb, 1, m * w)
        g4 = self.g.reshape(nb, 6, m, w)
        # f = P z + p0: f_t = z_t, f_n = (z_n + s) / mu, tau = z_tau / r, s = (m - c^T z) / S
        p_scale = np.ones((nb, m, w))  # f component per z component (f_n apart)
        p_scale[:, :, 2] = 0.0
        if torsional is not None:
            p_scale[:, :, 3] = inv_r
        c = np.zeros((nb, m, w))
        c[:, :, 2] = 1.0 / mu1
        gn = g4[:, :, :, 2] / mu1[:, None, :]  # (b, 6, m): G_n,i / mu_i
        ghat = gn.sum(axis=2)  # (b, 6)
        a = g4 * p_scale[:, None, :, :]
        a[:, :, :, 2] = gn
        a -= ghat[:, :, None, None] * c[:, None, :, :] / self.total[:, None, None, None]
        # grasps last
        self.a = np.ascontiguousarray(a.transpose(1, 3, 2, 0))  # (6, w, m, b)
        self.b = np.ascontiguousarray((-(m / self.total)[:, None] * ghat).T)  # (6, b)
        self.c = np.ascontiguousarray(c.transpose(2, 1, 0))  # (w, m, b)
        self.inv_mu = np.ascontiguousarray(self.c[AXIS])  # (m, b)
        self.p_scale = np.ascontiguousarray(p_scale.transpose(2, 1, 0))
        self.keep = np.ascontiguousarray(keep.transpose(2, 1, 0))
        # A A^T, factored: puts a step back onto A dz = r_p (the normal equations lose that
        # precision as the scaling grows ill-conditioned near the optimum)
        self.low_aa = _cholesky(_gram(self.a.reshape(6, w * m, nb)))

    def take(self, idx: NDArray[np.intp]) -> _Problem:
        out = object.__new__(_Problem)
        out.nb, out.m, out.w = idx.size, self.m, self.w
        out.total, out.g = self.total[idx], self.g[idx]
        for name in ("a", "b", "c", "inv_mu", "p_scale", "keep", "low_aa"):
            setattr(out, name, getattr(self, name)[..., idx])
        return out

    def flat(self) -> FloatArray:
        """A as (6, w m, b)."""
        return self.a.reshape(6, self.w * self.m, self.nb)

    def times(self, z: FloatArray) -> FloatArray:
        """(6, b) ``A z`` of cone points z (w, m, b)."""
        return np.einsum("ikb,kb->ib", self.flat(), z.reshape(-1, self.nb))

    def transposed(self, y: FloatArray) -> FloatArray:
        """(w, m, b) ``A^T y`` of y (6, b)."""
        out = np.einsum("ikb,ib->kb", self.flat(), y)
        return np.asarray(out).reshape(self.w, self.m, self.nb)

    def s_of(self, z: FloatArray) -> FloatArray:
        return (self.m - np.einsum("mb,mb->b", self.inv_mu, z[AXIS])) / self.total

    def force(self, z: FloatArray) -> FloatArray:
        """(b, m w) frame forces ``(f_t1, f_t2, f_n[, tau])`` of cone points z (w, m, b)."""
        f = z * self.p_scale
        f[AXIS] = (z[AXIS] + self.s_of(z)) * self.inv_mu
        f *= self.keep
        return np.ascontiguousarray(f.transpose(2, 1, 0)).reshape(self.nb, -1)


def _start(pr: _Problem) -> FloatArray:
    """A strictly feasible z: the least-norm solution of A z = b, moved along the cone axes."""
    z = pr.transposed(_chol_solve(pr.low_aa, pr.b))
    # lowering s by beta raises every axis coordinate by beta and keeps A z = b
    need = np.sqrt(_dot(z, z) - z[AXIS] ** 2) - z[AXIS]
    z[AXIS] += need.max(axis=0) + 1.0
    return z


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
    """``(decided, force_closure, s, s_lower, s_upper, force, direction)`` of z, y, verified.

    z (w, m, b) and y (6, b); the results grasps first, as :mod:`cascade`'s certificates.
    """
    force = pr.force(z)
    _, _, s_lower = _cascade._positive(gr, force, sigma_lb)
    yt = np.ascontiguousarray(y.T)
    h, u, s_upper = _cascade._negative(gr, (yt, -yt))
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


def _sigma_lower(g: FloatArray) -> FloatArray:
    """(b,) sigma_min(G) from below: the smallest eigenvalue of G G^T less a rounding allowance."""
    gram = g @ g.transpose(0, 2, 1)
    lam = np.linalg.eigvalsh(gram)
    low = lam[:, 0] - EIG_SAFETY * np.trace(gram, axis1=1, axis2=2)
    return np.where(low > 0, np.sqrt(np.maximum(low, 0.0)), np.nan)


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
    g: FloatArray | None = None,
    sigma_lb: FloatArray | None = None,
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
    max_iter : Newton iterations at most;
    g : (b, 6, w m) :func:`cascade.frame_columns` of these grasps, if already at hand;
    sigma_lb : (b,) lower bounds on sigma_min(G) over the wrench basis already proved (such as
        :func:`cascade.certify`'s), nan where none is known (computed here then).
    """
    nb, m = friction.shape
    if g is None:
        g = _cascade.frame_columns(positions, frames, center, gamma, torsional is not None)
    pr = _Problem(g, friction, torsional)
    gr = _cascade._Grasps(pr.g, friction, torsional)
    if sigma_lb is None:
        sigma_lb = _sigma_lower(pr.g)
    else:
        sigma_lb = np.array(sigma_lb, dtype=float)
        unknown = np.flatnonzero(~np.isfinite(sigma_lb))
        if unknown.size:
            sigma_lb[unknown] = _sigma_lower(pr.g[unknown])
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
    with np.errstate(invalid="ignore", divide="ignore"):
        z = _start(pr)
    dual = np.array(pr.c)  # y = 0: the dual slack c, inside every cone
    y = np.zeros((6, active.size))
    for it in range(1, max_iter + 1):
        z, dual, y, ok = _iterate(pr, z, dual, y)
        out.iterations[active] = it
        duality = np.einsum("kb,kb->b", z.reshape(-1, pr.nb), dual.reshape(-1, pr.nb))
        duality /= pr.total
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
            z[..., check],
            y[:, check],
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
        if it >= TAIL_AFTER and np.count_nonzero(keep) < TAIL * nb:
            break  # the few left go to the caller's solver (see TAIL)
        if not keep.all():
            idx = np.flatnonzero(keep)
            pr, z, dual, y = pr.take(idx), z[..., idx], dual[..., idx], y[:, idx]
            active = active[idx]
    return out


def _directions(
    pr: _Problem,
    sc: _Scaling,
    low: FloatArray,
    r_p: FloatArray,
    r_d: FloatArray,
    q: FloatArray,
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(dz, dw, dy)`` of ``A dz = r_p``, ``A^T dy + dw = r_d``, ``W^-1 dz + W dw = q``."""
    wq = sc.times(q)
    w2rd = sc.times(sc.times(r_d))
    dy = _chol_solve(low, r_p + pr.times(w2rd - wq))
    dw = r_d - pr.transposed(dy)
    dz = wq - sc.times(sc.times(dw))
    miss = r_p - pr.times(dz)
    dz += pr.transposed(_chol_solve(pr.low_aa, miss))
    return dz, dw, dy


def _iterate(
    pr: _Problem, z: FloatArray, w: FloatArray, y: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, BoolArray]:
    """One Mehrotra predictor-corrector step with Nesterov-Todd scaling; ``ok``: finite.

    z, w (w, m, b) the primal point and the dual slack, y (6, b) the dual point.
    """
    m, nb = pr.m, pr.nb
    r_p = pr.b - pr.times(z)
    r_d = pr.c - w - pr.transposed(y)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        sc = _Scaling(z, w)
        lam = sc.times(w)
        x = sc.columns(pr.a).reshape(6, -1, nb)
        low = _cholesky(_gram(x))
        mu = _dot(lam, lam).sum(axis=0) / m
        # predictor: dz~ + dw~ = -lam; step lengths in the scaled space (lam is far better
        # conditioned than z or w)
        dz_a, dw_a, _ = _directions(pr, sc, low, r_p, r_d, -lam)
        dza_s, dwa_s = sc.solve(dz_a), sc.times(dw_a)
        alpha_a = np.minimum(1.0, np.minimum(_max_step(lam, dza_s), _max_step(lam, dwa_s)))
        za = lam + alpha_a * dza_s
        wa = lam + alpha_a * dwa_s
        sigma = np.clip(_dot(za, wa).sum(axis=0) / m / mu, 0.0, 1.0) ** 3
        # corrector: lam o (dz~ + dw~) = -lam o lam - dz_a~ o dw_a~ + sigma mu e
        rc = -_circ(lam, lam) - _circ(dza_s, dwa_s)
        rc[AXIS] += sigma * mu
        dz, dw, dy = _directions(pr, sc, low, r_p, r_d, _uncirc(lam, rc))
        reach = np.minimum(_max_step(lam, sc.solve(dz)), _max_step(lam, sc.times(dw)))
        alpha = np.minimum(1.0, TO_BOUNDARY * reach)
    ok = np.isfinite(alpha) & np.all(np.isfinite(dz), axis=(0, 1))
    ok &= np.all(np.isfinite(dw), axis=(0, 1)) & np.all(np.isfinite(dy), axis=0)
    step = np.where(ok, alpha, 0.0)
    z = z + step * np.where(ok, dz, 0.0)
    w = w + step * np.where(ok, dw, 0.0)
    y = y + step * np.where(ok, dy, 0.0)
    return z, w, y, ok
