"""Checks against the exact ground truth `socp` on seeded random grasps.

Exact-cone checks (lmi, borst) must give socp's verdict on every grasp whose exact margin is not
within solver tolerance of zero. Polyhedral checks (inscribed cones with k edges) must say "no"
wherever socp(mu) says no and "yes" wherever socp on the cone inscribed in the polyhedral one
says yes: mu cos(pi/k) for point contacts; for soft fingers the ring-and-poles cone contains the
elliptic cone scaled by c / sqrt(1 + c^2), c = cos(pi/k), in both mu and mu_t.
"""

from __future__ import annotations

import numpy as np
import pytest

import graspbench as gb

EXACT_TOL = 1e-6  # |s*| below this counts as "on the boundary" for the exact comparison
EDGES = 8


def random_grasp(rng: np.random.Generator, model: str = "point") -> gb.ContactSet:
    """3-5 contacts on a 5 cm sphere, normals tilted up to ~35 degrees off the inward normal."""
    m = int(rng.integers(3, 6))
    p = rng.normal(size=(m, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    n = -p + 0.35 * rng.normal(size=(m, 3))
    mu = float(rng.uniform(0.2, 0.8))
    if model == "soft":
        mut = float(rng.uniform(0.002, 0.02))
        return gb.ContactSet(0.05 * p, n, friction=mu, model="soft", torsional_friction=mut)
    return gb.ContactSet(0.05 * p, n, friction=mu)


def _grasps(seed: int, count: int, model: str) -> list[gb.ContactSet]:
    rng = np.random.default_rng(seed)
    return [random_grasp(rng, model) for _ in range(count)]


POINT = _grasps(2026, 24, "point")
SOFT = _grasps(7, 12, "soft")


def _scaled(cs: gb.ContactSet, factor: float) -> gb.ContactSet:
    if cs.model == "soft":
        assert cs.torsional_friction is not None
        return cs.replace(
            friction=cs.friction * factor, torsional_friction=cs.torsional_friction * factor
        )
    return cs.replace(friction=cs.friction * factor)


def _inner_factor(cs: gb.ContactSet, k: int) -> float:
    c = float(np.cos(np.pi / k))
    return c / float(np.sqrt(1.0 + c * c)) if cs.model == "soft" else c


def test_the_random_grasps_mix_both_verdicts() -> None:
    verdicts = [gb.evaluate(cs, "socp").force_closure for cs in POINT + SOFT]
    assert 0.25 < np.mean(verdicts) < 0.9


@pytest.mark.parametrize(
    ("method", "options"),
    [
        ("lmi", {}),
        ("lmi", {"form": "direct"}),
        ("borst", {"norm": "l1"}),
        ("borst", {"norm": "linf"}),
    ],
)
def test_exact_cone_checks_agree_with_socp(method: str, options: dict) -> None:
    compared = 0
    for cs in POINT + SOFT:
        exact = gb.evaluate(cs, "socp")
        if abs(exact.margin) < EXACT_TOL:
            continue
        q = gb.evaluate(cs, method, **options)
        assert q.force_closure == exact.force_closure, (method, options, exact.margin, q.margin)
        compared += 1
    assert compared >= 30


@pytest.mark.parametrize(
    ("method", "options"),
    [
        ("ray_shooting", {}),
        ("qp_distance", {}),
        ("borst", {"edges": EDGES}),
        ("borst", {"edges": EDGES, "norm": "linf"}),
    ],
)
def test_polyhedral_checks_within_the_cone_bounds(method: str, options: dict) -> None:
    for cs in POINT + SOFT:
        q = gb.evaluate(cs, method, **options)
        outer = gb.evaluate(cs, "socp")
        inner = gb.evaluate(_scaled(cs, _inner_factor(cs, EDGES)), "socp")
        if outer.margin < -EXACT_TOL:
            assert not q.force_closure, (method, outer.margin, q.margin)
        if inner.margin > EXACT_TOL:
            assert q.force_closure, (method, inner.margin, q.margin)


def test_lmi_margin_is_the_socp_margin() -> None:
    # P_i >= t I says |f_t| <= mu f_n - t: the same optimum as the SOCP's s*
    for cs in POINT[:10] + SOFT[:6]:
        exact = gb.evaluate(cs, "socp")
        if not np.isfinite(exact.margin):
            continue
        assert gb.evaluate(cs, "lmi").margin == pytest.approx(exact.margin, abs=1e-6)
        assert gb.evaluate(cs, "lmi", form="direct").margin == pytest.approx(exact.margin, abs=1e-6)


def test_linf_epsilon_is_at_least_l1_epsilon() -> None:
    for cs in POINT + SOFT:
        l1 = gb.evaluate(cs, "borst", norm="l1", tol=1e-4)
        linf = gb.evaluate(cs, "borst", norm="linf", tol=1e-4)
        # W1 is inside W-inf, so epsilon_inf >= epsilon_1; compare the upper bound of one
        # with the lower bound of the other so that the stopping tolerance cannot flip it
        assert linf.extras["upper"] >= l1.margin
        assert linf.margin >= l1.margin - 1e-4 * abs(l1.margin) - 1e-8


ALL_MINE = [
    ("lmi", {}),
    ("lmi", {"form": "direct"}),
    ("ray_shooting", {}),
    ("qp_distance", {}),
    ("borst", {}),
    ("borst", {"norm": "linf"}),
    ("borst", {"edges": EDGES}),
    ("borst", {"edges": EDGES, "norm": "linf"}),
]


@pytest.mark.parametrize(("method", "options"), ALL_MINE)
def test_two_antipodal_soft_fingers_need_torsional_friction(method: str, options: dict) -> None:
    p = np.array([[0.05, 0.0, 0.0], [-0.05, 0.0, 0.0]])
    soft = gb.ContactSet(p, -p, friction=0.5, model="soft", torsional_friction=0.01)
    q = gb.evaluate(soft, method, **options)
    assert q.force_closure and q.margin > 0.1
    flat = gb.evaluate(soft.replace(torsional_friction=0.0), method, **options)
    assert not flat.force_closure and flat.margin <= 0.0
    assert flat.status == "rank_deficient"
