"""Palm poses turned about a body of revolution's axis and about the approach (turns.py).

Known answers on a hand-built roll 40 mm across and 180 mm long lying along world x (the size
of heldout5 28_roll_shelf071 and heldout6 15_roll_shelf062): every turned pose approaches and
opposes across the axis, the opposition leans at most atan(mu) off the across-axis direction,
the box's own poses are left to the earlier rounds, and a box that is not round offers none.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from graspbench.planner import turns
from graspbench.planner.ocp import OCP
from graspbench.planner.selection import match
from graspbench.planner.styles import load_styles

AXIS = np.array([1.0, 0.0, 0.0])


def _roll(axis: np.ndarray | None) -> OCP:
    return OCP(np.array([0.5, 0.0, 0.8]), np.eye(3), np.array([0.18, 0.04, 0.04]),
               axis_of_revolution=axis)  # fmt: skip


def _match(name: str, box: OCP):  # type: ignore[no-untyped-def]
    style = next(s for s in load_styles("hdh") if s.name == name)
    m = match(style, box, 0.1)
    assert m is not None
    return m


def test_turned_poses_lie_across_the_axis_within_the_friction_cone() -> None:
    box = _roll(AXIS)
    m = _match("fingertip4-mid", box)
    poses = turns.turned_poses(m, box, 0.5)
    limit = math.atan(0.5)
    thetas = {round(c.turn[0], 9) for c in poses}
    psis = {round(c.turn[1], 9) for c in poses}
    # six approaches per quarter turn about the axis, seven opposition turns up to atan(mu)
    assert thetas == {round(j * math.pi / 12, 9) for j in range(6)}
    assert psis == {round(k / 3 * limit, 9) for k in range(-3, 4)}
    assert (0.0, 0.0) not in {c.turn for c in poses}  # the box's own poses: earlier rounds
    for c in poses:
        rot = c.grc_pose[:3, :3]
        assert abs(rot[:, 2] @ AXIS) == pytest.approx(0.0, abs=1e-12)  # approach across
        # the opposition leans psi off the across-axis direction, towards the axis
        assert abs(rot[:, 0] @ AXIS) == pytest.approx(abs(math.sin(c.turn[1])), abs=1e-12)
        assert np.allclose(rot.T @ rot, np.eye(3))
        assert np.allclose(c.palm_pose, c.grc_pose @ np.linalg.inv(m.style.grc_des.pose))
    # four faces across the axis x two across-axis rotations x 6 x 7 less the 8 own poses
    assert len(poses) == 4 * 2 * 6 * 7 - 8
    assert poses[1].name.startswith("fingertip4-mid@r0/f")
    assert "/t0/p-18" in poses[1].name


def test_a_chord_beyond_grcmin_or_grcmax_drops_the_turn() -> None:
    box = _roll(AXIS)
    m = _match("fingertip4-mid", box)
    gmin, gmax = m.style.grc_min.edges[0], m.style.grc_max.edges[0]
    kept = {round(c.turn[1], 9) for c in turns.turned_poses(m, box, 10.0)}
    for psi in kept:
        assert gmin < 0.04 / math.cos(psi) < gmax
    # with friction 10 the turns reach 84 degrees: the widest are dropped, the chord too long
    assert max(abs(p) for p in kept) < math.atan(10.0)


def test_a_box_that_is_not_round_offers_no_turned_pose() -> None:
    box = _roll(None)
    assert turns.turned_poses(_match("fingertip4-mid", box), box, 0.5) == []


def test_the_turned_round_follows_only_plans_the_environment_stopped() -> None:
    assert turns.stopped_by_environment({"blocked_by_environment": 6})  # no candidate left
    assert turns.stopped_by_environment({"rejected_environment": 24, "ik_calls": 96})
    assert not turns.stopped_by_environment({})  # nothing reached: the IK, not the environment
    # other rejections beside it do not keep the round out: the table does not turn with it
    assert turns.stopped_by_environment({"rejected_environment": 3, "rejected_fingers": 1})
    assert turns.stopped_by_environment({"blocked_by_environment": 2,
                                         "rejected_weight_not_held": 2})  # fmt: skip
    # a finger sample that closed into the table (the attempt counted as the fingers')
    assert turns.stopped_by_environment({"finger_in_environment": 2, "rejected_fingers": 1})
    assert not turns.stopped_by_environment({"rejected_fingers": 12, "rejected_check": 3})


def test_a_turned_opposition_must_span_the_section_at_the_farthest_finger() -> None:
    # across an opposition turned by psi the section's chord is D / cos psi at every spread s,
    # centred s tan psi off the thumb's line: a finger 32 mm out needs that much more opening
    from graspbench.planner.styles import _FINGER_Y

    m0 = _match("fingertip4-mid", _roll(AXIS))
    gmax = float(m0.style.grc_max.edges[0])
    spread = max(abs(_FINGER_Y[c.finger]) for c in m0.style.contacts if c.finger in _FINGER_Y)
    assert spread == pytest.approx(0.032)
    psi = math.atan(0.5)
    d = 0.5 * (gmax * math.cos(psi) + (gmax - spread * math.tan(psi)) * math.cos(psi))
    assert d / math.cos(psi) < gmax < d / math.cos(psi) + spread * math.tan(psi)  # in between
    box = OCP(np.array([0.5, 0.0, 0.8]), np.eye(3), np.array([0.18, d, d]), axis_of_revolution=AXIS)
    m = match(m0.style, box, 0.1)
    assert m is not None
    kept = {round(abs(c.turn[1]), 9) for c in turns.turned_poses(m, box, 0.5)}
    assert round(psi, 9) not in kept  # the widest turn no longer fits at the far finger
    for p in kept:
        assert d / math.cos(p) + spread * math.tan(p) < gmax


def test_a_roll_whose_thumb_closes_into_the_table_is_planned_turned() -> None:
    # heldout10 11_roll_table083 (a 72 mm roll, 0.60 kg, lying on a 0.83 m table), the two
    # envelope4 sizes alone: on the box's own poses the envelope thumb closes into the table
    # top and other attempts end at the environment; turned about the roll's axis the wrap
    # stands above the table. The rule before (the environment alone) kept this round out, as
    # fingers had stopped attempts too.
    from graspbench.planner.planner import plan

    r = plan("experiments/scenarios/heldout10/11_roll_table083.yaml",
             ["planner.styles=[envelope4-small,envelope4-mid]", "planner.accept=exact"],
             method="socp")  # fmt: skip
    assert r.success, r.message
    assert "turned about the object's axis of revolution" in r.message
    assert r.exact_force_closure
    assert r.counts["finger_stop:thumb:finger_in_environment"] > 0
    assert r.counts["rejected_fingers"] > 0  # what the earlier rule read as "not the environment"
