"""``graspbench plan``: plan a grasp for a scenario, or run the planner experiment.

graspbench plan SCENARIO.yaml [--method NAME] [--set key=value ...] [--json OUT]
[--render OUT.png]
graspbench plan --experiment experiments/planner_methods.yaml [--out DIR] [--set ...]
"""

from __future__ import annotations

import argparse
from typing import Any


def register(sub: Any) -> None:
    """Add the ``plan`` sub-command."""
    p = sub.add_parser(
        "plan",
        help="plan a humanoid grasp for a scenario (or run the planner experiment)",
        description="HRP-style grasp planner (Harada et al.): styles, OCP, palm candidates,"
        " Algorithm 1, whole-body fallback; any installed force-closure check.",
    )
    p.add_argument("scenario", nargs="?", help="scenario YAML (experiments/scenarios/*.yaml)")
    p.add_argument("--method", help="force-closure check (default: the scenario's)")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="override a key")
    p.add_argument("--json", metavar="OUT", help="write the result as JSON")
    p.add_argument("--render", metavar="OUT.png", help="draw the grasp (and OUT_robot.png)")
    p.add_argument("--experiment", metavar="YAML", help="run the planner experiment instead")
    p.add_argument("--out", metavar="DIR", help="experiment output directory")
    p.set_defaults(func=_run)


def _mm(value: float | None) -> str:
    return "None" if value is None else f"{value * 1e3:.1f} mm"


def _run(args: argparse.Namespace) -> int:
    from graspbench.exceptions import ConfigError

    if args.experiment:
        from graspbench.planner.dataset import run_experiment

        table = run_experiment(args.experiment, args.set, out=args.out)
        print(table)
        return 0
    if not args.scenario:
        raise ConfigError("plan: give a SCENARIO.yaml (or --experiment YAML)")
    from graspbench.planner.planner import plan_safely

    result = plan_safely(args.scenario, args.set, method=args.method)
    summary = result.to_dict()
    line = (
        f"{summary['scenario']}: {'success' if result.success else 'FAILED'}"
        f" style={result.style} region={result.region}/{result.regions} fallback={result.fallback}"
        f" method={result.method} force_closure={result.force_closure}"
        f" margin={summary['margin']} exact={result.exact_force_closure}"
        f" accept={result.accept} clearance={_mm(result.clearance)}"
        f" edge_contacts={result.edge_contacts}"
        f" attempts={result.attempts} total={result.timings['total_s'] * 1e3:.0f} ms"
        f" (force closure {result.timings['force_closure_s'] * 1e3:.2f} ms)"
    )
    print(line)
    if result.exact_rejected:  # never "success" alone for a grasp the exact test rejects
        print(f"  accepted by {result.method}, rejected by the exact test")
    if result.held_mass is not None and result.mass is not None:  # what the contacts hold
        verdict = "holds" if result.held_mass >= result.mass else "does NOT hold"
        print(
            f"  the grasp {verdict} the object's {result.mass:.3g} kg within fmax: its contacts"
            f" hold up to {result.held_mass:.3g} kg"
        )
    if not result.success or result.accepted_untested:
        print(f"  {result.message}")
    if args.json:
        result.write_json(args.json)
    if args.render:
        from graspbench.planner.render import render_result

        for path in render_result(result, args.scenario, args.set, args.render):
            print(f"  wrote {path}")
    if args.json:
        print(f"  wrote {args.json}")
    return 0 if result.success else 1
