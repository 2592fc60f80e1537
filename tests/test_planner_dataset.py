"""Planner-made grasps for the harness, the planner experiment and the ``plan`` command."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
import pytest

import graspbench as gb
from graspbench.cli import main
from graspbench.exceptions import ConfigError
from graspbench.planner.dataset import (
    load_experiment,
    planner_cases,
    run_experiment,
    scenario_path,
)

CAN = "experiments/scenarios/can_waist.yaml"


def test_planner_cases_are_seeded_contact_sets():
    params = {"scenarios": [CAN], "poses": 2, "method": "socp"}
    cases = planner_cases(params, seed=3)
    again = planner_cases(params, seed=3)
    assert [c[0] for c in cases] == [c[0] for c in again]
    assert cases, "the planner found no grasp"
    for case_id, cs, info in cases:
        assert case_id.startswith("can_waist-")
        assert isinstance(cs, gb.ContactSet) and cs.m >= 3
        assert info["scenario"] == "can_waist" and info["planner_method"] == "socp"
        assert info["exact_force_closure"] is True
        assert gb.evaluate(cs, method="socp").force_closure
    assert cases[0][1].positions.tolist() == again[0][1].positions.tolist()
    with pytest.raises(ConfigError, match="unknown"):
        planner_cases({"scenario": [CAN]}, seed=0)
    with pytest.raises(ConfigError, match="poses"):
        planner_cases({"poses": 0}, seed=0)


def test_experiment_table_counts_false_accepts(tmp_path):
    out = tmp_path / "pm"
    text = run_experiment(
        "experiments/planner_methods.yaml",
        {"methods": ["socp", "ellipsoid"], "dataset": {"scenarios": [CAN], "poses": 1}},
        out=out,
    )
    assert "accepted_but_not_fc" in text
    rows = pd.read_csv(out.with_suffix(".csv"))
    assert sorted(rows["method"]) == ["ellipsoid", "socp"]
    socp = rows[rows["method"] == "socp"].iloc[0]
    assert bool(socp["success"]) and bool(socp["exact_force_closure"])
    with pytest.raises(ConfigError, match="unknown key"):
        load_experiment("experiments/planner_methods.yaml", ["bogus=1"])


def test_plan_command_writes_json(tmp_path, capsys):
    out = tmp_path / "r.json"
    code = main(["plan", CAN, "--method", "socp", "--set", "planner.seed=1", "--json", str(out)])
    assert code == 0
    doc = json.loads(out.read_text())
    assert doc["success"] and doc["method"] == "socp" and doc["exact_force_closure"]
    assert doc["style"].startswith("fingertip3") and doc["fallback"] == "arm"
    assert "can_waist: success" in capsys.readouterr().out
    assert main(["plan", "no/such.yaml"]) == 2


def test_scenario_paths_are_read_beside_the_experiment_file_first(tmp_path, monkeypatch):
    here = Path.cwd()
    (tmp_path / "scen.yaml").write_text("name: mine\n")
    assert scenario_path("scen.yaml", tmp_path) == tmp_path / "scen.yaml"
    assert scenario_path(CAN) == here / CAN  # the working directory next
    with pytest.raises(ConfigError, match=r"'nowhere.yaml' does not exist \(looked in: .*exp"):
        scenario_path("nowhere.yaml", tmp_path / "exp")
    # the committed experiment names its scenarios relative to itself: it runs from any folder
    monkeypatch.chdir(tmp_path)
    out = tmp_path / "pm"
    run_experiment(
        here / "experiments/planner_methods.yaml",
        {"methods": ["socp"], "dataset": {"poses": 1, "scenarios": ["scenarios/can_waist.yaml"]}},
        out=out,
    )
    rows = pd.read_csv(out.with_suffix(".csv"))
    assert rows["scenario"].tolist() == ["can_waist"] and bool(rows["success"].iloc[0])


def test_plan_command_names_a_file_it_cannot_write(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    code = main(["plan", CAN, "--method", "socp", "--json", str(blocker / "r.json")])
    assert code == 2
    err = capsys.readouterr().err
    assert err.startswith("graspbench plan: error:") and str(blocker) in err
    assert "Traceback" not in err
