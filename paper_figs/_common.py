"""Helpers shared by the figure scripts: read a results table, label it, save a PNG."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from graspbench.exceptions import GraspbenchError  # noqa: E402
from graspbench.harness.report import add_labels, read_timing, summarize  # noqa: E402
from graspbench.harness.results import read_results  # noqa: E402


def load(results_dir: Path) -> tuple[pd.DataFrame, pd.DataFrame, str]:
    """The labelled results table, its summary and the experiment name.

    A run draws every figure script on one folder: the table is read and summarised once, and
    read again whenever a file of the folder changes (its size or modification time).
    """
    folder = Path(results_dir).resolve()
    files = sorted(folder.iterdir()) if folder.is_dir() else []
    key = (folder, tuple((f.name, f.stat().st_mtime_ns, f.stat().st_size) for f in files))
    if key not in _LOADED:
        frame = add_labels(read_results(results_dir))
        timing, name = read_timing(Path(results_dir))
        _LOADED.clear()
        _LOADED[key] = (frame, summarize(frame, timing), name)
    frame, summary, name = _LOADED[key]
    return frame.copy(), summary.copy(), name


_LOADED: dict[object, tuple[pd.DataFrame, pd.DataFrame, str]] = {}


def save(fig: plt.Figure, out_dir: Path, stem: str) -> Path:
    """Write ``out_dir/stem.png`` (150 dpi) and close the figure."""
    out_dir.mkdir(parents=True, exist_ok=True)
    path = out_dir / f"{stem}.png"
    fig.savefig(path, dpi=150, bbox_inches="tight")
    plt.close(fig)
    return path


def colours(labels: list[str]) -> dict[str, tuple[float, ...]]:
    """One colour per method name (labels of one method share it)."""
    methods = sorted({label.split(" ")[0] for label in labels})
    cmap = plt.get_cmap("tab10")
    by_method = {m: cmap(i % 10) for i, m in enumerate(methods)}
    return {label: by_method[label.split(" ")[0]] for label in labels}


def _offsets(xn: np.ndarray, yn: np.ndarray) -> list[tuple[float, float]]:
    """Text offsets [points] that stagger the labels of points close to one another."""
    out = [(5.0, 4.0)] * len(xn)
    placed: list[int] = []
    for i in np.argsort(xn):
        near = [j for j in placed if abs(xn[j] - xn[i]) < 0.12 and abs(yn[j] - yn[i]) < 0.05]
        k = len(near)
        out[i] = (5.0, 4.0 + (12.0 * ((k + 1) // 2)) * (1 if k % 2 == 0 else -1))
        placed.append(int(i))
    return out


def annotate(ax: plt.Axes, x: list[float], y: list[float], labels: list[str], *,
             log_x: bool = False, most: int = 14) -> None:  # fmt: skip
    """Label the points: their names when there are at most ``most``, else numbers and a key."""
    xa = np.log10(np.asarray(x)) if log_x else np.asarray(x, dtype=float)
    ya = np.asarray(y, dtype=float)
    xn = (xa - xa.min()) / max(float(np.ptp(xa)), 1e-9)
    yn = (ya - ya.min()) / max(float(np.ptp(ya)), 1e-9)
    offsets = _offsets(xn, yn)
    numbered = len(labels) > most
    for i, label in enumerate(labels):
        text = str(i + 1) if numbered else label
        ax.annotate(text, (x[i], y[i]), textcoords="offset points", xytext=offsets[i], fontsize=7)
    if numbered:
        key = "\n".join(f"{i + 1:>2}  {label}" for i, label in enumerate(labels))
        ax.text(1.02, 1.0, key, transform=ax.transAxes, fontsize=6.5, va="top", family="monospace")


def cli(main: Callable[[Path, Path | None], Path | None], doc: str | None) -> None:
    """``python paper_figs/fig_x.py RESULTS_DIR [--out DIR]``."""
    parser = argparse.ArgumentParser(description=doc)
    parser.add_argument("results_dir", type=Path, help="a results folder (results.csv)")
    parser.add_argument("--out", type=Path, default=None, help="default RESULTS_DIR/figures")
    args = parser.parse_args()
    try:
        path = main(args.results_dir, args.out)
    except GraspbenchError as error:  # a missing folder, a garbage table: named, no traceback
        print(f"{Path(sys.argv[0]).name}: error: {error}", file=sys.stderr)
        raise SystemExit(2) from None
    except OSError as error:  # the figure cannot be written
        print(f"{Path(sys.argv[0]).name}: error: {error.filename}: {error.strerror}",
              file=sys.stderr)  # fmt: skip
        raise SystemExit(2) from None
    print(path if path is not None else "nothing to draw for these results")
