"""Force closure and optimal grasping forces as linear matrix inequalities (SDP).

Han, Trinkle & Li, *Grasp analysis as linear matrix inequality problems*, IEEE Transactions on
Robotics and Automation 16(6), 2000. Each friction cone is an LMI ``P_i(f_i) >= 0`` that is
linear in the contact's local force coordinates (ordering of :mod:`graspbench.wrench`):

- point contact, ``|f_t| <= mu f_n``::

      P_i = [[mu f_n, 0,      f_t1  ],
             [0,      mu f_n, f_t2  ],
             [f_t1,   f_t2,   mu f_n]]

- soft finger, elliptic model ``(|f_t|/mu)^2 + (tau/mu_t)^2 <= f_n^2``: the 4 x 4 version with
  the scaled torsion ``z = (mu/mu_t) tau`` as a third tangential coordinate::

      P_i = [[mu f_n, 0, 0, f_t1], [0, mu f_n, 0, f_t2], [0, 0, mu f_n, z],
             [f_t1, f_t2, z, mu f_n]]

- frictionless soft finger with torsion: ``[[f_n, tau/mu_t], [tau/mu_t, f_n]]``; frictionless
  point contact: ``[f_n]``.

The eigenvalues of the arrow matrix are ``mu f_n`` and ``mu f_n +- |(f_t, z)|``, so
``P_i >= t I`` says exactly ``|(f_t, z)| <= mu f_n - t``. Force closure (rank G = 6 and an internal
force strictly inside every cone) is the SDP

    maximise t  s.t.  G f = 0,  sum_i f_n,i = m,  blockdiag_i P_i(f) >= t I

and the grasp is force closure iff rank G = 6 and t* > 0; the margin is t* [N, mean normal
force 1 N]. (It coincides with the SOCP's s* by the eigenvalue identity above; the LMI form is the
one that extends to the paper's optimal-force problems, :func:`optimal_grasping_force`.)

Two forms: ``form="direct"`` (the default) writes the SDP straight into Clarabel's
``PSDTriangleConeT`` (upper triangle by columns, off-diagonals times sqrt 2) with no modelling
layer; ``form="cvxpy"`` models the same SDP with cvxpy and solves it with Clarabel or SCS
(``solver``), the cross-check of the direct form (on 600 seeded grasps, m = 2..6, point and soft
contacts, the two forms gave the same verdict on all 600 and t* within 2.3e-8).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import clarabel
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import sparse

from graspbench.contacts import ContactSet
from graspbench.exceptions import OptionError, SolverError
from graspbench.methods import MethodSpec
from graspbench.methods._clarabel import settings as clarabel_settings
from graspbench.methods._common import check_choice, check_float, check_int
from graspbench.quality import (
    INACCURATE,
    INFEASIBLE,
    OPTIMAL,
    RANK_DEFICIENT,
    SOLVER_FAILED,
    Quality,
    Residual,
    force_residual,
)
from graspbench.wrench import GraspMatrix, grasp_matrix, matrix_rank

FloatArray = NDArray[np.float64]

FORMS = ("cvxpy", "direct")
SOLVERS = ("clarabel", "scs")
OBJECTIVES = ("normal_sum", "max_normal")
_SQRT2 = float(np.sqrt(2.0))


def _cvxpy() -> Any:
    """cvxpy, imported on first use.

    It serves the cross-check form only, and importing it costs over a second in every process
    that loads the checks.
    """
    import cvxpy

    return cvxpy


def contact_lmi(cs: ContactSet, gm: GraspMatrix, i: int) -> FloatArray:
    """(b_i, d, d) coefficient matrices of contact i's LMI: ``P_i(f_i) = sum_j f_i[j] C[j]``.

    ``b_i`` is the contact's number of local force coordinates (columns of G), ``d`` the size of
    its LMI block (see the module docstring).
    """
    mu = float(cs.friction[i])
    fric, tors = gm.friction_columns[i], gm.torsion_columns[i]
    mu_t = 0.0 if cs.torsional_friction is None else float(cs.torsional_friction[i])
    if fric:
        d = 4 if tors else 3
        c = np.zeros((d, d, d))
        c[0] = mu * np.eye(d)
        for j in range(1, d):
            scale = mu / mu_t if (tors and j == 3) else 1.0
            c[j, j - 1, d - 1] = c[j, d - 1, j - 1] = scale
        return c
    if tors:
        c = np.zeros((2, 2, 2))
        c[0] = np.eye(2)
        c[1, 0, 1] = c[1, 1, 0] = 1.0 / mu_t
        return c
    return np.ones((1, 1, 1))


def svec(matrices: FloatArray) -> FloatArray:
    """(..., d(d+1)/2) Clarabel's scaled upper triangle by columns of (..., d, d) matrices."""
    d = matrices.shape[-1]
    rows, cols = [], []
    for col in range(d):
        for row in range(col + 1):
            rows.append(row)
            cols.append(col)
    r, c = np.array(rows), np.array(cols)
    scale = np.where(r == c, 1.0, _SQRT2)
    return matrices[..., r, c] * scale


def _lmi_blocks(cs: ContactSet, gm: GraspMatrix) -> list[FloatArray]:
    return [contact_lmi(cs, gm, i) for i in range(cs.m)]


def _direct_data(
    cs: ContactSet,
    gm: GraspMatrix,
    blocks: list[FloatArray],
    rhs: FloatArray,
    extra_cols: int,
    normal_row: tuple[FloatArray, float] | None,
    shift_col: int | None,
    bounds: list[tuple[FloatArray, float]],
) -> tuple[Any, Any, FloatArray, list[Any]]:
    """Clarabel ``A, b, cones`` for ``A x + s = b``; x = [f (n), extra (extra_cols)].

    Rows: equalities ``G f = rhs`` (+ optional ``a.x = v``), then inequalities ``a.x <= v`` from
    ``bounds`` (nonnegative cone), then one PSD block per contact for
    ``P_i(f) - x[shift_col] I >= 0`` (no shift when ``shift_col`` is None).
    """
    n = gm.n
    nv = n + extra_cols
    eq = [np.hstack([gm.matrix, np.zeros((6, extra_cols))])]
    b = [np.asarray(rhs, dtype=float)]
    if normal_row is not None:
        eq.append(normal_row[0][None, :])
        b.append(np.array([normal_row[1]]))
    cones: list[Any] = [clarabel.ZeroConeT(sum(len(x) for x in b))]
    rows = list(eq)
    nonneg = [row for row, _ in bounds]
    if nonneg:
        rows.append(np.array(nonneg))
        b.append(np.array([v for _, v in bounds]))
    scalar_rows: list[FloatArray] = []
    psd_rows: list[FloatArray] = []
    psd_cones: list[Any] = []
    for i, block in enumerate(gm.blocks):
        c = blocks[i]
        d = c.shape[-1]
        if d == 1:  # 1 x 1 block: f_n - shift >= 0 as a nonnegative row (-f_n + shift <= 0)
            row = np.zeros(nv)
            row[block.start] = -1.0
            if shift_col is not None:
                row[shift_col] = 1.0
            scalar_rows.append(row)
            continue
        a = np.zeros((d * (d + 1) // 2, nv))
        a[:, block] = -svec(c).T
        if shift_col is not None:
            a[:, shift_col] = svec(np.eye(d))
        psd_rows.append(a)
        psd_cones.append(clarabel.PSDTriangleConeT(d))
    if scalar_rows:
        rows.append(np.array(scalar_rows))
        b.append(np.zeros(len(scalar_rows)))
    n_nonneg = len(nonneg) + len(scalar_rows)
    if n_nonneg:
        cones.append(clarabel.NonnegativeConeT(n_nonneg))
    rows += psd_rows
    cones += psd_cones
    a_all = np.vstack(rows)
    b_all = np.concatenate(b + [np.zeros(sum(len(r) for r in psd_rows))])
    return sparse.csc_matrix(a_all), None, b_all, cones


def _settings(tol: float, max_iter: int) -> Any:
    return clarabel_settings(tol, tol, tol, max_iter=max_iter, presolve=False)


def _clarabel_solve(
    q: FloatArray, a: Any, b: FloatArray, cones: list[Any], tol: float, max_iter: int
) -> tuple[str, FloatArray | None]:
    nv = len(q)
    try:
        solver = clarabel.DefaultSolver(
            sparse.csc_matrix((nv, nv)), q, a, b, cones, _settings(tol, max_iter)
        )
        sol = solver.solve()
    except Exception as error:  # pragma: no cover - Clarabel raising is unexpected
        raise SolverError(f"lmi: Clarabel failed: {error}") from error
    if sol.status in (
        clarabel.SolverStatus.PrimalInfeasible,
        clarabel.SolverStatus.AlmostPrimalInfeasible,
    ):
        return INFEASIBLE, None
    if sol.status == clarabel.SolverStatus.Solved:
        return OPTIMAL, np.asarray(sol.x, dtype=float)
    if sol.status == clarabel.SolverStatus.AlmostSolved:
        return INACCURATE, np.asarray(sol.x, dtype=float)
    return SOLVER_FAILED, None


def _cvxpy_lmi(gm: GraspMatrix, blocks: list[FloatArray], f: Any, shift: Any) -> list[Any]:
    """The cvxpy constraints ``P_i(f_i) - shift I >= 0``, each block one affine map of f_i."""
    cp = _cvxpy()
    cons = []
    for i, block in enumerate(gm.blocks):
        c = blocks[i]
        d = c.shape[-1]
        vec = c.reshape(c.shape[0], d * d).T @ f[block]
        if shift is not None:
            vec = vec - shift * np.eye(d).ravel()
        if d == 1:
            cons.append(vec >= 0)
        else:
            cons.append(cp.reshape(vec, (d, d), order="F") >> 0)
    return cons


def _cvxpy_solve(problem: Any, solver: str, tol: float, max_iter: int) -> str:
    cp = _cvxpy()
    kwargs: dict[str, Any]
    if solver == "clarabel":
        kwargs = {"tol_gap_abs": tol, "tol_gap_rel": tol, "tol_feas": tol, "max_iter": max_iter}
    else:
        kwargs = {"eps_abs": max(tol, 1e-9), "eps_rel": max(tol, 1e-9)}
    try:
        problem.solve(solver={"clarabel": cp.CLARABEL, "scs": cp.SCS}[solver], **kwargs)
    except cp.error.SolverError:
        # the backend stopped without an answer (cvxpy raises for that): a failure status,
        # never a pass (e.g. Clarabel on two identical contacts, where no internal force exists)
        return SOLVER_FAILED
    if problem.status in (cp.INFEASIBLE, cp.INFEASIBLE_INACCURATE):
        return INFEASIBLE
    return {cp.OPTIMAL: OPTIMAL, cp.OPTIMAL_INACCURATE: INACCURATE}.get(
        problem.status, SOLVER_FAILED
    )


def run(
    cs: ContactSet,
    *,
    form: str = "direct",
    solver: str = "clarabel",
    tol: float = 1e-8,
    max_iter: int = 200,
) -> Quality:
    """Solve the force-closure SDP of ``cs``; see the module docstring."""
    if form == "direct" and solver != "clarabel":
        raise OptionError(f"solver: form='direct' builds Clarabel's cones; got solver={solver!r}")
    gm = grasp_matrix(cs)
    blocks = _lmi_blocks(cs, gm)
    rank = matrix_rank(gm.matrix)
    n = gm.n
    normals = np.zeros(n)
    normals[[b.start for b in gm.blocks]] = 1.0
    extras: dict[str, Any] = {"rank": rank, "form": form}
    force: FloatArray | None
    if form == "direct":
        normal_row = (np.concatenate([normals, [0.0]]), float(cs.m))
        a, _, b, cones = _direct_data(cs, gm, blocks, np.zeros(6), 1, normal_row, n, [])
        q = np.zeros(n + 1)
        q[-1] = -1.0
        status, x = _clarabel_solve(q, a, b, cones, tol, max_iter)
        force = None if x is None else x[:n]
        t_star = float("nan") if x is None else float(x[-1])
    else:
        cp = _cvxpy()
        f = cp.Variable(n)
        t = cp.Variable()
        cons = [gm.matrix @ f == 0, normals @ f == cs.m] + _cvxpy_lmi(gm, blocks, f, t)
        problem = cp.Problem(cp.Maximize(t), cons)
        status = _cvxpy_solve(problem, solver, tol, max_iter)
        ok = status in (OPTIMAL, INACCURATE) and f.value is not None
        force = np.asarray(f.value, dtype=float) if ok else None
        t_star = float(np.asarray(t.value)) if ok else float("nan")
    if status == INFEASIBLE:
        # no internal force with a positive total normal force exists at all
        extras["t_star"] = float("-inf")
        code = RANK_DEFICIENT if rank < 6 else INFEASIBLE
        return Quality(False, float("-inf"), status=code, extras=extras)
    if force is None:
        extras["solver_status"] = status
        return Quality(False, float("nan"), status=SOLVER_FAILED, extras=extras)
    extras["t_star"] = t_star
    if rank < 6:
        return Quality(False, min(t_star, 0.0), status=RANK_DEFICIENT, extras=extras, force=force)
    return Quality(t_star > 0.0, t_star, status=status, extras=extras, force=force)


@dataclass(frozen=True)
class GraspingForce:
    """The least contact force (in the LMI sense) that resists an external wrench.

    Attributes
    ----------
    force : (n,) local force coordinates (ordering of :mod:`graspbench.wrench`) [N], or None
        when no admissible force exists (``status`` says why).
    status : a :mod:`graspbench.quality` status.
    objective : the minimised value [N].
    residual : equilibrium ``|G f + wrench|`` and cone violation of ``force``
        (recomputed independently of the solver), or None without a force.
    normal_forces : (m,) each contact's normal force [N], or None.
    """

    force: FloatArray | None
    status: str
    objective: float
    residual: Residual | None
    normal_forces: FloatArray | None = None


def optimal_grasping_force(
    cs: ContactSet,
    wrench: ArrayLike,
    *,
    objective: str = "normal_sum",
    margin: float = 0.0,
    fmax: float | None = None,
    form: str = "direct",
    solver: str = "clarabel",
    tol: float = 1e-8,
    max_iter: int = 200,
) -> GraspingForce:
    """Least internal grasping force that balances ``wrench`` (Han, Trinkle & Li 2000, Sec. V).

    Solves ``min objective(f)`` s.t. ``G f + wrench = 0`` and ``P_i(f_i) >= margin I`` for every
    contact (the LMIs of this module), optionally ``f_n,i <= fmax``.

    Parameters
    ----------
    cs : the grasp.
    wrench : (6,) external wrench on the object ``[force [N]; gamma * torque [N]]`` (same torque
        scale gamma as G, e.g. gravity ``[0, 0, -m g, 0, 0, 0]`` about the centre of mass).
    objective : ``"normal_sum"`` (minimise the total normal force sum_i f_n,i) or
        ``"max_normal"`` (minimise the largest normal force max_i f_n,i).
    margin : required LMI margin t >= 0 [N]: every contact's force at least ``margin`` inside its
        cone in the sense ``P_i >= margin I`` (0 allows forces on the cone boundary).
    fmax : optional upper bound on each normal force [N].
    form : ``"direct"`` (Clarabel's PSD cone, no modelling layer) or ``"cvxpy"``.
    solver : ``"clarabel"`` or (cvxpy form only) ``"scs"``.

    Returns
    -------
    GraspingForce with the force, its status, the objective value and its residual.

    Raises
    ------
    OptionError
        For a bad option value or a wrench of the wrong shape.
    """
    w = np.asarray(wrench, dtype=float)
    if w.shape != (6,) or not np.all(np.isfinite(w)):
        raise OptionError(f"wrench: expected 6 finite numbers, got shape {w.shape}")
    opts = {
        "objective": objective,
        "margin": margin,
        "form": form,
        "solver": solver,
        "tol": tol,
        "max_iter": max_iter,
        "fmax": fmax,
    }
    check_choice(opts, "objective", OBJECTIVES)
    check_choice(opts, "form", FORMS)
    check_choice(opts, "solver", SOLVERS)
    check_float(opts, "margin", minimum=0.0)
    check_float(opts, "fmax", minimum=0.0, strict=True, allow_none=True)
    check_float(opts, "tol", minimum=0.0, strict=True)
    check_int(opts, "max_iter", 1)
    if form == "direct" and solver != "clarabel":
        raise OptionError(f"solver: form='direct' builds Clarabel's cones; got solver={solver!r}")
    gm = grasp_matrix(cs)
    blocks = _lmi_blocks(cs, gm)
    n = gm.n
    starts = [b.start for b in gm.blocks]
    force: FloatArray | None
    if form == "direct":
        # x = [f (n), z, s]: z = objective epigraph (max_normal), s = the fixed margin
        nv = n + 2
        bounds: list[tuple[FloatArray, float]] = []
        q = np.zeros(nv)
        if objective == "normal_sum":
            q[starts] = 1.0
        else:
            q[n] = 1.0
            for s in starts:
                row = np.zeros(nv)
                row[s], row[n] = 1.0, -1.0  # f_n,i - z <= 0
                bounds.append((row, 0.0))
        if fmax is not None:
            for s in starts:
                row = np.zeros(nv)
                row[s] = 1.0
                bounds.append((row, float(fmax)))
        fix = np.zeros(nv)
        fix[n + 1] = 1.0
        a, _, b, cones = _direct_data(cs, gm, blocks, -w, 2, (fix, float(margin)), n + 1, bounds)
        status, x = _clarabel_solve(q, a, b, cones, tol, max_iter)
        force = None if x is None else x[:n]
    else:
        cp = _cvxpy()
        f = cp.Variable(n)
        fn = cp.hstack([f[s] for s in starts])
        cons = [gm.matrix @ f == -w] + _cvxpy_lmi(gm, blocks, f, float(margin))
        if fmax is not None:
            cons.append(fn <= fmax)
        goal = cp.sum(fn) if objective == "normal_sum" else cp.max(fn)
        problem = cp.Problem(cp.Minimize(goal), cons)
        status = _cvxpy_solve(problem, solver, tol, max_iter)
        ok = status in (OPTIMAL, INACCURATE) and f.value is not None
        force = np.asarray(f.value, dtype=float) if ok else None
    if force is None:
        return GraspingForce(None, status, float("nan"), None)
    fn_val = force[starts]
    value = float(fn_val.sum() if objective == "normal_sum" else fn_val.max())
    return GraspingForce(force, status, value, force_residual(cs, force, -w), fn_val)


def _check(options: dict[str, Any]) -> None:
    check_choice(options, "form", FORMS)
    check_choice(options, "solver", SOLVERS)
    check_float(options, "tol", minimum=0.0, strict=True)
    check_int(options, "max_iter", 1)


SPEC = MethodSpec(
    name="lmi",
    family="exact",
    cones="quadratic",
    margin="t*: largest t with blockdiag P_i(f) >= t I for an internal force, sum f_n = m",
    reference="Han, Trinkle & Li 2000 (IEEE T-RA 16(6)); cvxpy + Clarabel/SCS or Clarabel PSD",
    run=run,
    options={"form": "direct", "solver": "clarabel", "tol": 1e-8, "max_iter": 200},
    check_options=_check,
)
