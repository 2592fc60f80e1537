"""Palm poses pitched about the opposition axis (``palm.pitched_poses``, the planner's last round).

Known answers on a hand-built box 34 x 33 mm across and 44 mm tall standing on a table (the
size of heldout8 08_box_table097): the top face is narrower than fingertip3's GRCmin across the
fingers (42 mm), so the box's own poses approach only from the side, the fingers' spread
vertical; pitched, the approach and the spread turn together about the opposition axis, which
stays normal to the two faces the thumb and the fingers press, and every finger lands on them.
On the scene itself every box pose puts the hand in the table top, and pitched poses exist
where the hand is clear.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from graspbench.planner import palm, turns
from graspbench.planner.ocp import OCP
from graspbench.planner.planner import build_world, object_boxes
from graspbench.planner.scenario import load_scenario
from graspbench.planner.selection import match, select_styles
from graspbench.planner.styles import load_styles

ROOT = Path(__file__).resolve().parents[1]
EDGES = np.array([0.044, 0.034, 0.033])  # longest first: the box stands on its 34 x 33 face


def _standing(axis: np.ndarray | None = None) -> OCP:
    rot = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]])  # x: up
    free = (True, False, True, True, True, True)  # face 1 (-x: down) on the table
    return OCP(np.array([0.5, -0.17, 0.99]), rot, EDGES, free=free, axis_of_revolution=axis)


def _match(name: str, box: OCP):  # type: ignore[no-untyped-def]
    style = next(s for s in load_styles("hdh") if s.name == name)
    m = match(style, box, 0.03)
    assert m is not None
    return m


def test_the_top_face_offers_no_box_pose_but_pitched_ones() -> None:
    box = _standing()
    m = _match("fingertip3-large", box)
    own = palm.nominal_poses(m, box)
    assert own and all(c.face != 0 for c in own)  # 34 and 33 mm < GRCmin's 42 mm across
    pitched = palm.pitched_poses(m, box)
    assert {c.face for c in pitched if abs(math.degrees(c.pitch)) == pytest.approx(45.0)} >= {0}
    assert all(c.pitch != 0.0 for c in pitched)  # the box's own poses: the earlier rounds
    assert {round(math.degrees(c.pitch)) for c in pitched} <= {15, 30, 45, -15, -30}
    normals = [box.rotation[:, k] for k in range(3)]
    gmin = m.style.grc_min.edges
    half = 0.5 * EDGES
    for c in pitched:
        rot, centre = c.grc_pose[:3, :3], c.grc_pose[:3, 3]
        assert np.allclose(rot.T @ rot, np.eye(3)) and np.linalg.det(rot) == pytest.approx(1.0)
        # the opposition axis stays normal to a pair of the box's faces
        assert max(abs(float(rot[:, 0] @ n)) for n in normals) == pytest.approx(1.0)
        # both ends of GRCmin's extent along the turned spread lie on the box
        for t in (-0.5, 0.5):
            end = box.rotation.T @ (centre + t * gmin[1] * rot[:, 1] - box.center)
            assert np.all(np.abs(end) <= half + 1e-9)
        assert np.allclose(c.palm_pose, c.grc_pose @ np.linalg.inv(m.style.grc_des.pose))
        assert "/x" in c.name
    # from the top face a quarter pitch only: at 15 and 30 degrees a finger misses the face
    assert {round(math.degrees(c.pitch)) for c in pitched if c.face == 0} == {45}


def test_a_body_of_revolution_offers_no_pitched_pose() -> None:
    box = _standing(np.array([0.0, 0.0, 1.0]))
    assert palm.pitched_poses(_match("fingertip3-large", box), box) == []


def test_the_pitched_round_counts_the_hand_screen_as_the_environment() -> None:
    counts = {"screened_by_environment": 48}  # no pose left, no attempt
    assert turns.stopped_by_environment(counts, screened=True)
    assert not turns.stopped_by_environment(counts)  # the turned round's rule: unchanged
    assert not turns.stopped_by_environment({"rejected_fingers": 1}, screened=True)


def test_a_small_box_on_a_high_table_is_clear_only_pitched() -> None:
    cfg = load_scenario(ROOT / "experiments/scenarios/heldout8/08_box_table097.yaml")
    world = build_world(cfg)
    boxes, world_boxes = object_boxes(cfg, world)
    robot, env = world["robot"], world["env_objects"]
    offset = cfg["planner"]["palm_offset"]
    matches = [m for m in select_styles(load_styles("hdh"), boxes, world["mass"])
               if m.style.name == "fingertip3-large"]  # fmt: skip
    own = [c for m in matches for c in palm.nominal_poses(m, world_boxes[m.ocp.region])]
    assert own and not any(palm._hand_clear(robot, c, env, offset) for c in own)
    clear = turns.pitched_candidates(robot, matches, world_boxes, env, offset)
    assert clear and all(c.pitch != 0.0 for c in clear)
