"""The same config gives the same verdict columns on every executor."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd
import pytest
import yaml
from rich.console import Console

from graspbench.harness.config import ExecutorConfig
from graspbench.harness.executors import map_tasks
from graspbench.harness.runner import run_experiment

VERDICTS = ["case", "method", "settings", "force_closure", "margin", "status",
            "exact_force_closure", "exact_margin", "exact_status", "exact_eps_l1",
            "exact_eps_linf"]  # fmt: skip


def _run(tmp_path: Path, kind: str) -> pd.DataFrame:
    config = {
        "name": f"exec-{kind}",
        "seed": 5,
        "dataset": {"kind": "mixture", "parts": [{"kind": "random", "n": 12},
                                                  {"kind": "boundary", "n": 2}]},
        "methods": [{"name": "socp"}],
        "timing": {"repeats": 1, "time_limit": 60.0},
        "ground_truth": {"epsilon_norms": ["l1"]},
        "executor": {"kind": kind, "workers": 2, "chunk": 5},
        "output": {"dir": str(tmp_path / kind), "figures": False},
    }  # fmt: skip
    cfg = tmp_path / f"{kind}.yaml"
    cfg.write_text(yaml.safe_dump(config))
    outcome = run_experiment(cfg, console=Console(quiet=True), progress=False, report=False)
    return outcome.frame[VERDICTS]


@pytest.mark.slow
def test_processes_and_local_give_identical_verdicts(tmp_path: Path) -> None:
    # dask's labels against local ones: tests/test_planner_dataset.py, on a real scheduler
    local = _run(tmp_path, "local")
    assert len(local) == 16
    assert local["exact_force_closure"].notna().all()
    pd.testing.assert_frame_equal(local, _run(tmp_path, "processes"))


def test_a_local_dask_cluster_maps_every_task() -> None:
    # no scheduler address: a LocalCluster of worker processes, closed afterwards (the task is
    # a builtin, so a worker imports nothing of ours: the harness's tasks run on a real
    # scheduler in tests/test_planner_dataset.py)
    config = ExecutorConfig(kind="dask", workers=1)
    assert sorted(map_tasks(math.isqrt, [81, 4, 49, 0], config)) == [0, 2, 7, 9]
