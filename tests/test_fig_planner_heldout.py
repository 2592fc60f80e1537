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
