"""False-positive rate (unsafe) versus false-negative rate (conservative), per method and settings.

The exact test sits at the origin; the closer to it, the better. Points above the diagonal err
on the unsafe side more than on the conservative one. The bars are 95 % Wilson intervals.
"""

from __future__ import annotations

import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import annotate, cli, colours, load, save  # noqa: E402

from graspbench.harness.report import wilson  # noqa: E402


def main(results_dir: Path, out_dir: Path | None = None) -> Path | None:
    _, summary, name = load(results_dir)
    summary = summary.dropna(subset=["fp_rate", "fn_rate"])
    if len(summary) < 2:
        return None
    labels = list(summary["label"])
    fn = list(summary["fn_rate"] * 100)
    fp = list(summary["fp_rate"] * 100)
    col = colours(labels)
    fig, ax = plt.subplots(figsize=(6.5, 5.0))
    ax.plot([0, 100], [0, 100], color="0.8", lw=1, ls=":", zorder=0)
    rows = summary.to_dict("records")
    for i, label in enumerate(labels):
        ax.scatter(fn[i], fp[i], s=35, color=col[label], zorder=3)
        # the 95 % Wilson interval of each rate (a 0 % from a few hundred cases is not a zero)
        (xlo, xhi), (ylo, yhi) = (wilson(rows[i][f"{r}_k"], rows[i][f"{r}_n"])
                                  for r in ("fn_rate", "fp_rate"))  # fmt: skip
        xerr = np.clip([[fn[i] - 100 * xlo], [100 * xhi - fn[i]]], 0.0, None)  # rounding
        yerr = np.clip([[fp[i] - 100 * ylo], [100 * yhi - fp[i]]], 0.0, None)
        ax.errorbar(fn[i], fp[i], xerr=xerr, yerr=yerr, color=col[label], lw=0.8, alpha=0.6,
                    zorder=2)  # fmt: skip
    annotate(ax, fn, fp, labels, most=6)  # near the origin names would overlap: a key
    ax.set_xlim(-3, 103)
    ax.set_ylim(-3, 103)
    ax.set_xlabel("false-negative rate [%] (rejects a force-closure grasp: conservative)")
    ax.set_ylabel("false-positive rate [%] (accepts a grasp that is not: unsafe)")
    ax.set_title(f"{name}: errors of each check against socp", fontsize=10)
    ax.grid(True, alpha=0.3)
    return save(fig, out_dir or Path(results_dir) / "figures", "fp_vs_fn")


if __name__ == "__main__":
    cli(main, __doc__)
