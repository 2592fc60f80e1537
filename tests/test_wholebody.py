"""The planner's whole-body fallback: squat depth from standing, the object's mass in the balance,
and the measured limit that stops a body which cannot reach."""

from __future__ import annotations

import numpy as np
import pytest

import graspbench.robots as robots
from graspbench.exceptions import ModelError
from graspbench.planner import wholebody
from graspbench.planner.planner import attempts_stopped_by, build_world, object_boxes
from graspbench.planner.scenario import load_scenario
from graspbench.planner.selection import select_styles
from graspbench.planner.styles import load_styles
from graspbench.robots import balance, collision, ik


@pytest.fixture(scope="module")
def talos():
    return robots.load("talos_hdh")


def _pelvis_z(robot, q):
    return float(q[robot.model.idx_qs[robot.model.getJointId("root_joint")] + 2])


def _palm_down(x, y, z):
    pose = np.eye(4)
    pose[:3, :3] = np.diag([1.0, -1.0, -1.0])
    pose[:3, 3] = [x, y, z]
    return pose


def _translation(x, y, z):
    pose = np.eye(4)
    pose[:3, 3] = [x, y, z]
    return pose


def test_squat_is_measured_from_standing_not_from_the_start(talos):
    low = wholebody.reach(talos, "squat", talos.q0, _palm_down(0.42, -0.25, 0.5), restarts=3)
    assert low.success and low.squat > 0.1
    # start the next solve already squatting: the depth still counts from the standing posture
    lower = wholebody.reach(talos, "squat", low.q, _palm_down(0.42, -0.25, 0.45), restarts=3)
    assert lower.success
    assert lower.squat == pytest.approx(_pelvis_z(talos, talos.q0) - _pelvis_z(talos, lower.q))
    assert lower.squat > low.squat
    assert wholebody.squat_depth(talos, talos.q0) == 0.0


def test_reach_counts_the_payload_in_its_balance_margin(talos):
    target = _palm_down(0.45, -0.25, 0.6)
    payload = (3.0, target[:3, 3])
    r = wholebody.reach(talos, "squat", talos.q0, target, restarts=3, payload=payload)
    assert r.success and r.balance_margin is not None and r.balance_margin >= 0.0
    assert r.balance_margin == pytest.approx(
        balance.balance_margin(talos, r.q, payload=payload), abs=1e-12
    )
    # 500 kg held 0.45 m ahead cannot be balanced on these soles: the IK says so, measured
    heavy = wholebody.reach(
        talos, "squat", talos.q0, target, restarts=1, payload=(500.0, target[:3, 3]), diagnose=True
    )
    assert not heavy.success and "stopped by balance" in heavy.limit


def test_payload_of_takes_the_scenario_mass_or_the_objects_own():
    pose = np.eye(4)
    pose[:3, 3] = [0.4, -0.2, 0.8]
    cfg = load_scenario({"object": {"name": "capsule", "mass": 0.5}})
    mass, point = wholebody.payload_of(cfg, pose)
    assert mass == 0.5 and np.allclose(point, [0.4, -0.2, 0.8])
    cfg = load_scenario({"object": {"name": "capsule"}})
    assert wholebody.payload_of(cfg, pose)[0] == pytest.approx(0.2)  # the capsule's own mass


def _can_on_a_table(x):
    """(robot, matches, world boxes, payload) of a 200 ml can at ``x`` [m] on a 0.75 m table."""
    cfg = load_scenario(
        {
            "object": {"name": "can_200ml", "mass": 0.15, "xy": [x, -0.25], "max_regions": 1},
            "environment": {"kind": "table", "height": 0.75, "distance": 0.3},
        }
    )
    world = build_world(cfg)
    boxes, world_boxes = object_boxes(cfg, world)
    matches = select_styles(load_styles("hdh", None), boxes, world["mass"])
    return world["robot"], matches, world_boxes, wholebody.payload_of(cfg, world["object_pose"])


def test_unreached_names_the_limit_it_measured():
    robot, matches, world_boxes, payload = _can_on_a_table(1.5)
    text = wholebody.unreached(robot, "squat", robot.q0, matches, world_boxes, payload)
    # 1.2 m past the table's edge: the centre of mass would leave the soles' polygon
    assert text.startswith("at the squat level, palm ")
    assert "stopped by balance" in text
    assert wholebody.unreached(robot, "arm", robot.q0, matches, world_boxes, payload) == ""


def test_levels_for_robots_without_a_body():
    assert wholebody.levels_for(robots.load("floating_hdh"), ["arm", "waist", "squat"]) == ["arm"]
    with pytest.raises(Exception, match="not in"):
        wholebody.levels_for(robots.load("talos_hdh"), ["kneel"])


def test_unreached_names_a_collision_with_the_environment():
    # a can 5 cm behind a wall that stands between it and the robot: the palm is reached,
    # through the wall
    robot, matches, world_boxes, payload = _can_on_a_table(0.45)
    assert wholebody.unreached(robot, "squat", robot.q0, matches, world_boxes, payload) == ""
    wall = collision.box([0.02, 1.0, 1.0], _translation(0.4, -0.25, 0.9), name="wall")
    text = wholebody.unreached(
        robot, "squat", robot.q0, matches, world_boxes, payload, environment=[wall]
    )
    assert text.startswith("at the squat level, collision: the ") and "touches wall" in text


def test_attempts_stopped_by_counts_every_attempt():
    counts = {"rejected_environment": 144, "rejected_fingers": 58, "checks": 14,
              "rejected_check": 14}  # fmt: skip
    text = attempts_stopped_by(counts, 216)
    assert text == (
        "collision with the environment 144 of 216, a finger that did not close onto the"
        " object 58 of 216, the force-closure check 14 of 216"
    )
    assert attempts_stopped_by({"rejected_palm": 2}, 5) == (
        "no palm pose reached by the IK 3 of 5, the palm in the object 2 of 5"
    )
    assert attempts_stopped_by({}, 0) == ""


def test_the_fingers_stops_say_which_finger_and_why():
    from graspbench.planner.algorithm import finger_stop

    counts = {"rejected_fingers": 9, "rejected_environment": 3,
              "finger_stop:thumb:closing_touch_when_open": 6,
              "finger_stop:index:closing_no_room": 2,
              "finger_stop:middle:finger_ik": 1}  # fmt: skip
    assert attempts_stopped_by(counts, 12) == (
        "a finger that did not close onto the object 9 of 12 (thumb in the object even fully"
        " open 6, index its distal link on the object before its proximal one 2, middle its IK"
        " short of every target 1), collision with the environment 3 of 12"
    )
    # the step counter that grew the most names the stop; none grown: the finger IK
    before = {"closing_limit": 4, "closing_guard": 1}
    after = {"closing_limit": 5, "closing_guard": 3, "finger_samples": 9}
    assert finger_stop(after, before) == "closing_guard"
    assert finger_stop(before, before) == "finger_ik"
    # a tie goes to the earlier counter of FINGER_STOPS
    assert finger_stop({"closing_limit": 1, "closing_no_room": 1}, {}) == "closing_no_room"


def test_the_table_as_a_constraint_of_the_ik_keeps_the_squatting_body_out_of_it(talos):
    # a top approach to a can on a 0.4 m table, the palm 13 cm above the table top: the
    # squatting answer puts the right thigh 5 mm into the table; with the table as a
    # constraint of each QP step the same pose is reached with every body link 5 mm clear
    from graspbench import objects

    table = collision.from_environment(objects.table(height=0.4, distance=0.3))
    pose = np.array(
        [[0.0, -1.0, 0.0, 0.434], [-1.0, 0.0, 0.0, -0.1625], [0.0, 0.0, -1.0, 0.5315], [0, 0, 0, 1]]
    )
    links = wholebody.body_links(talos, "squat")
    assert "leg_right_3_link" in links and "hdh_base" not in links
    assert "arm_right_7_link" not in links  # fixed to the palm: the palm pose places it
    free = wholebody.reach(talos, "squat", talos.q0, pose, restarts=1, max_iterations=60)
    assert free.success
    assert collision.touching(talos, free.q, table, links) == ("leg_right_3_link", "table/top")
    kept = wholebody.reach(
        talos, "squat", talos.q0, pose, restarts=1, max_iterations=60, environment=table
    )
    assert kept.success and collision.touching(talos, kept.q, table, links) is None
    near = collision.link_distances(talos, kept.q, table, links)
    assert min(d.distance for d in near.values()) > 0.005 - 1e-4
    with pytest.raises(ModelError, match="clearance must be a distance >= 0"):
        ik.whole_body_ik(talos, talos.q0, pose, environment=table, avoid_links=links,
                         clearance=-0.01)  # fmt: skip


def test_the_environment_distance_is_the_nearest_link_object_pair(talos):
    # extras["environment_distance"]: one broad phase over every (link, object) pair, which
    # measures only the pairs whose boxes come nearer than the nearest distance; the value is
    # the least of every link's own nearest distance, to the bit
    from graspbench import objects

    table = collision.from_environment(objects.table(height=0.4, distance=0.3))
    pose = np.array(
        [[0.0, -1.0, 0.0, 0.434], [-1.0, 0.0, 0.0, -0.1625], [0.0, 0.0, -1.0, 0.5315], [0, 0, 0, 1]]
    )
    links = wholebody.body_links(talos, "squat")
    r = ik.whole_body_ik(talos, talos.q0, pose, environment=table, avoid_links=links,
                         restarts=1, max_iterations=60)  # fmt: skip
    each = collision.link_distances(talos, r.q, table, links)
    assert len(each) == len(links)
    assert r.extras["environment_distance"] == min(d.distance for d in each.values())
    nearest = min(each, key=lambda lk: each[lk].distance)
    assert nearest == "leg_right_4_link"  # the shin, held at the 5 mm clearance
    assert r.extras["environment_distance"] == pytest.approx(0.005, abs=1e-4)


def test_the_environment_rows_are_those_of_every_pair_measured(talos):
    # _Avoid.inequality skips a pair apart by 5 cm along one axis without computing its box
    # gap (the gap is the norm of the axes' gaps); the rows (a pair within 5 cm each, in link
    # then object order) are those of measuring every pair whose box gap is under 5 cm
    import pinocchio as pin

    from graspbench import objects

    fridge = collision.from_environment(objects.fridge(shelf_height=0.8, distance=0.35))
    links = tuple(wholebody.body_links(talos, "squat"))
    body = ik._body(talos, list(talos.arm_joints) + list(talos.torso_joints), True, talos.q0)
    avoid = ik._Avoid(talos, talos.q0, links, tuple(fridge), 0.005, 0.05)
    rng = np.random.default_rng(3)
    lo, hi = body.model.lowerPositionLimit, body.model.upperPositionLimit
    counts = []
    for _ in range(12):
        qr = body.reduce(talos.q0).copy()
        arm = [body.model.idx_qs[body.model.getJointId(j)] for j in talos.arm_joints]
        qr[arm] = rng.uniform(np.maximum(lo[arm], -2.0), np.minimum(hi[arm], 2.0))
        pin.computeJointJacobians(body.model, body.data, qr)
        g, h = avoid.inequality(body, body.data, qr)
        q = body.expand(qr, talos.q0)
        want = []
        for geom in collision.link_geometries(talos, q, links):
            for e in fridge:
                if collision.box_gap(geom.obj.world_bounds(), e.world_bounds()) >= 0.05:
                    continue
                d = collision.distance(geom.obj, e)
                if d.distance < 0.05:
                    want.append(d.distance - 0.005)
        assert h.tolist() == want and g.shape == (len(want), body.model.nv)
        counts.append(len(want))
    assert counts == [0, 0, 2, 0, 0, 0, 2, 0, 4, 0, 0, 0]  # three postures near the fridge
