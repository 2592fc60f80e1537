"""Each method's margin against the exact margin s* (small multiples, one per settings).

Points are coloured by agreement with the exact verdict (false positives: unsafe). Margins of
-inf and values below the 2nd percentile are clipped to the bottom/left edge of each panel
(drawn as triangles), so the axes stay readable.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import cli, load, save  # noqa: E402


def clip_low(values: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """Values with -inf and the low tail set to a floor; the clipped mask; the floor."""
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        return np.zeros_like(values), np.ones(values.shape, bool), 0.0
    lo, hi = np.percentile(finite, 2), float(finite.max())
    floor = lo - 0.05 * max(hi - lo, 1e-9)
    clipped = ~np.isfinite(values) | (values < lo)
    return np.where(clipped, floor, values), clipped, floor


def main(results_dir: Path, out_dir: Path | None = None) -> Path | None:
    frame, summary, name = load(results_dir)
    labels = [lab for lab in summary["label"] if not lab.startswith("socp")]
    if not labels:
        return None
    ncol = min(4, len(labels))
    nrow = math.ceil(len(labels) / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(3.2 * ncol, 2.9 * nrow), squeeze=False)
    for ax in axes.flat[len(labels) :]:
        ax.axis("off")
    kinds = (
        ("agree", "tab:blue", 0.35),
        ("false negative", "tab:orange", 0.8),
        ("false positive (unsafe)", "tab:red", 0.9),
    )
    for ax, label in zip(axes.flat, labels, strict=False):
        g = frame[
            (frame["label"] == label)
            & frame["force_closure"].notna()
            & frame["exact_force_closure"].notna()
        ]
        x, cx, _ = clip_low(g["exact_margin"].to_numpy(float))
        y, cy, _ = clip_low(g["margin"].to_numpy(float))
        fc = g["force_closure"].astype(bool).to_numpy()
        ex = g["exact_force_closure"].astype(bool).to_numpy()
        kind = np.where(fc == ex, 0, np.where(fc, 2, 1))
        for k, (text, colour, alpha) in enumerate(kinds):
            for mask, marker in ((~(cx | cy), "o"), (cx | cy, "v")):
                sel = (kind == k) & mask
                ax.scatter(
                    x[sel],
                    y[sel],
                    s=7,
                    color=colour,
                    alpha=alpha,
                    marker=marker,
                    lw=0,
                    label=text if marker == "o" and sel.any() else None,
                )
        ax.axhline(0, color="black", lw=0.6)
        ax.axvline(0, color="black", lw=0.6)
        fp = int((kind == 2).sum())
        ax.set_title(f"{label}  (FP {fp}, FN {int((kind == 1).sum())})", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.set_xlabel("exact margin s*", fontsize=7)
        ax.set_ylabel("method margin", fontsize=7)
    handles = [plt.Line2D([], [], marker="o", ls="", color=c, label=t) for t, c, _ in kinds]
    handles.append(
        plt.Line2D([], [], marker="v", ls="", color="0.4", label="clipped (-inf or low tail)")
    )
    fig.legend(handles=handles, loc="lower center", ncol=4, fontsize=8, bbox_to_anchor=(0.5, -0.02))
    fig.suptitle(
        f"{name}: each method's margin against the exact margin (socp s*);"
        " -inf and the lowest 2% clipped to the panel edge",
        fontsize=10,
    )
    fig.tight_layout(rect=(0, 0.04, 1, 0.97))
    return save(fig, out_dir or Path(results_dir) / "figures", "margin_vs_exact")


if __name__ == "__main__":
    cli(main, __doc__)
