"""Signed distance from the origin to the polyhedral L1 grasp wrench space, as QPs (qpsolvers).

The L1 grasp wrench space of Ferrari & Canny (*Planning optimal grasps*, ICRA 1992) with inscribed
polyhedral cones is ``H = conv{w_j}`` over the primitive wrenches (``edges`` generators per
contact, unit normal force). The grasp is force closure iff the origin is interior to H. The
distance from the origin to H is the minimum-norm point QP

    d^2 = min_lambda |W^T lambda|^2  s.t.  lambda >= 0,  sum lambda = 1

solved by any backend that qpsolvers finds installed (option ``solver``); a small Tikhonov term
``delta |lambda|^2`` (``delta = 1e-8``) makes the Hessian positive definite for the backends that
need it (quadprog, daqp), the same for every backend. The returned point ``x = W^T lambda`` lies
in H, so the true distance is within ``[sqrt(|x|^2 - delta |lambda|^2), |x|]``.

Inside, the margin is the largest r such that the origin can move a distance r along each of
12 signed axes ``d_k = +-v_k`` and stay in H, with v_1..v_6 the principal axes of the primitive
wrenches (orthonormal eigenvectors of ``W^T W``; they turn with the grasp, so r* does not depend
on the orientation of the object frame, as the coordinate axes ``+-e_k`` would):

    r* = max r  s.t.  W^T lambda_k = r d_k,  lambda_k >= 0,  sum lambda_k = 1  (k = 1..12)

equivalently the radius of the largest origin-centred cross-polytope ``r conv{d_k}`` inside H,
so ``epsilon_L1 <= r* <= sqrt(6) epsilon_L1``. (Where eigenvalues of ``W^T W`` repeat, as for
symmetric grasps, the axes within that eigenspace are numpy's choice: still a valid margin with
those bounds, but no longer independent of the frame.) It separates into one LP per axis (r* is
the least of the 12 optima), each solved by the same backend as a QP with the regularisation
``1e-8 |(lambda, s)|^2``, which makes its solution unique (so every backend returns the same
point) and can only lower r*, by about 1e-8. The grasp is force closure iff rank G = 6 and
r* > ``tol``; the margin is r* then. Otherwise (the axis LPs are infeasible when the origin is
outside H) the margin is ``-|x|`` from the distance QP (minus the distance, as DESIGN.md fixes
for hulls), or 0 when the axis LPs put the origin on the boundary (r* <= ``tol``). The axis LPs
run first: at an interior origin the distance QP is degenerate (its optimum 0 is attained by
many weights) and some backends (HiGHS) stall on it. Margins are in wrench units (N, and N for
the gamma-scaled torques).
"""

from __future__ import annotations

import warnings
from typing import Any

import numpy as np
import qpsolvers
from numpy.typing import NDArray
from scipy import sparse

from graspbench.contacts import ContactSet
from graspbench.exceptions import SolverError
from graspbench.methods import MethodSpec
from graspbench.methods._common import check_choice, check_float, check_int
from graspbench.quality import INACCURATE, OPTIMAL, RANK_DEFICIENT, SOLVER_FAILED, Quality
from graspbench.wrench import grasp_rank, stacked_primitive_wrenches

FloatArray = NDArray[np.float64]

#: backends that take equality constraints and bounds (qpsolvers names), in preference order.
#: osqp is left out: its ADMM stops at 100,000 iterations without converging on some of the
#: degenerate axis LPs (measured on random 4-contact grasps), so its verdicts would not be its own.
_FITS = ("clarabel", "daqp", "highs", "proxqp", "quadprog", "scs")
SOLVERS: tuple[str, ...] = tuple(s for s in _FITS if s in qpsolvers.available_solvers)
#: backend accuracy settings (their own names): quirks are data, not branches
ACCURACY: dict[str, dict[str, Any]] = {
    "clarabel": {"tol_gap_abs": 1e-9, "tol_gap_rel": 1e-9, "tol_feas": 1e-9},
    "scs": {"eps_abs": 1e-10, "eps_rel": 1e-10, "max_iters": 200000},
    "proxqp": {"eps_abs": 1e-10, "eps_rel": 0.0},
    "highs": {"time_limit": 2.0, "qp_iteration_limit": 20000},
    "daqp": {},
    "quadprog": {},
}
_DENSE = set(qpsolvers.dense_solvers)
REGULARISATION = 1e-8
LP_REGULARISATION = 1e-8
FEASIBLE_TOL = 1e-6

_AXES = np.vstack([np.eye(6), -np.eye(6)])


def _solve(
    solver: str,
    p: FloatArray,
    q: FloatArray,
    a: FloatArray,
    b: FloatArray,
    lb: FloatArray,
    feasible_ok: bool = False,
) -> tuple[FloatArray | None, bool]:
    """Solve ``min 1/2 x^T P x + q^T x, A x = b, x >= lb`` with a qpsolvers backend.

    Returns the solution (None without one) and whether the backend flagged it optimal. With
    ``feasible_ok`` a point the backend does not flag is still returned when it satisfies the
    constraints to ``FEASIBLE_TOL`` (HiGHS's QP solver leaves some axis LPs at the right point,
    residual ~3e-7, without the flag); for the axis LPs a feasible point is a certificate.
    """
    if solver in _DENSE:
        mats: tuple[Any, Any] = (p, a)
    else:
        mats = (sparse.csc_matrix(p), sparse.csc_matrix(a))
    problem = qpsolvers.Problem(mats[0], q, None, None, mats[1], b, lb, None)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            sol = qpsolvers.solve_problem(problem, solver=solver, **ACCURACY.get(solver, {}))
    except (qpsolvers.QPError, ValueError, ArithmeticError) as error:
        raise SolverError(f"qp_distance: backend {solver!r} failed: {error}") from error
    if sol.x is None or not np.all(np.isfinite(sol.x)):
        return None, False
    x = np.asarray(sol.x, dtype=float)
    if sol.found:
        return x, True
    feasible = np.abs(a @ x - b).max() <= FEASIBLE_TOL and (x - lb).min() >= -FEASIBLE_TOL
    return (x if feasible_ok and feasible else None), False


def hull_distance(w: FloatArray, solver: str) -> tuple[float, float, FloatArray] | None:
    """Distance [wrench units] from the origin to ``conv(w)``: upper and lower bounds, point.

    Parameters
    ----------
    w : (N, 6) points.
    solver : a qpsolvers backend name.

    Returns
    -------
    (d, d_low, x): ``d = |x|`` with x (6,) the nearest point found (a point of the hull), and
    ``d_low`` the lower bound left by the regularisation; None when the backend found nothing.
    """
    n_pts = len(w)
    p = 2.0 * (w @ w.T) + 2.0 * REGULARISATION * np.eye(n_pts)
    lam, _ = _solve(solver, p, np.zeros(n_pts), np.ones((1, n_pts)), np.ones(1), np.zeros(n_pts))
    if lam is None:
        return None
    lam = np.maximum(lam, 0.0)
    lam /= lam.sum()
    x = w.T @ lam
    d = float(np.linalg.norm(x))
    d_low = float(np.sqrt(max(d * d - REGULARISATION * float(lam @ lam), 0.0)))
    return d, d_low, x


def principal_axes(w: FloatArray) -> FloatArray:
    """(12, 6) the signed principal axes ``+-v_k`` of the points: eigenvectors of ``W^T W``.

    They turn with the grasp (a rigid motion maps every wrench by ``blockdiag(R, R)``), so a
    margin measured along them does not depend on the object frame's orientation.
    """
    _, vecs = np.linalg.eigh(w.T @ w)
    return np.vstack([vecs.T, -vecs.T])


def axis_margin(
    w: FloatArray, solver: str, axes: FloatArray | None = None
) -> tuple[float | None, bool]:
    """Largest r with ``r d`` in ``conv(w)`` for every signed axis d (see module doc).

    One small regularised LP per axis ``d``: ``max s, W^T lambda = s d, lambda >= 0,
    sum lambda = 1``; r is the least of the optima (None when a backend fails), returned with
    whether the backend flagged every LP optimal. ``axes`` (k, 6) unit directions, default the
    12 signed coordinate axes ``+-e_k``.
    """
    n_pts = len(w)
    nv = n_pts + 1
    a = np.zeros((7, nv))
    a[:6, :n_pts] = w.T
    a[6, :n_pts] = 1.0
    b = np.zeros(7)
    b[6] = 1.0
    q = np.zeros(nv)
    q[-1] = -1.0
    p = LP_REGULARISATION * np.eye(nv)
    lb = np.zeros(nv)
    best = float("inf")
    flagged = True
    for axis in _AXES if axes is None else axes:
        a[:6, -1] = -axis
        x, exact = _solve(solver, p, q, a, b, lb, feasible_ok=True)
        if x is None:
            return None, False
        flagged &= exact
        best = min(best, float(x[-1]))
    return best, flagged


def run(cs: ContactSet, *, solver: str = "clarabel", edges: int = 8, tol: float = 1e-7) -> Quality:
    """Signed QP distance of ``cs``'s L1 wrench space; see the module docstring."""
    w, _ = stacked_primitive_wrenches(cs, edges)
    rank = grasp_rank(cs)
    extras: dict[str, Any] = {"rank": rank, "n_points": len(w), "solver": solver}
    if rank == 6:
        # the axis LPs first: they decide an interior origin, where the distance QP is
        # degenerate (its optimum 0 is attained by many weights, which some backends dislike)
        r, flagged = axis_margin(w, solver, principal_axes(w))
        extras["axis_margin"] = r
        if r is not None and r > tol:
            return Quality(True, r, status=OPTIMAL if flagged else INACCURATE, extras=extras)
    found = hull_distance(w, solver)
    if found is None:
        if rank == 6 and extras["axis_margin"] is not None:
            # the axis LPs found the origin in H (r* <= tol): on the boundary
            return Quality(False, 0.0, status=OPTIMAL, extras=extras)
        extras["failed"] = "distance"
        return Quality(False, float("nan"), status=SOLVER_FAILED, extras=extras)
    dist, dist_low, nearest = found
    extras.update(distance=dist, distance_lower=dist_low, nearest_point=nearest)
    if rank < 6:
        return Quality(False, -dist, status=RANK_DEFICIENT, extras=extras)
    if extras["axis_margin"] is None and dist_low <= tol:
        # the origin is within tol of H, yet the axis LPs failed: undecided, never a pass
        extras["failed"] = "axis_margin"
        return Quality(False, float("nan"), status=SOLVER_FAILED, extras=extras)
    return Quality(False, -dist, status=OPTIMAL, extras=extras)


def _check(options: dict[str, Any]) -> None:
    check_choice(options, "solver", SOLVERS)
    check_int(options, "edges", 3)
    check_float(options, "tol", minimum=0.0, strict=True)


SPEC = MethodSpec(
    name="qp_distance",
    family="polyhedral",
    cones="polyhedral",
    margin="outside: -distance from the origin to the L1 GWS; inside: cross-polytope radius r*",
    reference="Ferrari & Canny 1992 L1 GWS; minimum-norm point QP via qpsolvers (any backend)",
    run=run,
    options={"solver": "clarabel", "edges": 8, "tol": 1e-7},
    check_options=_check,
)
