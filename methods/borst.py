"""Exact-cone epsilon (L1 and L-inf) by incremental expansion with analytic support functions.

Borst, Fischer & Hirzinger, *A fast and robust grasp planner for arbitrary 3D objects*, ICRA 1999:
instead of building the whole grasp wrench space W, grow an inner polytope of wrenches that lie in
W by repeatedly asking for the wrench that reaches furthest in the direction of the current
weakest facet (the facet nearest the origin), and stop when that facet can no longer be pushed
out. Here the support queries are answered analytically (``DESIGN.md``): for a unit direction u,

- contact i: ``h_i(u) = max u . w`` over its exact wrench set at unit normal force
  (:func:`graspbench.wrench.contact_support`), attained at the wrench of
  :func:`contact_support_wrenches` (point contact: force ``n + mu v_t / |v_t|``);
- L1 set ``conv(U_i W_i)``: ``h(u) = max_i h_i(u)``, support point that of the best contact;
- L-inf set ``sum_i conv({0} U W_i)``: ``h(u) = sum_i max(0, h_i(u))``, support point the sum of
  the support points of the contacts with ``h_i > 0``,

so epsilon is computed for the EXACT quadratic cones, with no discretisation. Option ``edges``
(int) answers the same queries over the inscribed polyhedral cones instead (then the L-inf
epsilon is the exact epsilon of the Minkowski-sum hull of ``linf_hull``, without building it).

Bounds. Every support point lies in W, so the inner polytope Q = conv(support points) is inside
W and its smallest facet distance is a LOWER bound of epsilon (while the origin is inside Q);
every queried direction gives an UPPER bound ``h(u) >= min_|u|=1 h = epsilon``. For the L1 norm
with exact cones curved certificates come first (:mod:`graspbench.methods._borst_sdp`): a
semidefinite relaxation of ``1 / epsilon^2 = max |u|^2`` over the polar of W gives a lower bound
without any polytope (first without the products of the contacts' cones; then with them over
the symmetry domain of the best direction when rigid motions map the grasp to itself, over
the Voronoi cells of that direction's near-copies when the grasp is nearly symmetric, and over
all directions: ``extras["symmetries"]`` the group's order, ``extras["cells"]`` the cells
solved), and its rounding followed by a projective descent an upper bound. When they meet
within ``tol`` no expansion round is run (``extras["rounds"] == 0``; ``extras["sdp_lower"]``
the relaxations' best bound). Otherwise the expansion runs for ``CREEP_COST`` times the
cone-product relaxation's own CPU time, and at least ``CREEP_ROUNDS`` rounds (a piece costs
about one such relaxation; most grasps close in that time); a grasp still open then is
creeping, and a branch and bound over pieces of directions
(:mod:`graspbench.methods._borst_branch`: each piece a polyhedral cone, its relaxation with the
products of its cuts) raises the lower bound, its pieces' moments giving more upper-bound
directions (``extras["branch_relaxations"]`` the pieces
solved); the expansion goes on from there if they still do not meet.
Why the expansion alone is slow on symmetric grasps: an inner polytope needs facets at angular
spacing ~ sqrt(tol) along every direction family that comes near the minimum, and the README's
tripod has such a family (its cones' terms of h are invariant under a one-parameter rotation of
the directions, which only the normal-force terms break; at mu -> inf a circle of minimisers),
as have two antipodal soft fingers (rotation about their axis); the relaxation over the whole
polar averages such minimisers (and the tripod's twelve symmetric copies of its minimiser),
and the symmetry domain's walls or the pieces' cuts separate them.
The expansion stops when ``upper - lower <= tol * upper``
(option ``tol``), or after ``max_iter`` rounds or once ``max_time`` seconds have passed (status
``inaccurate``: the bounds reached are valid, and the verdict stands when their sign is certain;
``extras["timeout"]`` says the clock stopped it; a relaxation already started is not cut short).
Out of time before the sign is certain (the origin neither inside the inner polytope nor cut
off by a negative support value) there is no verdict: status ``timeout``, margin nan.
The margin is the lower bound, in wrench units (N; torques scaled by gamma).

Signed outside. When some query gives ``h(u) <= 0`` the origin is not interior to W; then the
method computes ``-dist(0, W)`` (which equals ``min_|u|=1 h(u)``, now <= 0) by a
Gilbert-Johnson-Keerthi style iteration on the same support oracle: the nearest point x of the
inner polytope gives ``-|x| <= -dist`` (the margin, a lower bound again), the queried ``h(u)`` the
upper bound. The grasp is force closure iff rank G = 6 and the margin > 0; a rank-deficient
grasp (flat W) goes straight to the distance iteration, so its margin is <= 0.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.spatial import ConvexHull, QhullError

from graspbench.contacts import ContactSet
from graspbench.methods import MethodSpec
from graspbench.methods._borst_branch import branch_bounds
from graspbench.methods._borst_sdp import curved_bounds
from graspbench.methods._clarabel import settings as clarabel_settings
from graspbench.methods._common import check_choice, check_float, check_int, decided
from graspbench.methods._hull import min_norm_weights
from graspbench.quality import (
    DEGENERATE,
    INACCURATE,
    OPTIMAL,
    RANK_DEFICIENT,
    TIMEOUT,
    Quality,
)
from graspbench.wrench import grasp_rank, primitive_wrenches

FloatArray = NDArray[np.float64]

NORMS = ("l1", "linf")
#: nearest facets expanded per round (measured: one per round is fastest, as fewer support
#: points are needed and the hull update is incremental)
BATCH = 1
#: qhull options of the fallback rebuild of the inner hull (joggled input does not fail on the
#: many coplanar support points of polyhedral cones)
QHULL_FALLBACK = "QJ"
#: distance [wrench units] below which the origin counts as touching the inner polytope
CONTAINS_TOL = 1e-9
#: absolute gap [wrench units] at which both phases stop (the nearest-point SOCP's accuracy)
ABS_TOL = 1e-8
#: the expansion's CPU time before the branch and bound, in units of the CPU time the
#: cone-product relaxation took (so the switch depends neither on the machine's speed nor on
#: its load): a piece
#: costs about one such relaxation, 15-20 ms at 3 contacts, 0.3-0.6 s at 7-8, where an
#: expansion round costs 5-20 ms; fc_compare's three slowest grasps (7-8 contacts) close by
#: expansion in 43-80 rounds, 0.8-1.6 s, and took 17-31 s after 40 rounds and 48-64 pieces
CREEP_COST = 4.0
#: but at least this many rounds (the budget before this work): symmetric grasps that no domain
#: closes (planar 4-6 finger polygons, six fingers on the axes) need 46-64 pieces, and at 3-6
#: contacts 4 relaxations' worth of rounds (about 26) left the octahedral grasp at mu 0.6 to 46
#: pieces (1.9 s) that 40 rounds close (0.15 s)
CREEP_ROUNDS = 40


def contact_support_wrenches(
    cs: ContactSet, directions: ArrayLike
) -> tuple[FloatArray, FloatArray]:
    """Support values and maximising wrenches of each contact's exact wrench set.

    For ``u = (u_f, u_t)`` and ``v_i = u_f + gamma (u_t x r_i)`` (``r_i = p_i - c``), the force
    ``f = n + f_t`` (unit normal force) maximising ``u . w_i`` has ``f_t = mu^2 v_t / q`` and,
    for a soft finger, torsion ``tau = gamma mu_t^2 (u_t . n) / q``, with
    ``q = sqrt(mu^2 |v_t|^2 + (gamma mu_t u_t . n)^2)``; for a point contact this is
    ``f = n + mu v_t / |v_t|``. (When q = 0 every admissible force is optimal: f = n.)

    Parameters
    ----------
    cs : the contacts.
    directions : (d, 6) directions (need not be unit).

    Returns
    -------
    h : (d, m) support values ``h_i(u)`` (as :func:`graspbench.wrench.contact_support`).
    w : (d, m, 6) the maximising wrenches ``[f; gamma (r x f + tau n)]``.
    """
    return _support_wrenches(_SupportRows(cs), np.atleast_2d(np.asarray(directions, dtype=float)))


class _SupportRows:
    """A contact set's wrench rows, so that each support query is two small matrix products.

    ``rows`` (m, 3, 6): the wrenches ``[a; gamma (r_i x a)]`` of the unit forces along
    ``t1, t2, n`` of contact i, so ``rows_i u = (v . t1, v . t2, v . n)`` and the wrench of a
    local force f is ``rows_i^T f``; ``torsion`` (m, 6): ``[0; gamma n_i]``, the wrench of a unit
    torsion, so ``torsion_i . u = gamma (u_t . n_i)``.
    """

    def __init__(self, cs: ContactSet) -> None:
        g = cs.torque_scale
        axes = np.swapaxes(cs.frames, 1, 2)  # (m, 3 axes t1 t2 n, 3)
        self.rows = np.concatenate([axes, g * np.cross(cs.lever_arms[:, None, :], axes)], axis=2)
        self.torsion = np.concatenate([np.zeros((cs.m, 3)), g * axes[:, 2]], axis=1)
        self.mu = np.asarray(cs.friction, dtype=float)[None, :]
        tf = cs.torsional_friction
        self.mut = np.zeros_like(self.mu) if tf is None else np.asarray(tf, dtype=float)[None, :]


def _support_wrenches(rows: _SupportRows, u: FloatArray) -> tuple[FloatArray, FloatArray]:
    """(d, m) support values and (d, m, 6) support wrenches at (d, 6) directions u."""
    a = np.einsum("mkj,dj->dmk", rows.rows, u)  # (d, m, 3): v . t1, v . t2, v . n
    tw = u @ rows.torsion.T  # (d, m): gamma (u_t . n)
    mu, mut = rows.mu, rows.mut
    # the tangential force in frame coordinates, so that it stays exactly in the tangent plane
    # even when v_t is rounding noise (v parallel to n: every force is optimal then)
    q = np.sqrt(mu**2 * (a[:, :, 0] ** 2 + a[:, :, 1] ** 2) + (mut * tw) ** 2)
    safe = np.where(q > 0.0, q, 1.0)
    c = np.where(q > 0.0, mu**2 / safe, 0.0)
    tau = np.where(q > 0.0, mut**2 * tw / safe, 0.0)
    local = np.stack([c * a[:, :, 0], c * a[:, :, 1], np.ones_like(c)], axis=2)
    w = np.einsum("dmk,mkj->dmj", local, rows.rows) + tau[:, :, None] * rows.torsion[None]
    return a[:, :, 2] + q, w


class SupportOracle:
    """Support function ``h(u)`` and a support point ``s(u)`` of the L1 or L-inf wrench space.

    Parameters
    ----------
    cs : the contacts.
    norm : ``"l1"`` or ``"linf"``.
    edges : None for the exact cones, or k for the inscribed polyhedral cones.
    """

    def __init__(self, cs: ContactSet, norm: str, edges: int | None) -> None:
        self.cs = cs
        self.norm = norm
        self.edges = edges
        self._prims = None if edges is None else primitive_wrenches(cs, edges)
        self._rows = _SupportRows(cs)
        self.queries = 0

    def contact_queries(self, u: FloatArray) -> tuple[FloatArray, FloatArray]:
        """(d, m) contact support values and (d, m, 6) their support wrenches."""
        if self._prims is None:
            return _support_wrenches(self._rows, u)
        hs, ws = [], []
        for prim in self._prims:
            vals = u @ prim.T
            best = np.argmax(vals, axis=1)
            hs.append(vals[np.arange(len(u)), best])
            ws.append(prim[best])
        return np.stack(hs, axis=1), np.stack(ws, axis=1)

    def __call__(self, directions: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """Support values (d,) and support points (d, 6) of the set for (d, 6) directions."""
        u = np.atleast_2d(np.asarray(directions, dtype=float))
        self.queries += len(u)
        h, w = self.contact_queries(u)
        if self.norm == "l1":
            best = np.argmax(h, axis=1)
            idx = np.arange(len(u))
            return h[idx, best], w[idx, best]
        active = h > 0.0
        return np.sum(np.where(active, h, 0.0), axis=1), np.einsum("dm,dmk->dk", active, w)


#: Clarabel settings of the nearest-point SOCP
_SETTINGS = clarabel_settings(1e-11, 1e-10, 1e-11, presolve=False)

#: the first support queries: the 12 signed wrench axes
_DIRECTIONS = np.vstack([np.eye(6), -np.eye(6)])


def nearest_point(points: FloatArray) -> tuple[float, FloatArray, FloatArray]:
    """Point of ``conv(points)`` nearest the origin, by an SOCP (Clarabel).

    ``min t  s.t.  |points^T lambda| <= t,  lambda >= 0,  sum lambda = 1`` (the norm itself,
    not its square, so that small distances keep their accuracy), by
    :func:`graspbench.methods._hull.min_norm_weights` with tolerances 1e-11 (feasibility,
    absolute gap) and 1e-10 (relative gap).

    Parameters
    ----------
    points : (N, 6).

    Returns
    -------
    dist : |x| [wrench units].
    x : (6,) the nearest point (recomputed as ``points^T lambda`` from clipped, normalised
        weights, so it lies in the hull).
    lam : (N,) its convex weights.
    """
    lam = min_norm_weights(points, _SETTINGS, "borst: nearest-point SOCP")
    x = points.T @ lam
    return float(np.linalg.norm(x)), x, lam


def _distance_phase(
    oracle: SupportOracle,
    points: FloatArray,
    upper: float,
    tol: float,
    max_iter: int,
    certify_only: bool = False,
    deadline: float = float("inf"),
) -> tuple[float, float, int, bool, FloatArray]:
    """GJK-style bounds on ``-dist(0, W)``.

    Returns (lower, upper, rounds, converged, points): ``lower = -|x|`` with x the nearest point
    of the inner polytope, ``upper`` the least support value queried; ``points`` the support
    points kept (those that carry x, and the last one). Stops at a gap of
    ``tol * |x| + ABS_TOL``, or (``certify_only``) as soon as ``upper < 0`` proves the origin
    outside, or unconverged after the round in which ``time.perf_counter()`` passed ``deadline``.
    """
    lower = float("-inf")
    for it in range(1, max_iter + 1):
        if it > 1 and time.perf_counter() > deadline:
            return lower, upper, it - 1, False, points
        dist, x, lam = nearest_point(points)
        lower = -dist
        if dist <= CONTAINS_TOL:
            return lower, max(upper, lower), it, True, points
        h, s = oracle(-x / dist)
        upper = min(upper, float(h[0]))
        if upper - lower <= tol * dist + ABS_TOL or (certify_only and upper < 0.0):
            return lower, upper, it, True, points
        keep = lam > 1e-12  # GJK: drop the points that do not carry the nearest point
        points = np.vstack([points[keep], s])
    return lower, upper, max_iter, False, points


_MAX_INDEX = 1 << 12  # vertex indices are packed 12 bits each into one int64 ridge key


def _single_ridges(facets: NDArray[np.int64]) -> NDArray[np.int64]:
    """(k, d-1) sorted ridges that occur in exactly one of the (F, d) simplicial facets."""
    d = facets.shape[1]
    ridges = np.sort(np.concatenate([np.delete(facets, j, axis=1) for j in range(d)]), axis=1)
    weights = _MAX_INDEX ** np.arange(d - 1, dtype=np.int64)
    keys, counts = np.unique(ridges @ weights, return_counts=True)
    single = keys[counts == 1]
    return (single[:, None] // weights[None, :]) % _MAX_INDEX


def _hyperplane_normals(diffs: FloatArray) -> tuple[FloatArray, float]:
    """(k, 6) normals of the hyperplanes spanned by (k, 5, 6) edge vectors, and a scale.

    Each normal is the last column of the complete QR factor of the edges (one Householder
    factorisation, 2.5x cheaper than the six 5 x 5 minors of the generalised cross product),
    scaled to that cross product's length, ``|prod diag R|`` (the 5-volume the edges span), so
    that a nearly flat facet has a short normal. The scale is the largest product of the edge
    lengths (the normal's length for orthogonal edges). The sign is arbitrary.
    """
    q, r = np.linalg.qr(np.swapaxes(diffs, 1, 2), mode="complete")  # (k, 6, 6), (k, 6, 5)
    spanned = np.abs(np.prod(np.diagonal(r[:, :5, :5], axis1=1, axis2=2), axis=1))
    normals = q[:, :, -1] * spanned[:, None]
    volume = float(np.prod(np.linalg.norm(diffs, axis=2), axis=1).max())
    return normals, volume


class _InnerHull:
    """The inner polytope's hull: qhull once, then an incremental beneath-beyond update in numpy.

    The start is a qhull hull (its simplicial facets). Each new point p removes the facets it
    sees (``a . p > b``) and joins p to their horizon ridges (the ridges of exactly one visible
    facet); the new normals come from an SVD of the ridge vertices minus p, oriented away from
    an interior point. scipy's own incremental mode is not used: on some point sequences qhull
    hits a topology error there that terminates the whole process. Whenever an update is
    numerically doubtful (a nearly flat new facet, or a check afterwards finds a ridge not shared
    by exactly two facets or a vertex beyond a facet) the hull is rebuilt by qhull from all
    points (joggled, "QJ", if plain qhull refuses).
    """

    def __init__(self, points: FloatArray) -> None:
        self.points = np.asarray(points, dtype=float)
        self.rebuilds = 0
        self._qhull()

    def _qhull(self) -> None:
        try:
            hull = ConvexHull(self.points)
        except QhullError:
            hull = ConvexHull(self.points, qhull_options=QHULL_FALLBACK)  # may raise: caller
        self.fresh = True
        self.facets = np.asarray(hull.simplices, dtype=np.int64)
        eq = np.asarray(hull.equations)
        self.normals = eq[:, :-1].copy()
        self.offsets = -eq[:, -1].copy()
        self.center = self.points[np.unique(self.facets)].mean(axis=0)
        hull.close()

    @property
    def equations(self) -> FloatArray:
        """(F, 7) facets ``a . x + c <= 0`` with unit outward normals a (qhull's layout)."""
        return np.hstack([self.normals, -self.offsets[:, None]])

    def _add_one(self, p: FloatArray) -> bool:
        scale = max(1.0, float(np.abs(p).max()))
        visible = self.normals @ p - self.offsets > 1e-12 * scale
        if not visible.any():
            return True  # not beyond any facet (already inside): nothing to do
        horizon = _single_ridges(self.facets[visible])
        self.fresh = False
        index = len(self.points)
        self.points = np.vstack([self.points, p])
        normals, volume = _hyperplane_normals(self.points[horizon] - p)
        lengths = np.linalg.norm(normals, axis=1)
        if not np.all(lengths > 1e-13 * volume):
            return False  # a nearly flat new facet: let qhull decide
        normals /= lengths[:, None]
        offsets = normals @ p
        flip = normals @ self.center > offsets
        normals[flip] *= -1.0
        offsets[flip] *= -1.0
        keep = ~visible
        self.facets = np.vstack(
            [self.facets[keep], np.hstack([horizon, np.full((len(horizon), 1), index)])]
        )
        self.normals = np.vstack([self.normals[keep], normals])
        self.offsets = np.concatenate([self.offsets[keep], offsets])
        return True

    def consistent(self) -> bool:
        """Every ridge in exactly two facets and no point beyond any facet (a valid hull).

        A hull just built by qhull is trusted as it is.
        """
        if self.fresh:
            return True
        if _single_ridges(self.facets).size:
            return False
        reach = self.points @ self.normals.T - self.offsets
        return bool(reach.max() <= 1e-9 * max(1.0, float(np.abs(self.points).max())))

    def rebuild(self) -> None:
        """Rebuild the hull by qhull from all points."""
        self.rebuilds += 1
        self._qhull()

    def add(self, new: FloatArray) -> None:
        """Add (k, 6) points (those beyond the current hull change it)."""
        pts = np.atleast_2d(new)
        if len(self.points) + len(pts) >= _MAX_INDEX or not all(self._add_one(p) for p in pts):
            self.points = np.unique(np.vstack([self.points, pts]), axis=0)
            self.rebuild()

    def close(self) -> None:
        """Nothing to release (qhull is closed after each build)."""


def _expand(
    oracle: SupportOracle,
    pts: FloatArray,
    upper: float,
    tol: float,
    max_iter: int,
    deadline: float = float("inf"),
    floor: float = float("-inf"),
    cpu_deadline: float = float("inf"),
    min_rounds: int = 0,
) -> dict[str, Any]:
    """Borst et al.'s expansion of the inner hull of ``pts`` towards its nearest facets.

    ``floor`` is a lower bound of epsilon known already (the curved certificate's): the lower
    bound is the larger of it and the nearest facet's offset. Stops unconverged, with
    ``timeout`` set, after the round in which ``time.perf_counter()`` passed ``deadline`` (the
    bounds reached so far stay valid), or with ``creep`` set after the round in which
    ``time.process_time()`` passed ``cpu_deadline`` once ``min_rounds`` rounds are done.
    """
    out: dict[str, Any] = {"converged": False, "rounds": 0}
    try:
        hull = _InnerHull(pts)
    except (QhullError, ValueError) as error:
        out.update(lower=float("-inf"), upper=upper, points=pts, qhull=str(error).splitlines()[0])
        return out
    lower = float("-inf")
    try:
        while out["rounds"] < max_iter:
            eq = hull.equations
            offsets = -eq[:, -1]
            order = np.argsort(offsets)[:BATCH] if BATCH > 1 else np.array([np.argmin(offsets)])
            lower = float(offsets[order[0]])
            if floor > 0.0 and upper - floor <= tol * upper + ABS_TOL:
                out["converged"] = True  # the curved certificate closes the gap
                break
            if lower > 0.0 and upper - lower <= tol * upper + ABS_TOL:
                if not hull.consistent():  # certify the facets before trusting the bound
                    hull.rebuild()
                    continue
                out["converged"] = True
                break
            if time.perf_counter() > deadline:
                out["timeout"] = True
                break
            if out["rounds"] >= min_rounds and time.process_time() > cpu_deadline:
                out["creep"] = True
                break
            out["rounds"] += 1
            h, s = oracle(eq[order, :-1])
            upper = min(upper, float(h.min()))
            if upper <= 0.0:
                break  # a direction in which W does not pass the origin: not interior
            beyond = h > offsets[order] + 1e-12 * max(1.0, upper)
            if not beyond.any():  # the nearest facets are facets of W: lower == upper
                if not hull.consistent():
                    hull.rebuild()
                    continue
                out["converged"] = max(lower, floor) > 0.0
                break
            hull.add(np.unique(s[beyond], axis=0))
    except QhullError as error:
        out["qhull"] = str(error).splitlines()[0]  # keep the bounds reached so far
    finally:
        pts = hull.points
        hull.close()
    out.update(lower=max(lower, floor), upper=upper, points=pts, rebuilds=hull.rebuilds)
    return out


def borst_epsilon(
    cs: ContactSet,
    norm: str = "l1",
    edges: int | None = None,
    tol: float = 1e-3,
    max_iter: int = 500,
    full_rank: bool = True,
    max_time: float | None = None,
) -> dict[str, Any]:
    """Lower and upper bounds of the signed epsilon of ``cs``'s L1 or L-inf wrench space.

    Parameters
    ----------
    cs : the contacts.
    norm : ``"l1"`` or ``"linf"``.
    edges : None (exact cones) or the number of edges of the inscribed polyhedral cones.
    tol : relative gap ``(upper - lower) / |bound|`` at which to stop (plus an absolute
        ``ABS_TOL``).
    max_iter : the most rounds per phase (an expansion round queries up to ``BATCH``
        directions, a distance round one).
    full_rank : False when rank G < 6 (W is flat: only the distance iteration runs).
    max_time : wall-time budget [s] (None: no limit); checked once per round, so a phase stops
        within one round of it, with ``timeout`` True in the result.

    Returns
    -------
    dict with ``lower``, ``upper`` (signed epsilon bounds, wrench units), ``inside`` (the
    origin was certified interior), ``outside`` (a support value < 0 certified the origin
    outside W), ``converged``, ``timeout``, ``rounds``, ``queries``, ``n_points``.
    """
    deadline = float("inf") if max_time is None else time.perf_counter() + max_time
    oracle = SupportOracle(cs, norm, edges)
    h0, pts = oracle(_DIRECTIONS)
    upper = float(h0.min())
    rounds = 0
    res: dict[str, Any] = {}
    inside = False
    curved = None
    if full_rank and upper > 0.0 and norm == "l1" and edges is None:
        curved = curved_bounds(cs, tol)
    floor = float("-inf")
    branch = None
    if curved is not None:
        h1, s1 = oracle(curved["direction"])
        upper = min(upper, float(h1[0]), curved["upper"])
        pts = np.vstack([pts, s1])
        if curved["lower"] <= upper:  # (a bound above a support value would be solver noise)
            floor = curved["lower"]
        if upper - floor <= tol * upper + ABS_TOL:
            res = {"lower": floor, "upper": upper, "converged": True, "points": pts}
        elif curved["relaxation"] is not None:
            creep_end = time.process_time() + CREEP_COST * curved["relaxation"]["seconds"]
            res = _expand(
                oracle, pts, upper, tol, max_iter, deadline, floor, creep_end, CREEP_ROUNDS
            )
            rounds += res["rounds"]
            creeping = not res["converged"] and not res.get("timeout") and "qhull" not in res
            if creeping and res["upper"] > 0.0:
                upper, pts = min(upper, float(res["upper"])), res["points"]
                target = upper * (1.0 - tol) - ABS_TOL
                branch = branch_bounds(cs, curved["relaxation"], target, deadline)
                hb, sb = oracle(branch["directions"])
                upper = min(upper, float(hb.min()))
                # only the best candidate's support point joins the polytope: a hull started
                # from the many clustered ones was measured over 100x slower per round
                pts = np.vstack([pts, sb[np.argmin(hb)]])
                if floor < branch["lower"] <= upper:
                    floor = branch["lower"]
                res = {}
                if upper - floor <= tol * upper + ABS_TOL:
                    res = {"lower": floor, "upper": upper, "converged": True, "points": pts}
    if full_rank and upper > 0.0 and not res:
        res = _expand(oracle, pts, upper, tol, max_iter, deadline, floor)
        rounds += res["rounds"]
    inside = bool(res) and res["lower"] > 0.0
    timeout = bool(res.get("timeout", False))
    outside = upper <= 0.0
    if not inside:
        # Is the origin in W1 at all? A GJK distance iteration on the L1 set decides
        # (W1 is inside W-inf, and the origin is interior to one iff to the other).
        o1 = oracle if norm == "l1" else SupportOracle(cs, "l1", edges)
        h1, p1 = o1(_DIRECTIONS)
        low1, up1, r1, conv1, p1 = _distance_phase(
            o1, p1, float(h1.min()), tol, max_iter, norm == "linf", deadline
        )
        rounds += r1
        outside = outside or up1 < 0.0
        timeout = timeout or (not conv1 and time.perf_counter() > deadline)
        if norm == "linf":
            oracle.queries += o1.queries
        touching = -low1 <= CONTAINS_TOL
        if touching and full_rank:
            # the origin is (within CONTAINS_TOL) in W1: expand the hull around it
            start = np.vstack([pts, p1])
            res = _expand(
                oracle, start, min(upper, float(res.get("upper", upper))), tol, max_iter, deadline
            )
            rounds += res["rounds"]
            inside = res["lower"] > 0.0
            timeout = timeout or bool(res.get("timeout", False))
        if not inside:
            if norm == "l1":
                res = {"lower": low1, "upper": up1, "converged": conv1 or touching, "points": p1}
            else:  # 0 is in W-inf, so epsilon_inf = 0 when the origin is not interior
                res = {"lower": 0.0, "upper": 0.0, "converged": conv1 or touching, "points": p1}
    return {
        "lower": float(res["lower"]),
        "upper": float(res["upper"]),
        "inside": inside,
        "outside": outside,
        "converged": bool(res["converged"]),
        "timeout": timeout,
        "rounds": rounds,
        "queries": oracle.queries,
        "n_points": len(res["points"]),
        "hull_rebuilds": int(res.get("rebuilds", 0)),
        "sdp_lower": float("nan") if curved is None else float(curved["lower"]),
        "descent_steps": 0 if curved is None else int(curved["steps"]),
        "branch_relaxations": 0 if branch is None else int(branch["relaxations"]),
        "symmetries": 1 if curved is None else int(curved["symmetries"]),
        "cells": 0 if curved is None else int(curved["cells"]),
        **({"qhull": res["qhull"]} if "qhull" in res else {}),
    }


def run(
    cs: ContactSet,
    *,
    norm: str = "l1",
    tol: float = 1e-3,
    max_iter: int = 500,
    edges: int | None = None,
    max_time: float | None = None,
) -> Quality:
    """Epsilon of ``cs`` by Borst et al.'s expansion; see the module docstring."""
    rank = grasp_rank(cs)
    res = borst_epsilon(cs, norm, edges, tol, max_iter, rank == 6, max_time)
    extras = {"rank": rank, **res}
    if rank < 6:
        return Quality(False, min(res["lower"], 0.0), status=RANK_DEFICIENT, extras=extras)
    if res["timeout"] and not (res["inside"] or res["outside"]):
        # out of time before either bound's sign was certain: no verdict
        return Quality(False, float("nan"), status=TIMEOUT, extras=extras)
    status = OPTIMAL if res["converged"] else INACCURATE
    margin = float(res["lower"])
    if not res["inside"] and margin > 0.0:  # pragma: no cover - the distance bound is <= 0
        status, margin = DEGENERATE, 0.0
    fc, margin = decided(margin)
    return Quality(fc, margin, status=status, extras=extras)


def _check(options: dict[str, Any]) -> None:
    check_choice(options, "norm", NORMS)
    check_float(options, "tol", minimum=0.0, strict=True)
    check_int(options, "max_iter", 1)
    check_float(options, "max_time", minimum=0.0, strict=True, allow_none=True)
    if options["edges"] is not None:
        check_int(options, "edges", 3)


SPEC = MethodSpec(
    name="borst",
    family="exact",
    cones="quadratic",
    margin="lower bound of signed epsilon (L1 or L-inf) of the exact-cone wrench space",
    reference="Borst, Fischer & Hirzinger 1999 (ICRA), with analytic support functions",
    run=run,
    options={"norm": "l1", "tol": 1e-3, "max_iter": 500, "edges": None, "max_time": None},
    check_options=_check,
)
