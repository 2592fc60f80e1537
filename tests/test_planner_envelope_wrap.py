"""The envelope styles' reference postures wrap their own reference cylinders (styles._derive_one).

The derivation moves each envelope's cylinder axis from its spec's x into the hand until every
finger's solved posture puts its contact links (a finger's proximal and distal links, the
thumb's distal link) within the closing's contact distance of the cylinder and its other links
clear of it (``styles.WRAP_TOL``, ``WRAP_CLEAR``); GRCdes's centre is that axis. Measured here on
the hand's own collision geometry (the links' capsules against a 128-sided cylinder mesh), and
by Algorithm 1's finger loop (dp_i, finger IK, the closing of each contact link) on the floating
hand with the cylinder centred on GRCdes: before the change (the axis at the spec's x = 70 mm)
the outer fingers' proximal links stood 3.9-4.6 mm off, and envelope4-mid's and -large's index
and third fingers closed in none of the samples below.
"""

from __future__ import annotations

import pytest
from envelope_scene import reference_scene

from graspbench.planner import algorithm
from graspbench.planner.styles import load_styles
from graspbench.robots import load


@pytest.fixture(scope="module")
def robot():
    return load("floating_hdh")


ENVELOPES = [s for s in load_styles("hdh") if s.kind.startswith("envelope")]


@pytest.mark.parametrize("style", ENVELOPES, ids=[s.name for s in ENVELOPES])
def test_the_contact_links_touch_and_the_others_are_clear(robot, style):
    scene, q = reference_scene(robot, style)
    threshold = float(scene.cfg["planner"]["threshold"])
    contacts = {c.link for c in style.contacts}
    for finger in style.fingers:
        for link in robot.links[finger]:
            d = algorithm.link_object(scene, q, link).distance
            if link in contacts:  # within the contact distance (or touching: fcl's depth)
                assert d < threshold, (link, d)
            else:
                assert d > 0.0, (link, d)


@pytest.mark.parametrize("name", ["envelope4-mid", "envelope4-large"])
def test_every_finger_closes_on_the_reference_cylinder(robot, name):
    style = next(s for s in ENVELOPES if s.name == name)
    closed = {}
    for finger in style.fingers:
        n = 0
        for seed in range(4):
            scene, q = reference_scene(robot, style, seed=seed)
            scene.cfg["planner"]["finger_samples"] = 1
            palm = robot.frame_pose(q, robot.palm_frame)
            n += algorithm._place_finger(scene, q, style, finger, palm) is not None
        closed[finger] = n
    assert closed == EXPECTED[name]


#: the samples (of 4, seeds 0-3) in which each finger closed, measured (the styles before:
#: envelope4-mid 4, 0, 4, 0; envelope4-large 1, 0, 3, 0). envelope4-large's thumb: its abduction
#: lies at its limit in the posture, so its assigned joint is the IP, which leaves its proximal
#: and middle links where dp_i put them (``closing_touch_when_open``), before and after
EXPECTED = {
    "envelope4-mid": {"thumb": 4, "index": 4, "middle": 4, "third": 3},
    "envelope4-large": {"thumb": 1, "index": 4, "middle": 4, "third": 2},
}
