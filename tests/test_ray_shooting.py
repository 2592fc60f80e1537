"""Ray shooting (Liu 1999; Zheng & Qian 2005): one LP from the centroid through the origin."""

from __future__ import annotations

import numpy as np
import pytest

import graspbench as gb
from graspbench.methods.ray_shooting import shoot_ray, stability_index


def test_ray_exit_on_a_known_hull() -> None:
    # the cube [-1, 2]^6 seen from P = (1, ..., 1): the ray P + t (0 - P) leaves at -1, t* = 2
    corners = np.array(np.meshgrid(*[[-1.0, 2.0]] * 6)).reshape(6, -1).T
    status, t_star, weights = shoot_ray(corners, np.ones(6))
    assert status == "optimal"
    assert t_star == pytest.approx(2.0)
    assert weights is not None
    assert np.allclose(corners.T @ weights, -np.ones(6))


def test_stability_index_sign_and_range() -> None:
    assert stability_index(2.0) == pytest.approx(0.5)
    assert stability_index(1.0) == 0.0
    assert stability_index(0.5) == pytest.approx(-1.0)
    assert stability_index(0.0) == -np.inf


def test_symmetric_tripod_has_its_centroid_at_the_origin() -> None:
    th = 2 * np.pi * np.arange(3) / 3
    p = np.c_[np.cos(th), np.sin(th), np.zeros(3)] * 0.05
    q = gb.evaluate(gb.ContactSet(p, -p, friction=0.5), "ray_shooting")
    # t* is capped at t_max when P = 0: the index is then ~1
    assert q.force_closure and q.margin == pytest.approx(1.0, abs=1e-6)


def test_same_verdict_as_the_l1_hull_on_random_grasps() -> None:
    rng = np.random.default_rng(11)
    agree = 0
    for _ in range(30):
        p = rng.normal(size=(4, 3))
        p /= np.linalg.norm(p, axis=1, keepdims=True)
        cs = gb.ContactSet(0.05 * p, -p + 0.3 * rng.normal(size=(4, 3)), friction=0.5)
        hull = gb.evaluate(cs, "l1_hull")
        if abs(hull.margin) < 1e-7:
            continue
        assert gb.evaluate(cs, "ray_shooting").force_closure == hull.force_closure
        agree += 1
    assert agree >= 25


def test_flat_hull_with_the_origin_inside_is_not_closure() -> None:
    # four frictionless contacts in a plane: the wrenches span (f_x, f_y, tau_z) only, the
    # origin is inside their flat hull (t* > 1) but the hull has no interior (Zheng & Qian)
    th = np.pi / 2 * np.arange(4) + 0.3
    p = np.c_[np.cos(th), np.sin(th), np.zeros(4)] * 0.05
    tilt = np.array([1.0, -1.0, 1.0, -1.0])[:, None]  # torques of both signs about z
    n = -p + 0.02 * tilt * np.c_[np.sin(th), -np.cos(th), np.zeros(4)]
    cs = gb.ContactSet(p, n, friction=0.0)
    q = gb.evaluate(cs, "ray_shooting")
    assert q.extras["t_star"] > 1.0
    assert not q.force_closure and q.status == "rank_deficient" and q.margin <= 0.0


def test_edges_option_is_checked() -> None:
    p = np.eye(3) * 0.05
    with pytest.raises(gb.OptionError, match="edges"):
        gb.evaluate(gb.ContactSet(p, -p), "ray_shooting", edges=2)
