from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

import graspbench as gb
import graspbench.robots as robots


@pytest.fixture(scope="module")
def hdh():
    return robots.load("hdh")


def test_available_names():
    assert robots.available() == ["hdh", "allegro", "talos_hdh", "talos_allegro", "floating_hdh"]


def test_unknown_robot_lists_available():
    with pytest.raises(gb.ModelError, match="available: .*talos_hdh"):
        robots.load("atlas")


@pytest.mark.parametrize("name", robots.available())
def test_models_have_fingers_links_and_palm(name):
    r = robots.load(name)
    assert list(r.fingers)[0] == "thumb"
    assert set(r.fingers) == set(r.links) == set(r.tips)
    for finger, joints in r.fingers.items():
        for j in joints:
            assert j in r.hand_joints
        for link in [*r.links[finger], r.tips[finger]]:
            r.frame_id(link)  # raises if missing
    r.frame_id(r.palm_frame)
    assert r.q0.shape == (r.nq,) and r.within_limits(r.q0)
    linked = {r.model.frames[g.parentFrame].name for g in r.geometry.geometryObjects}
    for links in r.links.values():
        assert set(links) <= linked  # every touching link has collision geometry
    hand_joint_ids = {r.model.getJointId(j) for j in r.hand_joints}
    on_fingers = {
        r.model.frames[g.parentFrame].name
        for g in r.geometry.geometryObjects
        if g.parentJoint in hand_joint_ids
    }
    assert on_fingers == {lk for v in r.links.values() for lk in v}  # and nothing is missed


def test_hdh_joint_counts_and_couplings(hdh):
    assert {f: len(j) for f, j in hdh.fingers.items()} == {
        "thumb": 5,
        "index": 4,
        "middle": 4,
        "third": 4,
    }
    assert [c.joint for c in hdh.couplings] == [
        "thumb_dip",
        "index_dip",
        "middle_dip",
        "third_dip",
    ]
    q = hdh.q0.copy()
    q[hdh.q_index("index_pip")] = 0.7
    q = hdh.apply_couplings(q)
    assert q[hdh.q_index("index_dip")] == pytest.approx(0.7)
    assert len(hdh.actuated_joints) == 13


def test_hdh_fk_known_poses(hdh):
    q = hdh.q0.copy()
    np.testing.assert_allclose(hdh.frame_pose(q, "middle_tip")[:3, 3], [0.228, 0, 0], atol=1e-12)
    q[hdh.q_index("middle_mcp")] = np.pi / 2
    np.testing.assert_allclose(
        hdh.frame_pose(q, "middle_tip")[:3, 3], [0.112, 0, 0.116], atol=1e-12
    )
    q = hdh.q0.copy()
    q[hdh.q_index("middle_pip")] = np.pi / 2
    q = hdh.apply_couplings(q)  # the distal joint follows: the tip points back along -x
    pose = hdh.frame_pose(q, "middle_tip")
    np.testing.assert_allclose(pose[:3, 3], [0.140, 0, 0.034], atol=1e-12)
    np.testing.assert_allclose(pose[:3, 0], [-1, 0, 0], atol=1e-12)
    palm = hdh.frame_pose(hdh.q0, "palm")
    np.testing.assert_allclose(palm[:3, 3], [0.06, 0, 0.015])
    np.testing.assert_allclose(palm[:3, :3], np.eye(3))


def test_flexion_moves_fingers_towards_palm_normal():
    for name in ("hdh", "allegro"):
        r = robots.load(name)
        palm = r.frame_pose(r.q0, r.palm_frame)
        q = r.q0.copy()
        for f in ("index", "middle", "third"):
            q[r.q_index(r.fingers[f][1])] = 1.0
        q = r.apply_couplings(q)
        for f in ("index", "middle", "third"):
            tip0 = r.frame_pose(r.q0, r.tips[f])[:3, 3]
            tip1 = r.frame_pose(q, r.tips[f])[:3, 3]
            assert (tip1 - tip0) @ palm[:3, 2] > 0.02  # the fingers close towards +z of the palm
            assert (tip0 - palm[:3, 3]) @ palm[:3, 0] > 0.05  # the fingers lie along +x


def _fd_jacobian(r, q, frame, h=1e-6):
    cols = []
    for k in range(r.nv):
        e = np.zeros(r.nv)
        e[k] = h
        tp, tm = r.frame_pose(r.integrate(q, e), frame), r.frame_pose(r.integrate(q, -e), frame)
        lin = (tp[:3, 3] - tm[:3, 3]) / (2 * h)
        ang = pin.log3(tp[:3, :3] @ tm[:3, :3].T) / (2 * h)
        cols.append(np.r_[lin, ang])
    return np.array(cols).T


@pytest.mark.parametrize("name", ["hdh", "allegro", "floating_hdh", "talos_hdh"])
def test_frame_jacobians_match_finite_differences(name):
    r = robots.load(name)
    rng = np.random.default_rng(7)
    frames = [r.palm_frame, r.tips["thumb"], r.links["index"][-1]]
    for _ in range(3):
        q = r.random_configuration(rng)
        for frame in frames:
            jac = r.frame_jacobian(q, frame)
            assert jac.shape == (6, r.nv)
            np.testing.assert_allclose(jac, _fd_jacobian(r, q, frame), atol=2e-6)


def test_talos_half_sitting_feet_on_floor_and_palm_inwards():
    r = robots.load("talos_hdh")
    assert len(r.torso_joints) == 2 and len(r.arm_joints) == 7
    assert sum(len(v) for v in r.leg_joints.values()) == 12
    for foot in r.feet.values():
        assert abs(r.frame_pose(r.q0, foot)[2, 3]) < 1e-4
    palm = r.frame_pose(r.q0, r.palm_frame)
    assert palm[1, 2] > 0.8  # right hand hanging, palm facing the body (+y)
    assert palm[2, 0] < -0.8  # fingers pointing down
    assert r.q0[r.q_index("arm_right_4_joint")] == pytest.approx(-0.525366)


def test_bad_configuration_and_frame_errors(hdh):
    with pytest.raises(gb.ModelError, match=r"needs \(17,\)"):
        hdh.frame_pose(np.zeros(3), "palm")
    with pytest.raises(gb.ModelError, match="no frame 'nail'"):
        hdh.frame_pose(hdh.q0, "nail")
    with pytest.raises(gb.ModelError, match="no joint"):
        hdh.q_index("pinky_mcp")


def test_coupled_jacobian_folds_driven_columns(hdh):
    rng = np.random.default_rng(3)
    q = hdh.random_configuration(rng)
    joints = ["index_mcp", "index_pip"]
    jac = hdh.coupled_jacobian(hdh.frame_jacobian(q, "index_tip"), joints)
    h = 1e-6
    q2 = q.copy()
    q2[hdh.q_index("index_pip")] += h
    q2 = hdh.apply_couplings(q2)
    fd = (hdh.frame_pose(q2, "index_tip")[:3, 3] - hdh.frame_pose(q, "index_tip")[:3, 3]) / h
    np.testing.assert_allclose(jac[:3, 1], fd, atol=1e-5)


def test_floating_hand_coordinates_are_the_palm_pose():
    r = robots.load("floating_hdh")
    q = r.q0.copy()
    q[:6] = [0.1, -0.2, 0.3, 0.0, 0.0, np.pi / 2]
    pose = r.frame_pose(q, "palm")
    np.testing.assert_allclose(pose[:3, 3], [0.1, -0.2, 0.3], atol=1e-12)
    np.testing.assert_allclose(pose[:3, 0], [0, 1, 0], atol=1e-12)


def test_committed_hdh_urdf_matches_its_generator():
    from graspbench.robots import hdh_urdf

    text, meshes = hdh_urdf.build()
    assert hdh_urdf.ASSET_DIR.joinpath("hdh.urdf").read_text() == text
    for name in meshes:
        assert hdh_urdf.ASSET_DIR.joinpath("meshes", name).is_file()


def test_floating_q_places_the_palm_exactly():
    r = robots.load("floating_hdh")
    rng = np.random.default_rng(9)
    for _ in range(5):
        rot = pin.rpy.rpyToMatrix(*rng.uniform(-3, 3, 3))
        pose = np.eye(4)
        pose[:3, :3], pose[:3, 3] = rot, rng.uniform(-1, 1, 3)
        np.testing.assert_allclose(r.frame_pose(r.floating_q(pose), "palm"), pose, atol=1e-12)
    with pytest.raises(gb.ModelError, match="not floating"):
        robots.load("hdh").floating_q(np.eye(4))


@pytest.mark.parametrize("name", ["talos_hdh", "talos_allegro"])
def test_mounted_hand_clears_the_forearm(name):
    from graspbench.robots import collision

    r = robots.load(name)
    pairs = [(r.palm_link, f"arm_right_{k}_link") for k in (5, 6, 7)]
    dist = collision.self_distances(r, r.q0, pairs)
    assert min(dist[p].distance for p in pairs[:2]) > 0.03
    if name == "talos_allegro":  # its palm box clears the wrist too
        assert dist[pairs[2]].distance > 0.001
    wrist = r.frame_pose(r.q0, "arm_right_7_link")
    base = r.frame_pose(r.q0, r.hand_base)
    along = (base[:3, 3] - wrist[:3, 3]) @ -wrist[:3, 2]  # down the wrist's -z axis
    assert along == pytest.approx(0.0637 + (0.0 if name == "talos_hdh" else 0.115))
