"""A fingertip whose finger reaches its target through the object aims at another point.

The floating HDH hand in fingertip3-mid's reference posture (palm frame: z the approach, x
along the fingers, the thumb's tip at x = 53 mm, the index's at x = 105 mm). A box between the
thumb and the fingers, wider than the posture: the index's reference tip lies inside it, 11 mm
from its far face (x = 116 mm), and the box's near face (towards the palm) stands at z = 45 mm,
23 mm short of the tip. The rule's target is the far face's point nearest to the tip; the
finger IK reaching it lays the index's middle link through the box's near edge, where it stays
with the PIP fully open, so the closing never starts (``closing_touch_when_open``, both dp_i
samples). Another point of the same face, nearer the edge, is reached with the finger clear.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from graspbench.planner import algorithm
from graspbench.planner.scenario import load_scenario
from graspbench.planner.styles import load_styles
from graspbench.robots import collision, load

XNEAR, XFAR, ZTOP, ZBOT, HALF_Y = 0.060, 0.116, 0.045, 0.140, 0.035  # [m], palm frame


@pytest.fixture(scope="module")
def hand():
    robot = load("floating_hdh")
    style = next(s for s in load_styles("hdh") if s.name == "fingertip3-mid")
    q = robot.q0.copy()
    q[robot.q_indices(list(style.posture))] = list(style.posture.values())
    q = robot.apply_couplings(q)
    return robot, style, q, robot.frame_pose(q, robot.palm_frame)


def _box_scene(robot, palm_pose):
    pose = palm_pose.copy()
    centre = np.array([(XFAR + XNEAR) / 2, -0.016, (ZBOT + ZTOP) / 2])
    pose[:3, 3] = palm_pose[:3, 3] + palm_pose[:3, :3] @ centre
    mesh = trimesh.creation.box(extents=[XFAR - XNEAR, 2 * HALF_Y, ZBOT - ZTOP])
    target = collision.from_mesh(mesh, pose, name="box")
    cfg = load_scenario({"object": {"name": "can_200ml"}})
    return algorithm.Scene(robot, target, pose, [], cfg, np.random.default_rng(0))


def test_the_finger_reaching_through_the_box_edge_closes_from_another_point_of_its_face(
    hand, monkeypatch
):
    robot, style, q, palm_pose = hand
    samples = _box_scene(robot, palm_pose).cfg["planner"]["finger_samples"]
    # the rule alone (no other target tried): every sample stays in the box fully open
    monkeypatch.setattr(algorithm, "CLEAR_TARGETS", 0)
    scene = _box_scene(robot, palm_pose)
    assert algorithm._place_finger(scene, q, style, "index", palm_pose) is None
    assert scene.counts["closing_touch_when_open"] == samples
    monkeypatch.undo()
    scene = _box_scene(robot, palm_pose)
    placed = algorithm._place_finger(scene, q, style, "index", palm_pose)
    assert placed is not None and scene.counts["fingertip_target_cleared"] == 1
    qf, found = placed
    (contact, d), = found  # fmt: skip
    assert contact.link == "index_distal" and 0.0 < d.distance < scene.cfg["planner"]["threshold"]
    # on the far face (x = XFAR; here at its edge with the near face), no other link in the box
    local = palm_pose[:3, :3].T @ (d.point_b - palm_pose[:3, 3])
    assert local[0] == pytest.approx(XFAR, abs=1e-4) and local[2] >= ZTOP - 1e-9
    others = [lk for lk in robot.links["index"] if lk != "index_distal"]
    assert not algorithm._links_touch_object(scene, qf, others)


def test_touchable_points_keep_the_face_asked_for_nearest_first(hand):
    robot, _, q, palm_pose = hand
    scene = _box_scene(robot, palm_pose)
    ref = robot.frame_pose(q, robot.tips["index"])[:3, 3]
    closing = -palm_pose[:3, 0]  # towards the thumb
    far = palm_pose[:3, 0]
    pts = algorithm.touchable_points(scene, ref, closing, 0.008, far)
    local = (pts - palm_pose[:3, 3]) @ palm_pose[:3, :3]
    assert len(pts) > 0 and np.allclose(local[:, 0], XFAR, atol=1e-9)  # the far face only
    dist = np.linalg.norm(pts - ref, axis=1)
    assert np.all(np.diff(dist) >= 0.0)
    # without a face: the faces the tip moves into; towards the thumb alone only the far one
    assert len(algorithm.touchable_points(scene, ref, closing, 0.008)) == len(pts)
    tilted = closing - 0.3 * palm_pose[:3, 2]  # towards the thumb and the palm
    every = algorithm.touchable_points(scene, ref, tilted, 0.008)
    normals = np.array([scene.surface_near(p)[1] for p in every])
    assert len(every) > len(pts) and np.all(normals @ tilted < 0.0)
