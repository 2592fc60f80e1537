"""Where a fingertip aims (``algorithm.fingertip_target``): a surface point it can touch.

A flat ring on a table: a tube of 10 mm radius around a 37.5 mm circle, as the held-out rings.
A fingertip style's reference tip lies inside the tube (its posture is narrower than the ring),
its closing motion horizontal towards the ring's axis. The surface point nearest to it is on
the tube's underside towards the hole: a face the closing tip moves away from, and where a
10 mm fingertip ball would stand in the table. The target is on the outer wall, above the
tube's equator, the ball clear of the table.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from graspbench.planner import algorithm
from graspbench.robots import collision, load

MAJOR, MINOR, TABLE = 0.0375, 0.010, 0.78  # [m]


@pytest.fixture(scope="module")
def ring_scene():
    mesh = trimesh.creation.torus(major_radius=MAJOR, minor_radius=MINOR)
    pose = np.eye(4)
    pose[:3, 3] = [0.5, 0.0, TABLE + MINOR]  # lying on the table top
    top = np.eye(4)
    top[:3, 3] = [0.5, 0.0, TABLE - 0.015]
    table = collision.box([0.6, 0.6, 0.03], top, "table/top")
    target = collision.from_mesh(mesh, pose, "ring")
    return algorithm.Scene(None, target, pose, [table], {}, np.random.default_rng(0))


def test_a_reference_inside_the_tube_aims_at_the_outer_wall_above_the_equator(ring_scene):
    centre = ring_scene.object_pose[:3, 3]
    # inside the tube, 3 mm below and 2 mm inward of its centre line, on the +x side
    ref = centre + np.array([MAJOR - 0.002, 0.0, -0.003])
    closing = np.array([-1.0, 0.0, 0.0])  # towards the ring's axis (the opposing thumb)
    radius = 0.010
    near, outward = ring_scene.surface_near(ref)
    # the nearest point: a face the tip moves away from, or a ball in the table
    ball_in_table = not algorithm._balls_clear(ring_scene, near[None], outward[None], radius)[0]
    assert outward @ closing > 0.0 or ball_in_table
    point = algorithm.fingertip_target(ring_scene, ref, closing, radius)
    rel = point - centre
    assert np.hypot(rel[0], rel[1]) > MAJOR + 0.5 * MINOR  # on the outer half of the tube
    assert rel[0] > 0.0  # on the finger's own side
    assert rel[2] >= 0.0  # at or above the equator: the 10 mm ball clears the table
    assert algorithm._balls_clear(ring_scene, point[None], (rel / np.linalg.norm(rel))[None],
                                  radius)[0]  # fmt: skip


def test_a_reference_outside_keeps_the_nearest_point(ring_scene):
    centre = ring_scene.object_pose[:3, 3]
    ref = centre + np.array([MAJOR + MINOR + 0.005, 0.0, 0.003])  # 5 mm off the outer wall
    closing = np.array([-1.0, 0.0, 0.0])
    near, _ = ring_scene.surface_near(ref)
    point = algorithm.fingertip_target(ring_scene, ref, closing, 0.010)
    assert np.allclose(point, near)


def test_the_ball_test_agrees_with_fcl(ring_scene):
    rng = np.random.default_rng(3)
    centres = rng.uniform([0.15, -0.35, TABLE - 0.05], [0.85, 0.35, TABLE + 0.03], (400, 3))
    radius = 0.01
    up = np.zeros_like(centres)  # the balls centred on the points themselves
    got = algorithm._balls_clear(ring_scene, centres, up, radius)
    want = []
    for c in centres:
        pose = np.eye(4)
        pose[:3, 3] = c
        ball = collision.sphere(radius, pose)
        want.append(not any(collision.collide(ball, e) for e in ring_scene.environment))
    assert 0 < got.sum() < len(got)
    assert np.array_equal(got, np.array(want))


def test_the_tip_radius_of_the_seed_hand_is_its_capsule_radius():
    from graspbench.robots.hdh_urdf import FINGER_RADIUS

    robot = load("floating_hdh")
    assert algorithm.tip_radius(robot, "index_distal") == pytest.approx(FINGER_RADIUS, rel=1e-6)
    assert algorithm.tip_radius(robot, "thumb_distal") == pytest.approx(FINGER_RADIUS, rel=1e-6)
