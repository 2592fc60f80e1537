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


def _run(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.table import Table

    from graspbench.methods import describe_methods, unavailable

    rows = describe_methods()
    if args.json:
        print(json.dumps({"methods": rows, "unavailable": unavailable}, indent=2))
        return 0
    table = Table(title=f"{len(rows)} installed force-closure checks", show_lines=True)
    columns = ("name", "family", "cones", "margin", "options", "reference")
    for col in columns:
        table.add_column(col, overflow="fold")
    for r in rows:
        table.add_row(*(r[c] for c in columns))
    console = Console(width=160)
    console.print(table)
    for name, why in sorted(unavailable.items()):
        console.print(f"[yellow]not installed[/]: {name} ({why})")
    return 0
