"""Branch and bound over pieces of directions for the exact-cone L1 epsilon (not a check).

``epsilon = 1 / max_{u in W°} |u|`` (:mod:`graspbench.methods._borst_sdp`), and the maximum over
W° is the largest of the maxima over any pieces that cover it. The pieces here are polyhedral
cones of directions, ``{u : a_k . u >= 0}``; the relaxation of each piece
(:func:`graspbench.methods._borst_sdp.sdp_lower_bound` with ``cuts``) adds the products of its
cuts with each other and with every contact's cone, which a symmetric grasp's relaxation lacks:
over the whole polar it can average maximisers in different directions into a "moment" that no
direction has. Best first: the piece of the largest relaxed value is split in two by the
hyperplane normal to the leading eigenvector of its relaxed covariance ``X - u u^T`` (the
direction along which its moments spread the most). The lower bound is the smallest over the
leaves (a child's bound is at least its parent's). Measured on the README's 3-contact grasp
from the all-directions root: within tol with 15 to 23 relaxations at mu 0.05 to 0.5 and 3 to
5 at mu 2 to 10 (one per symmetric copy of the minimiser, about); that grasp is now settled by
one relaxation over its symmetry domain, and the pieces serve grasps that are neither
symmetric nor nearly so and on which the expansion creeps.
"""

from __future__ import annotations

import heapq
import time
from typing import Any

import numpy as np
from numpy.typing import NDArray

from graspbench.contacts import ContactSet
from graspbench.methods._borst_sdp import PIECE_SETTINGS, relaxation_base, solve_relaxation

FloatArray = NDArray[np.float64]

#: the most relaxations solved per call
MAX_RELAXATIONS = 64


def _split_direction(node: dict[str, Any]) -> FloatArray:
    """The leading eigenvector of the piece's relaxed covariance ``X - u u^T``."""
    u = node["first"]
    cov = node["second"] - np.outer(u, u)
    return np.asarray(np.linalg.eigh(0.5 * (cov + cov.T))[1][:, -1])


def branch_bounds(
    cs: ContactSet, root: dict[str, Any], target: float, deadline: float = float("inf")
) -> dict[str, Any]:
    """Split the directions until every piece's bound reaches ``target`` [wrench units].

    ``root``: the cone-product relaxation over all directions or over a symmetry domain (as
    ``sdp_lower_bound`` returns it, with that domain's walls in ``root["cuts"]``: the pieces
    then split the domain). Stops at ``target``, after ``MAX_RELAXATIONS`` relaxations, once
    ``time.perf_counter()`` passes ``deadline``, or when a piece's relaxation fails (its
    parent's bound then stays the piece's). Returns ``lower`` (the smallest bound over the
    leaves), ``relaxations`` (solved), ``leaves`` and ``directions`` (k, 6): unit candidates
    for upper bounds, each piece's first moment and the leading eigenvector of its second
    moments.
    """
    heap: list[tuple[float, int, FloatArray, dict[str, Any]]] = [
        (float(root["lower"]), 0, np.asarray(root.get("cuts", np.zeros((0, 6)))), root)
    ]
    base = root["base"] if "base" in root else relaxation_base(cs, products=True)
    solved, count, stuck = 0, 1, False
    candidates = [root["first"], root["eigenvectors"][:, -1]]
    while heap[0][0] < target and solved < MAX_RELAXATIONS and time.perf_counter() < deadline:
        lower, _, cuts, node = heapq.heappop(heap)
        a = _split_direction(node)
        kids = []
        for sign in (1.0, -1.0):
            kid = solve_relaxation(base, np.vstack([cuts, sign * a]), PIECE_SETTINGS)
            solved += 1
            if kid is None:
                stuck = True
                break
            kids.append((max(lower, float(kid["lower"])), np.vstack([cuts, sign * a]), kid))
            candidates += [kid["first"], kid["eigenvectors"][:, -1]]
        if stuck:
            heapq.heappush(heap, (lower, count, cuts, node))
            break
        for kid_lower, kid_cuts, kid in kids:
            count += 1
            heapq.heappush(heap, (kid_lower, count, kid_cuts, kid))
    dirs = np.array(candidates)
    norms = np.linalg.norm(dirs, axis=1)
    keep = norms > 1e-9 * max(1.0, float(norms.max()))
    return {
        "lower": heap[0][0],
        "relaxations": solved,
        "leaves": len(heap),
        "directions": dirs[keep] / norms[keep, None],
    }
