"""Exact force-closure verdicts from verified certificates, with ``socp`` for the rest.

The verdict is always the exact one (Murray, Li & Sastry 1994, Prop. 5.2, the SOCP of
:mod:`graspbench.methods.socp`): force closure iff rank G = 6 and s* > 0, where

    s* = max s  s.t.  G f = 0,  sum_i f_n,i = m,  |f_t,i| <= mu_i f_n,i - s

(soft finger ``|(f_t,i, (mu_i / mu_t,i) tau_i)| <= mu_i f_n,i - s``; a contact without friction
has ``mu_i`` read as 1 there, ``f_n,i >= s`` for a frictionless point contact). Each grasp is
decided by the first of these that applies:

1. ``"rank"``: rank G < 6 (never force closure). Rank 6 is certified without an SVD when
   ``sigma_min / sigma_max`` of G, bounded from below through the 6 x 6 matrix M of step 2
   (``lam_min(M) >= 1 / |M^-1|_F``, or ``1 / |L^-1|_F^2`` from its Cholesky factor L;
   ``lam_max(M) <= trace M``; the ratio of the extreme semi-axes), is above 1e3 times
   :data:`graspbench.wrench.RANK_TOL`; otherwise the singular values decide, as in ``socp``.
2. ``"certified_positive"``: an internal force strictly inside every cone. It is the projection
   of the cone axes onto N(G) in the metric of the seed's ellipsoids (the ``ellipsoid`` check's
   variant-one 6 x 6 system): with ``H`` the grasp matrix over the contact frames, columns
   scaled by the semi-axes ``(c_t mu, c_t mu, alpha[, c_t mu_t])`` (c_t = 1/sqrt 2, alpha = 1/2),
   ``M = H H^T``, ``d = G N`` (the wrenches of unit normal forces), ``y = M^-1 d`` and
   ``f_i = n_i - D_i^2 W_i^T y``, so that ``G f = d - M y = 0``. Up to three more rounds follow
   on a grasp that neither certificate decides: each contact's ellipsoid is re-centred at the
   normal force just found (at least 1 % of the mean), semi-axes scaled with it and a tangential
   semi-axis of 0.3 mu (an affine-scaling step towards the cones' interior), and both
   certificates are tried again. Each candidate is verified in floating
   point: its residual ``r = G f`` is recomputed from the contacts, a correction in N(G)'s
   complement of length at most ``|r| / sigma_min(G)`` makes ``G f = 0`` exact, and the
   smallest cone slack, less that correction times the slacks' Lipschitz constant (the
   **safety margin**), scaled to ``sum f_n = m``, is a feasible s of the SOCP. The grasp is
   certified when that value exceeds ``socp``'s decision tolerance ``10 tol``.
3. ``"certified_negative"``: a unit wrench direction u whose support value on every contact's
   exact wrench set (``DESIGN.md``, :func:`graspbench.wrench.contact_support`) is negative,
   ``h_i(u) < -1e-9 * scale`` (the **safety margin**: ``scale`` bounds |h_i| for a unit u, so
   that rounding, ~1e-16 scale, cannot flip a sign). Then ``u . G f < 0`` for every nonzero f in
   the cones, so no internal force exists at all. Candidates: ``-y/|y|`` of every round (the
   direction away from the ellipsoid's centre) and ``-d/|d|``; the best one is kept.
4. ``"socp"``: the SOCP itself (options ``tol``, ``max_iter`` as ``socp``).
   In the batch form, the grasps left here go first to the batched interior-point method of
   :mod:`graspbench.methods._ipm` (``"ipm"``): it decides a grasp only by the same two kinds of
   verified certificate (an internal force with ``s_lower > 10 tol``; a separating direction
   with every ``h_i(u) < -safety`` and ``s_upper < -10 tol``), found from its iterates; the
   rest go to ``socp``.

Margin (a bound on s* with the exact verdict's sign):

- certified positive: the lower bound ``s_lower = (min_i slack_i - safety) m / (sum f_n +
  sqrt(m) |delta|) <= s*``, because the corrected force is feasible for the SOCP with that s;
- certified negative: the upper bound ``s_upper = m H / sum_i w_i (H - a_i) >= s*``, with
  ``H = max_i h_i(u) < 0``, ``a_i = v_i . n_i`` (the normal part of u's action on contact i) and
  ``w_i = 1 / mu_i`` (1 without friction). It is the SOCP's dual objective at the dual point
  ``(y = c u, lambda)`` that is optimal along u, so weak duality makes it an upper bound (``-inf``
  when every ``a_i = H``: the SOCP is infeasible);
- rank < 6: 0.0 (never force closure, whatever s*);
- ``socp``: s* as ``socp`` reports it.
- ``ipm`` (batch form only): ``s_lower`` if closure, ``s_upper`` if not, of its certificate.

``extras["decided_by"]`` names the step; ``min_cone_slack``, ``safety_margin``, ``s_lower`` (or
``max_support``, ``safety_margin``, ``s_upper``, ``direction``) carry the certificate, and the
positive certificate's internal force, scaled to ``sum f_n = m``, is ``Quality.force`` (so
``Quality.residual()`` rechecks it).

The batch form (``evaluate_batch(..., method="cascade")``, :func:`decide_many`) computes the
certificates of all grasps at once in numpy (an unrolled Cholesky across the batch) and hands the
undecided ones to ``socp``'s batch form; the single form does the same steps for one grasp on
``socp``'s G with few numpy calls. Both give the same verdicts.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lapack

from graspbench.contacts import ContactSet
from graspbench.methods import MethodSpec
from graspbench.methods import socp as _socp
from graspbench.methods._batch import grasp_arrays
from graspbench.methods._common import check_float, check_int
from graspbench.methods._linalg import SKEW as _SKEW
from graspbench.quality import OPTIMAL, RANK_DEFICIENT, Quality
from graspbench.wrench import RANK_TOL

FloatArray = NDArray[np.float64]
BoolArray = NDArray[np.bool_]

#: tangential (and torsional) semi-axis over mu (over mu_t), and normal semi-axis, of the seed's
#: ellipsoids (``DESIGN.md``), in units of one newton of normal force
TANGENTIAL = 1.0 / math.sqrt(2.0)
ALPHA = 0.5
#: rank 6 is certified without an SVD when sigma_min / sigma_max of G is above this bound
RANK_CERTIFY = 1e3 * RANK_TOL
#: relative safety margin of the negative certificate (times the bound on |h_i| for unit u)
SUPPORT_SAFETY = 1e-9
#: projections tried per grasp, and the reweighted rounds' tangential semi-axis over mu and
#: smallest centre (a fraction of the mean normal force)
ROUNDS = 4
TANGENTIAL_REWEIGHTED = 0.3
REWEIGHT_FLOOR = 1e-2
#: batches of at least this many grasps solve their 6 x 6 systems with the unrolled Cholesky
UNROLLED_FROM = 64
#: the lower triangle of a 6 x 6 matrix (row and column indices)
_TRIL6 = np.tril_indices(6)

RANK = "rank"
POSITIVE = "certified_positive"
NEGATIVE = "certified_negative"
SOCP = "socp"
#: the codes of :attr:`Certificates.decided` and the names they stand for
DECIDED_BY = (SOCP, RANK, POSITIVE, NEGATIVE)
IPM = "ipm"
#: the batch form's codes: those of DECIDED_BY, and 4 for the batched interior-point method
BATCH_DECIDED_BY = (*DECIDED_BY, IPM)


class Certificates:
    """Certificates of a batch of b grasps (every array has leading dimension b).

    Attributes
    ----------
    decided : (b,) int codes into :data:`DECIDED_BY` (0: neither certificate holds, solve).
    rank_certified : (b,) rank 6 proved from M alone.
    force : (b, m, 4) the projected internal force per contact, local ``(f_t1, f_t2, f_n,
        tau_n)``, unscaled.
    min_slack, safety, s_lower : (b,) the positive certificate.
    max_support, support_safety, s_upper : (b,) the negative certificate.
    direction : (b, 6) the unit direction u of the negative certificate.
    g : (b, 6, w m) :func:`frame_columns` of the grasps.
    sigma_lb : (b,) the proved lower bound on sigma_min(G) over the wrench basis (nan where
        rank 6 is not certified).
    """

    decided: NDArray[np.int8]
    rank_certified: BoolArray
    force: FloatArray
    min_slack: FloatArray
    safety: FloatArray
    s_lower: FloatArray
    max_support: FloatArray
    support_safety: FloatArray
    s_upper: FloatArray
    direction: FloatArray
    g: FloatArray
    sigma_lb: FloatArray


def frame_columns(
    positions: FloatArray,
    frames: FloatArray,
    center: FloatArray,
    gamma: FloatArray,
    soft: bool,
) -> FloatArray:
    """(b, 6, w m) grasp matrix over every contact's frame: columns ``t1, t2, n[, tau]`` each.

    Column ``[u; gamma (p_i - c) x u]`` for the frame vectors u, and ``gamma [0; n_i]`` for a
    soft finger's torsion (w = 4; w = 3 for point contacts), contact after contact.

    Parameters
    ----------
    positions : (b, m, 3) [m]; frames : (b, m, 3, 3) columns t1 t2 n; center : (b, 3) [m];
    gamma : (b,) torque scale [1/m]; soft : soft fingers (torsion columns).
    """
    b, m = positions.shape[:2]
    w = 4 if soft else 3
    arms = (positions - center[:, None, :]) * gamma[:, None, None]
    out = np.zeros((b, 6, m, w))
    out[:, :3, :, :3] = frames.transpose(0, 2, 1, 3)
    out[:, 3:, :, :3] = ((arms @ _SKEW).reshape(b, m, 3, 3) @ frames).transpose(0, 2, 1, 3)
    if soft:
        out[:, 3:, :, 3] = (frames[:, :, :, 2] * gamma[:, None, None]).transpose(0, 2, 1)
    return out.reshape(b, 6, m * w)


class _Grasps:
    """The per-contact data of b grasps that every round of :func:`certify` reads."""

    def __init__(self, g: FloatArray, friction: FloatArray, torsional: FloatArray | None) -> None:
        self.g, self.friction, self.torsional = g, friction, torsional
        self.width = 3 if torsional is None else 4
        self.mu1 = np.where(friction > 0, friction, 1.0)  # mu, read as 1 without friction
        if torsional is None:
            self.ratio = None
            self.lipschitz = np.sqrt(self.mu1**2 + 1.0).max(axis=1)
        else:
            has_tau = torsional > 0
            self.ratio = np.where(has_tau, self.mu1 / np.where(has_tau, torsional, 1.0), 0.0)
            self.lipschitz = np.sqrt(self.mu1**2 + np.maximum(1.0, self.ratio) ** 2).max(axis=1)

    def take(self, idx: NDArray[np.intp]) -> _Grasps:
        return _Grasps(
            self.g[idx],
            self.friction[idx],
            None if self.torsional is None else self.torsional[idx],
        )

    def axes(self, tangential: float, weights: FloatArray) -> FloatArray:
        """(b, w m) semi-axes ``w_i (c_t mu_i, c_t mu_i, alpha[, c_t mu_t,i])``."""
        b, m = weights.shape
        out = np.empty((b, m, self.width))
        out[:, :, 0] = tangential * self.friction * weights
        out[:, :, 1] = out[:, :, 0]
        out[:, :, 2] = ALPHA * weights
        if self.torsional is not None:
            out[:, :, 3] = tangential * self.torsional * weights
        return out.reshape(b, -1)

    def centres(self, weights: FloatArray) -> FloatArray:
        """(b, w m) ellipsoid centres ``w_i n_i`` in frame coordinates."""
        b, m = weights.shape
        out = np.zeros((b, m, self.width))
        out[:, :, 2] = weights
        return out.reshape(b, -1)


def _cholesky_solve(mmat: FloatArray, d: FloatArray) -> tuple[FloatArray, FloatArray]:
    """``(M^-1 d, bound on |M^-1|_F)`` for b symmetric 6 x 6 M, vectorised across the batch.

    An unrolled Cholesky factorisation ``M = L L^T`` on (b,) arrays (one numpy operation per
    entry, instead of one LAPACK call per grasp), then ``L^-1``: ``M^-1 d = L^-T (L^-1 d)`` and
    ``|M^-1|_F <= |L^-1|_F^2``. A non-positive pivot (M not positive definite) gives nan.
    """
    n = mmat.shape[1]
    a = np.ascontiguousarray(mmat.transpose(1, 2, 0))  # (6, 6, b): a[i, j] contiguous
    low: list[list[Any]] = [[None] * n for _ in range(n)]
    inv: list[list[Any]] = [[None] * n for _ in range(n)]
    with np.errstate(invalid="ignore", divide="ignore"):
        for j in range(n):
            acc = a[j, j].copy()
            for k in range(j):
                acc -= low[j][k] * low[j][k]
            piv = np.sqrt(np.where(acc > 0, acc, np.nan))
            low[j][j] = piv
            rec = 1.0 / piv
            for i in range(j + 1, n):
                acc = a[i, j].copy()
                for k in range(j):
                    acc -= low[i][k] * low[j][k]
                low[i][j] = acc * rec
        for i in range(n):
            inv[i][i] = 1.0 / low[i][i]
            for j in range(i - 1, -1, -1):
                acc = low[i][j] * inv[j][j]
                for k in range(j + 1, i):
                    acc = acc + low[i][k] * inv[k][j]
                inv[i][j] = -acc * inv[i][i]
        z = [sum(inv[i][k] * d[:, k] for k in range(i + 1)) for i in range(n)]
        y = np.stack([sum(inv[k][i] * z[k] for k in range(i, n)) for i in range(n)], axis=1)
        frob = sum(inv[i][j] * inv[i][j] for i in range(n) for j in range(i + 1))
    return y, np.asarray(frob)


def _project(
    gr: _Grasps, axes: FloatArray, centres: FloatArray, inverse: bool
) -> tuple[FloatArray, FloatArray, FloatArray | None]:
    """One ellipsoid projection: ``(y, force, |M^-1|_F bound or None)``.

    Contact i's ellipsoid has centre ``c_i`` and semi-axes ``D_i`` (frame coordinates); the
    point of N(G) nearest to the centres in the ellipsoids' metric is ``f = c - D^2 G^T y`` with
    ``M y = G c``, ``M = G D^2 G^T`` (so ``G f = 0``). With ``inverse``, also an upper bound on
    the Frobenius norm of ``M^-1`` (for the rank certificate). A singular M gives nan (no
    certificate can hold then).
    """
    hs = gr.g * axes[:, None, :]
    mmat = hs @ hs.transpose(0, 2, 1)
    d = gr.g @ centres[:, :, None]
    minv: FloatArray | None = None
    if inverse or mmat.shape[0] >= UNROLLED_FROM:
        # the rank bound from L as the single form computes it: |M^-1|_F <= |L^-1|_F^2
        y, inv_norm = _cholesky_solve(mmat, d[:, :, 0])
        y = y[:, :, None]
        minv = inv_norm if inverse else None
    else:
        try:
            y = np.asarray(np.linalg.solve(mmat, d), dtype=float)
        except np.linalg.LinAlgError:  # some M singular: those grasps get nan
            y = np.full_like(d, np.nan)
            for k in range(mmat.shape[0]):
                try:
                    y[k] = np.linalg.solve(mmat[k], d[k])
                except np.linalg.LinAlgError:
                    continue
    force = centres - axes**2 * (gr.g.transpose(0, 2, 1) @ y)[:, :, 0]
    return y[:, :, 0], force, minv


def _positive(
    gr: _Grasps, force: FloatArray, sigma_lb: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(min_slack, safety, s_lower)`` of internal forces ``force`` (b, w m), verified.

    The residual ``G f`` is recomputed from the contact wrenches; a correction of length at most
    ``|G f| / sigma_min(G)`` puts f in N(G), moving each slack by at most its Lipschitz constant
    times that length (``safety``) and ``sum f_n`` by at most ``sqrt(m)`` times it.
    """
    b, m = gr.friction.shape
    resid = (gr.g @ force[:, :, None])[:, :, 0]
    f = force.reshape(b, m, gr.width)
    ft2 = f[:, :, 0] ** 2 + f[:, :, 1] ** 2
    if gr.ratio is not None:
        ft2 = ft2 + (gr.ratio * f[:, :, 3]) ** 2
    min_slack = (gr.mu1 * f[:, :, 2] - np.sqrt(ft2)).min(axis=1)
    delta = np.sqrt(np.einsum("bi,bi->b", resid, resid)) / sigma_lb
    safety = gr.lipschitz * delta
    total = f[:, :, 2].sum(axis=1) + math.sqrt(m) * delta
    with np.errstate(divide="ignore", invalid="ignore"):
        s_lower = np.where(total > 0, (min_slack - safety) * m / total, -np.inf)
    return min_slack, safety, s_lower


def support_values(gr: _Grasps, u: FloatArray) -> tuple[FloatArray, FloatArray]:
    """(b, m) support values ``h_i(u)`` of unit directions u (b, 6), and the normal parts a_i."""
    b, m = gr.friction.shape
    q = (gr.g.transpose(0, 2, 1) @ u[:, :, None]).reshape(b, m, gr.width)
    quad = gr.friction**2 * (q[:, :, 0] ** 2 + q[:, :, 1] ** 2)
    if gr.torsional is not None:
        quad = quad + (gr.torsional * q[:, :, 3]) ** 2
    return q[:, :, 2] + np.sqrt(quad), q[:, :, 2]


def _negative(
    gr: _Grasps, candidates: tuple[FloatArray, ...]
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(max_support, direction, s_upper)``: the best unit direction among ``candidates``.

    ``max_support`` is ``max_i h_i(u)``; ``s_upper`` the dual bound of the module docstring
    (meaningful where ``max_support < 0``).
    """
    b, m = gr.friction.shape
    best_h = np.full(b, np.inf)
    best_u = np.zeros((b, 6))
    best_a = np.zeros((b, m))
    for cand in candidates:
        norm = np.sqrt(np.einsum("bi,bi->b", cand, cand))
        ok = norm > 0
        u = cand / np.where(ok, norm, 1.0)[:, None]
        h, a = support_values(gr, u)
        hmax = np.where(ok, h.max(axis=1), np.inf)
        better = hmax < best_h
        if better.all():
            best_h, best_u, best_a = hmax, u, a
        elif better.any():
            best_h = np.where(better, hmax, best_h)
            best_u[better] = u[better]
            best_a[better] = a[better]
    den = np.sum((best_h[:, None] - best_a) / gr.mu1, axis=1)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        s_upper = np.where(den > 0, m * best_h / den, -np.inf)
    return best_h, best_u, s_upper


def support_safety(
    positions: FloatArray,
    friction: FloatArray,
    torsional: FloatArray | None,
    center: FloatArray,
    gamma: FloatArray,
) -> FloatArray:
    """(b,) the negative certificate's safety margin, shared by the batched IPM.

    :data:`SUPPORT_SAFETY` times a bound on |h_i(u)| for a unit u over the contacts,
    ``(1 + gamma |p_i - c|) (1 + mu_i) (+ gamma mu_t,i)``.
    """
    lever = positions - center[:, None, :]
    arm = np.sqrt(np.einsum("bmk,bmk->bm", lever, lever)) * gamma[:, None]
    scale = (1.0 + arm) * (1.0 + friction)
    if torsional is not None:
        scale = scale + torsional * gamma[:, None]
    return np.asarray(SUPPORT_SAFETY * scale.max(axis=1))


def certify(
    positions: FloatArray,
    frames: FloatArray,
    friction: FloatArray,
    torsional: FloatArray | None,
    center: FloatArray,
    gamma: FloatArray,
    floor: float,
    rounds: int = ROUNDS,
) -> Certificates:
    """Positive and negative certificates of b grasps of m contacts (see the module docstring).

    Parameters
    ----------
    positions : (b, m, 3) [m]; frames : (b, m, 3, 3) columns t1 t2 n; friction : (b, m);
    torsional : (b, m) torsional friction [m] of soft fingers, or None for point contacts;
    center : (b, 3) [m]; gamma : (b,) torque scale [1/m];
    floor : a positive certificate needs ``s_lower > floor`` (socp's decision tolerance);
    rounds : projections tried at most (the first with the seed's ellipsoids).
    """
    b, m = friction.shape
    g = frame_columns(positions, frames, center, gamma, torsional is not None)
    gr = _Grasps(g, friction, torsional)
    ones = np.ones((b, m))
    axes = gr.axes(TANGENTIAL, ones)
    y, force, inv_norm = _project(gr, axes, gr.centres(ones), inverse=True)
    assert inv_norm is not None

    # rank: sigma_min(G)/sigma_max(G) >= sqrt(lam_min/lam_max) * min axis / max axis, with
    # lam_min(M) >= 1 / |M^-1|_F and lam_max(M) <= trace M = |G D|_F^2
    lam_max_ub = np.sum((g * axes[:, None, :]) ** 2, axis=(1, 2))
    amax = axes.max(axis=1)
    amin = np.where(axes > 0, axes, np.inf).min(axis=1)
    with np.errstate(divide="ignore"):
        sigma_lb = 1.0 / (np.sqrt(inv_norm) * amax)  # sigma_min of G, from below
    sigma_ub = np.sqrt(lam_max_ub) / amin
    with np.errstate(invalid="ignore"):
        rank_certified = (inv_norm > 0) & (sigma_lb > RANK_CERTIFY * sigma_ub)
    sigma_lb = np.where(rank_certified, sigma_lb, np.nan)

    out = Certificates()
    out.decided = np.zeros(b, dtype=np.int8)
    out.rank_certified = rank_certified
    out.g, out.sigma_lb = g, sigma_lb
    out.force = force
    out.min_slack, out.safety, out.s_lower = _positive(gr, force, sigma_lb)
    normals_sum = g.reshape(b, 6, m, gr.width)[:, :, :, 2].sum(axis=2)
    out.max_support, out.direction, out.s_upper = _negative(gr, (-y, -normals_sum))
    out.support_safety = support_safety(positions, friction, torsional, center, gamma)
    _decide(out, slice(None), floor)

    # further rounds on the undecided grasps: re-centre each ellipsoid at the normal force just
    # found (an affine-scaling step), so that contacts carrying little force get small ones
    active = np.flatnonzero((out.decided == 0) & rank_certified)
    for _ in range(rounds - 1):
        if active.size == 0:
            break
        sub = gr if active.size == b else gr.take(active)
        fn = out.force[active].reshape(active.size, m, gr.width)[:, :, 2]
        w = np.maximum(fn, REWEIGHT_FLOOR * fn.sum(axis=1, keepdims=True) / m)
        w = w * (m / w.sum(axis=1, keepdims=True))
        y_k, force_k, _ = _project(sub, sub.axes(TANGENTIAL_REWEIGHTED, w), sub.centres(w), False)
        out.force[active] = force_k
        slack_k, safety_k, lower_k = _positive(sub, force_k, sigma_lb[active])
        out.min_slack[active], out.safety[active], out.s_lower[active] = (
            slack_k,
            safety_k,
            lower_k,
        )
        h_k, u_k, upper_k = _negative(sub, (-y_k,))
        better = h_k < out.max_support[active]
        take = active[better]
        out.max_support[take] = h_k[better]
        out.direction[take] = u_k[better]
        out.s_upper[take] = upper_k[better]
        _decide(out, active, floor)
        active = active[out.decided[active] == 0]
    out.s_upper = np.where(out.decided == 3, out.s_upper, np.nan)
    return out


def _decide(out: Certificates, idx: Any, floor: float) -> None:
    """Mark grasps ``idx`` decided by a certificate that now holds."""
    # as in the single form, a grasp whose rank 6 is not certified is left to the rank test
    certified = out.rank_certified[idx]
    positive = certified & (out.s_lower[idx] > floor)
    negative = certified & (out.max_support[idx] < -out.support_safety[idx])
    out.decided[idx] = np.where(positive, 2, np.where(negative, 3, 0))


def exact_rank(
    g: FloatArray, friction: FloatArray, torsional: FloatArray | None
) -> NDArray[np.int64]:
    """(b,) numerical rank of G over every contact's wrench basis (as ``socp``: the SVD).

    ``g`` is :func:`frame_columns`; tangential columns of frictionless contacts and torsion
    columns without torsional friction are not in the basis (zeroed here).
    """
    b, m = friction.shape
    width = g.shape[2] // m
    keep = np.ones((b, m, width))
    keep[:, :, 0] = keep[:, :, 1] = friction > 0
    if torsional is not None:
        keep[:, :, 3] = torsional > 0
    s = np.linalg.svd(g * keep.reshape(b, 1, -1), compute_uv=False)
    top = s[:, 0]
    return np.where(top > 0, np.sum(s > RANK_TOL * top[:, None], axis=1), 0)


def _wrench_order(cs: ContactSet, force: FloatArray) -> FloatArray:
    """Frame coordinates ``(f_t1, f_t2, f_n[, tau])`` in :mod:`graspbench.wrench` order."""
    f = force.reshape(cs.m, -1)
    mask = np.zeros(f.shape, dtype=bool)
    mask[:, 2] = True
    mask[:, 0] = mask[:, 1] = cs.friction > 0
    if cs.torsional_friction is not None:
        mask[:, 3] = cs.torsional_friction > 0
    order = [2, 0, 1, 3][: f.shape[1]]
    return np.asarray(f[:, order][mask[:, order]])


class _Layout:
    """Where each contact's columns sit in ``socp``'s G over the wrench basis (one structure)."""

    def __init__(self, st: Any) -> None:
        self.m = st.m
        self.contacts: list[tuple[int, int, int]] = []  # (f_n, first tangent or -1, tau or -1)
        tcols: list[int] = []
        tcontacts: list[int] = []
        taucols: list[int] = []
        taucontacts: list[int] = []
        for i, ((friction, torsion), fn) in enumerate(zip(st.kinds, st.fn_cols, strict=True)):
            t = fn + 1 if friction else -1
            tau = fn + 1 + 2 * friction if torsion else -1
            self.contacts.append((fn, t, tau))
            if friction:
                tcols += [fn + 1, fn + 2]
                tcontacts += [i, i]
            if torsion:
                taucols.append(tau)
                taucontacts.append(i)
        self.fn_cols = np.array(st.fn_cols, dtype=np.intp)
        self.tcols, self.tcontacts = (
            np.array(tcols, dtype=np.intp),
            np.array(tcontacts, dtype=np.intp),
        )
        self.taucols = np.array(taucols, dtype=np.intp)
        self.taucontacts = np.array(taucontacts, dtype=np.intp)
        self.col_contact = np.empty(st.n, dtype=np.intp)
        for i, (fn, t, tau) in enumerate(self.contacts):
            for col in (fn, t, t + 1 if t >= 0 else -1, tau):
                if col >= 0:
                    self.col_contact[col] = i
        self.centre = np.zeros(st.n)
        self.centre[self.fn_cols] = 1.0
        # per column: the factor turning (alpha, mu, mu_t) into the first and later semi-axes
        self.first = np.where(self.centre > 0, 1.0, TANGENTIAL)
        self.later = np.where(self.centre > 0, 1.0, TANGENTIAL_REWEIGHTED)

    def params(self, mu: FloatArray, mut: FloatArray | None) -> FloatArray:
        """(n,) per column: alpha (normal), mu (tangential), mu_t (torsion)."""
        out = np.full(self.col_contact.size, ALPHA)
        if self.tcols.size:
            out[self.tcols] = mu[self.tcontacts]
        if self.taucols.size:
            assert mut is not None
            out[self.taucols] = mut[self.taucontacts]
        return out


_layouts: dict[int, tuple[Any, _Layout]] = {}


def _layout(st: Any) -> _Layout:
    entry = _layouts.get(id(st))
    if entry is None or entry[0] is not st:
        entry = (st, _Layout(st))
        _layouts[id(st)] = entry
    return entry[1]


def _slack_min(lay: _Layout, f: list[float], mu1: list[float], ratio: list[float]) -> float:
    """Smallest cone slack ``mu f_n - |(f_t, (mu / mu_t) tau)|`` of local forces f."""
    worst = math.inf
    for (fn, t, tau), lead, r in zip(lay.contacts, mu1, ratio, strict=True):
        tt = 0.0
        if t >= 0:
            tt = f[t] * f[t] + f[t + 1] * f[t + 1]
        if tau >= 0:
            tt += (r * f[tau]) ** 2
        worst = min(worst, lead * f[fn] - math.sqrt(tt))
    return worst


def _support_max(
    lay: _Layout, q: list[float], mu: list[float], mut: list[float]
) -> tuple[float, list[float]]:
    """``max_i h_i(u)`` and the normal parts ``a_i`` from ``q = G^T u`` (wrench basis)."""
    worst = -math.inf
    normal = []
    for (fn, t, tau), mu_i, mut_i in zip(lay.contacts, mu, mut, strict=True):
        quad = 0.0
        if t >= 0:
            quad = mu_i * mu_i * (q[t] * q[t] + q[t + 1] * q[t + 1])
        if tau >= 0:
            quad += (mut_i * q[tau]) ** 2
        normal.append(q[fn])
        worst = max(worst, q[fn] + math.sqrt(quad))
    return worst, normal


def _single(cs: ContactSet, st: Any, g: FloatArray, floor: float, rounds: int) -> dict[str, Any]:
    """The certificates of one grasp on ``socp``'s G over the wrench basis (as :func:`certify`).

    Returns ``decided_by`` and the certificate's values (see the module docstring); the same
    steps as the batch form, written for one grasp with few numpy calls.
    """
    lay = _layout(st)
    m = cs.m
    mu = cs.friction
    mut = cs.torsional_friction
    mu_l = mu.tolist()
    mut_l = [0.0] * m if mut is None else mut.tolist()
    mu1 = [x if x > 0 else 1.0 for x in mu_l]
    ratio = [lead / t if t > 0 else 0.0 for lead, t in zip(mu1, mut_l, strict=True)]
    lipschitz = max(
        math.sqrt(lead * lead + (max(1.0, r) if mut is not None else 1.0) ** 2)
        for lead, r in zip(mu1, ratio, strict=True)
    )
    params = lay.params(mu, mut)
    axes = params * lay.first
    centre = lay.centre
    fn_cols = lay.fn_cols.tolist()
    out: dict[str, Any] = {"decided_by": SOCP}
    best_h = math.inf
    sigma_lb = math.nan
    for k in range(rounds):
        hs = g * axes
        mmat = hs @ hs.T
        d = g @ centre
        chol, y, info = lapack.dposv(mmat, d, lower=1)
        if info != 0:
            if k == 0:
                out["rank_certified"] = False
            break
        a_l = axes.tolist()
        if k == 0:
            # rank: sigma_min(G) / sigma_max(G) >= sqrt(lam_min / lam_max) amin / amax, with
            # lam_min(M) >= 1 / |L^-1|_F^2 and lam_max(M) <= trace M
            linv, info = lapack.dtrtri(chol, lower=1)
            low = linv[_TRIL6]  # LAPACK leaves M's upper triangle in place: the lower one only
            frob2 = float(low @ low) if info == 0 else math.inf
            amax, amin = max(a_l), min(a_l)
            sigma_lb = 1.0 / (math.sqrt(frob2) * amax) if frob2 > 0 else 0.0
            sigma_ub = math.sqrt(float(mmat.trace())) / amin
            out["rank_certified"] = bool(sigma_lb > RANK_CERTIFY * sigma_ub)
            if not out["rank_certified"]:
                break
        yg = (y @ g).tolist()
        f = [c - a * a * v for c, a, v in zip(centre.tolist(), a_l, yg, strict=True)]
        f_arr = np.array(f)
        resid = g @ f_arr
        delta = math.sqrt(float(resid @ resid)) / sigma_lb
        min_slack = _slack_min(lay, f, mu1, ratio)
        safety = lipschitz * delta
        total = sum(f[c] for c in fn_cols) + math.sqrt(m) * delta
        s_lower = (min_slack - safety) * m / total if total > 0 else -math.inf
        if s_lower > floor:
            scale = m / (total - math.sqrt(m) * delta)
            return {
                "decided_by": POSITIVE,
                "rank_certified": True,
                "force": f_arr * scale,
                "min_cone_slack": min_slack * scale,
                "safety_margin": safety * scale,
                "s_lower": s_lower,
            }
        # separating directions: -y (q = G^T u from y G already at hand), and -d in round 0
        cands = [(y, yg)] if k else [(y, yg), (d, (d @ g).tolist())]
        for vec, vq in cands:
            norm = math.sqrt(float(vec @ vec))
            if norm == 0:
                continue
            h, normal = _support_max(lay, [-v / norm for v in vq], mu_l, mut_l)
            if h < best_h:
                best_h = h
                den = sum((h - a) / lead for a, lead in zip(normal, mu1, strict=True))
                out.update(max_support=h, direction=(vec / -norm).tolist(), den=den)
        if best_h < 0 and best_h < -(safety_neg := _support_safety(cs, mu_l, mut_l)):
            den = out.pop("den")
            return {
                **out,
                "decided_by": NEGATIVE,
                "safety_margin": safety_neg,
                "s_upper": m * best_h / den if den > 0 else -math.inf,
            }
        fn = [f[c] for c in fn_cols]
        low = REWEIGHT_FLOOR * sum(fn) / m
        w = [max(x, low) for x in fn]
        wv = np.array(w)[lay.col_contact] * (m / sum(w))
        axes = params * lay.later * wv
        centre = lay.centre * wv
    return out


def _support_safety(cs: ContactSet, mu: list[float], mut: list[float]) -> float:
    """The negative certificate's margin: SUPPORT_SAFETY times a bound on |h_i(u)|, |u| = 1."""
    centre = cs.center.tolist()
    arm = [math.dist(p, centre) for p in cs.positions.tolist()]
    gamma = cs.torque_scale
    return SUPPORT_SAFETY * max(
        (1.0 + a * gamma) * (1.0 + x) + t * gamma for a, x, t in zip(arm, mu, mut, strict=True)
    )


def run(cs: ContactSet, *, tol: float = 1e-8, max_iter: int = 100) -> Quality:
    """Decide force closure of ``cs`` exactly; see the module docstring."""
    st, g = _socp.single_data(cs)
    cert = _single(cs, st, g, 10.0 * float(tol), ROUNDS)
    extras: dict[str, Any] = {}
    if not cert["rank_certified"]:
        rank = _socp.rank(g)
        extras["rank"] = rank
        if rank < 6:
            extras["decided_by"] = RANK
            return Quality(False, 0.0, status=RANK_DEFICIENT, extras=extras)
        cert["decided_by"] = SOCP  # the certificates need the rank bound
    else:
        extras["rank"] = 6
    path = cert["decided_by"]
    if path == POSITIVE:
        extras.update(
            decided_by=POSITIVE,
            min_cone_slack=cert["min_cone_slack"],
            safety_margin=cert["safety_margin"],
            s_lower=cert["s_lower"],
        )
        return Quality(True, cert["s_lower"], status=OPTIMAL, extras=extras, force=cert["force"])
    if path == NEGATIVE:
        extras.update(
            decided_by=NEGATIVE,
            max_support=cert["max_support"],
            safety_margin=cert["safety_margin"],
            s_upper=cert["s_upper"],
            direction=cert["direction"],
        )
        return Quality(False, cert["s_upper"], status=OPTIMAL, extras=extras)
    q = _socp.answer_data(cs, st, g, tol=tol, max_iter=max_iter, rank=extras["rank"])
    extras.update(q.extras)
    extras["decided_by"] = SOCP
    return Quality(q.force_closure, q.margin, status=q.status, extras=extras, force=q.force)


def decide_many(
    positions: FloatArray,
    frames: FloatArray,
    friction: FloatArray,
    torsional: FloatArray | None,
    center: FloatArray,
    gamma: FloatArray,
    *,
    tol: float = 1e-8,
    max_iter: int = 100,
) -> tuple[BoolArray, FloatArray, list[str], NDArray[np.int8]]:
    """Verdicts, margins, statuses and ``decided_by`` codes of b grasps (arrays as ``certify``).

    The certificates are computed for all grasps at once; the grasps they leave undecided go to
    :func:`graspbench.methods.socp.solve_many` together.
    """
    b = friction.shape[0]
    cert = certify(positions, frames, friction, torsional, center, gamma, 10.0 * float(tol))
    codes = cert.decided.copy()
    fc = codes == 2
    margin = np.where(fc, cert.s_lower, cert.s_upper)
    status = np.full(b, OPTIMAL, dtype=object)
    unsure = np.flatnonzero(~cert.rank_certified)
    if unsure.size:
        g = frame_columns(
            positions[unsure],
            frames[unsure],
            center[unsure],
            gamma[unsure],
            torsional is not None,
        )
        tors = None if torsional is None else torsional[unsure]
        low = unsure[exact_rank(g, friction[unsure], tors) < 6]
        codes[low] = 1
        fc[low] = False
        margin[low] = 0.0
        status[low] = RANK_DEFICIENT
    rest = np.flatnonzero(codes == 0)
    if rest.size:
        # the batched interior-point method first: only its verified certificates decide
        from graspbench.methods import _ipm

        arrays = (positions, frames, friction, torsional, center, gamma)
        ipm = _ipm.solve_certified(
            *(None if a is None else a[rest] for a in arrays),
            floor=10.0 * float(tol),
            g=cert.g[rest],
            sigma_lb=cert.sigma_lb[rest],
        )
        done = rest[ipm.decided]
        codes[done] = 4
        fc[done] = ipm.force_closure[ipm.decided]
        margin[done] = np.where(ipm.force_closure, ipm.s_lower, ipm.s_upper)[ipm.decided]
        rest = rest[~ipm.decided]
    if rest.size:
        answers = _socp.solve_many(
            positions[rest],
            frames[rest],
            friction[rest],
            None if torsional is None else torsional[rest],
            center[rest],
            gamma[rest],
            tol=tol,
            max_iter=max_iter,
        )
        fc[rest] = [q.force_closure for q in answers]
        margin[rest] = [q.margin for q in answers]
        status[rest] = [q.status for q in answers]
    return fc, margin, status.tolist(), codes


def _batch(
    batch: Any, *, tol: float = 1e-8, max_iter: int = 100
) -> tuple[BoolArray, FloatArray, list[str], dict[str, Any]]:
    """Batch form: :func:`decide_many` on a ContactBatch or ArrayBatch; extras ``decided_by``."""
    fc, margin, status, codes = decide_many(*grasp_arrays(batch), tol=tol, max_iter=max_iter)
    names = np.array(BATCH_DECIDED_BY, dtype=object)[codes]
    return fc, margin, status, {"decided_by": names}


def _check(options: dict[str, Any]) -> None:
    check_float(options, "tol", minimum=0.0, strict=True)
    check_int(options, "max_iter", 1)


SPEC = MethodSpec(
    name="cascade",
    family="exact",
    cones="quadratic",
    margin="a certified bound on s* with the exact sign: lower bound if closure, upper if not",
    reference="Murray, Li & Sastry 1994, Prop. 5.2; certificates from the seed's eq. (10)"
    " ellipsoids and the support functions of Borst et al. 1999; socp for the rest",
    run=run,
    options={"tol": 1e-8, "max_iter": 100},
    check_options=_check,
    batch=_batch,
)
