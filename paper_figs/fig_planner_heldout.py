"""Planner success on the random held-out sets, by object family and by surface height.

Reads every ``planner_heldout<N>.csv`` of a folder (default ``results/planner``) with N >= 4:
the sets that ``experiments/scenarios/heldout4/make_heldout4.py`` drew from one stated
distribution, each planned with ``socp`` and ``accept: exact`` at two poses a scene. A scene's
family and surface come from its name (``<i>_<family>_<table|shelf><height in cm>``). Left: the
share of plans that found a grasp per family; right: per surface kind and height band. Bars are
95 % Wilson intervals, and each point is labelled with its plans (planned of all).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import cli, save  # noqa: E402
from table_planner_heldout import read_plans, results_folder  # noqa: E402

from graspbench.exceptions import ResultsError  # noqa: E402
from graspbench.harness.report import wilson  # noqa: E402

#: a random held-out set's table: planner_heldout<N>.csv, N >= 4 (heldout..heldout3 were written
#: by hand, from no one distribution)
TABLE = re.compile(r"^planner_heldout(\d+)\.csv$")
#: a scene's name: <index>_<family>_<table|shelf><surface height in cm>
SCENE = re.compile(r"^\d+_(?P<family>.+)_(?P<kind>table|shelf)(?P<cm>\d+)$")
#: surface height bands [m]
BANDS = (0.40, 0.55, 0.70, 0.85, 1.00, 1.21)


def plans(results_dir: Path) -> pd.DataFrame:
    """Every plan of the random held-out sets: set, family, kind, height [m], success."""
    folder = results_folder(results_dir)
    frames = []
    for path in sorted(folder.iterdir()):
        found = TABLE.match(path.name)
        if found is None or int(found.group(1)) < 4:
            continue
        table = read_plans(path, ("scenario",))
        table["set"] = int(found.group(1))
        frames.append(table)
    if not frames:
        raise ResultsError(f"{folder}: no planner_heldout<N>.csv with N >= 4")
    out = pd.concat(frames, ignore_index=True)
    parts = out["scenario"].astype(str).str.extract(SCENE)
    bad = out.loc[parts["family"].isna(), "scenario"].unique()
    if len(bad):
        raise ResultsError(f"{folder}: scene names not <i>_<family>_<table|shelf><cm>: {bad[:5]}")
    out["family"], out["kind"] = parts["family"], parts["kind"]
    out["height"] = parts["cm"].astype(int) / 100.0
    return out


def _rates(groups: pd.core.groupby.DataFrameGroupBy) -> pd.DataFrame:
    """Per group: plans, planned, rate and its Wilson interval."""
    agg = groups["success"].agg(["size", "sum"]).rename(columns={"size": "n", "sum": "k"})
    agg["rate"] = agg["k"] / agg["n"]
    bounds = [wilson(int(k), int(n)) for k, n in zip(agg["k"], agg["n"], strict=True)]
    agg["lo"], agg["hi"] = [b[0] for b in bounds], [b[1] for b in bounds]
    return agg


def _panel(ax: plt.Axes, agg: pd.DataFrame, labels: list[str], colour: str) -> None:
    y = np.arange(len(agg))
    rate = agg["rate"].to_numpy()
    err = np.vstack([rate - agg["lo"].to_numpy(), agg["hi"].to_numpy() - rate])
    ax.errorbar(100 * rate, y, xerr=100 * err, fmt="o", color=colour, ms=4, capsize=2)
    for yi, (k, n) in enumerate(zip(agg["k"], agg["n"], strict=True)):
        ax.annotate(f"{int(k)}/{int(n)}", (0, yi), xycoords=("axes fraction", "data"),
                    xytext=(3, 3), textcoords="offset points", fontsize=6.5)  # fmt: skip
    ax.set_yticks(y, labels, fontsize=7.5)
    ax.invert_yaxis()
    ax.set_xlim(min(50.0, 100 * float(agg["lo"].min()) - 5), 101)
    ax.axvline(95, color="0.6", lw=0.8, ls="--")  # the 95 % goal
    ax.grid(True, axis="x", alpha=0.3)
    ax.set_xlabel("plans that found a grasp [%] (95 % Wilson interval)")


def main(results_dir: Path, out_dir: Path | None = None) -> Path | None:
    frame = plans(results_dir)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10.5, 4.8))
    fam = _rates(frame.groupby("family")).sort_values("rate", ascending=False)
    _panel(left, fam, [str(f) for f in fam.index], "tab:blue")
    left.set_title("by object family", fontsize=10)
    frame["band"] = pd.cut(frame["height"], BANDS, right=False)
    env = _rates(frame.groupby(["kind", "band"], observed=True))
    env_labels = [f"{kind} {b.left:.2f}-{min(b.right, 1.2):.2f} m" for kind, b in env.index]
    _panel(right, env, env_labels, "tab:green")
    right.set_title("by surface and its height", fontsize=10)
    sets = sorted(frame["set"].unique())
    total, planned = len(frame), int(frame["success"].sum())
    lo, hi = wilson(planned, total)
    fig.suptitle(
        f"planner (socp, accept: exact) on the random held-out sets heldout{sets[0]}-{sets[-1]}: "
        f"{planned} of {total} plans, {100 * planned / total:.1f} % [{100 * lo:.1f}, "
        f"{100 * hi:.1f}]",
        fontsize=10,
    )
    fig.tight_layout()
    return save(fig, out_dir or Path(results_dir) / "figures", "planner_heldout")


if __name__ == "__main__":
    cli(main, __doc__)
