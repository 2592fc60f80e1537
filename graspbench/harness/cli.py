"""``graspbench run CONFIG`` and ``graspbench report RESULTS_DIR``."""

from __future__ import annotations

import argparse
from typing import Any

#: the examples of ``run --help`` and ``report --help``: (command, what it does); each one is
#: run by the tests (tests/test_harness_cli.py)
EXAMPLES: dict[str, list[tuple[str, str]]] = {
    "run": [
        ("graspbench run experiments/fc_compare.yaml",
         "the main job, into runs/fc_compare/ (a folder git ignores)"),
        ("graspbench run experiments/fc_compare.yaml --output results/fc_compare --rerun",
         "refresh the committed reference results"),
        ("graspbench run experiments/fc_compare.yaml --set dataset.parts.0.n=10"
         " --set dataset.parts.1.n=1 --set output.figures=false --set executor.kind=local"
         " --output runs/quick",
         "a small version: 10 random grasps, 2 boundary cases, labelled in this process"
         " (no worker processes to start), no figures"),
    ],
    "report": [
        ("graspbench report runs/quick --no-figures", "report.md again from its results.csv"),
    ],
}  # fmt: skip


def _epilog(command: str) -> str:
    lines = ["examples:"]
    for cmd, what in EXAMPLES[command]:
        lines += [f"  {cmd}", f"      {what}"]
    return "\n".join(lines)


def register(sub: Any) -> None:
    """Add the ``run`` and ``report`` sub-commands."""
    p = sub.add_parser(
        "run",
        help="run (or resume) an experiment: every check on every case, timed, then a report",
        description="Run an experiment file (for example experiments/fc_compare.yaml). A rerun"
        " of the same config resumes where it stopped; one run at a time per output folder.",
        epilog=_epilog("run"),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("config", help="experiment YAML file")
    p.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="KEY.PATH=VALUE",
        help="override a config key (value read as YAML, list items by index); repeatable,"
        " e.g. --set timing.repeats=5",
    )
    p.add_argument("--rerun", action="store_true", help="recompute every row (no resume)")
    p.add_argument(
        "--retry-crashed",
        action="store_true",
        help="compute the rows recorded as crashed again (the process died twice in them)",
    )
    p.add_argument(
        "--output",
        default=None,
        help="results folder (default: output.dir of the file, else runs/NAME)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=_run)

    r = sub.add_parser(
        "report",
        help="rewrite report.md and every figure of a results folder from its table",
        epilog=_epilog("report"),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    r.add_argument("results_dir", help="a results folder (holding results.csv)")
    r.add_argument("--no-figures", action="store_true", help="only the Markdown report")
    r.set_defaults(func=_report)


def _run(args: argparse.Namespace) -> int:
    from graspbench.harness.runner import run_experiment

    run_experiment(
        args.config,
        args.overrides,
        rerun=args.rerun,
        retry_crashed=args.retry_crashed,
        output=args.output,
        progress=not args.quiet,
    )
    return 0


def _report(args: argparse.Namespace) -> int:
    from pathlib import Path

    from graspbench.harness.report import print_summary, read_timing, wide_console, write_report
    from graspbench.harness.results import read_results

    directory = Path(args.results_dir)
    frame = read_results(directory)  # a missing or garbage table: ResultsError naming the file
    timing, _ = read_timing(directory)
    console = wide_console()
    path = write_report(directory, console=console, figures=not args.no_figures)
    print_summary(frame, timing, console)
    console.print(f"report: {path}")
    return 0
