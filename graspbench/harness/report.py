"""Metrics, the Markdown report and the end-of-run summary, computed from the results table only.

The metrics are defined in :data:`DEFINITIONS` (also printed at the end of every report). The
report is built from small sections with one title line per table, so two reports diff cleanly.
"""

from __future__ import annotations

import importlib.util
import json
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from graspbench.exceptions import GraspbenchError, ResultsError
from graspbench.harness.config import TimingConfig
from graspbench.harness.results import (
    CRASHED,
    ERROR,
    NO_ANSWER,
    REFUSED,
    SKIPPED,
    TIMEOUT,
    UNSUPPORTED,
    read_results,
)

#: a check's own failures (a crash is counted apart: the process died, maybe from outside)
FAILED = (REFUSED, UNSUPPORTED, ERROR, TIMEOUT, "solver_failed")
DEFINITIONS = """Per method and settings, over the cases where the check answered and the exact
label is known:

- accuracy: fraction of verdicts equal to the exact (`socp`) verdict;
- FP rate (false positives): claims force closure where the exact test rejects it (unsafe), over
  the cases that are not force closure; FN rate: rejects a force-closure grasp (conservative),
  over the force-closure cases;
- rho: Spearman rank correlation of the method's margin with the exact margin s* (ties and
  -inf margins are ranked, not dropped);
- median and p90: time over the answered cases;
- sgm ratio: shifted geometric mean of the time, `exp(mean(log(t + shift))) - shift`, over the
  cases the config gives the check (not the skipped ones), with every case without an answer
  (refused, unsupported, error, crashed, timeout, solver failed) charged at the time limit,
  divided by the smallest sgm of the table (qpbenchmark's convention: 1.00 = the fastest);
- [lo, hi]: the 95 % Wilson score interval of each rate (from k of n cases: a 0.0 % from 300
  cases is a rate below 1.3 %, not a zero);
- failures: refused (the check declined the size: `ProblemTooLarge`) + unsupported (the check
  does not take this case, e.g. a contact model) + error + timeout (a call interrupted at the
  time limit) + solver_failed rows (no verdict, NaN margin); crashed rows (the process died
  twice in this check on this case, perhaps killed from outside; `--retry-crashed` computes
  them again) and skipped rows (cases above a method's `max_contacts`) are counted apart and
  left out of the sgm."""
FIGURE_DIR = Path(__file__).resolve().parents[2] / "paper_figs"


# ----------------------------------------------------------------------------- labels
def _defaults(method: str) -> dict[str, Any]:
    from graspbench.methods import available_methods, get_spec

    return dict(get_spec(method).options) if method in available_methods() else {}


def add_labels(frame: pd.DataFrame) -> pd.DataFrame:
    """Add a ``label`` column: the method and, per row, the options that tell it apart.

    Among the options that vary between a method's rows or differ from its defaults, a row shows
    an option where its value is not the default, or where another row of the method differs from
    it in that option alone (so ``alpha`` is shown on both of two rows that differ only in it,
    and not on a row of another ``variant`` that merely keeps the default ``alpha``).
    """
    labels: dict[tuple[str, str], str] = {}
    for method, group in frame.groupby("method", sort=True):
        settings = sorted(set(group["settings"]))
        parsed: dict[str, dict[str, Any]] = {s: json.loads(s) if s else {} for s in settings}
        keys = sorted({k for opts in parsed.values() for k in opts})
        defaults = _defaults(str(method))
        dumped = {s: {k: json.dumps(p.get(k)) for k in keys} for s, p in parsed.items()}
        shown = [
            k
            for k in keys
            if len({d[k] for d in dumped.values()}) > 1
            or (k in defaults and any(p.get(k) != defaults[k] for p in parsed.values()))
        ]

        for s, opts in parsed.items():
            text = " ".join(
                f"{k}={_short(opts.get(k))}"
                for k in shown
                if k not in defaults or opts.get(k) != defaults[k] or _sibling(dumped, s, k, shown)
            )
            labels[(str(method), s)] = f"{method} {text}".strip()
    out = frame.copy()
    pair = out["method"].astype(str) + "\0" + out["settings"].astype(str)
    out["label"] = pair.map({f"{m}\0{s}": label for (m, s), label in labels.items()})
    return out


def _sibling(dumped: dict[str, dict[str, str]], s: str, key: str, shown: list[str]) -> bool:
    """True if another row differs from row ``s`` in ``key`` and in no other shown option."""
    mine = dumped[s]
    return any(
        d[key] != mine[key] and all(d[k] == mine[k] for k in shown if k != key)
        for d in dumped.values()
    )


def _settings_key(settings: str) -> tuple[Any, ...]:
    """Sort key of a settings JSON: numbers by value, so edges=4 comes before edges=16."""
    opts = json.loads(settings) if settings else {}
    return tuple(
        (k, (0, float(v), "") if isinstance(v, int | float) and not isinstance(v, bool)
         else (1, 0.0, json.dumps(v)))
        for k, v in sorted(opts.items())
    )  # fmt: skip


def _short(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def run_order(frame: pd.DataFrame) -> list[str]:
    """Labels in table order: by method, then by settings."""
    firsts = frame.drop_duplicates("label")
    order = sorted(zip(firsts["method"], firsts["settings"], firsts["label"], strict=True),
                   key=lambda r: (r[0], _settings_key(r[1])))  # fmt: skip
    return [label for _, _, label in order]


# ----------------------------------------------------------------------------- metrics
def _average_ranks(x: np.ndarray) -> np.ndarray:
    """Ranks 1..n of ``x``, ties sharing their average rank.

    ``scipy.stats.rankdata``'s default, without importing scipy.stats (a second per report).
    """
    order = np.argsort(x, kind="mergesort")
    xs = x[order]
    starts = np.r_[True, xs[1:] != xs[:-1]]  # first position of each run of equal values
    group = np.cumsum(starts) - 1
    first = np.flatnonzero(starts)
    last = np.r_[first[1:], len(x)] - 1
    ranks = np.empty(len(x))
    ranks[order] = (first + last)[group] / 2.0 + 1.0
    return ranks


def _rank_corr(x: np.ndarray, y: np.ndarray) -> float:
    keep = ~(np.isnan(x) | np.isnan(y))
    x, y = x[keep], y[keep]
    if len(x) < 3:
        return float("nan")
    rx, ry = _average_ranks(x), _average_ranks(y)
    if np.std(rx) == 0 or np.std(ry) == 0:
        return float("nan")
    return float(np.corrcoef(rx, ry)[0, 1])


def _sgm(times: np.ndarray, shift: float) -> float:
    return float(np.exp(np.mean(np.log(times + shift))) - shift)


def wilson(k: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """The Wilson score interval of a rate of ``k`` in ``n`` (95 % for the default ``z``).

    Returns ``(nan, nan)`` when ``n`` is 0.
    """
    if n <= 0:
        return float("nan"), float("nan")
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    lo = 0.0 if k <= 0 else max(0.0, float(centre - half))  # exact ends, not rounding residue
    hi = 1.0 if k >= n else min(1.0, float(centre + half))
    return lo, hi


def answered_rows(group: pd.DataFrame) -> pd.DataFrame:
    """Rows where the check gave an answer: a decided status with a verdict."""
    status = group["status"]
    keep = ~status.isin((*NO_ANSWER, "solver_failed")) & group["force_closure"].notna()
    return group[keep]


_METRIC_COLUMNS = ("status", "force_closure", "exact_force_closure", "time_s", "margin",
                   "exact_margin", "exact_eps_l1")  # fmt: skip


def _arrays(frame: pd.DataFrame) -> dict[str, np.ndarray]:
    """The columns :func:`group_metrics` reads, as numpy arrays (verdicts: known, value)."""
    out = {"status": frame["status"].to_numpy(dtype=object)}
    for col in ("force_closure", "exact_force_closure"):
        out[f"{col}_known"] = frame[col].notna().to_numpy()
        out[col] = frame[col].to_numpy(dtype=bool, na_value=False)
    for col in _METRIC_COLUMNS[3:]:
        out[col] = frame[col].to_numpy(dtype=float)
    return out


def group_metrics(group: pd.DataFrame, timing: TimingConfig) -> dict[str, Any]:
    """Metrics of one method x settings (or one cell of a breakdown); see the module docstring.

    Each rate ``r`` comes with its counts ``r_k`` of ``r_n`` for its Wilson interval.
    """
    return _metrics(_arrays(group), timing)


def _metrics(a: dict[str, np.ndarray], timing: TimingConfig) -> dict[str, Any]:
    """:func:`group_metrics` on the arrays of :func:`_arrays`.

    Numpy throughout: a report has hundreds of cells, and each pandas step costs a fraction of a
    millisecond.
    """
    status = a["status"]
    no_verdict = np.isin(status, (*NO_ANSWER, "solver_failed"))
    answered = ~no_verdict & a["force_closure_known"]  # as answered_rows
    labelled = answered & a["exact_force_closure_known"]
    fc, exact = a["force_closure"][labelled], a["exact_force_closure"][labelled]
    neg, pos = int((~exact).sum()), int(exact.sum())
    fp = int((fc & ~exact).sum())
    fn = int((~fc & exact).sum())
    time_s = a["time_s"]
    t = time_s[answered]
    t = t[~np.isnan(t)]
    considered = ~np.isin(status, (SKIPPED, CRASHED))  # counted apart, not charged
    kept = time_s[considered]
    charged = np.where(no_verdict[considered] | np.isnan(kept), timing.time_limit, kept)
    margin = a["margin"][labelled]
    n_labelled = int(labelled.sum())
    return {
        "n": len(status),
        "answered": int(answered.sum()),
        "accuracy": float(np.mean(fc == exact)) if n_labelled else float("nan"),
        "accuracy_k": int((fc == exact).sum()),
        "accuracy_n": n_labelled,
        "fp_rate": fp / neg if neg else float("nan"),
        "fp_rate_k": fp,
        "fp_rate_n": neg,
        "fn_rate": fn / pos if pos else float("nan"),
        "fn_rate_k": fn,
        "fn_rate_n": pos,
        "fp": fp,
        "fn": fn,
        "rho": _rank_corr(margin, a["exact_margin"][labelled]),
        "rho_eps_l1": _rank_corr(margin, a["exact_eps_l1"][labelled]),
        "median_s": float(np.median(t)) if len(t) else float("nan"),
        "p90_s": float(np.quantile(t, 0.9)) if len(t) else float("nan"),
        "sgm_s": _sgm(charged.astype(float), timing.shift) if len(charged) else float("nan"),
        "failures": int(np.isin(status, FAILED).sum()),
        "crashed": int((status == CRASHED).sum()),
        "skipped": int((status == SKIPPED).sum()),
    }


def summarize(frame: pd.DataFrame, timing: TimingConfig | None = None) -> pd.DataFrame:
    """One row per method x settings with the metrics of :func:`group_metrics`."""
    timing = timing or TimingConfig()
    frame = frame if "label" in frame.columns else add_labels(frame)
    rows = []
    for label in run_order(frame):
        group = frame[frame["label"] == label]
        rows.append(
            {
                "label": label,
                "method": group["method"].iloc[0],
                "settings": group["settings"].iloc[0],
                **group_metrics(group, timing),
            }
        )
    table = pd.DataFrame(rows)
    if len(table):
        best = table["sgm_s"].min()
        table["sgm_ratio"] = table["sgm_s"] / best if best > 0 else float("nan")
    return table


def breakdown(
    frame: pd.DataFrame, by: str, metric: str | None, timing: TimingConfig | None = None
) -> pd.DataFrame:
    """``metric`` of each method x settings (rows) for each value of column ``by`` (columns).

    ``metric=None`` gives each cell's whole :func:`group_metrics` dict (None where empty).
    """
    timing = timing or TimingConfig()
    frame = frame if "label" in frame.columns else add_labels(frame)
    values = sorted(frame[by].dropna().unique())
    whole = _arrays(frame)
    cells = frame.groupby(["label", by], sort=False).indices  # one pass, not one per cell
    table = {}
    for label in run_order(frame):
        row = {}
        for v in values:
            rows = cells.get((label, v))
            metrics = None
            if rows is not None and len(rows):
                metrics = _metrics({k: col[rows] for k, col in whole.items()}, timing)
            row[v] = metrics if metric is None else (
                metrics[metric] if metrics is not None else float("nan"))  # fmt: skip
        table[label] = row
    return pd.DataFrame.from_dict(table, orient="index", columns=values)


# ----------------------------------------------------------------------------- formatting
def _pct(x: float) -> str:
    return "-" if x != x else f"{100 * x:.1f}%"


def _percent(x: float) -> str:
    """A fraction as a percentage, with the digits a small rate needs.

    One decimal, or two significant digits of the distance to 0 % or 100 % when that is below
    1 % (an upper bound of 0.04 % must not print as 0.0).
    """
    v = 100 * x
    if 0 < v < 1:
        return f"{v:.2g}"
    if 99 < v < 100:
        gap = f"{100 - v:.2f}" if 100 - v >= 0.1 else f"{100 - v:.2g}"
        decimals = len(gap.split(".")[1]) if "." in gap and "e" not in gap else 4
        return f"{100 - float(gap):.{max(1, decimals)}f}"
    return f"{v:.1f}"


def rate_cell(k: int, n: int) -> str:
    """``k / n`` as a percentage with its 95 % Wilson interval: ``"1.2% [0.4, 3.1]"``."""
    if n <= 0:
        return "-"
    lo, hi = wilson(k, n)
    return f"{_percent(k / n)}% [{_percent(lo)}, {_percent(hi)}]"


def _rate(metrics: Any, name: str) -> str:
    if not isinstance(metrics, dict):  # an empty cell of a breakdown
        return "-"
    return rate_cell(int(metrics[f"{name}_k"]), int(metrics[f"{name}_n"]))


def _time(x: float) -> str:
    if x != x:
        return "-"
    if x < 1e-3:
        return f"{x * 1e6:.0f} us"
    if x < 1:
        return f"{x * 1e3:.3g} ms"
    return f"{x:.3g} s"


def _num(x: float, digits: int = 3) -> str:
    return "-" if x != x else f"{x:.{digits}f}"


SUMMARY_COLUMNS = ("method", "accuracy", "FP rate", "FN rate", "rho", "median", "p90",
                   "sgm ratio", "failures")  # fmt: skip


def summary_rows(summary: pd.DataFrame) -> list[list[str]]:
    """The summary as text cells in :data:`SUMMARY_COLUMNS` order."""
    out = []
    for r in summary.to_dict("records"):
        apart = [f"{r[k]} {k}" for k in ("crashed", "skipped") if r[k]]
        fails = str(r["failures"]) + (f" (+{', +'.join(apart)})" if apart else "")
        out.append([
            r["label"], _rate(r, "accuracy"), _rate(r, "fp_rate"), _rate(r, "fn_rate"),
            _num(r["rho"]), _time(r["median_s"]), _time(r["p90_s"]), _num(r["sgm_ratio"], 2),
            fails,
        ])  # fmt: skip
    return out


def markdown_table(header: Sequence[str], rows: Sequence[Sequence[str]]) -> str:
    """A GitHub Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return "\n".join(lines)


def _breakdown_md(table: pd.DataFrame, by: str, fmt: Any) -> str:
    header = ["method", *[f"{by}={_short(v)}" if by else str(v) for v in table.columns]]
    rows = [[label, *(fmt(v) for v in row)] for label, row in zip(table.index, table.to_numpy(),
                                                                  strict=True)]  # fmt: skip
    return markdown_table(header, rows)


def _section(title: str, body: str, note: str = "") -> str:
    return f"## {title}\n\n" + (f"{note}\n\n" if note else "") + body + "\n"


MU_BINS = (0.0, 0.3, 0.7, np.inf)


def mu_groups(mu: pd.Series) -> pd.Series:
    """The friction coefficients themselves when there are at most 6, else bins of MU_BINS."""
    rounded = mu.round(6)
    if rounded.nunique() <= 6:
        return rounded.map(_short)
    names = [f"[{lo:g}, {hi:g})" for lo, hi in zip(MU_BINS[:-1], MU_BINS[1:], strict=True)]
    return pd.Series(pd.cut(mu, MU_BINS, right=False, labels=names).astype(str), index=mu.index)


def _dataset_section(frame: pd.DataFrame) -> str:
    cases = frame.drop_duplicates("case")
    rows = []
    for (source, model), g in cases.groupby(["source", "model"], sort=True):
        known = g["exact_force_closure"].dropna().astype(bool)
        rows.append([source, model, str(len(g)), f"{int(g['m'].min())}..{int(g['m'].max())}",
                     rate_cell(int(known.sum()), len(known))])  # fmt: skip
    inf = int(np.isinf(cases["exact_margin"]).sum())
    flat = int((cases["exact_margin"].abs() < 1e-6).sum())
    note = (
        f"{len(cases)} cases. Exact labels from `socp` (verdict and s*); {inf} cases have"
        " s* = -inf (no internal force with a positive normal sum exists); "
        f"{flat} have |s*| < 1e-6 (on the boundary to solver accuracy: any verdict there is"
        " noise)."
    )
    header = ["source", "model", "cases", "m", "force closure (exact)"]
    return _section("Dataset", markdown_table(header, rows), note)


def _rate_of(name: str) -> Any:
    return lambda metrics: _rate(metrics, name)


def _time_of(name: str) -> Any:
    return lambda metrics: _time(metrics[name]) if isinstance(metrics, dict) else "-"


#: (title, column, cell format of a cell's metrics, column prefix) of each breakdown table
BREAKDOWNS = (
    ("Accuracy by number of contacts", "m", _rate_of("accuracy"), "m"),
    ("False-positive rate by number of contacts", "m", _rate_of("fp_rate"), "m"),
    ("Accuracy by friction coefficient", "mu_group", _rate_of("accuracy"), "mu"),
    ("Accuracy by source of the cases", "source", _rate_of("accuracy"), ""),
    ("Median time by number of contacts", "m", _time_of("median_s"), "m"),
)


def read_timing(directory: Path) -> tuple[TimingConfig, str]:
    """The timing section and the experiment name from ``config.yaml`` of a results folder."""
    path = directory / "config.yaml"
    if not path.exists():
        return TimingConfig(), directory.name
    try:
        data = yaml.safe_load(path.read_text()) or {}
        return TimingConfig(**data.get("timing", {})), str(data.get("name", directory.name))
    except (yaml.YAMLError, AttributeError, TypeError, ValueError) as error:
        raise ResultsError(f"{path}: not the config.yaml of a run ({error})") from None


def _how_timed(timing: TimingConfig) -> str:
    """How a row's time was taken, as the report's first lines say it."""
    if timing.warm:
        return "warm, median of repeated"
    if timing.repeats == 1:
        return "no warm call, one timed call (the first on each case) with"
    return f"no warm call, median of {timing.repeats} calls (the first one cold) with"


def build_report(frame: pd.DataFrame, timing: TimingConfig, name: str,
                 figures: Sequence[str] = ()) -> str:  # fmt: skip
    """The Markdown report of a results table."""
    frame = add_labels(frame)
    summary = summarize(frame, timing)
    parts = [f"# Experiment `{name}`\n"]
    methods = sorted(frame["method"].unique())
    parts.append(
        f"{frame['case'].nunique()} cases x {len(summary)} method settings"
        f" ({', '.join(methods)}) = {len(frame)} rows. Times: sequential, {_how_timed(timing)}"
        f" `perf_counter_ns` around `evaluate`; sgm shift {_time(timing.shift)},"
        f" no-answer rows charged {_time(timing.time_limit)}.\n"
    )
    parts.append(_dataset_section(frame))
    parts.append(_section("Summary", markdown_table(SUMMARY_COLUMNS, summary_rows(summary))))
    if summary["rho_eps_l1"].notna().any():
        rows = [[r["label"], _num(r["rho"]), _num(r["rho_eps_l1"])]
                for r in summary.to_dict("records")]  # fmt: skip
        parts.append(_section("Margin rank correlation",
                              markdown_table(["method", "rho vs s*", "rho vs exact eps L1"], rows),
                              "Spearman rho of each margin with the exact s* and with the exact"
                              " L1 epsilon of `borst`."))  # fmt: skip
    frame["mu_group"] = mu_groups(frame["mu"])
    for title, column, fmt, prefix in BREAKDOWNS:
        table = breakdown(frame, column, None, timing)
        parts.append(_section(title, _breakdown_md(table, prefix, fmt)))
    bad = frame[frame["status"].isin((*FAILED, CRASHED, SKIPPED))]
    if len(bad):
        counts = bad.groupby(["label", "status"]).size().reset_index(name="rows")
        first = bad.drop_duplicates(["label", "status"]).set_index(["label", "status"])["error"]
        rows = [
            [r["label"], r["status"], str(r["rows"]), str(first[(r["label"], r["status"])])[:90]]
            for r in counts.to_dict("records")
        ]
        parts.append(_section("Failures", markdown_table(["method", "status", "rows",
                                                          "first message"], rows)))  # fmt: skip
    if figures:
        body = "\n".join(f"![{Path(f).stem}](figures/{Path(f).name})" for f in figures)
        parts.append(_section("Figures", body))
    parts.append(_section("Definitions", DEFINITIONS))
    return "\n".join(parts)


def figure_names() -> list[str]:
    """The figures a run can draw: ``name`` for each ``paper_figs/fig_<name>.py`` (sorted)."""
    return sorted(p.stem[len("fig_") :] for p in FIGURE_DIR.glob("fig_*.py"))


def draw_figures(
    directory: Path, console: Any = None, names: Sequence[str] | None = None
) -> list[Path]:
    """Run the ``paper_figs/fig_*.py`` scripts on a results folder; the PNGs written.

    ``names``: only the scripts ``fig_<name>.py`` of these names (default: every script).
    """
    written: list[Path] = []
    if not FIGURE_DIR.is_dir():
        if console is not None:
            console.print(f"[yellow]figure scripts not found[/] (looked in {FIGURE_DIR})")
        return written
    import matplotlib

    matplotlib.use("Agg")
    scripts = sorted(FIGURE_DIR.glob("fig_*.py"))
    if names is not None:
        wanted = set(names)
        scripts = [s for s in scripts if s.stem[len("fig_") :] in wanted]
    for script in scripts:
        name = f"paper_figs_{script.stem}"
        spec = importlib.util.spec_from_file_location(name, script)
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        sys.modules[name] = module  # as an import would (dataclasses look their module up)
        try:
            spec.loader.exec_module(module)
            out = module.main(directory, directory / "figures")
        except GraspbenchError as error:  # the script cannot draw these results: say so
            if console is not None:
                console.print(f"[yellow]{script.name}[/]: {error}")
            continue
        finally:
            sys.modules.pop(name, None)
        if out is not None:
            written.append(Path(out))
        elif console is not None:
            console.print(f"[dim]{script.name}: nothing to draw for these results[/]")
    return written


def write_report(
    directory: str | Path, console: Any = None, figures: bool | Sequence[str] = True
) -> Path:
    """(Re)write ``report.md`` (and the figures) of a results folder from its table.

    ``figures``: draw every figure (True), none (False: the report shows the PNGs already in
    ``figures/``), or those of these names (:func:`figure_names`).
    """
    d = Path(directory)
    frame = read_results(d)
    timing, name = read_timing(d)
    if figures is True or (not isinstance(figures, bool) and figures):
        pngs = draw_figures(d, console, None if figures is True else list(figures))
    else:
        pngs = sorted((d / "figures").glob("*.png"))
    path = d / "report.md"
    path.write_text(build_report(frame, timing, name, [str(p) for p in pngs]))
    return path


def wide_console() -> Any:
    """A rich console; 180 columns wide when writing to a file or a pipe."""
    from rich.console import Console

    console = Console()
    return console if console.is_terminal else Console(width=180)


def print_summary(frame: pd.DataFrame, timing: TimingConfig, console: Any) -> None:
    """Print the summary as a rich table."""
    from rich.table import Table

    summary = summarize(add_labels(frame), timing)
    table = Table(title=f"{frame['case'].nunique()} cases: accuracy against socp, and time")
    for col in SUMMARY_COLUMNS:
        left = col == "method"
        rate = col in ("accuracy", "FP rate", "FN rate")  # a rate and its interval on one line
        table.add_column(col, justify="left" if left else "right", no_wrap=left or rate)
    for row in summary_rows(summary):
        table.add_row(*row)
    console.print(table)


__all__ = [
    "SUMMARY_COLUMNS",
    "add_labels",
    "breakdown",
    "build_report",
    "draw_figures",
    "figure_names",
    "group_metrics",
    "markdown_table",
    "print_summary",
    "read_timing",
    "wide_console",
    "summarize",
    "write_report",
]
