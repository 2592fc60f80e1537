"""qp_distance: signed distance to the polyhedral L1 wrench space, every qpsolvers backend."""

from __future__ import annotations

import numpy as np
import pytest
import qpsolvers

import graspbench as gb
from graspbench.methods import qp_distance
from graspbench.methods.qp_distance import SOLVERS


def _grasp(seed: int, tilt: float) -> gb.ContactSet:
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(4, 3))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    return gb.ContactSet(0.05 * p, -p + tilt * rng.normal(size=(4, 3)), friction=0.5)


def _mixed_grasps() -> list[gb.ContactSet]:
    inside, outside = [], []
    seed = 0
    while len(inside) < 2 or len(outside) < 2:
        cs = _grasp(seed, 0.4)
        seed += 1
        margin = gb.evaluate(cs, "l1_hull").margin
        if margin > 1e-3 and len(inside) < 2:
            inside.append(cs)
        elif margin < -1e-3 and len(outside) < 2:
            outside.append(cs)
    return inside + outside


GRASPS = _mixed_grasps()


def test_installed_backends_are_all_used() -> None:
    assert set(SOLVERS) >= {"clarabel", "daqp", "quadprog"}
    assert "osqp" not in SOLVERS  # documented: does not converge on the axis LPs


@pytest.mark.parametrize("cs", GRASPS, ids=["in0", "in1", "out0", "out1"])
def test_every_backend_gives_the_same_answer(cs: gb.ContactSet) -> None:
    results = [gb.evaluate(cs, "qp_distance", solver=s) for s in SOLVERS]
    assert {q.status for q in results} <= {"optimal", "inaccurate"}
    assert len({q.force_closure for q in results}) == 1
    margins = np.array([q.margin for q in results])
    assert np.ptp(margins) < 1e-5
    hull = gb.evaluate(cs, "l1_hull")
    assert results[0].force_closure == hull.force_closure
    if not hull.force_closure:
        # outside: minus the exact distance to the same hull
        assert margins == pytest.approx(hull.margin, abs=1e-5)
    else:
        # inside: the cross-polytope radius r* lies in [epsilon, sqrt(6) epsilon]
        assert hull.margin - 1e-6 <= margins.min()
        assert margins.max() <= np.sqrt(6.0) * hull.margin + 1e-6


def test_cross_polytope_radius_on_a_symmetric_set() -> None:
    # points +-e_k scaled by 2: the hull is the cross-polytope of radius 2 itself
    w = np.vstack([2.0 * np.eye(6), -2.0 * np.eye(6)])
    for solver in SOLVERS:
        r, _ = qp_distance.axis_margin(w, solver)
        assert r == pytest.approx(2.0, abs=1e-6)
        found = qp_distance.hull_distance(w + 3.0 * np.eye(6)[0], solver)
        assert found is not None and found[0] == pytest.approx(1.0, abs=1e-5)


def test_rank_deficient_grasp() -> None:
    p = np.array([[0.05, 0.0, 0.0], [-0.05, 0.0, 0.0]])
    q = gb.evaluate(gb.ContactSet(p, -p, friction=0.5), "qp_distance")
    assert not q.force_closure and q.status == "rank_deficient" and q.margin <= 0.0


def test_unknown_backend_lists_the_installed_ones() -> None:
    with pytest.raises(gb.OptionError, match="clarabel"):
        gb.evaluate(GRASPS[0], "qp_distance", solver="osqp")
    with pytest.raises(gb.OptionError, match="edges"):
        gb.evaluate(GRASPS[0], "qp_distance", edges=1)


def test_backend_errors_are_translated(monkeypatch: pytest.MonkeyPatch) -> None:
    def boom(*args: object, **kwargs: object) -> None:
        raise qpsolvers.SolverError("backend exploded")

    monkeypatch.setattr(qpsolvers, "solve_problem", boom)
    with pytest.raises(gb.SolverError, match="exploded") as info:
        gb.evaluate(GRASPS[0], "qp_distance")
    assert isinstance(info.value.__cause__, qpsolvers.SolverError)


def test_backend_without_a_solution_is_a_failure_not_a_pass(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    def nothing(problem: qpsolvers.Problem, **kwargs: object) -> qpsolvers.Solution:
        return qpsolvers.Solution(problem)  # found is None, x is None

    monkeypatch.setattr(qpsolvers, "solve_problem", nothing)
    q = gb.evaluate(GRASPS[0], "qp_distance")
    assert not q.force_closure and q.status == "solver_failed" and np.isnan(q.margin)
