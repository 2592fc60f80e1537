"""An envelope finger's proximal closing: the links its distal joint carries yield together.

The floating hand in ``envelope4-mid``'s reference posture, a cylinder of the style's own
reference diameter (65 mm, axis along the palm's y) with its near surface on GRCdes's palm-side
face, centred on GRCdes. Closing the index finger's MCP (its proximal link's joint) from 0.35 rad
open, the middle link (3rd, not a contact) meets the cylinder before the proximal link does; the
PIP joint carries the middle link and the distal link (the finger's next contact), so opening it
frees both. Only the distal link yielding (the rule before), the closing stops at the guard.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from graspbench.planner import algorithm
from graspbench.planner.scenario import load_scenario
from graspbench.planner.styles import load_styles
from graspbench.robots import collision, load


@pytest.fixture(scope="module")
def closing():
    robot = load("floating_hdh")
    style = next(s for s in load_styles("hdh") if s.name == "envelope4-mid")
    q = robot.q0.copy()
    q[robot.q_indices(list(style.posture))] = list(style.posture.values())
    q = robot.apply_couplings(q)
    g = style.grc_des
    centre = g.center + np.array([0.0, 0.0, 0.5 * style.diameter - 0.5 * g.edges[2]])
    mesh = trimesh.creation.cylinder(radius=0.5 * style.diameter, height=0.3, sections=128)
    pose = (
        robot.frame_pose(q, robot.palm_frame)
        @ trimesh.transformations.translation_matrix(centre)
        @ trimesh.transformations.rotation_matrix(np.pi / 2, [1.0, 0.0, 0.0])
    )
    target = collision.from_mesh(mesh, pose, name="object")
    cfg = load_scenario({"object": {"name": "can_200ml"}})
    scene = algorithm.Scene(robot, target, pose, [], cfg, np.random.default_rng(0))
    proximal, distal = (c for c in style.contacts if c.finger == "index")
    return scene, q, proximal, distal


def test_the_links_the_next_joint_carries_yield(closing, monkeypatch):
    scene, q, proximal, distal = closing
    robot = scene.robot
    assert algorithm.carried_by(robot, ["index_middle"], distal.joint) == ["index_middle"]
    assert algorithm.carried_by(robot, ["index_proximal"], distal.joint) == []
    scene.counts = {}
    out = algorithm._close_contact(scene, q, proximal, ["index_middle"], distal, 0.35)
    assert out is not None
    qf, d = out
    assert 0.0 < d.distance < float(scene.cfg["planner"]["threshold"])
    middle = algorithm.link_object(scene, qf, "index_middle")
    assert middle.distance > 0.0  # the middle link stands clear of the cylinder
    assert qf[robot.q_index(distal.joint)] < q[robot.q_index(distal.joint)]  # the PIP opened

    monkeypatch.setattr(algorithm, "carried_by", lambda robot, links, joint: [])
    scene.counts = {}
    assert algorithm._close_contact(scene, q, proximal, ["index_middle"], distal, 0.35) is None
    assert scene.counts.get("closing_guard") == 1
