"""``graspbench methods``: list the installed force-closure checks."""

from __future__ import annotations

import argparse
import json
from typing import Any


def register(sub: Any) -> None:
    """Add the ``methods`` sub-command."""
    p = sub.add_parser("methods", help="list the installed force-closure checks")
    p.add_argument("--json", action="store_true", help="print JSON instead of a table")
    p.set_defaults(func=_run)


#: relative column widths when the table has to fold its cells to fit the terminal
_RATIO = {"margin": 3, "options": 2, "reference": 2}


def _run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    from graspbench.methods import describe_methods, unavailable

    rows = describe_methods()
    if args.json:
        print(json.dumps({"methods": rows, "unavailable": unavailable}, indent=2))
        return 0
    console = Console()  # the terminal's width (COLUMNS, else 80 when not a terminal)
    wide = console.width >= 140
    columns = ("name", "family", "cones", "margin", "options") + (("reference",) if wide else ())
    table = Table(
        title=f"{len(rows)} installed force-closure checks",
        show_lines=True,
        expand=not wide,  # fold the cells to the width of a narrow terminal
        caption=None if wide else "references: graspbench methods --json, or a wider terminal",
    )
    for col in columns:
        table.add_column(col, overflow="fold", no_wrap=col == "name", ratio=_RATIO.get(col))
    for r in rows:
        table.add_row(*(r[c] for c in columns))
    console.print(table)
    for name, why in sorted(unavailable.items()):
        console.print(f"[yellow]not installed[/]: {name} ({why})")
    return 0
