from __future__ import annotations

import numpy as np
import pytest

import graspbench as gb
import graspbench.robots as robots
from graspbench.robots import ik


@pytest.mark.parametrize("name", ["talos_hdh", "floating_hdh"])
def test_arm_ik_reaches_95_percent_of_random_reachable_targets(name):
    r = robots.load(name)
    rng = np.random.default_rng(2026)
    n, reached = 30, 0
    for _ in range(n):
        target = r.frame_pose(r.random_configuration(rng, r.arm_joints), r.palm_frame)
        res = ik.arm_ik(r, r.q0, target)
        pose = r.frame_pose(res.q, r.palm_frame)
        pos = np.linalg.norm(pose[:3, 3] - target[:3, 3])
        rot = np.arccos(np.clip((np.trace(pose[:3, :3].T @ target[:3, :3]) - 1) / 2, -1, 1))
        assert r.within_limits(res.q)
        assert res.position_error == pytest.approx(pos, abs=1e-9)
        reached += bool(res.success and pos < 1e-3 and rot < 0.01)
    assert reached / n >= 0.95


def test_arm_ik_only_moves_the_arm_and_reports_failure_for_unreachable():
    r = robots.load("talos_hdh")
    target = r.frame_pose(r.q0, r.palm_frame)
    target[:3, 3] += [2.0, 0.0, 0.0]  # 2 m away
    res = ik.arm_ik(r, r.q0, target, restarts=2)
    assert not res.success and res.position_error > 1.0
    others = np.setdiff1d(np.arange(r.nq), r.q_indices(r.arm_joints))
    np.testing.assert_array_equal(res.q[others], r.q0[others])


def test_arm_ik_bad_target():
    r = robots.load("floating_hdh")
    with pytest.raises(gb.ModelError, match=r"\(4, 4\)"):
        ik.arm_ik(r, r.q0, np.eye(3))
    with pytest.raises(gb.ModelError, match="no arm joints"):
        ik.arm_ik(robots.load("hdh"), robots.load("hdh").q0, np.eye(4))


@pytest.mark.parametrize("name,finger", [("hdh", "thumb"), ("hdh", "index"), ("allegro", "middle")])
def test_finger_ik_ipopt_matches_damped_least_squares(name, finger):
    r = robots.load(name)
    rng = np.random.default_rng(11)
    target = r.frame_pose(r.random_configuration(rng, r.actuated_joints), r.tips[finger])[:3, 3]
    a = ik.finger_ik(r, r.q0, finger, None, target)
    b = ik.finger_ik(r, r.q0, finger, None, target, method="dls")
    assert a.success and a.position_error < 1e-6
    assert b.success and b.position_error < 1e-6
    for res in (a, b):
        assert r.within_limits(res.q)
        np.testing.assert_allclose(r.frame_pose(res.q, r.tips[finger])[:3, 3], target, atol=1e-6)
        for c in r.couplings:  # the distal joint follows its driver
            assert res.q[r.q_index(c.joint)] == pytest.approx(res.q[r.q_index(c.driver)])
    moved = np.flatnonzero(np.abs(a.q - r.q0) > 1e-12)
    assert set(moved) <= set(r.q_indices(r.fingers[finger]))


def test_finger_ik_respects_limits_for_unreachable_target_and_link_points():
    r = robots.load("hdh")
    res = ik.finger_ik(r, r.q0, "index", "index_distal", [0.5, 0.0, 0.0])
    assert not res.success and res.position_error > 0.2
    assert r.within_limits(res.q)
    # a point 1 cm along the middle link, driven into a reachable spot
    q = r.q0.copy()
    q[r.q_index("index_mcp")] = 0.6
    pose = r.frame_pose(q, "index_middle")
    target = pose[:3, :3] @ [0.01, 0, 0] + pose[:3, 3]
    res = ik.finger_ik(r, r.q0, "index", "index_middle", target, point=[0.01, 0, 0])
    assert res.success
    with pytest.raises(gb.ModelError, match="not a link of finger 'index'"):
        ik.finger_ik(r, r.q0, "index", "thumb_distal", target)
    with pytest.raises(gb.ModelError, match="no finger 'pinky'"):
        ik.finger_ik(r, r.q0, "pinky", None, target)


def test_finger_ik_on_the_humanoid_uses_the_hand_pose():
    r = robots.load("talos_hdh")
    rng = np.random.default_rng(5)
    q = r.random_configuration(rng, r.arm_joints)
    q_flex = q.copy()
    q_flex[r.q_index("index_mcp")] = 0.8
    target = r.frame_pose(r.apply_couplings(q_flex), r.tips["index"])[:3, 3]
    res = ik.finger_ik(r, q, "index", None, target)
    assert res.success and res.position_error < 1e-5


def _low_target(r, depth):
    """Palm pose of a configuration with the pelvis `depth` lower (legs solved)."""
    iz = r.model.idx_qs[r.model.getJointId("root_joint")] + 2
    q = r.q0.copy()
    q[r.q_index("arm_right_1_joint")] = 0.2
    q[r.q_index("arm_right_2_joint")] = -0.3
    q[r.q_index("arm_right_4_joint")] = -0.1
    q[iz] -= depth
    return r.frame_pose(q, r.palm_frame)


def test_whole_body_ik_squats_to_reach_below_the_arm_with_feet_fixed():
    r = robots.load("talos_hdh")
    target = _low_target(r, 0.25)
    assert not ik.arm_ik(r, r.q0, target, restarts=5).success  # out of the arm's reach
    res = ik.whole_body_ik(r, r.q0, target, use_torso=False, use_squat=True)
    assert res.success and res.position_error < 1e-3 and res.rotation_error < 0.01
    iz = r.model.idx_qs[r.model.getJointId("root_joint")] + 2
    # the squat is the pelvis drop from standing; the legs also lean the pelvis forward
    assert res.extras["squat_depth"] == pytest.approx(r.q0[iz] - res.q[iz], abs=1e-12)
    assert res.extras["squat_depth"] > 0.05
    assert r.within_limits(res.q)
    for side, foot in r.feet.items():
        np.testing.assert_allclose(r.frame_pose(res.q, foot), r.frame_pose(r.q0, foot), atol=1e-5)
        assert res.extras["foot_errors"][side] < 1e-5
    assert set(res.extras["leg_angles"]) == {j for v in r.leg_joints.values() for j in v}
    assert res.extras["balanced"] and res.extras["balance_margin"] >= 0.0


def test_whole_body_ik_with_torso_and_without_squat():
    r = robots.load("talos_hdh")
    target = np.eye(4)
    target[:3, :3] = np.diag([1.0, -1.0, -1.0])  # palm facing down
    target[:3, 3] = [0.45, -0.25, 0.45]
    res = ik.whole_body_ik(r, r.q0, target)
    assert res.success
    assert res.extras["squat_depth"] > 0.05
    no_squat = ik.whole_body_ik(r, r.q0, target, use_squat=False, restarts=3)
    assert not no_squat.success and no_squat.extras["squat_depth"] == pytest.approx(0.0)
    with pytest.raises(gb.ModelError, match="needs a humanoid"):
        ik.whole_body_ik(robots.load("hdh"), robots.load("hdh").q0, target)


def test_max_squat_depth_is_limited_by_the_legs():
    r = robots.load("talos_hdh")
    assert 0.2 < ik.max_squat_depth(r) < 0.6


def test_hdh_thumb_opposes_the_flexed_fingers():
    r = robots.load("hdh")
    q = r.q0.copy()
    for f in ("index", "middle"):
        q[r.q_index(f"{f}_mcp")], q[r.q_index(f"{f}_pip")] = 0.9, 0.6
    q = r.apply_couplings(q)
    palm = r.frame_pose(q, r.palm_frame)
    for f in ("index", "middle"):
        tip = r.frame_pose(q, r.tips[f])[:3, 3]
        pinch = tip - 0.03 * palm[:3, 1] - 0.02 * palm[:3, 2]  # a 3 cm object at the pads
        res = ik.finger_ik(r, q, "thumb", None, pinch)
        assert res.success, f
        thumb_tip = r.frame_pose(res.q, r.tips["thumb"])[:3, 3]
        assert (thumb_tip - palm[:3, 3]) @ palm[:3, 2] > 0.03  # in front of the palm


def test_whole_body_ik_reaches_random_targets_made_by_squatting_and_bending():
    r = robots.load("talos_hdh")
    rng = np.random.default_rng(3)
    iz = r.model.idx_qs[r.model.getJointId("root_joint")] + 2
    n, reached = 20, 0
    for _ in range(n):
        q = r.random_configuration(rng, r.arm_joints + r.torso_joints)
        q[iz] -= rng.uniform(0.05, ik.max_squat_depth(r))
        res = ik.whole_body_ik(r, r.q0, r.frame_pose(q, r.palm_frame))
        assert r.within_limits(res.q)
        reached += bool(res.success and res.position_error < 1e-3 and res.rotation_error < 0.01)
    assert reached / n >= 0.95


def test_finger_dls_restarts_when_stalled_at_a_limit():
    r = robots.load("allegro")
    rng = np.random.default_rng(1)
    target = r.frame_pose(r.random_configuration(rng, r.actuated_joints), r.tips["thumb"])[:3, 3]
    stalled = ik.finger_ik(r, r.q0, "thumb", None, target, method="dls", restarts=0)
    assert not stalled.success and stalled.position_error > 1e-3
    res = ik.finger_ik(r, r.q0, "thumb", None, target, method="dls")
    assert res.success and res.extras["attempts"] > 1 and r.within_limits(res.q)


@pytest.mark.parametrize("name", ["hdh", "allegro", "talos_hdh", "floating_hdh"])
def test_compiled_finger_loop_repeats_the_pinocchio_loop(name):
    """The compiled DLS loop takes the pinocchio loop's iterations, to rounding.

    Reachable targets (a point of a link at a random finger posture), from random starts and
    random hand poses, on every link of every finger: where the pinocchio loop converges within
    50 iterations, the same iteration count and the same joints to 1e-9 rad. (A slower path
    passes near a singularity, where rounding alone shifts it; those are not compared.)
    """
    r = robots.load(name)
    rng = np.random.default_rng(7)
    compared = 0
    for finger in r.fingers:
        joints, lo, hi = ik._finger_variables(r, finger)
        for link in [*r.links[finger], r.tips[finger]]:
            assert ik._finger_chain(r, link, tuple(joints)) is not None
            for _ in range(4):
                q = r.random_configuration(rng)
                posed = q.copy()
                posed[r.q_indices(joints)] = rng.uniform(lo, hi)
                pose = r.frame_pose(r.apply_couplings(posed), link)
                point = rng.normal(size=3) * 0.005
                target = pose[:3, :3] @ point + pose[:3, 3]
                x0 = rng.uniform(lo, hi)
                a, it_a = ik._finger_dls(r, q, link, target, point, joints, x0, lo, hi, 200)
                b, it_b = ik._finger_dls_pin(r, q, link, target, point, joints, x0, lo, hi, 200)
                if it_b >= 50:
                    continue
                compared += 1
                assert it_a == it_b
                np.testing.assert_allclose(a, b, rtol=0, atol=1e-9)
    assert compared >= 40
