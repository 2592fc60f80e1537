"""Cross-checks of the polyhedral checks on many seeded random grasps.

- Every polyhedral check with the same cones (same ``edges``) gives the same verdict.
- The inscribed k-gon lies inside the cone of mu and contains the cone of mu cos(pi/k): each
  polyhedral check says no wherever the exact test with mu says no, and yes wherever the exact
  test with mu cos(pi/k) says yes (soft fingers: the inscribed bipyramid contains the elliptic cone
  scaled by c / sqrt(1 + c^2), c = cos(pi/k)).
- The margins obey what the definitions imply (L1 inside L-inf inside m L1; bounds between t* and
  the epsilons; the L1 distance equals an independent QP; more edges never shrink epsilon).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy.spatial import ConvexHull

import graspbench as gb
from graspbench.methods import get_spec
from graspbench.wrench import grasp_matrix, stacked_primitive_wrenches

#: every installed polyhedral check whose cones are set by ``edges`` (engineer C's too)
POLYHEDRAL = [
    m
    for m in gb.available_methods()
    if get_spec(m).family == "polyhedral" and "edges" in get_spec(m).options
]
#: exact margins closer to 0 than this are within solver tolerance: no verdict is asserted
EXACT_TOL = 1e-6
#: linf_hull is run only when its (edges + 1)^m Minkowski points stay below this (time: qhull in
#: 6-D grows fast with the points; m = 3 up to 6 edges, m = 4 up to 3 edges)
LINF_POINTS = 350
R = 0.05  # [m]


def random_grasp(
    seed: int, m: int, mu: float, *, soft: bool = False, frictionless: float = 0.0
) -> gb.ContactSet:
    """Contacts near a sphere of radius R, normals roughly inward; seeded."""
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(m, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    p = d * R * rng.uniform(0.7, 1.0, (m, 1))
    n = -d + rng.uniform(0.1, 0.6) * rng.normal(size=(m, 3))
    friction = np.where(rng.uniform(size=m) < frictionless, 0.0, mu * rng.uniform(0.7, 1.0, m))
    kwargs: dict[str, Any] = {}
    if soft:
        kwargs = {"model": "soft", "torsional_friction": rng.uniform(0.0, 0.02, m)}
    return gb.ContactSet(p, n, friction=friction, **kwargs)


def _poly_methods(cs: gb.ContactSet, edges: int) -> list[str]:
    out = []
    for method in POLYHEDRAL:
        if method == "linf_hull":
            k = edges + (2 if cs.model == "soft" else 0)
            if (k + 1) ** cs.m > LINF_POINTS:
                continue
        out.append(method)
    return out


def _scaled_inner(cs: gb.ContactSet, edges: int) -> gb.ContactSet:
    """The same grasp with the exact cones that the inscribed polyhedral cones contain."""
    c = math.cos(math.pi / edges)
    if cs.model == "point":
        return cs.replace(friction=cs.friction * c)
    assert cs.torsional_friction is not None
    rho = c / math.sqrt(1.0 + c * c)
    return cs.replace(friction=cs.friction * rho, torsional_friction=cs.torsional_friction * rho)


grasps = st.tuples(
    st.integers(0, 2**31 - 1),  # seed
    st.integers(2, 5),  # m
    st.floats(0.15, 1.2),  # mu
    st.sampled_from([3, 4, 6, 8]),  # edges
)


# ---------------------------------------------------------------- verdicts
def _check_against_exact(cs: gb.ContactSet, edges: int) -> None:
    outer = gb.evaluate(cs, method="socp").margin
    inner = gb.evaluate(_scaled_inner(cs, edges), method="socp").margin
    verdicts = {}
    for method in _poly_methods(cs, edges):
        q = gb.evaluate(cs, method=method, edges=edges)
        verdicts[method] = q.force_closure
        assert q.force_closure == (q.margin > 0)
        if outer < -EXACT_TOL:
            assert not q.force_closure, f"{method} passes a grasp the exact test rejects"
        if inner > EXACT_TOL:
            assert q.force_closure, f"{method} rejects a grasp inside its inscribed cones"
    lp = gb.evaluate(cs, method="lp", edges=edges)
    l1 = gb.evaluate(cs, method="l1_hull", edges=edges)
    # agreement among the polyhedral checks, unless the polyhedral answer is itself borderline
    if abs(lp.extras.get("t_star", 0.0)) > 1e-9 and abs(l1.margin) > 1e-9:
        assert len(set(verdicts.values())) == 1, verdicts


@given(grasps)
def test_point_contacts_agree_and_are_bracketed_by_exact(case: tuple[int, int, float, int]) -> None:
    seed, m, mu, edges = case
    _check_against_exact(random_grasp(seed, m, mu), edges)


@given(grasps)
@settings(max_examples=30)
def test_soft_fingers_agree_and_are_bracketed_by_exact(case: tuple[int, int, float, int]) -> None:
    seed, m, mu, edges = case
    _check_against_exact(random_grasp(seed, m, mu, soft=True), edges)


@given(grasps)
@settings(max_examples=30)
def test_mixed_frictionless_contacts(case: tuple[int, int, float, int]) -> None:
    seed, m, mu, edges = case
    _check_against_exact(random_grasp(seed, m + 2, mu, frictionless=0.4), edges)


def test_random_cases_cover_both_verdicts() -> None:
    # the generator must produce both answers, or the tests above prove little
    fc = [gb.evaluate(random_grasp(s, 4, 0.5), method="socp").force_closure for s in range(40)]
    assert 8 <= sum(fc) <= 32


# ---------------------------------------------------------------- margins
@given(st.integers(0, 2**31 - 1), st.integers(3, 4), st.floats(0.3, 1.2))
@settings(max_examples=15)
def test_margin_relations(seed: int, m: int, mu: float) -> None:
    edges = 3  # linf_hull's Minkowski sum: 4^m points
    cs = random_grasp(seed, m, mu, frictionless=0.0)
    e1 = gb.evaluate(cs, method="l1_hull", edges=edges)
    einf = gb.evaluate(cs, method="linf_hull", edges=edges)
    lp = gb.evaluate(cs, method="lp", edges=edges)
    assume(abs(e1.margin) > 1e-7)
    assert e1.force_closure == einf.force_closure == lp.force_closure
    if not e1.force_closure:
        assert einf.margin == 0.0  # the origin is always in the L-inf set
        assert lp.margin <= 0.0
        return
    a, b, t = e1.margin, einf.margin, lp.margin
    # conv(U P_i) is inside the Minkowski sum of conv({0} U P_i), which is inside m conv(U P_i)
    assert a <= b * (1 + 1e-9)
    assert b <= m * a * (1 + 1e-9)
    # 0 = sum lam_j w_j with lam_j >= t*: max_j u.w_j >= t* sum_j max(0, -u.w_j) >= t* eps_Linf
    assert a >= t * b * (1 - 1e-7)
    # moving from the centroid c of the N points through 0 by eps_L1 stays in the hull:
    # t* >= eps_L1 / (N (|c| + eps_L1))
    points, _ = stacked_primitive_wrenches(cs, edges)
    n_pts = points.shape[0]
    c = float(np.linalg.norm(points.mean(axis=0)))
    assert t >= a / (n_pts * (c + a)) * (1 - 1e-7)
    assert t <= 1.0 / n_pts + 1e-12


def _qp_distance(points: np.ndarray) -> float:
    """Distance from the origin to conv(points), by cvxpy (an independent formulation)."""
    import cvxpy as cp

    lam = cp.Variable(points.shape[0], nonneg=True)
    problem = cp.Problem(cp.Minimize(cp.norm(points.T @ lam)), [cp.sum(lam) == 1])
    problem.solve(solver=cp.CLARABEL)
    return float(problem.value)


@pytest.mark.parametrize("seed", range(12))
def test_l1_outside_margin_is_minus_exact_distance(seed: int) -> None:
    cs = random_grasp(seed, 3, 0.8)
    q = gb.evaluate(cs, method="l1_hull", edges=6)
    points, _ = stacked_primitive_wrenches(cs, 6)
    if q.force_closure:
        # epsilon: no direction has a support value below it
        rng = np.random.default_rng(seed)
        u = rng.normal(size=(4000, 6))
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        assert q.margin <= float(np.min(np.max(u @ points.T, axis=1))) + 1e-12
        return
    dist = _qp_distance(points)
    assert -q.margin == pytest.approx(dist, abs=1e-6)
    assert q.extras["distance"] == -q.margin
    if q.status == "optimal":  # full-dimensional: the facet planes give a lower bound only
        worst_plane = float(np.max(ConvexHull(points).equations[:, -1]))
        assert -q.margin >= worst_plane - 1e-9


def test_outside_cases_exist_among_seeds() -> None:
    outside = [
        not gb.evaluate(random_grasp(s, 3, 0.8), method="l1_hull", edges=6).force_closure
        for s in range(12)
    ]
    assert 3 <= sum(outside) <= 11


@given(st.integers(0, 2**31 - 1), st.integers(3, 5), st.floats(0.2, 1.0))
@settings(max_examples=25)
def test_more_edges_never_shrink_l1_epsilon_or_t_verdict(seed: int, m: int, mu: float) -> None:
    cs = random_grasp(seed, m, mu)
    # the 2k-gon's vertices include the k-gon's: its cone contains the k-gon's
    for k in (3, 4):
        coarse = gb.evaluate(cs, method="l1_hull", edges=k)
        fine = gb.evaluate(cs, method="l1_hull", edges=2 * k)
        assert fine.margin >= coarse.margin - 1e-9
        if gb.evaluate(cs, method="lp", edges=k).force_closure:
            assert gb.evaluate(cs, method="lp", edges=2 * k).force_closure


@given(st.integers(0, 2**31 - 1), st.integers(3, 5), st.floats(0.2, 1.2), st.booleans())
@settings(max_examples=30)
def test_lp_force_is_an_internal_force_inside_the_cones(
    seed: int, m: int, mu: float, soft: bool
) -> None:
    cs = random_grasp(seed, m, mu, soft=soft, frictionless=0.2)
    q = gb.evaluate(cs, method="lp")
    assume(q.force is not None)
    assert q.force is not None
    assert q.force.shape == (grasp_matrix(cs).n,)
    res = q.residual()
    assert res.equilibrium < 1e-8
    assert res.cone < 1e-9  # inscribed cones lie inside the exact ones
    assert res.normal_sum == pytest.approx(1.0, abs=1e-9)


def test_facet_distance_shortcut_matches_the_socp_distance() -> None:
    from graspbench.methods._hull import convex_hull, distance_to_hull, facet_distance

    used = 0
    for seed in range(60):
        points, _ = stacked_primitive_wrenches(random_grasp(seed, 3 + seed % 3, 0.6), 6)
        hull = convex_hull(points)
        assert hull is not None
        if np.max(hull.equations[:, -1]) <= 0.0:
            continue  # origin inside
        shortcut = facet_distance(points, hull)
        exact, weights = distance_to_hull(points)
        assert weights.min() >= 0.0 and weights.sum() == pytest.approx(1.0)
        assert exact >= np.max(hull.equations[:, -1]) - 1e-9  # the plane is a lower bound
        if shortcut is not None:
            used += 1
            assert shortcut == pytest.approx(exact, abs=1e-8)
    assert used >= 5  # the shortcut is exercised


@pytest.mark.parametrize("seed", range(4))
def test_hull_facets_are_support_planes_of_the_wrench_spaces(seed: int) -> None:
    """Every qhull facet ``a.x + b = 0`` must touch the set: its support value h(a) = -b.

    L1: h(u) = max_j u.w_j; L-inf: h(u) = sum_i max(0, max_{j in i} u.w_ij), both computed here
    from the primitive wrenches alone (not from the Minkowski points that linf_hull builds).
    """
    from graspbench.methods._hull import convex_hull
    from graspbench.methods.linf_hull import minkowski_points
    from graspbench.wrench import primitive_wrenches

    cs = random_grasp(seed, 3, 0.7)
    per = primitive_wrenches(cs, 4)
    stacked = np.vstack(per)
    for points, support in (
        (stacked, lambda u: np.max(u @ stacked.T, axis=1)),
        (
            minkowski_points(per),
            lambda u: sum(np.maximum(0.0, np.max(u @ w.T, axis=1)) for w in per),
        ),
    ):
        hull = convex_hull(points)
        assert hull is not None
        normals, offsets = hull.equations[:, :-1], hull.equations[:, -1]
        np.testing.assert_allclose(support(normals), -offsets, atol=1e-9)
