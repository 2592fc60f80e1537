"""The last round: fingertip styles above their mass range, each grasp weighed.

The fingertip kinds' ranges (0-0.25 kg, 0-0.30 kg) are the seed's setting for its can; once
every other round found none, ``selection.heavier_fingertips`` offers them above it with
``weighed`` set, and Algorithm 1 accepts only a grasp that holds the object's weight at fmax.
"""

from __future__ import annotations

import numpy as np
import pytest

from graspbench.planner.ocp import OCP
from graspbench.planner.planner import plan
from graspbench.planner.selection import can_carry, heavier_fingertips, match, select_styles
from graspbench.planner.styles import load_styles


def _box(edges) -> OCP:
    return OCP(np.array([0.5, 0.0, 0.9]), np.eye(3), np.array(edges, dtype=float))


def test_only_fingertip_styles_over_their_range_are_offered_and_all_are_weighed():
    styles = load_styles("hdh")
    box = _box([0.06, 0.06, 0.10])  # a can's box: every kind has a size that fits it
    # 0.28 kg: over fingertip3's 0.25 kg, inside fingertip4's 0.30 kg
    heavier = heavier_fingertips(styles, [box], 0.28)
    assert heavier and {m.style.kind for m in heavier} == {"fingertip3"}
    assert all(m.weighed and m.mass == 0.28 for m in heavier)
    assert all(match(m.style, box, 0.28) is None for m in heavier)  # eq. (4) ruled them out
    # 0.4 kg: over both; the seed's round offers neither, this round both
    kinds = {m.style.kind for m in heavier_fingertips(styles, [box], 0.4)}
    assert kinds == {"fingertip3", "fingertip4"}
    assert not {m.style.kind for m in select_styles(styles, [box], 0.4)} & kinds
    # inside both ranges: nothing for this round (the first round has them)
    assert heavier_fingertips(styles, [box], 0.2) == []
    # ranked by eq. (3), as the first round
    costs = [m.cost for m in heavier]
    assert costs == sorted(costs)


def test_a_mass_no_fingertip_grasp_could_carry_is_not_tried():
    styles = load_styles("hdh")
    three = next(s for s in styles if s.name == "fingertip3-mid")
    # three contacts x 5 N x sqrt(1 + 0.25) / 9.81 = 1.709 kg
    assert can_carry(three, 1.70, 5.0, 0.5) and not can_carry(three, 1.72, 5.0, 0.5)
    assert can_carry(three, 3.4, 10.0, 0.5)  # twice the force limit, twice the mass
    box = _box([0.06, 0.06, 0.10])
    assert {m.style.kind for m in heavier_fingertips(styles, [box], 2.0)} == {"fingertip4"}
    assert heavier_fingertips(styles, [box], 3.0) == []


def _can(mass: float) -> list[str]:
    """can_breast (its 0.15 kg can plans fingertip4-large) at ``mass``, fingertip styles only."""
    return [f"object.mass={mass}", "planner.fallbacks=[arm]",
            "planner.styles=[fingertip4-large,fingertip3-large]"]  # fmt: skip


def test_a_can_over_the_range_is_planned_only_by_a_grasp_that_holds_it():
    # 0.5 kg: the first round has no style; the weighed round finds a grasp holding 0.508 kg
    r = plan("experiments/scenarios/can_breast.yaml", _can(0.5), method="socp")
    assert r.success, r.message
    assert r.message.startswith("grasp found with a fingertip style above its mass range")
    assert r.held_mass >= r.mass == pytest.approx(0.5)
    # 0.6 kg: force-closed grasps are found, none holds the can at 5 N: the plan fails, and
    # says so
    r = plan("experiments/scenarios/can_breast.yaml", _can(0.6), method="socp")
    assert not r.success
    assert r.counts.get("rejected_weight_not_held", 0) > 0
    assert r.message.endswith(
        "(its fingertip styles, tried last with each grasp weighed, found none that holds it)"
    )


def test_a_bottle_just_over_the_fingertip_range_is_held_by_the_weighed_round():
    # heldout10 09_revolved_shelf094 (0.276 kg, a 146 mm body of revolution on a 0.94 m shelf):
    # with every style, no envelope closes on it and fingertip4 finds nothing (12 s, 500
    # attempts; here the fingertip styles alone and the arm); fingertip3, above its 0.25 kg,
    # plans on the last round, and the grasp holds the bottle's weight at 5 N
    overrides = {"planner": {"accept": "exact", "fallbacks": ["arm"],
                             "styles": ["fingertip3-large", "fingertip4-large"]}}  # fmt: skip
    r = plan("experiments/scenarios/heldout10/09_revolved_shelf094.yaml", overrides, method="socp")
    assert r.success, r.message
    assert r.style == "fingertip3-large"
    assert "above its mass range" in r.message
    assert r.exact_force_closure
    assert r.held_mass >= r.mass == pytest.approx(0.276)
