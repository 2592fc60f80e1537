"""The planner's held-out sets as one Markdown table: a row per set and the sums, from the CSVs.

``python paper_figs/table_planner_heldout.py [results/planner]`` prints, for the general
scenes, every hand-written held-out set (``heldout``, ``heldout2``, ``heldout3``) and every set
``make_heldout4.py`` drew (``heldout4`` on): its plans, how many found a grasp, how many of those
hold the object's weight at fmax, and how many plan with ``planner.hold_weight`` (the
``planner_<set>_hold_weight.csv`` beside it), each with its 95 % Wilson interval; then the sums
of the sets seen in development (``heldout4`` to ``heldout18``) and of those nobody had seen
before their only run (:data:`FIRST_UNSEEN` on).
"""

from __future__ import annotations

import re
import sys
from pathlib import Path

import pandas as pd

from graspbench.exceptions import ResultsError
from graspbench.harness.report import rate_cell

#: the first set drawn and committed before any run of it (heldout19-22 were run once on the
#: planner before its light-envelope round, heldout23 on after it; heldout20's committed table is
#: a re-run after that round, which planned one more of its poses: of heldout19-50's 2,560
#: poses, 2,417 planned at their only or first run)
FIRST_UNSEEN = 19
_SET = re.compile(r"^planner_(general|heldout(\d*))\.csv$")


def results_folder(results_dir: Path) -> Path:
    """``results_dir`` as a folder; :class:`ResultsError` if it is not one."""
    folder = Path(results_dir)
    if not folder.is_dir():
        raise ResultsError(f"{folder}: does not exist")
    return folder


def read_plans(path: Path, columns: tuple[str, ...] = ()) -> pd.DataFrame:
    """A planner experiment's CSV, ``success`` as booleans; :class:`ResultsError` naming the
    file when ``success`` or one of ``columns`` is missing."""
    table = pd.read_csv(path)
    missing = {"success", *columns} - set(table.columns)
    if missing:
        raise ResultsError(f"{path}: missing column(s) {sorted(missing)}")
    table["success"] = table["success"].astype(str).str.lower().eq("true")
    return table


def _counts(path: Path) -> tuple[int, int, int]:
    """(plans, planned, planned holding the weight) of one table."""
    table = read_plans(path, ("mass_kg", "held_mass_kg"))
    ok = table["success"]
    held = ok & (table["held_mass_kg"] >= table["mass_kg"])
    return len(table), int(ok.sum()), int(held.sum())


def rows(results_dir: Path) -> list[dict[str, int | str]]:
    """One record per set (name, number, plans, planned, held, hold_weight plans and planned)."""
    folder = results_folder(results_dir)
    out = []
    for path in sorted(folder.iterdir()):
        found = _SET.match(path.name)
        if found is None:
            continue
        number = -1 if found.group(1) == "general" else int(found.group(2) or 1)
        n, k, held = _counts(path)
        weighed = path.with_name(path.stem + "_hold_weight.csv")
        wn, wk = _counts(weighed)[:2] if weighed.is_file() else (0, 0)
        out.append({"set": found.group(1), "number": number, "plans": n, "planned": k,
                    "held": held, "hw_plans": wn, "hw_planned": wk})  # fmt: skip
    if not out:
        raise ResultsError(f"{folder}: no planner_general.csv or planner_heldout*.csv")
    return sorted(out, key=lambda r: int(r["number"]))


def _line(label: str, n: int, k: int, held: int, wn: int, wk: int) -> str:
    weighed = rate_cell(wk, wn) if wn else "-"
    return f"| {label} | {k} of {n}, {rate_cell(k, n)} | {rate_cell(held, n)} | {weighed} |"


def table(results_dir: Path) -> str:
    """The Markdown table (header, a row per set, the two sums)."""
    records = rows(results_dir)
    lines = ["| set | planned | holds its weight | planned with `hold_weight` |",
             "|---|---|---|---|"]  # fmt: skip
    for r in records:
        lines.append(_line(str(r["set"]), int(r["plans"]), int(r["planned"]),
                           int(r["held"]), int(r["hw_plans"]), int(r["hw_planned"])))  # fmt: skip
    for label, low, high in (("heldout4-18 together (seen in development)", 4, FIRST_UNSEEN - 1),
                             (f"heldout{FIRST_UNSEEN}-on together (committed before any run)",
                              FIRST_UNSEEN, 10**6)):  # fmt: skip
        part = [r for r in records if low <= int(r["number"]) <= high]
        if part:
            sums = [sum(int(r[key]) for r in part)
                    for key in ("plans", "planned", "held", "hw_plans", "hw_planned")]  # fmt: skip
            lines.append(_line(f"**{label}**", *sums))
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    folder = Path(args[0]) if args else Path("results/planner")
    try:
        print(table(folder))
    except ResultsError as error:
        print(f"{Path(sys.argv[0]).name}: error: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
