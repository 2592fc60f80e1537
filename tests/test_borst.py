"""borst: exact-cone epsilon by expansion with analytic support functions (Borst et al. 1999)."""

from __future__ import annotations

import numpy as np
import pytest

import graspbench as gb
from graspbench.bench import soft_pair, sphere_grasps, tripod
from graspbench.methods._borst_sdp import (
    DOMAIN_WALLS,
    domain_walls,
    sdp_lower_bound,
    symmetry_group,
)
from graspbench.methods.borst import SupportOracle, contact_support_wrenches
from graspbench.wrench import contact_support


def _sphere_grasp(seed: int, m: int = 4, mu: float = 0.5, tilt: float = 0.0) -> gb.ContactSet:
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(m, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    return gb.ContactSet(0.05 * p, -p + tilt * rng.normal(size=(m, 3)), friction=mu)


def _closure_grasps(count: int, m: int = 4) -> list[gb.ContactSet]:
    out: list[gb.ContactSet] = []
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
    # and it climbs towards it as k grows (k = 32 on a 3-contact grasp: 96 points for qhull)
    cases = [(CLOSURE[1], (8, 16)), (_closure_grasps(1, m=3)[0], (8, 16, 32))]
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


# seeds: a force-closure grasp and one without for each pair (the reference's qhull of the
# (k+1)^m Minkowski points costs 1.2-1.8 s a grasp at m = 4, k = 4: one grasp there)
@pytest.mark.parametrize(("m", "edges", "seeds"), [(3, 4, (0, 1)), (4, 4, (0,)), (3, 6, (1, 2))])
def test_polyhedral_linf_equals_linf_hull(m: int, edges: int, seeds: tuple[int, ...]) -> None:
    for seed in seeds:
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


#: the tripod's L1 epsilon: the least max_i h_i(u) that a local minimisation over the unit sphere
#: reached from 20 to 60 seeded starts (SLSQP; an upper bound that agrees with borst's certified
#: lower bound to 5e-6; at mu = 100 the minimisers form a continuum)
TRIPOD_EPSILON = {
    0.05: 0.023554456,
    0.5: 0.287698,
    1.0: 0.57735028,
    10.0: 7.049421,
    100.0: 70.70888,
}
#: the soft pair's, at the default torque scale and at 1 (SLSQP, 20 seeded starts)
SOFT_PAIR_EPSILON = {None: 0.140028008, 1.0: 0.009987025}


@pytest.mark.parametrize(
    ("mu", "symmetries"),
    [
        (0.05, 12),  # the relaxation over all directions is 0.2 % low, over the domain exact
        (0.5, 12),  # the README's own example: 2.6 % low over all directions
        (1.0, 12),
        (10.0, 12),  # 0.2 % low over all directions
        (100.0, 1),  # exact without the cone products: the group is not asked for
        (1e6, 1),  # a continuum of minimising directions
    ],
)
def test_readme_tripod_is_settled_by_one_relaxation(mu: float, symmetries: int) -> None:
    cs = tripod(mu)
    q = gb.evaluate(cs, "borst")
    upper = q.extras["upper"]
    assert q.force_closure and q.status == "optimal"
    assert q.margin <= upper <= q.margin * (1 + 1e-3)
    ref = TRIPOD_EPSILON.get(mu, mu / np.sqrt(2.0))  # eps / mu -> 1 / sqrt 2 from below
    assert ref * (1 - 1.1e-3) <= q.margin <= ref * (1 + 1e-5)
    assert q.margin == q.extras["sdp_lower"]
    assert q.extras["branch_relaxations"] == 0 and q.extras["rounds"] == 0
    assert q.extras["symmetries"] == symmetries
    # the bound checked against the support function itself
    u = np.random.default_rng(5).normal(size=(5000, 6))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    assert q.margin <= contact_support(cs, u).max(axis=1).min()


def _turned_tripod(mu: float, turn: float) -> gb.ContactSet:
    # the README tripod with its second contact turned by ``turn`` rad about the axis
    th = 2 * np.pi * np.arange(3) / 3 + np.array([0.0, turn, 0.0])
    p = np.c_[np.cos(th), np.sin(th), np.zeros(3)] * 0.05
    return gb.ContactSet(p, -p, friction=mu)


def test_symmetry_group_keeps_the_support_function_and_its_domain_meets_every_orbit() -> None:
    rng = np.random.default_rng(11)
    u = rng.normal(size=(2000, 6))
    cs = tripod(0.5)
    group = symmetry_group(cs)
    assert len(group) == 12  # 3 rotations x the mirrors through a contact and the plane
    h = contact_support(cs, u).max(axis=1)
    for t in group:
        assert np.allclose(t @ t.T, np.eye(6), atol=1e-12)
        assert np.allclose(contact_support(cs, u @ t.T).max(axis=1), h, rtol=1e-12)
    walls = domain_walls(group, rng.normal(size=6))
    assert len(walls) == DOMAIN_WALLS
    # every direction has an image in the domain (so the domain's maximum is the polar's)
    inside = np.array([np.min((u @ t.T) @ walls.T, axis=1) for t in group])  # (|G|, 2000)
    assert np.all(inside.max(axis=0) >= -1e-12)
    # a turned contact leaves only the mirror in the contacts' plane; random grasps none
    assert len(symmetry_group(_turned_tripod(0.5, 1e-3))) == 2
    assert [len(symmetry_group(g)) for g in sphere_grasps(4, 3, 0)] == [1, 1, 1]
    assert len(symmetry_group(soft_pair())) == 1  # a continuous symmetry: none used


def test_many_contacts_are_settled_by_the_expansion_not_the_pieces() -> None:
    # eight contacts: one piece relaxation costs about 0.3 s, and a branch and bound run first
    # took over 10 s on such grasps (fc_compare timed out on 8 of 300); the expansion closes them
    # in a few dozen rounds, so the pieces are never asked
    for cs in sphere_grasps(8, 4, 1, friction=1.0):
        q = gb.evaluate(cs, "borst")
        assert q.status == "optimal" and q.extras["branch_relaxations"] == 0
        assert q.margin <= q.extras["upper"] <= q.margin * (1 + 1e-3) + 1e-8
        assert q.force_closure == gb.evaluate(cs, "socp").force_closure


def test_nearly_symmetric_tripod_is_settled_by_the_cells_of_its_near_copies() -> None:
    # a contact turned by 1 mrad: only the mirror in the contacts' plane is exact; the
    # relaxation over all directions is 2.6 % low (0.28017), over the cells of the approximate
    # orbit of the best direction within tol (converged expansion and pieces: 0.287518)
    cs = _turned_tripod(0.5, 1e-3)
    q = gb.evaluate(cs, "borst")
    e = q.extras
    assert q.status == "optimal" and q.force_closure
    assert e["symmetries"] == 2 and e["cells"] == 12
    assert e["rounds"] == 0 and e["branch_relaxations"] == 0
    assert 0.287518 * (1 - 1e-3) <= q.margin <= e["upper"] <= q.margin * (1 + 1e-3)
    u = np.random.default_rng(6).normal(size=(5000, 6))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    assert q.margin <= contact_support(cs, u).max(axis=1).min()


def test_max_time_bounds_a_nearly_symmetric_tripod() -> None:
    # a contact turned by 10 mrad (too far for the cells): the relaxations are 2.2 % low
    # (0.27963) and the expansion creeps (converged: 0.286021 to 0.286036); the pieces and the
    # expansion raise the bound until max_time stops them
    q = gb.evaluate(_turned_tripod(0.5, 1e-2), "borst", max_time=0.02)
    assert q.extras["timeout"] and q.status == "inaccurate" and q.extras["rounds"] < 500
    assert q.force_closure  # the lower bound's sign is certain
    assert q.extras["symmetries"] == 2 and q.extras["cells"] == 0
    assert q.extras["sdp_lower"] == pytest.approx(0.279634, rel=1e-4)
    assert 0.2796 <= q.margin <= 0.286036 <= q.extras["upper"] + 1e-6


@pytest.mark.parametrize("scale", [None, 1.0], ids=["default_scale", "unit_scale"])
def test_antipodal_soft_fingers_are_settled_at_once(scale: float | None) -> None:
    # a continuum of minimising directions (the grasp's axis is a symmetry axis); at unit scale
    # the torsion bounds epsilon near mu_t = 0.02 and the lever arms near mu * 0.05 = 0.01
    cs = soft_pair(scale)
    q = gb.evaluate(cs, "borst")
    assert q.force_closure == gb.evaluate(cs, "socp").force_closure is True
    assert q.status == "optimal" and q.extras["rounds"] == 0
    assert q.margin == q.extras["sdp_lower"]
    assert q.margin == pytest.approx(SOFT_PAIR_EPSILON[scale], rel=1e-4)
    assert q.margin <= q.extras["upper"] == pytest.approx(SOFT_PAIR_EPSILON[scale], rel=1e-6)


def _random_grasp(rng: np.random.Generator, soft: bool) -> gb.ContactSet:
    m = int(rng.integers(3, 7))
    p = rng.normal(size=(m, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    return gb.ContactSet(
        0.05 * p,
        -p + 0.3 * rng.normal(size=(m, 3)),
        friction=float(rng.uniform(0.2, 1.0)),
        model="soft" if soft else "point",
        torsional_friction=0.01 if soft else None,
    )


def test_curved_lower_bound_is_below_every_support_value() -> None:
    # the relaxation's bound, checked against the support function itself (not the code that
    # found it): h(u) >= epsilon >= bound for every unit u, here the 12 axes, 2,000 seeded
    # directions and the descent's minimiser
    rng = np.random.default_rng(7)
    bounded = 0
    for k in range(16):
        cs = _random_grasp(rng, soft=k % 3 == 2)
        found = sdp_lower_bound(cs)
        if found is None:  # the origin not interior, or (near the boundary) the solver failed
            assert gb.evaluate(cs, "borst").force_closure == gb.evaluate(cs, "socp").force_closure
            continue
        bounded += 1
        u = np.vstack([np.eye(6), -np.eye(6), rng.normal(size=(2000, 6))])
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        assert found["lower"] <= contact_support(cs, u).max(axis=1).min()
        q = gb.evaluate(cs, "borst", tol=1e-4)
        assert found["lower"] <= q.extras["upper"] + 1e-12
        assert q.force_closure == gb.evaluate(cs, "socp").force_closure
    assert bounded >= 8


def test_timeout_before_the_sign_is_certain_gives_no_verdict() -> None:
    # not force closure (converged margin -0.04539), but one round cannot tell
    p = [
        [-0.00015430631637939238, 0.042421997118882025, 0.02646413327517625],
        [0.02233415398693693, -0.032846636908888095, 0.03036912921806386],
        [-0.01043987385632957, 0.035060844550566246, -0.034084398384964285],
        [0.011763997259158292, -0.00970811778365636, 0.04761681234170523],
    ]
    n = [
        [0.07766738155901812, 0.8598618756725679, 0.5045843166474949],
        [0.5853085394799271, -0.7961832776549544, -0.15331699838729068],
        [-0.25178784814885097, 0.20468630885258776, -0.9458892083605109],
        [0.5528104016754455, 0.5161180662078059, -0.6542345157001024],
    ]
    cs = gb.ContactSet(p, n, friction=0.3)
    full = gb.evaluate(cs, "borst")
    assert full.status == "optimal" and full.margin == pytest.approx(-0.04539, abs=1e-4)
    q = gb.evaluate(cs, "borst", max_time=1e-9)
    assert q.extras["timeout"] and q.status == "timeout"
    assert not q.force_closure and np.isnan(q.margin)
    with pytest.raises(gb.OptionError, match="max_time"):
        gb.evaluate(cs, "borst", max_time=0.0)


def test_mixed_frictionless_grasps_keep_the_bounds_in_order() -> None:
    # half the contacts frictionless (one column each, an empty cone term in the relaxation)
    rng = np.random.default_rng(3)
    u = rng.normal(size=(20000, 6))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    for _ in range(2):
        p = rng.normal(size=(8, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        mu = np.where(np.arange(8) % 2 == 0, 0.0, 0.5)
        cs = gb.ContactSet(0.05 * p, -p + 0.2 * rng.normal(size=(8, 3)), friction=mu)
        rng.normal(size=(8, 3))  # the all-frictionless variant's draw, kept for the seeds
        q = gb.evaluate(cs, "borst")
        assert q.status == "optimal" and q.force_closure is True
        assert q.force_closure == gb.evaluate(cs, "socp").force_closure
        # below the support function everywhere (checked from scratch), above inscribed cones
        assert q.margin <= contact_support(cs, u).max(axis=1).min()
        assert gb.evaluate(cs, "l1_hull", edges=16).margin <= q.margin <= q.extras["upper"]
        assert q.extras["upper"] - q.margin <= 1e-3 * q.extras["upper"]
