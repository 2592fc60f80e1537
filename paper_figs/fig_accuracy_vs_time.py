"""Accuracy against the exact test versus median time, one point per method and settings.

The Pareto front (no other point is both faster and at least as accurate) is marked with black
rims and a dashed step line.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib.pyplot as plt

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import annotate, cli, colours, load, save  # noqa: E402


def pareto(times: list[float], accuracies: list[float]) -> list[int]:
    """Indices on the front (faster and at least as accurate beats), sorted by time."""
    order = sorted(range(len(times)), key=lambda i: (times[i], -accuracies[i]))
    front, best = [], -1.0
    for i in order:
        if accuracies[i] > best:
            front.append(i)
            best = accuracies[i]
    return front


def main(results_dir: Path, out_dir: Path | None = None) -> Path | None:
    _, summary, name = load(results_dir)
    summary = summary.dropna(subset=["median_s", "accuracy"])
    if summary.empty:
        return None
    labels = list(summary["label"])
    t = list(summary["median_s"] * 1e3)
    acc = list(summary["accuracy"] * 100)
    col = colours(labels)
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    front = pareto(t, acc)
    ax.step(
        [t[i] for i in front],
        [acc[i] for i in front],
        where="post",
        color="0.6",
        lw=1.2,
        ls="--",
        zorder=1,
        label="Pareto front",
    )
    for i, label in enumerate(labels):
        on = i in front
        ax.scatter(t[i], acc[i], s=60 if on else 30, color=col[label], zorder=3,
                   edgecolor="black" if on else "none", lw=1.2)  # fmt: skip
    shown = [
        label if a == n else f"{label} ({a}/{n} answered)"
        for label, a, n in zip(labels, summary["answered"], summary["n"], strict=True)
    ]
    annotate(ax, t, acc, shown, log_x=True)
    ax.set_xscale("log")
    ax.set_xlabel("median time per check [ms] (log scale)")
    ax.set_ylabel("accuracy against socp [%] (over the cases answered)")
    ax.set_title(f"{name}: accuracy versus time ({int(summary['n'].max())} cases)", fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(loc="lower right", fontsize=8)
    return save(fig, out_dir or Path(results_dir) / "figures", "accuracy_vs_time")


if __name__ == "__main__":
    cli(main, __doc__)
