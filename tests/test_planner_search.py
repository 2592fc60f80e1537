"""Where the planner's search looks: palm poses the environment leaves free, faces it covers.

Known answers built by hand or measured once on a scene: a cube on a 0.45 m table offers only
its top to the hand (every side approach puts the palm or the lower fingers in the table top);
an arm link inside an obstacle rejects an IK answer, the hand there does not (the hand is
screened before the IK, at the palm offsets Algorithm 1 samples); a box tilted on a table keeps
the faces the table only grazes; a finger that starts inside the object opens to its joint
limit, not only by ``planner.open``, before it closes; a finger closed into the environment
fails its own dp_i sample.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from graspbench.planner import algorithm, palm
from graspbench.planner.ocp import OCP, mark_touching
from graspbench.planner.planner import build_world, object_boxes
from graspbench.planner.scenario import load_scenario
from graspbench.planner.selection import select_styles
from graspbench.planner.styles import StyleContact, load_styles
from graspbench.robots import collision, load

CUBE = "experiments/scenarios/heldout/cube_table045.yaml"


@pytest.fixture(scope="module")
def cube_world():
    cfg = load_scenario(CUBE)
    world = build_world(cfg)
    boxes, world_boxes = object_boxes(cfg, world)
    matches = select_styles(load_styles("hdh"), boxes, world["mass"])
    return cfg, world, world_boxes, matches


def test_a_short_cube_on_a_low_table_is_approached_only_from_above(cube_world):
    cfg, world, world_boxes, matches = cube_world
    robot, env = world["robot"], world["env_objects"]
    assert [m.style.name for m in matches] == ["fingertip3-large", "fingertip3-mid",
                                               "fingertip3-small"]  # fmt: skip
    for m in matches:
        poses = palm.nominal_poses(m, world_boxes[m.ocp.region])
        assert len(poses) == 20  # 5 free faces (not the bottom) x 4 turns
        touching = [palm.hand_in_environment(robot, m.style, c.palm_pose, env) for c in poses]
        at_nominal = [c for c, link in zip(poses, touching, strict=True) if link is None]
        # at the nominal poses only the top face's approach (straight down) is clear
        assert {tuple(np.round(c.grc_pose[:3, 2], 2)) for c in at_nominal} == {(0.0, 0.0, -1.0)}
        assert len(at_nominal) == 4
        # moved within Algorithm 1's dp_p box (2 cm along the spread), one turn of each side
        # face clears the table too: 8 of 20 kept, the other 12 never reach the IK
        kept = [c for c in poses if palm._hand_clear(robot, c, env, cfg["planner"]["palm_offset"])]
        assert len(kept) == 8 and len({c.face for c in kept}) == 5
    side = next(c for c in palm.nominal_poses(matches[0], world_boxes[0]) if c.face == 4)
    assert palm.hand_in_environment(robot, side.match.style, side.palm_pose, env) is not None
    assert palm.hand_in_environment(robot, side.match.style, side.palm_pose, []) is None


def test_an_arm_link_in_an_obstacle_rejects_the_ik_answer_the_hand_does_not(cube_world):
    robot = cube_world[1]["robot"]
    q = robot.q0
    fore = robot.frame_pose(q, "arm_right_5_link")
    hand = robot.frame_pose(q, robot.palm_frame)
    around_forearm = collision.box([0.05, 0.05, 0.05], fore, name="post")
    around_hand = collision.box([0.03, 0.03, 0.03], hand, name="cup")
    assert algorithm.links_in_environment(robot, q, None, [around_forearm]) is not None
    assert palm._body_in_environment(robot, q, "arm", [around_forearm])
    # the hand alone in an obstacle: screened before the IK, not here
    assert algorithm.links_in_environment(robot, q, algorithm.hand_links(robot), [around_hand])
    assert not palm._body_in_environment(robot, q, "arm", [around_hand])
    assert not palm._body_in_environment(robot, q, "arm", [])


def _table_top(height: float) -> collision.CollisionObject:
    pose = np.eye(4)
    pose[:3, 3] = [0.5, 0.0, height - 0.015]
    return collision.box([0.6, 1.0, 0.03], pose, name="top")


def test_a_tilted_box_keeps_the_faces_the_table_only_grazes():
    # a 12 x 10 x 8 cm box turned 9 degrees about y (an off-centre handle tilts a mug's box):
    # its lowest corner 4 mm below the table top, the bottom face's centre on it
    rot = trimesh.transformations.rotation_matrix(np.radians(9.0), [0, 1, 0])[:3, :3]
    edges = np.array([0.12, 0.10, 0.08])
    low = min(float((rot @ (np.array([sx, sy, sz]) * edges / 2))[2])
              for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1))  # fmt: skip
    centre_bottom = float((rot @ np.array([0, 0, -0.04]))[2])
    box = OCP(center=np.array([0.5, 0.0, 0.0]), rotation=rot, edges=edges)
    top = _table_top(centre_bottom)  # the table's surface through the bottom face's centre
    assert centre_bottom - low > 0.004  # the corner is in the table
    (marked,) = mark_touching([box], [top.fcl_object])
    blocked = [k for k in range(6) if not marked.free[k]]
    assert blocked == [5]  # -z of the box's frame: the bottom; the sides it grazes stay free
    # the table 1 cm lower: nothing touches the box, every face is free
    (lifted,) = mark_touching([box], [_table_top(centre_bottom - 0.01).fcl_object])
    assert all(lifted.free)


def test_regions_touching_each_other_keep_the_whole_face_test():
    a = OCP(center=np.zeros(3), rotation=np.eye(3), edges=np.array([0.1, 0.06, 0.06]))
    b = OCP(center=np.array([0.1, 0.0, 0.0]), rotation=np.eye(3), edges=np.array([0.1, 0.1, 0.1]))
    ma, mb = mark_touching([a, b])
    assert [k for k in range(6) if not ma.free[k]] == [0]  # a's +x face meets b
    assert [k for k in range(6) if not mb.free[k]] == [1]


def _ball_scene(robot, centre, radius):
    pose = np.eye(4)
    pose[:3, 3] = centre
    mesh = trimesh.creation.icosphere(subdivisions=3, radius=radius)
    ball = collision.from_mesh(mesh, pose, name="ball")
    cfg = load_scenario({"object": {"name": "can_200ml"}})
    return algorithm.Scene(robot, ball, pose, [], cfg, np.random.default_rng(0))


def test_a_finger_that_starts_in_the_object_opens_to_its_joint_limit():
    robot = load("floating_hdh")
    i = robot.q_index("index_mcp")  # closes by increasing, limits [-0.2, 1.6] rad

    def at(value):
        q = robot.q0.copy()
        q[i] = value
        return robot.apply_couplings(q)

    guard = ["index_proximal", "index_middle"]
    contact = StyleContact("index", "index_distal", "index_mcp", 1.0)
    # a 12 mm ball where the fingertip is at 0.35 rad: opened by planner.open (0.35 rad) from
    # 0.8 rad the distal link is still in it; opened further (0.05 rad) it is clear, and the
    # closing stops on the ball's near side
    scene = _ball_scene(robot, robot.frame_pose(at(0.35), "index_tip")[:3, 3], 0.012)
    assert scene.cfg["planner"]["open"] == pytest.approx(0.35)
    assert algorithm._probe(scene, at(0.45), ["index_distal"], guard)[1] is None  # inside
    out = algorithm._close_contact(scene, at(0.8), contact, guard)
    assert out is not None and "closing_touch_when_open" not in scene.counts
    q, d = out
    assert 0.05 < q[i] < 0.35 and 0.0 < d.distance < scene.cfg["planner"]["threshold"]
    # the ball where the fingertip is at the opening limit (-0.2 rad): the finger cannot open
    # out of it; no contact, and the count says why
    scene = _ball_scene(robot, robot.frame_pose(at(-0.2), "index_tip")[:3, 3], 0.012)
    assert algorithm._close_contact(scene, at(0.15), contact, guard) is None
    assert scene.counts["closing_touch_when_open"] == 1


def test_a_finger_closed_into_the_table_fails_its_sample_not_the_attempt(monkeypatch):
    # the fingertip's target ignores the environment here (fingertip_target steers it off the
    # block: tests/test_planner_fingertip_target.py); what is pinned is the sample's accounting
    monkeypatch.setattr(algorithm, "_balls_clear", lambda s, p, n, r: np.ones(len(p), bool))
    robot = load("floating_hdh")
    style = next(s for s in load_styles("hdh") if s.name == "fingertip3-mid")
    q = robot.q0.copy()
    q[robot.q_indices(list(style.posture))] = list(style.posture.values())
    q = robot.apply_couplings(q)
    palm_pose = robot.frame_pose(q, robot.palm_frame)
    # a 3 cm ball just inside the index fingertip (towards the thumb): one dp_i sample closes
    tip = robot.frame_pose(q, "index_tip")[:3, 3]
    centre = tip - palm_pose[:3, 0] * 0.034
    scene = _ball_scene(robot, centre, 0.03)
    placed = algorithm._place_finger(scene, q, style, "index", palm_pose)
    assert placed is not None and scene.counts["finger_samples"] == 1
    # the same with a block where the closed fingertip is: every dp_i sample is refused there
    block = collision.box([0.03, 0.03, 0.03], robot.frame_pose(placed[0], "index_tip"))
    scene = _ball_scene(robot, centre, 0.03)
    scene.environment = [block]
    assert algorithm._place_finger(scene, q, style, "index", palm_pose) is None
    samples = scene.cfg["planner"]["finger_samples"]
    assert scene.counts["finger_in_environment"] == scene.counts["finger_samples"] == samples


def test_the_hand_box_prefilter_never_changes_the_hand_screening(cube_world):
    # the hand against the table at palm poses scattered round the cube: the link named is the
    # first touching link of a link-by-link fcl test, or None where none touches
    cfg, world, world_boxes, matches = cube_world
    robot, env = world["robot"], world["env_objects"]
    from graspbench.planner.algorithm import hand_links

    rng = np.random.default_rng(7)
    centre = world["object_pose"][:3, 3]
    touching = 0
    for style in load_styles("hdh", ["fingertip3-small", "fingertip4-mid", "envelope4-large",
                                     "pinch4-small"]):  # fmt: skip
        for _ in range(60):
            pose = np.eye(4)
            pose[:3, :3] = trimesh.transformations.random_rotation_matrix(rng.random(3))[:3, :3]
            pose[:3, 3] = centre + rng.uniform(-0.15, 0.15, 3)
            links = collision.link_geometries(robot, robot.q0, hand_links(robot))
            geoms = {g.name: g for g in links}
            want = None
            for name, at_palm in palm._hand_from_palm(robot, style):
                g = geoms[name]
                g.obj.set_pose(pose @ at_palm, check=False)
                if any(collision.collide(g.obj, e) for e in env):
                    want = g.link
                    break
            assert palm.hand_in_environment(robot, style, pose, env) == want
            touching += want is not None
    assert 20 < touching < 160  # both answers are exercised


def test_a_squat_answer_in_the_fridge_ceiling_is_solved_again_clear_of_it():
    """A box on a 0.49 m shelf (heldout4 12_box_shelf049, its pose 1), approached from above.

    The free whole-body answer squats 0.13 m and lifts the upper arm into the fridge's ceiling;
    solved again with the environment as a constraint of the IK, the body squats deeper and
    reaches the same palm pose with no moving body link in the fridge.
    """
    over = {"object": {"xy": [0.5364, -0.1376], "yaw": 4.1237}}
    cfg = load_scenario("experiments/scenarios/heldout4/12_box_shelf049.yaml", over)
    world = build_world(cfg)
    robot, env = world["robot"], world["env_objects"]
    boxes, world_boxes = object_boxes(cfg, world)
    match = next(m for m in select_styles(load_styles("hdh"), boxes, world["mass"])
                 if m.style.name == "envelope4-large")  # fmt: skip
    top = next(c for c in palm.nominal_poses(match, world_boxes[0])
               if c.face == 4 and c.rotation == 1)  # fmt: skip
    assert top.grc_pose[2, 2] == pytest.approx(-1.0)  # the approach points down
    free = palm.reach(robot, "squat", robot.q0, top.palm_pose, restarts=1, max_iterations=60)
    assert free.success
    assert collision.touching(robot, free.q, list(env))[1] == "fridge/ceiling"
    assert palm._body_in_environment(robot, free.q, "squat", env)
    clear = palm._reach_clear(robot, "squat", robot.q0, top.palm_pose, env, 1)
    assert clear is not None and clear.success
    assert not palm._body_in_environment(robot, clear.q, "squat", env)
    assert clear.squat > free.squat + 0.03
    # the arm level has no such constraint: nothing to solve again
    assert palm._reach_clear(robot, "arm", robot.q0, top.palm_pose, env, 1) is None
    # every free squatting answer of this pose touches the fridge: without the second solve
    # the level had no candidate (measured 2026-12-23); now its empty slots are filled so
    cands = palm.palm_candidates(
        robot,
        [match],
        world_boxes,
        robot.q0,
        "squat",
        limit=8,
        per_style=2,
        environment=env,
        palm_offset=[0.006, 0.02, 0.003],
    )
    assert len(cands) >= 1 and all(c.avoid for c in cands)
    assert all(not palm._body_in_environment(robot, c.reach.q, "squat", env) for c in cands)


def test_an_envelope_is_not_offered_where_its_fingers_would_wrap_over_a_covered_face():
    # the vase's flared top (90 x 90 x 50 mm) stands on its waist: its bottom face is covered.
    # envelope4 (spread >= 74 mm) fits that box from a side only with its spread horizontal and
    # its wrap, the GRC's x, vertical: the thumb over the top face, the fingers under the flare
    # through the waist. Only the top face's approach (x horizontal) is offered; before, the
    # side poses were too, and all of their attempts failed at the closing (closing_no_room).
    cfg = load_scenario("experiments/scenarios/vase.yaml")
    world = build_world(cfg)
    boxes, world_boxes = object_boxes(cfg, world)
    top = world_boxes[2]
    assert top.free == (True, True, True, True, False, True)  # (z last: the top's axis)
    styles = {s.name: s for s in load_styles("hdh")}
    matches = [m for m in select_styles(list(styles.values()), boxes, world["mass"])
               if m.ocp.region == 2 and m.style.kind == "envelope4"]  # fmt: skip
    assert matches
    for m in matches:
        poses = palm.nominal_poses(m, top)
        assert poses and {c.face for c in poses} == {5}  # the top face only
        for c in poses:
            assert palm.wrap_free(top, c.grc_pose[:3, 0])
            assert abs(c.grc_pose[2, 0]) < 1e-9  # the wrap across the flare, level
    # on the top's side face f2, the turns whose x is vertical cover the bottom: not free
    side = top.face(2)
    verdicts = {k: palm.wrap_free(top, rot[:, 0]) for k, rot, _, _ in palm.grc_orientations(side)}
    assert sorted(verdicts.values()) == [False, False, True, True]
    # a fingertip style is not a wrap: its side poses on the top stay offered
    tip = next(m for m in select_styles(list(styles.values()), boxes, 0.1)
               if m.ocp.region == 2 and m.style.kind == "fingertip4")  # fmt: skip
    assert 2 in {c.face for c in palm.nominal_poses(tip, top)}


def test_a_blocked_pose_gets_its_turn_once_the_free_ones_failed() -> None:
    # heldout11 00_box_shelf072 (62 x 93 x 107 mm, 0.62 kg, on a 0.72 m fridge shelf) with
    # envelope3-large alone: the free poses approach from the side, across 93 mm, where the
    # thumb stands in the box even fully open; the frontal approach across 62 mm puts the body
    # in the fridge at its free IK answer, and it was reached clear only for a slot the free
    # ones left empty (they fill both of the style's): the plan failed, 120 attempts
    from graspbench.planner.planner import plan

    r = plan("experiments/scenarios/heldout11/00_box_shelf072.yaml",
             ["planner.styles=[envelope3-large]", "planner.accept=exact"],
             method="socp")  # fmt: skip
    assert r.success, r.message
    assert r.exact_force_closure
    assert r.counts["blocked_late"] >= 1
    assert r.counts["finger_stop:thumb:closing_touch_when_open"] > 0  # the side approaches'
    assert r.candidates[-1] == "squat:envelope3-large@r0/f2/q2"  # the frontal one, a late one
    assert r.face == 2


def test_the_late_turn_skips_poses_the_round_searched_at_an_earlier_level() -> None:
    # the vase, envelope4-mid then envelope3-large: the seed round tries the flared top from
    # above (r2/f5/q3) at the arm level; at the waist level that pose is blocked at its free IK
    # answer, and the late turn reached it clear and tried it again (36 more failed attempts on
    # the whole vase, 3.25 -> 4.43 s median in planner_methods), though its fingers close on
    # the object as they did at the arm level
    from graspbench.planner.planner import plan

    r = plan("experiments/scenarios/vase.yaml",
             ["planner.styles=[envelope4-mid,envelope3-large]"], method="ellipsoid")  # fmt: skip
    assert r.success and r.style == "envelope3-large", r.message
    assert r.counts["blocked_by_environment"] > 0
    assert "arm:envelope4-mid@r2/f5/q3" in r.candidates
    assert not any(c.endswith("@r2/f5/q3") for c in r.candidates[1:])
    assert r.counts.get("blocked_late", 0) == 0
