"""paper_figs/fig_planner_heldout.py: the random held-out sets' plans, read and counted."""

from __future__ import annotations

import runpy
from pathlib import Path

import pytest

from graspbench.exceptions import ResultsError

ROOT = Path(__file__).resolve().parents[1]
FIG = runpy.run_path(str(ROOT / "paper_figs" / "fig_planner_heldout.py"), run_name="not_main")


def _table(path: Path, rows: list[tuple[str, bool]]) -> None:
    path.write_text("method,scenario,pose,success\n"
                    + "".join(f"socp,{s},0,{ok}\n" for s, ok in rows))  # fmt: skip


def test_only_the_random_sets_are_read_and_each_name_is_parsed(tmp_path):
    _table(tmp_path / "planner_heldout4.csv",
           [("00_box_table045", True), ("01_capsule_lying_shelf112", False)])  # fmt: skip
    _table(tmp_path / "planner_heldout12.csv", [("07_ring_shelf049", True)])
    _table(tmp_path / "planner_heldout3.csv", [("wedge_shelf045", False)])  # hand-written set
    _table(tmp_path / "planner_heldout4_hold_weight.csv", [("00_box_table045", False)])
    frame = FIG["plans"](tmp_path).sort_values("scenario")
    assert list(frame["set"]) == [4, 4, 12]
    assert list(frame["family"]) == ["box", "capsule_lying", "ring"]
    assert list(frame["kind"]) == ["table", "shelf", "shelf"]
    assert list(frame["height"]) == pytest.approx([0.45, 1.12, 0.49])
    assert list(frame["success"]) == [True, False, True]
    rates = FIG["_rates"](frame.groupby("kind"))
    assert rates.loc["shelf", "k"] == 1 and rates.loc["shelf", "n"] == 2
    assert rates.loc["table", "rate"] == 1.0 and rates.loc["table", "hi"] == 1.0


def test_a_folder_without_random_sets_or_with_a_strange_name_is_named(tmp_path):
    with pytest.raises(ResultsError, match="no planner_heldout<N>.csv with N >= 4"):
        FIG["plans"](tmp_path)
    _table(tmp_path / "planner_heldout5.csv", [("vase", True)])
    with pytest.raises(ResultsError, match="scene names not"):
        FIG["plans"](tmp_path)


def test_the_committed_tables_draw(tmp_path):
    out = FIG["main"](ROOT / "results" / "planner", tmp_path)
    assert Path(out).name == "planner_heldout.png" and Path(out).stat().st_size > 20_000


TABLE = runpy.run_path(str(ROOT / "paper_figs" / "table_planner_heldout.py"), run_name="not_main")


def _weighed(path: Path, rows: list[tuple[bool, float, float]]) -> None:
    path.write_text("method,scenario,pose,success,mass_kg,held_mass_kg\n"
                    + "".join(f"socp,s{i},0,{ok},{m},{h}\n"
                              for i, (ok, m, h) in enumerate(rows)))  # fmt: skip


def test_the_per_set_table_counts_plans_held_weights_and_sums_the_groups(tmp_path):
    # heldout5: 2 of 3 planned, 1 of them holding its weight; with hold_weight 1 of 3
    _weighed(tmp_path / "planner_heldout5.csv",
             [(True, 0.2, 0.3), (True, 0.2, 0.1), (False, 0.2, float("nan"))])  # fmt: skip
    nan = float("nan")
    _weighed(tmp_path / "planner_heldout5_hold_weight.csv",
             [(True, 0.2, 0.3), (False, 0.2, nan), (False, 0.2, nan)])  # fmt: skip
    _weighed(tmp_path / "planner_heldout20.csv", [(True, 0.1, 0.2)])  # no hold_weight table
    _weighed(tmp_path / "planner_general.csv", [(True, 0.1, 0.05)])
    lines = TABLE["table"](tmp_path).splitlines()
    assert [line.split(" | ")[0] for line in lines[2:]] == [
        "| general", "| heldout5", "| heldout20",
        "| **heldout4-18 together (seen in development)**",
        "| **heldout19-on together (committed before any run)**",
    ]  # fmt: skip
    assert lines[3].startswith("| heldout5 | 2 of 3, 66.7% [")
    assert "| 33.3% [" in lines[3] and lines[3].count("33.3% [") == 2
    assert lines[4].endswith("| - |")  # heldout20 has no hold_weight table
    assert lines[6].startswith("| **heldout19-on together (committed before any run)** | 1 of 1")


def test_the_per_set_table_names_a_missing_folder_or_column(tmp_path, capsys):
    assert TABLE["main"]([str(tmp_path / "missing")]) == 2
    assert "missing: does not exist" in capsys.readouterr().err
    (tmp_path / "planner_heldout4.csv").write_text("scenario,success\na,True\n")
    with pytest.raises(ResultsError, match="missing column"):
        TABLE["table"](tmp_path)
