"""Runs that meet each other or their own past: the folder lock, crashes, provenance on resume.

Each test runs a few socp rows in a temporary folder; the lock and the segmentation fault are
met with real second processes.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from rich.console import Console

import graspbench.methods
from graspbench.cli import main
from graspbench.exceptions import ConfigError, OutputLocked
from graspbench.harness.config import MethodRun
from graspbench.harness.lock import FolderLock
from graspbench.harness.runner import NO_TRACE, CrashGuard, run_experiment, time_check
from graspbench.quality import Quality

QUIET = Console(quiet=True)


def _grasps(path: Path, friction: float = 0.6) -> None:
    th = 2 * np.pi * np.arange(4) / 4
    p = np.c_[np.cos(th), np.sin(th), [0.3, -0.3, 0.3, -0.3]] * 0.04
    grasps = [
        {"id": "ring4", "positions": p.tolist(), "normals": (-p).tolist(), "friction": friction},
        {"id": "ring4b", "positions": p.tolist(), "normals": (-p).tolist(), "friction": 0.1},
        {"id": "pinch", "positions": [[0.04, 0, 0], [-0.04, 0, 0]],
         "normals": [[-1, 0, 0], [1, 0, 0]], "friction": 0.5},
    ]  # fmt: skip
    path.write_text(json.dumps(grasps))


def _config(tmp_path: Path, **extra: object) -> Path:
    if not (tmp_path / "grasps.json").exists():
        _grasps(tmp_path / "grasps.json")
    config = {
        "name": "small",
        "dataset": {"kind": "file", "path": "grasps.json"},
        "methods": [{"name": "socp"}, {"name": "lp", "optional": True}],
        "timing": {"repeats": 1},
        "ground_truth": {"exact_epsilon": False},
        "output": {"dir": str(tmp_path / "out"), "figures": False},
        **extra,
    }
    path = tmp_path / "small.yaml"
    path.write_text(yaml.safe_dump(config))
    return path


def _run(cfg: Path, *overrides: str, **kwargs: object) -> pd.DataFrame:
    kwargs.setdefault("report", False)
    out = run_experiment(cfg, overrides, console=QUIET, progress=False, **kwargs)  # type: ignore[arg-type]
    return out.frame


# ----------------------------------------------------------------------------- the lock
def test_a_second_run_into_a_held_folder_refuses_naming_the_first(tmp_path, capsys):
    cfg = _config(tmp_path)
    out = tmp_path / "out"
    holder = subprocess.Popen(
        [sys.executable, "-c", textwrap.dedent(f"""
            import time
            from graspbench.harness.lock import FolderLock
            lock = FolderLock({str(out)!r}); lock.acquire(); print("held", flush=True)
            time.sleep(120)
        """)],
        stdout=subprocess.PIPE,
        text=True,
    )  # fmt: skip
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "held"
        assert main(["run", str(cfg), "--quiet"]) == 2
        err = capsys.readouterr().err
        assert f"another run is writing here (pid {holder.pid} on " in err
        assert "started 20" in err and " UTC" in err and "--output" in err
        assert not (out / "results.csv").exists()  # it refused before computing anything
    finally:
        holder.send_signal(signal.SIGKILL)
        holder.wait()
    # a killed holder leaves no stale lock: the kernel released it
    with FolderLock(out) as lock:
        assert json.loads(lock.path.read_text())["pid"] == os.getpid()
        with pytest.raises(OutputLocked, match=rf"pid {os.getpid()} on .*, started "):
            FolderLock(out).acquire()  # a second holder in the same process is refused too
    assert len(_run(cfg)) == 6


# ----------------------------------------------------------------------------- crashes
def _fake_inflight(directory: Path, key: tuple[str, str, str], attempts: int, endings=()):
    (directory / ".inflight.json").write_text(
        json.dumps({"key": list(key), "attempts": attempts, "endings": list(endings)})
    )


def test_a_segmentation_fault_is_recorded_as_how_the_process_ended(tmp_path):
    """A check that segfaults twice: the crashed row says so; --retry-crashed computes it."""
    cfg = _config(tmp_path, methods=[{"name": "lp"}])
    out = tmp_path / "out"
    script = textwrap.dedent(f"""
        import ctypes, sys
        import graspbench.methods as m
        from rich.console import Console
        from graspbench.harness.runner import run_experiment
        real = m.evaluate
        def evaluate(cs, method, **options):
            if cs.m == 2 and method == "lp":  # (the socp labels go through)
                ctypes.string_at(0)  # a native library dereferencing NULL
            return real(cs, method, **options)
        m.evaluate = evaluate
        run_experiment({str(cfg)!r}, console=Console(quiet=True), progress=False, report=False)
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, timeout=120)
    assert done.returncode == -signal.SIGSEGV
    log = (out / ".fault.log").read_text()
    assert "Fatal Python error: Segmentation fault" in log
    # the second attempt: suppose it died without a trace (SIGKILL)
    inflight = json.loads((out / ".inflight.json").read_text())
    assert inflight["key"][:2] == ["pinch", "lp"] and inflight["attempts"] == 1
    guard = CrashGuard(out / ".inflight.json", out / ".fault.log")
    key = tuple(inflight["key"])
    assert guard.enter(key) == 2
    (out / ".fault.log").unlink()
    frame = _run(cfg)  # the third process records the crash and goes on
    row = frame[frame["case"] == "pinch"].iloc[0]
    assert row["status"] == "crashed"
    assert row["error"] == (
        "the process died twice in this check (attempt 1: Segmentation fault;"
        f" attempt 2: {NO_TRACE})"
    )
    assert (frame["status"] == "optimal").sum() == 2
    # the report keeps the crash apart from the check's own failures
    from graspbench.harness.report import summarize, summary_rows

    cells = summary_rows(summarize(frame))[0]
    assert cells[-1] == "0 (+1 crashed)"
    again = _run(cfg, retry_crashed=True)
    assert list(again["status"]) == ["rank_deficient", "optimal", "optimal"]  # pinch, ring4(b)
    assert not (out / ".inflight.json").exists()


def test_sigterm_is_the_users_stop_not_the_checks_crash(tmp_path, monkeypatch, capsys):
    cfg = _config(tmp_path, methods=[{"name": "socp"}])
    real = graspbench.methods.evaluate

    def stopped(cs, method, **options):
        if cs.m == 2:
            os.kill(os.getpid(), signal.SIGTERM)
        return real(cs, method, **options)

    monkeypatch.setattr(graspbench.methods, "evaluate", stopped)
    assert main(["run", str(cfg), "--quiet"]) == 130
    assert "interrupted (stopped by SIGTERM)" in capsys.readouterr().err
    assert not (tmp_path / "out" / ".inflight.json").exists()  # not counted as an attempt
    assert signal.getsignal(signal.SIGTERM) == signal.SIG_DFL  # handlers put back
    monkeypatch.setattr(graspbench.methods, "evaluate", real)
    frame = _run(cfg)
    assert list(frame["status"]) == ["rank_deficient", "optimal", "optimal"]


def test_crash_guard_counts_attempts_with_their_endings(tmp_path):
    key = ("c1", "l1_hull", "{}")
    _fake_inflight(tmp_path, key, 2, ["Aborted"])
    guard = CrashGuard(tmp_path / ".inflight.json", tmp_path / "none.log")
    assert guard.enter(("c0", "l1_hull", "{}")) == 1
    assert guard.enter(key) == 3
    assert guard.crash_message() == (
        f"the process died twice in this check (attempt 1: Aborted; attempt 2: {NO_TRACE})"
    )


# ----------------------------------------------------------------------------- provenance
def test_resume_refuses_settings_that_change_the_stored_rows(tmp_path):
    cfg = _config(tmp_path)
    out = tmp_path / "out"
    first = _run(cfg)
    before = (out / "config.yaml").read_text()
    with pytest.raises(ConfigError) as refused:
        _run(cfg, "timing.repeats=5", "ground_truth.options={tol: 1e-7}")
    text = str(refused.value)
    assert f"{out}: the {len(first)} stored rows were made with other settings" in text
    assert "timing.repeats: 1 -> 5" in text and "ground_truth.options: {} -> {'tol': 1e-07}" in text
    assert "--rerun" in text
    assert (out / "config.yaml").read_text() == before  # still describes the rows
    # a key that does not touch the rows resumes, and config.yaml follows it
    same = _run(cfg, "output.checkpoint_rows=3")
    pd.testing.assert_frame_equal(first, same)
    assert yaml.safe_load((out / "config.yaml").read_text())["output"]["checkpoint_rows"] == 3
    # --rerun recomputes everything under the new settings
    rerun = _run(cfg, "timing.repeats=2", rerun=True)
    assert set(rerun["timed_calls"]) == {2}
    assert yaml.safe_load((out / "config.yaml").read_text())["timing"]["repeats"] == 2


def test_a_case_whose_definition_changed_is_recomputed_on_resume(tmp_path):
    cfg = _config(tmp_path)
    first = _run(cfg).set_index(["case", "method"])
    _grasps(tmp_path / "grasps.json", friction=0.0)  # ring4: mu 0.6 -> 0 (frictionless)
    outcome = run_experiment(cfg, console=QUIET, progress=False, report=False)
    assert outcome.new_rows == len(first) // 3  # one case x every method
    second = outcome.frame.set_index(["case", "method"])
    ring = second.loc["ring4"]
    assert (ring["mu"] == 0.0).all()
    assert first.loc["ring4", "exact_force_closure"].all()
    assert not ring["exact_force_closure"].any()  # the new label, not the cached one
    assert (ring["case_hash"] != first.loc["ring4", "case_hash"]).all()
    kept = second.drop(index="ring4", level="case")
    old = first.drop(index="ring4", level="case")
    pd.testing.assert_series_equal(kept["time_s"], old["time_s"])


def test_a_results_table_without_its_config_is_not_resumed(tmp_path):
    cfg = _config(tmp_path)
    _run(cfg)
    (tmp_path / "out" / "config.yaml").unlink()
    with pytest.raises(ConfigError, match=r"no config.yaml says how they were made; run with"):
        _run(cfg)


# ----------------------------------------------------------------------------- no answer
def test_an_unanswered_check_has_no_verdict_and_no_margin(monkeypatch):
    from graspbench import ContactSet

    def failed(cs, method, **options):
        return Quality(False, -1.0, method=method, status="solver_failed")

    monkeypatch.setattr(graspbench.methods, "evaluate", failed)
    cs = ContactSet([[0.0, 0, 1], [0, 0, -1]], [[0, 0, -1], [0, 0, 1]])
    row = time_check(cs, MethodRun("socp", {}, "{}"), repeats=1, budget=1.0)
    assert row["status"] == "solver_failed"
    assert row["force_closure"] is None and np.isnan(row["margin"])
    assert row["time_s"] > 0  # the time is still measured


def test_a_run_stopped_before_its_first_row_resumes(tmp_path):
    from graspbench.harness.results import COLUMNS, ResultsStore

    cfg = _config(tmp_path)
    out = tmp_path / "out"
    out.mkdir()
    (out / "results.csv").write_text(",".join(COLUMNS) + "\n")  # what a Ctrl-C in labelling leaves
    assert len(ResultsStore(out).existing) == 0
    assert len(_run(cfg)) == 6


# ----------------------------------------------------------------------------- timing calls
@pytest.mark.parametrize(
    ("repeats", "warm", "calls", "timed"),
    [(1, True, 2, 1), (3, True, 4, 3), (1, False, 1, 1), (3, False, 3, 3)],
)
def test_calls_per_row_with_and_without_the_warm_call(monkeypatch, repeats, warm, calls, timed):
    from graspbench import ContactSet

    made: list[float] = []

    def counted(cs, method, **options):
        made.append(len(made) + 1.0)  # each call returns its own margin: the first must be kept
        return Quality(True, made[-1], method=method, status="optimal")

    monkeypatch.setattr(graspbench.methods, "evaluate", counted)
    cs = ContactSet([[0.0, 0, 1], [0, 0, -1]], [[0, 0, -1], [0, 0, 1]])
    row = time_check(cs, MethodRun("socp", {}, "{}"), repeats=repeats, budget=1.0, warm=warm)
    assert len(made) == calls and row["timed_calls"] == timed
    assert row["margin"] == 1.0 and row["force_closure"] is True


def test_a_call_over_the_budget_is_not_repeated_with_or_without_warm(monkeypatch):
    from graspbench import ContactSet

    made: list[int] = []

    def slow(cs, method, **options):
        made.append(1)
        return Quality(True, 1.0, method=method, status="optimal")

    monkeypatch.setattr(graspbench.methods, "evaluate", slow)
    cs = ContactSet([[0.0, 0, 1], [0, 0, -1]], [[0, 0, -1], [0, 0, 1]])
    for warm in (True, False):
        made.clear()
        row = time_check(cs, MethodRun("socp", {}, "{}"), repeats=3, budget=0.0, warm=warm)
        assert len(made) == 1 and row["timed_calls"] == 1 and row["time_s"] > 0


def test_timing_warm_is_a_row_setting_and_older_folders_read_as_warm(tmp_path):
    cfg = _config(tmp_path)
    out = tmp_path / "out"
    first = _run(cfg, "timing.warm=false")
    assert set(first["timed_calls"]) == {1}
    with pytest.raises(ConfigError, match=r"timing\.warm: False -> True"):
        _run(cfg)
    _run(cfg, rerun=True)  # warm, as before the key existed
    stored = yaml.safe_load((out / "config.yaml").read_text())
    assert stored["timing"]["warm"] is True
    del stored["timing"]["warm"]  # a folder written before the key existed
    (out / "config.yaml").write_text(yaml.safe_dump(stored))
    assert len(_run(cfg)) == len(first)  # resumes: no refusal
    with pytest.raises(ConfigError, match=r"timing\.warm: True -> False"):
        _run(cfg, "timing.warm=false")
