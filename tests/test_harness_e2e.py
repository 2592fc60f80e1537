"""End to end: a tiny experiment through the CLI in a temporary folder."""

from __future__ import annotations

import json
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from graspbench.cli import main
from graspbench.methods import available_methods

REQUIRED = ["case", "method", "settings", "force_closure", "margin", "exact_force_closure",
            "exact_margin", "time_s", "status", "m", "mu", "model", "source", "torque_scale",
            "error"]  # fmt: skip


def _grasp_file(path: Path) -> None:
    th = 2 * np.pi * np.arange(4) / 4
    p = np.c_[np.cos(th), np.sin(th), [0.3, -0.3, 0.3, -0.3]] * 0.04
    grasps = [
        {"id": "ring4", "positions": p.tolist(), "normals": (-p).tolist(), "friction": 0.6},
        {"id": "pinch", "positions": [[0.04, 0, 0], [-0.04, 0, 0]],
         "normals": [[-1, 0, 0], [1, 0, 0]], "friction": 0.5},
    ]  # fmt: skip
    path.write_text(json.dumps(grasps))


def _config(tmp_path: Path) -> Path:
    _grasp_file(tmp_path / "grasps.json")
    methods = [{"name": "socp"}, {"name": "socp", "tol": [1e-6]}]
    if "l1_hull" in available_methods():
        methods.append({"name": "l1_hull", "edges": [4, 8]})
    config = {
        "name": "tiny",
        "seed": 5,
        "dataset": {"kind": "mixture", "parts": [
            {"kind": "random", "n": 10, "m": [2, 3, 4], "shapes": ["sphere", "box", "torus"]},
            {"kind": "boundary", "n": 2, "m": [4]},
            {"kind": "file", "path": "grasps.json"},
        ]},
        "methods": methods,
        "timing": {"repeats": 1},
        "ground_truth": {"exact_epsilon": False},
        # two of the figures (each script is drawn on the committed results in test_readme.py)
        "output": {"dir": str(tmp_path / "out"), "checkpoint_rows": 7,
                   "figures": ["accuracy_vs_time", "margin_vs_exact"]},
    }  # fmt: skip
    path = tmp_path / "tiny.yaml"
    path.write_text(yaml.safe_dump(config))
    return path


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, pd.DataFrame]:
    tmp = tmp_path_factory.mktemp("e2e")
    cfg = _config(tmp)
    assert main(["run", str(cfg), "--quiet"]) == 0
    return cfg, tmp / "out", pd.read_csv(tmp / "out" / "results.csv")


def test_table_columns_rows_and_order(finished: tuple[Path, Path, pd.DataFrame]) -> None:
    _, out, frame = finished
    runs = 2 + (2 if "l1_hull" in available_methods() else 0)
    cases = 10 + 2 * 2 + 2
    assert set(REQUIRED) <= set(frame.columns)
    assert len(frame) == cases * runs
    assert frame["case"].nunique() == cases
    keys = list(zip(frame["case"], frame["method"], frame["settings"], strict=True))
    assert keys == sorted(keys) and len(set(keys)) == len(keys)
    parquet = pd.read_parquet(out / "results.parquet")
    assert len(parquet) == len(frame)


def test_socp_rows_agree_with_labels(finished: tuple[Path, Path, pd.DataFrame]) -> None:
    _, _, frame = finished
    socp = frame[(frame["method"] == "socp") & (frame["settings"].str.contains("1e-08"))]
    assert (socp["force_closure"] == socp["exact_force_closure"]).all()
    pinch = frame[frame["case"] == "p2-pinch"]
    assert not pinch["force_closure"].any()  # two point contacts: rank 5, never force closure
    ring = socp[socp["case"] == "p2-ring4"]
    assert bool(ring["exact_force_closure"].iloc[0]) is True
    boundary = socp[socp["source"] == "boundary"]
    below = boundary[boundary["case"].str.endswith("below")]
    above = boundary[boundary["case"].str.endswith("above")]
    assert len(below) == len(above) == 2
    assert not below["exact_force_closure"].any() and above["exact_force_closure"].all()


def test_report_sections_and_figures(finished: tuple[Path, Path, pd.DataFrame]) -> None:
    _, out, _ = finished
    report = (out / "report.md").read_text()
    for section in ("# Experiment `tiny`", "## Dataset", "## Summary",
                    "## Accuracy by number of contacts", "## Accuracy by friction coefficient",
                    "## Median time by number of contacts", "## Definitions"):  # fmt: skip
        assert section in report
    row = re.search(r"\| socp tol=1e-08 \| 100.0% \[(\d+\.\d), 100.0\] \|"
                    r" 0.0% \[0.0, (\d+\.\d)\] \| 0.0% \[0.0, (\d+\.\d)\] \| 1.000 \|",
                    report)  # fmt: skip
    assert row is not None and 60 < float(row[1]) < 100 and float(row[2]) > 1
    assert (out / "figures" / "accuracy_vs_time.png").stat().st_size > 10_000
    assert (out / "figures" / "margin_vs_exact.png").exists() == ("l1_hull" in available_methods())
    assert not (out / "figures" / "ellipsoid_sum.png").exists()  # not asked for
    assert "![accuracy_vs_time](figures/accuracy_vs_time.png)" in report
    assert "ellipsoid_sum" not in report
    config = yaml.safe_load((out / "config.yaml").read_text())
    assert config["timing"]["repeats"] == 1
    assert [m["name"] for m in config["methods"]][:2] == ["socp", "socp"]


def test_resume_and_rerun(
    finished: tuple[Path, Path, pd.DataFrame], capsys: pytest.CaptureFixture[str]
) -> None:  # noqa: E501
    cfg, out, frame = finished
    no_figures = ["--set", "output.figures=false"]  # drawn by the first run (tested above)
    assert main(["run", str(cfg), "--quiet", *no_figures]) == 0
    assert f"({len(frame)} rows, 0 new)" in capsys.readouterr().out
    again = pd.read_csv(out / "results.csv")
    pd.testing.assert_frame_equal(again, frame)
    rerun = ["--rerun", "--set", "methods=[{name: socp}]", *no_figures]
    assert main(["run", str(cfg), "--quiet", *rerun]) == 0
    text = capsys.readouterr().out
    cases = frame["case"].nunique()
    assert f"({cases} rows, {cases} new)" in text
    assert main(["report", str(out), "--no-figures"]) == 0
    assert "socp" in (out / "report.md").read_text()
