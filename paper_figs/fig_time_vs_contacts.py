"""Median time of each method and settings versus the number of contacts m (log time axis)."""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib.pyplot as plt

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import cli, colours, load, save  # noqa: E402


def main(results_dir: Path, out_dir: Path | None = None) -> Path | None:
    frame, summary, name = load(results_dir)
    ok = frame[frame["time_s"].notna() & ~frame["status"].isin(["solver_failed"])]
    if ok["m"].nunique() < 2:
        return None
    labels = list(summary["label"])
    col = colours(labels)
    styles = ["-", "--", ":", "-."]
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    seen: dict[str, int] = {}
    for label in labels:
        g = ok[ok["label"] == label].groupby("m")["time_s"].median() * 1e3
        if g.empty:
            continue
        k = seen.setdefault(label.split(" ")[0], 0)
        seen[label.split(" ")[0]] += 1
        rows = frame[frame["label"] == label]
        gone = sorted(int(m) for m in set(rows["m"]) - set(g.index))  # no answered case there
        text = label + (f" (no answer at m = {', '.join(map(str, gone))})" if gone else "")
        ax.plot(
            g.index,
            g.to_numpy(),
            marker="o",
            ms=3,
            color=col[label],
            ls=styles[k % len(styles)],
            label=text,
        )
    ax.set_yscale("log")
    ax.set_xlabel("number of contacts m")
    ax.set_ylabel("median time per check [ms] (log scale)")
    ax.set_title(f"{name}: time versus number of contacts (answered cases only)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    return save(fig, out_dir or Path(results_dir) / "figures", "time_vs_contacts")


if __name__ == "__main__":
    cli(main, __doc__)
