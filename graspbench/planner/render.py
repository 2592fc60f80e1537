"""Pictures of a planned grasp: the hand with contacts and friction cones, and the whole robot."""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from graspbench.planner.result import PlanResult


def render_result(
    result: PlanResult,
    scenario: str | Path | Mapping[str, Any],
    overrides: Iterable[str] | Mapping[str, Any] = (),
    path: str | Path = "grasp.png",
    view: str | tuple[float, float] = (20.0, 200.0),
) -> list[Path]:
    """Draw ``result`` to ``path`` (hand close-up) and ``<stem>_robot<suffix>`` (whole robot).

    ``view`` is the close-up's (elevation, azimuth) [deg] or a named view of
    :data:`graspbench.robots.render.VIEWS`. Returns the written paths. A failed plan draws the
    robot at its start with the object.
    """
    from graspbench.planner.planner import build_world
    from graspbench.planner.scenario import load_scenario
    from graspbench.robots.render import render_png

    cfg = load_scenario(scenario, overrides)
    world = build_world(cfg)
    robot = world["robot"]
    q = result.q if result.q is not None else robot.q0
    items: list[Any] = [(world["object"], world["object_pose"])]
    if world["environment"] is not None:
        items.append(world["environment"])
    title = (
        f"{result.scenario}: {result.style} / {result.fallback}"
        f" / {result.method} {'pass' if result.force_closure else 'fail'}"
        f" (socp {result.exact_force_closure})"
        if result.success
        else f"{result.scenario}: no grasp ({result.message[:60]})"
    )
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    hand_links = [robot.palm_link] + [lk for v in robot.links.values() for lk in v]
    hand = render_png(
        robot, q, items[:1], result.contacts, out, view,
        contact_pose=world["object_pose"], focus="hand", title=title, links=hand_links,
    )  # fmt: skip
    whole = render_png(
        robot, q, items, result.contacts, out.with_name(f"{out.stem}_robot{out.suffix}"),
        (15.0, 215.0), contact_pose=world["object_pose"], focus="all", title=title,
    )  # fmt: skip
    return [hand, whole]
