"""The closing scans' skip-ahead returns what the plain scan returns, to the bit.

A probe at a step proves the outcome of the steps after it while every watched link (the contact
link, the guard links, the links that the next contact's joint carries) moves less than its
distance to the object (less the contact threshold) by the bound of
``collision.motion_bound``. The plain scan (``algorithm.SKIP_AHEAD = False``) probes every step.
Seeded closings of the floating hand (a ball, a box and the 200 ml can, at random poses by a
fingertip or on its closing path) end in every way a closing ends: a contact (also by bisection,
also after the next contact's joint made room, also by the envelope's hook), a guard link
hitting the object, the joint limit, no room, a finger that touches when fully open. A bound
without the coupled joint's motion, or a proof without the guard links, would change what the
scan returns.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import trimesh

import graspbench.objects as objects
from graspbench.planner import algorithm
from graspbench.planner.scenario import load_scenario
from graspbench.planner.styles import load_styles
from graspbench.robots import collision, load


@pytest.fixture(scope="module")
def hand():
    robot = load("floating_hdh")
    shapes = [
        trimesh.creation.icosphere(subdivisions=2, radius=0.02),
        trimesh.creation.box([0.04, 0.03, 0.05]),
        objects.load("can_200ml").mesh,
    ]
    cfg = load_scenario({"object": {"name": "can_200ml"}})
    # the twelve styles the SEEDS below were drawn among (a later kind would shift the draws)
    kinds = ("fingertip3", "fingertip4", "envelope4", "envelope3")
    return robot, [s for s in load_styles("hdh") if s.kind in kinds], shapes, cfg


def _closing(hand: Any, seed: int) -> tuple[Any, Any, tuple[Any, ...], Any]:
    """A seeded closing as Algorithm 1's finger loop makes it: (scan, scene, its arguments)."""
    robot, styles, shapes, cfg = hand
    rng = np.random.default_rng(seed)
    style = styles[rng.integers(len(styles))]
    q = robot.q0.copy()
    q[robot.q_indices(list(style.posture))] = list(style.posture.values())
    q = robot.apply_couplings(q)
    finger = style.fingers[rng.integers(len(style.fingers))]
    mine = [c for c in style.contacts if c.finger == finger]
    tip = robot.frame_pose(q, robot.tips[finger])[:3, 3]
    shape = shapes[rng.integers(len(shapes))]
    pose = trimesh.transformations.random_rotation_matrix(rng.random(3))
    c = mine[0]
    closed = q.copy()
    closed[robot.q_index(c.joint)] += c.direction * rng.uniform(0.1, 0.5)
    ahead = robot.frame_pose(robot.apply_couplings(closed), robot.tips[finger])[:3, 3]
    pose[:3, 3] = (tip if seed % 2 else ahead) + rng.uniform(-0.02, 0.02, 3)
    target = collision.from_mesh(shape, pose, name="object")
    scene = algorithm.Scene(robot, target, pose, [], cfg, np.random.default_rng(0))
    later = mine[1] if len(mine) > 1 else None
    skip = {c.link, later.link if later else ""}
    guard = [lk for lk in robot.links[finger] if lk not in skip]
    open_by = float(rng.choice([0.1, 0.35]))
    if later is None and style.kind.startswith("envelope"):
        return algorithm._hook, scene, (q, c, guard, open_by), c
    return algorithm._close_contact, scene, (q, c, guard, later, open_by), c


def _run(monkeypatch, scan, scene, args, skip: bool) -> tuple[Any, dict[str, int], list[float]]:
    """The scan's answer (q's bytes and the whole distance result), its counters, and the
    joint values it probed."""
    monkeypatch.setattr(algorithm, "SKIP_AHEAD", skip)
    probe = algorithm._probe_links
    c = args[1]
    i = scene.robot.q_index(c.joint)
    probed: list[float] = []

    def recording(scene_, q, *rest):
        probed.append(float(q[i]))
        return probe(scene_, q, *rest)

    monkeypatch.setattr(algorithm, "_probe_links", recording)
    scene.counts = {}
    out = scan(scene, *args)
    monkeypatch.setattr(algorithm, "_probe_links", probe)
    if out is None:
        return None, dict(scene.counts), probed
    q, d = out
    d = d[0] if isinstance(d, tuple) else d
    key = (q.tobytes(), d.distance, d.point_a.tobytes(), d.point_b.tobytes(),
           d.normal_b.tobytes(), d.triangle_b)  # fmt: skip
    return key, dict(scene.counts), probed


def _outcome(scan, args, plain) -> str:
    """How the plain scan ended."""
    key, counts, probed = plain
    ends = sorted(k for k in counts if k not in ("closing_steps", "closing_hook"))
    if scan is algorithm._hook:
        return "hook " + ("contact" if key is not None else ",".join(ends) or "none")
    if key is None:
        (end,) = ends
        return end
    value = probed[-1]
    # found by the bisection: the value is the midpoint of two values probed before it
    if any(value == 0.5 * (a + b) for a in probed[:-1] for b in probed[:-1]):
        return "contact by bisection"
    return "contact"


#: seeds of :func:`_closing` chosen to end in each way (the scans' outcomes are asserted)
SEEDS = [6, 14, 21, 7, 67, 106, 13, 16, 74, 214, 0, 4, 65, 98, 1, 9, 2, 25, 3, 20, 32, 75, 147, 294,
         934]  # fmt: skip


def test_the_skip_ahead_returns_what_the_plain_scan_returns(hand, monkeypatch):
    outcomes = set()
    probes = {False: 0, True: 0}
    # steps where every link but some guards was proven: only those guards are tested
    guard_tests = {"clear": 0, "blocked": 0}
    blocked = algorithm._guard_blocked

    def counting(*args, **kwargs):
        out = blocked(*args, **kwargs)
        guard_tests["blocked" if out else "clear"] += 1
        return out

    monkeypatch.setattr(algorithm, "_guard_blocked", counting)
    for seed in SEEDS:
        scan, scene, args, c = _closing(hand, seed)
        plain = _run(monkeypatch, scan, scene, args, skip=False)
        fast = _run(monkeypatch, scan, scene, args, skip=True)
        assert fast[:2] == plain[:2], seed  # the configuration, the distance, the counters
        probes[False] += len(plain[2])
        probes[True] += len(fast[2])
        outcome = _outcome(scan, args, plain)
        if scan is algorithm._close_contact and args[3] is not None and plain[0] is not None:
            k = hand[0].q_index(args[3].joint)
            if np.frombuffer(plain[0][0])[k] != args[0][k]:
                outcome += " after making room"
        outcomes.add(outcome)
    assert outcomes == {
        "contact", "contact by bisection", "contact by bisection after making room",
        "closing_guard", "closing_limit", "closing_no_room", "closing_touch_when_open",
        "hook contact", "hook none", "hook closing_limit",
    }  # fmt: skip
    assert probes[True] < 0.85 * probes[False]  # the skip-ahead skips probes
    assert guard_tests["blocked"] > 0  # a guard hit found by its own test alone


def test_a_proof_without_the_guard_links_would_skip_the_guard_contact(hand, monkeypatch):
    robot = hand[0]
    i = robot.q_index("index_mcp")

    def at(value):
        q = robot.q0.copy()
        q[i] = value
        return robot.apply_couplings(q)

    # a 4 mm ball where the middle link's centre is at mcp = 0.6 rad: the index, closing from
    # its straight posture by 0.05 rad steps, meets it with the middle link (a guard) first
    g = collision.link_geometries(robot, at(0.6), ["index_middle"])[0]
    pose = np.eye(4)
    pose[:3, 3] = g.pose[:3, :3] @ g.obj._center + g.pose[:3, 3]
    ball = collision.from_mesh(trimesh.creation.icosphere(subdivisions=2, radius=0.004), pose)
    scene = algorithm.Scene(robot, ball, pose, [], hand[3], np.random.default_rng(0))
    c = algorithm.StyleContact("index", "index_distal", "index_mcp", 1.0)
    args = (at(0.0), c, ["index_proximal", "index_middle"], None, 0.0)
    plain = _run(monkeypatch, algorithm._close_contact, scene, args, skip=False)
    assert plain[:2] == (None, {"closing_steps": 8, "closing_guard": 1})
    tests: list[bool] = []
    blocked_by = algorithm._guard_blocked

    def recording(scene_, q, guard, tol=0.0):
        tests.append(blocked_by(scene_, q, guard, tol))
        return tests[-1]

    monkeypatch.setattr(algorithm, "_guard_blocked", recording)
    fast = _run(monkeypatch, algorithm._close_contact, scene, args, skip=True)
    monkeypatch.setattr(algorithm, "_guard_blocked", blocked_by)
    assert fast[:2] == plain[:2]
    # the distal link far, the middle one near: the 5th, 7th and 8th steps test the guards
    # alone (clear at the 5th and 7th; the 8th finds the hit without measuring the distal link)
    assert tests == [False, False, True]
    assert len(fast[2]) < len(plain[2])
    # the guard touches first at the 8th step (0.4 rad); at the 7th the distal link is 9.5 mm
    # from the ball and moves at most 5.3 mm a step: alone, it would let the scan skip the 8th
    first, before = at(0.05 * 8), at(0.05 * 7)
    assert algorithm._probe(scene, first, ["index_distal"], args[2])[0]  # blocked there
    blocked, d, _ = algorithm._probe(scene, before, ["index_distal"], args[2])
    assert not blocked and d.distance == pytest.approx(0.0095, abs=2e-4)
    naive = algorithm._Sweep(scene, before, {"index_distal": (d.distance, 0.001)})
    assert naive.covers(first)
    full = algorithm._Sweep(scene, before, {"index_distal": (d.distance, 0.001)},
                            {lk: (0.0, False) for lk in args[2]})  # fmt: skip
    assert not full.covers(first)
    true_init = algorithm._Sweep.__init__

    def without_guards(self, scene_, q, known, lazy=None):
        true_init(self, scene_, q, known, {k: v for k, v in (lazy or {}).items() if v[1]})

    monkeypatch.setattr(algorithm._Sweep, "__init__", without_guards)
    naive_run = _run(monkeypatch, algorithm._close_contact, scene, args, skip=True)
    assert naive_run[1] == {"closing_steps": 9, "closing_guard": 1}  # one step too far


def test_the_bound_counts_the_coupled_joint(hand, monkeypatch):
    robot = hand[0]
    pip, dip = robot.q_index("index_pip"), robot.q_index("index_dip")
    q = robot.q0.copy()
    q[robot.q_index("index_mcp")] = 0.3
    q = robot.apply_couplings(q)
    moved = q.copy()
    moved[pip] += 0.05
    moved = robot.apply_couplings(moved)  # the distal joint follows: 0.05 rad too
    assert moved[dip] - q[dip] == pytest.approx(0.05)

    def vertices(qq):
        (g,) = collision.link_geometries(robot, qq, ["index_distal"])
        return g.obj.vertices @ g.pose[:3, :3].T + g.pose[:3, 3]

    true = float(np.linalg.norm(vertices(moved) - vertices(q), axis=1).max())
    radii = collision.sweep_radii(robot, "index_distal")
    driver_only = radii[pip] * 0.05
    assert driver_only < true <= collision.motion_bound(robot, "index_distal", q, moved)
    # a seeded closing (a pip-driven distal contact) where a bound without the coupled joint's
    # motion makes the scan return another configuration; the true bound returns the plain one
    driven = [robot.q_index(cp.joint) for cp in robot.couplings]
    true_radii = collision.sweep_radii

    def coupling_free(robot_, link):
        out = np.array(true_radii(robot_, link))
        out[driven] = 0.0
        return out

    for seed in (147,):
        scan, scene, args, _ = _closing(hand, seed)
        plain = _run(monkeypatch, scan, scene, args, skip=False)
        assert plain[0] is not None  # a contact
        monkeypatch.setattr(collision, "sweep_radii", coupling_free)
        naive = _run(monkeypatch, scan, scene, args, skip=True)
        monkeypatch.setattr(collision, "sweep_radii", true_radii)
        assert naive[0] is not None and naive[0][0] != plain[0][0]
        assert _run(monkeypatch, scan, scene, args, skip=True)[:2] == plain[:2]


@pytest.mark.parametrize("convex", [True, False])
def test_a_link_wholly_inside_the_object_is_a_penetration_not_a_contact(hand, convex):
    # fcl's mesh collision tests surfaces, so a link inside a larger non-convex object does not
    # "collide" (two convex ones are tested as solids by GJK, and do); either way its signed
    # distance is negative, and the scans must read it as penetrating (the opening loop then
    # opens the finger further) rather than as a contact below the threshold
    robot, _, _, cfg = hand
    q = robot.q0.copy()
    link = robot.links["index"][-1]
    centre = robot.frame_pose(q, link)[:3, 3]
    pose = np.eye(4)
    pose[:3, 3] = centre
    shape = trimesh.creation.box([0.12, 0.12, 0.12])
    if not convex:  # a corner pushed in: a dent, far from the link
        corner = int(np.argmax(shape.vertices.sum(axis=1)))
        shape.vertices[corner] *= 0.4
    inside = collision.from_mesh(shape, pose, name="object")
    assert inside.convex is convex
    scene = algorithm.Scene(robot, inside, pose, [], cfg, np.random.default_rng(0))
    (geometry,) = collision.link_geometries(robot, q, [link])
    assert collision.collide(geometry.obj, inside) is convex  # surfaces apart, solids not ...
    assert collision.distance(geometry.obj, inside).distance < 0.0  # ... but inside
    blocked, nearest, _ = algorithm._probe(scene, q, [link], [])
    assert nearest is None and not blocked
