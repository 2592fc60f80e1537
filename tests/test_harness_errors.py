"""Bad files end in a typed error naming the file and the key, and exit code 2: no traceback."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest
import yaml

from graspbench.cli import main
from graspbench.exceptions import ConfigError, ResultsError

ROOT = Path(__file__).resolve().parents[1]


def _err(capsys: pytest.CaptureFixture[str], argv: list[str]) -> str:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return err


def test_an_empty_file_dataset_names_the_file_and_key(tmp_path, capsys):
    (tmp_path / "none.json").write_text("[]")
    cfg = tmp_path / "empty.yaml"
    cfg.write_text(yaml.safe_dump({"name": "empty", "dataset": {"kind": "file",
                                   "path": "none.json"}, "methods": [{"name": "socp"}],
                                   "output": str(tmp_path / "out")}))  # fmt: skip
    err = _err(capsys, ["run", str(cfg), "--quiet"])
    assert "none.json" in err and "dataset.path" in err and "empty list" in err
    assert not (tmp_path / "out" / "results.csv").exists()


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("garbage,not,a,table\n1,2,3,4\n", "missing column(s) ['case', 'method'"),
        ("\x00\x01\x02 binary", "missing column(s)"),
        ("", "not a readable results table"),
        (
            "case,method,settings,force_closure,margin,status,exact_force_closure\n"
            "a,socp,{},maybe,1,optimal,True\n",
            "wrong kind",
        ),
    ],
)
def test_report_on_a_garbage_table_names_the_file(tmp_path, capsys, text, needle):
    (tmp_path / "results.csv").write_text(text)
    err = _err(capsys, ["report", str(tmp_path), "--no-figures"])
    assert str(tmp_path / "results.csv") in err and needle in err


def test_report_on_a_missing_folder(tmp_path, capsys):
    err = _err(capsys, ["report", str(tmp_path / "nowhere")])
    assert f"{tmp_path / 'nowhere'}: does not exist" in err


def test_read_results_raises_a_typed_error(tmp_path):
    from graspbench.harness.results import read_results

    (tmp_path / "results.csv").write_text("x\n1\n")
    with pytest.raises(ResultsError, match="missing column"):
        read_results(tmp_path)


@pytest.mark.parametrize("script", sorted(p.name for p in (ROOT / "paper_figs").glob("fig_*.py")))
def test_a_figure_script_on_a_missing_folder_exits_2_naming_it(
    tmp_path, capsys, monkeypatch, script
):
    import runpy

    monkeypatch.setattr(sys, "argv", [script, str(tmp_path / "missing")])
    with pytest.raises(SystemExit) as ended:
        runpy.run_path(str(ROOT / "paper_figs" / script), run_name="__main__")
    assert ended.value.code == 2
    err = capsys.readouterr().err
    assert f"{script}: error: {tmp_path / 'missing'}: does not exist" in err


def test_nan_in_a_scenario_names_the_key(tmp_path, capsys):
    from graspbench.planner.scenario import load_scenario

    base = yaml.safe_load((ROOT / "experiments/scenarios/can_waist.yaml").read_text())
    base["object"]["xy"] = [float("nan"), -0.2]
    path = tmp_path / "nan.yaml"
    path.write_text(yaml.safe_dump(base))
    with pytest.raises(ConfigError, match=r"nan.yaml: object.xy must be 2 numbers, got \[nan, "):
        load_scenario(path)
    err = _err(capsys, ["plan", str(path)])
    assert "object.xy" in err and str(path) in err
