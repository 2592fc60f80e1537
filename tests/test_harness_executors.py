"""The same config gives the same verdict columns on every executor."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
import yaml
from rich.console import Console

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
        # one LocalCluster worker process: each costs a start-up and the imports
        "executor": {"kind": kind, "workers": 1 if kind == "dask" else 2, "chunk": 5},
        "output": {"dir": str(tmp_path / kind), "figures": False},
    }  # fmt: skip
    cfg = tmp_path / f"{kind}.yaml"
    cfg.write_text(yaml.safe_dump(config))
    outcome = run_experiment(cfg, console=Console(quiet=True), progress=False, report=False)
    return outcome.frame[VERDICTS]


@pytest.mark.slow
def test_dask_processes_and_local_give_identical_verdicts(tmp_path: Path) -> None:
    local = _run(tmp_path, "local")
    assert len(local) == 16
    assert local["exact_force_closure"].notna().all()
    for kind in ("processes", "dask"):
        other = _run(tmp_path, kind)
        pd.testing.assert_frame_equal(local, other)
