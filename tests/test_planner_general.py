"""The general planner experiment: its scenes span the tables and shelves a humanoid meets, and
the low ones are reached by squatting, balanced, with the squat measured from standing."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

import graspbench.robots as robots
from graspbench.planner.dataset import load_experiment, scenario_path
from graspbench.planner.planner import plan
from graspbench.planner.scenario import load_scenario

EXPERIMENTS = [
    "experiments/planner_general.yaml",
    "experiments/scenarios/heldout/planner_heldout.yaml",
    "experiments/scenarios/heldout2/planner_heldout2.yaml",
    "experiments/scenarios/heldout3/planner_heldout3.yaml",
    "experiments/scenarios/heldout4/planner_heldout4.yaml",
    "experiments/scenarios/heldout5/planner_heldout5.yaml",
    "experiments/scenarios/heldout6/planner_heldout6.yaml",
    "experiments/scenarios/heldout7/planner_heldout7.yaml",
    "experiments/scenarios/heldout8/planner_heldout8.yaml",
    "experiments/scenarios/heldout9/planner_heldout9.yaml",
    "experiments/scenarios/heldout10/planner_heldout10.yaml",
    "experiments/scenarios/heldout11/planner_heldout11.yaml",
    "experiments/scenarios/heldout12/planner_heldout12.yaml",
    "experiments/scenarios/heldout13/planner_heldout13.yaml",
    "experiments/scenarios/heldout14/planner_heldout14.yaml",
    "experiments/scenarios/heldout15/planner_heldout15.yaml",
    "experiments/scenarios/heldout16/planner_heldout16.yaml",
    "experiments/scenarios/heldout17/planner_heldout17.yaml",
    "experiments/scenarios/heldout18/planner_heldout18.yaml",
    "experiments/scenarios/heldout19/planner_heldout19.yaml",
    "experiments/scenarios/heldout20/planner_heldout20.yaml",
    "experiments/scenarios/heldout21/planner_heldout21.yaml",
    "experiments/scenarios/heldout22/planner_heldout22.yaml",
    "experiments/scenarios/heldout23/planner_heldout23.yaml",
    "experiments/scenarios/heldout24/planner_heldout24.yaml",
    "experiments/scenarios/heldout25/planner_heldout25.yaml",
    "experiments/scenarios/heldout26/planner_heldout26.yaml",
    "experiments/scenarios/heldout27/planner_heldout27.yaml",
    "experiments/scenarios/heldout28/planner_heldout28.yaml",
    "experiments/scenarios/heldout29/planner_heldout29.yaml",
    "experiments/scenarios/heldout30/planner_heldout30.yaml",
    "experiments/scenarios/heldout31/planner_heldout31.yaml",
    "experiments/scenarios/heldout32/planner_heldout32.yaml",
    "experiments/scenarios/heldout33/planner_heldout33.yaml",
    "experiments/scenarios/heldout34/planner_heldout34.yaml",
    "experiments/scenarios/heldout35/planner_heldout35.yaml",
    "experiments/scenarios/heldout36/planner_heldout36.yaml",
    "experiments/scenarios/heldout37/planner_heldout37.yaml",
    "experiments/scenarios/heldout38/planner_heldout38.yaml",
    "experiments/scenarios/heldout39/planner_heldout39.yaml",
    "experiments/scenarios/heldout40/planner_heldout40.yaml",
    "experiments/scenarios/heldout41/planner_heldout41.yaml",
    "experiments/scenarios/heldout42/planner_heldout42.yaml",
    "experiments/scenarios/heldout43/planner_heldout43.yaml",
    "experiments/scenarios/heldout44/planner_heldout44.yaml",
    "experiments/scenarios/heldout45/planner_heldout45.yaml",
    "experiments/scenarios/heldout46/planner_heldout46.yaml",
    "experiments/scenarios/heldout47/planner_heldout47.yaml",
    "experiments/scenarios/heldout48/planner_heldout48.yaml",
    "experiments/scenarios/heldout49/planner_heldout49.yaml",
    "experiments/scenarios/heldout50/planner_heldout50.yaml",
]


def _scenarios(path: str) -> list[dict]:
    cfg = load_experiment(path)
    folder = Path(path).resolve().parent
    return [load_scenario(scenario_path(s, folder)) for s in cfg["dataset"]["scenarios"]]


def _heights(scenes: list[dict]) -> tuple[list[float], list[float]]:
    tables = [s["environment"]["height"] for s in scenes if s["environment"]["kind"] == "table"]
    shelves = [
        s["environment"]["shelf_height"] for s in scenes if s["environment"]["kind"] == "fridge"
    ]
    return tables, shelves


@pytest.mark.parametrize("path", EXPERIMENTS)
def test_scenes_load_with_unique_names_within_the_heights(path):
    scenes = _scenarios(path)
    names = [s["name"] for s in scenes]
    assert len(set(names)) == len(names) >= 12
    tables, shelves = _heights(scenes)
    # the ranges: tables 0.4-1.1 m, shelves 0.4-1.2 m
    assert tables and 0.4 <= min(tables) and max(tables) <= 1.1
    assert shelves and 0.4 <= min(shelves) and max(shelves) <= 1.2


def test_the_sets_together_span_the_heights():
    # each random set draws its heights (heldout30's lowest table is 0.511 m); together they
    # reach both ends of both ranges
    tables, shelves = map(list, zip(*(_heights(_scenarios(p)) for p in EXPERIMENTS), strict=True))
    low = [min(t) for t in tables]
    assert min(low) <= 0.41 and min(min(s) for s in shelves) <= 0.41
    assert max(max(t) for t in tables) >= 1.09 and max(max(s) for s in shelves) >= 1.19


def test_general_experiment_uses_every_check_and_the_exact_acceptance():
    cfg = load_experiment("experiments/planner_general.yaml")
    assert cfg["methods"] == "all"
    assert cfg["dataset"]["set"]["planner"]["accept"] == "exact"
    # no held-out scene is among those developed on, nor among an earlier held-out set's: the
    # same object (its mesh's bytes, mass), pose and environment, whatever the scene's name (two
    # sets drew different scenes that are both named 03_revolved_table093)
    seen: set[tuple] = set()
    for path in EXPERIMENTS:
        scenes = {_identity(s) for s in _scenarios(path)}
        assert not seen & scenes, path
        seen |= scenes


def _identity(scene: dict) -> tuple:
    obj = scene["object"]
    mesh = Path(obj["name"])
    shape = hashlib.sha256(mesh.read_bytes()).hexdigest() if mesh.is_file() else obj["name"]
    return (shape, obj.get("mass"), tuple(obj["xy"]), obj.get("yaw"),
            json.dumps(scene["environment"], sort_keys=True))  # fmt: skip


def test_a_can_on_a_coffee_table_is_grasped_by_squatting():
    r = plan("experiments/scenarios/can_table040.yaml", method="socp")
    assert r.success and r.fallback == "squat", r.message
    assert r.exact_force_closure
    talos = robots.load("talos_hdh")
    iz = talos.model.idx_qs[talos.model.getJointId("root_joint")] + 2
    # the pelvis drop from the standing posture, not from the IK's (squatting) start
    assert r.squat == pytest.approx(talos.q0[iz] - r.q[iz], abs=1e-9)
    assert r.squat > 0.15
    assert r.balance_margin is not None and r.balance_margin >= 0.0
