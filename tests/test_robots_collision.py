from __future__ import annotations

import numpy as np
import pytest
import trimesh

import graspbench as gb
import graspbench.objects as objects
import graspbench.robots as robots
from graspbench.robots import collision as col


def _pose(t=(0, 0, 0), axis=(1, 0, 0), angle=0.0):
    m = trimesh.transformations.rotation_matrix(angle, axis)
    m[:3, 3] = t
    return m


@pytest.mark.parametrize(
    "center,expected",
    [((0.05, 0.0, 0.03), 0.02), ((0.0, 0.03, 0.09), 0.02), ((0.0, -0.1, 0.0), 0.07)],
)
def test_sphere_capsule_distance_is_analytic(center, expected):
    cap = col.capsule(0.02, 0.1)  # segment z in [-0.05, 0.05]
    ball = col.sphere(0.01, _pose(center))
    res = col.distance(ball, cap)
    assert res.distance == pytest.approx(expected, abs=1e-5)  # fcl's GJK tolerance
    assert np.linalg.norm(res.point_a - res.point_b) == pytest.approx(res.distance, abs=1e-9)
    seg = np.clip(center[2], -0.05, 0.05)
    radial = np.asarray(center) - [0, 0, seg]
    # fcl's GJK places curved primitives' nearest points to ~1e-5 m: normals to ~1e-3 rad
    np.testing.assert_allclose(res.normal_b, radial / np.linalg.norm(radial), atol=3e-3)
    # the same sphere as a tessellated mesh: within the tessellation error
    mesh_ball = col.from_mesh(trimesh.creation.icosphere(4, 0.01), _pose(center))
    assert col.distance(mesh_ball, cap).distance == pytest.approx(expected, abs=5e-4)


@pytest.mark.parametrize("angle,height", [(0.0, 0.2), (0.4, 0.25), (1.1, 0.3)])
def test_box_plane_distance_is_analytic(angle, height):
    plane = col.box([10.0, 10.0, 0.02], _pose((0, 0, -0.01)), name="floor")  # top face z = 0
    pose = _pose((0.1, -0.2, height), (1, 0, 0), angle)
    block = col.box([0.1, 0.2, 0.3], pose)
    corners = trimesh.transform_points(
        trimesh.bounds.corners([[-0.05, -0.1, -0.15], [0.05, 0.1, 0.15]]), pose
    )
    expected = corners[:, 2].min()
    res = col.distance(block, plane)
    assert res.distance == pytest.approx(expected, abs=1e-9)
    np.testing.assert_allclose(res.normal_b, [0, 0, 1], atol=1e-9)
    assert res.point_b[2] == pytest.approx(0.0, abs=1e-9)
    mesh_plane = col.from_mesh(trimesh.creation.box([10.0, 10.0, 0.02]), _pose((0, 0, -0.01)))
    res_mesh = col.distance(block, mesh_plane)
    assert res_mesh.distance == pytest.approx(expected, abs=1e-9)
    np.testing.assert_allclose(res_mesh.normal_b, [0, 0, 1], atol=1e-9)  # face normal
    assert res_mesh.triangle_b >= 0


def test_normals_on_a_cylinder_mesh_match_the_analytic_normal():
    can = objects.load("can_350ml")
    r, h = can.dims["radius"], can.dims["height"]
    target = col.from_object(can)
    rng = np.random.default_rng(4)
    sides = 48  # facets of the built-in cylinder: a face normal is within pi/48 of radial
    for phi, z in zip(rng.uniform(0, 2 * np.pi, 20), rng.uniform(-0.4 * h, 0.4 * h, 20),
                      strict=True):  # fmt: skip
        radial = np.array([np.cos(phi), np.sin(phi), 0.0])
        probe = col.sphere(0.005, _pose(radial * (r + 0.02) + [0, 0, z]))
        res = col.distance(probe, target)
        assert res.triangle_b >= 0
        angle = np.arccos(np.clip(res.normal_b @ radial, -1, 1))
        assert angle <= np.pi / sides + 1e-6
        facet = (2 * r + 0.02) * (1 - np.cos(np.pi / sides))  # flat facets inside the circle
        assert res.distance == pytest.approx(0.015, abs=facet + 1e-5)
    top = col.distance(col.sphere(0.005, _pose((0.01, 0.0, h / 2 + 0.03))), target)
    np.testing.assert_allclose(top.normal_b, [0, 0, 1], atol=1e-9)
    assert top.distance == pytest.approx(0.025, abs=1e-9)
    # exact primitive cylinder: the normal is radial at any angle
    exact = col.cylinder(r, h)
    phi = 0.3
    radial = np.array([np.cos(phi), np.sin(phi), 0.0])
    res = col.distance(col.sphere(0.005, _pose(radial * (r + 0.02))), exact)
    np.testing.assert_allclose(res.normal_b, radial, atol=3e-3)


def test_penetration_gives_negative_distance():
    ball = col.sphere(0.1, _pose((0, 0, 0.55)))
    block = col.box([1.0, 1.0, 1.0])
    res = col.distance(ball, block)
    assert res.distance == pytest.approx(-0.05, abs=1e-6) and res.in_collision
    np.testing.assert_allclose(res.normal_b, [0, 0, 1], atol=1e-6)
    mesh_ball = col.from_mesh(trimesh.creation.icosphere(3, 0.1), _pose((0, 0, 0.55)))
    mesh_block = col.from_mesh(trimesh.creation.box([1.0, 1.0, 1.0]))
    res = col.distance(mesh_ball, mesh_block)
    assert res.distance == pytest.approx(-0.05, abs=2e-3)
    np.testing.assert_allclose(res.normal_b, [0, 0, 1], atol=1e-6)
    assert col.collide(mesh_ball, mesh_block)
    assert not col.collide(col.sphere(0.1, _pose((0, 0, 0.7))), block)


def test_link_object_distances_are_consistent():
    r = robots.load("hdh")
    can = objects.load("can_200ml")
    obj = col.from_object(can, _pose((0.16, 0.0, 0.06)))
    dist = col.link_distances(r, r.q0, obj)
    assert set(dist) == {r.palm_link} | {lk for v in r.links.values() for lk in v}
    for res in dist.values():
        assert res.distance > 0
        gap = res.point_a - res.point_b
        assert np.linalg.norm(gap) == pytest.approx(res.distance, abs=1e-9)
        assert res.normal_b @ gap > 0  # out of the object, towards the link
    # palm front face x = 0.110, can rim x = 0.16 - 0.0265 at z = 0.013 (< the palm's 0.015)
    assert dist["hdh_base"].distance == pytest.approx(0.16 - 0.0265 - 0.110, abs=1e-7)
    one = col.link_object_distance(r, r.q0, "index_distal", obj)
    assert one.distance == pytest.approx(dist["index_distal"].distance)
    with pytest.raises(gb.ModelError, match="links without collision geometry"):
        col.link_distances(r, r.q0, obj, ["index_tip"])


def test_environment_and_self_distances():
    r = robots.load("talos_hdh")
    env = col.from_environment(objects.table(height=0.72, distance=0.3))
    dist = col.environment_distances(r, r.q0, env)
    assert min(d.distance for d in dist.values()) > 0.0  # standing clear of the table
    hand = robots.load("hdh")
    d0, _ = col.min_self_distance(hand, hand.q0)
    assert d0 > 0
    q = hand.q0.copy()
    q[hand.q_index("index_abd")] = 0.35  # index and middle fingers pressed together
    q[hand.q_index("middle_abd")] = -0.35
    d1, pair = col.min_self_distance(hand, q)
    assert d1 < 0 and set(pair) <= {lk for f in ("index", "middle") for lk in hand.links[f]}


def test_bad_collision_input():
    with pytest.raises(gb.ModelError, match="radius must be > 0"):
        col.sphere(-1.0)
    with pytest.raises(gb.ModelError, match=r"\(4, 4\)"):
        col.box([1, 1, 1], np.eye(3))
    with pytest.raises(gb.ModelError, match="non-empty"):
        col.from_mesh(trimesh.Trimesh())


def test_collision_geometries_follow_the_links():
    r = robots.load("hdh")
    q = r.q0.copy()
    q[r.q_index("index_mcp")] = 1.0
    geoms = {g.link: g for g in r.collision_geometries(q)}
    np.testing.assert_allclose(geoms["index_distal"].pose, r.frame_pose(q, "index_distal"))
    assert geoms["index_distal"].obj.world_mesh().bounds.shape == (2, 3)


def test_a_link_wholly_inside_an_object_is_in_collision():
    # fcl measures mesh-mesh distance between surfaces: containment must still read negative
    inner = col.from_mesh(trimesh.creation.icosphere(2, 0.01), _pose((0.01, 0.0, 0.0)))
    outer = col.from_mesh(trimesh.creation.box([0.1, 0.1, 0.1]))
    for a, b in ((inner, outer), (outer, inner)):
        res = col.distance(a, b)
        assert res.in_collision
        # deepest vertex of the sphere inside the box: 0.05 - 0.01 - (0.01 - 0.01 / sqrt 3)
        assert -0.06 <= res.distance <= -0.03
    vase = objects.load("vase")
    res = col.distance(inner, col.from_object(vase))  # non-convex object: trimesh fallback
    assert res.distance < -0.02


def test_convex_penetration_depth_is_exact_for_a_vertex():
    block = col.from_mesh(trimesh.creation.box([0.1, 0.1, 0.1]))
    tip = col.from_mesh(trimesh.creation.box([0.02, 0.02, 0.02]), _pose((0.0, 0.0, 0.057)))
    res = col.distance(tip, block)
    assert res.distance == pytest.approx(-(0.05 - 0.047), abs=1e-9)
    np.testing.assert_allclose(res.normal_b, [0, 0, 1], atol=1e-9)


def test_nearest_measures_only_the_pairs_that_can_be_nearest():
    rng = np.random.default_rng(4)
    balls = [col.from_mesh(trimesh.creation.icosphere(2, 0.01), _pose(rng.uniform(-0.3, 0.3, 3)))
             for _ in range(12)]  # fmt: skip
    walls = [col.box([0.02, 0.4, 0.4], _pose((x, 0.0, 0.0))) for x in (-0.5, 0.5)]
    pairs = [(b, w) for b in balls for w in walls]
    brute = [col.distance(a, b).distance for a, b in pairs]
    i, best = col.nearest(pairs)
    assert best is not None and best.distance == min(brute) and brute[i] == min(brute)
    assert col.nearest([]) == (-1, None)
    # the box gap is a lower bound of every distance, exact for two boxes side by side
    for a, b in pairs:
        gap = col.box_gap(a.world_bounds(), b.world_bounds())
        assert gap <= col.distance(a, b).distance + 1e-9
    side = col.box([0.02, 0.4, 0.4], _pose((0.1, 0.0, 0.0)))
    assert col.box_gap(walls[1].world_bounds(), side.world_bounds()) == pytest.approx(0.38)


def test_min_self_distance_is_the_smallest_of_all_self_distances():
    hand = robots.load("hdh")
    rng = np.random.default_rng(2)
    for _ in range(3):
        q = hand.random_configuration(rng)
        every = col.self_distances(hand, q)
        pair = min(every, key=lambda p: every[p].distance)
        assert col.min_self_distance(hand, q) == (every[pair].distance, pair)


def test_world_bounds_contain_the_true_primitive_and_collide_agrees_with_fcl():
    import fcl

    rng = np.random.default_rng(5)
    shapes = [col.sphere(0.05), col.capsule(0.03, 0.2), col.cylinder(0.04, 0.1),
              col.box([0.1, 0.2, 0.05])]  # fmt: skip
    for _ in range(20):
        for s in shapes:
            s.set_pose(_pose(rng.uniform(-0.1, 0.1, 3), rng.normal(size=3), rng.uniform(0, 3)))
        for a in shapes:
            lo, hi = a.world_bounds()
            # the primitive's extreme along each world axis, measured from a point 1 km away
            # on that axis (1e-5 m short at most: 0.1 m off the axis), lies within its bounds
            probe = fcl.CollisionObject(fcl.Sphere(1e-6), fcl.Transform())
            for k in range(3):
                for sign, bound in ((1.0, hi[k]), (-1.0, lo[k])):
                    far = np.zeros(3)
                    far[k] = sign * 1e3
                    probe.setTransform(fcl.Transform(far))
                    d = fcl.distance(a.fcl_object, probe, fcl.DistanceRequest(True))
                    extreme = sign * (1e3 - d)
                    assert sign * extreme <= sign * bound + 1e-5
            for b in shapes:
                if a is not b:
                    slow = fcl.collide(a.fcl_object, b.fcl_object, fcl.CollisionRequest())
                    assert col.collide(a, b) == (slow > 0)


@pytest.mark.parametrize("shape", ["sphere", "box", "can"])
def test_convex_pairs_measured_by_gjk_equal_the_triangle_bvh(shape, monkeypatch):
    """GJK on the polytopes (CONVEX_GJK) gives the BVH's distance, points and normal.

    Finger links against convex objects at random poses 2-30 mm apart: the distance to 1e-9 m
    everywhere; where the BVH's nearest points are unique (not two parallel faces), the same
    points to 1e-9 m and the same normal. Penetrating poses give the same (vertex) depth.
    """
    robot = robots.load("hdh")
    mesh = {
        "sphere": trimesh.creation.icosphere(subdivisions=3, radius=0.03),
        "box": trimesh.creation.box([0.05, 0.04, 0.07]),
        "can": objects.load("can_200ml").mesh,
    }[shape]
    rng = np.random.default_rng(3)
    target = col.from_mesh(mesh, np.eye(4), name="object")
    assert target.convex
    links = [g for g in col.link_geometries(robot, robot.q0) if g.link.endswith("distal")]
    same_points = apart = inside = 0
    for k in range(60):
        g = links[k % len(links)]
        assert g.obj.convex
        pose = np.eye(4)
        pose[:3, :3] = trimesh.transformations.random_rotation_matrix(rng.random(3))[:3, :3]
        centre = g.obj.world_bounds().mean(axis=0)
        pose[:3, 3] = centre + rng.normal(size=3) * 0.06
        target.set_pose(pose)
        monkeypatch.setattr(col, "CONVEX_GJK", False)
        bvh = col.distance(g.obj, target)
        monkeypatch.setattr(col, "CONVEX_GJK", True)
        gjk = col.distance(g.obj, target)
        assert gjk.distance == pytest.approx(bvh.distance, abs=1e-9)
        if bvh.distance <= 0.0:
            inside += 1
            continue
        apart += 1
        assert col.collide(g.obj, target) is False
        if np.linalg.norm(gjk.point_b - bvh.point_b) < 1e-9:
            same_points += 1
            np.testing.assert_allclose(gjk.normal_b, bvh.normal_b, atol=1e-9)
    assert apart >= 20 and same_points >= 0.8 * apart


def _brute_signed(mesh, points):
    """Signed distances (> 0 inside) by every triangle's nearest point and trimesh's ray test."""
    tris = mesh.triangles
    d = np.array(
        [
            np.linalg.norm(
                trimesh.triangles.closest_point(tris, np.repeat(p[None], len(tris), 0)) - p, axis=1
            ).min()
            for p in points
        ]
    )
    return np.where(mesh.contains(points), d, -d)


def test_penetration_depth_in_a_non_convex_mesh_is_the_deepest_vertex_exactly():
    from graspbench.methods._jit_mesh import deepest_inside

    ring = trimesh.creation.annulus(r_min=0.03, r_max=0.05, height=0.04)  # a hole: not convex
    assert ring.is_watertight and not ring.is_convex
    verts, faces = np.asarray(ring.vertices, float), np.asarray(ring.faces, np.int64)
    # the centre of the hole lies outside the solid, as far as the inner wall's facets
    n_sides = len(faces) // 8  # annulus: 8 triangles per section
    depth, _, _ = deepest_inside(np.zeros((1, 3)), verts, faces)
    assert depth == pytest.approx(-0.03 * np.cos(np.pi / n_sides), abs=1e-12)
    # mid-wall, mid-height: 1 cm from the inner and outer walls' facets at most, 2 cm from the caps
    depth, _, _ = deepest_inside(np.array([[0.04, 0.0, 0.0]]), verts, faces)
    assert 0.0 < depth <= 0.01 + 1e-12
    rng = np.random.default_rng(0)
    for _ in range(20):
        pts = rng.uniform(-0.055, 0.055, (30, 3))
        expected = _brute_signed(ring, pts)
        depth, k, tri = deepest_inside(pts, verts, faces)
        assert depth == pytest.approx(expected.max(), abs=1e-12)
        assert k == int(np.argmax(expected))
    # a link-sized cube half in the ring's wall: its deepest vertex's depth, and the sign
    cube = col.box([0.01, 0.01, 0.01], _pose((0.04, 0.0, 0.02)))
    res = col.distance(cube, col.from_mesh(ring, name="ring"))
    corners = np.asarray(cube.vertices) + [0.04, 0.0, 0.02]
    assert res.distance == pytest.approx(-max(_brute_signed(ring, corners).max(), 0.0), abs=1e-9)
