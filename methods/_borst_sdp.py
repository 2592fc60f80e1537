"""Curved certificates of the exact-cone L1 epsilon for ``borst`` (not a check itself).

For point and soft contacts the contact support functions are second-order cone functions,
``h_i(u) = c_i . u + |B_i u|`` (:func:`polar_data`), so the polar of the L1 wrench space is
``W° = {u : c_i . u + |B_i u| <= 1 for every i}`` and

    epsilon = min_{|u| = 1} max_i h_i(u) = 1 / max_{u in W°} |u|      (origin interior to W).

Maximising ``|u|^2`` over ``W°`` is a non-convex quadratic program; its Shor relaxation
(``Y = [1 u^T; u X] >= 0``) strengthened by the products of the constraints with each other
(RLT: ``l_i l_j >= 0`` with ``l_i = 1 - c_i . u``; SOC-RLT: ``l_j (l_i, B_i u) in SOC``; the
lifted ``|B_i u|^2 <= l_i^2``) is a semidefinite program whose value ``tau`` is at least
``max |u|^2``. So ``1 / sqrt(tau)`` is a LOWER bound of epsilon that needs no polytope
(:func:`sdp_lower_bound`). Optionally the products of two contacts' cone vectors
``x_i = (l_i, B_i u)`` are constrained in full: a second-order cone of dimension <= 4 is a set of
2 x 2 Hermitian PSD matrices (Pauli form), and the Kronecker product of two of them is PSD,
which is linear in the lifted ``x_i x_j^T`` (:func:`cone_product_rows`). Measured: with the
products the bound is within 5e-5 of epsilon on the README's 3-contact grasp at mu = 1 and
mu >= 100, on antipodal soft fingers at both torque scales and on most seeded random grasps;
2-3 % low on the tripod at mu <= 0.5 and 0.2-0.5 % low at mu 2 to 10: the relaxation averages
the twelve symmetric copies of its minimiser. Over the symmetry domain of the best direction
(:func:`symmetry_group`, :func:`domain_walls`: the maximum over the polar is the maximum over
one domain) it is within 2e-4 at every mu from 0.05 to 1e6; a nearly symmetric grasp is
bounded over the Voronoi cells of the direction's near-copies (:func:`cell_bounds`).

Upper bounds come from directions: every unit u gives ``h(u) >= epsilon``. The projective
descent (:func:`projective_descent`) improves a direction d by the second-order cone program
``min h(v) s.t. d . v >= 1``: its solution v gives ``h(v / |v|) = h(v) / |v| <= h(v)``.
"""

from __future__ import annotations

import time
from functools import lru_cache
from typing import Any

import clarabel
import numpy as np
from numpy.typing import NDArray

from graspbench.contacts import ContactSet
from graspbench.methods._clarabel import Csc, settings, solve

FloatArray = NDArray[np.float64]

#: Clarabel settings of the relaxation and of the descent steps
_SETTINGS = settings(1e-7, 1e-7, 1e-7, presolve=False)
#: the branch and bound's pieces at the tighter 1e-9 (measured: at 1e-7 a planar four-finger
#: grasp at mu 0.3 took 64 pieces and 68 rounds, 4.2 s cpu; at 1e-9 62 pieces and 40, 2.1 s)
PIECE_SETTINGS = settings(1e-9, 1e-9, 1e-9, presolve=False)
#: relative safety margin added to the relaxation's value before it becomes a bound (Clarabel
#: mostly stops at its reduced accuracy here, "AlmostSolved"; measured: where the relaxation is
#: exact, its epsilon exceeded a support value by up to 1.2e-5 of itself on 24 seeded grasps,
#: i.e. 2.4e-5 on the squared value)
SDP_SAFETY = 1e-4
#: bounds below this fraction of the data's scale are not used (near the boundary of force
#: closure the relaxation's value is huge and its accuracy unknown: the expansion decides)
SDP_MIN_BOUND = 1e-6

_TRI = [(a, b) for b in range(6) for a in range(b + 1)]  # X's upper triangle, column-major
_SQRT2 = float(np.sqrt(2.0))


def polar_data(cs: ContactSet) -> tuple[FloatArray, list[FloatArray]]:
    """``c_i`` (m, 6) and ``B_i`` (r_i, 6) with ``h_i(u) = c_i . u + |B_i u|``.

    With ``v_i = u_f + gamma (u_t x r_i)``: ``c_i . u = v_i . n_i``; B_i's rows give
    ``mu (v_i . t1, v_i . t2)`` and, for a soft finger with torsion, ``gamma mu_t (u_t . n_i)``
    (so ``|B_i u|`` is the square root of :func:`graspbench.wrench.contact_support`'s sum).
    A frictionless contact has no rows.
    """
    g = cs.torque_scale
    axes = np.swapaxes(cs.frames, 1, 2)  # (m, 3 axes t1 t2 n, 3)
    # u . [a; g r x a] = v . a: the row of axis a is [a, g (r x a)]
    rows = np.concatenate([axes, g * np.cross(cs.lever_arms[:, None, :], axes)], axis=2)
    mu = np.asarray(cs.friction, dtype=float)
    mut = (
        np.asarray(cs.torsional_friction, dtype=float)
        if cs.model == "soft" and cs.torsional_friction is not None
        else np.zeros(cs.m)
    )
    bs = []
    for i in range(cs.m):
        b = [mu[i] * rows[i, 0], mu[i] * rows[i, 1]] if mu[i] > 0.0 else []
        if mut[i] > 0.0:
            b.append(np.concatenate([np.zeros(3), g * mut[i] * axes[i, 2]]))
        bs.append(np.array(b).reshape(-1, 6))
    return rows[:, 2].copy(), bs


_TRI_A = np.array([a for a, _ in _TRI])
_TRI_B = np.array([b for _, b in _TRI])
_TRI_W = np.where(_TRI_A == _TRI_B, 1.0, 2.0)  # an off-diagonal entry counts twice


def _lift(a: FloatArray, b: FloatArray) -> FloatArray:
    """(..., 21) coefficients of ``a^T X b`` in X's upper-triangle entries (a, b: (..., 6))."""
    a = np.asarray(a)
    b = np.asarray(b)
    sym = a[..., _TRI_A] * b[..., _TRI_B] + a[..., _TRI_B] * b[..., _TRI_A]
    return np.where(_TRI_A == _TRI_B, 0.5 * sym, sym)


def dense_csc(a: FloatArray) -> Csc:
    """A dense matrix as Clarabel's CSC attributes (explicit zeros dropped)."""
    nonzero = a.T != 0.0  # column by column, rows ascending within a column
    _, rows = np.nonzero(nonzero)
    indptr = np.concatenate([[0], np.cumsum(nonzero.sum(axis=1))])
    return Csc(a.T[nonzero].tolist(), rows.tolist(), indptr.tolist(), a.shape)


def _psd_rows() -> tuple[FloatArray, FloatArray]:
    """Rows (28, 27) and right-hand side (28,) of ``Y = [1 u^T; u X]`` in Clarabel's PSD cone.

    The cone holds the upper triangle of Y column by column, off-diagonals times sqrt 2.
    """
    rows, rhs = [], []
    for col in range(7):
        for r in range(col + 1):
            row = np.zeros(6 + len(_TRI))
            if r == 0 and col > 0:
                row[col - 1] = -_SQRT2
            elif r > 0:
                row[6 + _TRI.index((r - 1, col - 1))] = -(_SQRT2 if r != col else 1.0)
            rows.append(row)
            rhs.append(1.0 if r == col == 0 else 0.0)
    return np.array(rows), np.array(rhs)


_PSD_ROWS, _PSD_RHS = _psd_rows()
_MAX_TRACE = np.concatenate([np.zeros(6), np.where(_TRI_A == _TRI_B, -1.0, 0.0)]).tolist()

#: Pauli matrices I, s_z, s_x, s_y: ``t I + x_1 s_z + x_2 s_x + x_3 s_y`` is positive
#: semidefinite iff ``t >= |x|``, so the second-order cone of R^(1+r), r <= 3, is a set of 2 x 2
#: Hermitian PSD matrices
SPIN = np.array(
    [np.eye(2), np.diag([1.0, -1.0]), [[0.0, 1.0], [1.0, 0.0]], [[0.0, -1.0j], [1.0j, 0.0]]],
    dtype=complex,
)


def _lifted_columns() -> tuple[FloatArray, FloatArray]:
    """(7, 7) constant part and (7, 7, 27) variable coefficients of ``Y = [1 u^T; u X]``."""
    const = np.zeros((7, 7))
    const[0, 0] = 1.0
    coef = np.zeros((7, 7, 6 + len(_TRI)))
    for k in range(6):
        coef[0, k + 1, k] = coef[k + 1, 0, k] = 1.0
    for t, (a, b) in enumerate(_TRI):
        coef[a + 1, b + 1, 6 + t] = coef[b + 1, a + 1, 6 + t] = 1.0
    return const, coef


_Y_CONST, _Y_COEF = _lifted_columns()


def psd_triangle(n: int) -> tuple[NDArray[np.intp], NDArray[np.intp], FloatArray]:
    """Rows, columns and scales of Clarabel's PSD triangle (column-major, off-diagonal x sqrt 2)."""
    pairs = [(r, col) for col in range(n) for r in range(col + 1)]
    rows = np.array([r for r, _ in pairs], dtype=np.intp)
    cols = np.array([c for _, c in pairs], dtype=np.intp)
    return rows, cols, np.where(rows == cols, 1.0, _SQRT2)


@lru_cache(maxsize=16)
def _spin_products(a: int, b: int) -> NDArray[np.complex128]:
    """(a * b, 16) the Kronecker products ``s_i (x) s_j`` of the first a and b Pauli matrices."""
    out = np.einsum("aij,bkl->abikjl", SPIN[:a], SPIN[:b]).reshape(a * b, 16)
    out.flags.writeable = False
    return out


def cone_product_rows(
    ei: FloatArray, ej: FloatArray, y_const: FloatArray, y_coef: FloatArray
) -> tuple[FloatArray, FloatArray, int]:
    """Clarabel rows of ``sum_ab Z_ab s_a (x) s_b >= 0`` for ``Z = E_i Y E_j^T``.

    ``x_i = E_i (1, u) = (l_i, B_i u)`` lies in a second-order cone of dimension 1 + r_i
    (r_i <= 3), i.e. ``sum_a (x_i)_a s_a`` is a 2 x 2 Hermitian PSD matrix; the Kronecker product
    of two such matrices is PSD, so the lifted product ``Z = x_i x_j^T`` gives a valid 4 x 4
    Hermitian PSD constraint (a real 4 x 4 one when neither cone uses s_y, else its 8 x 8 real
    form ``[[Re, -Im], [Im, Re]]``). ``Y`` (7, 7), the moments of (1, u), is
    ``y_const + y_coef . x`` with ``y_coef`` (7, 7, n) over the n variables x.

    Returns (rows ``-svec`` (k, n), right-hand side (k,), the PSD cone's order).
    """
    spin = _spin_products(len(ei), len(ej))  # (len(ei) * len(ej), 16)
    # Z's entries (E_i Y E_j^T)_ab for the constant and for each variable, then sum_ab Z_ab s_ab
    zc = ((ei @ y_const @ ej.T).reshape(-1) @ spin).reshape(4, 4)
    per_var = ei @ np.moveaxis(y_coef, 2, 0) @ ej.T  # (n, len(ei), len(ej))
    zv = np.moveaxis((per_var.reshape(len(per_var), -1) @ spin).reshape(-1, 4, 4), 0, 2)
    const: FloatArray = zc.real
    coef: FloatArray = zv.real
    if np.abs(zv.imag).max() > 0.0 or np.abs(zc.imag).max() > 0.0:
        const = np.block([[zc.real, -zc.imag], [zc.imag, zc.real]])
        coef = np.concatenate(
            [
                np.concatenate([zv.real, -zv.imag], axis=1),
                np.concatenate([zv.imag, zv.real], axis=1),
            ],
            axis=0,
        )
    r, c, scale = psd_triangle(len(const))
    return -coef[r, c] * scale[:, None], const[r, c] * scale, len(const)


def _product_rows(c: FloatArray, i: NDArray[np.intp], j: NDArray[np.intp]) -> FloatArray:
    """Rows of ``l_i l_j = 1 - (c_i + c_j) . u + c_i^T X c_j`` as ``b - A x`` (b = 1)."""
    return np.hstack([c[i] + c[j], -_lift(c[i], c[j])])


def sdp_lower_bound(
    cs: ContactSet, products: bool = True, cuts: FloatArray | None = None
) -> dict[str, Any] | None:
    """Lower bound of the exact-cone L1 epsilon from the relaxation in the module docstring.

    ``products``: with the cone products (tighter, 2-3x the solve time), else with the
    second-order-cone products ``l_j (l_i, B_i u)`` alone. ``cuts`` (k, 6): the relaxation of
    the piece ``{u in W° : a . u >= 0 for each row a}`` only, with the products of the cuts with
    each other and with every cone, ``(a . u) x_j`` in its second-order cone (a bound over
    that piece of directions: :mod:`graspbench.methods._borst_branch`).

    Returns None when Clarabel does not solve the relaxation, at least to its reduced accuracy
    (an unbounded polar: the origin is not interior to W, or the solver stalled): then there
    is no bound. The bound uses the larger of the primal and dual objectives, raised by their
    gap and by ``SDP_SAFETY``. Otherwise a dict with ``lower`` (wrench units), ``tau`` (the
    relaxation's value, in scaled units, with those margins), ``factor`` (6, 6), F with
    ``F F^T = X`` (the relaxation's second moments: Gaussian directions ``F z`` round it to
    candidate maximisers) and ``eigenvectors`` (6, 6), X's, by increasing eigenvalue.
    """
    return solve_relaxation(relaxation_base(cs, products), cuts)


def relaxation_base(cs: ContactSet, products: bool = True) -> dict[str, Any]:
    """The relaxation's data and rows before any cuts (reused by every piece of a branching)."""
    c, bs = polar_data(cs)
    scale = max([float(np.abs(c).max())] + [float(np.abs(b).max()) for b in bs if b.size])
    c = c / scale  # scaled units: epsilon / scale
    bs = [b / scale for b in bs]
    m = cs.m
    blocks: list[FloatArray] = []
    rhs: list[FloatArray] = []
    cones: list[Any] = []
    # non-negative rows: the lifted |B_i u|^2 <= l_i^2, then l_i l_j >= 0 (i < j)
    idx = np.arange(m, dtype=np.intp)
    lifted = np.array([(b.T @ b)[_TRI_A, _TRI_B] * _TRI_W for b in bs])
    quad = _product_rows(c, idx, idx)
    quad[:, 6:] += lifted
    iu, ju = (np.asarray(k, dtype=np.intp) for k in np.triu_indices(m, 1))
    blocks += [quad, _product_rows(c, iu, ju)]
    rhs.append(np.ones(m + len(iu)))
    cones.append(clarabel.NonnegativeConeT(m + len(iu)))
    # second-order cones: (l_i, B_i u), then l_j (l_i, B_i u) = (l_i l_j, B_i u - B_i X c_j)
    for i in range(m):
        soc = np.zeros((1 + len(bs[i]), 6 + len(_TRI)))
        soc[0, :6] = c[i]
        soc[1:, :6] = -bs[i]
        blocks.append(soc)
        rhs.append(np.r_[1.0, np.zeros(len(bs[i]))])
        cones.append(clarabel.SecondOrderConeT(1 + len(bs[i])))
    for i in range(m):
        for j in range(m):
            if products and len(bs[i]) and len(bs[j]):
                continue  # implied by the cone product below
            head = _product_rows(c, idx[i : i + 1], idx[j : j + 1])
            body = np.hstack([-bs[i], _lift(bs[i], np.broadcast_to(c[j], bs[i].shape))])
            blocks.append(np.vstack([head, body]))
            rhs.append(np.r_[1.0, np.zeros(len(bs[i]))])
            cones.append(clarabel.SecondOrderConeT(1 + len(bs[i])))
    # products of two contacts' cones (Hermitian PSD 4 x 4), i <= j, frictionless ones aside
    lifts = [
        np.vstack([np.r_[1.0, -c[i]], np.hstack([np.zeros((len(bs[i]), 1)), bs[i]])])
        for i in range(m)
    ]
    coned = [i for i in range(m) if len(bs[i])] if products else []
    for a, i in enumerate(coned):
        for j in coned[a:]:
            rows, rhs_k, order = cone_product_rows(lifts[i], lifts[j], _Y_CONST, _Y_COEF)
            blocks.append(rows)
            rhs.append(rhs_k)
            cones.append(clarabel.PSDTriangleConeT(order))
    return {"scale": scale, "lifts": lifts, "blocks": blocks, "rhs": rhs, "cones": cones}


def solve_relaxation(
    base: dict[str, Any], cuts: FloatArray | None = None, solver: Any = None
) -> dict[str, Any] | None:
    """:func:`sdp_lower_bound` from :func:`relaxation_base`'s rows, with ``cuts`` (k, 6).

    ``solver``: Clarabel settings (default the relaxations' ``_SETTINGS``).
    """
    scale = base["scale"]
    blocks, rhs, cones = list(base["blocks"]), list(base["rhs"]), list(base["cones"])
    if cuts is not None and len(cuts):
        _cut_rows(np.asarray(cuts, dtype=float), base["lifts"], blocks, rhs, cones)
    blocks.append(_PSD_ROWS)
    rhs.append(_PSD_RHS)
    cones.append(clarabel.PSDTriangleConeT(7))
    start = time.process_time()
    a_mat = np.vstack(blocks)
    b_vec = np.concatenate(rhs).tolist()
    opts = _SETTINGS if solver is None else solver
    sol = solve(Csc.zeros(a_mat.shape[1]), _MAX_TRACE, dense_csc(a_mat), b_vec, cones, opts)
    seconds = time.process_time() - start  # this process's CPU time, not the machine's load
    tau = certified_value(sol)
    if tau is None:
        return None
    x = np.asarray(sol.x)
    xm = np.zeros((6, 6))
    xm[_TRI_A, _TRI_B] = x[6:]
    xm[_TRI_B, _TRI_A] = x[6:]
    return {
        "lower": scale / float(np.sqrt(tau)),
        "scale": scale,
        "tau": tau,
        "first": x[:6].copy(),
        "second": xm,
        "seconds": seconds,
        **second_moment_factors(xm),
    }


def _cut_rows(
    cuts: FloatArray,
    lifts: list[FloatArray],
    blocks: list[FloatArray],
    rhs: list[FloatArray],
    cones: list[Any],
) -> None:
    """Append the rows of the cuts ``a . u >= 0`` and of their products (see sdp_lower_bound)."""
    ea = np.hstack([np.zeros((len(cuts), 1)), cuts])  # (k, 7): a . u = ea . (1, u)
    k = len(cuts)
    pairs = [(i, j) for i in range(k) for j in range(i + 1, k)]
    rows = [np.concatenate([-a, np.zeros(len(_TRI))]) for a in cuts]
    rows += [-np.einsum("p,pqv,q->v", ea[i], _Y_COEF, ea[j]) for i, j in pairs]
    blocks.append(np.array(rows))
    rhs.append(np.zeros(len(rows)))
    cones.append(clarabel.NonnegativeConeT(len(rows)))
    for lift in lifts:  # (a . u) (l_j, B_j u) = E_j Y ea in the second-order cone
        coef = np.einsum("kp,pqv,cq->ckv", lift, _Y_COEF, ea)  # (k cuts, 1 + r_j, n)
        for row in coef:
            blocks.append(-row)
            rhs.append(np.zeros(len(row)))
            cones.append(
                clarabel.SecondOrderConeT(len(row))
                if len(row) > 1
                else clarabel.NonnegativeConeT(1)
            )


def certified_value(sol: Any) -> float | None:
    """A maximising relaxation's value as a bound (None if there is none).

    The larger of the primal and dual objectives (Clarabel minimises their negatives), raised
    by their gap and by ``SDP_SAFETY``; None unless Clarabel solved it, at least to its reduced
    accuracy, to a finite positive value.
    """
    if str(sol.status) not in ("Solved", "AlmostSolved"):
        return None
    primal, dual = -float(sol.obj_val), -float(sol.obj_val_dual)
    tau = max(primal, dual)
    if not np.isfinite(tau) or tau <= 0.0:
        return None
    return tau * (1.0 + SDP_SAFETY + abs(primal - dual) / tau)


def second_moment_factors(second: FloatArray) -> dict[str, FloatArray]:
    """The roundings' data of :func:`rounded_upper` from (6, 6) second moments of u.

    ``factor`` F with ``F F^T`` the moments, and their ``eigenvectors`` by increasing value.
    """
    vals, vecs = np.linalg.eigh(0.5 * (second + second.T))
    return {"factor": vecs * np.sqrt(np.clip(vals, 0.0, None)), "eigenvectors": vecs}


def _values(c: FloatArray, bs: list[FloatArray], d: FloatArray) -> FloatArray:
    """(k,) ``max_i h_i`` at the (k, 6) directions d (not normalised)."""
    h = d @ c.T  # (k, m)
    for i, b in enumerate(bs):
        if b.size:
            h[:, i] += np.linalg.norm(d @ b.T, axis=1)
    return np.asarray(h.max(axis=1))


def _descent_step(c: FloatArray, bs: list[FloatArray], d: FloatArray) -> FloatArray | None:
    """The solution v of ``min max_i h_i(v)  s.t.  d . v >= 1`` (None if Clarabel fails)."""
    m = len(c)
    rows: list[FloatArray] = []
    rhs: list[float] = []
    cones: list[Any] = [clarabel.NonnegativeConeT(1)]
    rows.append(np.concatenate([-d, [0.0]]))  # d . v - 1 >= 0
    rhs.append(-1.0)
    for i in range(m):
        rows.append(np.concatenate([c[i], [-1.0]]))  # t - c_i . v >= |B_i v|
        rhs.append(0.0)
        for k in range(len(bs[i])):
            rows.append(np.concatenate([-bs[i][k], [0.0]]))
            rhs.append(0.0)
        cones.append(clarabel.SecondOrderConeT(1 + len(bs[i])))
    q = [0.0] * 6 + [1.0]
    sol = solve(Csc.zeros(7), q, dense_csc(np.array(rows)), rhs, cones, _SETTINGS)
    if str(sol.status) != "Solved":
        return None
    return np.asarray(sol.x)[:6]


def projective_descent(
    cs: ContactSet, start: FloatArray, steps: int, rtol: float, target: float = -np.inf
) -> tuple[float, FloatArray, int]:
    """Improve the unit direction ``start`` by projective steps (module docstring).

    Returns (h, d, steps taken): the least ``max_i h_i(d)`` seen at unit d (an upper bound of
    epsilon) and that d. Stops after ``steps`` steps, once a step improves h by less than
    ``rtol * h``, or once h <= ``target``.
    """
    c, bs = polar_data(cs)

    def value(d: FloatArray) -> float:
        return float(_values(c, bs, d[None, :])[0])

    d = start / np.linalg.norm(start)
    best = value(d)
    taken = 0
    for taken in range(1, steps + 1):
        if best <= target:
            return best, d, taken - 1
        v = _descent_step(c, bs, d)
        if v is None or not np.all(np.isfinite(v)) or np.linalg.norm(v) == 0.0:
            break
        nd = v / np.linalg.norm(v)
        h = value(nd)
        if h >= best * (1.0 - rtol):
            if h < best:
                best, d = h, nd
            break
        best, d = h, nd
    return best, d, taken


#: Gaussian roundings of the relaxation drawn for upper bounds (seeded: the same every call)
ROUNDINGS = 256
#: most projective steps per call
DESCENT_STEPS = 20


def rounded_upper(
    cs: ContactSet, relaxation: dict[str, Any], tol: float
) -> tuple[float, FloatArray, int]:
    """Upper bound of epsilon from a relaxation's second moments: roundings, then descent.

    ``relaxation`` holds ``lower``, ``factor`` and ``eigenvectors`` (as
    :func:`sdp_lower_bound` returns them). Returns (upper, its unit direction, descent steps).
    """
    c, bs = polar_data(cs)
    # Gaussian roundings with X's own weights, and uniform ones in the span of its leading 3
    # and 4 eigenvectors (a maximiser can lean on a direction that X weights little)
    z = np.random.default_rng(0).normal(size=(3, ROUNDINGS, 6))
    vecs = relaxation["eigenvectors"]
    dirs = np.vstack(
        [z[0] @ relaxation["factor"].T, z[1, :, :3] @ vecs[:, -3:].T, z[2, :, :4] @ vecs[:, -4:].T]
    )
    norms = np.linalg.norm(dirs, axis=1)
    dirs = dirs[norms > 0.0] / norms[norms > 0.0, None]
    h = _values(c, bs, dirs)
    best = int(np.argmin(h))
    lower = float(relaxation["lower"])
    return projective_descent(cs, dirs[best], DESCENT_STEPS, 0.1 * tol, lower / (1.0 - tol))


#: relative tolerance of the symmetry test (positions, normals, friction and the polar data): a
#: map accepted at it changes h by about 1e-9 of its scale, far inside ``SDP_SAFETY``, so the
#: domain's bound stays a bound of the whole polar
SYMMETRY_TOL = 1e-9
#: copies ``T p`` of the best unit direction nearer p than this give no wall (the domain grows)
WALL_MIN = 1e-3
#: the most walls of a symmetry domain, those of the nearest copies first (measured on the
#: README tripod, group order 12: 6 walls brought the relaxation within 2e-4 of epsilon at every
#: mu from 0.05 to 1e6, 2 to 4 walls left up to 0.4 % at mu 5 and 10)
DOMAIN_WALLS = 6
#: relative tolerance of the approximate symmetry maps that place the sites of the cells
APPROX_SYMMETRY = 1e-2
#: the most cells (relaxations) of a nearly symmetric grasp
MAX_CELLS = 24


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """Cross products of (..., 3) arrays (np.cross's checks cost more than the products)."""
    return np.stack(
        [
            a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1],
            a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
            a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0],
        ],
        axis=-1,
    )


def _frames(a: FloatArray, b: FloatArray) -> FloatArray:
    """(..., 3, 3) orthonormal columns: a's direction, b's part normal to a, their cross."""
    e1 = a / np.linalg.norm(a, axis=-1, keepdims=True)
    e2 = b - np.sum(b * e1, axis=-1, keepdims=True) * e1
    e2 = e2 / np.linalg.norm(e2, axis=-1, keepdims=True)
    return np.stack([e1, e2, _cross(e1, e2)], axis=-1)


def symmetry_group(cs: ContactSet, slack: float = SYMMETRY_TOL) -> list[FloatArray]:
    """The wrench-space isometries ``T`` with ``h(T u) = h(u)`` that rigid motions induce.

    A rotation or reflection Q about the torque reference point that maps every contact to a
    contact (lever arm, normal, friction and torsional friction) maps the wrench set W to
    itself through ``T = diag(Q, det(Q) Q)`` (torques are pseudovectors). Q is found from two
    features (contact 0's normal and the first lever arm or normal not parallel to it) and
    their candidate images, then every candidate is checked on all contacts and on the polar
    data (``T c_i = c_j`` and ``T B_i^T B_i T^T = B_j^T B_j`` for a permutation j of i); the
    maps found must form a group (else only the identity is returned). Grasps whose features
    all lie on one line (a continuous symmetry) get the identity only. ``slack``: the relative
    tolerance of every comparison (``APPROX_SYMMETRY``: the maps of a nearly symmetric grasp,
    which are not symmetries and serve only to place sites, :func:`cell_bounds`). Returns
    (|G|, 6, 6) matrices, identity first.
    """
    eye = np.eye(6)
    m = cs.m
    r = np.asarray(cs.lever_arms, dtype=float)
    n = np.asarray(cs.normals, dtype=float)
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    mu = np.asarray(cs.friction, dtype=float) * np.ones(m)
    tf = cs.torsional_friction
    mut = np.zeros(m) if tf is None else np.asarray(tf, dtype=float) * np.ones(m)
    labels = np.column_stack([mu, mut])
    tol = slack * max(1.0, float(np.abs(r).max()), float(np.abs(labels).max()))
    feats = np.vstack([r, n])  # row k: lever arm of contact k (k < m), else a normal
    lengths = np.linalg.norm(feats, axis=1)
    v1 = n[0]
    off = np.linalg.norm(feats - np.outer(feats @ v1, v1), axis=1)
    second = np.flatnonzero(off > 1e-6 * np.maximum(lengths, 1e-300))
    if m < 2 or not len(second):
        return [eye]
    k2 = int(second[0])
    v2, i2, first = feats[k2], k2 % m, k2 - k2 % m
    same = np.all(np.abs(labels[:, None, :] - labels[None, :, :]) <= tol, axis=2)  # (m, m)
    js, ls = np.nonzero(same[0][:, None] & same[i2][None, :])
    w1, w2 = n[js], feats[first + ls]
    dots = np.sum(w1 * w2, axis=1)
    fit = (
        (np.abs(np.linalg.norm(w2, axis=1) - lengths[k2]) <= tol)
        & (np.abs(dots - v1 @ v2) <= tol)
        & (np.linalg.norm(w2 - dots[:, None] * w1, axis=1) >= 0.5 * off[k2])  # a frame
    )
    if not fit.any():
        return [eye]
    images = _frames(w1[fit], w2[fit])  # (k, 3, 3)
    frame = _frames(v1, v2)
    flip = np.array([np.eye(3), np.diag([1.0, 1.0, -1.0])])
    qs = np.einsum("kab,sbc,dc->ksad", images, flip, frame).reshape(-1, 3, 3)
    # each contact's image must be a contact with the same labels (a permutation)
    qr, qn = np.einsum("kab,ib->kia", qs, r), np.einsum("kab,ib->kia", qs, n)
    dist = np.linalg.norm(qr[:, :, None] - r[None, None], axis=3) + np.linalg.norm(
        qn[:, :, None] - n[None, None], axis=3
    )
    hit = (dist <= tol) & same[None]
    perm_ok = np.all(hit.sum(axis=2) == 1, axis=1) & np.all(hit.sum(axis=1) == 1, axis=1)
    qs, hit = qs[perm_ok], hit[perm_ok]
    if not len(qs):
        return [eye]
    ts = np.zeros((len(qs), 6, 6))
    ts[:, :3, :3] = qs
    ts[:, 3:, 3:] = np.linalg.det(qs)[:, None, None] * qs
    perms = np.argmax(hit, axis=2)  # (k, m): contact i goes to perms[k, i]
    c, bs = polar_data(cs)
    grams = np.array([b.T @ b for b in bs])  # (m, 6, 6)
    c_gap = np.abs(np.einsum("kab,ib->kia", ts, c) - c[perms]).max(axis=(1, 2))
    moved = np.einsum("kab,kibd->kiad", ts, np.einsum("ibc,kdc->kibd", grams, ts))
    g_gap = np.abs(moved - grams[perms]).max(axis=(1, 2, 3))
    ok = (c_gap <= slack * max(1.0, float(np.abs(c).max()))) & (
        g_gap <= slack * max(1.0, float(np.abs(grams).max()))
    )
    same_map = max(1e-6, 10.0 * slack)
    found = np.concatenate([eye[None], ts[ok]])
    near = np.linalg.norm((found[:, None] - found[None]).reshape(len(found), -1, 36), axis=2)
    near = near <= same_map
    gs = found[~np.any(np.tril(near, -1), axis=1)]  # each map once, the identity first
    group = list(gs)
    # closed under products (numerically, Frobenius distance), or no symmetry is used: the
    # squared distances of every product to every map by one matrix product (|G|^2 x |G|)
    flat = gs.reshape(len(gs), 36)
    prods = np.einsum("aij,bjk->abik", gs, gs).reshape(-1, 36)
    dist2 = (prods**2).sum(axis=1)[:, None] + (flat**2).sum(axis=1)[None] - 2.0 * prods @ flat.T
    return group if np.sqrt(max(float(dist2.min(axis=1).max()), 0.0)) <= same_map else [eye]


def domain_walls(group: list[FloatArray], direction: FloatArray) -> FloatArray:
    """(k, 6) unit normals ``a`` of a symmetry domain ``{u : a . u >= 0}`` around ``direction``.

    For a unit p and a group G of isometries with ``h(T u) = h(u)``, the Dirichlet domain
    ``D(p) = {u : (p - T p) . u >= 0 for every T in G}`` meets every orbit: for any u, the T
    maximising ``(T p) . u`` maps ``T^-1 u`` into D(p). So ``max |u|`` over the polar equals its
    maximum over ``D(p)``, and over any domain with fewer of these walls (a larger set): the
    relaxation over it is a bound for all directions. Kept: the ``DOMAIN_WALLS`` walls of the
    copies ``T p`` nearest p, none of a copy nearer than ``WALL_MIN`` (whose wall's normal would
    be rounding noise). p is the best direction found, so that its copies, the symmetric
    minimisers, lie in other domains and the relaxation cannot average them.
    """
    p = np.asarray(direction, dtype=float)
    return _walls(np.array([t @ p for t in group]) / np.linalg.norm(p), 0)  # group[0]: identity


def _walls(sites: FloatArray, k: int) -> FloatArray:
    """(j, 6) unit walls ``s_k - s_l`` of site k's cell, the ``DOMAIN_WALLS`` nearest sites'."""
    walls = sites[k] - sites
    gaps = np.linalg.norm(walls, axis=1)
    order = np.argsort(gaps)
    order = order[gaps[order] >= WALL_MIN][:DOMAIN_WALLS]
    return np.asarray(walls[order] / gaps[order, None])


def cell_bounds(
    base: dict[str, Any], maps: list[FloatArray], direction: FloatArray, floor: float
) -> dict[str, Any] | None:
    """A bound over every Voronoi cell of the sites ``T p`` (a nearly symmetric grasp).

    For any vectors s_k the cells ``{u : (s_k - s_l) . u >= 0 for all l}`` cover every
    direction (u lies in the cell of the s_k with the largest ``s_k . u``), also with fewer
    walls (larger cells). So the smallest of the cells' bounds is a bound of epsilon whatever
    the maps are; the approximate symmetries of :func:`symmetry_group` place one site near each
    of the near-copies of the minimiser, which a relaxation over all directions averages.
    Returns the relaxation of p's own cell with ``lower`` the smallest over the cells and
    ``cells`` their count, or None when a cell has no bound or one at most ``floor`` (then the
    cells cannot raise the bound; the remaining cells are not solved).
    """
    p = np.asarray(direction, dtype=float)
    sites = np.array([t @ p for t in maps]) / np.linalg.norm(p)
    first: dict[str, Any] | None = None
    lower = np.inf
    solved = 0
    for k in range(len(sites)):
        if k and np.linalg.norm(sites[:k] - sites[k], axis=1).min() < WALL_MIN:
            continue  # the same site twice: the same cell
        cell = solve_relaxation(base, _walls(sites, k))
        solved += 1
        if cell is None or cell["lower"] <= floor:
            return None
        lower = min(lower, float(cell["lower"]))
        if first is None:
            first = cell
    assert first is not None  # site 0 is always solved
    return {**first, "lower": lower, "cells": solved}


def curved_bounds(cs: ContactSet, tol: float) -> dict[str, Any] | None:
    """Epsilon bounds from the relaxation (lower) and its roundings and descent (upper).

    Relaxations in turn until the bounds meet within ``tol``: without the cone products; with
    them over the symmetry domain of the best direction found so far, when the grasp has
    symmetries (:func:`symmetry_group`, :func:`domain_walls`); over the cells of its near-copies
    when the grasp is nearly symmetric (:func:`cell_bounds`); over all directions (the branch
    and bound's root: measured, a branching from a domain of one wall, a grasp with only a
    mirror symmetry, took 64 pieces where the whole polar's took 22). Returns None when no
    relaxation gives a bound (or one below ``SDP_MIN_BOUND`` of the data's scale); else
    ``lower``, ``upper`` (wrench units), ``direction`` (6,) the unit direction of ``upper``,
    ``steps`` (descent steps taken), ``symmetries`` (the group's order, 1 for none or when it
    was not asked for), ``cells`` (the cells solved, 0 if none) and ``relaxation`` (the last
    cone-product relaxation over all directions or a symmetry domain, the branch and bound's
    root, with its ``cuts`` and the rows ``base`` for more pieces; or None).
    """
    best: dict[str, Any] | None = None
    order, cells = 1, 0
    bases: dict[bool, dict[str, Any]] = {}
    for stage in ("plain", "domain", "cells", "products"):
        products = stage != "plain"
        if products and best is None:
            continue
        if products not in bases:
            bases[products] = relaxation_base(cs, products)
        cuts = np.zeros((0, 6))
        if stage == "domain":
            assert best is not None
            group = symmetry_group(cs)
            order = len(group)
            if order == 1:
                continue
            cuts = domain_walls(group, best["direction"])
        if stage == "cells":
            assert best is not None
            maps = symmetry_group(cs, APPROX_SYMMETRY)
            if not order < len(maps) <= MAX_CELLS:
                continue
            sdp = cell_bounds(bases[True], maps, best["direction"], best["lower"])
            if sdp is None:
                continue
            cells = int(sdp["cells"])
        else:
            sdp = solve_relaxation(bases[products], cuts)
        if sdp is None or sdp["lower"] < SDP_MIN_BOUND * sdp["scale"]:
            continue
        lower = max(float(sdp["lower"]), -np.inf if best is None else best["lower"])
        if best is not None and best["upper"] - lower <= tol * best["upper"]:
            upper, direction, steps = best["upper"], best["direction"], 0  # no rounding needed
        else:
            upper, direction, steps = rounded_upper(cs, sdp, tol)
        root = None if best is None else best["relaxation"]
        if best is not None:
            steps += best["steps"]
            if best["upper"] < upper:
                upper, direction = best["upper"], best["direction"]
        best = {"lower": lower, "upper": upper, "direction": direction, "steps": steps}
        if stage in ("domain", "products"):  # a cell alone is no root: it covers one cell
            sdp["cuts"], sdp["base"] = cuts, bases[products]
            root = sdp
        best.update(relaxation=root, symmetries=order, cells=cells)
        if upper - lower <= tol * upper:
            break
    return best
