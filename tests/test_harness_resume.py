"""A run killed midway (SIGKILL) resumes with every key exactly once."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import yaml


def test_sigkill_midway_then_resume(tmp_path: Path, capsys) -> None:
    from graspbench.cli import main

    out = tmp_path / "out"
    config = {
        "name": "killme",
        "seed": 11,
        "dataset": {"kind": "random", "n": 40, "m": [3, 4, 5]},
        "methods": [{"name": "socp", "tol": [1e-8, 1e-7]}],
        "timing": {"repeats": 30},  # slow enough to be killed in the middle
        "ground_truth": {"exact_epsilon": False},
        "output": {"dir": str(out), "checkpoint_rows": 10, "checkpoint_seconds": 0.2,
                   "figures": False},
    }  # fmt: skip
    cfg = tmp_path / "kill.yaml"
    cfg.write_text(yaml.safe_dump(config))
    cmd = [sys.executable, "-m", "graspbench.cli", "run", str(cfg), "--quiet"]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    csv = out / "results.csv"
    partial = 0
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and proc.poll() is None:
        if csv.exists():
            partial = len(pd.read_csv(csv))
            if partial >= 20:
                break
        time.sleep(0.05)
    assert proc.poll() is None, "the run finished before it could be killed"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    killed = pd.read_csv(csv)
    assert 20 <= len(killed) < 80
    # the resume runs in this process (only the killed run needs one of its own)
    assert main(["run", str(cfg), "--quiet"]) == 0
    assert f"{len(killed)} already done" in capsys.readouterr().out
    frame = pd.read_csv(csv)
    keys = list(zip(frame["case"], frame["method"], frame["settings"], strict=True))
    assert len(keys) == 80 and len(set(keys)) == 80
    assert keys == sorted(keys)
    # the rows written before the kill are kept as they were
    merged = killed.merge(frame, on=["case", "method", "settings"], suffixes=("_a", "_b"))
    assert len(merged) == len(killed)
    assert (merged["time_s_a"] == merged["time_s_b"]).all()


def test_crash_guard_retries_once_then_records_a_crash(tmp_path: Path) -> None:
    from graspbench.harness.runner import CrashGuard

    key = ("c1", "l1_hull", "{}")
    first = CrashGuard(tmp_path / "g.json")
    assert first.enter(key) == 1  # ... and the process dies here
    second = CrashGuard(tmp_path / "g.json")
    assert second.enter(("c0", "l1_hull", "{}")) == 1  # rows after the last checkpoint first
    assert second.enter(key) == 2  # ... and the process dies here again
    third = CrashGuard(tmp_path / "g.json")
    assert third.enter(key) == 3  # the runner records "crashed" and moves on
    assert third.enter(key) == 1  # (once past it, the key is like any other)
    third.clear()
    assert not (tmp_path / "g.json").exists()


def _squares_or_die(task: list[int]) -> list[tuple[int, int | None]]:
    if 3 in task:
        os._exit(7)  # a native library that ends the process
    return [(x, x * x) for x in task]


def _split(task: list[int]) -> list[list[int]]:
    return [[x] for x in task]


def _crashed(task: list[int], why: str) -> list[tuple[int, int | None]]:
    assert "died" in why
    return [(x, None) for x in task]


def test_process_pool_isolates_a_task_that_kills_its_worker() -> None:
    from graspbench.harness.config import ExecutorConfig
    from graspbench.harness.executors import map_tasks

    config = ExecutorConfig(kind="processes", workers=2)
    tasks = [[1, 2], [3, 4], [5]]
    out = [pair for result in map_tasks(_squares_or_die, tasks, config, split=_split,
                                        on_crash=_crashed) for pair in result]  # fmt: skip
    assert sorted(x for x, _ in out) == [1, 2, 3, 4, 5]  # each once
    assert dict(out) == {1: 1, 2: 4, 3: None, 4: 16, 5: 25}


def test_a_check_past_its_time_limit_is_a_timeout_row() -> None:
    import pytest

    import graspbench.methods
    from graspbench import ContactSet
    from graspbench.harness.config import MethodRun
    from graspbench.harness.runner import CallTimeout, call_limit, time_check

    with pytest.raises(CallTimeout), call_limit(0.1):
        while True:
            pass

    def endless(*args: object, **kwargs: object) -> None:
        while True:
            time.sleep(0.01)

    mp = pytest.MonkeyPatch()
    mp.setattr(graspbench.methods, "evaluate", endless)
    try:
        cs = ContactSet([[0.0, 0, 1], [0, 0, -1]], [[0, 0, -1], [0, 0, 1]])
        row = time_check(cs, MethodRun("socp", {}, "{}"), repeats=3, budget=1.0, limit=0.2)
    finally:
        mp.undo()
    assert row["status"] == "timeout" and row["force_closure"] is None
    assert "0.2 s" in row["error"]
