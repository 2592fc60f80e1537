"""What weight a planned grasp holds within its force limit (``PlanResult.held_mass``).

Force closure says that some contact forces resist any wrench; it bounds no force. The planner
also records the largest mass whose weight the accepted contacts hold with every normal force
at most ``fmax`` (exact point-contact cones), so a table of plans can say how many grasps hold
their object at the scenario's force limit.
"""

from __future__ import annotations

import numpy as np
import pytest

from graspbench.planner.planner import plan
from graspbench.planner.styles import GRAVITY, max_held_mass


def _cvxpy_held_mass(points, normals, gravity, mu, fmax):
    """The same SOCP written independently in cvxpy (the cross-check)."""
    import cvxpy as cp

    p, n = np.asarray(points, float), np.asarray(normals, float)
    g = GRAVITY * gravity / np.linalg.norm(gravity)
    mass, force = cp.Variable(), cp.Variable((len(p), 3))
    normal = cp.sum(cp.multiply(force, n), axis=1)
    moment = sum(cp.hstack([pi[1] * force[i, 2] - pi[2] * force[i, 1],
                            pi[2] * force[i, 0] - pi[0] * force[i, 2],
                            pi[0] * force[i, 1] - pi[1] * force[i, 0]])
                 for i, pi in enumerate(p))  # fmt: skip
    cons = [cp.sum(force, axis=0) + mass * g == 0, moment == 0, normal <= fmax, mass >= 0]
    cons += [cp.norm(force[i] - normal[i] * n[i]) <= mu * normal[i] for i in range(len(p))]
    problem = cp.Problem(cp.Maximize(mass), cons)
    problem.solve()
    return max(float(mass.value), 0.0) if problem.status == "optimal" else 0.0


def test_held_mass_agrees_with_an_independent_cvxpy_model():
    rng = np.random.default_rng(7)
    zeros = 0
    for _ in range(25):
        k = int(rng.integers(2, 7))
        pts = rng.normal(size=(k, 3))
        pts *= 0.04 / np.linalg.norm(pts, axis=1, keepdims=True)
        nrm = -pts / 0.04 + 0.3 * rng.normal(size=(k, 3))
        nrm /= np.linalg.norm(nrm, axis=1, keepdims=True)
        down, mu = rng.normal(size=3), float(rng.uniform(0.2, 1.0))
        ours = max_held_mass(pts, nrm, np.zeros(3), down, mu, 5.0)
        ref = _cvxpy_held_mass(pts, nrm, down, mu, 5.0)
        assert ours == pytest.approx(ref, abs=1e-6)
        zeros += ref == 0.0
    assert 0 < zeros < 25  # both outcomes occur among these grasps


def test_a_level_squeeze_holds_twice_mu_fmax():
    # two opposed horizontal contacts at the centre's height: the friction of a 5 N squeeze on
    # both sides carries 2 mu fmax = 5 N; straight below the centre they carry no weight at all
    pts = np.array([[0.03, 0.0, 0.0], [-0.03, 0.0, 0.0]])
    nrm = np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    down = np.array([0.0, 0.0, -1.0])
    assert max_held_mass(pts, nrm, np.zeros(3), down, 0.5, 5.0) == pytest.approx(
        2 * 0.5 * 5.0 / GRAVITY, rel=1e-6
    )
    # pushed up from below by one cone of normal fmax: it holds fmax / g
    below = max_held_mass(np.array([[0.0, 0.0, -0.03]]), np.array([[0.0, 0.0, 1.0]]),
                          np.zeros(3), down, 0.5, 5.0)  # fmt: skip
    assert below == pytest.approx(5.0 / GRAVITY, rel=1e-6)
    assert max_held_mass(pts, nrm, np.zeros(3), down, 0.0, 5.0) == pytest.approx(0.0, abs=1e-7)


def test_a_plan_records_the_mass_and_the_weight_its_grasp_holds():
    r = plan("experiments/scenarios/can_breast.yaml", method="socp")
    assert r.success and r.mass == pytest.approx(0.15)
    cs = r.contacts
    down = r.object_pose[:3, :3].T @ np.array([0.0, 0.0, -1.0])
    expect = max_held_mass(cs.positions, cs.normals, np.zeros(3), down, cs.friction, cs.fmax)
    assert r.held_mass == pytest.approx(expect, abs=1e-9) and r.held_mass > 0
    assert r.holds_weight is (r.held_mass >= 0.15)
    d = r.to_dict()
    assert d["held_mass"] == r.held_mass and d["mass"] == r.mass


def test_hold_weight_makes_the_planner_require_the_weight():
    # the seed's rule (force closure) takes a rim grasp of can_waist that holds 0.02 kg of its
    # 0.15 kg at 5 N; with planner.hold_weight the search goes on to one that holds the can
    seed_rule = plan("experiments/scenarios/can_waist.yaml")
    assert seed_rule.success and seed_rule.holds_weight is False
    held = plan("experiments/scenarios/can_waist.yaml", {"planner": {"hold_weight": True}})
    assert held.success and held.holds_weight is True and held.held_mass >= 0.15
    assert held.attempts > seed_rule.attempts
    assert held.counts.get("rejected_weight_not_held", 0) > 0


def test_hold_weight_must_be_a_boolean():
    from graspbench.exceptions import ConfigError
    from graspbench.planner.scenario import load_scenario

    with pytest.raises(ConfigError, match="planner.hold_weight must be true or false, got 1"):
        load_scenario("experiments/scenarios/can_waist.yaml", ["planner.hold_weight=1"])
