"""The planner's front door: a scenario in, a :class:`PlanResult` out.

Object -> OCP boxes (regions, free faces) -> styles by eq. (1)-(5), ranked by eq. (3) -> palm
candidates (faces x 4 rotations, IK, wrist norm) -> Algorithm 1 per candidate -> on failure the
next fallback level (arm, waist, squat) -> the accepted grasp, also checked by the exact ``socp``
(its verdict always recorded; with ``planner.accept: exact`` Algorithm 1 requires it).
"""

from __future__ import annotations

import time
import zlib
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

import graspbench.methods as methods
from graspbench.exceptions import GraspbenchError, PlanningError
from graspbench.planner.algorithm import Scene, algorithm1, clearance, exact_check, held_mass
from graspbench.planner.ocp import OCP, mark_touching, split_regions
from graspbench.planner.palm import PalmCandidate, cleared_candidates, palm_candidates
from graspbench.planner.refine import refine_grasp
from graspbench.planner.result import PlanResult
from graspbench.planner.rim import rim_matches, rim_round
from graspbench.planner.scenario import load_scenario, method_options
from graspbench.planner.selection import (
    StyleMatch,
    heavier_fingertips,
    lighter_envelopes,
    other_kinds,
    ruled_out_by_mass,
    select_styles,
)
from graspbench.planner.styles import ENVELOPE_KINDS, FAMILY, load_styles
from graspbench.planner.turns import pitched_candidates, stopped_by_environment, turned_candidates
from graspbench.planner.wholebody import levels_for, payload_of, unreached
from graspbench.robots.balance import balance_margin

_HANDS = {"talos_hdh": "hdh", "floating_hdh": "hdh", "hdh": "hdh"}


def build_world(cfg: dict[str, Any]) -> dict[str, Any]:
    """Robot, object, environment and their collision objects for a scenario."""
    from graspbench import objects
    from graspbench.robots import collision, load

    robot = load(cfg["robot"])
    o = cfg["object"]
    obj = objects.load(o["name"])
    mass = float(obj.mass if o.get("mass") is None else o["mass"])
    e = cfg["environment"]
    if e["kind"] == "table":
        env = objects.table(
            height=float(e["height"]), size=tuple(e["size"]), distance=float(e["distance"])
        )
    elif e["kind"] == "fridge":
        env = objects.fridge(
            shelf_height=float(e["shelf_height"]),
            width=float(e["width"]),
            depth=float(e["depth"]),
            clearance=float(e["clearance"]),
            distance=float(e["distance"]),
        )
    else:
        env = None
    surface = env.surface_height if env is not None else float(e.get("height", 0.0))
    pose = obj.pose_on(surface, tuple(o["xy"]), float(o["yaw"]))
    env_objects = collision.from_environment(env) if env is not None else []
    return {
        "robot": robot,
        "object": obj,
        "mass": mass,
        "environment": env,
        "object_pose": pose,
        "target": collision.from_object(obj, pose),
        "env_objects": env_objects,
    }


def object_boxes(cfg: dict[str, Any], world: dict[str, Any]) -> tuple[list[OCP], list[OCP]]:
    """OCP boxes of the object in its own frame and in the world (free faces marked)."""
    o = cfg["object"]
    pose = np.asarray(world["object_pose"], dtype=float)
    # a body of revolution's box has no orientation of its own about its axis: face the
    # robot's forward direction (world x), whatever the object's yaw
    forward = pose[:3, :3].T @ np.array([1.0, 0.0, 0.0])
    regions = split_regions(world["object"].mesh, int(o["max_regions"]))
    boxes = [b.turned_to(forward) for b in regions]
    placed = [b.transformed(pose) for b in boxes]
    env = [e.fcl_object for e in world["env_objects"]]
    world_boxes = mark_touching(placed, env)
    if o.get("region") is not None:
        keep = int(o["region"])
        if not 0 <= keep < len(boxes):
            raise PlanningError(f"object.region {keep} not in 0..{len(boxes) - 1}")
        boxes = [b for b in boxes if b.region == keep]
    return boxes, world_boxes


def plan(
    scenario: str | Path | Mapping[str, Any],
    overrides: Iterable[str] | Mapping[str, Any] = (),
    *,
    method: str | None = None,
) -> PlanResult:
    """Plan a grasp for a scenario (a YAML file, a mapping, or a loaded scenario).

    Parameters
    ----------
    scenario : path of a scenario YAML file or a mapping of its keys.
    overrides : ``["key=value", ...]`` (``--set``) or a mapping merged over the scenario.
    method : the force-closure check (overrides the scenario's ``method``).

    Returns
    -------
    PlanResult
        ``success`` False with a ``message`` when no grasp was found within the bounds.
    """
    t_start = time.perf_counter()
    cfg = load_scenario(scenario, overrides)
    if method is not None:
        cfg["method"] = method
    methods.resolve_options(cfg["method"], method_options(cfg))  # fail early on bad options
    p = cfg["planner"]
    timings: dict[str, float] = {}
    t0 = time.perf_counter()
    world = build_world(cfg)
    timings["setup_s"] = time.perf_counter() - t0
    robot = world["robot"]
    result = PlanResult(False, "", cfg["name"], cfg["method"], method_options(cfg))
    result.accept = p["accept"]
    result.object_pose = world["object_pose"]
    t0 = time.perf_counter()
    boxes, world_boxes = object_boxes(cfg, world)
    result.regions = len(world_boxes)
    world["world_boxes"] = world_boxes
    timings["ocp_s"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    hand = _HANDS.get(cfg["robot"])
    if hand is None:
        raise PlanningError(f"no grasp styles for robot {cfg['robot']!r}; robots: {list(_HANDS)}")
    styles = load_styles(hand, p["styles"])
    matches = select_styles(styles, boxes, world["mass"])
    timings["selection_s"] = time.perf_counter() - t0
    scene = Scene(
        robot,
        world["target"],
        world["object_pose"],
        world["env_objects"],
        cfg,
        np.random.default_rng(int(p["seed"])),
        deadline=t_start + float(p["max_time"]),
    )
    q_start = robot.q0.copy()
    # the seed's styles first, at every fallback level; any other style only after they
    # found no grasp anywhere (selection.other_kinds), so it never takes a scene of theirs; last,
    # an object with a hole through it offers the quarters about the hole (rim.rim_round), a
    # body of revolution the palm poses turned about its axis and the approach (turns.py), any
    # other box the poses pitched about the opposition axis (palm.pitched_poses), then the
    # envelopes with the palm pressed to the object (palm.envelope_press), and last the
    # fingertip styles above their mass range, weighed (selection.heavier_fingertips), and the
    # envelope styles below theirs, weighed (selection.lighter_envelopes)
    seed_attempts, searched = 0, 0
    weighed: set[str] = set()  # the kinds of the weighed rounds searched (fingertip, envelope)
    for k, (round_matches, after, poses) in enumerate(
        _rounds(world, boxes, styles, matches, cfg["contact"])
    ):
        if poses and not stopped_by_environment(scene.counts, screened=poses == "pitched"):
            continue  # the environment stopped nothing: turned, the hand meets the same object
        searched += 1
        weighed |= {FAMILY[m.style.kind] for m in round_matches if m.weighed}
        outcome = _search(result, scene, cfg, world, round_matches, q_start, timings, poses)
        if outcome == "found":
            if k > 0 or weighed:  # the weighed round is always said
                result.message += f" {after.format(style=result.style)} ({seed_attempts} attempts)"
            return _finish(result, scene, timings, t_start)
        if outcome == "timeout":
            result.message = f"gave up after planner.max_time = {p['max_time']} s"
            return _finish(result, scene, timings, t_start)
        seed_attempts = result.attempts
    by_mass = ruled_out_by_mass(styles, boxes, world["mass"])
    if not searched:
        result.message = "no grasp style fits the object (eq. 1-5)"
        if by_mass:
            result.message += f"; {by_mass}"
        return _finish(result, scene, timings, t_start)
    tried = ", ".join(sorted({c.split(":")[0] for c in result.candidates})) or "none"
    result.message = (
        f"no grasp found: {len(result.candidates)} palm candidates (levels with IK: {tried}),"
        f" {result.attempts} attempts of Algorithm 1"
    )
    stopped = attempts_stopped_by(scene.counts, result.attempts)
    if stopped:
        result.message += f"; the attempts stopped at: {stopped}"
    levels = levels_for(robot, p["fallbacks"])
    if levels and not any(c.startswith(f"{levels[-1]}:") for c in result.candidates):
        # the body reached no palm pose at its last level: which limit stopped it, measured
        payload = payload_of(cfg, world["object_pose"])
        why = unreached(robot, levels[-1], q_start, matches, world_boxes, payload,
                        environment=world["env_objects"])  # fmt: skip
        if why:
            result.message += f"; {why}"
    if by_mass:
        result.message += f"; {by_mass}"
        if weighed:  # a weighed round was searched
            result.message += (
                f" (its {' and '.join(sorted(weighed, reverse=True))} styles, tried last with"
                " each grasp weighed, found none that holds it)"
            )
    return _finish(result, scene, timings, t_start)


def _rounds(
    world: dict[str, Any],
    boxes: list[OCP],
    styles: list[Any],
    matches: list[StyleMatch],
    contact: Mapping[str, Any],
) -> Iterator[tuple[list[StyleMatch], str, str]]:
    """The rounds the planner searches in turn: (style matches, message suffix, poses).

    The seed's kinds (``matches``), then the other kinds (:func:`selection.other_kinds`), then,
    for an object with a hole through its box, every style on the quarters about the hole
    (:func:`graspbench.planner.rim.rim_round`, which adds their boxes to
    ``world["world_boxes"]``), last every style on the boxes of a body of revolution with the
    palm poses turned about its axis and about the approach (``poses`` ``"turned"``:
    :func:`graspbench.planner.turns.turned_poses`), and after it the seed's and the other
    kinds' matches on every box that is not a body of revolution with the palm poses pitched
    about the opposition axis (``"pitched"``: :func:`graspbench.planner.palm.pitched_poses`);
    after them the envelopes of the seed's kinds, then those of the other kinds, with the palm
    pressed to the object (``StyleMatch.pressed``, :func:`graspbench.planner.palm.envelope_press`);
    last the fingertip styles above their mass range, each grasp weighed
    (:func:`graspbench.planner.selection.heavier_fingertips`), and the envelope styles below
    theirs, weighed too (:func:`graspbench.planner.selection.lighter_envelopes`; an object is
    never both); ``poses`` is ``""`` for the
    box's own poses. Each later round is built only when the ones before found none.
    """
    if matches:
        yield matches, "", ""
    others = other_kinds(styles, boxes, world["mass"], matches)
    if others:
        yield (others, "with a style beyond the seed's nine ({style}) after the seed's styles found"
               " none", "")  # fmt: skip
    rims = rim_round(world, boxes, styles)
    if rims:
        yield (
            rims,
            "on a quarter of the object about its hole after its own boxes found none",
            "",
        )
    round_boxes = [b for b in boxes if b.axis_of_revolution is not None]
    turned = rim_matches(styles, round_boxes, float(world["mass"])) if round_boxes else []
    if turned:
        yield (turned, "with a palm turned about the object's axis of revolution after the box's"
               " own poses found none", "turned")  # fmt: skip
    pitched = [m for m in matches + others if m.ocp.axis_of_revolution is None]
    if pitched:
        yield (pitched, "with a palm pitched about the opposition axis after the box's own poses"
               " found none", "pitched")  # fmt: skip
    for kinds in (matches, others):  # the seed's kinds, then the others, as at the standoff
        pressed = [replace(m, pressed=True) for m in kinds if m.style.kind in ENVELOPE_KINDS]
        if pressed:
            yield (pressed, "with an envelope's palm pressed to the object ({style}) after the"
                   " reference standoff found none", "")  # fmt: skip
    mass, fmax, mu = float(world["mass"]), float(contact["fmax"]), float(contact["friction"])
    heavier = heavier_fingertips(styles, boxes, mass, fmax, mu)
    if heavier:
        yield (heavier, "with a fingertip style above its mass range ({style}), the grasp weighed,"
               " after every other round found none", "")  # fmt: skip
    lighter = lighter_envelopes(styles, boxes, mass)
    if lighter:
        yield (lighter, "with an envelope style below its mass range ({style}), the grasp weighed,"
               " after every other round found none", "")  # fmt: skip


def candidate_stream(scene: Scene, label: str) -> np.random.Generator:
    """The generator of Algorithm 1's samples on one palm candidate: its own stream.

    Seeded by ``planner.seed``, the candidate's label (``level:style@region/face/rotation...``,
    CRC-32) and how many candidates of that label this plan tried before (a later round may
    offer one again). A candidate's dp_p, dp_s and dp_i draws then depend on the seed and on
    the candidate alone, not on how many draws the candidates before it used: a rule that adds
    or removes a candidate leaves every other candidate's samples, and so its outcome, as they
    were, and a different seed still gives every candidate different samples.
    """
    n = scene.streams.get(label, 0)
    scene.streams[label] = n + 1
    seed = int(scene.cfg["planner"]["seed"])
    return np.random.default_rng([seed, zlib.crc32(label.encode()), n])


def _search(
    result: PlanResult,
    scene: Scene,
    cfg: dict[str, Any],
    world: dict[str, Any],
    matches: list[StyleMatch],
    q_start: np.ndarray,
    timings: dict[str, float],
    turned: str = "",
) -> str:
    """Algorithm 1 on the palm candidates of ``matches`` at each fallback level in turn.

    ``turned``: ``"turned"``, the candidates are the poses turned about a body of revolution's
    axis and the approach, the hand clear of the environment
    (:func:`graspbench.planner.turns.turned_candidates`, at the scenario's friction; screened
    once for every level), instead of the box's own; ``"pitched"``, the poses pitched about the
    opposition axis (:func:`graspbench.planner.turns.pitched_candidates`), screened so too.
    Their order, fewest forearm links in the environment first, decides which (region, face,
    rotation, turn, pitch) groups get their IK solved, and the solved ones are ranked as the
    box's own.

    Fills ``result`` with the first grasp found and returns ``"found"``; ``"timeout"`` once
    ``planner.max_time`` has passed; ``"none"`` when every candidate at every level failed
    (``result``'s candidates and attempts count them).
    """
    p = cfg["planner"]
    robot = scene.robot
    poses = None
    if turned:
        t0 = time.perf_counter()
        if turned == "pitched":
            poses = pitched_candidates(robot, matches, world["world_boxes"],
                                       world["env_objects"], p["palm_offset"])  # fmt: skip
        else:
            poses = turned_candidates(robot, matches, world["world_boxes"],
                                      float(cfg["contact"]["friction"]), world["env_objects"],
                                      p["palm_offset"])  # fmt: skip
        scene.add_time("palm_s", time.perf_counter() - t0)
    searched: set[str] = set()  # the poses this round tried, at any level
    for level in levels_for(robot, p["fallbacks"]):
        for cand in _level_candidates(scene, world, matches, q_start, level, poses, searched):
            searched.add(cand.name)
            result.candidates.append(f"{level}:{cand.name}")
            scene.count("candidates")
            scene.rng = candidate_stream(scene, f"{level}:{cand.name}")
            grasp, used = algorithm1(scene, cand, level, q_start)
            result.attempts += used
            if grasp is None:
                if time.perf_counter() > scene.deadline:
                    break
                continue
            if p["refine"]:
                t1 = time.perf_counter()
                grasp, result.refinement = refine_grasp(scene, grasp)
                timings["refine_s"] = time.perf_counter() - t1
            result.success = True
            result.message = "grasp found"
            if grasp.accepted_untested:
                result.accepted_untested = True
                result.message = (
                    f"grasp found; {grasp.contacts.m} contacts < planner.min_contacts_tested ="
                    f" {p['min_contacts_tested']}: accepted without the check's verdict"
                )
            result.style = cand.match.style.name
            result.region = cand.match.ocp.region
            result.face, result.rotation = cand.face, cand.rotation
            result.fallback = level
            result.squat = grasp.squat
            if robot.feet:  # static balance at the final posture (the whole body demands it)
                payload = payload_of(cfg, world["object_pose"])  # the object's mass counts
                result.balance_margin = balance_margin(robot, grasp.q, payload=payload)
            result.palm_pose = grasp.palm_pose
            result.q = grasp.q
            result.contacts = grasp.contacts
            result.found = grasp.found
            result.force_closure = bool(grasp.quality.force_closure)
            result.margin = float(grasp.quality.margin)
            exact = grasp.exact
            if exact is None:  # always recorded, whatever the check and the acceptance
                exact = grasp.quality if cfg["method"] == "socp" else None
                exact = exact if exact is not None else exact_check(scene, grasp.contacts)
            result.exact_force_closure = bool(exact.force_closure)
            result.exact_margin = float(exact.margin)
            result.mass = float(world["mass"])
            held = grasp.held  # weighed by Algorithm 1 (None after a refinement)
            result.held_mass = held if held is not None else held_mass(scene, grasp.contacts)
            t1 = time.perf_counter()
            result.clearance, result.clearance_between = clearance(
                scene, grasp.q, result.contacts_on
            )
            timings["clearance_s"] = time.perf_counter() - t1
            return "found"
        if time.perf_counter() > scene.deadline:
            return "timeout"
    return "none"


def _level_candidates(
    scene: Scene,
    world: dict[str, Any],
    matches: list[StyleMatch],
    q_start: np.ndarray,
    level: str,
    poses: list[PalmCandidate] | None = None,
    searched: set[str] | frozenset[str] = frozenset(),
) -> Iterator[PalmCandidate]:
    """The palm candidates of one fallback level, in the order Algorithm 1 tries them.

    First those whose free IK answer is clear of the environment (best first); only after
    them, for the candidate slots they left empty, the poses reached again with the
    environment as a constraint of the whole-body IK (:func:`palm.cleared_candidates`), so that
    a level with enough free approaches pays nothing for them; and once all of those failed,
    the other blocked poses, reached so too and ranked among themselves (the same
    ``per_style`` and ``limit``): a free pose the hand cannot take must not keep a blocked one
    it can take from its turn (counted ``blocked_late``); not those of ``searched`` (the names
    of the poses the round tried at an earlier level: they had their turn, and their fingers
    close on the object as they did there). ``poses``: the nominal poses
    to visit in this order instead of those of ``matches`` (the turned round's). Timed as
    ``palm_s``.
    """
    p, robot = scene.cfg["planner"], scene.robot
    rank = {"cost_weight": float(p["cost_weight"]), "limit": int(p["candidates"]),
            "per_style": int(p["per_style"]), "environment": world["env_objects"]}  # fmt: skip
    blocked: list[PalmCandidate] = []
    screened: list[PalmCandidate] = []
    t0 = time.perf_counter()
    cands = palm_candidates(robot, matches, world["world_boxes"], q_start, level, **rank,
                            palm_offset=p["palm_offset"], deferred=blocked,
                            poses=poses, screened=screened)  # fmt: skip
    scene.add_time("palm_s", time.perf_counter() - t0)
    if screened:  # the hand in the environment at every offset: for the pitched round's rule
        scene.count("screened_by_environment", len(screened))
    yield from cands
    if not blocked:
        return
    scene.count("blocked_by_environment", len(blocked))  # for turns.stopped_by_environment
    t0 = time.perf_counter()
    missed: set[tuple[str, Any]] = set()
    more = cleared_candidates(robot, blocked, cands, level, q_start, **rank, missed=missed)
    scene.add_time("palm_s", time.perf_counter() - t0)
    yield from more
    # every free candidate failed: the blocked poses the free ones left no slot for get theirs,
    # ranked among themselves (a free pose that the hand cannot take must not crowd out a
    # blocked one that it can: heldout11 00_box_shelf072, the frontal approach across 62 mm)
    taken = {c.name for c in more} | set(searched)
    rest = [c for c in blocked if c.name not in taken]
    if not rest:
        return
    t0 = time.perf_counter()
    late = cleared_candidates(robot, rest, [], level, q_start, **rank, missed=missed)
    scene.add_time("palm_s", time.perf_counter() - t0)
    scene.count("blocked_late", len(late))
    yield from late


#: Algorithm 1's rejection counters and what each says stopped an attempt
_STOPS = {
    "rejected_environment": "collision with the environment",
    "rejected_palm": "the palm in the object",
    "rejected_fingers": "a finger that did not close onto the object",
    "rejected_object": "a hand link in the object",
    "rejected_contact": "a contact link off the surface",
    "rejected_self": "hand self-collision",
    "rejected_check": "the force-closure check",
    "rejected_exact": "the exact test",
}


#: what stopped a finger (``finger_stop:<finger>:<key>``, :func:`algorithm.finger_stop`)
_FINGER_STOPS = {
    "closing_touch_when_open": "in the object even fully open",
    "closing_no_room": "its distal link on the object before its proximal one",
    "closing_guard": "another of its links on the object first",
    "closing_limit": "short of the object at its joint limit",
    "closing_bisection": "no contact within the threshold",
    "finger_in_environment": "closed into the environment",
    "finger_ik": "its IK short of every target",
}


def fingers_stopped_by(counts: Mapping[str, int], most: int = 3) -> str:
    """Which finger stopped the attempts at the fingers and why, most frequent first.

    From the ``finger_stop:<finger>:<reason>`` counters (:func:`algorithm.finger_stop`): at
    most ``most`` of them, e.g. ``"thumb in the object even fully open 150, index its distal
    link on the object before its proximal one 50"``; "" when there are none.
    """
    stops = []
    for key, n in counts.items():
        if key.startswith("finger_stop:") and n > 0:
            _, finger, why = key.split(":", 2)
            stops.append((n, f"{finger} {_FINGER_STOPS.get(why, why.replace('_', ' '))}"))
    stops.sort(key=lambda t: (-t[0], t[1]))
    return ", ".join(f"{what} {n}" for n, what in stops[:most])


def attempts_stopped_by(counts: Mapping[str, int], attempts: int) -> str:
    """Where Algorithm 1's failed attempts stopped, most frequent first, from its counters.

    Every attempt ends at one rejection (a ``rejected_*`` counter) or, when no sampled palm
    pose was reached, at the IK (the attempts less every rejection). "" for no attempts. The
    fingers' stops say which finger and why (:func:`fingers_stopped_by`), in parentheses.
    """
    fingers = fingers_stopped_by(counts)
    stops = [(n, _STOPS.get(k, k.removeprefix("rejected_").replace("_", " ")))
             for k, n in counts.items() if k.startswith("rejected_") and n > 0]  # fmt: skip
    ik = attempts - sum(n for n, _ in stops)
    if ik > 0:
        stops.append((ik, "no palm pose reached by the IK"))
    stops.sort(key=lambda t: -t[0])

    def said(n: int, what: str) -> str:
        why = f" ({fingers})" if fingers and what == _STOPS["rejected_fingers"] else ""
        return f"{what} {n} of {attempts}{why}"

    return ", ".join(said(n, what) for n, what in stops)


def _finish(
    result: PlanResult, scene: Scene, timings: dict[str, float], t_start: float
) -> PlanResult:
    result.counts = dict(scene.counts)
    timings.update(scene.timings)
    timings.setdefault("force_closure_s", 0.0)
    timings["total_s"] = time.perf_counter() - t_start
    result.timings = timings
    robot = scene.robot
    if result.q is not None:
        names = [j for j in robot.joint_names if robot.model.nqs[robot.model.getJointId(j)] == 1]
        result.joint_names = names
        result.joints = {j: float(result.q[robot.q_index(j)]) for j in names}
    return result


def plan_safely(*args: Any, **kwargs: Any) -> PlanResult:
    """:func:`plan`, with library errors raised as :class:`PlanningError` (never raw)."""
    try:
        return plan(*args, **kwargs)
    except GraspbenchError:
        raise
    except Exception as error:  # a library failed underneath the planner
        raise PlanningError(f"planning failed: {type(error).__name__}: {error}") from error
