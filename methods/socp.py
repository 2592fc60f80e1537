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

Hot path: the constraint matrix's sparsity pattern is cached per pattern of contact kinds (only
G, mu and mu_t change between grasps); one buffer holds the grasp's distinct numbers (frames,
their cross products with the arms, -mu, ...) and G and A's values in that CSC order are two
gathers from it by index maps precomputed per structure; rank 6 is certified by a shifted
Cholesky factorisation of G G^T (the SVD decides when that does not hold), and the values go to
a reused Clarabel solver through its data update, with cached settings and iterative refinement
off (see :func:`_settings`). No compiled kernel:
the ground truth needs no JIT (a fresh process would pay about a second for numba's import
before its first answer). Measured figures, and Clarabel's own floor, are in
``docs/benchmarks.md``.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import clarabel
import numpy as np
from scipy.linalg import lapack

from graspbench.contacts import ContactSet
from graspbench.methods import MethodSpec
from graspbench.methods._batch import grasp_arrays
from graspbench.methods._clarabel import Csc as _Csc
from graspbench.methods._clarabel import settings as clarabel_settings
from graspbench.methods._clarabel import solve as _solve_fresh
from graspbench.methods._clarabel import solve_reusing as _solve_reusing
from graspbench.methods._common import check_float, check_int, decided, rank6_certified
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
_ANSWERED = _SOLVED | _ALMOST | _INFEASIBLE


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
        self.kinds = kinds
        self.fn_cols = fn_cols  # the f_n column of each contact
        # the cone coefficients, then a constant 1.0 (rows sum f_n and the s column)
        self.coef_base = np.array([*coef_base, 1.0])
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
        # A's values in CSC order as indices into [G^T flattened (n x 6), coefficients, 1.0]
        src2d = np.empty((n, 8), dtype=np.intp)
        src2d[:, :6] = 6 * np.arange(n)[:, None] + np.arange(6)
        src2d[:, 6] = 7 * n
        src2d[:, 7] = 6 * n + np.arange(n)
        self.source = np.concatenate((src2d[self.keep], np.full(len(s_rows), 7 * n)))
        self.fric_idx = np.array(self.fric_cols, dtype=np.intp)
        self.fric_contact_idx = np.array(self.fric_contacts, dtype=np.intp)
        indptr = [0, *np.cumsum(7 + is_fn.astype(np.int64)).tolist()]
        indptr.append(indptr[-1] + self.n_s)
        self.indptr = indptr
        self.nnz = indptr[-1]
        nv = n + 1
        self.p = _Csc([], [], [0] * (nv + 1), (nv, nv))
        self.q = [0.0] * n + [-1.0]
        self.b = [0.0] * row
        self.b[6] = float(m)
        # G and A's values of one grasp as two gathers from one buffer (see _buffer_maps)
        self.g_src, self.v_src = _buffer_maps(self, width)


#: the constant entries of G and A, last in the buffer of :func:`_buffer`
_CONSTANTS = np.array([0.0, -1.0, 1.0])
_CONSTANTS.setflags(write=False)


def _buffer_maps(st: _Structure, width: int) -> tuple[np.ndarray, np.ndarray]:
    """Where each entry of G (6, n) and of A's values sits in the buffer of :func:`_buffer`.

    The buffer holds, flattened: the frames (m, 3, 3), the arms' cross products with them
    (m, 3, 3), -mu (m,), for soft fingers gamma n_i (m, 3) and the torsion coefficients (one per
    torsion column), then :data:`_CONSTANTS`. Candidate column ``c`` of contact ``i`` (t1, t2,
    n, tau_n) is ``frames[i][:, c]`` over ``bottom[i][:, c]`` (tau_n: zeros over gamma n_i).
    """
    m = st.m
    bottom0, mu0 = 9 * m, 18 * m
    tau0 = 19 * m
    tq0 = tau0 + 3 * m if st.soft else tau0
    const0 = tq0 + st.tors_cols.size
    contact, col = np.divmod(st.order, width)  # (n,) each
    rows = np.arange(3)[:, None]
    top = 9 * contact + 3 * rows + col  # frames[i, r, c]
    bottom = bottom0 + top
    tau = col == 3
    top[:, tau] = const0  # 0.0
    bottom[:, tau] = tau0 + 3 * contact[tau] + rows
    g_src = np.concatenate((top, bottom)).astype(np.intp)
    # the coefficient of each column (then the constant 1.0), as the entries of coef_base
    coef = const0 + np.where(st.coef_base == 0.0, 0, np.where(st.coef_base == -1.0, 1, 2))
    coef[st.fric_idx] = mu0 + st.fric_contact_idx
    coef[st.tors_cols] = tq0 + np.arange(st.tors_cols.size)
    # st.source indexes [G^T flattened (n x 6), coefficients]
    v_src = np.concatenate((g_src.T.ravel(), coef))[st.source].astype(np.intp)
    g_src.setflags(write=False)
    v_src.setflags(write=False)
    return g_src, v_src


@lru_cache(maxsize=256)
def _structure(soft: bool, kinds: tuple[tuple[bool, bool], ...]) -> _Structure:
    return _Structure(soft, kinds)


@lru_cache(maxsize=64)
def _point_kinds(m: int) -> tuple[tuple[bool, bool], ...]:
    return ((True, False),) * m


def _structure_of(cs: ContactSet) -> _Structure:
    """The cached structure of ``cs``'s pattern of contact kinds, :func:`_kinds`'s.

    Point contacts that all have friction (the common grasp) skip building the pattern.
    """
    if cs.torsional_friction is None:
        mus = cs.friction.tolist()
        if min(mus) > 0.0:
            return _structure(False, _point_kinds(len(mus)))
    return _structure(*_kinds(cs))


def _columns(
    positions: np.ndarray,
    frames: np.ndarray,
    center: np.ndarray,
    gamma: np.ndarray,
    st: _Structure,
) -> np.ndarray:
    """(b, 6, n) G over every wrench basis, columns as :func:`graspbench.wrench.grasp_matrix`.

    Parameters
    ----------
    positions : (b, m, 3) [m]; frames : (b, m, 3, 3); center : (b, 3) [m]; gamma : (b,) [1/m].
    """
    b, m = positions.shape[:2]
    skew = (((positions - center[:, None, :]) * gamma[:, None, None]) @ _SKEW).reshape(b, m, 3, 3)
    bottom = skew @ frames
    if st.soft:
        cand = np.zeros((b, m, 6, 4))
        cand[:, :, :3, :3] = frames
        cand[:, :, 3:, :3] = bottom
        cand[:, :, 3:, 3] = frames[:, :, :, 2] * gamma[:, None, None]
    else:
        cand = np.concatenate((frames, bottom), axis=2)
    return np.asarray(cand.transpose(0, 2, 1, 3).reshape(b, 6, -1)[:, :, st.order])


def _values(
    g: np.ndarray, friction: np.ndarray, torsional: np.ndarray | None, st: _Structure
) -> np.ndarray:
    """(b, nnz) the values of A in the order of ``st``'s CSC pattern (see :func:`_problem`)."""
    b = g.shape[0]
    coef = np.empty((b, st.n + 1))
    coef[:] = st.coef_base
    if st.fric_idx.size:
        coef[:, st.fric_idx] = -friction[:, st.fric_contact_idx]
    if st.tors_cols.size:
        assert torsional is not None
        i = st.tors_contacts
        top = np.where(st.tors_scale, friction[:, i], 1.0)
        coef[:, st.tors_cols] = -top / torsional[:, i]
    src = np.concatenate((g.transpose(0, 2, 1).reshape(b, -1), coef), axis=1)
    return np.asarray(src[:, st.source])


def _problem(st: _Structure, values: np.ndarray) -> tuple[Any, ...]:
    """Clarabel data ``(P, q, A, b, cones)`` of the SOCP, A assembled directly in CSC form.

    Variables ``x = [f, s]``. Rows of ``b - A x``: 6 + 1 equalities (G f = 0, sum f_n = m), one
    second-order cone per contact with a tangential or torsion column, in contact order, then one
    nonnegative row ``f_n - s >= 0`` per contact with the normal column alone.
    """
    a = _Csc(values.tolist(), st.indices, st.indptr, (st.rows, st.n + 1))
    return st.p, st.q, a, st.b, st.cones


def build_socp(cs: ContactSet, gm: GraspMatrix | None = None) -> tuple[Any, ...]:
    """Clarabel data ``(P, q, A, b, cones, n)`` of the SOCP above; variables ``x = [f, s]``.

    P and A as scipy CSC matrices, q and b as arrays (for inspection and other solvers; the hot
    path hands Clarabel the same data without scipy). ``gm`` is accepted for compatibility; the
    columns are those of :func:`graspbench.wrench.grasp_matrix`.
    """
    del gm
    st, _, values, _ = single_problem(cs)
    p, q, a, b, cones = _problem(st, values)
    return p.scipy(), np.array(q), a.scipy(), np.array(b), list(cones), st.n


@lru_cache(maxsize=32)
def _settings(tol: float, max_iter: int, equilibrate: bool = False) -> Any:
    # Iterative refinement off: 25 us less per solve, and on 1,500 varied grasps (rank-deficient,
    # frictionless, soft) the same verdicts, s* within 1e-8, and infeasibility found in 5-6
    # iterations on the 13 rank-deficient grasps with frictionless contacts where, with
    # refinement, Clarabel hit max_iter, stalled (InsufficientProgress) or stopped
    # AlmostPrimalInfeasible. Equilibration off in the reused solver (so that its answer does
    # not depend on which grasp built it); on in the fallback, a fresh solver for a grasp that
    # the reused one did not answer.
    return clarabel_settings(
        tol, tol, tol, max_iter=max_iter, presolve=False, refinement=False, equilibrate=equilibrate
    )


def _rank(g: np.ndarray) -> int:
    """Numerical rank of G as :func:`graspbench.wrench.matrix_rank` (LAPACK directly).

    Rank 6 from :func:`graspbench.methods._common.rank6_certified` when it holds (cheaper);
    otherwise the SVD (gesdd) decides.
    """
    if rank6_certified(g):
        return 6
    return svd_rank(g)


def svd_rank(g: np.ndarray) -> int:
    """Numerical rank of G from its singular values (gesdd), as ``matrix_rank`` counts it."""
    s = lapack.dgesdd(g.T, compute_uv=0)[1]
    if s.size == 0 or s[0] <= 0:
        return 0
    return int(np.count_nonzero(s > RANK_TOL * s[0]))


def _solve(st: _Structure, values: np.ndarray, tol: float, max_iter: int) -> Any:
    """Clarabel's answer: the reused solver first, a fresh equilibrated one if it has none."""
    p, q, a, b, cones = _problem(st, values)
    sol = _solve_reusing(id(st), p, q, a, b, cones, _settings(tol, max_iter))
    if sol.status in _ANSWERED:
        return sol
    return _solve_fresh(p, q, a, b, cones, _settings(tol, max_iter, equilibrate=True))


def _answer(sol: Any, rank: int, n: int, tol: float) -> Quality:
    """The Quality of one solved SOCP with the rank of its G."""
    extras: dict[str, Any] = {"rank": rank, "iterations": int(sol.iterations)}
    status_code = sol.status
    if status_code in _INFEASIBLE:
        # no internal force with a positive total normal force exists at all
        extras["s_star"] = float("-inf")
        status = RANK_DEFICIENT if rank < 6 else INFEASIBLE
        return Quality(False, float("-inf"), status=status, extras=extras)
    if status_code not in _SOLVED and status_code not in _ALMOST:
        extras["solver_status"] = str(status_code)
        return Quality(False, float("nan"), status=SOLVER_FAILED, extras=extras)
    x = np.asarray(sol.x, dtype=float)
    s_star = float(x[-1])
    extras["s_star"] = s_star
    force = x[:n]
    if rank < 6:
        return Quality(False, min(s_star, 0.0), status=RANK_DEFICIENT, extras=extras, force=force)
    status = OPTIMAL if status_code in _SOLVED else INACCURATE
    # s* within the solver's tolerance of zero is the boundary, not force closure
    fc, margin = decided(s_star, tol=10.0 * tol)
    return Quality(fc, margin, status=status, extras=extras, force=force)


def run(cs: ContactSet, *, tol: float = 1e-8, max_iter: int = 100) -> Quality:
    """Solve the force-closure SOCP of ``cs``; see the module docstring."""
    st, g, values, certified = single_problem(cs)
    return answer_values(st, values, 6 if certified else svd_rank(g), tol=tol, max_iter=max_iter)


def single_problem(cs: ContactSet) -> tuple[Any, np.ndarray, np.ndarray, bool]:
    """``(structure, G (6, n), A's values, rank 6 certified)`` of one grasp.

    G is over the wrench basis in this SOCP's column order; rank 6 is certified by
    :func:`graspbench.methods._common.rank6_certified`, and a rank not certified is the SVD's
    (:func:`svd_rank`). For checks that work with G first and may then need
    :func:`answer_values` (``cascade``).
    """
    st = _structure_of(cs)
    buf = _buffer(cs, st)
    g = buf[st.g_src]
    return st, g, buf[st.v_src], rank6_certified(g)


def _buffer(cs: ContactSet, st: _Structure) -> np.ndarray:
    """Every distinct entry of G and of A's values for one grasp, flattened (see _buffer_maps).

    The arithmetic is that of :func:`_columns` and :func:`_values` (the same products and
    quotients, so the same bits); only the gathering differs: two index maps of ``st``.
    """
    frames = cs.frames
    arms = (cs.positions - cs.center) * cs.torque_scale
    bottom = (arms @ _SKEW).reshape(st.m, 3, 3) @ frames
    if not st.soft:
        return np.concatenate((frames, bottom, -cs.friction, _CONSTANTS), axis=None)
    tors = cs.torsional_friction
    assert tors is not None
    k = st.tors_contacts
    return np.concatenate(
        (
            frames,
            bottom,
            -cs.friction,
            frames[:, :, 2] * cs.torque_scale,
            -np.where(st.tors_scale, cs.friction[k], 1.0) / tors[k],
            _CONSTANTS,
        ),
        axis=None,
    )


def answer_values(
    st: Any, values: np.ndarray, rank: int, *, tol: float = 1e-8, max_iter: int = 100
) -> Quality:
    """:func:`run` on the data of :func:`single_problem`, with the rank of G already known."""
    tol, max_iter = float(tol), int(max_iter)
    return _answer(_solve(st, values, tol, max_iter), rank, st.n, tol)


def rank(g: np.ndarray) -> int:
    """Numerical rank of G (6, n) as :func:`graspbench.wrench.matrix_rank`."""
    return _rank(g)


def solve_many(
    positions: np.ndarray,
    frames: np.ndarray,
    friction: np.ndarray,
    torsional: np.ndarray | None,
    center: np.ndarray,
    gamma: np.ndarray,
    *,
    tol: float = 1e-8,
    max_iter: int = 100,
) -> list[Quality]:
    """:func:`run` on b grasps of m contacts given as arrays (shapes of ``ContactBatch``).

    G, A's values and the ranks (one batched SVD) are computed for all grasps of one pattern of
    contact kinds at once; each SOCP is then solved by the reused solver of that pattern.
    """
    b = friction.shape[0]
    has_mu = friction > 0
    has_tau = np.zeros_like(has_mu) if torsional is None else torsional > 0
    soft = torsional is not None
    pattern = np.concatenate((has_mu, has_tau), axis=1)
    out: list[Quality | None] = [None] * b
    tol, max_iter = float(tol), int(max_iter)
    keys, inverse = np.unique(pattern, axis=0, return_inverse=True)
    for k, key in enumerate(keys):
        idx = np.flatnonzero(inverse.reshape(-1) == k)
        m = friction.shape[1]
        kinds = tuple((bool(key[i]), bool(key[m + i])) for i in range(m))
        st = _structure(soft, kinds)
        g = _columns(positions[idx], frames[idx], center[idx], gamma[idx], st)
        values = _values(g, friction[idx], None if torsional is None else torsional[idx], st)
        sv = np.linalg.svd(g, compute_uv=False)
        top = sv[:, 0]
        ranks = np.where(top > 0, np.sum(sv > RANK_TOL * top[:, None], axis=1), 0).tolist()
        for j, i in enumerate(idx.tolist()):
            out[i] = _answer(_solve(st, values[j], tol, max_iter), ranks[j], st.n, tol)
    return [q for q in out if q is not None]


def _batch(
    batch: Any, *, tol: float = 1e-8, max_iter: int = 100
) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Batch form: the verdicts, margins and statuses of :func:`solve_many`."""
    results = solve_many(*grasp_arrays(batch), tol=tol, max_iter=max_iter)
    fc = np.array([q.force_closure for q in results], dtype=bool)
    margin = np.array([q.margin for q in results], dtype=float)
    return fc, margin, [q.status for q in results]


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
    batch=_batch,
)
