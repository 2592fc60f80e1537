"""Static balance: the centre of mass over the support polygon of Talos's soles."""

from __future__ import annotations

import numpy as np
import pytest

import graspbench.robots as robots
from graspbench.exceptions import ModelError
from graspbench.planner.planner import plan
from graspbench.robots import balance, ik


@pytest.fixture(scope="module")
def talos():
    return robots.load("talos_hdh")


def test_sole_rectangle_comes_from_the_foot_mesh(talos):
    corners = balance.sole_corners(talos, "left")
    length, width = np.ptp(corners, axis=0)
    assert length == pytest.approx(0.221, abs=0.002) and width == pytest.approx(0.134, abs=0.002)
    np.testing.assert_allclose(balance.sole_corners(talos, "right"), corners, atol=1e-6)


def test_half_sitting_support_polygon_and_margin(talos):
    poly = balance.support_polygon(talos, talos.q0)
    assert poly.shape == (4, 2)  # two parallel soles side by side: one rectangle
    x0, y0 = poly.min(axis=0)
    x1, y1 = poly.max(axis=0)
    feet_y = [talos.frame_pose(talos.q0, f)[1, 3] for f in talos.feet.values()]
    assert y1 - y0 == pytest.approx(max(feet_y) - min(feet_y) + 0.134, abs=0.003)
    com = balance.center_of_mass(talos, talos.q0)
    assert 0.8 < com[2] < 1.0  # a standing humanoid's pelvis height
    # the margin is the centre of mass's distance to the nearest edge of that rectangle
    expected = min(com[0] - x0, x1 - com[0], com[1] - y0, y1 - com[1])
    assert balance.balance_margin(talos, talos.q0) == pytest.approx(expected, abs=1e-9)


def test_margin_is_invariant_to_moving_the_whole_robot(talos):
    q = talos.q0.copy()
    q[:2] += [0.7, -0.4]  # free-flyer x, y: robot and feet move together
    assert balance.balance_margin(talos, q) == pytest.approx(
        balance.balance_margin(talos, talos.q0), abs=1e-9
    )


def test_margin_outside_is_minus_the_distance(talos, monkeypatch):
    poly = balance.support_polygon(talos, talos.q0)
    corner = poly[np.argmax(poly.sum(axis=1))]  # the front-left corner (largest x + y)
    monkeypatch.setattr(balance, "center_of_mass", lambda *a: np.r_[corner + [0.03, 0.04], 0])
    assert balance.balance_margin(talos, talos.q0) == pytest.approx(-0.05, abs=1e-9)


def test_robots_without_feet_are_refused():
    with pytest.raises(ModelError, match="no feet"):
        balance.balance_margin(robots.load("floating_hdh"), robots.load("floating_hdh").q0)


def test_whole_body_ik_requires_balance_and_reports_it(talos):
    palm = talos.frame_pose(talos.q0, talos.palm_frame)
    target = palm.copy()
    target[:3, 3] += [0.05, 0.0, -0.2]
    res = ik.whole_body_ik(talos, talos.q0, target, restarts=3)
    assert res.success and res.extras["balanced"]
    margin = res.extras["balance_margin"]
    assert margin == pytest.approx(balance.balance_margin(talos, res.q), abs=1e-12) and margin > 0
    # a margin no polygon of these soles has: the balance constraint stops the IK, and the
    # diagnosis measures it (relaxing the balance, not the joint limits, reaches the pose)
    strict = ik.whole_body_ik(
        talos, talos.q0, target, restarts=0, min_balance_margin=1.0, diagnose=True
    )
    assert not strict.success and not strict.extras["balanced"]
    assert strict.position_error > 0.1
    assert "stopped by balance" in strict.extras["limit"]
    assert "joint limits" not in strict.extras["limit"]


def test_payload_joins_the_centre_of_mass(talos):
    com = balance.center_of_mass(talos, talos.q0)
    total = float(talos.data.mass[0])
    point = np.array([0.6, -0.2, 0.8])
    held = balance.center_of_mass(talos, talos.q0, (2.0, point))
    np.testing.assert_allclose(held, (total * com + 2.0 * point) / (total + 2.0), atol=1e-12)
    assert balance.balance_margin(talos, talos.q0, payload=(2.0, point)) < balance.balance_margin(
        talos, talos.q0
    )
    with pytest.raises(ModelError, match="payload"):
        balance.center_of_mass(talos, talos.q0, (-1.0, point))


def test_whole_body_ik_balances_a_heavy_payload(talos):
    palm = talos.frame_pose(talos.q0, talos.palm_frame)
    target = palm.copy()
    target[:3, 3] += [0.15, 0.0, -0.25]
    payload = (8.0, target[:3, 3])  # an 8 kg object held far in front
    res = ik.whole_body_ik(talos, talos.q0, target, restarts=3, payload=payload)
    assert res.success
    # balanced with the object counted, and the same margin recomputed independently
    assert res.extras["balance_margin"] == pytest.approx(
        balance.balance_margin(talos, res.q, payload=payload), abs=1e-12
    )
    assert res.extras["balance_margin"] >= 0.0
    light = ik.whole_body_ik(talos, talos.q0, target, restarts=3)
    # without the object the robot leans further forward: its own centre of mass is ahead
    assert balance.center_of_mass(talos, light.q)[0] > balance.center_of_mass(talos, res.q)[0]


# the vase plans at the arm level (envelope3 on its top): no whole-body level to check there
@pytest.mark.parametrize("name", ["can_heavy", "fridge_bottle", "can_table040"])
def test_whole_body_plans_stand_balanced(name):
    r = plan(f"experiments/scenarios/{name}.yaml")
    assert r.success and r.fallback in ("waist", "squat")
    assert r.balance_margin is not None and r.balance_margin >= 0.0
    assert r.to_dict()["balance_margin"] == r.balance_margin


def test_the_polygon_edges_are_made_once_and_as_before(talos):
    # support_halfplanes and balance_margin share one cached set of edges per polygon: the same
    # numbers as computing them at every query, and read-only (every query at those feet shares
    # them)
    rng = np.random.default_rng(5)
    for _ in range(6):
        q = talos.q0.copy()
        root = talos.model.idx_qs[talos.model.getJointId("root_joint")]
        q[root : root + 2] += rng.uniform(-0.3, 0.3, 2)
        poly = balance.support_polygon(talos, q)
        edges = np.roll(poly, -1, axis=0) - poly
        out = np.c_[edges[:, 1], -edges[:, 0]] / np.linalg.norm(edges, axis=1)[:, None]
        a, b = balance.support_halfplanes(talos, q)
        assert a.tobytes() == out.tobytes()
        assert b.tobytes() == np.einsum("ij,ij->i", out, poly).tobytes()
        assert not a.flags.writeable and not b.flags.writeable
        c = balance.center_of_mass(talos, q)[:2] + rng.uniform(-0.2, 0.2, 2)
        inward = -out
        signed = np.einsum("ij,ij->i", c - poly, inward)
        margin = balance.balance_margin(talos, q, com=np.r_[c, 0.0])
        if np.all(signed >= 0.0):
            assert margin == float(signed.min())
        else:
            assert margin < 0.0
