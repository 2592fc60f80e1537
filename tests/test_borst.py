"""borst: exact-cone epsilon by expansion with analytic support functions (Borst et al. 1999)."""

from __future__ import annotations

import numpy as np
import pytest

import graspbench as gb
from graspbench.methods.borst import SupportOracle, contact_support_wrenches
from graspbench.wrench import contact_support


def _sphere_grasp(seed: int, m: int = 4, mu: float = 0.5, tilt: float = 0.0) -> gb.ContactSet:
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(m, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    return gb.ContactSet(0.05 * p, -p + tilt * rng.normal(size=(m, 3)), friction=mu)


def _closure_grasps(count: int, m: int = 4) -> list[gb.ContactSet]:
    out = []
    seed = 0
    while len(out) < count:
        cs = _sphere_grasp(seed, m)
        seed += 1
        if gb.evaluate(cs, "socp").margin > 0.05:
            out.append(cs)
    return out


CLOSURE = _closure_grasps(3)
SOFT = gb.ContactSet(
    CLOSURE[0].positions, CLOSURE[0].normals, friction=0.4, model="soft", torsional_friction=0.01
)


@pytest.mark.parametrize("cs", [CLOSURE[0], SOFT], ids=["point", "soft"])
def test_support_wrenches_attain_the_support_function(cs: gb.ContactSet) -> None:
    rng = np.random.default_rng(1)
    u = rng.normal(size=(200, 6))
    # a direction in which v_0 is parallel to n_0 (contact 0's whole cone section is optimal)
    u[0] = np.concatenate([cs.normals[0], np.zeros(3)])
    h, w = contact_support_wrenches(cs, u)
    assert np.allclose(h, contact_support(cs, u), atol=1e-12)
    assert np.allclose(np.einsum("dk,dmk->dm", u, w), h, atol=1e-12)
    # each support wrench comes from a force on the cone's boundary with unit normal force
    for i in range(cs.m):
        f, torque = w[:, i, :3], w[:, i, 3:]
        local = f @ cs.frames[i]  # (t1, t2, n) components
        assert np.allclose(local[:, 2], 1.0)
        ring = np.hypot(local[:, 0], local[:, 1]) / cs.friction[i]
        if cs.model == "soft":
            assert cs.torsional_friction is not None
            tau = (torque / cs.torque_scale - np.cross(cs.lever_arms[i], f)) @ cs.normals[i]
            ring = np.hypot(ring, tau / cs.torsional_friction[i])
        else:
            assert np.allclose(torque, cs.torque_scale * np.cross(cs.lever_arms[i], f))
        assert np.allclose(ring[1:], 1.0)


def test_l1_bounds_bracket_fine_discretisations() -> None:
    # inscribed cones: every discretised epsilon is below the exact one, hence below upper,
    # and it climbs towards it as k grows (k = 64 on a 3-contact grasp: 192 points for qhull)
    cases = [(cs, (8, 16, 32)) for cs in CLOSURE[:2]]
    cases.append((_closure_grasps(1, m=3)[0], (8, 16, 32, 64)))
    for cs, ks in cases:
        q = gb.evaluate(cs, "borst", tol=1e-4)
        upper = q.extras["upper"]
        assert q.force_closure and q.margin <= upper <= q.margin * (1 + 1e-4) + 1e-8
        gaps = [upper - gb.evaluate(cs, "l1_hull", edges=k).margin for k in ks]
        assert all(g >= 0.0 for g in gaps)
        assert all(a >= b for a, b in zip(gaps, gaps[1:], strict=False))
        assert gaps[-1] < 0.25 * gaps[0]
        assert gaps[-1] < 0.01 * upper


def test_linf_bounds_bracket_discretisations() -> None:
    cs = _closure_grasps(1, m=3)[0]
    q = gb.evaluate(cs, "borst", norm="linf", tol=1e-4)
    eps = [gb.evaluate(cs, "linf_hull", edges=k).margin for k in (4, 8)]
    assert eps[0] < eps[1] <= q.extras["upper"]
    assert q.margin >= eps[1]


@pytest.mark.parametrize("norm", ["l1", "linf"])
def test_tolerance_is_the_relative_gap(norm: str) -> None:
    for tol in (1e-2, 1e-3):
        q = gb.evaluate(CLOSURE[1], "borst", norm=norm, tol=tol)
        assert q.status == "optimal" and q.extras["converged"]
        assert q.extras["upper"] - q.margin <= tol * q.extras["upper"] + 1e-8


@pytest.mark.parametrize(("m", "edges"), [(3, 4), (4, 4), (3, 6)])
def test_polyhedral_linf_equals_linf_hull(m: int, edges: int) -> None:
    for seed in range(4):
        cs = _sphere_grasp(100 + seed, m, mu=0.6, tilt=0.2)
        hull = gb.evaluate(cs, "linf_hull", edges=edges)
        q = gb.evaluate(cs, "borst", norm="linf", edges=edges, tol=1e-9)
        assert q.force_closure == hull.force_closure
        assert q.margin == pytest.approx(hull.margin, abs=1e-7)


def test_polyhedral_l1_equals_l1_hull_inside_and_outside() -> None:
    signs = set()
    for seed in range(8):
        cs = _sphere_grasp(200 + seed, 4, mu=0.5, tilt=0.4)
        hull = gb.evaluate(cs, "l1_hull", edges=8)
        q = gb.evaluate(cs, "borst", edges=8, tol=1e-9)
        assert q.margin == pytest.approx(hull.margin, abs=1e-6)
        signs.add(hull.force_closure)
    assert signs == {True, False}


def test_outside_margin_is_minus_the_distance() -> None:
    # all four fingers on one hemisphere pushing the same way: no closure
    p = np.array([[0.0, 0.0, 1.0], [0.3, 0.0, 0.95], [0.0, 0.3, 0.95], [-0.3, -0.3, 0.9]])
    cs = gb.ContactSet(0.05 * p, -p, friction=0.3)
    q = gb.evaluate(cs, "borst", tol=1e-6)
    assert not q.force_closure and q.margin < -0.1
    # the exact set contains the inscribed polyhedral one: it is at most as far away
    poly = gb.evaluate(cs, "l1_hull", edges=64).margin
    assert poly <= q.extras["upper"] + 1e-9 and q.margin <= q.extras["upper"]
    assert q.extras["upper"] - q.margin <= 1e-6 * abs(q.margin) + 1e-8
    linf = gb.evaluate(cs, "borst", norm="linf")
    assert not linf.force_closure and linf.margin == 0.0  # 0 is always in the L-inf set


def test_rank_deficient_and_bad_options() -> None:
    p = np.array([[0.05, 0.0, 0.0], [-0.05, 0.0, 0.0]])
    cs = gb.ContactSet(p, -p, friction=0.9)
    for norm in ("l1", "linf"):
        q = gb.evaluate(cs, "borst", norm=norm)
        assert not q.force_closure and q.status == "rank_deficient" and q.margin <= 0.0
    with pytest.raises(gb.OptionError, match="norm"):
        gb.evaluate(cs, "borst", norm="l2")
    with pytest.raises(gb.OptionError, match="edges"):
        gb.evaluate(cs, "borst", edges=2)


def test_oracle_l1_and_linf_relation() -> None:
    cs = CLOSURE[2]
    u = np.random.default_rng(3).normal(size=(50, 6))
    h1, _ = SupportOracle(cs, "l1", None)(u)
    hinf, s = SupportOracle(cs, "linf", None)(u)
    hi = contact_support(cs, u)
    assert np.allclose(h1, hi.max(axis=1))
    assert np.allclose(hinf, np.maximum(hi, 0.0).sum(axis=1))
    assert np.allclose(np.einsum("dk,dk->d", u, s), hinf)
