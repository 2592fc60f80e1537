"""The seed's scenarios end to end: style, fallback, contacts on the surface, no collisions."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh

import graspbench as gb
from graspbench.exceptions import ConfigError, MethodNotFound, OptionError
from graspbench.planner.planner import build_world, plan
from graspbench.planner.scenario import load_scenario, parse_set
from graspbench.robots import collision

SCENARIOS = ["can_breast", "can_waist", "can_heavy", "fridge_bottle", "vase"]


def path(name: str) -> str:
    return f"experiments/scenarios/{name}.yaml"


@pytest.fixture(scope="module")
def results():
    return {name: plan(path(name)) for name in SCENARIOS}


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
    world = build_world(load_scenario(path(name)))
    mesh = world["object"].mesh
    cs = r.contacts
    # positions are in the object frame and on its surface (within 2 mm)
    _, dist, _ = trimesh.proximity.closest_point(mesh, cs.positions)
    assert np.max(dist) < 2e-3
    # each normal is minus the outward normal of a face through its point (at an edge or a
    # rim, of one of the faces that meet there)
    tris = mesh.triangles
    for p, n in zip(cs.positions, cs.normals, strict=True):
        plane = np.abs(np.einsum("fi,fi->f", mesh.face_normals, p - tris[:, 0]))
        near = (plane < 1e-4) & np.all(tris.min(axis=1) - 1e-4 <= p, axis=1)
        near &= np.all(p <= tris.max(axis=1) + 1e-4, axis=1)
        assert near.any() and np.max(-mesh.face_normals[near] @ n) > 0.99
    # the contact link is at that point (within 2 mm)
    robot = world["robot"]
    for c in r.found:
        geoms = collision.link_geometries(robot, r.q, [c.link])
        near = min(
            float(trimesh.proximity.closest_point(g.obj.world_mesh(), c.point[None])[1][0])
            for g in geoms
        )
        assert near < 2e-3, c.link
    assert len(r.found) == cs.m == len({(c.finger, c.link) for c in r.found})


@pytest.mark.parametrize("name", SCENARIOS)
def test_no_robot_environment_collision(results, name):
    r = results[name]
    world = build_world(load_scenario(path(name)))
    env = world["env_objects"]
    touching = [
        (g.link, e.name)
        for g in collision.link_geometries(world["robot"], r.q)
        for e in env
        if collision.collide(g.obj, e)
    ]
    assert touching == []


@pytest.mark.parametrize("name", SCENARIOS)
def test_returned_grasp_passes_its_check(results, name):
    r = results[name]
    cfg = load_scenario(path(name))
    q = gb.evaluate(r.contacts, method=r.method, **cfg["options"].get(r.method, {}))
    assert q.force_closure and q.margin == pytest.approx(r.margin)
    assert r.exact_force_closure == gb.evaluate(r.contacts, method="socp").force_closure
    assert r.timings["force_closure_s"] > 0 and r.timings["total_s"] > r.timings["force_closure_s"]


@pytest.mark.parametrize("name", ["can_breast", "can_waist"])
def test_exact_check_in_the_planner_gives_an_exact_grasp(name):
    r = plan(path(name), method="socp")
    assert r.success and r.method == "socp"
    assert r.force_closure and r.exact_force_closure
    assert gb.evaluate(r.contacts, method="socp").margin > 0


def test_json_holds_the_required_keys(results, tmp_path):
    out = results["can_breast"].write_json(tmp_path / "r.json")
    doc = json.loads(out.read_text())
    for key in ("success", "style", "fallback", "contacts", "method", "force_closure",
                "exact_force_closure", "timings"):  # fmt: skip
        assert key in doc
    assert {"positions", "normals", "friction"} <= set(doc["contacts"])
    assert {"total_s", "force_closure_s"} <= set(doc["timings"])
    assert np.asarray(doc["contacts"]["positions"]).shape == (len(doc["contacts"]["links"]), 3)


def test_unreachable_object_gives_a_clear_failure():
    r = plan(path("can_breast"), ["object.xy=[2.5, 0.0]", "planner.max_time=5"])
    assert not r.success and r.style is None and r.contacts is None
    assert "no grasp" in r.message
    assert r.timings["total_s"] < 10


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
    with pytest.raises(OptionError, match="point contacts only"):
        plan(path("can_waist"), ["contact.model=soft", "contact.torsional_friction=0.005"])
