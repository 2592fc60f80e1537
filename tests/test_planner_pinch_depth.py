"""At what depth a pinch meets a round object: the widest chord along its opposition axis.

Known answers built by hand: a roll 63 mm across lying under a top approach (heldout5
36_roll_table093's size). The pinch presses two faces parallel to the approach; on a box those
are the object's faces at every depth, on a roll the box's faces touch it only at its axis's
height. Slid towards the top as the other styles are (GRCdes's near face on the box's), its
contacts sit 11.5 mm above the axis, inward normals 21 degrees down, and four of them hold
0.10 kg within 5 N each at friction 0.5; at the equator they hold 2 mu fmax = 5 N (0.51 kg).
"""

from __future__ import annotations

import numpy as np
import pytest

from graspbench.planner import palm
from graspbench.planner.ocp import OCP
from graspbench.planner.selection import match
from graspbench.planner.styles import load_styles, max_held_mass

RADIUS = 0.0315
CENTRE = np.array([0.5, 0.0, 0.8])


def _box(axis_of_revolution: np.ndarray | None) -> OCP:
    """A 120 x 63 x 63 mm box lying along world x (a roll when it has an axis of revolution)."""
    return OCP(CENTRE, np.eye(3), np.array([0.12, 2 * RADIUS, 2 * RADIUS]),
               axis_of_revolution=axis_of_revolution)  # fmt: skip


def _top_centres(style_name: str, box: OCP, mass: float) -> set[float]:
    """Heights [m] of GRCdes's centre over the top approaches of ``box`` by that style."""
    style = next(s for s in load_styles("hdh") if s.name == style_name)
    m = match(style, box, mass)
    assert m is not None
    top = [c for c in palm.nominal_poses(m, box) if c.grc_pose[2, 2] == pytest.approx(-1.0)]
    assert top  # the top face offers the style
    return {round(float(c.grc_pose[2, 3]), 6) for c in top}


def test_a_pinch_meets_a_lying_roll_at_its_axis_height_a_box_below_its_top():
    roll, box = _box(np.array([1.0, 0.0, 0.0])), _box(None)
    # the pinch (GRCdes 40 mm deep) on the roll: at the axis, not slid
    assert _top_centres("pinch4-mid", roll, 0.34) == {CENTRE[2]}
    # on a box of the same size: slid half of 63 - 40 mm towards the top, as before
    assert _top_centres("pinch4-mid", box, 0.34) == {round(CENTRE[2] + 0.0115, 6)}
    # the seed's styles keep their rule on the roll (fingertip4-mid, GRCdes 45 mm deep)
    assert _top_centres("fingertip4-mid", roll, 0.2) == {round(CENTRE[2] + 0.009, 6)}


def _pinch_on_roll(height: float) -> tuple[np.ndarray, np.ndarray]:
    """Thumb on one side, three fingers 32 mm apart on the other, ``height`` [m] over the axis."""
    s = np.sqrt(RADIUS**2 - height**2)
    points = np.array([[0.0, -s, height]] + [[y, s, height] for y in (-0.032, 0.0, 0.032)])
    normals = -points * np.array([0.0, 1.0, 1.0]) / RADIUS  # inward, across the axis (x)
    return points, normals


def test_pinch_contacts_at_the_equator_hold_what_the_slid_ones_drop():
    down = np.array([0.0, 0.0, -1.0])
    at_axis = max_held_mass(*_pinch_on_roll(0.0), np.zeros(3), down, 0.5, 5.0)
    slid = max_held_mass(*_pinch_on_roll(0.0115), np.zeros(3), down, 0.5, 5.0)
    assert at_axis == pytest.approx(2 * 0.5 * 5.0 / 9.81, rel=1e-4)  # 0.51 kg
    assert slid == pytest.approx(0.102, abs=0.002)  # less than a third of the 0.34 kg roll
