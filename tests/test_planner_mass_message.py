"""A failed plan names the styles that the object's mass alone ruled out (eq. 4-5)."""

from __future__ import annotations

from graspbench.planner.planner import build_world, object_boxes, plan
from graspbench.planner.scenario import load_scenario
from graspbench.planner.selection import ruled_out_by_mass, select_styles
from graspbench.planner.styles import load_styles


def _can(mass: float) -> dict:
    return {
        "name": "can_of_mass",
        "robot": "talos_hdh",
        "object": {"name": "can_200ml", "mass": mass, "xy": [0.45, -0.2]},
        "environment": {"kind": "table", "height": 0.75, "distance": 0.3},
        "method": "socp",
    }


def test_a_can_too_heavy_for_every_style_says_which_mass_ranges_it_left():
    r = plan(_can(3.0))
    assert not r.success
    assert r.message == (
        "no grasp style fits the object (eq. 1-5); the object's 3.000 kg rules out styles that"
        " fit its size: fingertip3 (0-0.25 kg), fingertip4 (0-0.3 kg), envelope4 (0.2-1.5 kg),"
        " envelope3 (0.2-1.07 kg), pinch4 (0-0.5 kg)"
    )


def test_only_styles_that_fit_the_size_and_not_the_mass_are_named():
    styles = load_styles("hdh")
    cfg = load_scenario(_can(0.4))
    boxes, _ = object_boxes(cfg, build_world(cfg))
    # 0.4 kg: over the fingertip styles' 0.25/0.30 kg, inside the envelopes' and the pinch's
    assert ruled_out_by_mass(styles, boxes, 0.4) == (
        "the object's 0.400 kg rules out styles that fit its size: fingertip3 (0-0.25 kg),"
        " fingertip4 (0-0.3 kg)"
    )
    kinds = {m.style.kind for m in select_styles(styles, boxes, 0.4)}
    assert kinds and not kinds & {"fingertip3", "fingertip4"}
    # 0.1 kg: under the envelopes' 0.2 kg lower bound (eq. 5), inside every other range
    assert ruled_out_by_mass(styles, boxes, 0.1) == (
        "the object's 0.100 kg rules out styles that fit its size: envelope4 (0.2-1.5 kg),"
        " envelope3 (0.2-1.07 kg)"
    )
    assert ruled_out_by_mass(styles, boxes, 0.22) == ""  # every style that fits admits it


def test_every_kind_has_a_family():
    # the failure message names the weighed rounds' styles by family ("its fingertip styles")
    from graspbench.planner.styles import FAMILY, KINDS

    assert set(FAMILY) == set(KINDS)
    assert {FAMILY[k] for k in KINDS} == {"fingertip", "envelope", "pinch"}
