"""Helpers shared by the hull checks (``l1_hull``, ``linf_hull``): qhull facets, distances.

Not a check itself (the leading underscore keeps it out of the registry).

The signed epsilon of a convex polytope ``P`` given by points is

- ``min_f (-b_f)`` over the facet planes ``a_f . x + b_f = 0`` (``|a_f| = 1``, outward) when the
  origin lies strictly inside (the radius of the largest origin-centred ball in ``P``);
- ``-dist(0, P)`` otherwise, with the distance computed exactly: the most violated facet plane
  when the foot of the perpendicular on it lies in its facet (:func:`facet_distance`; the plane
  distance alone is only a lower bound), else the minimum-norm point of ``P`` (a small SOCP,
  :func:`distance_to_hull`).
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import ConvexHull, QhullError

from graspbench.contacts import ContactSet
from graspbench.exceptions import SolverError
from graspbench.methods._common import check_int
from graspbench.wrench import (
    RANK_TOL,
    grasp_rank,
    local_cone_points,
    matrix_rank,
    stacked_primitive_wrenches,
)

FloatArray = NDArray[np.float64]

#: qhull options: triangulated output ("Qt", which scipy always adds) and exact pre-merges
#: ("Qx", scipy's and qhull's default for 5-D and up). Joggling ("QJ") perturbs the facets that
#: the epsilon is read from, so it is only the checked fallback after a topology error.
QHULL_OPTIONS = "Qt Qx"

#: qhull options of the fallback after a topology error under QHULL_OPTIONS (joggled input);
#: the joggled facets are then checked against the original points (:func:`convex_hull`)
QHULL_FALLBACK = "QJ"
#: largest change [fraction of the largest point norm] of a facet offset between the joggled
#: hull and the original points at which the fallback's hull is accepted
JOGGLE_TOL = 1e-8

#: The origin is taken as strictly inside only when its distance from every facet plane exceeds
#: this fraction of the largest point norm (facets through the origin read +-1e-16, not 0).
INSIDE_TOL = 1e-10

# qhull error codes that mean "the points do not span a full-dimensional hull"
_FLAT_CODES = ("QH6154", "QH6214", "QH6235", "QH6013")


def check_edges(options: dict[str, Any]) -> None:
    """Option check shared by the polyhedral checks: ``edges`` an integer >= 3."""
    check_int(options, "edges", 3)


def _cross(a: FloatArray, b: FloatArray) -> FloatArray:
    """``np.cross`` over the last axis, with broadcasting, without its per-call overhead."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], axis=-1)


@functools.lru_cache(maxsize=64)
def unit_ring(edges: int) -> FloatArray:
    """(k, 4) generators ``(1, cos th_j, sin th_j, 0)`` of the unit-friction ring (read-only)."""
    ring = local_cone_points(1.0, 0.0, edges, False)
    ring.setflags(write=False)
    return ring


def _uniform_point_contacts(cs: ContactSet) -> bool:
    """True for point contacts that all have friction: the vectorised fast paths apply."""
    return cs.model == "point" and bool(np.all(cs.friction > 0.0))


def primitive_points(cs: ContactSet, edges: int) -> FloatArray:
    """All primitive wrenches (N, 6), rows as :func:`graspbench.wrench.stacked_primitive_wrenches`.

    Point contacts with friction are computed in one vectorised pass (the hot path of the
    checks); any other contact set goes through ``stacked_primitive_wrenches`` itself.
    """
    if not _uniform_point_contacts(cs):
        return stacked_primitive_wrenches(cs, edges)[0]
    ring = unit_ring(edges)  # (k, 4): (1, cos th, sin th, 0)
    frames = cs.frames  # (m, 3, 3): columns t1, t2, n
    mu = cs.friction[:, None, None]
    forces = frames[:, None, :, 2] + mu * (
        ring[None, :, 1:2] * frames[:, None, :, 0] + ring[None, :, 2:3] * frames[:, None, :, 1]
    )  # (m, k, 3)
    torques = cs.torque_scale * _cross(cs.lever_arms[:, None, :], forces)
    return np.concatenate([forces, torques], axis=2).reshape(-1, 6)


def wrench_rank(cs: ContactSet) -> int:
    """Rank of the grasp matrix G, equal to :func:`graspbench.wrench.grasp_rank`.

    For point contacts with friction G's columns are the frame axes and their torques, built in
    one pass (the same columns up to order, so the same singular values); otherwise
    ``grasp_rank`` itself.
    """
    if not _uniform_point_contacts(cs):
        return grasp_rank(cs)
    axes = np.swapaxes(cs.frames, 1, 2)  # (m, 3 axes, 3)
    torques = cs.torque_scale * _cross(cs.lever_arms[:, None, :], axes)
    g = np.concatenate([axes, torques], axis=2).reshape(-1, 6)
    return matrix_rank(g, RANK_TOL)


def affine_rank(points: FloatArray) -> int:
    """Dimension of the affine hull of ``points`` (N, d); 0 for a single point."""
    if points.shape[0] < 2:
        return 0
    return matrix_rank(points[1:] - points[0])


def convex_hull(points: FloatArray) -> ConvexHull | None:
    """The qhull hull of ``points`` (N, d), or None when qhull finds them flat.

    Its ``equations`` (F, d + 1) are rows ``[a_f, b_f]``, ``a_f`` the outward unit normal and
    ``a_f . x + b_f <= 0`` inside; ``simplices`` (F, d) the vertices of each (triangulated) facet.

    On any other qhull error under ``QHULL_OPTIONS`` the hull is built again joggled and checked
    (:func:`_joggled_hull`); the returned hull then has an attribute ``fallback``.

    Raises
    ------
    SolverError
        When the fallback fails too (the first QhullError is the ``__cause__``).
    """
    try:
        return ConvexHull(points, qhull_options=QHULL_OPTIONS)
    except QhullError as error:
        text = str(error)
        if any(code in text for code in _FLAT_CODES) or "flat" in text:
            return None
        first = text.splitlines()[0] if text else type(error).__name__
        return _joggled_hull(points, first, error)


def _joggled_hull(points: FloatArray, first: str, error: QhullError) -> ConvexHull:
    """The fallback after a qhull topology error under ``Qt Qx``: a joggled hull, checked.

    qhull's exact pre-merges can end in a topology error ("QH6271 ... dupridge") on point sets
    with many coplanar facets (axis-aligned soft contacts, for instance). Joggling ("QJ") always
    builds a hull, of slightly perturbed points; its facet normals are kept and each facet's
    offset is recomputed from the ORIGINAL points (``b_f = max_j a_f . p_j``), so every facet
    plane is an exact supporting plane of the original hull. The joggled hull is accepted only
    if no offset moved by more than :data:`JOGGLE_TOL` times the largest point norm (then its
    epsilon is that of the original points to that accuracy); otherwise :class:`SolverError`.
    ``hull.fallback`` records what happened (``None`` on the first, unjoggled path).
    """
    try:
        hull = ConvexHull(points, qhull_options=QHULL_FALLBACK)
    except QhullError as second:
        raise SolverError(
            f"qhull failed on {points.shape[0]} points in {points.shape[1]}-D: {first};"
            f" joggled ({QHULL_FALLBACK}) as well: {str(second).splitlines()[0]}"
        ) from error
    eq = hull.equations
    offsets = np.max(points @ eq[:, :-1].T, axis=0)  # exact support values of the points
    moved = float(np.max(np.abs(offsets + eq[:, -1])))
    scale = max(1.0, float(np.max(np.linalg.norm(points, axis=1))))
    if moved > JOGGLE_TOL * scale:
        raise SolverError(
            f"qhull failed on {points.shape[0]} points in {points.shape[1]}-D: {first}; the"
            f" joggled ({QHULL_FALLBACK}) hull's facets are {moved:.3g} off the points"
        ) from error
    eq[:, -1] = -offsets
    hull.fallback = {"qhull_error": first, "options": QHULL_FALLBACK, "offset_change": moved}
    return hull


def facet_distance(points: FloatArray, hull: ConvexHull) -> float | None:
    """Exact distance from an outside origin to the hull when a facet attains it, else None.

    Every facet plane bounds the hull, so ``dist >= max_f b_f``. If the foot ``-b_f a_f`` of
    the perpendicular from the origin on a facet plane with the largest ``b_f`` lies in that
    (simplicial) facet, it is a point of the hull at distance ``b_f``: the distance is exactly
    ``b_f``. Otherwise (the nearest point is on a lower-dimensional face) None is returned and
    the caller solves :func:`distance_to_hull`.
    """
    eq = hull.equations
    b = eq[:, -1]
    b_max = float(np.max(b))
    scale = max(1.0, float(np.max(np.abs(points))))
    for f in np.flatnonzero(b >= b_max - 1e-12 * scale):
        foot = -b[f] * eq[f, :-1]
        verts = points[hull.simplices[f]]  # (d, d) vertices of the facet
        system = np.vstack([verts.T, np.ones((1, verts.shape[0]))])
        target = np.append(foot, 1.0)
        weights = np.linalg.lstsq(system, target, rcond=None)[0]
        if np.min(weights) >= -1e-12 and np.max(np.abs(system @ weights - target)) <= 1e-12 * scale:
            return max(b_max, 0.0)
    return None


def inside_epsilon(hull: ConvexHull) -> float:
    """``min_f (-b_f)``: the distance from the origin to the nearest facet plane (signed)."""
    return float(-np.max(hull.equations[:, -1]))


def inside_tolerance(points: FloatArray) -> float:
    """Absolute tolerance [wrench units] of the strict-inside test for these points."""
    return INSIDE_TOL * max(1.0, float(np.max(np.linalg.norm(points, axis=1))))


def distance_to_hull(points: FloatArray) -> tuple[float, FloatArray]:
    """Distance from the origin to ``conv(points)`` and the convex weights of the nearest point.

    The weights come from :func:`min_norm_weights` (tolerances 1e-10); the reported distance
    ``|P^T lam|`` is attained by a point of the hull (never below the exact distance, above it by
    at most the solver tolerance, about 1e-9).

    Parameters
    ----------
    points : (N, d) the points.

    Returns
    -------
    distance : float, in the units of the points.
    weights : (N,) convex weights of the nearest point.

    Raises
    ------
    SolverError
        If Clarabel does not solve the problem.
    """
    from graspbench.methods._clarabel import settings

    if points.shape[0] == 1:
        return float(np.linalg.norm(points[0])), np.ones(1)
    lam = min_norm_weights(points, settings(1e-10, 1e-10, 1e-10), "distance to the hull")
    return float(np.linalg.norm(points.T @ lam)), lam


def min_norm_weights(points: FloatArray, settings: Any, what: str) -> FloatArray:
    """Convex weights ``lam`` of the point of ``conv(points)`` nearest the origin.

    Solves the second-order cone program ``min s  s.t.  |P^T lam| <= s, sum lam = 1, lam >= 0``
    with Clarabel (the norm itself, not its square, so small distances keep their accuracy) and
    returns the weights clipped to be non-negative and renormalised, so that ``P^T lam`` lies in
    the hull.

    Parameters
    ----------
    points : (N, d) the points.
    settings : Clarabel settings (:func:`graspbench.methods._clarabel.settings`).
    what : names the caller's problem in the error message.

    Raises
    ------
    SolverError
        If Clarabel raises or does not solve the problem.
    """
    import clarabel  # local: l1_hull registers without Clarabel; only this branch needs it

    from graspbench.methods._clarabel import Csc, solve

    n_pts, dim = points.shape
    nv = n_pts + 1  # x = [lam, s]
    q = [0.0] * n_pts + [1.0]
    # rows of b - A x: sum lam = 1 (zero cone), lam >= 0 (N), (s, P^T lam) in SOC (1 + d);
    # A written column by column in CSC form as lists (scipy's matrices cost more than the
    # solve): column j of lam has 1 at row 0, -1 at row 1 + j, -P[j] at rows 2 + N ...
    per = 2 + dim
    rows = np.empty((n_pts, per), dtype=np.int64)
    rows[:, 0] = 0
    rows[:, 1] = 1 + np.arange(n_pts)
    rows[:, 2:] = 2 + n_pts + np.arange(dim)
    vals = np.empty((n_pts, per))
    vals[:, 0] = 1.0
    vals[:, 1] = -1.0
    vals[:, 2:] = -points
    n_rows = 2 + n_pts + dim
    a = Csc(
        vals.ravel().tolist() + [-1.0],  # the last column: s at the cone's first row
        rows.ravel().tolist() + [1 + n_pts],
        list(range(0, per * n_pts + 1, per)) + [per * n_pts + 1],
        (n_rows, nv),
    )
    b = [1.0] + [0.0] * (n_rows - 1)
    cones = [
        clarabel.ZeroConeT(1),
        clarabel.NonnegativeConeT(n_pts),
        clarabel.SecondOrderConeT(1 + dim),
    ]
    try:
        sol = solve(Csc.zeros(nv), q, a, b, cones, settings)
    except Exception as error:  # pragma: no cover - Clarabel raising is unexpected
        raise SolverError(f"{what}: Clarabel failed on {n_pts} points: {error}") from error
    if sol.status not in (clarabel.SolverStatus.Solved, clarabel.SolverStatus.AlmostSolved):
        raise SolverError(f"{what} of {n_pts} points: Clarabel {sol.status}")
    lam = np.maximum(np.asarray(sol.x[:n_pts], dtype=float), 0.0)
    total = float(lam.sum())
    return lam / total if total > 0 else np.full(n_pts, 1.0 / n_pts)


__all__ = [
    "INSIDE_TOL",
    "QHULL_OPTIONS",
    "affine_rank",
    "check_edges",
    "primitive_points",
    "unit_ring",
    "wrench_rank",
    "convex_hull",
    "distance_to_hull",
    "facet_distance",
    "min_norm_weights",
    "inside_epsilon",
    "inside_tolerance",
]
