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
4. ``"socp"``: the SOCP itself (options ``tol``, ``max_iter`` as ``socp``; ``max_iter`` also
   caps the batched interior-point method below, at most its own 40).
   In the batch form, the grasps left here go first to the batched interior-point method of
   :mod:`graspbench.methods._ipm` (``"ipm"``): it decides a grasp only by the same two kinds of
   verified certificate (an internal force with ``s_lower > 10 tol``; a separating direction
   with every ``h_i(u) < -safety`` and ``s_upper < -10 tol``), found from its iterates, or by
   its dual bound ``s_upper <= tol`` (s* inside the boundary band that ``socp`` reads as no
   force closure, where ``s* <= 10 tol``); the rest go to ``socp``.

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
- ``ipm`` (batch form only): ``s_lower`` if closure, ``min(s_upper, 0)`` if not, of its
  certificate (0.0 in the boundary band, as ``socp`` reports it there).

``extras["decided_by"]`` names the step; ``min_cone_slack``, ``safety_margin``, ``s_lower`` (or
``max_support``, ``safety_margin``, ``s_upper``, ``direction``) carry the certificate, and the
positive certificate's internal force, scaled to ``sum f_n = m``, is ``Quality.force`` (so
``Quality.residual()`` rechecks it).

Both forms compute the certificates with one compiled kernel
(:mod:`graspbench.methods._jit_cascade`, numba): the single form for its one grasp, the batch
form (``evaluate_batch(..., method="cascade")``, :func:`decide_many`) for all grasps in one pass,
then the batched interior-point method and ``socp`` for the rest. Both give the same verdicts.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any

import numpy as np
from numpy.typing import NDArray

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


#: point contacts pass this as their torsional friction to the compiled kernels (read-only like
#: a ContactSet's arrays: one compiled signature)
_NO_TORSION = np.zeros((1, 1))
_NO_TORSION.setflags(write=False)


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

    One compiled pass per grasp (:func:`graspbench.methods._jit_cascade.certify_many`).

    Parameters
    ----------
    positions : (b, m, 3) [m]; frames : (b, m, 3, 3) columns t1 t2 n; friction : (b, m);
    torsional : (b, m) torsional friction [m] of soft fingers, or None for point contacts;
    center : (b, 3) [m]; gamma : (b,) torque scale [1/m];
    floor : a positive certificate needs ``s_lower > floor`` (socp's decision tolerance);
    rounds : projections tried at most (the first with the seed's ellipsoids).
    """
    from graspbench.methods._jit_cascade import certify_many

    b, m = friction.shape
    soft = torsional is not None
    w = 4 if soft else 3
    out = Certificates()
    out.decided = np.empty(b, dtype=np.int8)
    out.rank_certified = np.empty(b, dtype=bool)
    out.g = np.empty((b, 6, w * m))
    out.force = np.empty((b, w * m))
    out.direction = np.empty((b, 6))
    scal = np.empty((b, 7))
    certify_many(
        positions,
        frames,
        friction,
        _NO_TORSION if torsional is None else torsional,
        soft,
        center,
        gamma,
        _consts(floor),
        int(rounds),
        out.decided,
        out.rank_certified,
        out.g,
        out.force,
        scal,
        out.direction,
    )
    out.min_slack, out.safety, out.s_lower = scal[:, 0], scal[:, 1], scal[:, 2]
    out.max_support, out.support_safety, out.s_upper = scal[:, 3], scal[:, 4], scal[:, 5]
    out.sigma_lb = scal[:, 6]
    return out


@lru_cache(maxsize=16)
def _consts(floor: float) -> FloatArray:
    """The constants of :func:`graspbench.methods._jit_cascade.certify_many`, in its order."""
    out = np.array(
        [
            floor,
            TANGENTIAL,
            ALPHA,
            TANGENTIAL_REWEIGHTED,
            REWEIGHT_FLOOR,
            RANK_CERTIFY,
            SUPPORT_SAFETY,
        ]
    )
    out.setflags(write=False)
    return out


def basis_columns(g: FloatArray, friction: FloatArray, torsional: FloatArray | None) -> FloatArray:
    """:func:`frame_columns` G (b, 6, w m) with the columns outside the wrench basis zeroed.

    Those are the tangential columns of frictionless contacts and the torsion columns without
    torsional friction.
    """
    b, m = friction.shape
    width = g.shape[2] // m
    keep = np.ones((b, m, width))
    keep[:, :, 0] = keep[:, :, 1] = friction > 0
    if torsional is not None:
        keep[:, :, 3] = torsional > 0
    return np.asarray(g * keep.reshape(b, 1, -1))


def exact_rank(
    g: FloatArray, friction: FloatArray, torsional: FloatArray | None
) -> NDArray[np.int64]:
    """(b,) numerical rank of G over every contact's wrench basis (as ``socp``: the SVD).

    ``g`` is :func:`frame_columns` (masked here by :func:`basis_columns`).
    """
    s = np.linalg.svd(basis_columns(g, friction, torsional), compute_uv=False)
    top = s[:, 0]
    return np.where(top > 0, np.sum(s > RANK_TOL * top[:, None], axis=1), 0)


@lru_cache(maxsize=256)
def _basis_index(width: int, pattern: bytes) -> NDArray[np.intp]:
    """Indices taking frame coordinates to the wrench basis of :mod:`graspbench.wrench`.

    That is (f_n, [f_t1, f_t2], [tau]) per contact, for one pattern of contact kinds
    (``pattern``: friction > 0 per contact, then torsion > 0 per contact).
    """
    m = len(pattern) // 2
    out: list[int] = []
    for c in range(m):
        out.append(c * width + 2)
        if pattern[c]:
            out += [c * width, c * width + 1]
        if width == 4 and pattern[m + c]:
            out.append(c * width + 3)
    return np.array(out, dtype=np.intp)


def run(cs: ContactSet, *, tol: float = 1e-8, max_iter: int = 100) -> Quality:
    """Decide force closure of ``cs`` exactly; see the module docstring."""
    from graspbench.methods._jit_cascade import certify_one

    tors = cs.torsional_friction
    m = cs.m
    soft = tors is not None
    width = 4 if soft else 3
    out = np.empty(15 + width * m)
    certify_one(
        cs.positions,
        cs.frames,
        cs.friction,
        tors if soft else _NO_TORSION[0],
        soft,
        cs.center,
        cs.torque_scale,
        _consts(10.0 * float(tol)),
        ROUNDS,
        out,
    )
    code = out[0]
    extras: dict[str, Any] = {"rank": 6}
    if code == 2:
        local = out[15:]
        scale = m / float(local[2::width].sum())
        pattern = (cs.friction > 0).tobytes() + (b"" if tors is None else (tors > 0).tobytes())
        force = local[_basis_index(width, pattern if soft else pattern + bytes(m))] * scale
        s_lower = float(out[4])
        extras.update(
            decided_by=POSITIVE,
            min_cone_slack=float(out[2]) * scale,
            safety_margin=float(out[3]) * scale,
            s_lower=s_lower,
        )
        return Quality(True, s_lower, status=OPTIMAL, extras=extras, force=force)
    if code == 3:
        s_upper = float(out[7])
        extras.update(
            decided_by=NEGATIVE,
            max_support=float(out[5]),
            safety_margin=float(out[6]),
            s_upper=s_upper,
            direction=out[9:15].tolist(),
        )
        return Quality(False, s_upper, status=OPTIMAL, extras=extras)
    st, g, values, certified = _socp.single_problem(cs)
    if out[1] == 0.0:
        rank = 6 if certified else _socp.svd_rank(g)
        extras["rank"] = rank
        if rank < 6:
            extras["decided_by"] = RANK
            return Quality(False, 0.0, status=RANK_DEFICIENT, extras=extras)
    q = _socp.answer_values(st, values, extras["rank"], tol=tol, max_iter=max_iter)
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
    status = [OPTIMAL] * b  # one list, then the few other statuses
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
        for k in low.tolist():
            status[k] = RANK_DEFICIENT
    rest = np.flatnonzero(codes == 0)
    if rest.size:
        # the batched interior-point method first: only its verified certificates decide
        from graspbench.methods import _ipm

        ipm = _ipm.solve_certified(
            positions,
            frames,
            friction,
            torsional,
            center,
            gamma,
            floor=10.0 * float(tol),
            band=float(tol),
            max_iter=min(int(max_iter), _ipm.MAX_ITER),  # max_iter bounds every IPM here
            g=cert.g,
            sigma_lb=cert.sigma_lb,
            rows=rest,
        )
        done = rest[ipm.decided]
        codes[done] = 4
        fc[done] = ipm.force_closure[ipm.decided]
        upper = np.minimum(ipm.s_upper, 0.0)  # a band grasp: s* <= s_upper <= tol reads as 0
        margin[done] = np.where(ipm.force_closure, ipm.s_lower, upper)[ipm.decided]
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
        for k, q in zip(rest.tolist(), answers, strict=True):
            status[k] = q.status
    return fc, margin, status, codes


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
