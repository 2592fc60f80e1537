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


@pytest.fixture(scope="module")
def local_table(tmp_path_factory):
    """can_waist, one pose, socp and ellipsoid, on the local executor: (summary, rows)."""
    out = tmp_path_factory.mktemp("planner_local") / "pm"
    text = run_experiment(
        "experiments/planner_methods.yaml",
        {"methods": ["socp", "ellipsoid"], "dataset": {"scenarios": [CAN], "poses": 1}},
        out=out,
    )
    assert "executor local;" in text
    return text, pd.read_csv(out.with_suffix(".csv"))


def test_experiment_table_counts_false_accepts(local_table):
    text, rows = local_table
    assert "accepted_but_not_fc" in text
    assert sorted(rows["method"]) == ["ellipsoid", "socp"]
    socp = rows[rows["method"] == "socp"].iloc[0]
    assert bool(socp["success"]) and bool(socp["exact_force_closure"])
    assert 0.0 < socp["clearance_mm"] < 20.0 and pd.isna(socp["message"])  # a plan, no message
    # the summary: the exact-verified rate beside the success rate, and the median clearance
    line = next(x for x in text.splitlines() if x.startswith("| socp |"))
    header = next(x for x in text.splitlines() if x.startswith("| method |"))
    cells = dict(zip(header.strip("|").split(" | "), line.strip("|").split(" | "), strict=True))
    assert cells["exact_verified_95ci"].strip().startswith("100.0%")
    assert float(cells["median_clearance_mm"]) == pytest.approx(socp["clearance_mm"], rel=1e-2)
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


# --- the planner experiment on the harness's executors, and a real dask scheduler ---------------
VERDICT_COLUMNS = ["method", "scenario", "pose", "success", "style", "fallback", "checks",
                   "exact_force_closure", "error"]  # fmt: skip


@pytest.fixture(scope="module")
def dask_scheduler(tmp_path_factory):
    """A ``dask scheduler`` and one ``dask worker`` process (no nanny) on loopback; yields the
    address."""
    import subprocess
    import sys
    import time

    from distributed import Client

    folder = tmp_path_factory.mktemp("dask")
    info = folder / "scheduler.json"
    log = open(folder / "dask.log", "w")  # noqa: SIM115 - closed below
    common = ["--no-dashboard", "--scheduler-file", str(info)]
    scheduler = subprocess.Popen(
        [sys.executable, "-m", "dask", "scheduler", "--host", "127.0.0.1", "--port", "0", *common],
        stdout=log, stderr=log,
    )  # fmt: skip
    procs = [scheduler]
    try:
        deadline = time.monotonic() + 60
        while not info.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        assert info.exists(), "the dask scheduler did not start"
        worker = subprocess.Popen(
            [sys.executable, "-m", "dask", "worker", "--nworkers", "1", "--nthreads", "1",
             "--no-nanny", "--name", "w1", *common],
            stdout=log, stderr=log,
        )  # fmt: skip
        procs.append(worker)
        address = json.loads(info.read_text())["address"]
        assert address.startswith("tcp://127.0.0.1:")
        with Client(address, timeout=30) as client:
            client.wait_for_workers(1, timeout=60)
        yield address
    finally:
        # the worker has no nanny: a kill ends it at once (a graceful close waits for timeouts)
        for proc in reversed(procs):
            proc.kill()
        for proc in procs:
            proc.wait(timeout=30)
        log.close()


def test_planner_experiment_runs_on_a_real_dask_scheduler(tmp_path, dask_scheduler, local_table):
    """The same plan here and on a dask worker process: the same row (the processes executor is
    the harness's, tested with its labels)."""
    small = {"methods": ["socp"], "dataset": {"scenarios": [CAN], "poses": 1}}
    out = tmp_path / "dask"
    executor = {"kind": "dask", "address": dask_scheduler}
    text = run_experiment(
        "experiments/planner_methods.yaml", {**small, "executor": executor}, out=out
    )
    assert "executor dask;" in text and "success_95ci" in text
    remote = pd.read_csv(out.with_suffix(".csv"))
    local = local_table[1]
    local = local[local["method"] == "socp"].reset_index(drop=True)
    assert list(remote["method"]) == ["socp"] and (remote["total_s"] > 0).all()
    pd.testing.assert_frame_equal(local[VERDICT_COLUMNS], remote[VERDICT_COLUMNS])
    with pytest.raises(ConfigError, match=r"executor.kind: 'cloud' is invalid"):
        run_experiment("experiments/planner_methods.yaml", {**small, "executor": {"kind": "cloud"}})


def test_harness_labels_on_a_real_dask_scheduler(tmp_path, dask_scheduler):
    import yaml
    from rich.console import Console

    from graspbench.harness.runner import run_experiment as run_harness

    frames = []
    for executor in ({"kind": "local"}, {"kind": "dask", "address": dask_scheduler, "chunk": 2}):
        config = {
            "name": "labels", "seed": 5, "dataset": {"kind": "random", "n": 6},
            "methods": [{"name": "ellipsoid"}], "timing": {"repeats": 1},
            "ground_truth": {"epsilon_norms": ["l1"]}, "executor": executor,
            "output": {"dir": str(tmp_path / executor["kind"]), "figures": False},
        }  # fmt: skip
        cfg = tmp_path / f"{executor['kind']}.yaml"
        cfg.write_text(yaml.safe_dump(config))
        out = run_harness(cfg, console=Console(quiet=True), progress=False, report=False)
        frames.append(out.frame)
    cols = ["case", "exact_force_closure", "exact_margin", "exact_status", "exact_eps_l1"]
    assert frames[0]["exact_force_closure"].notna().all()
    pd.testing.assert_frame_equal(frames[0][cols], frames[1][cols])
