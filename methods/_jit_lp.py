"""A compiled dense simplex method for ``lp``'s 7-row linear program (numba; not a check).

The LP of :mod:`graspbench.methods.lp`, in equality form over ``x = (mu_1 .. mu_N, t+, t-) >=
0`` (t = t+ - t-):

    maximise t  s.t.  [w_j; 1] mu + [sum_j w_j; N] t = [0; 1]

solved by the two-phase tableau simplex (Dantzig's rule, then Bland's, which cannot cycle on
these degenerate problems): phase 1 minimises the sum of seven artificial variables (infeasible
when that stays above :data:`FEAS_TOL`), artificials left basic at zero are pivoted out where
their row allows, phase 2 maximises t. The answer is then recomputed from the final basis
alone (``B x_B = b`` and ``B^T y = c_B`` by Gaussian elimination with partial pivoting, from the
original data) and accepted only if it is primal feasible (``|A x - b| <= FEAS_TOL``,
``x >= -FEAS_TOL``) and dual feasible (every reduced cost within ``FEAS_TOL``): an optimal
basis, checked. Anything else (iteration limit, a check that fails) is reported as not solved,
and the caller asks HiGHS; so is an infeasible phase 1, which has no such check here.
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_cascade import frame_columns_one
from graspbench.methods._jit_linalg import kernel, rank6_bound

#: primal and dual feasibility tolerance of the checked answer, and phase 1's infeasibility bound
FEAS_TOL = 1e-9
#: entries smaller than this are not pivots
PIVOT_TOL = 1e-11
#: the answers of :func:`solve_lp`
OPTIMAL, INFEASIBLE, NOT_SOLVED = 0, 1, 2


@kernel
def _pivot(tab: np.ndarray, basis: np.ndarray, row: int, col: int) -> None:
    rows, width = tab.shape
    p = tab[row, col]
    for j in range(width):
        tab[row, j] /= p
    for i in range(rows):
        if i != row:
            f = tab[i, col]
            if f != 0.0:
                for j in range(width):
                    tab[i, j] -= f * tab[row, j]
    basis[row] = col


@kernel
def _simplex(
    tab: np.ndarray, basis: np.ndarray, cost: np.ndarray, ncols: int, max_iter: int
) -> bool:
    """Minimise ``cost^T x`` from the tableau's basis, entering columns < ncols; False if stopped.

    Dantzig's rule (the most negative reduced cost enters) for the first ``ncols`` pivots, then
    Bland's (the lowest-index such column enters), which cannot cycle; ties in the ratio test go
    to the lowest-index basic variable. (The LP is bounded, so no ray is expected; one found
    stops the method as unsolved.)
    """
    rows, width = tab.shape
    rhs = width - 1
    for it in range(max_iter):
        enter = -1
        most = -PIVOT_TOL
        for j in range(ncols):
            r = cost[j]
            for i in range(rows):
                r -= cost[basis[i]] * tab[i, j]
            if r < most:
                enter = j
                if it >= ncols:
                    break
                most = r
        if enter < 0:
            return True
        leave = -1
        best = math.inf
        for i in range(rows):
            a = tab[i, enter]
            if a > PIVOT_TOL:
                ratio = tab[i, rhs] / a
                if ratio < best - 1e-15 or (ratio <= best + 1e-15 and basis[i] < basis[leave]):
                    best = ratio
                    leave = i
        if leave < 0:
            return False
        _pivot(tab, basis, leave, enter)
    return False


@kernel
def _gauss_solve(mat: np.ndarray, rhs: np.ndarray) -> bool:
    """Solve ``mat x = rhs`` in place (rhs becomes x), partial pivoting; False if singular."""
    n = mat.shape[0]
    for k in range(n):
        p = k
        for i in range(k + 1, n):
            if abs(mat[i, k]) > abs(mat[p, k]):
                p = i
        if not abs(mat[p, k]) > 0.0:
            return False
        if p != k:
            for j in range(n):
                mat[k, j], mat[p, j] = mat[p, j], mat[k, j]
            rhs[k], rhs[p] = rhs[p], rhs[k]
        for i in range(k + 1, n):
            f = mat[i, k] / mat[k, k]
            for j in range(k, n):
                mat[i, j] -= f * mat[k, j]
            rhs[i] -= f * rhs[k]
    for k in range(n - 1, -1, -1):
        acc = rhs[k]
        for j in range(k + 1, n):
            acc -= mat[k, j] * rhs[j]
        rhs[k] = acc / mat[k, k]
    return True


@kernel
def solve_lp(points: np.ndarray, x_out: np.ndarray) -> tuple[int, float]:
    """``(answer, t*)`` of the LP over primitive wrenches ``points`` (N, 6); ``x_out`` (N,) mu.

    ``answer`` is :data:`OPTIMAL`, :data:`INFEASIBLE` or :data:`NOT_SOLVED` (ask HiGHS).
    """
    n_pts = points.shape[0]
    nv = n_pts + 2  # mu, t+, t-
    width = nv + 7 + 1
    a = np.zeros((7, nv))
    for j in range(n_pts):
        for i in range(6):
            a[i, j] = points[j, i]
            a[i, n_pts] += points[j, i]
        a[6, j] = 1.0
    a[6, n_pts] = float(n_pts)
    for i in range(7):
        a[i, n_pts + 1] = -a[i, n_pts]
    b = np.zeros(7)
    b[6] = 1.0
    tab = np.zeros((7, width))
    basis = np.empty(7, dtype=np.int64)
    for i in range(7):
        for j in range(nv):
            tab[i, j] = a[i, j]
        tab[i, nv + i] = 1.0
        tab[i, width - 1] = b[i]
        basis[i] = nv + i
    cost = np.zeros(nv + 7)
    for i in range(7):
        cost[nv + i] = 1.0
    max_iter = 50 * (nv + 7)
    if not _simplex(tab, basis, cost, nv, max_iter):
        return NOT_SOLVED, math.nan
    infeas = 0.0
    for i in range(7):
        if basis[i] >= nv:
            infeas += tab[i, width - 1]
    if infeas > FEAS_TOL:
        return INFEASIBLE, -math.inf
    for i in range(7):  # artificials left basic (at zero): out, where the row allows
        if basis[i] >= nv:
            for j in range(nv):
                if abs(tab[i, j]) > 1e-9:
                    _pivot(tab, basis, i, j)
                    break
    for i in range(nv + 7):
        cost[i] = 0.0
    cost[n_pts] = -1.0
    cost[n_pts + 1] = 1.0
    if not _simplex(tab, basis, cost, nv, max_iter):
        return NOT_SOLVED, math.nan
    # the answer from the final basis alone, checked
    bmat = np.zeros((7, 7))
    for i in range(7):
        col = basis[i]
        for r in range(7):
            bmat[r, i] = a[r, col] if col < nv else (1.0 if r == col - nv else 0.0)
    xb = b.copy()
    if not _gauss_solve(bmat.copy(), xb):
        return NOT_SOLVED, math.nan
    x = np.zeros(nv + 7)
    for i in range(7):
        x[basis[i]] = xb[i]
    for j in range(nv + 7):
        if x[j] < -FEAS_TOL or (j >= nv and abs(x[j]) > FEAS_TOL):
            return NOT_SOLVED, math.nan
    for r in range(7):
        acc = -b[r]
        for j in range(nv):
            acc += a[r, j] * x[j]
        if abs(acc) > FEAS_TOL:
            return NOT_SOLVED, math.nan
    y = np.empty(7)
    for i in range(7):
        y[i] = cost[basis[i]]
    if not _gauss_solve(bmat.T.copy(), y):
        return NOT_SOLVED, math.nan
    for j in range(nv):
        r = cost[j]
        for i in range(7):
            r -= y[i] * a[i, j]
        if r < -FEAS_TOL:
            return NOT_SOLVED, math.nan
    for j in range(n_pts):
        x_out[j] = max(x[j], 0.0)
    return OPTIMAL, x[n_pts] - x[n_pts + 1]


@kernel
def point_contact_data(
    positions: np.ndarray,
    frames: np.ndarray,
    center: np.ndarray,
    gamma: float,
    friction: np.ndarray,
    ring: np.ndarray,
    rank_certify: float,
    g: np.ndarray,
    points: np.ndarray,
) -> bool:
    """G (6, 3 m) over the frames and the primitive wrenches (m k, 6) of point contacts.

    ``ring`` (k, 3): the generators' frame coefficients ``(cos th_j, sin th_j, 1)``; generator j
    of contact i is ``n + mu_i (cos th_j t1 + sin th_j t2)`` with its torque. Returns whether
    rank 6 is certified (:func:`graspbench.methods._jit_linalg.rank6_bound`).
    """
    m = positions.shape[0]
    k = ring.shape[0]
    frame_columns_one(positions, frames, center, gamma, 3, g)
    for c in range(m):
        mu = friction[c]
        for e in range(k):
            a0, a1, a2 = mu * ring[e, 0], mu * ring[e, 1], ring[e, 2]
            row = c * k + e
            for i in range(6):
                points[row, i] = g[i, 3 * c] * a0 + g[i, 3 * c + 1] * a1 + g[i, 3 * c + 2] * a2
    return rank6_bound(g, rank_certify)
