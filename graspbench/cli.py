"""The ``graspbench`` command: ``run | report | plan | methods | models | bench | compile``.

Each area owns its sub-commands: a module listed in :data:`COMMAND_MODULES` defines
``register(subparsers)``, which adds its parsers and sets ``func(args) -> int`` on each. This file
only wires them up, so areas never edit one another's code.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from collections.abc import Sequence

from graspbench.exceptions import GraspbenchError

#: modules that register sub-commands, in the order they appear in ``--help``
COMMAND_MODULES = (
    "graspbench.harness.cli",  # run, report
    "graspbench.planner.cli",  # plan
    "graspbench.cli_methods",  # methods
    "graspbench.robots.cli",  # models
    "graspbench.bench",  # bench
    "graspbench.compile",  # compile
)


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser (sub-commands of every installed area)."""
    parser = argparse.ArgumentParser(
        prog="graspbench",
        description="Force-closure checks compared honestly, and a humanoid grasp planner.",
    )
    from graspbench import __version__

    parser.add_argument("--version", action="version", version=f"graspbench {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as error:
            if error.name == name:  # that area is not built yet
                continue
            raise
        module.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if getattr(args, "func", None) is None:
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except GraspbenchError as error:
        print(f"graspbench {args.command}: error: {error}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as error:  # Ctrl-C, or SIGTERM/SIGHUP during a run
        why = f" ({error})" if str(error) else ""
        print(f"graspbench {args.command}: interrupted{why}", file=sys.stderr)
        return 130
    except OSError as error:  # a file that cannot be read or written: say which, no traceback
        where = f" {error.filename}" if error.filename else ""
        reason = error.strerror or error
        print(f"graspbench {args.command}: error:{where}: {reason}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
