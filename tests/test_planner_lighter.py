"""The last round for light objects: envelope styles below their mass range, each grasp weighed.

The envelope kinds' lower bound (0.2 kg, eq. 5) is the seed's choice of a fingertip grasp for a
light object, not a limit of the grasp. Once every other round found none,
``selection.lighter_envelopes`` offers them below it with ``weighed`` set, and Algorithm 1
accepts only a grasp that holds the object's weight at fmax.
"""

from __future__ import annotations

import numpy as np
import pytest

from graspbench.planner.dataset import _params, pose_overrides
from graspbench.planner.ocp import OCP
from graspbench.planner.planner import plan
from graspbench.planner.scenario import load_scenario
from graspbench.planner.selection import (
    heavier_fingertips,
    lighter_envelopes,
    match,
    select_styles,
)
from graspbench.planner.styles import load_styles

CENTRE = np.array([0.5, 0.0, 0.9])


def test_only_envelope_styles_under_their_range_are_offered_and_all_are_weighed():
    styles = load_styles("hdh")
    box = OCP(CENTRE, np.eye(3), np.array([0.06, 0.06, 0.10]))  # a can's: every kind fits it
    lighter = lighter_envelopes(styles, [box], 0.1)
    assert lighter and {m.style.kind for m in lighter} == {"envelope3", "envelope4"}
    assert all(m.weighed and m.mass == 0.1 for m in lighter)
    assert all(match(m.style, box, 0.1) is None for m in lighter)  # eq. (5) ruled them out
    first = {m.style.kind for m in select_styles(styles, [box], 0.1)}
    assert not first & {"envelope3", "envelope4"}
    # eq. (5) is strict (mass > mass_min): at 0.2 kg the first round has no envelope, this one
    # has them; above it the first round has them and this one none
    assert {m.style.kind for m in lighter_envelopes(styles, [box], 0.2)} == {
        "envelope3",
        "envelope4",
    }
    assert all(match(m.style, box, 0.2) is None for m in lighter_envelopes(styles, [box], 0.2))
    assert lighter_envelopes(styles, [box], 0.21) == []
    assert lighter_envelopes(styles, [box], 0.5) == []
    # an object is never in both weighed rounds: 0.1 kg is inside every fingertip range
    assert heavier_fingertips(styles, [box], 0.1) == []
    # a box no envelope size fits (eq. 1-2) gives nothing, whatever the mass
    assert lighter_envelopes(styles, [OCP(CENTRE, np.eye(3), np.full(3, 0.01))], 0.1) == []
    costs = [m.cost for m in lighter]
    assert costs == sorted(costs)  # ranked by eq. (3), as the first round


def _prism(mass: float) -> dict:
    """heldout20 07_prism3_shelf043 at its experiment's pose 1 (a 0.1 kg triangular prism on a
    0.43 m fridge shelf; every style's round found none there), envelope3-large only."""
    path = "experiments/scenarios/heldout20/07_prism3_shelf043.yaml"
    over = pose_overrides(load_scenario(path), 1, 0, _params({"jitter_xy": 0.03,
                                                              "jitter_yaw": 3.14159}))  # fmt: skip
    over["object"]["mass"] = mass
    over["planner"].update(accept="exact", styles=["envelope3-large"])
    return over


@pytest.mark.parametrize("mass", [0.1, 0.15])
def test_a_light_prism_is_planned_by_an_envelope_under_its_range_that_holds_it(mass):
    r = plan("experiments/scenarios/heldout20/07_prism3_shelf043.yaml", _prism(mass),
             method="socp")  # fmt: skip
    assert r.success, r.message
    assert r.style == "envelope3-large" and r.fallback == "squat"
    assert r.message.startswith("grasp found with an envelope style below its mass range")
    assert r.exact_force_closure
    assert r.held_mass >= r.mass == pytest.approx(mass)


def test_a_light_prism_no_envelope_grasp_holds_fails_and_says_why():
    # 0.19 kg: the envelopes found hold 0.13-0.19 kg at 5 N; none is accepted
    r = plan("experiments/scenarios/heldout20/07_prism3_shelf043.yaml", _prism(0.19),
             method="socp")  # fmt: skip
    assert not r.success
    assert r.counts.get("rejected_weight_not_held", 0) > 0
    assert r.message.endswith(
        "(its envelope styles, tried last with each grasp weighed, found none that holds it)"
    )
