"""Rim boxes (``planner.rim``): the quarters of an object with a hole, the planner's last round.

A torus lying flat (outer radius R = 52 mm, tube radius 12 mm, hole radius r = 28 mm, as the
0.105 m held-out ring) has a hole through its box's centre along the box's shortest axis; a
can has none. Each quarter ``d`` holds the surface where ``(x - c) . d >= |(x - c) . e|``: its
box is ``2 R sin 45`` long across ``d``, ``R - r cos 45`` deep along it (to a facet of the
mesh) and the tube's diameter high, and only its two faces across the hole's axis are offered.
On the top face a style's opposition axis can lie only along the radius (the box is narrower
there than every style's GRCmin across the fingers). The held-out ring of 0.115 m on a 1.06 m
shelf, which no style grasps across its diameter, plans on a quarter. On a quarter a fingertip
aims its ball, not its tip's end, at the target (``algorithm.ball_aim``): with the tip frame at
the aimed configuration, the distal link touches the tube at the target point.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from graspbench.planner import algorithm, palm, rim
from graspbench.planner.ocp import ocp_from_mesh
from graspbench.planner.planner import plan
from graspbench.planner.styles import load_styles
from graspbench.robots import collision, load

MAJOR, MINOR = 0.040, 0.012  # [m]
OUTER, HOLE = MAJOR + MINOR, MAJOR - MINOR


@pytest.fixture(scope="module")
def torus():
    mesh = trimesh.creation.torus(major_radius=MAJOR, minor_radius=MINOR, major_sections=64)
    return mesh, ocp_from_mesh(mesh)


def test_a_flat_ring_has_a_hole_and_a_can_has_none(torus):
    mesh, box = torus
    assert rim.has_hole(mesh, box)
    can = trimesh.creation.cylinder(radius=0.033, height=0.12)
    assert not rim.has_hole(can, ocp_from_mesh(can))
    assert rim.rim_boxes(can, ocp_from_mesh(can), 1) == []


def test_the_quarters_of_a_ring(torus):
    mesh, box = torus
    quarters = rim.rim_boxes(mesh, box, 1)
    assert [q.region for q in quarters] == [1, 2, 3, 4]
    facet = OUTER * (1.0 - np.cos(np.pi / 64))  # the mesh's polygon against the circle
    directions = []
    for q in quarters:
        along = int(np.argmax(np.abs(q.rotation.T @ box.rotation[:, 2])))
        assert q.free == tuple(k // 2 == along for k in range(6))
        assert q.edges[along] == pytest.approx(2 * MINOR, abs=1e-3)
        others = sorted(q.edges[k] for k in range(3) if k != along)
        assert others[1] == pytest.approx(2 * OUTER * np.sin(np.pi / 4), abs=2 * facet)
        assert others[0] == pytest.approx(OUTER - HOLE * np.cos(np.pi / 4), abs=2 * facet + 1e-3)
        centre = q.center - box.center
        directions.append(centre / np.linalg.norm(centre))
        assert np.linalg.norm(centre) == pytest.approx(0.5 * (OUTER + HOLE * np.cos(np.pi / 4)),
                                                       abs=2e-3)  # fmt: skip
    # four quarters, a quarter turn apart, about the hole's axis
    cos = np.array(directions) @ np.array(directions).T
    assert np.allclose(np.diag(np.roll(cos, 1, axis=1)), 0.0, atol=1e-6)
    assert np.allclose(np.diag(np.roll(cos, 2, axis=1)), -1.0, atol=1e-6)


def test_on_a_quarters_top_the_opposition_axis_is_radial(torus):
    mesh, box = torus
    quarter = rim.rim_boxes(mesh, box, 1)[0]
    radial = quarter.center - box.center
    radial /= np.linalg.norm(radial)
    matches = rim.rim_matches(load_styles("hdh"), [quarter], 0.1)
    assert {m.style.kind for m in matches} >= {"fingertip3"}
    poses = [c for m in matches for c in palm.nominal_poses(m, quarter)]
    assert poses
    for c in poses:
        assert abs(float(c.grc_pose[:3, 0] @ radial)) == pytest.approx(1.0, abs=1e-9)


def test_the_wide_ring_on_a_high_shelf_plans_on_a_quarter():
    # 115 mm across, wider than every style's GRCmax but fingertip3-large's: its one candidate
    # on the whole ring (12 attempts) fails; a quarter is held with the thumb in the hole
    r = plan("experiments/scenarios/heldout5/12_ring_shelf106.yaml", method="socp")
    assert r.success and r.exact_force_closure
    assert "quarter of the object about its hole" in r.message
    assert r.region >= 1  # a rim box, numbered after the object's one region
    assert r.found is not None
    radial = r.palm_pose[:3, 3] - r.object_pose[:3, 3]
    assert np.hypot(radial[0], radial[1]) > HOLE  # the palm above the tube, not the hole


def test_a_fingertip_aims_its_ball_at_the_target(torus):
    mesh, box = torus
    assert all(q.rim for q in rim.rim_boxes(mesh, box, 1)) and not box.rim
    robot = load("floating_hdh")
    style = load_styles("hdh", ["fingertip3-small"])[0]
    q = robot.q0.copy()
    q[robot.q_indices(list(style.posture))] = list(style.posture.values())
    q = robot.apply_couplings(q)
    link, tip = "index_distal", "index_tip"
    rho = algorithm.tip_radius(robot, link)
    poses = robot.frame_poses(q, [link, tip])
    along = poses[tip][:3, 3] - poses[link][:3, 3]
    along /= np.linalg.norm(along)
    # a ring whose outer wall, at its equator, touches the index's ball where it stands at q
    outward = np.array([1.0, 0.0, 0.0])
    point = poses[tip][:3, 3] - rho * along - rho * outward
    fine = trimesh.creation.torus(
        major_radius=MAJOR, minor_radius=MINOR, major_sections=128, minor_sections=64
    )
    pose = np.eye(4)
    pose[:3, 3] = point - OUTER * outward
    scene = algorithm.Scene(
        robot, collision.from_mesh(fine, pose, "ring"), pose, [], {}, np.random.default_rng(0)
    )
    aim = algorithm.ball_aim(scene, q, link, tip, point, rho)
    assert np.linalg.norm(aim - poses[tip][:3, 3]) < 1e-3  # the facets' normals, not the torus'
    d = algorithm.link_object(scene, q, link)
    assert abs(d.distance) < 1e-4
    assert np.linalg.norm(np.asarray(d.point_b) - point) < 1e-3
    # the tip's end on the point instead would put the ball's centre rho back along the link
    assert np.linalg.norm(aim - point) == pytest.approx(
        rho * np.linalg.norm(outward + along), abs=1e-3
    )
