"""Accuracy and median time of the polyhedral checks versus the cone edges k."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import matplotlib.pyplot as plt

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import cli, colours, load, save  # noqa: E402


def main(results_dir: Path, out_dir: Path | None = None) -> Path | None:
    _, summary, name = load(results_dir)
    summary = summary.copy()
    summary["edges"] = [json.loads(s).get("edges") for s in summary["settings"]]
    swept = summary[summary["edges"].notna()]
    methods = [m for m, g in swept.groupby("method") if g["edges"].nunique() > 1]
    if not methods:
        return None
    col = colours(methods)
    fig, (ax_acc, ax_t) = plt.subplots(1, 2, figsize=(10, 4.2))
    markers = ["o", "s", "^", "D", "v", "P"]
    styles = ["-", "--", "-.", ":"]
    ks = sorted({int(k) for k in swept["edges"]})
    for j, method in enumerate(methods):
        g = swept[swept["method"] == method].sort_values("edges")
        answered, n = int(g["answered"].max()), int(g["n"].max())
        label = method if answered == n else f"{method} (on {answered}/{n} cases)"
        style = {"marker": markers[j % len(markers)], "ls": styles[j % len(styles)],
                 "ms": 9 - 1.5 * j, "mfc": "none", "mew": 1.4, "color": col[method],
                 "label": label}  # fmt: skip
        ax_acc.plot(g["edges"], g["accuracy"] * 100, **style)
        ax_t.plot(g["edges"], g["median_s"] * 1e3, **style)
    ax_acc.axhline(100, color="black", ls=":", lw=1, label="socp (exact cones)")
    for ax in (ax_acc, ax_t):
        ax.set_xscale("log", base=2)
        ax.set_xticks(ks, [str(k) for k in ks])
        ax.minorticks_off()
    ax_acc.set_xlabel("cone edges k")
    ax_acc.set_ylabel("accuracy against socp [%]")
    ax_t.set_xlabel("cone edges k")
    ax_t.set_ylabel("median time per check [ms] (log scale)")
    ax_t.set_yscale("log")
    for ax in (ax_acc, ax_t):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(
        f"{name}: inscribed polyhedral cones, accuracy and time versus edges k"
        " (checks of the same hull give the same verdicts: their curves overlap)",
        fontsize=9,
    )
    return save(fig, out_dir or Path(results_dir) / "figures", "accuracy_vs_edges")


if __name__ == "__main__":
    cli(main, __doc__)
