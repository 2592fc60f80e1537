"""Ferrari & Canny L1 grasp wrench space: signed epsilon of the convex hull via qhull.

Ferrari & Canny, *Planning optimal grasps*, ICRA 1992: with polyhedral (inscribed) cones of
``edges`` generators per contact, the L1 grasp wrench space (total normal force <= 1) is the
convex hull of all primitive wrenches (:func:`graspbench.wrench.stacked_primitive_wrenches`; soft
fingers add their torsion poles there, frictionless contacts their normal alone). The grasp is
force closure iff the origin lies strictly inside; the quality is the radius epsilon of the
largest origin-centred ball inside the hull. The hull is built by qhull (Barber, Dobkin &
Huhdanpaa, *The Quickhull algorithm for convex hulls*, 1996) through ``scipy.spatial``.

Margin (signed, wrench units of one newton of total normal force):

- origin strictly inside: ``epsilon = min over facets of the distance from the origin to the
  facet plane`` (status ``optimal``);
- otherwise ``-dist(origin, hull)``, the exact distance (0 when the origin is on the boundary):
  the most violated facet plane's distance when the foot of the perpendicular lies in that facet
  (:func:`graspbench.methods._hull.facet_distance`), else a min-norm-point SOCP
  (:func:`graspbench.methods._hull.distance_to_hull`). ``extras["distance_from"]`` says which.

A cheap certificate skips qhull when it can: if every primitive wrench has a positive dot product
with their centroid, the origin is outside and only the distance is computed.

Size guard: a 6-D hull's facet count grows steeply with the number of points (on a 4-contact
grasp: 5,800 facets at 64 points, 195,000 at 256 points and 3 s, and at 1,024 points qhull ends
in a topology error after minutes). Above ``max_points`` (default 1,000) primitive wrenches the
check raises :class:`graspbench.ProblemTooLarge` before qhull; ``borst`` with ``edges=k``
computes the same polytope's epsilon without building the hull.

Rank G < 6 never passes (status ``rank_deficient``, no qhull call). A point set that is not
full-dimensional although G has rank 6 (fewer than 7 points, all on one affine hyperplane) is
``degenerate``: not force closure, margin ``-dist``. qhull is never reached with a flat set, and a
flat set that qhull detects itself gives the same verdict. Fallback: any other qhull error
under ``Qt Qx`` (a topology error such as QH6271 "dupridge", seen on axis-aligned soft contacts)
builds the hull again joggled (``QJ``) and keeps it only if each facet plane, moved to the
original points' support value, shifted by at most 1e-8 of the largest point norm
(:func:`graspbench.methods._hull.convex_hull`; ``extras["fallback"]`` says so); when that fails
too, :class:`graspbench.SolverError`. If the distance solve fails on a grasp already known not to be
force closure, the status is ``solver_failed`` with margin nan (an unanswered check carries no
margin) and ``extras["origin_outside"]`` True (what was known before the solve).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from graspbench.contacts import ContactSet
from graspbench.exceptions import ProblemTooLarge, SolverError
from graspbench.methods import MethodSpec
from graspbench.methods._common import check_int
from graspbench.methods._hull import (
    affine_rank,
    check_edges,
    convex_hull,
    distance_to_hull,
    facet_distance,
    inside_epsilon,
    inside_tolerance,
    primitive_points,
    wrench_rank,
)
from graspbench.quality import DEGENERATE, OPTIMAL, RANK_DEFICIENT, SOLVER_FAILED, Quality


def _outside(points: np.ndarray, status: str, extras: dict[str, Any]) -> Quality:
    """Not force closure (already decided): the margin is minus the distance to the hull."""
    try:
        dist, _ = distance_to_hull(points)
    except SolverError as error:  # the origin is outside; only the margin's size is unknown
        extras.update(solver_status=str(error), origin_outside=True)
        return Quality(False, float("nan"), status=SOLVER_FAILED, extras=extras)
    extras.update(distance=dist, distance_from="socp")
    return Quality(False, -dist, status=status, extras=extras)


MAX_POINTS = 1000


def run(cs: ContactSet, *, edges: int = 8, max_points: int = MAX_POINTS) -> Quality:
    """Signed L1 epsilon of ``cs`` with ``edges`` generators per friction cone."""
    points = primitive_points(cs, edges)
    rank = wrench_rank(cs)
    extras: dict[str, Any] = {"rank": rank, "points": int(points.shape[0])}
    if rank < 6:
        return _outside(points, RANK_DEFICIENT, extras)
    if points.shape[0] < 7 or affine_rank(points) < 6:
        return _outside(points, DEGENERATE, extras)
    centroid = points.mean(axis=0)
    if float(np.min(points @ centroid)) > 0.0:
        # every point strictly on the centroid's side of a plane through 0: the origin is
        # outside, so qhull is not needed for the (distance) answer
        return _outside(points, OPTIMAL, extras)
    if points.shape[0] > max_points:
        raise ProblemTooLarge(
            f"l1_hull: {cs.m} contacts with edges={edges} give {points.shape[0]:,} primitive"
            f" wrenches, above max_points={max_points:,} (a 6-D hull of that many points can"
            " take minutes); raise the option max_points, lower edges, or use"
            f" borst with edges={edges} (the same epsilon without the hull)"
        )
    hull = convex_hull(points)
    if hull is None:
        return _outside(points, DEGENERATE, extras)
    eps = inside_epsilon(hull)
    extras["facets"] = int(hull.equations.shape[0])
    if getattr(hull, "fallback", None) is not None:
        extras["fallback"] = hull.fallback
    if eps > inside_tolerance(points):
        return Quality(True, eps, status=OPTIMAL, extras=extras)
    dist = facet_distance(points, hull)
    if dist is None:
        return _outside(points, OPTIMAL, extras)
    extras.update(distance=dist, distance_from="facet")
    return Quality(False, -dist, status=OPTIMAL, extras=extras)


def _check(options: dict[str, Any]) -> None:
    check_edges(options)
    check_int(options, "max_points", 1)


SPEC = MethodSpec(
    name="l1_hull",
    family="polyhedral",
    cones="polyhedral",
    margin="signed epsilon_L1: ball radius inside conv(primitive wrenches), else -distance",
    reference="Ferrari & Canny 1992 (L1 GWS); qhull, Barber, Dobkin & Huhdanpaa 1996",
    run=run,
    options={"edges": 8, "max_points": MAX_POINTS},
    check_options=_check,
)
