"""The planner's grasp rules by themselves: contact normals, hand collision, acceptance, CLI.

Known answers built by hand: a sphere over a box face and over a box edge (the normal is the
face's inside the face, the finger-to-object direction on the edge, within the sphere mesh's
facet error of 1 degree); the hand posture that put thumb_proximal inside the hand base; a two
contact grasp under ``planner.min_contacts_tested``; the acceptance of a grasp that the check
passes and the exact test rejects.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

import graspbench as gb
from graspbench.exceptions import ConfigError
from graspbench.planner import algorithm
from graspbench.planner.result import PlanResult
from graspbench.planner.scenario import load_scenario
from graspbench.robots import collision, load

SCENE = "experiments/scenarios/can_waist.yaml"


def _sphere_at(centre, radius=0.01):
    mesh = trimesh.creation.icosphere(subdivisions=4, radius=radius)
    pose = np.eye(4)
    pose[:3, 3] = centre
    return collision.from_mesh(mesh, pose, name="finger")


@pytest.fixture(scope="module")
def block():
    return collision.from_mesh(trimesh.creation.box(extents=[0.1, 0.1, 0.1]), name="block")


def test_inside_a_face_the_normal_is_the_face_normal(block):
    d = collision.distance(_sphere_at([0.01, -0.02, 0.05 + 0.0105]), block)
    normal, edge = algorithm.physical_contact(block, d)
    np.testing.assert_allclose(normal, [0.0, 0.0, -1.0], atol=1e-12)
    assert not edge


def test_on_an_edge_the_normal_points_from_the_finger_to_the_object(block):
    # a 1 cm cube whose edge (-x, -z) lies 0.5 mm diagonally off the block's edge x = z = 0.05,
    # parallel to it: the normal is the diagonal, 45 degrees from either face normal
    diagonal = np.array([1.0, 0.0, 1.0]) / np.sqrt(2)
    pose = np.eye(4)
    pose[:3, 3] = np.array([0.05, 0.0, 0.05]) + (0.005 * np.sqrt(2) + 0.0005) * diagonal
    finger = collision.from_mesh(trimesh.creation.box(extents=[0.01] * 3), pose)
    d = collision.distance(finger, block)
    assert d.distance == pytest.approx(0.0005, abs=1e-9)
    normal, edge = algorithm.physical_contact(block, d)
    np.testing.assert_allclose(normal, -diagonal, atol=1e-9)
    assert edge


def test_a_tessellation_seam_is_not_an_edge():
    cyl = collision.from_mesh(trimesh.creation.cylinder(radius=0.03, height=0.1, sections=96))
    # opposite a vertex column of the side: the nearest point lies on a seam (3.75 degrees)
    d = collision.distance(_sphere_at([0.03 + 0.0105, 0.0, 0.0]), cyl)
    normal, edge = algorithm.physical_contact(cyl, d)
    assert not edge
    assert normal @ np.array([-1.0, 0.0, 0.0]) > np.cos(np.radians(2.0))


def test_thumb_inside_the_hand_base_is_a_self_collision():
    robot = load("hdh")
    pairs = algorithm.hand_pairs(robot)
    assert ("hdh_base", "thumb_proximal") in pairs
    assert ("hdh_base", "thumb_metacarpal") not in pairs  # adjacent
    q = robot.q0.copy()
    # the fingertip3-large posture of the first style file: thumb_proximal 12.5 mm in the base
    for joint, value in {"thumb_rot": 0.26667, "thumb_abd": 0.63786, "thumb_mcp": 1.08258,
                         "thumb_ip": 0.1617}.items():  # fmt: skip
        q[robot.q_index(joint)] = value
    q = robot.apply_couplings(q)
    assert algorithm._self_collision(robot, q) == ("hdh_base", "thumb_proximal")
    assert algorithm._self_collision(robot, robot.q0) is None


@pytest.mark.parametrize("name", [s.name for s in __import__(
    "graspbench.planner.styles", fromlist=["load_styles"]).load_styles("hdh")])  # fmt: skip
def test_reference_postures_are_free_of_self_collision(name):
    from graspbench.planner.styles import load_styles

    robot = load("hdh")
    style = next(s for s in load_styles("hdh") if s.name == name)
    q = robot.q0.copy()
    q[robot.q_indices(list(style.posture))] = list(style.posture.values())
    q = robot.apply_couplings(q)
    assert algorithm._self_collision(robot, q) is None
    # and the contact links are those of the seed, sec. 4.1
    links = [c.link for c in style.contacts]
    if style.kind.startswith(("fingertip", "pinch")):  # the pinch: the distal links too
        assert all(lk.endswith("_distal") for lk in links)
    else:  # the thumb's distal link, each other finger's proximal and distal links
        seed = ["thumb_distal", "index_proximal", "index_distal", "middle_proximal",
                "middle_distal", "third_proximal", "third_distal"]  # fmt: skip
        assert links == (seed if style.kind == "envelope4" else seed[:5])


class _Scene:
    """The parts of a Scene that the acceptance reads."""

    def __init__(self, overrides):
        self.cfg = load_scenario(SCENE, overrides)
        self.counts: dict[str, int] = {}
        self.timings: dict[str, float] = {}

    count = algorithm.Scene.count
    add_time = algorithm.Scene.add_time


def _two_contacts():
    return gb.ContactSet([[0.03, 0, 0], [-0.03, 0, 0]], [[-1.0, 0, 0], [1.0, 0, 0]],
                         friction=0.5, fmax=5.0, torque_scale=5.0)  # fmt: skip


def test_fewer_contacts_than_tested_are_accepted_untested():
    cs = _two_contacts()
    over = ["planner.min_contacts_tested=3", "planner.accept=check"]
    ok, quality, exact, untested = algorithm._accepts(_Scene(over), cs)
    assert ok and untested and not quality.force_closure  # the check's verdict is kept
    assert exact is None
    ok, quality, _, untested = algorithm._accepts(_Scene(["planner.accept=check"]), cs)
    assert not ok and not untested and not quality.force_closure


def test_exact_acceptance_refuses_what_the_exact_test_rejects():
    cs = _two_contacts()  # accepted untested, rejected by socp (rank < 6)
    over = ["planner.min_contacts_tested=3", "planner.accept=exact"]
    ok, _, exact, _ = algorithm._accepts(_Scene(over), cs)
    assert not ok and exact is not None and not exact.force_closure
    assert exact.method == "socp"


@pytest.mark.parametrize(
    ("override", "needle"),
    [
        ("planner.accept=maybe", r"planner.accept must be check or exact, got 'maybe'"),
        ("planner.min_contacts_tested=-1", r"planner.min_contacts_tested must be an integer"),
    ],
)
def test_acceptance_keys_are_checked(override, needle):
    with pytest.raises(ConfigError, match=needle):
        load_scenario(SCENE, [override])


def test_cli_says_when_the_exact_test_rejects(monkeypatch, capsys):
    import argparse

    from graspbench.planner import cli, planner

    result = PlanResult(True, "grasp found", "can_waist", "ellipsoid", {})
    result.exact_force_closure, result.exact_margin = False, -0.01
    result.timings = {"total_s": 1.0, "force_closure_s": 0.001}
    monkeypatch.setattr(planner, "plan_safely", lambda *a, **k: result)
    args = argparse.Namespace(experiment=None, scenario=SCENE, set=[], method=None, json=None,
                              render=None)  # fmt: skip
    assert cli._run(args) == 0
    lines = capsys.readouterr().out.splitlines()
    assert "  accepted by ellipsoid, rejected by the exact test" in lines
    result.exact_force_closure = True
    cli._run(args)
    assert "rejected by the exact test" not in capsys.readouterr().out
