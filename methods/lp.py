"""Force closure of polyhedral cones as one linear program, solved with HiGHS (highspy).

With inscribed polyhedral cones, a grasp of rank 6 is force closure iff the origin is a strictly
positive combination of all primitive wrenches ``w_j`` (Murray, Li & Sastry 1994, Prop. 5.2 with
the cones written by their generators; the LP form as in Trinkle, *A quantitative test for form
closure grasps*, IROS 1992). The LP of ``DESIGN.md``:

    maximise t  s.t.  sum_j lam_j w_j = 0,  lam_j >= t,  sum_j lam_j = 1

is solved with the substitution ``lam_j = t + mu_j``, ``mu_j >= 0`` (7 rows, N + 1 columns):

    maximise t  s.t.  t sum_j w_j + sum_j mu_j w_j = 0,  N t + sum_j mu_j = 1,  mu >= 0, t free

by a compiled dense two-phase simplex method (:mod:`graspbench.methods._jit_lp`), whose final
basis is accepted only once its primal and dual feasibility are recomputed from the data and
checked; where it has no such answer (an infeasible LP, an iteration limit, a failed check)
highspy's own API decides (Huangfu & Hall, *Parallelizing the dual revised simplex method*,
2018; one thread, presolve and scaling off: they cost more than they save on 7 well-scaled
rows), and ``extras["solver"]`` says ``"highs"``. Option ``solver="highs"`` asks HiGHS alone
(the cross-check: the same t* to 1e-12 in ``tests/test_highs_shared.py``).
``t* <= 1 / N`` always.

Margin: ``t*`` (dimensionless weight), force closure iff rank G = 6 and ``t* > 1e-10``. Values in
``(0, 1e-10]`` are read as 0 (the origin on the boundary). If no affine combination of the
primitive wrenches reaches the origin the LP is infeasible: margin ``-inf``, status
``infeasible``. Rank G < 6 never passes (status ``rank_deficient``, margin ``min(t*, 0)``).
When ``t* >= 0`` the optimal weights are returned as an internal force (local coordinates of
:mod:`graspbench.wrench`, total normal force 1 N), so :meth:`Quality.residual` can check it;
with ``t* < 0`` some weights are negative, no force inside the cones exists, and none is returned.
When HiGHS stops without an answer the status is ``solver_failed`` with margin nan.

Hot path: for point contacts with friction the primitive wrenches and the rank of G come from one
product of the frame axes with the contacts' cross-product matrices; the HiGHS model and its
matrix buffer (when HiGHS is asked) are kept per thread (only the coefficients change).
"""

from __future__ import annotations

import functools
import math
import threading
from typing import Any

import highspy
import numpy as np

from graspbench.contacts import ContactSet
from graspbench.methods import MethodSpec
from graspbench.methods._common import RANK_CERTIFY, check_choice, decided
from graspbench.methods._highs import run as run_highs
from graspbench.methods._highs import thread_highs
from graspbench.methods._hull import check_edges, primitive_points, unit_ring, wrench_rank
from graspbench.quality import (
    INFEASIBLE,
    OPTIMAL,
    RANK_DEFICIENT,
    SOLVER_FAILED,
    Quality,
)
from graspbench.wrench import RANK_TOL, local_cone_points, matrix_rank

#: ``t*`` at or below this is read as "not strictly positive" (simplex noise is ~1e-16)
T_TOL = 1e-10

#: the answer of :func:`graspbench.methods._jit_lp.solve_lp` for a checked optimal basis
OPTIMAL_LP = 0
#: ``solver``: the compiled dense simplex (HiGHS where it has no checked answer), or HiGHS alone
SOLVERS = ("dense", "highs")
_NOT_ASKED = (-1, math.nan, np.zeros(0))

_local = threading.local()
_INFEASIBLE = {
    highspy.HighsModelStatus.kInfeasible,
    highspy.HighsModelStatus.kUnboundedOrInfeasible,
}


def _highs() -> highspy.Highs:
    """One silent HiGHS instance per thread, reused across calls."""
    # one thread (thread_highs): waking HiGHS's worker pool costs 3-4x the whole solve of 7 rows
    return thread_highs(
        "lp",
        presolve="off",
        # unit normal forces and gamma-scaled torques: already well scaled (about 10 % faster)
        simplex_scale_strategy=0,
    )


def _template(n_pts: int) -> tuple[highspy.HighsLp, np.ndarray]:
    """The LP's fixed part for N primitives and its (N + 1, 7) matrix values, kept per thread.

    The fixed part: bounds, cost, sparsity; the values come with their constant entries filled.
    """
    cache: dict[int, tuple[highspy.HighsLp, np.ndarray]] = _local.__dict__.setdefault(
        "templates", {}
    )
    entry = cache.get(n_pts)
    if entry is None:
        lp = highspy.HighsLp()
        lp.num_col_ = n_pts + 1
        lp.num_row_ = 7
        cost = np.zeros(n_pts + 1)
        cost[-1] = 1.0
        lower = np.zeros(n_pts + 1)
        lower[-1] = -highspy.kHighsInf
        lp.col_cost_ = cost
        lp.col_lower_ = lower
        lp.col_upper_ = np.full(n_pts + 1, highspy.kHighsInf)
        rhs = np.zeros(7)
        rhs[6] = 1.0
        lp.row_lower_ = rhs
        lp.row_upper_ = rhs
        lp.sense_ = highspy.ObjSense.kMaximize
        lp.a_matrix_.format_ = highspy.MatrixFormat.kColwise
        lp.a_matrix_.start_ = np.arange(0, 7 * (n_pts + 2), 7, dtype=np.int32)
        lp.a_matrix_.index_ = np.tile(np.arange(7, dtype=np.int32), n_pts + 1)
        values = np.empty((n_pts + 1, 7))
        values[:n_pts, 6] = 1.0
        values[n_pts, 6] = float(n_pts)
        entry = cache[n_pts] = (lp, values)
    return entry


def _lp(points: np.ndarray) -> highspy.HighsLp:
    """The LP of the module docstring: columns ``mu_1 .. mu_N, t``, rows (w; 1) and (sum w; N)."""
    n_pts = points.shape[0]
    lp, values = _template(n_pts)
    values[:n_pts, :6] = points
    np.sum(points, axis=0, out=values[n_pts, :6])
    lp.a_matrix_.value_ = values.ravel()
    return lp


@functools.lru_cache(maxsize=64)
def _ring(edges: int) -> np.ndarray:
    """(k, 3) ring coefficients ``(1, cos th_j, sin th_j)`` of the unit-friction generators."""
    ring = np.ascontiguousarray(unit_ring(edges)[:, :3])
    ring.setflags(write=False)
    return ring


@functools.lru_cache(maxsize=64)
def _ring_t1_t2_n(edges: int) -> np.ndarray:
    """(k, 3) the same coefficients in the frame's column order ``(cos th_j, sin th_j, 1)``."""
    ring = np.ascontiguousarray(_ring(edges)[:, [1, 2, 0]])
    ring.setflags(write=False)
    return ring


def _point_contact_data(cs: ContactSet, edges: int) -> tuple[np.ndarray, int]:
    """Primitive wrenches (m k, 6) and rank G for point contacts that all have friction.

    G's columns per contact are its frame axes ``(t1, t2, n)`` and their torques; each generator
    ``n + mu (cos th t1 + sin th t2)`` is a combination of them, so one compiled pass gives both
    the points (:func:`graspbench.methods._hull.primitive_points`'s rows, equal up to rounding)
    and a rank-6 bound (the SVD of :func:`graspbench.methods._hull.wrench_rank`'s columns where
    it does not certify).
    """
    from graspbench.methods._jit_lp import point_contact_data

    m = cs.m
    g = np.empty((6, 3 * m))
    points = np.empty((m * edges, 6))
    certified = point_contact_data(
        cs.positions,
        cs.frames,
        cs.center,
        cs.torque_scale,
        cs.friction,
        _ring_t1_t2_n(edges),
        RANK_CERTIFY,
        g,
        points,
    )
    return points, 6 if certified else matrix_rank(g, RANK_TOL)


def _local_generators(cs: ContactSet, edges: int) -> list[np.ndarray]:
    """Per contact, its cone generators in the local coordinates of its block of G.

    Rows in the order of :func:`graspbench.wrench.primitive_wrenches`; columns
    (f_n, [f_t1, f_t2], [tau_n]) as the block has them.
    """
    soft = cs.model == "soft"
    out: list[np.ndarray] = []
    for i in range(cs.m):
        mu = float(cs.friction[i])
        mu_t = 0.0 if cs.torsional_friction is None else float(cs.torsional_friction[i])
        cols = [0] + ([1, 2] if mu > 0 else []) + ([3] if soft and mu_t > 0 else [])
        out.append(local_cone_points(mu, mu_t, edges, soft)[:, cols])
    return out


def internal_force(cs: ContactSet, edges: int, weights: np.ndarray) -> np.ndarray:
    """(n,) local force coordinates of ``sum_j weights_j w_j`` (weights over primitives)."""
    if cs.model == "point" and bool(np.all(cs.friction > 0.0)):
        per = weights.reshape(cs.m, edges) @ _ring(edges)  # (m, 3): sums of lam, lam cos, lam sin
        per[:, 1:] *= cs.friction[:, None]
        return per.ravel()
    parts: list[np.ndarray] = []
    start = 0
    for gen in _local_generators(cs, edges):
        parts.append(gen.T @ weights[start : start + gen.shape[0]])
        start += gen.shape[0]
    return np.concatenate(parts)


def _dense(points: np.ndarray) -> tuple[int, float, np.ndarray]:
    """``(answer, t*, mu)`` of the compiled dense simplex (:mod:`graspbench.methods._jit_lp`)."""
    from graspbench.methods._jit_lp import solve_lp

    x = np.empty(points.shape[0])
    answer, t_star = solve_lp(np.ascontiguousarray(points, dtype=float), x)
    return int(answer), float(t_star), x


def run(cs: ContactSet, *, edges: int = 8, solver: str = "dense") -> Quality:
    """Solve the LP of the module docstring for ``cs`` (``solver="highs"``: HiGHS alone)."""
    uniform = cs.model == "point" and float(cs.friction.min()) > 0.0
    if uniform:
        points, rank = _point_contact_data(cs, edges)
    else:
        points = primitive_points(cs, edges)
        rank = wrench_rank(cs)
    n_pts = points.shape[0]
    extras: dict[str, Any] = {"rank": rank, "points": n_pts}
    answer, t_star, x = _dense(points) if solver == "dense" else _NOT_ASKED
    if answer != OPTIMAL_LP:  # no checked optimal basis (or infeasible, rare): HiGHS decides
        extras["solver"] = "highs"
        h = _highs()
        h.passModel(_lp(points))
        status = run_highs(h)
        if status in _INFEASIBLE:
            extras["t_star"] = float("-inf")
            return Quality(
                False,
                float("-inf"),
                status=RANK_DEFICIENT if rank < 6 else INFEASIBLE,
                extras=extras,
            )
        if status != highspy.HighsModelStatus.kOptimal:
            extras["solver_status"] = h.modelStatusToString(status)
            return Quality(False, float("nan"), status=SOLVER_FAILED, extras=extras)
        sol = np.asarray(h.getSolution().col_value, dtype=float)
        t_star, x = float(sol[-1]), sol[:n_pts]
    extras["t_star"] = t_star
    # lam = mu + t* is a force inside the cones only when t* >= 0
    force = None
    if t_star >= 0.0:
        lam = x + t_star
        if uniform:  # internal_force's point-contact branch, inline
            per = lam.reshape(cs.m, edges) @ _ring(edges)
            per[:, 1:] *= cs.friction[:, None]
            force = per.ravel()
        else:
            force = internal_force(cs, edges, lam)
    if rank < 6:
        return Quality(False, min(t_star, 0.0), status=RANK_DEFICIENT, extras=extras, force=force)
    fc, margin = decided(t_star, T_TOL)
    return Quality(fc, margin, status=OPTIMAL, extras=extras, force=force)


def _check(options: dict[str, Any]) -> None:
    check_edges(options)
    check_choice(options, "solver", SOLVERS)


SPEC = MethodSpec(
    name="lp",
    family="polyhedral",
    cones="polyhedral",
    margin="t*: largest minimum weight of a convex combination of primitive wrenches equal to 0",
    reference="LP of Murray, Li & Sastry 1994 Prop. 5.2 / Trinkle 1992; HiGHS (Huangfu & Hall)",
    run=run,
    options={"edges": 8, "solver": "dense"},
    check_options=_check,
)
