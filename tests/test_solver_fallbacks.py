"""Each check gives up only after its documented fallback; the grasps that needed one.

- ``ray_shooting``: HiGHS ending without an answer under the cap ``t <= 1e9`` is retried with
  ``t <= 1e4`` (the failure is injected: which LPs HiGHS leaves "Unknown" depends on its build).
- ``l1_hull`` / ``linf_hull``: a qhull topology error under ``Qt Qx`` (QH6271 "dupridge") is
  retried joggled and checked against the original points (the error is injected the same way);
  the epsilon must equal ``borst``'s with the same polyhedral cones to 1e-8.
- ``linf_hull``'s strict-inside test has a tolerance: a grasp whose origin is on a facet up to
  rounding (qhull reads the facet offset as +5.6e-17) is not force closure.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from scipy.spatial import QhullError

import graspbench as gb
from graspbench.methods import _hull, ray_shooting


def _axis_points() -> np.ndarray:
    return np.vstack([np.eye(3), -np.eye(3)])


def _sphere_six(mu: float = 1.0, torsion: float = 0.001) -> gb.ContactSet:
    """Soft fingers at the 6 axis points of a 5 cm sphere, inward normals."""
    axes = _axis_points()
    return gb.ContactSet(axes * 0.05, -axes, friction=mu, model="soft", torsional_friction=torsion)


def _box_six() -> gb.ContactSet:
    """Soft fingers at the centres of the 6 faces of a 10 x 8 x 6 cm box, mu 0.5, mu_t 5 mm."""
    axes = _axis_points()
    half = np.array([0.05, 0.04, 0.03])
    positions = axes * np.tile(half, 2)[:, None]
    return gb.ContactSet(positions, -axes, friction=0.5, model="soft", torsional_friction=0.005)


def _failing_first_solve(monkeypatch: pytest.MonkeyPatch) -> list[float]:
    """HiGHS answers nothing while the cap on t is above 1e4; the caps tried are recorded."""
    real = ray_shooting.shoot_ray
    caps: list[float] = []

    def shoot(points: np.ndarray, origin: np.ndarray, t_max: float = 1e9) -> Any:
        caps.append(t_max)
        if t_max > 1e4:
            return "solver_failed", float("nan"), None
        return real(points, origin, t_max)

    monkeypatch.setattr(ray_shooting, "shoot_ray", shoot)
    return caps


def test_ray_shooting_retries_with_the_smaller_cap(monkeypatch: pytest.MonkeyPatch) -> None:
    caps = _failing_first_solve(monkeypatch)
    q = gb.evaluate(_sphere_six(), "ray_shooting", edges=16)
    assert caps == [1e9, 1e4]
    assert q.status == "optimal" and q.force_closure
    # the centroid is the origin: t* reaches the retry's cap, sigma = 1 - 1/1e4
    assert q.margin == pytest.approx(1.0 - 1e-4, abs=1e-12)
    assert q.extras["fallback"] == {"first_status": "solver_failed", "t_max": 1e4}
    assert gb.evaluate(_sphere_six(), "socp").force_closure


def test_ray_shooting_gives_up_only_after_the_retry(monkeypatch: pytest.MonkeyPatch) -> None:
    caps: list[float] = []

    def shoot(points: np.ndarray, origin: np.ndarray, t_max: float = 1e9) -> Any:
        caps.append(t_max)
        return "solver_failed", float("nan"), None

    monkeypatch.setattr(ray_shooting, "shoot_ray", shoot)
    q = gb.evaluate(_sphere_six(), "ray_shooting", edges=16)
    assert caps == [1e9, 1e4]
    assert q.status == "solver_failed" and not q.force_closure and np.isnan(q.margin)


def _dupridge_under_exact_merges(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """qhull raises its dupridge topology error whenever it is asked for ``Qt Qx``."""
    real = _hull.ConvexHull
    calls: list[str] = []

    def hull(points: np.ndarray, qhull_options: str | None = None) -> Any:
        calls.append(str(qhull_options))
        if qhull_options == _hull.QHULL_OPTIONS:
            raise QhullError("QH6271 qhull topology error (qh_check_dupridge): wide merge")
        return real(points, qhull_options=qhull_options)

    monkeypatch.setattr(_hull, "ConvexHull", hull)
    return calls


def test_l1_hull_falls_back_to_a_checked_joggled_hull(monkeypatch: pytest.MonkeyPatch) -> None:
    cs = _box_six()
    exact = gb.evaluate(cs, "borst", edges=8)  # the same polytope, without qhull
    calls = _dupridge_under_exact_merges(monkeypatch)
    q = gb.evaluate(cs, "l1_hull")
    assert calls == ["Qt Qx", "QJ"]
    assert q.status == "optimal" and q.force_closure
    assert q.margin == pytest.approx(exact.margin, abs=1e-8)
    assert q.margin == pytest.approx(0.302388, abs=1e-6)
    assert q.extras["fallback"]["options"] == "QJ"
    assert q.extras["fallback"]["offset_change"] < 1e-8


def test_linf_hull_falls_back_too(monkeypatch: pytest.MonkeyPatch) -> None:
    cs = gb.ContactSet(_axis_points()[:4] * 0.05, -_axis_points()[:4], friction=0.5, model="point")
    plain = gb.evaluate(cs, "linf_hull", edges=4)
    _dupridge_under_exact_merges(monkeypatch)
    q = gb.evaluate(cs, "linf_hull", edges=4)
    assert q.force_closure == plain.force_closure
    assert q.margin == pytest.approx(plain.margin, abs=1e-8)
    assert q.extras["fallback"]["options"] == "QJ"


def test_hull_fallback_gives_up_when_the_joggled_facets_are_off(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    _dupridge_under_exact_merges(monkeypatch)
    monkeypatch.setattr(_hull, "JOGGLE_TOL", 0.0)  # no joggled facet can pass the check
    with pytest.raises(gb.SolverError, match="QH6271.*joggled"):
        gb.evaluate(_box_six(), "l1_hull")


#: three point contacts (mu 0.5) whose L-inf hull with 4 edges has the origin on a facet:
#: qhull reads that facet's offset as -5.6e-17, an epsilon of +5.6e-17 without the tolerance
_ON_A_FACET = (
    [
        [0.028852999431870082, -0.038492658359504016, 0.01363156910274862],
        [0.042864497583433206, -0.022471099723626167, -0.012557249863353713],
        [-0.008317344904524456, 0.042408764192825674, 0.025145943875235395],
    ],
    [
        [-0.6515229614169922, -0.6969568466426864, 0.29961472704844744],
        [-0.39123426735247063, 0.8225096636045477, 0.41281182314259046],
        [0.49805784615943155, -0.8197104387826688, -0.28286600790790095],
    ],
)


def test_linf_hull_origin_on_a_facet_up_to_rounding_is_not_closure() -> None:
    cs = gb.ContactSet(*_ON_A_FACET, friction=0.5)
    q = gb.evaluate(cs, "linf_hull", edges=4)
    assert q.extras["rank"] == 6
    assert not q.force_closure and q.margin == 0.0
    # the raw facet reading that the tolerance absorbs
    from graspbench.methods.linf_hull import minkowski_points
    from graspbench.wrench import primitive_wrenches

    points = minkowski_points(primitive_wrenches(cs, 4))
    hull = _hull.convex_hull(points)
    assert hull is not None
    assert 0.0 < _hull.inside_epsilon(hull) <= _hull.inside_tolerance(points)
    assert not gb.evaluate(cs, "socp").force_closure
