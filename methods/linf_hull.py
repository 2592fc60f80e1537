"""L-infinity grasp wrench space: signed epsilon of a Minkowski sum via qhull.

Ferrari & Canny, *Planning optimal grasps*, ICRA 1992 (the L-inf GWS, each normal force <= 1):
with polyhedral (inscribed) cones of ``edges`` generators per contact, the wrench space is the
Minkowski sum over contacts of ``Q_i = conv({0} U P_i)``, ``P_i`` the primitive wrenches of
contact i (:func:`graspbench.wrench.primitive_wrenches`). A vertex of a Minkowski sum is a sum of
one vertex of each summand, so the candidate points are all sums of one point of ``{0} U P_i``
per contact: ``prod_i (k_i + 1)`` points (``(edges + 1)^m`` for point contacts), handed to qhull
(Barber, Dobkin & Huhdanpaa 1996, via ``scipy.spatial``). No further pruning is done: every
``P_i`` point and 0 are vertices of ``Q_i``, and even handing qhull only the true vertices of the
sum does not make it faster, since its time goes into the facets (measured: 729 -> 598 points,
0.63 s -> 0.68 s; 1,296 -> 866 points, 1.37 s -> 1.33 s), so an exact pruning (an LP per point)
could only cost more. The count grows as O(k^m); above ``max_points`` the check raises
:class:`graspbench.ProblemTooLarge`.
Measured on the project's 2-core machine (one random grasp each, peak RSS of the process):
6,561 points (m = 4, k = 8): 430-470k facets, 5.2 s at load 0.8 / 15.5 s at load 5, 480 MB;
10,000 points (m = 4, k = 9): 683k facets, 27 s at load 5, 640 MB. The default limit 7,000
admits m = 4 with the default 8 edges (and m = 5 with 4 edges, m = 6 with 3) and refuses what
costs more.

Margin: the origin is always in the set (all forces zero), so it is never outside:

- origin strictly inside: ``epsilon = min over facets of the distance to the facet plane``;
- otherwise it is on the boundary: margin 0 (``-dist`` with dist = 0), not force closure.

Rank G < 6 never passes (status ``rank_deficient``, decided before any point is generated, so a
rank-deficient grasp gets a verdict whatever its size).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from graspbench.contacts import ContactSet
from graspbench.exceptions import ProblemTooLarge
from graspbench.methods import MethodSpec
from graspbench.methods._common import check_int
from graspbench.methods._hull import (
    convex_hull,
    inside_epsilon,
    inside_tolerance,
    wrench_rank,
)
from graspbench.quality import DEGENERATE, OPTIMAL, RANK_DEFICIENT, Quality
from graspbench.wrench import primitive_wrenches

#: default limit on the number of Minkowski-sum points (about 5 s and 0.5 GB at the limit)
MAX_POINTS = 7_000


def minkowski_points(per_contact: list[np.ndarray]) -> np.ndarray:
    """All sums of one point of ``{0} U P_i`` per contact: (prod (k_i + 1), 6)."""
    total = np.zeros((1, 6))
    for w in per_contact:
        summand = np.vstack([np.zeros((1, 6)), w])
        total = (total[:, None, :] + summand[None, :, :]).reshape(-1, 6)
    return total


def run(cs: ContactSet, *, edges: int = 8, max_points: int = MAX_POINTS) -> Quality:
    """Signed L-inf epsilon of ``cs`` with ``edges`` generators per friction cone."""
    per = primitive_wrenches(cs, edges)
    count = math.prod(len(w) + 1 for w in per)
    rank = wrench_rank(cs)
    extras: dict[str, Any] = {"rank": rank, "points": count}
    if rank < 6:
        return Quality(False, 0.0, status=RANK_DEFICIENT, extras=extras)
    if count > max_points:
        raise ProblemTooLarge(
            f"linf_hull: the Minkowski sum of {cs.m} contacts with edges={edges} has {count:,}"
            f" points, above max_points={max_points:,}; raise the option max_points, lower"
            " edges, or use l1_hull / borst"
        )
    points = minkowski_points(per)
    hull = convex_hull(points)
    if hull is None:
        return Quality(False, 0.0, status=DEGENERATE, extras=extras)
    eps = inside_epsilon(hull)
    extras["facets"] = int(hull.equations.shape[0])
    if getattr(hull, "fallback", None) is not None:
        extras["fallback"] = hull.fallback
    if eps > inside_tolerance(points):
        return Quality(True, eps, status=OPTIMAL, extras=extras)
    return Quality(False, 0.0, status=OPTIMAL, extras=extras)


def _check(options: dict[str, Any]) -> None:
    check_int(options, "edges", 3)
    check_int(options, "max_points", 1)


SPEC = MethodSpec(
    name="linf_hull",
    family="polyhedral",
    cones="polyhedral",
    margin="signed epsilon_Linf: ball radius inside the Minkowski sum (each f_n <= 1), else 0",
    reference="Ferrari & Canny 1992 (L-inf GWS); qhull, Barber, Dobkin & Huhdanpaa 1996",
    run=run,
    options={"edges": 8, "max_points": MAX_POINTS},
    check_options=_check,
)
