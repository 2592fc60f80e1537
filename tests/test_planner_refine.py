"""The optional casadi refinement of the ellipsoid margin (graspbench/planner/refine.py)."""

from __future__ import annotations

from pathlib import Path

import casadi as ca
import numpy as np
import pandas as pd
import pytest
import trimesh

import graspbench.methods as methods
from graspbench.planner.dataset import run_experiment
from graspbench.planner.planner import build_world, plan
from graspbench.planner.refine import margin_expression
from graspbench.planner.scenario import load_scenario
from graspbench.robots import collision

SCENARIOS = Path(__file__).resolve().parents[1] / "experiments" / "scenarios"


def path(name: str) -> str:
    return str(SCENARIOS / f"{name}.yaml")


@pytest.fixture(scope="module")
def waist():
    return plan(path("can_waist")), plan(path("can_waist"), ["planner.refine=true"])


def test_refinement_raises_the_margin_and_keeps_an_exact_grasp(waist):
    off, on = waist
    info = on.refinement
    assert info is not None and info["kept"], info
    assert info["margin_before"] == pytest.approx(off.margin, abs=1e-12)
    assert info["margin_after"] > info["margin_before"]
    assert on.margin == pytest.approx(info["margin_after"], abs=1e-12)
    assert on.force_closure and on.exact_force_closure
    assert methods.evaluate(on.contacts, "socp").force_closure
    assert 0.0 < info["moved_mm"] <= 5.0 + 1e-6
    assert "refine_s" in on.timings and on.to_dict()["refinement"]["kept"] is True


def test_refined_contacts_stay_on_the_surface_with_the_link_there(waist):
    _, on = waist
    world = build_world(load_scenario(path("can_waist")))
    _, dist, _ = trimesh.proximity.closest_point(world["object"].mesh, on.contacts.positions)
    assert np.max(dist) < 2e-3
    for c in on.found:
        geoms = collision.link_geometries(world["robot"], on.q, [c.link])
        near = min(
            float(trimesh.proximity.closest_point(g.obj.world_mesh(), c.point[None])[1][0])
            for g in geoms
        )
        assert near < 2e-3, c.link


def test_refine_off_is_the_unchanged_result(waist):
    off, on = waist
    assert off.refinement is None and "refine_s" not in off.timings
    again = plan(path("can_waist"), ["planner.refine=false"])
    np.testing.assert_array_equal(again.contacts.positions, off.contacts.positions)
    np.testing.assert_array_equal(again.q, off.q)
    assert again.margin == off.margin
    assert not np.allclose(on.contacts.positions, off.contacts.positions)


def test_a_rejected_refinement_keeps_the_original_and_says_why():
    # can_waist at seed 1: no refinement within 5 mm raises the margin (found by trying
    # seeds 0-5 of the seed scenes; most refinements are kept)
    off = plan(path("can_waist"), ["planner.seed=1"])
    on = plan(path("can_waist"), ["planner.refine=true", "planner.seed=1"])
    info = on.refinement
    assert info is not None and not info["kept"]
    assert info["reason"] and len(info["tries"]) == 4  # 5 mm halved three times
    np.testing.assert_array_equal(on.contacts.positions, off.contacts.positions)
    assert on.margin == off.margin and on.exact_force_closure


@pytest.mark.parametrize("variant", ["one", "two"])
def test_casadi_margin_equals_the_check(waist, variant):
    cs = waist[0].contacts
    opts = methods.resolve_options("ellipsoid", {"variant": variant, "threshold": 0.01})
    q = methods.evaluate(cs, "ellipsoid", **opts)
    expr = margin_expression(ca.DM(cs.positions.T), cs, opts, q.extras.get("combination"))
    assert float(ca.evalf(expr)) == pytest.approx(q.margin, rel=1e-9, abs=1e-9)


def test_planner_experiment_reports_what_refinement_gains(tmp_path):
    table = run_experiment(
        "experiments/planner_refine.yaml",
        ["dataset.scenarios=[experiments/scenarios/can_waist.yaml]", "dataset.poses=1"],
        out=tmp_path / "refine",
    )
    assert "refined_kept" in table and "median_margin_gain" in table
    rows = pd.read_csv(tmp_path / "refine.csv")
    assert len(rows) == 1 and bool(rows["success"][0])
    # the can_waist grasp is refined and kept (see test above): a positive gain, time recorded
    assert bool(rows["refine_kept"][0]) and rows["refine_gain"][0] > 0
    assert rows["refine_s"][0] > 0
