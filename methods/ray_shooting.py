"""Ray-shooting force-closure test on the polyhedral L1 grasp wrench space, one LP (HiGHS).

Liu, *Qualitative test and force optimization of 3-D frictional form-closure grasps using linear
programming*, IEEE T-RA 15(1), 1999, and Zheng & Qian, *Simplification of the ray-shooting-based
algorithm for 3-D force-closure test*, IEEE T-RO 21(3), 2005.

The primitive wrenches ``w_j`` (inscribed cones, ``edges`` generators per contact, unit normal
force) span ``H = conv{w_j}``, the L1 grasp wrench space; the grasp is force closure iff the origin
is an interior point of H. Take the interior point ``P`` = the centroid of the ``w_j`` (it lies in
the relative interior of H) and shoot the ray from P through the origin. One LP finds where it
leaves H:

    maximise t  s.t.  sum_j lambda_j w_j + t P = P,  sum_j lambda_j = 1,  lambda >= 0,  0 <= t

so the exit point is ``(1 - t*) P``; the origin is interior iff t* > 1 (it lies strictly between
P and the exit point). Liu's test assumes a full-dimensional H: when the w_j span fewer than six
dimensions, every point of H is a boundary point, and the LP alone could still report t* > 1
(the origin inside a flat hull). Zheng & Qian's enhancement for such lower-dimensional hulls, used
here, tests the dimension: the w_j span the range of G (each inscribed cone's generators span
its contact's wrench basis), so when t* >= 1 puts the origin in H the affine hull of H is that
span, and the grasp is not force closure if rank G < 6, whatever t* is.

Margin (Zheng & Qian's stability index, signed): ``sigma = 1 - 1/t* = (t* - 1) / t*``, the share
of the chord from P to the exit point that lies beyond the origin. sigma lies in (-inf, 1):
sigma > 0 iff t* > 1 iff force closure; sigma = 1 when P is the origin itself (t* unbounded, the
LP is capped at ``t_max``); sigma <= 0 when the origin is on the boundary or outside, and
sigma = -inf for t* = 0. It is dimensionless and invariant to scaling the wrench space.

Fallback. When HiGHS stops without an answer (model status other than optimal, or infeasible,
which the centroid's ray cannot be) the LP is solved again with the cap ``t <= FALLBACK_T_MAX``
(1e4), which keeps the simplex's bounds well scaled (with the cap 1e9 HiGHS can end with model
status "Unknown" on grasps whose centroid is the origin up to rounding, where t* is the cap).
The check reports ``solver_failed`` only when the retry fails too; ``extras["fallback"]`` records
a retry and its cap. A capped t* = 1e4 still gives sigma = 0.9999 > 0: force closure.
"""

from __future__ import annotations

from typing import Any

import highspy
import numpy as np

from graspbench.contacts import ContactSet
from graspbench.methods import MethodSpec
from graspbench.methods._common import check_float, check_int, decided
from graspbench.methods._highs import run as run_highs
from graspbench.methods._highs import thread_highs
from graspbench.quality import (
    INFEASIBLE,
    OPTIMAL,
    RANK_DEFICIENT,
    SOLVER_FAILED,
    Quality,
)
from graspbench.wrench import grasp_rank, stacked_primitive_wrenches

FloatArray = np.ndarray

#: the cap on t of the retry after a failed solve (see the module docstring)
FALLBACK_T_MAX = 1e4


def shoot_ray(
    points: FloatArray, origin_point: FloatArray, t_max: float = 1e9
) -> tuple[str, float, FloatArray | None]:
    """Largest t with ``P + t (0 - P)`` in ``conv(points)``, as one LP solved by HiGHS.

    Parameters
    ----------
    points : (N, 6) the hull's points (wrench units).
    origin_point : (6,) the ray's start P, a point of the hull.
    t_max : cap on t (the LP is unbounded when P is the origin).

    Returns
    -------
    status : ``"optimal"``, ``"infeasible"`` (P not in the hull) or ``"solver_failed"``.
    t_star : the optimum (nan unless optimal).
    weights : (N,) convex weights of the exit point (None unless optimal).
    """
    w = np.asarray(points, dtype=float)
    p = np.asarray(origin_point, dtype=float)
    n_pts, dim = w.shape
    # columns: lambda_1..lambda_N, t; rows: dim equalities W^T lambda + t P = P, sum lambda = 1
    a = np.zeros((dim + 1, n_pts + 1))
    a[:dim, :n_pts] = w.T
    a[:dim, n_pts] = p
    a[dim, :n_pts] = 1.0
    rhs = np.concatenate([p, [1.0]])
    lp = highspy.HighsLp()
    lp.num_col_ = n_pts + 1
    lp.num_row_ = dim + 1
    cost = np.zeros(n_pts + 1)
    cost[-1] = 1.0
    lp.col_cost_ = cost
    lp.col_lower_ = np.zeros(n_pts + 1)
    upper = np.full(n_pts + 1, highspy.kHighsInf)
    upper[-1] = t_max
    lp.col_upper_ = upper
    lp.row_lower_ = rhs
    lp.row_upper_ = rhs
    lp.sense_ = highspy.ObjSense.kMaximize
    lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
    lp.a_matrix_.start_ = np.arange(0, (dim + 1) * (n_pts + 2), dim + 1, dtype=np.int32)
    lp.a_matrix_.index_ = np.tile(np.arange(dim + 1, dtype=np.int32), n_pts + 1)
    lp.a_matrix_.value_ = a.T.ravel()
    # a 7-row LP: presolve costs more (~0.1 ms) than it saves
    h = thread_highs("ray_shooting", presolve="off")
    h.passModel(lp)
    model_status = run_highs(h)
    if model_status == highspy.HighsModelStatus.kInfeasible:
        return INFEASIBLE, float("nan"), None
    if model_status != highspy.HighsModelStatus.kOptimal:
        return SOLVER_FAILED, float("nan"), None
    x = np.asarray(h.getSolution().col_value, dtype=float)
    return OPTIMAL, float(x[-1]), x[:-1]


def stability_index(t_star: float) -> float:
    """Zheng & Qian's signed index ``1 - 1/t*`` (> 0 iff t* > 1; -inf at t* = 0)."""
    if t_star <= 0.0:
        return float("-inf")
    return 1.0 - 1.0 / t_star


def run(cs: ContactSet, *, edges: int = 8, t_max: float = 1e9) -> Quality:
    """Ray-shooting test of ``cs``; see the module docstring."""
    w, _ = stacked_primitive_wrenches(cs, edges)
    rank = grasp_rank(cs)
    centroid = w.mean(axis=0)
    extras: dict[str, Any] = {"rank": rank, "n_points": len(w)}
    status, t_star, weights = shoot_ray(w, centroid, t_max)
    if status != OPTIMAL and t_max > FALLBACK_T_MAX:
        extras["fallback"] = {"first_status": status, "t_max": FALLBACK_T_MAX}
        status, t_star, weights = shoot_ray(w, centroid, FALLBACK_T_MAX)
    extras["t_star"] = t_star
    if status != OPTIMAL:
        # the centroid is always in the hull: infeasibility is a numerical failure
        extras["solver_status"] = status
        return Quality(False, float("nan"), status=SOLVER_FAILED, extras=extras)
    assert weights is not None
    sigma = stability_index(t_star)
    extras["exit_point"] = (1.0 - t_star) * centroid
    if rank < 6:
        # Zheng & Qian: a hull of dimension < 6 has no interior, the origin cannot be interior
        return Quality(False, min(sigma, 0.0), status=RANK_DEFICIENT, extras=extras)
    fc, margin = decided(sigma)
    return Quality(fc, margin, status=OPTIMAL, extras=extras)


def _check(options: dict[str, Any]) -> None:
    check_int(options, "edges", 3)
    check_float(options, "t_max", minimum=1.0, strict=True)


SPEC = MethodSpec(
    name="ray_shooting",
    family="polyhedral",
    cones="polyhedral",
    margin="Zheng & Qian stability index 1 - 1/t* of the ray from the centroid through the origin",
    reference="Liu 1999 (IEEE T-RA 15(1)); Zheng & Qian 2005 (IEEE T-RO 21(3))",
    run=run,
    options={"edges": 8, "t_max": 1e9},
    check_options=_check,
)
