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
``s_upper < -floor`` (no force closure), or, when a ``band`` is given, ``s_upper <= band`` (s*
inside the boundary band, which ``socp`` reads as no force closure); the iteration stops there
(the verdict needs no more), unless a ``gap`` is asked for (then also ``s_upper - s_lower <=
gap``). Everything else (no certificate within the iterations, a stalled gap, |s*| within the
band without a ``band`` asked for, singular systems, a rank question: ``sigma_min(G)`` not
bounded away from 0) is left undecided, for the caller to hand to Clarabel. The step is
Mehrotra's predictor-corrector with Nesterov-Todd scaling (as in CVXOPT, Vandenberghe
2010), started from a strictly feasible primal point (the least-norm
internal force with ``sum f_n = m`` and a low enough s) and the dual point ``y = 0`` (the dual
slack is then c, inside every cone); each step solves one 6 x 6 system per grasp (the normal
equations ``A W^2 A^T``), factored once by Cholesky and used for both the predictor and the
corrector. Each grasp iterates on its own in one compiled pass over the batch
(:mod:`graspbench.methods._jit_ipm`), until its certificate holds or it is handed on.
"""

from __future__ import annotations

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
#: the eigenvalue bound for sigma_min(G) loses this times trace(G G^T) to rounding
EIG_SAFETY = 1e-12
#: the start's worst cone has its axis coordinate this far inside (in units of s)
SHIFT = 0.3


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
    band: float | None = None,
    max_iter: int = MAX_ITER,
    g: FloatArray | None = None,
    sigma_lb: FloatArray | None = None,
    rows: NDArray[np.intp] | None = None,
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
    band : if given, a grasp whose certified ``s_upper`` is at most ``band`` is decided "not
        force closure" too: s* lies in the boundary band that ``socp`` reads as no force
        closure (``s* <= 10 tol``; the cascade passes tol);
    max_iter : Newton iterations at most;
    g : (b, 6, w m) :func:`cascade.frame_columns` of these grasps, if already at hand;
    sigma_lb : (b,) lower bounds on sigma_min(G) over the wrench basis already proved (such as
        :func:`cascade.certify`'s), nan where none is known (computed here then);
    rows : the grasps to solve, as indices into the arrays above (default: all of them); the
        answer has one entry per row, in this order (no copy of the inputs is made).
    """
    from graspbench.methods._jit_ipm import solve_many

    m = friction.shape[1]
    soft = torsional is not None
    pick = np.arange(friction.shape[0]) if rows is None else np.asarray(rows, dtype=np.intp)
    nb = pick.size
    if g is None:
        g = _cascade.frame_columns(positions, frames, center, gamma, soft)
    if sigma_lb is None:
        sigma_lb = np.full(friction.shape[0], np.nan)
    else:
        sigma_lb = np.array(sigma_lb, dtype=float)
    unknown = pick[~np.isfinite(sigma_lb[pick])]
    if unknown.size:
        tors = None if torsional is None else torsional[unknown]
        masked = _cascade.basis_columns(g[unknown], friction[unknown], tors)
        sigma_lb[unknown] = _sigma_lower(masked)
    out = IpmAnswer()
    out.decided = np.empty(nb, dtype=bool)
    out.force_closure = np.empty(nb, dtype=bool)
    out.iterations = np.empty(nb, dtype=np.int64)
    out.force = np.empty((nb, m * (4 if soft else 3)))
    out.direction = np.empty((nb, 6))
    scal = np.empty((nb, 3))
    consts = np.array(
        [
            floor,
            -1.0 if gap is None else float(gap),
            STALL,
            TO_BOUNDARY,
            _cascade.SUPPORT_SAFETY,
            -1.0 if band is None else float(band),
            SHIFT,
        ]
    )
    solve_many(
        np.ascontiguousarray(positions, dtype=float),
        np.ascontiguousarray(friction, dtype=float),
        _cascade._NO_TORSION if torsional is None else np.ascontiguousarray(torsional, dtype=float),
        soft,
        np.ascontiguousarray(center, dtype=float),
        np.ascontiguousarray(gamma, dtype=float),
        np.ascontiguousarray(g, dtype=float),
        sigma_lb,
        consts,
        int(max_iter),
        pick,
        out.decided,
        out.force_closure,
        scal,
        out.iterations,
        out.force,
        out.direction,
    )
    out.s_star, out.s_lower, out.s_upper = scal[:, 0], scal[:, 1], scal[:, 2]
    return out
