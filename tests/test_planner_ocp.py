"""OCP boxes, region splitting, grasp styles and style selection (seed eq. 1-5)."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

import graspbench.objects as objects
from graspbench.exceptions import ConfigError, ModelError
from graspbench.planner.ocp import OCP, mark_touching, ocp_from_mesh, ocp_from_points, split_regions
from graspbench.planner.selection import match, other_kinds, select_styles, sort_desc
from graspbench.planner.styles import GRC, KINDS, SEED_KINDS, SIZES, SIZES_OF, is_seed, load_styles


def _blocked_on(world, table):
    """The faces of the world-placed box ``world`` that the table's parts block."""
    import fcl

    env = [
        fcl.CollisionObject(fcl.Box(*b.extents), fcl.Transform(b.pose[:3, :3], b.pose[:3, 3]))
        for b in table.parts.values()
    ]
    (marked,) = mark_touching([world], env)
    return [f for f in marked.faces() if not marked.free[f.index]]


def test_ocp_of_a_rotated_box_recovers_its_axes_and_edges():
    rot = trimesh.transformations.euler_matrix(0.3, -0.5, 1.1)
    mesh = trimesh.creation.box(extents=(0.20, 0.10, 0.05), transform=rot)
    box = ocp_from_mesh(mesh)
    np.testing.assert_allclose(box.edges, [0.20, 0.10, 0.05], atol=1e-9)
    # each box axis is parallel to the matching column of the rotation
    np.testing.assert_allclose(np.abs(np.sum(box.rotation * rot[:3, :3], axis=0)), 1.0, atol=1e-9)
    assert np.linalg.det(box.rotation) == pytest.approx(1.0)


def test_ocp_of_a_can_has_its_dimensions_and_contains_every_vertex():
    can = objects.load("can_200ml")
    (box,) = split_regions(can.mesh)
    np.testing.assert_allclose(box.edges, [0.094, 0.053, 0.053], atol=1e-3)
    assert box.contains(can.mesh.vertices, tol=1e-9).all()
    assert all(box.free)


def test_a_handle_does_not_tilt_the_box_of_an_upright_mug():
    from graspbench.planner.ocp import surface_moments

    mug = objects.load("mug")  # body r 40 mm, 95 mm tall, its handle out along +x
    mean, cov = surface_moments(mug.mesh)
    principal = np.linalg.eigh(cov)[1]
    tilt = np.degrees(np.arccos(np.max(np.abs(principal.T @ [0.0, 0.0, 1.0]))))
    assert tilt > 5.0  # the handle tilts the principal axes (9.4 degrees)
    box = ocp_from_mesh(mug.mesh)
    # the smaller box keeps the vertical: its bottom on the table, its top level
    assert np.max(np.abs(box.rotation.T @ [0.0, 0.0, 1.0])) == pytest.approx(1.0, abs=1e-12)
    np.testing.assert_allclose(sorted(box.edges), sorted(np.ptp(mug.mesh.vertices, axis=0)),
                               atol=1e-9)  # fmt: skip
    assert np.prod(box.edges) < 0.85 * 0.1206 * 0.1068 * 0.08  # the tilted box: 1031 cm^3
    assert box.contains(mug.mesh.vertices, tol=1e-9).all()
    # a tilted box stays the principal one where that is smaller (the rotated box above), and
    # a body of revolution keeps its axis
    can = ocp_from_mesh(objects.load("can_350ml").mesh)
    assert can.axis_of_revolution is not None
    # on a table, the face on the table top is the one blocked, level (it leaned 9.4 degrees)
    table = objects.table(0.95)
    blocked = _blocked_on(
        box.transformed(mug.pose_on(table.surface_height, (0.6, -0.1), 0.7)), table
    )
    assert len(blocked) == 1
    np.testing.assert_allclose(blocked[0].normal, [0.0, 0.0, -1.0], atol=1e-12)


def test_vase_splits_into_three_regions_with_the_shared_faces_blocked():
    vase = objects.load("vase")
    boxes = split_regions(vase.mesh)
    assert len(boxes) == 3
    heights = [b.center[2] for b in boxes]
    assert heights == sorted(heights)
    widths = [float(np.max(b.edges[:2])) for b in boxes]
    assert widths[1] < widths[0] and widths[1] < widths[2]  # the narrow waist in the middle
    # the middle region touches both neighbours: its two faces along z are not free
    assert sum(boxes[1].free) == 4 and sum(boxes[0].free) == 5 and sum(boxes[2].free) == 5
    for b in boxes:
        for f in b.faces():
            if not b.free[f.index]:
                assert abs(f.normal[2]) > 0.99


def test_a_squat_body_of_revolution_splits_along_its_axis_not_its_longest_edge():
    # 96 mm wide and 80 mm tall: the longest box edge lies across the axis, where the radius
    # profile is every section's chord at once. Split along z, the 30 mm neck between the foot
    # and the 96 mm shoulder is a region of its own, as a tall vase's waist is.
    profile = [(0.040, 0.0), (0.040, 0.025), (0.015, 0.030), (0.015, 0.050), (0.048, 0.055)]
    profile += [(0.048, 0.080)]  # (radius, z) [m]
    squat = objects.shapes.revolved("squat_vase", profile, mass=0.2)
    whole = ocp_from_mesh(squat.mesh)
    assert whole.edges[0] > whole.edges[2] + 0.01  # wider than tall
    assert abs(whole.rotation[2, 0]) < 1e-6  # the longest edge is horizontal
    boxes = split_regions(squat.mesh)
    assert len(boxes) == 3
    heights = [b.center[2] for b in boxes]
    assert heights == sorted(heights) or heights == sorted(heights, reverse=True)
    widths = sorted(float(np.max(b.edges[:2])) for b in boxes)
    # the neck's box holds the slopes into it (63 mm), still well under the foot's and the top's
    assert widths[0] < 0.07 and widths[1] == pytest.approx(0.080, abs=0.002)
    assert widths[2] == pytest.approx(0.096, abs=0.002)
    middle = sorted(boxes, key=lambda b: b.center[2])[1]
    assert float(np.max(middle.edges[:2])) == widths[0]


def test_face_on_the_table_is_not_free():
    can = objects.load("can_350ml")
    table = objects.table(0.72)
    pose = can.pose_on(table.surface_height, (0.6, 0.0))
    (box,) = split_regions(can.mesh)
    blocked = _blocked_on(box.transformed(pose), table)
    assert len(blocked) == 1
    np.testing.assert_allclose(blocked[0].normal, [0, 0, -1], atol=1e-6)


def test_bad_inputs_raise_model_error():
    with pytest.raises(ModelError, match="points"):
        ocp_from_points(np.zeros((2, 3)))
    with pytest.raises(ModelError, match="max_regions"):
        split_regions(objects.load("can_200ml").mesh, max_regions=0)


def test_nineteen_styles_with_ordered_grcs():
    styles = load_styles("hdh")
    assert len(styles) == 19  # five kinds x three sizes, and two wide sizes of two kinds
    assert sorted(s.name for s in styles) == sorted(f"{k}-{s}" for k in KINDS for s in SIZES_OF[k])
    assert sorted(s.name for s in styles if is_seed(s)) == sorted(
        f"{k}-{s}" for k in SEED_KINDS for s in SIZES
    )  # the seed's nine
    for s in styles:
        assert np.all(s.grc_min.edges < s.grc_des.edges + 1e-9), s.name
        assert np.all(s.grc_des.edges < s.grc_max.edges), s.name
        fingers = int(s.kind[-1])
        # envelope: the thumb's distal link and each finger's proximal and distal links;
        # fingertip and pinch: the distal links
        assert len(s.contacts) == (2 * fingers - 1 if s.kind.startswith("envelope") else fingers)
        if not s.kind.startswith("envelope"):
            assert all(c.link.endswith("_distal") for c in s.contacts), s.name
        assert len(s.fingers) == fingers
        assert s.fingers[0] == "thumb"
        np.testing.assert_allclose(s.approach, [0, 0, 1])
    with pytest.raises(ConfigError, match="unknown grasp style"):
        load_styles("hdh", ["fingertip5-mid"])
    with pytest.raises(ConfigError, match="no grasp styles"):
        load_styles("nohand")


def test_style_selection_follows_eq_1_to_5():
    styles = load_styles("hdh")
    can = OCP(np.zeros(3), np.eye(3), np.array([0.094, 0.053, 0.053]))
    light = select_styles(styles, [can], 0.15)
    assert light and all(m.style.kind != "envelope4" for m in light)  # eq. (5): too light
    heavy = select_styles(styles, [can], 0.35)
    assert heavy and all(m.style.kind == "envelope4" for m in heavy)  # eq. (4): too heavy
    costs = [m.cost for m in light]
    assert costs == sorted(costs)
    best = light[0]
    expect = np.linalg.norm(sort_desc(best.style.grc_des.edges) - sort_desc(can.edges))
    assert best.cost == pytest.approx(expect)
    # eq. (1): an object larger than every GRCmax is rejected
    huge = OCP(np.zeros(3), np.eye(3), np.array([0.5, 0.4, 0.3]))
    assert select_styles(styles, [huge], 0.15) == []


def test_three_finger_envelope_only_where_no_seed_style_fits():
    styles = load_styles("hdh")
    three = load_styles("hdh", ["envelope3-mid"])[0]
    # the fingers' spread: GRCmin's spread edge is the index-middle span plus one link radius
    assert three.grc_min.edges[1] == pytest.approx(0.042)
    assert three.mass_min == 0.2 and three.mass_max == pytest.approx(1.07)
    # 0.3 kg, 70 mm wide: narrower than the four fingers' spread (0.074 m), too heavy for the
    # fingertip styles (eq. 4), so no style of the seed fits; the three-finger envelope does
    pebble = OCP(np.zeros(3), np.eye(3), np.array([0.070, 0.064, 0.047]))
    assert all(match(s, pebble, 0.3) is None for s in styles if s.kind in SEED_KINDS)
    got = select_styles(styles, [pebble], 0.3)
    assert got and {m.style.kind for m in got} == {"envelope3"}  # four fingers span 74 mm
    assert [m.cost for m in got] == sorted(m.cost for m in got)
    # where a seed style fits, the extra kind is not offered: a 0.35 kg can (seed Fig. 14)
    can = OCP(np.zeros(3), np.eye(3), np.array([0.094, 0.053, 0.053]))
    assert match(three, can, 0.35) is not None
    assert {m.style.kind for m in select_styles(styles, [can], 0.35)} == {"envelope4"}
    # nor on another region of an object that a seed style fits (a bottle's narrow neck)
    assert {m.style.kind for m in select_styles(styles, [pebble], 0.35)} == {"envelope3"}
    assert {m.style.kind for m in select_styles(styles, [can, pebble], 0.35)} == {"envelope4"}
    # eq. (4) for the new kind: 1.07 kg is too heavy for it (strict), as 1.5 kg for envelope4
    assert match(three, pebble, 1.07) is None and match(three, pebble, 1.0) is not None
    # the planner's second round: the other kinds a first round of the seed's kinds left out,
    # ranked by eq. (3); none when the first round already held them
    first = select_styles(styles, [can, pebble], 0.35)
    second = other_kinds(styles, [can, pebble], 0.35, first)
    # (pinch4 fits the can, 0.35 kg under its 0.40-0.50 kg limits)
    assert second and {m.style.kind for m in second} == {"envelope3", "pinch4"}
    assert {id(m.ocp) for m in second} == {id(can), id(pebble)}
    assert [m.cost for m in second] == sorted(m.cost for m in second)
    assert other_kinds(styles, [pebble], 0.3, got) == []
    assert other_kinds(styles, [can], 1.2, select_styles(styles, [can], 1.2)) == []  # eq. (4)


def test_match_rejects_boundary_cases_strictly():
    s = load_styles("hdh", ["fingertip4-mid"])[0]
    exact = OCP(np.zeros(3), np.eye(3), sort_desc(s.grc_max.edges))
    assert match(s, exact, 0.1) is None  # b_max = 0 is not > 0
    ok = OCP(np.zeros(3), np.eye(3), s.grc_des.edges + 0.002)
    assert match(s, ok, 0.1) is not None
    assert match(s, ok, s.mass_max) is None


def test_grc_pose_is_homogeneous():
    g = GRC(np.array([0.1, 0.0, 0.05]), np.eye(3), np.array([0.05, 0.08, 0.05]))
    assert g.pose[3, 3] == 1.0 and g.pose[0, 3] == pytest.approx(0.1)


def test_committed_styles_are_what_the_hand_geometry_gives():
    from graspbench.planner.styles import derive_styles

    derived = {s.name: s.to_dict() for s in derive_styles("hdh")}
    stored = {s.name: s.to_dict() for s in load_styles("hdh")}
    assert derived.keys() == stored.keys()
    for name, rec in derived.items():
        assert rec["contacts"] == stored[name]["contacts"], name
        for key in ("max", "min", "des"):
            np.testing.assert_allclose(
                rec["grc"][key]["edges"], stored[name]["grc"][key]["edges"], atol=1e-4
            )
        got = np.array(list(rec["posture"].values()))
        want = np.array(list(stored[name]["posture"].values()))
        np.testing.assert_allclose(got, want, atol=1e-4)


def test_bodies_of_revolution_carry_their_axis_and_boxes_do_not():
    can = ocp_from_mesh(objects.load("can_350ml").mesh)
    assert can.axis_of_revolution is not None
    assert abs(can.axis_of_revolution[2]) == pytest.approx(1.0, abs=1e-9)
    box = ocp_from_mesh(objects.load("box").mesh)
    assert box.axis_of_revolution is None and box.turned_to([1.0, 0.0, 0.0]) is box
    # equal moments are not enough: a square prism's faces fix its box
    assert ocp_from_mesh(trimesh.creation.box([0.06, 0.06, 0.2])).axis_of_revolution is None
    cylinder = trimesh.creation.cylinder(radius=0.03, height=0.2, sections=32)
    assert ocp_from_mesh(cylinder).axis_of_revolution is not None


@pytest.mark.parametrize("yaw", [0.0, 0.3, 0.7854, 1.8907, -1.1223, 3.0])
def test_a_turned_can_gets_the_same_world_box_whatever_its_yaw(yaw):
    can = ocp_from_mesh(objects.load("can_350ml").mesh)
    pose = np.eye(4)
    c, s = np.cos(yaw), np.sin(yaw)
    pose[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
    pose[:3, 3] = [0.5, -0.2, 0.8]
    forward = pose[:3, :3].T @ np.array([1.0, 0.0, 0.0])
    world = can.turned_to(forward).transformed(pose)
    # every box axis is a world axis up to sign: side faces look along world +-x and +-y
    assert np.allclose(np.abs(world.rotation).max(axis=0), 1.0, atol=1e-9)
    np.testing.assert_allclose(world.edges, can.edges)
    np.testing.assert_allclose(world.center, pose[:3, :3] @ can.center + pose[:3, 3], atol=1e-12)
    np.testing.assert_allclose(world.axis_of_revolution, pose[:3, :3] @ can.axis_of_revolution)
    if yaw == 0.0:
        assert can.turned_to(forward) is can  # an unturned object keeps its box exactly


def test_the_turned_fridge_bottle_is_planned():
    from graspbench.planner.planner import plan

    # pose 1 of experiments/planner_methods.yaml: with the box turned with the bottle, every
    # palm candidate hit the shelf walls and the plan failed
    over = {"object": {"xy": [0.5734, -0.1166], "yaw": 1.8907}, "planner": {"seed": 1}}
    r = plan("experiments/scenarios/fridge_bottle.yaml", over, method="socp")
    assert r.success and r.fallback == "squat" and r.exact_force_closure


def test_pinch_mass_limit_is_the_weight_its_reference_contacts_hold():
    from graspbench.planner.styles import max_held_mass, pinch_contacts
    from graspbench.robots import load

    robot = load("hdh")
    pinches = [s for s in load_styles("hdh") if s.kind == "pinch4"]
    assert [s.size for s in pinches] == list(SIZES)
    for s in pinches:
        points, normals = pinch_contacts(robot, s.posture, s.fingers)
        # the thumb on one face, the fingers on the other, the diameter apart (within 6 mm),
        # and all at one depth below the palm (within 10 mm)
        assert np.mean(points[1:, 0]) - points[0, 0] == pytest.approx(s.diameter, abs=0.006)
        assert np.ptp(points[:, 2]) < 0.010, s.name
        held = max_held_mass(points, normals, s.grc_des.center, np.array([0.0, 0.0, 1.0]))
        assert s.mass_max == pytest.approx(np.floor(held * 100) / 100), s.name
        assert s.mass_min == 0.0 and 0.3 < s.mass_max < 0.51, s.name


def test_cross3_is_numpy_cross_to_the_bit():
    # the planner's faces, GRC frames and point-triangle distances take cross3 for np.cross
    from graspbench.planner.ocp import cross3

    rng = np.random.default_rng(7)
    a = rng.normal(size=(5000, 3)) * 10.0 ** rng.integers(-9, 4, (5000, 1))
    b = rng.normal(size=(5000, 3))
    b[:50] = 0.0  # signed zeros: -0.0 where numpy gives it
    b[50:100] = -a[50:100]
    for u, v in zip(a, b, strict=True):
        got, want = cross3(u, v), np.cross(u, v)
        assert got.tobytes() == want.tobytes()
    assert cross3([1, 0, 0], [0, 1, 0]).tolist() == [0.0, 0.0, 1.0]  # ints read as floats
