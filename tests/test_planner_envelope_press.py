"""A pressed envelope's palm goes to the object: its box face ``room`` off it (palm.envelope_press).

Known answers built by hand: a sphere 94 mm across (heldout5 08_sphere_table076's size,
0.53 kg, which only the envelopes may hold), its OCP a 94 mm cube without an axis of
revolution, offered to ``envelope3-large`` from the side. The style's reference posture wraps a
cylinder 80 mm across whose near side stands 6 mm off the palm's surface; the sphere's sections
under the fingers, which stand to either side of the palm's middle, are narrower than its box,
and at that standoff a finger's distal link meets them before its proximal link can
(``closing_no_room``). Algorithm 1's finger loop (dp_i, finger IK, the closing of each contact
link) on the floating hand, one sample per seed 0-5, measured: the index finger closes in none
of the six samples at the reference standoff and in two with the box's face 3 mm off the palm
(dp_p's half-width along the approach); the middle finger in one and in six.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
import trimesh

from graspbench.planner import algorithm, palm
from graspbench.planner.ocp import OCP
from graspbench.planner.scenario import load_scenario
from graspbench.planner.selection import match
from graspbench.planner.styles import load_styles
from graspbench.robots import collision, load

RADIUS = 0.047
ROOM = 0.003  # the scenarios' planner.palm_offset[2]


@pytest.fixture(scope="module")
def robot():
    return load("floating_hdh")


def _style(name: str):
    return next(s for s in load_styles("hdh") if s.name == name)


def _box() -> OCP:
    """The sphere's OCP: a 94 mm cube at the world's (0.5, 0, 0.9) m, no axis of revolution."""
    return OCP(np.array([0.5, 0.0, 0.9]), np.eye(3), np.full(3, 2 * RADIUS))


def _sphere_in_palm(room: float | None) -> np.ndarray:
    """The sphere's centre [m] in the palm frame of envelope3-large's side pose (its -x face).

    ``room``: :func:`palm.nominal_poses`'s for the pressed match; None: the match not pressed
    (the reference standoff, GRCdes's near face on the box's face).
    """
    style = _style("envelope3-large")
    box = _box()
    m = match(style, box, 0.53)
    assert m is not None
    poses = (
        palm.nominal_poses(m, box, ROOM)
        if room is None
        else palm.nominal_poses(replace(m, pressed=True), box, room)
    )
    side = [c for c in poses if c.grc_pose[0, 2] == pytest.approx(1.0)]
    assert side  # the face towards the robot offers the style
    centre = np.linalg.solve(side[0].palm_pose, np.r_[box.center, 1.0])[:3]
    return np.asarray(centre)


def test_the_press_is_the_reference_standoff_less_the_room():
    style = _style("envelope3-large")
    near = float(style.grc_des.pose[2, 3]) - 0.5 * float(style.grc_des.edges[2])
    assert near == pytest.approx(0.006, abs=1e-4)
    assert palm.envelope_press(style, ROOM) == pytest.approx(near - ROOM)
    assert palm.envelope_press(style, 0.01) == 0.0  # never away from the object
    assert palm.envelope_press(_style("fingertip4-large"), ROOM) == 0.0
    tip = match(_style("fingertip4-large"), _box(), 0.1)  # a fingertip style keeps its standoff
    assert tip is not None
    assert [
        c.palm_pose.tolist() for c in palm.nominal_poses(replace(tip, pressed=True), _box(), ROOM)
    ] == [c.palm_pose.tolist() for c in palm.nominal_poses(tip, _box())]
    # the sphere's near surface: the box's face, ROOM off the palm's surface (z = 0)
    assert _sphere_in_palm(ROOM)[2] - RADIUS == pytest.approx(ROOM, abs=1e-9)
    assert _sphere_in_palm(None)[2] - RADIUS == pytest.approx(near, abs=1e-9)


def _closed(robot, centre: np.ndarray, finger: str) -> int:
    """In how many of six seeded samples ``finger`` closes on the sphere at ``centre`` (palm)."""
    style = _style("envelope3-large")
    q = robot.q0.copy()
    q[robot.q_indices(list(style.posture))] = list(style.posture.values())
    q = robot.apply_couplings(q)
    at_palm = robot.frame_pose(q, robot.palm_frame)
    pose = at_palm @ trimesh.transformations.translation_matrix(centre)
    mesh = trimesh.creation.icosphere(subdivisions=4, radius=RADIUS)
    n = 0
    for seed in range(6):
        cfg = load_scenario({"object": {"name": "can_200ml"}})
        cfg["planner"]["finger_samples"] = 1
        target = collision.from_mesh(mesh, pose, name="object")
        scene = algorithm.Scene(robot, target, pose, [], cfg, np.random.default_rng(seed))
        n += algorithm._place_finger(scene, q, style, finger, at_palm) is not None
    return n


def test_the_fingers_close_on_a_sphere_only_with_the_palm_pressed(robot):
    before, after = _sphere_in_palm(None), _sphere_in_palm(ROOM)
    assert _closed(robot, before, "index") == 0
    assert _closed(robot, after, "index") == 2
    assert (_closed(robot, before, "middle"), _closed(robot, after, "middle")) == (1, 6)
