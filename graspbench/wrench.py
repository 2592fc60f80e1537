"""Wrench geometry shared by every check: bases, grasp matrix, cone edges, support functions.

A contact wrench is ``w = [f; gamma (p - c) x f]`` (soft finger: ``+ [0; gamma tau n]``), with
``gamma`` the contact set's torque scale [1/m]. Each contact's force is written in local
coordinates, in this order:

- ``f_n`` (normal, along the inward normal n) always;
- ``f_t1, f_t2`` (tangential, along the frame's t1, t2) when ``mu > 0``;
- ``tau_n`` (torsion about n [N m]) for a soft finger with ``mu_t > 0``.

so a point contact has 3 columns in the grasp matrix G, a soft finger 4, a frictionless point
contact 1 (its normal alone, as ``DESIGN.md`` requires).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from graspbench.contacts import ContactSet
from graspbench.exceptions import OptionError

FloatArray = NDArray[np.float64]

#: Relative singular-value tolerance below which G is taken as rank deficient.
RANK_TOL = 1e-9


def skew(v: ArrayLike) -> FloatArray:
    """(..., 3, 3) cross-product matrices ``[v]x`` with ``[v]x a = v x a``."""
    a = np.asarray(v, dtype=float)
    out = np.zeros((*a.shape[:-1], 3, 3))
    out[..., 0, 1], out[..., 0, 2] = -a[..., 2], a[..., 1]
    out[..., 1, 0], out[..., 1, 2] = a[..., 2], -a[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -a[..., 1], a[..., 0]
    return out


def wrench_map(cs: ContactSet) -> FloatArray:
    """(m, 6, 3) maps from a contact force in the object frame [N] to its wrench.

    ``W_i = [I; gamma [p_i - c]x]``; the torque rows are scaled by gamma [1/m].
    """
    out = np.empty((cs.m, 6, 3))
    out[:, :3, :] = np.eye(3)
    out[:, 3:, :] = cs.torque_scale * skew(cs.lever_arms)
    return out


def has_friction(cs: ContactSet) -> NDArray[np.bool_]:
    """(m,) True where mu > 0."""
    return np.asarray(cs.friction > 0.0)


def has_torsion(cs: ContactSet) -> NDArray[np.bool_]:
    """(m,) True for soft fingers with torsional friction mu_t > 0."""
    if cs.torsional_friction is None:
        return np.zeros(cs.m, dtype=bool)
    return np.asarray(cs.torsional_friction > 0.0)


@dataclass(frozen=True)
class GraspMatrix:
    """Grasp matrix over every contact's wrench basis.

    Attributes
    ----------
    matrix : (6, n) G; ``G @ f`` is the net wrench of the local force coordinates f.
    blocks : one slice per contact into the n columns (first column is f_n).
    friction_columns : per contact, whether columns 1-2 of its block are tangential.
    torsion_columns : per contact, whether its last column is torsion.
    """

    matrix: FloatArray
    blocks: tuple[slice, ...]
    friction_columns: tuple[bool, ...]
    torsion_columns: tuple[bool, ...]

    @property
    def n(self) -> int:
        """Number of force coordinates (columns of G)."""
        return int(self.matrix.shape[1])


def contact_basis(cs: ContactSet, i: int) -> FloatArray:
    """(6, b_i) wrench basis of contact i in local coordinates (f_n, [f_t1, f_t2], [tau_n])."""
    t1, t2, n = cs.frames[i].T
    wmap = cs.torque_scale * skew(cs.lever_arms[i])
    cols = [n]
    if cs.friction[i] > 0:
        cols += [t1, t2]
    forces = np.stack(cols, axis=1)
    basis = np.vstack([forces, wmap @ forces])
    if has_torsion(cs)[i]:
        torsion = np.concatenate([np.zeros(3), cs.torque_scale * n])[:, None]
        basis = np.hstack([basis, torsion])
    return basis


def grasp_matrix(cs: ContactSet) -> GraspMatrix:
    """The grasp matrix G (6, n) of a contact set and the column block of each contact."""
    bases = [contact_basis(cs, i) for i in range(cs.m)]
    blocks: list[slice] = []
    start = 0
    for b in bases:
        blocks.append(slice(start, start + b.shape[1]))
        start += b.shape[1]
    return GraspMatrix(
        matrix=np.hstack(bases),
        blocks=tuple(blocks),
        friction_columns=tuple(bool(x) for x in has_friction(cs)),
        torsion_columns=tuple(bool(x) for x in has_torsion(cs)),
    )


def matrix_rank(matrix: ArrayLike, tol: float = RANK_TOL) -> int:
    """Numerical rank: singular values above ``tol`` times the largest."""
    s = np.linalg.svd(np.asarray(matrix, dtype=float), compute_uv=False)
    if s.size == 0 or s[0] <= 0:
        return 0
    return int(np.sum(s > tol * s[0]))


def grasp_rank(cs: ContactSet, tol: float = RANK_TOL) -> int:
    """Rank of G over every contact's wrench basis; force closure needs 6."""
    return matrix_rank(grasp_matrix(cs).matrix, tol)


def local_cone_points(mu: float, mu_t: float, edges: int, soft: bool) -> FloatArray:
    """(k, 4) inscribed cone generators in local coordinates (f_n, f_t1, f_t2, tau_n).

    Point contact: ``k = edges`` generators ``(1, mu cos th_j, mu sin th_j, 0)``,
    ``th_j = 2 pi j / edges``. Soft finger: the same ring (tau = 0) plus the two poles
    ``(1, 0, 0, +-mu_t)``; every generator lies on the elliptic cone
    ``(|f_t|/mu)^2 + (tau/mu_t)^2 = f_n^2``, so the polyhedral cone is inscribed. Frictionless
    contacts (mu = 0) have the normal alone (and the poles for a soft finger).
    """
    if not isinstance(edges, int | np.integer) or edges < 3:
        raise OptionError(f"edges: {edges!r} must be an integer >= 3")
    pts: list[FloatArray] = []
    if mu > 0:
        th = 2.0 * np.pi * np.arange(edges) / edges
        ring = np.zeros((edges, 4))
        ring[:, 0] = 1.0
        ring[:, 1] = mu * np.cos(th)
        ring[:, 2] = mu * np.sin(th)
        pts.append(ring)
    elif not (soft and mu_t > 0):
        pts.append(np.array([[1.0, 0.0, 0.0, 0.0]]))
    if soft and mu_t > 0:
        pts.append(np.array([[1.0, 0.0, 0.0, mu_t], [1.0, 0.0, 0.0, -mu_t]]))
    return np.vstack(pts)


def primitive_wrenches(cs: ContactSet, edges: int = 8) -> list[FloatArray]:
    """Primitive wrenches of every contact: a list of (k_i, 6) arrays, unit normal force each.

    The generators of contact i's inscribed polyhedral cone (:func:`local_cone_points`) mapped to
    wrenches; their convex hull is the contact's wrench set at unit normal force.
    """
    soft = cs.model == "soft"
    out: list[FloatArray] = []
    for i in range(cs.m):
        mu_t = 0.0 if cs.torsional_friction is None else float(cs.torsional_friction[i])
        local = local_cone_points(float(cs.friction[i]), mu_t, edges, soft)
        t1, t2, n = cs.frames[i].T
        forces = local[:, :1] * n + local[:, 1:2] * t1 + local[:, 2:3] * t2
        torques = cs.torque_scale * (np.cross(cs.lever_arms[i], forces) + local[:, 3:4] * n)
        out.append(np.hstack([forces, torques]))
    return out


def stacked_primitive_wrenches(
    cs: ContactSet, edges: int = 8
) -> tuple[FloatArray, NDArray[np.int_]]:
    """All primitive wrenches (N, 6) and the contact that owns each row (N,)."""
    per = primitive_wrenches(cs, edges)
    owner = np.concatenate([np.full(len(w), i) for i, w in enumerate(per)])
    return np.vstack(per), owner


def contact_support(cs: ContactSet, directions: ArrayLike) -> FloatArray:
    """Support function of each contact's exact (quadratic) wrench set at unit normal force.

    For a direction ``u = (u_f, u_t)`` let ``v_i = u_f + gamma (u_t x (p_i - c))``; then

    ``h_i(u) = v_i . n_i + sqrt(mu_i^2 |v_i - (v_i . n_i) n_i|^2 + (gamma mu_t,i u_t . n_i)^2)``

    (the torsion term only for soft fingers). ``h_i(u) = max u . w`` over contact i's wrenches
    with ``f_n = 1``.

    Parameters
    ----------
    directions : (6,) or (d, 6) directions (need not be unit).

    Returns
    -------
    (m,) or (d, m) values.
    """
    u = np.asarray(directions, dtype=float)
    single = u.ndim == 1
    u2 = np.atleast_2d(u)
    uf, ut = u2[:, :3], u2[:, 3:]
    g = cs.torque_scale
    # v[d, i] = u_f[d] + g * (u_t[d] x r_i)
    v = uf[:, None, :] + g * np.cross(ut[:, None, :], cs.lever_arms[None, :, :])
    vn = np.einsum("dij,ij->di", v, cs.normals)
    # |v_t|^2 from the tangential part itself (|v|^2 - v_n^2 loses ~1e-9 when v_t ~ 0)
    vt = v - vn[:, :, None] * cs.normals[None, :, :]
    vt2 = np.einsum("dij,dij->di", vt, vt)
    quad = (cs.friction[None, :] ** 2) * vt2
    if cs.torsional_friction is not None:
        un = ut @ cs.normals.T
        quad = quad + (g * cs.torsional_friction[None, :] * un) ** 2
    h = vn + np.sqrt(quad)
    return h[0] if single else h


def net_wrench(cs: ContactSet, force: ArrayLike) -> FloatArray:
    """(6,) net wrench ``G f`` of local force coordinates f (n,)."""
    return grasp_matrix(cs).matrix @ np.asarray(force, dtype=float)


__all__ = [
    "RANK_TOL",
    "GraspMatrix",
    "contact_basis",
    "contact_support",
    "grasp_matrix",
    "grasp_rank",
    "has_friction",
    "has_torsion",
    "local_cone_points",
    "matrix_rank",
    "net_wrench",
    "primitive_wrenches",
    "skew",
    "stacked_primitive_wrenches",
    "wrench_map",
]
