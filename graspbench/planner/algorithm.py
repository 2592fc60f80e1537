"""Algorithm 1 of the seed (sec. 3.4-3.5): the final grasping posture by random sampling.

For one palm candidate (style, OCP face, rotation) at one fallback level::

    loop (attempts)
        loop (arm samples): sample dp_p (palm); IK (at squat: dp_s by its virtual joint)
        for each finger
            for j in 1..m: sample dp_i; finger IK; close the assigned joint(s) by small steps
                until the link-object distance < threshold; break if found
            if not found: next attempt
        build the ContactSet; break if the chosen check (graspbench.evaluate by name) passes

The first sample of every offset is zero (the nominal pose). A finger's contact is the nearest
pair of points between its link and the object when the closing stops (python-fcl through
:mod:`graspbench.robots.collision`); the contact normal is the inward normal of the object's mesh
face at that point. Grasps whose robot links touch the environment, or whose non-contact hand
links touch the object, are rejected before the check.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import trimesh
from numpy.typing import NDArray

import graspbench.methods as methods
from graspbench.contacts import ContactSet
from graspbench.planner.palm import PalmCandidate
from graspbench.planner.result import Contact
from graspbench.planner.scenario import method_options
from graspbench.planner.styles import GraspStyle, StyleContact
from graspbench.planner.wholebody import payload_of, reach

FloatArray = NDArray[np.float64]


@dataclass
class Scene:
    """Everything Algorithm 1 needs about the world.

    Attributes
    ----------
    robot : the robot (:class:`graspbench.robots.Robot`).
    target : collision object of the grasped object at its world pose.
    object_pose : (4, 4) world pose of the object frame.
    environment : collision objects of the environment (world frame).
    cfg : the scenario (``planner``, ``contact``, ``method``, ``options`` sections).
    rng : the seeded generator of all samples.
    """

    robot: Any
    target: Any
    object_pose: FloatArray
    environment: list[Any]
    cfg: dict[str, Any]
    rng: np.random.Generator
    counts: dict[str, int] = field(default_factory=dict)
    timings: dict[str, float] = field(default_factory=dict)
    deadline: float = float("inf")
    _mesh: Any = None

    def count(self, key: str, n: int = 1) -> None:
        """Add ``n`` to a counter."""
        self.counts[key] = self.counts.get(key, 0) + n

    def surface_near(self, point: FloatArray) -> tuple[FloatArray, FloatArray]:
        """The object's surface point nearest to a world point, and its outward normal."""
        if self._mesh is None:
            self._mesh = self.target.world_mesh()
        closest, _, tri = trimesh.proximity.closest_point(self._mesh, np.asarray(point)[None])
        return np.asarray(closest[0]), np.asarray(self._mesh.face_normals[tri[0]])

    def add_time(self, key: str, seconds: float) -> None:
        """Add ``seconds`` to a stage timer."""
        self.timings[key] = self.timings.get(key, 0.0) + seconds


@dataclass
class Grasp:
    """An accepted (or last rejected) grasp of Algorithm 1."""

    q: FloatArray
    palm_pose: FloatArray
    contacts: ContactSet
    found: list[Contact]
    quality: Any
    squat: float


# --- geometry helpers ----------------------------------------------------------------------
def _collision():
    from graspbench.robots import collision

    return collision


def _probe(
    scene: Scene, q: FloatArray, links: list[str], guard: list[str], tol: float = 0.0
) -> tuple[bool, Any, str]:
    """One forward-kinematics pass over the links of a finger.

    Returns (a ``guard`` link enters the object deeper than ``tol`` [m], the distance result of
    the nearest of ``links`` or None when one of them penetrates, that link's name).
    """
    col = _collision()
    best, which = None, links[0]
    blocked = False
    hit = False
    for g in col.link_geometries(scene.robot, q, sorted(set(guard) | set(links))):
        if g.link not in links:
            if not blocked and col.collide(g.obj, scene.target):
                blocked = tol <= 0.0 or col.distance(g.obj, scene.target).distance < -tol
            continue
        if hit or col.collide(g.obj, scene.target):
            hit = True
            continue
        d = col.distance(g.obj, scene.target)
        if best is None or d.distance < best.distance:
            best, which = d, g.link
    return blocked, (None if hit else best), which


def _link_object(scene: Scene, q: FloatArray, link: str) -> Any:
    return _probe(scene, q, [link], [])[1]


def _links_touch_object(scene: Scene, q: FloatArray, links: list[str]) -> bool:
    col = _collision()
    return any(col.collide(g.obj, scene.target) for g in col.link_geometries(scene.robot, q, links))


def _touches_environment(scene: Scene, q: FloatArray, links: list[str] | None) -> bool:
    if not scene.environment:
        return False
    col = _collision()
    for g in col.link_geometries(scene.robot, q, links):
        for e in scene.environment:
            if col.collide(g.obj, e):
                return True
    return False


_MOVING: dict[tuple[str, str], list[str]] = {}


def moving_links(robot: Any, level: str) -> list[str]:
    """Links with collision geometry that the joints of a fallback level move.

    ``arm``: the links below the first arm joint; ``waist``: below the first torso joint (the
    whole upper body); ``squat``: every link. A floating hand: every link.
    """
    key = (robot.name, level)
    if key in _MOVING:
        return _MOVING[key]
    names = {robot.model.frames[g.parentFrame].name: g.parentJoint
             for g in robot.geometry.geometryObjects}  # fmt: skip
    if robot.floating or level == "squat":
        out = sorted(names)
    else:
        roots = robot.arm_joints if level == "arm" else robot.torso_joints or robot.arm_joints
        root = robot.model.getJointId(roots[0])
        out = sorted(lk for lk, j in names.items() if root in list(robot.model.supports[j]))
    _MOVING[key] = out
    return out


def guarded_between(robot: Any, style: GraspStyle, finger: str) -> list[str]:
    """Links of a finger strictly between two of its contact links (the envelope's middle)."""
    chain = robot.links[finger]
    contact = sorted(chain.index(c.link) for c in style.contacts if c.finger == finger)
    if len(contact) < 2:
        return []
    return [lk for k, lk in enumerate(chain) if contact[0] < k < contact[-1] and k not in contact]


def _penetrates(scene: Scene, q: FloatArray, links: list[str], depth: float) -> bool:
    """True if one of ``links`` enters the object deeper than ``depth`` [m]."""
    col = _collision()
    for g in col.link_geometries(scene.robot, q, links):
        if col.collide(g.obj, scene.target) and col.distance(g.obj, scene.target).distance < -depth:
            return True
    return False


def _hand_links(robot: Any) -> list[str]:
    return [robot.palm_link] + [lk for v in robot.links.values() for lk in v]


# --- fingers ----------------------------------------------------------------------------------
def _close_contact(
    scene: Scene,
    q: FloatArray,
    c: StyleContact,
    guard: list[str],
    later: StyleContact | None = None,
    alternates: list[str] | None = None,
    open_by: float | None = None,
) -> tuple[FloatArray, Any, str] | None:
    """Close the assigned joint of ``c`` until its link is within ``threshold`` of the object.

    The joint starts ``open_by`` (default the scenario's ``open``) [rad] before its value in
    ``q``; a step that penetrates is bisected.
    ``later`` is the finger's next contact (the distal link of an envelope finger): when it
    touches first, its joint is opened by steps until it is free and the closing goes on.
    ``alternates`` are links that may take the contact instead when they touch first (the
    middle link of an envelope finger, between its two contacts).
    Returns the configuration, the distance result and the touching link, or None when the
    joint limit is reached, a ``guard`` link hits the object first, or the link already touches
    when open.
    """
    capable = [c.link, *(alternates or [])]
    p = scene.cfg["planner"]
    robot = scene.robot
    i = robot.q_index(c.joint)
    lo, hi = robot.joint_limits
    s = c.direction
    limit = hi[i] if s > 0 else lo[i]
    step, threshold = float(p["step"]), float(p["threshold"])
    tol = float(p["penetration"])
    base = q.copy()

    def at(value: float) -> FloatArray:
        qq = base.copy()
        qq[i] = value
        return robot.apply_couplings(qq)

    def make_room(value: float) -> bool:
        """Open ``later``'s joint until its link is clear of the object; False if it cannot."""
        assert later is not None
        k = robot.q_index(later.joint)
        for _ in range(40):
            d = _probe(scene, at(value), [later.link], [])[1]
            if d is not None and d.distance >= threshold:
                return True
            nxt = base[k] - later.direction * step
            if not lo[k] <= nxt <= hi[k]:
                return False
            base[k] = nxt
        return False

    opening = float(p["open"]) if open_by is None else float(open_by)
    while True:  # open further (up to `open`) while the finger starts inside the object
        value = float(np.clip(q[i] - s * opening, lo[i], hi[i]))
        blocked, d, which = _probe(scene, at(value), capable, guard, tol)
        if not (blocked or d is None):
            break
        if opening >= float(p["open"]):
            return None  # the finger still touches the object when open
        opening = min(2.0 * opening + step, float(p["open"]))
    while True:
        scene.count("closing_steps")
        nxt = value + s * step
        if (nxt - limit) * s > 0:
            nxt = limit
        if later is not None and not make_room(nxt):
            return None
        blocked, d, which = _probe(scene, at(nxt), capable, guard, tol)
        if d is None:  # penetrated: bisect between the last free value and this one
            free, hit = value, nxt
            for _ in range(7):
                scene.count("closing_steps")
                mid = 0.5 * (free + hit)
                blocked_m, dm, which = _probe(scene, at(mid), capable, guard, tol)
                if dm is None:
                    hit = mid
                    continue
                if blocked_m:
                    return None
                free = mid
                if dm.distance < threshold:
                    return at(mid), dm, which
            return None
        if blocked:
            return None  # a guarded link hit the object first
        if d.distance < threshold:
            return at(nxt), d, which
        if nxt == limit:
            return None
        value = nxt


def _finger_ik(scene: Scene, q: FloatArray, finger: str, link: str, target: FloatArray) -> Any:
    from graspbench.robots import ik

    scene.count("finger_ik")
    return ik.finger_ik(scene.robot, q, finger, link, target, method="dls")


def _place_finger(
    scene: Scene, q: FloatArray, style: GraspStyle, finger: str, palm_pose: FloatArray
) -> tuple[FloatArray, list[tuple[StyleContact, Any]]] | None:
    """Algorithm 1's inner finger loop: sample dp_i, finger IK, close onto the object."""
    p = scene.cfg["planner"]
    robot = scene.robot
    mine = [c for c in style.contacts if c.finger == finger]
    tip = robot.tips[finger]
    fingertip = not style.kind.startswith("envelope")
    open_by = float(p["open"])
    for j in range(int(p["finger_samples"])):
        scene.count("finger_samples")
        qf = q.copy()
        dp = np.zeros(3) if j == 0 else scene.rng.uniform(-1.0, 1.0, 3) * float(p["finger_offset"])
        ref = robot.frame_pose(q, tip)[:3, 3]
        if fingertip:
            # finger IK puts the tip on the object's surface point nearest to its reference
            # position (+ dp_i); the assigned joint is then opened so that the tip backs off
            # `precontact` [m] along its own closing arc, and closes from there
            point, _ = scene.surface_near(ref)
            target = point + palm_pose[:3, :3] @ dp
        else:
            target = ref + palm_pose[:3, :3] @ dp
        if fingertip or j > 0:
            r = _finger_ik(scene, q, finger, tip, target)
            if not (r.success or r.position_error < float(p["finger_ik_tol"])):
                continue  # the closing below makes up for a miss within finger_ik_tol
            qf = robot.apply_couplings(np.asarray(r.q))
        if fingertip:
            k = robot.q_index(mine[0].joint)
            dq = qf.copy()
            dq[k] += 1e-3
            moved = robot.frame_pose(robot.apply_couplings(dq), tip)[:3, 3]
            speed = float(np.linalg.norm(moved - robot.frame_pose(qf, tip)[:3, 3])) / 1e-3
            # tip speed along the closing arc [m/rad] sets the opening
            open_by = min(float(p["precontact"]) / max(speed, 1e-6), float(p["open"]))
        # close the contacts in order (proximal first); a later contact's link yields
        found: list[tuple[StyleContact, Any]] = []
        for n, c in enumerate(mine):
            later = mine[n + 1] if n + 1 < len(mine) else None
            alternates = []
            if style.kind.startswith("envelope"):
                used = {x.link for x, _ in found}
                between = guarded_between(robot, style, finger)
                if len(mine) == 1:  # the thumb: the link before its contact link lies along
                    chain = robot.links[finger]
                    between = chain[max(0, chain.index(c.link) - 1) : chain.index(c.link)]
                alternates = [lk for lk in between if lk not in used | {c.link}]
            skip = {c.link, *(alternates), later.link if later else ""}
            guard = [lk for lk in robot.links[finger] if lk not in skip]
            out = _close_contact(scene, qf, c, guard, later, alternates, open_by)
            if out is None:
                break
            qf, d, which = out
            found.append((StyleContact(c.finger, which, c.joint, c.direction), d))
        else:
            return qf, found
    return None


# --- contact set -----------------------------------------------------------------------------
def contact_set(scene: Scene, found: list[Contact]) -> ContactSet:
    """The contacts as a ContactSet in the OBJECT frame (inward normals), per the scenario."""
    c = scene.cfg["contact"]
    t = np.linalg.inv(scene.object_pose)
    pos = np.array([t[:3, :3] @ f.point + t[:3, 3] for f in found])
    nrm = np.array([t[:3, :3] @ f.normal for f in found])
    soft = c["model"] == "soft"
    return ContactSet(
        pos,
        nrm,
        friction=c["friction"],
        model=c["model"],
        torsional_friction=c["torsional_friction"] if soft else None,
        torque_scale=c["torque_scale"],
        fmax=c["fmax"],
    )


def check(scene: Scene, cs: ContactSet) -> Any:
    """The scenario's force-closure check, reached by name through ``graspbench.evaluate``."""
    start = time.perf_counter()
    q = methods.evaluate(cs, method=scene.cfg["method"], **method_options(scene.cfg))
    scene.add_time("force_closure_s", time.perf_counter() - start)
    scene.count("checks")
    return q


# --- Algorithm 1 -------------------------------------------------------------------------------
def algorithm1(
    scene: Scene, cand: PalmCandidate, level: str, q_start: FloatArray
) -> tuple[Grasp | None, int]:
    """Run Algorithm 1 on one palm candidate; returns (grasp or None, outer iterations used)."""
    p = scene.cfg["planner"]
    robot = scene.robot
    style = cand.match.style
    hand_idx = robot.q_indices(list(style.posture))
    hand_ref = np.array(list(style.posture.values()))
    env_links = moving_links(robot, level)  # the others stand where they stood
    grc_rot = cand.grc_pose[:3, :3]
    non_contact = [lk for lk in _hand_links(robot) if lk not in {c.link for c in style.contacts}]
    half = np.broadcast_to(np.asarray(p["palm_offset"], dtype=float), (3,))
    attempts = 0
    for attempt in range(int(p["attempts"])):
        if time.perf_counter() > scene.deadline:
            break
        attempts += 1
        solved = None
        for s in range(int(p["arm_samples"])):
            first = attempt == 0 and s == 0
            dp_p = np.zeros(3) if first else scene.rng.uniform(-1, 1, 3) * half
            target = cand.palm_pose.copy()
            target[:3, 3] -= grc_rot @ dp_p  # the OCP moves by dp_p w.r.t. the GRC
            scene.count("ik_calls")
            t0 = time.perf_counter()
            init = cand.reach.q if cand.reach is not None else q_start
            seed = int(scene.rng.integers(1 << 31))  # the IK's restarts (and so dp_s) are seeded
            r = reach(
                robot,
                level,
                init,
                target,
                restarts=2,
                seed=seed,
                payload=payload_of(scene.cfg, scene.object_pose),
            )
            scene.add_time("ik_s", time.perf_counter() - t0)
            if r.success:
                solved = (r, target)
                break
        if solved is None:
            continue
        r, palm_pose = solved
        q = np.asarray(r.q, dtype=float).copy()
        q[hand_idx] = hand_ref
        q = robot.apply_couplings(q)
        t0 = time.perf_counter()
        if _touches_environment(scene, q, env_links):
            scene.count("rejected_environment")
            scene.add_time("collision_s", time.perf_counter() - t0)
            continue
        if _links_touch_object(scene, q, [robot.palm_link]):
            scene.count("rejected_palm")
            scene.add_time("collision_s", time.perf_counter() - t0)
            continue
        scene.add_time("collision_s", time.perf_counter() - t0)
        t0 = time.perf_counter()
        found: list[Contact] = []
        ok = True
        for finger in style.fingers:
            out = _place_finger(scene, q, style, finger, palm_pose)
            if out is None:
                ok = False
                break
            q, pairs = out
            for c, d in pairs:
                found.append(
                    Contact(c.finger, c.link, c.joint, np.asarray(d.point_b),
                            np.asarray(d.point_a), -np.asarray(d.normal_b), float(d.distance))
                )  # fmt: skip
        scene.add_time("fingers_s", time.perf_counter() - t0)
        if not ok:
            scene.count("rejected_fingers")
            continue
        t0 = time.perf_counter()
        bad = _touches_environment(scene, q, _hand_links(robot)) or _penetrates(
            scene, q, non_contact, float(p["penetration"])
        )
        scene.add_time("collision_s", time.perf_counter() - t0)
        if bad:
            scene.count("rejected_collision")
            continue
        cs = contact_set(scene, found)
        quality = check(scene, cs)
        if quality.force_closure:
            return Grasp(q, palm_pose, cs, found, quality, r.squat), attempts
        scene.count("rejected_check")
    return None, attempts
