"""The seed's scenarios end to end: style, fallback, contacts on the surface, no collisions."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

import graspbench as gb
from graspbench.exceptions import ConfigError, MethodNotFound, OptionError
from graspbench.planner.algorithm import SHARP_EDGE
from graspbench.planner.planner import build_world, plan
from graspbench.planner.scenario import load_scenario, parse_set
from graspbench.robots import collision

#: the vase is our scene (the seed's Fig. 6 shows only its OCP; the seed never plans it). At
#: 0.6 kg only the envelope styles may hold it, and the seed's envelope contact links (thumb
#: distal, each finger's proximal and distal links at once) do not all reach its waist: the
#: palm must stay clear of the flares above and below, and from there a finger's distal link
#: meets the surface before its proximal link. After the seed's styles found no grasp at any
#: level, the planner's second round (selection.other_kinds) grasps its flared top with
#: envelope3 (thumb distal, index and middle proximal and distal: 42 mm of fingers' spread on a
#: top 50 mm tall, where envelope4's three fingers need 74 mm).
SCENARIOS = ["can_breast", "can_waist", "can_heavy", "fridge_bottle", "vase"]


def path(name: str) -> str:
    return f"experiments/scenarios/{name}.yaml"


@pytest.fixture(scope="module")
def results():
    names = ["can_breast", "can_waist", "can_heavy", "fridge_bottle", "vase"]
    return {name: plan(path(name)) for name in names}


@pytest.mark.parametrize("name", SCENARIOS)
def test_seed_scenario_style_and_fallback(results, name):
    r = results[name]
    expect = load_scenario(path(name))["expect"]
    assert r.success, r.message
    if "style" in expect:
        assert r.kind == expect["style"]
    if "fallback" in expect:
        assert r.fallback == expect["fallback"]
    if "regions" in expect:
        assert r.regions == expect["regions"]
    assert r.style.split("-")[1] in ("small", "mid", "large")


@pytest.mark.parametrize("name", SCENARIOS)
def test_contacts_on_the_surface_with_the_link_there(results, name):
    r = results[name]
    cfg = load_scenario(path(name))
    world = build_world(cfg)
    mesh = world["object"].mesh
    cs = r.contacts
    # positions are in the object frame and on its surface (within 1 um)
    _, dist, _ = trimesh.proximity.closest_point(mesh, cs.positions)
    assert np.max(dist) < 1e-6
    robot, threshold = world["robot"], cfg["planner"]["threshold"]
    inv = np.linalg.inv(r.object_pose)
    for c, n in zip(r.found, cs.normals, strict=True):
        # the link is within the contact threshold of the object and does not penetrate it
        d = min((collision.distance(g.obj, world["target"])
                 for g in collision.link_geometries(robot, r.q, [c.link])),
                key=lambda x: x.distance)  # fmt: skip
        assert 0.0 < d.distance < threshold, c.link
        np.testing.assert_allclose(d.point_b, c.point, atol=1e-9)
        # the normal is the physical one: the direction from the link's nearest point to the
        # object's (inside a face that is the face normal, to the precision of the gap)
        gap = (c.point - c.link_point) / np.linalg.norm(c.point - c.link_point)
        assert gap @ c.normal > np.cos(np.radians(0.5)), c.link
        np.testing.assert_allclose(inv[:3, :3] @ c.normal, n, atol=1e-9)
        if not c.edge:  # within a tessellation seam's angle of a face through the point
            tris = mesh.triangles
            p = inv[:3, :3] @ c.point + inv[:3, 3]
            plane = np.abs(np.einsum("fi,fi->f", mesh.face_normals, p - tris[:, 0]))
            assert np.max(-mesh.face_normals[plane < 1e-7] @ n) > np.cos(SHARP_EDGE)
    assert len(r.found) == cs.m == len({(c.finger, c.link) for c in r.found})
    assert r.edge_contacts == sum(c.edge for c in r.found)


@pytest.mark.parametrize("name", SCENARIOS)
def test_contacts_on_the_seed_links(results, name):
    r = results[name]
    if r.kind == "envelope4":  # seed sec. 4.1: thumb distal, the fingers' 2nd and 4th links
        assert r.contacts_on == ["thumb_distal", "index_proximal", "index_distal",
                                 "middle_proximal", "middle_distal", "third_proximal",
                                 "third_distal"]  # fmt: skip
    elif r.kind == "envelope3":  # the same links on the index and middle fingers only
        assert r.contacts_on == ["thumb_distal", "index_proximal", "index_distal",
                                 "middle_proximal", "middle_distal"]  # fmt: skip
    else:
        assert r.contacts_on and all(lk.endswith("_distal") for lk in r.contacts_on)


@pytest.mark.parametrize("name", SCENARIOS)
def test_no_penetration_and_the_clearance_is_recorded(results, name):
    from graspbench.planner.algorithm import _self_collision, hand_pairs

    r = results[name]
    world = build_world(load_scenario(path(name)))
    robot, env = world["robot"], world["env_objects"]
    touching = [
        (g.link, e.name)
        for g in collision.link_geometries(robot, r.q)
        for e in env
        if collision.collide(g.obj, e)
    ]
    assert touching == []
    hand = [robot.palm_link] + [lk for v in robot.links.values() for lk in v]
    others = [lk for lk in hand if lk not in r.contacts_on]
    inside = [g.link for g in collision.link_geometries(robot, r.q, others)
              if collision.collide(g.obj, world["target"])]  # fmt: skip
    assert inside == []
    assert _self_collision(robot, r.q) is None
    # the clearance: the smallest non-contact-link/object, link/environment, link/link distance
    near = [collision.distance(g.obj, world["target"]).distance
            for g in collision.link_geometries(robot, r.q, others)]  # fmt: skip
    near += [d.distance for d in collision.environment_distances(robot, r.q, env).values()]
    near += [d.distance for d in collision.self_distances(robot, r.q, hand_pairs(robot)).values()]
    assert r.clearance == pytest.approx(min(near), abs=1e-12) and r.clearance > 0


@pytest.mark.parametrize("name", SCENARIOS)
def test_returned_grasp_passes_its_check(results, name):
    r = results[name]
    cfg = load_scenario(path(name))
    q = gb.evaluate(r.contacts, method=r.method, **cfg["options"].get(r.method, {}))
    assert q.force_closure and q.margin == pytest.approx(r.margin)
    exact = gb.evaluate(r.contacts, method="socp")
    # the exact re-check ran for a non-socp check and its margin is recorded
    assert r.method != "socp" and r.exact_margin == pytest.approx(exact.margin, abs=1e-9)
    assert r.exact_force_closure == exact.force_closure
    if cfg["planner"]["accept"] == "exact":
        assert r.exact_force_closure and r.accept == "exact"
    assert r.timings["force_closure_s"] > 0 and r.timings["total_s"] > r.timings["force_closure_s"]


@pytest.mark.parametrize("name", ["can_breast", "can_waist"])
def test_exact_check_in_the_planner_gives_an_exact_grasp(name):
    r = plan(path(name), method="socp")
    assert r.success and r.method == "socp"
    assert r.force_closure and r.exact_force_closure
    assert gb.evaluate(r.contacts, method="socp").margin > 0


def test_the_vase_splits_into_the_seeds_three_regions():
    # the seed's Fig. 6: belly, waist and flared top, each its own box; the faces between
    # regions and the face on the table are not offered to the palm
    from graspbench.planner.planner import object_boxes

    cfg = load_scenario(path("vase"))
    boxes, world_boxes = object_boxes(cfg, build_world(cfg))
    assert [b.region for b in boxes] == [0, 1, 2]
    widths = [float(b.edges[:2].max()) for b in boxes]
    assert widths[1] < widths[2] < widths[0]  # the waist is the narrowest, the belly the widest
    free = [sum(f for f in b.free) for b in world_boxes]
    assert free == [4, 4, 5]  # belly: not its top or bottom; waist: not top/bottom; top: not below


def test_json_holds_the_required_keys(results, tmp_path):
    out = results["can_breast"].write_json(tmp_path / "r.json")
    doc = json.loads(out.read_text())
    for key in ("success", "style", "fallback", "contacts", "method", "force_closure",
                "exact_force_closure", "exact_margin", "timings", "contacts_on", "edge_contacts",
                "clearance", "accept"):  # fmt: skip
        assert key in doc
    assert {"positions", "normals", "friction"} <= set(doc["contacts"])
    assert {"total_s", "force_closure_s"} <= set(doc["timings"])
    assert np.asarray(doc["contacts"]["positions"]).shape == (len(doc["contacts"]["links"]), 3)


def test_unreachable_object_gives_a_clear_failure():
    # no wall-clock limit of its own: on a loaded machine one would end the plan first and turn
    # the measured reason into "gave up after planner.max_time"
    r = plan(path("can_breast"), ["object.xy=[2.5, 0.0]"])
    assert not r.success and r.style is None and r.contacts is None and r.attempts == 0
    assert r.message.startswith("no grasp found: 0 palm candidates")
    assert "out of reach from where it stands" in r.message


def test_set_overrides_and_bad_keys():
    cfg = load_scenario(path("can_waist"), ["planner.seed=7", "method=socp"])
    assert cfg["planner"]["seed"] == 7 and cfg["method"] == "socp"
    assert parse_set(["a.b=[1, 2]"]) == {"a": {"b": [1, 2]}}
    with pytest.raises(ConfigError, match="planner.sede"):
        load_scenario(path("can_waist"), ["planner.sede=1"])
    with pytest.raises(ConfigError, match="does not exist"):
        load_scenario("nope.yaml")
    with pytest.raises(ConfigError, match="key=value"):
        parse_set(["novalue"])
    with pytest.raises(MethodNotFound):
        plan(path("can_waist"), method="no_such_check")
    with pytest.raises(OptionError):
        plan(path("can_waist"), ["options.socp={bogus: 1}"], method="socp")


@pytest.mark.parametrize(
    ("override", "needle"),
    [
        ("planner.seed=abc", r"planner.seed must be an integer >= 0, got 'abc'"),
        ("planner.seed=-1", r"planner.seed must be an integer >= 0"),
        ("planner.refine=maybe", r"planner.refine must be true or false"),
        ("contact.friction=-0.1", r"contact.friction must be a number >= 0"),
        ("contact.fmax=0", r"contact.fmax must be a number > 0"),
        ("object.mass=0", r"object.mass must be a mass > 0"),
        ("object.xy=[0.4]", r"object.xy must be 2 numbers"),
        ("planner.palm_offset=[0.01, -1, 0]", r"planner.palm_offset must be 3 numbers >= 0"),
        ("environment.height=tall", r"environment.height must be a number > 0"),
        ("planner.fallbacks=[arm, jump]", r"planner.fallbacks must be a non-empty list"),
        ("planner.fallbacks=[]", r"planner.fallbacks must be a non-empty list"),
        ("planner.attempts=true", r"planner.attempts must be an integer >= 1"),
    ],
)
def test_bad_scenario_values_name_the_key_and_the_value(override, needle):
    with pytest.raises(ConfigError, match=needle):
        load_scenario(path("can_waist"), [override])


def test_another_seed_gives_another_grasp():
    a, b = (plan(path("can_waist"), [f"planner.seed={s}"]) for s in (0, 1))
    assert a.success and b.success
    assert a.contacts.m != b.contacts.m or not np.allclose(
        a.contacts.positions, b.contacts.positions, atol=1e-3
    )


def test_a_seed_gives_the_same_plan_whatever_the_time_limit(results):
    # attempts are the budget and the wall-clock limit only a safety stop: with a limit 5x
    # smaller (300 -> 60 s, still far above the plan's time) the squatting whole-body plan is
    # the same, to the bit (no cache left by the earlier plans of this process changes it)
    ref = results["can_heavy"]
    r = plan(path("can_heavy"), ["planner.max_time=60"])
    assert ref.success and ref.fallback == "squat" and r.attempts == ref.attempts
    np.testing.assert_array_equal(r.q, ref.q)
    np.testing.assert_array_equal(r.contacts.positions, ref.contacts.positions)


def test_floating_hand_is_reproducible():
    over = ["robot=floating_hdh", "environment.height=0.72"]
    a, b = plan(path("can_waist"), over), plan(path("can_waist"), over)
    assert a.success and a.fallback == "arm"
    np.testing.assert_array_equal(a.contacts.positions, b.contacts.positions)


def test_heavy_scenarios_select_envelope_styles_only():
    from graspbench.planner.planner import object_boxes
    from graspbench.planner.selection import select_styles
    from graspbench.planner.styles import load_styles

    for name in ("can_heavy", "fridge_bottle"):
        cfg = load_scenario(path(name))
        world = build_world(cfg)
        boxes, world_boxes = object_boxes(cfg, world)
        matches = select_styles(load_styles("hdh"), boxes, world["mass"])
        assert matches and {m.style.kind for m in matches} == {"envelope4"}
        # the face on the shelf or table is never offered
        assert all(not b.free[1] or b.region > 0 for b in world_boxes)


def test_soft_finger_contacts_from_the_scenario():
    r = plan(path("can_waist"), ["contact.model=soft", "contact.torsional_friction=0.005"],
             method="socp")  # fmt: skip
    assert r.success and r.contacts.model == "soft"
    np.testing.assert_allclose(r.contacts.torsional_friction, 0.005)
    assert gb.evaluate(r.contacts, method="socp").force_closure


def test_a_style_of_another_kind_only_after_the_seeds_styles_found_none(results):
    # the vase: every candidate of the seed's styles at every level failed first (their
    # attempts counted), then envelope3 planned; the seed scenes plan in the first round
    r = results["vase"]
    seed_candidates = [c for c in r.candidates if "envelope3" not in c]
    assert r.kind == "envelope3" and r.candidates[: len(seed_candidates)] == seed_candidates
    assert {c.split(":")[0] for c in seed_candidates} == {"arm", "waist", "squat"}
    tried = int(r.message.split("found none (")[1].split(" attempts")[0])
    assert r.message.startswith("grasp found with a style beyond the seed's nine (envelope3-")
    assert 0 < tried < r.attempts
    for name in ("can_breast", "can_waist", "can_heavy", "fridge_bottle"):
        assert results[name].message == "grasp found"
        assert all("envelope3" not in c for c in results[name].candidates)
