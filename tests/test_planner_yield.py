"""An envelope finger's proximal closing: the links its distal joint carries yield together.

The floating hand in ``envelope4-mid``'s reference posture, a cylinder of the style's own
reference diameter (65 mm, axis along the palm's y) with its near surface on GRCdes's palm-side
face, 6 mm from GRCdes's centre towards the fingertips (the edge of dp_p's box along the
opposition; at the centre the derived posture wraps the cylinder and no link meets it early).
Closing the third finger's MCP (its proximal link's joint) from 0.35 rad open, the middle link
(not a contact) meets the cylinder before the proximal link does; the PIP joint carries the
middle link and the distal link (the finger's next contact), so opening it frees both. Only the
distal link yielding (the rule before), the closing stops at the guard.
"""

from __future__ import annotations

import pytest
from envelope_scene import reference_scene

from graspbench.planner import algorithm
from graspbench.planner.styles import load_styles
from graspbench.robots import load


@pytest.fixture(scope="module")
def closing():
    robot = load("floating_hdh")
    style = next(s for s in load_styles("hdh") if s.name == "envelope4-mid")
    scene, q = reference_scene(robot, style, dx=0.006)
    proximal, distal = (c for c in style.contacts if c.finger == "third")
    return scene, q, proximal, distal


def test_the_links_the_next_joint_carries_yield(closing, monkeypatch):
    scene, q, proximal, distal = closing
    robot = scene.robot
    assert algorithm.carried_by(robot, ["third_middle"], distal.joint) == ["third_middle"]
    assert algorithm.carried_by(robot, ["third_proximal"], distal.joint) == []
    scene.counts = {}
    out = algorithm._close_contact(scene, q, proximal, ["third_middle"], distal, 0.35)
    assert out is not None
    qf, d = out
    assert 0.0 < d.distance < float(scene.cfg["planner"]["threshold"])
    middle = algorithm.link_object(scene, qf, "third_middle")
    assert middle.distance > 0.0  # the middle link stands clear of the cylinder
    assert qf[robot.q_index(distal.joint)] < q[robot.q_index(distal.joint)]  # the PIP opened

    monkeypatch.setattr(algorithm, "carried_by", lambda robot, links, joint: [])
    scene.counts = {}
    assert algorithm._close_contact(scene, q, proximal, ["third_middle"], distal, 0.35) is None
    assert scene.counts.get("closing_guard") == 1
