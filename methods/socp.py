"""Exact force-closure test as a second-order cone program (the ground truth).

Murray, Li & Sastry, *A Mathematical Introduction to Robotic Manipulation* (1994), Prop. 5.2:
a grasp is force closure iff G is onto R^6 and some internal force ``f`` in N(G) lies strictly
inside every friction cone. With exact quadratic cones that is the SOCP

    maximise s  s.t.  G f = 0,  sum_i f_n,i = m,  |f_t,i| <= mu_i f_n,i - s

(soft finger: ``|(f_t,i, (mu_i / mu_t,i) tau_i)| <= mu_i f_n,i - s``; frictionless contact:
``f_n,i >= s``), solved with Clarabel's own API (Goulart & Chen, *Clarabel: An interior-point
solver for conic programs with quadratic objectives*, 2024). Force closure iff rank G = 6 and
s* > 0; the margin is s* [N of normal force per contact, with the mean normal force 1 N].
"""

from __future__ import annotations

from typing import Any

import clarabel
import numpy as np
from scipy import sparse

from graspbench.contacts import ContactSet
from graspbench.methods import MethodSpec
from graspbench.methods._common import check_float, check_int
from graspbench.quality import (
    INACCURATE,
    INFEASIBLE,
    OPTIMAL,
    RANK_DEFICIENT,
    SOLVER_FAILED,
    Quality,
)
from graspbench.wrench import GraspMatrix, grasp_matrix, matrix_rank

_SOLVED = {clarabel.SolverStatus.Solved}
_ALMOST = {clarabel.SolverStatus.AlmostSolved}
_INFEASIBLE = {
    clarabel.SolverStatus.PrimalInfeasible,
    clarabel.SolverStatus.AlmostPrimalInfeasible,
}


def build_socp(cs: ContactSet, gm: GraspMatrix | None = None) -> tuple[Any, ...]:
    """Clarabel data ``(P, q, A, b, cones, n)`` of the SOCP above; variables ``x = [f, s]``.

    Rows of ``b - A x``: 6 + 1 equalities (G f = 0, sum f_n = m), then one cone per contact.
    """
    gm = grasp_matrix(cs) if gm is None else gm
    n = gm.n
    nv = n + 1
    rows: list[np.ndarray] = []
    cones: list[Any] = []
    eq = np.zeros((7, nv))
    eq[:6, :n] = gm.matrix
    for block in gm.blocks:
        eq[6, block.start] = 1.0
    b_eq = np.zeros(7)
    b_eq[6] = float(cs.m)
    rows.append(eq)
    cones.append(clarabel.ZeroConeT(7))
    nonneg: list[np.ndarray] = []
    for i, block in enumerate(gm.blocks):
        fn = block.start
        size = block.stop - block.start
        mu = float(cs.friction[i])
        if size == 1:  # frictionless: f_n - s >= 0
            row = np.zeros(nv)
            row[fn] = -1.0
            row[-1] = 1.0
            nonneg.append(row)
            continue
        cone = np.zeros((size, nv))
        if gm.friction_columns[i]:
            # (mu f_n - s, f_t1, f_t2 [, mu/mu_t tau]) in SOC
            cone[0, fn] = -mu
            cone[1, fn + 1] = -1.0
            cone[2, fn + 2] = -1.0
            if gm.torsion_columns[i]:
                assert cs.torsional_friction is not None
                cone[3, fn + 3] = -mu / float(cs.torsional_friction[i])
        else:  # frictionless soft finger with torsion: (f_n - s, tau / mu_t) in SOC
            assert cs.torsional_friction is not None
            cone[0, fn] = -1.0
            cone[1, fn + 1] = -1.0 / float(cs.torsional_friction[i])
        cone[0, -1] = 1.0
        rows.append(cone)
        cones.append(clarabel.SecondOrderConeT(size))
    if nonneg:
        rows.append(np.array(nonneg))
        cones.append(clarabel.NonnegativeConeT(len(nonneg)))
    a = np.vstack(rows)
    b = np.concatenate([b_eq, np.zeros(a.shape[0] - 7)])
    q = np.zeros(nv)
    q[-1] = -1.0
    p = sparse.csc_matrix((nv, nv))
    return p, q, sparse.csc_matrix(a), b, cones, n


def _settings(tol: float, max_iter: int) -> Any:
    settings = clarabel.DefaultSettings()
    settings.verbose = False
    settings.tol_gap_abs = tol
    settings.tol_gap_rel = tol
    settings.tol_feas = tol
    settings.max_iter = max_iter
    settings.presolve_enable = False
    return settings


def run(cs: ContactSet, *, tol: float = 1e-8, max_iter: int = 100) -> Quality:
    """Solve the force-closure SOCP of ``cs``; see the module docstring."""
    gm = grasp_matrix(cs)
    p, q, a, b, cones, n = build_socp(cs, gm)
    rank = matrix_rank(gm.matrix)
    solver = clarabel.DefaultSolver(p, q, a, b, cones, _settings(tol, max_iter))
    sol = solver.solve()
    extras: dict[str, Any] = {"rank": rank, "iterations": int(sol.iterations)}
    if sol.status in _INFEASIBLE:
        # no internal force with a positive total normal force exists at all
        extras["s_star"] = float("-inf")
        status = RANK_DEFICIENT if rank < 6 else INFEASIBLE
        return Quality(False, float("-inf"), status=status, extras=extras)
    if sol.status not in _SOLVED | _ALMOST:
        extras["solver_status"] = str(sol.status)
        return Quality(False, 0.0, status=SOLVER_FAILED, extras=extras)
    x = np.asarray(sol.x, dtype=float)
    s_star = float(x[-1])
    extras["s_star"] = s_star
    force = x[:n].copy()
    if rank < 6:
        return Quality(False, min(s_star, 0.0), status=RANK_DEFICIENT, extras=extras, force=force)
    status = OPTIMAL if sol.status in _SOLVED else INACCURATE
    return Quality(s_star > 0.0, s_star, status=status, extras=extras, force=force)


def _check(options: dict[str, Any]) -> None:
    check_float(options, "tol", minimum=0.0, strict=True)
    check_int(options, "max_iter", 1)


SPEC = MethodSpec(
    name="socp",
    family="exact",
    cones="quadratic",
    margin="s*: largest uniform distance of an internal force inside every cone (sum f_n = m)",
    reference="Murray, Li & Sastry 1994, Prop. 5.2; solved with Clarabel (Goulart & Chen 2024)",
    run=run,
    options={"tol": 1e-8, "max_iter": 100},
    check_options=_check,
)
