"""Exact force-closure test as a second-order cone program (the ground truth).

Murray, Li & Sastry, *A Mathematical Introduction to Robotic Manipulation* (1994), Prop. 5.2:
a grasp is force closure iff G is onto R^6 and some internal force ``f`` in N(G) lies strictly
inside every friction cone. With exact quadratic cones that is the SOCP

    maximise s  s.t.  G f = 0,  sum_i f_n,i = m,  |f_t,i| <= mu_i f_n,i - s

(soft finger: ``|(f_t,i, (mu_i / mu_t,i) tau_i)| <= mu_i f_n,i - s``; frictionless contact:
``f_n,i >= s``), solved with Clarabel's own API (Goulart & Chen, *Clarabel: An interior-point
solver for conic programs with quadratic objectives*, 2024). Force closure iff rank G = 6 and
s* > 10 tol (a smaller s* is the boundary within the solver's tolerance, reported as
0); the margin is s* [N of normal force per contact, with the mean normal force 1 N].

Hot path (about 0.14 ms for m = 4 on a 2-core machine, against 0.35 ms before): the constraint
matrix is written directly in CSC form from a structure cached per pattern of contact kinds (only
G, mu and mu_t change between grasps), handed to Clarabel without scipy, with cached settings,
the rank from LAPACK's gesdd, and iterative refinement off (see :func:`_settings`).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import clarabel
import numpy as np
from scipy.linalg import lapack

from graspbench.contacts import ContactSet
from graspbench.methods import MethodSpec
from graspbench.methods._clarabel import Csc as _Csc
from graspbench.methods._clarabel import settings as clarabel_settings
from graspbench.methods._clarabel import solve as _solve
from graspbench.methods._common import check_float, check_int, decided
from graspbench.methods._linalg import SKEW as _SKEW
from graspbench.quality import (
    INACCURATE,
    INFEASIBLE,
    OPTIMAL,
    RANK_DEFICIENT,
    SOLVER_FAILED,
    Quality,
)
from graspbench.wrench import RANK_TOL, GraspMatrix

_SOLVED = {clarabel.SolverStatus.Solved}
_ALMOST = {clarabel.SolverStatus.AlmostSolved}
_INFEASIBLE = {
    clarabel.SolverStatus.PrimalInfeasible,
    clarabel.SolverStatus.AlmostPrimalInfeasible,
}


def _kinds(cs: ContactSet) -> tuple[bool, tuple[tuple[bool, bool], ...]]:
    """The pattern that fixes the SOCP's structure: soft or not, (friction, torsion) per contact."""
    mus = cs.friction.tolist()
    if cs.torsional_friction is None:
        return False, tuple((mu > 0, False) for mu in mus)
    muts = cs.torsional_friction.tolist()
    return True, tuple((mu > 0, mut > 0) for mu, mut in zip(mus, muts, strict=True))


class _Structure:
    """Sparsity pattern and constant data of the SOCP for one pattern of contact kinds.

    Built once per pattern (cached): only G, mu and mu_t change from grasp to grasp.
    Candidate columns per contact are ``t1, t2, n`` (and ``tau_n`` for soft fingers); ``order``
    picks them in the order of :mod:`graspbench.wrench` (f_n, [f_t1, f_t2], [tau_n]).
    """

    def __init__(self, soft: bool, kinds: tuple[tuple[bool, bool], ...]) -> None:
        m = len(kinds)
        width = 4 if soft else 3
        order: list[int] = []
        coef_base: list[float] = []  # the cone coefficient of each column (mu-dependent: 0)
        cone_row: list[int] = []
        fn_cols: list[int] = []
        self.fric_cols: list[int] = []  # f_n columns whose coefficient is -mu_i
        self.fric_contacts: list[int] = []
        tors_cols: list[int] = []
        tors_contacts: list[int] = []
        tors_scale: list[bool] = []  # True: -mu_i / mu_t,i; False: -1 / mu_t,i
        s_rows: list[int] = []
        cones: list[Any] = [clarabel.ZeroConeT(7)]
        row = 7
        flat: list[int] = []  # f_n columns of contacts with the normal column alone
        for i, (friction, torsion) in enumerate(kinds):
            base = width * i
            fn_cols.append(len(order))
            size = 1 + 2 * friction + torsion
            if size == 1:
                flat.append(len(order))
                order.append(base + 2)
                coef_base.append(-1.0)
                cone_row.append(-1)  # set below: the nonnegative rows come last
                continue
            if friction:
                self.fric_cols.append(len(order))
                self.fric_contacts.append(i)
            order.append(base + 2)
            coef_base.append(0.0 if friction else -1.0)
            cone_row.append(row)
            if friction:
                order += [base, base + 1]
                coef_base += [-1.0, -1.0]
                cone_row += [row + 1, row + 2]
            if torsion:
                tors_cols.append(len(order))
                tors_contacts.append(i)
                tors_scale.append(friction)
                order.append(base + 3)
                coef_base.append(0.0)
                cone_row.append(row + size - 1)
            s_rows.append(row)
            cones.append(clarabel.SecondOrderConeT(size))
            row += size
        for col in flat:
            cone_row[col] = row
            s_rows.append(row)
            row += 1
        if flat:
            cones.append(clarabel.NonnegativeConeT(len(flat)))
        n = len(order)
        self.m, self.n, self.rows = m, n, row
        self.soft = soft
        self.order = np.array(order, dtype=np.intp)
        self.coef_base = np.array(coef_base)
        self.tors_cols = np.array(tors_cols, dtype=np.intp)
        self.tors_contacts = np.array(tors_contacts, dtype=np.intp)
        self.tors_scale = np.array(tors_scale, dtype=bool)
        self.cones = cones
        self.n_s = len(s_rows)
        # each column of f: rows 0-5 (G), row 6 (sum f_n) for normal columns, its cone row
        is_fn = np.zeros(n, dtype=bool)
        is_fn[fn_cols] = True
        self.keep = np.ones((n, 8), dtype=bool)
        self.keep[:, 6] = is_fn
        rows2d = np.empty((n, 8), dtype=np.int64)
        rows2d[:, :6] = np.arange(6)
        rows2d[:, 6] = 6
        rows2d[:, 7] = cone_row
        self.indices = rows2d[self.keep].tolist() + s_rows
        indptr = [0, *np.cumsum(7 + is_fn.astype(np.int64)).tolist()]
        indptr.append(indptr[-1] + self.n_s)
        self.indptr = indptr
        nv = n + 1
        self.p = _Csc([], [], [0] * (nv + 1), (nv, nv))
        self.q = [0.0] * n + [-1.0]
        self.b = [0.0] * row
        self.b[6] = float(m)


@lru_cache(maxsize=256)
def _structure(soft: bool, kinds: tuple[tuple[bool, bool], ...]) -> _Structure:
    return _Structure(soft, kinds)


def _columns(cs: ContactSet, st: _Structure) -> np.ndarray:
    """G (6, n) over every wrench basis, columns as :func:`graspbench.wrench.grasp_matrix`."""
    m = st.m
    frames = cs.frames
    skew = ((cs.positions - cs.center) * cs.torque_scale) @ _SKEW
    bottom = skew.reshape(m, 3, 3) @ frames
    if st.soft:
        cand = np.zeros((m, 6, 4))
        cand[:, :3, :3] = frames
        cand[:, 3:, :3] = bottom
        cand[:, 3:, 3] = cs.torque_scale * cs.normals
    else:
        cand = np.concatenate((frames, bottom), axis=1)
    return np.asarray(cand.transpose(1, 0, 2).reshape(6, -1)[:, st.order])


def _rank(g: np.ndarray) -> int:
    """Numerical rank of G as :func:`graspbench.wrench.matrix_rank` (LAPACK gesdd directly)."""
    s = lapack.dgesdd(g, compute_uv=0)[1]
    if s.size == 0 or s[0] <= 0:
        return 0
    return int(np.count_nonzero(s > RANK_TOL * s[0]))


def _problem(cs: ContactSet, st: _Structure, g: np.ndarray) -> tuple[Any, ...]:
    """Clarabel data ``(P, q, A, b, cones)`` of the SOCP, A assembled directly in CSC form.

    Variables ``x = [f, s]``. Rows of ``b - A x``: 6 + 1 equalities (G f = 0, sum f_n = m), one
    second-order cone per contact with a tangential or torsion column, in contact order, then one
    nonnegative row ``f_n - s >= 0`` per contact with the normal column alone.
    """
    coef = st.coef_base.copy()
    if st.fric_cols:
        coef[st.fric_cols] = -cs.friction[st.fric_contacts]
    if st.tors_cols.size:
        assert cs.torsional_friction is not None
        i = st.tors_contacts
        top = np.where(st.tors_scale, cs.friction[i], 1.0)
        coef[st.tors_cols] = -top / cs.torsional_friction[i]
    data2d = np.empty((st.n, 8))
    data2d[:, :6] = g.T
    data2d[:, 6] = 1.0
    data2d[:, 7] = coef
    data = data2d[st.keep].tolist()
    data += [1.0] * st.n_s
    a = _Csc(data, st.indices, st.indptr, (st.rows, st.n + 1))
    return st.p, st.q, a, st.b, st.cones


def build_socp(cs: ContactSet, gm: GraspMatrix | None = None) -> tuple[Any, ...]:
    """Clarabel data ``(P, q, A, b, cones, n)`` of the SOCP above; variables ``x = [f, s]``.

    P and A as scipy CSC matrices, q and b as arrays (for inspection and other solvers; the hot
    path hands Clarabel the same data without scipy). ``gm`` is accepted for compatibility; the
    columns are those of :func:`graspbench.wrench.grasp_matrix`.
    """
    del gm
    st = _structure(*_kinds(cs))
    p, q, a, b, cones = _problem(cs, st, _columns(cs, st))
    return p.scipy(), np.array(q), a.scipy(), np.array(b), list(cones), st.n


def _settings(tol: float, max_iter: int) -> Any:
    # Iterative refinement off: 25 us less per solve, and on 1,500 varied grasps (rank-deficient,
    # frictionless, soft) the same verdicts, s* within 1e-8, and infeasibility found in 5-6
    # iterations on the 13 rank-deficient grasps with frictionless contacts where, with
    # refinement, Clarabel hit max_iter, stalled (InsufficientProgress) or stopped
    # AlmostPrimalInfeasible.
    return clarabel_settings(tol, tol, tol, max_iter=max_iter, presolve=False, refinement=False)


def run(cs: ContactSet, *, tol: float = 1e-8, max_iter: int = 100) -> Quality:
    """Solve the force-closure SOCP of ``cs``; see the module docstring."""
    st = _structure(*_kinds(cs))
    g = _columns(cs, st)
    p, q, a, b, cones = _problem(cs, st, g)
    n = st.n
    rank = _rank(g)
    sol = _solve(p, q, a, b, cones, _settings(float(tol), int(max_iter)))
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
    force = x[:n]
    if rank < 6:
        return Quality(False, min(s_star, 0.0), status=RANK_DEFICIENT, extras=extras, force=force)
    status = OPTIMAL if sol.status in _SOLVED else INACCURATE
    # s* within the solver's tolerance of zero is the boundary, not force closure
    fc, margin = decided(s_star, tol=10.0 * tol)
    return Quality(fc, margin, status=status, extras=extras, force=force)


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
