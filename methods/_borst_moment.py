"""A degree-4 moment relaxation of the exact-cone L1 epsilon for ``borst`` (not a check itself).

The polar of the L1 wrench space is ``W° = {u : l_i(u) >= 0, l_i(u)^2 - |B_i u|^2 >= 0}`` with
``l_i(u) = 1 - c_i . u`` (:func:`graspbench.methods._borst_sdp.polar_data`), and
``epsilon = 1 / max_{u in W°} |u|``. The second level of Lasserre's hierarchy relaxes that
non-convex maximisation to a semidefinite program over the moments ``y_a = E[u^a]`` of degree
at most 4: the moment matrix of the 28 monomials of degree <= 2 is positive semidefinite, so is
the localising matrix (over the 7 monomials of degree <= 1) of each ``l_i``, ``l_i^2 - |B_i u|^2``
and ``l_i l_j`` (i < j), and so is the Kronecker form of each product of two contacts' cone
vectors (:func:`graspbench.methods._borst_sdp.cone_product_rows`). Every point u of W° gives
feasible moments, so the SDP's value ``tau >= max |u|^2`` and ``1 / sqrt(tau)`` is a LOWER
bound of epsilon.

Measured on the README's 3-contact grasp: within 5e-6 of epsilon at mu = 2, 5 and 10, where the
first-level relaxation of :mod:`graspbench.methods._borst_sdp` is 0.2-0.5 % low; as low as it
(2-3 %) at mu <= 0.5; about 0.5 s a solve (the first level: 10-40 ms). The variables are
whitened, ``u = T z`` with ``T = (sum_i c_i c_i^T + B_i^T B_i)^(-1/2)``, so that grasps whose
torques are small beside their forces keep the solver accurate.
"""

from __future__ import annotations

import itertools
from typing import Any

import clarabel
import numpy as np
from numpy.typing import NDArray

from graspbench.contacts import ContactSet
from graspbench.methods._borst_sdp import (
    certified_value,
    cone_product_rows,
    dense_csc,
    polar_data,
    psd_triangle,
    rounded_upper,
    second_moment_factors,
)
from graspbench.methods._clarabel import Csc, settings, solve

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.intp]

_SETTINGS = settings(1e-9, 1e-9, 1e-9, presolve=False)
_DIM = 6


def _monomials(degree: int) -> list[tuple[int, ...]]:
    """Exponents of the monomials of degree <= ``degree`` in 6 variables, by degree."""
    out: list[tuple[int, ...]] = []
    for k in range(degree + 1):
        for combo in itertools.combinations_with_replacement(range(_DIM), k):
            out.append(tuple(combo.count(a) for a in range(_DIM)))
    return out


_MOMENTS = _monomials(4)  # 210 moments, the SDP's variables
_INDEX = {a: k for k, a in enumerate(_MOMENTS)}
_BASIS2 = _monomials(2)  # 28
_BASIS1 = _monomials(1)  # 7


def _sum_index(*exponents: tuple[int, ...]) -> int:
    return _INDEX[tuple(int(sum(e)) for e in zip(*exponents, strict=True))]


#: (28, 28) the moment index of each moment-matrix entry
_MOMENT_MATRIX = np.array([[_sum_index(a, b) for b in _BASIS2] for a in _BASIS2], dtype=np.intp)
#: (7, 7, 28) the moment index of monomial g (degree <= 2) times localising entry (p, q)
_LOCAL = np.array(
    [[[_sum_index(a, b, g) for g in _BASIS2] for b in _BASIS1] for a in _BASIS1], dtype=np.intp
)
_TRI7 = psd_triangle(7)
_TRI28 = psd_triangle(28)


def _psd_block(coef: FloatArray, tri: tuple[IntArray, IntArray, FloatArray]) -> FloatArray:
    """Rows ``-svec(M_k)`` of the PSD block ``M(y) = sum_k y_k M_k`` from (n, n, 210) ``coef``."""
    r, c, scale = tri
    return -coef[r, c, :] * scale[:, None]


def _quadratic(const: float, linear: FloatArray, quad: FloatArray) -> FloatArray:
    """(28,) coefficients over the monomials of degree <= 2 of ``const + linear . u + u^T Q u``."""
    out = np.zeros(len(_BASIS2))
    out[0] = const
    out[1:7] = linear
    sym = 0.5 * (quad + quad.T)
    for k, a in enumerate(_BASIS2[7:], start=7):
        i, j = (v for v, e in enumerate(a) for _ in range(e))
        out[k] = sym[i, j] if i == j else 2.0 * sym[i, j]
    return out


def _localising(poly: FloatArray) -> FloatArray:
    """(7, 7, 210) coefficients of the localising matrix of the polynomial ``poly`` (28,)."""
    coef = np.zeros((7, 7, len(_MOMENTS)))
    p, q = np.meshgrid(np.arange(7), np.arange(7), indexing="ij")
    for g in np.flatnonzero(poly):
        coef[p, q, _LOCAL[:, :, g]] += poly[g]
    return coef


def _moments_of_one_and_z() -> tuple[FloatArray, FloatArray]:
    """(7, 7) zero constant and (7, 7, 210) coefficients of the moment matrix of (1, z)."""
    coef = np.zeros((7, 7, len(_MOMENTS)))
    p, q = np.meshgrid(np.arange(7), np.arange(7), indexing="ij")
    coef[p, q, _MOMENT_MATRIX[:7, :7]] = 1.0
    return np.zeros((7, 7)), coef


_Y_CONST, _Y_COEF = _moments_of_one_and_z()


def _whitening(c: FloatArray, bs: list[FloatArray]) -> FloatArray:
    """The symmetric T = (sum c c^T + B^T B)^{-1/2} (W° in z = T^-1 u is about unit size)."""
    gram = c.T @ c + sum((b.T @ b for b in bs if b.size), np.zeros((_DIM, _DIM)))
    vals, vecs = np.linalg.eigh(gram)
    if vals[0] <= 1e-14 * vals[-1]:
        raise np.linalg.LinAlgError("borst: the polar data do not span R^6")
    return np.asarray((vecs / np.sqrt(vals)) @ vecs.T)


def moment_lower_bound(cs: ContactSet) -> dict[str, Any] | None:
    """Lower bound of the exact-cone L1 epsilon from the relaxation in the module docstring.

    Returns None when Clarabel does not solve it (then there is no bound); otherwise a dict with
    ``lower`` (wrench units), ``tau`` (the relaxation's value with the solver's gap and
    ``SDP_SAFETY`` added), ``factor`` (6, 6) F with ``F F^T`` the second moments of u, and
    ``eigenvectors`` (6, 6) of those moments, by increasing eigenvalue.
    """
    c, bs = polar_data(cs)
    try:
        t = _whitening(c, bs)
    except np.linalg.LinAlgError:
        return None
    c = c @ t  # rows c_i^T T: l_i = 1 - c_i . z in the whitened variables
    bs = [b @ t for b in bs]
    m = len(c)
    blocks: list[FloatArray] = []
    cones: list[Any] = []
    # y_0 = 1
    first = np.zeros((1, len(_MOMENTS)))
    first[0, 0] = 1.0
    blocks.append(first)
    cones.append(clarabel.ZeroConeT(1))
    moment = np.zeros((28, 28, len(_MOMENTS)))
    p, q = np.meshgrid(np.arange(28), np.arange(28), indexing="ij")
    moment[p, q, _MOMENT_MATRIX] = 1.0
    blocks.append(_psd_block(moment, _TRI28))
    cones.append(clarabel.PSDTriangleConeT(28))
    polys = []
    for i in range(m):
        polys.append(_quadratic(1.0, -c[i], np.zeros((_DIM, _DIM))))
        polys.append(_quadratic(1.0, -2.0 * c[i], np.outer(c[i], c[i]) - bs[i].T @ bs[i]))
    for i, j in itertools.combinations(range(m), 2):
        polys.append(_quadratic(1.0, -(c[i] + c[j]), np.outer(c[i], c[j])))
    for poly in polys:
        blocks.append(_psd_block(_localising(poly), _TRI7))
        cones.append(clarabel.PSDTriangleConeT(7))
    lifts = [
        np.vstack([np.r_[1.0, -c[i]], np.hstack([np.zeros((len(bs[i]), 1)), bs[i]])])
        for i in range(m)
    ]
    for i, j in itertools.combinations_with_replacement(range(m), 2):
        if len(bs[i]) or len(bs[j]):  # (two frictionless contacts: l_i l_j >= 0 is above)
            rows, _, order = cone_product_rows(lifts[i], lifts[j], _Y_CONST, _Y_COEF)
            blocks.append(rows)
            cones.append(clarabel.PSDTriangleConeT(order))
    a_mat = np.vstack(blocks)
    b_vec = np.zeros(len(a_mat))
    b_vec[0] = 1.0
    # maximise |u|^2 = z^T T^2 z
    obj = -_quadratic(0.0, np.zeros(_DIM), t @ t)
    cost = np.zeros(len(_MOMENTS))
    cost[:28] = obj
    sol = solve(
        Csc.zeros(len(_MOMENTS)), cost.tolist(), dense_csc(a_mat), b_vec.tolist(), cones, _SETTINGS
    )
    tau = certified_value(sol)
    if tau is None:
        return None
    second = np.asarray(sol.x)[_MOMENT_MATRIX[1:7, 1:7]]
    return {"lower": 1.0 / float(np.sqrt(tau)), "tau": tau, **second_moment_factors(t @ second @ t)}


#: the most contacts for which the relaxation is tried (its blocks grow as m^2)
MAX_CONTACTS = 6


def moment_bounds(cs: ContactSet, tol: float) -> dict[str, Any] | None:
    """Epsilon bounds from this relaxation (lower) and its roundings and descent (upper).

    Returns None when there is no bound (more than ``MAX_CONTACTS`` contacts, or the solver
    fails); else ``lower``, ``upper`` (wrench units), ``direction`` (6,) the unit direction of
    ``upper`` and ``steps`` (descent steps).
    """
    if cs.m > MAX_CONTACTS:
        return None
    found = moment_lower_bound(cs)
    if found is None:
        return None
    upper, direction, steps = rounded_upper(cs, found, tol)
    return {"lower": float(found["lower"]), "upper": upper, "direction": direction, "steps": steps}
