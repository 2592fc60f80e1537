"""Algorithm 1 of the seed (sec. 3.4-3.5): the final grasping posture by random sampling.

For one palm candidate (style, OCP face, rotation) at one fallback level::

    loop (attempts)
        loop (arm samples): sample dp_p (palm); IK (at squat: dp_s by its virtual joint)
        for each finger
            for j in 1..m: sample dp_i; finger IK; close the assigned joint(s) by small steps
                until the link-object distance < threshold (a finger that starts in the object
                opens first, up to its joint limit; a fingertip whose IK misses, or whose
                links stay in the object fully open, aims once at other points of the
                target's face: _clear_target); break if found and the finger is clear
                of the environment
            if not found: next attempt
        build the ContactSet; break if the chosen check (graspbench.evaluate by name) passes
        (with ``planner.accept: exact`` the exact ``socp`` test must pass too; a style of
        :data:`~graspbench.planner.styles.WEIGHT_CHECKED_KINDS`, the pinch, and with
        ``planner.hold_weight: true`` every style, must also hold the object's weight at the
        scenario's friction and fmax: :func:`holds_weight`)

Every offset is drawn from its uniform box, the first one included, so the budget is the
number of attempts (never the clock: ``planner.max_time`` is only a safety limit) and another
seed gives another grasp wherever there is more than one.

Contacts. Each contact link of the style (fingertip styles: the distal links; the envelope: the
thumb's distal link and the proximal and distal links of the other fingers, all at once, seed
sec. 4.1; the pinch: the distal links, each starting from the reference posture, + dp_i, as an
envelope finger does, and backing off ``precontact`` along its closing arc as a fingertip does)
closes onto the object; no other link may touch it first. A contact is the nearest
pair of points between its link and the object (python-fcl through
:mod:`graspbench.robots.collision`), at most ``threshold`` apart and not penetrating. Its normal
is the one physics gives (:func:`physical_contact`): the inward face normal when the object's
nearest point lies inside a mesh face; on an edge or a vertex, the direction from the link's
nearest point to the object's. A contact on an edge or vertex where the faces meeting there
differ by more than :data:`SHARP_EDGE` (a real edge, not a tessellation seam) is an edge contact.

Collision (:func:`grasp_collisions`). A grasp is rejected if a link of the moved part of the robot
touches the environment, a non-contact hand link touches the object (or enters it deeper than
``planner.penetration``, default 0), a contact link penetrates it, or two hand links that are
not adjacent touch each other (the palm included). The accepted grasp records its
:func:`clearance`.
"""

from __future__ import annotations

import time
from collections.abc import Collection, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import trimesh
from numpy.typing import NDArray

import graspbench.methods as methods
from graspbench.contacts import ContactSet
from graspbench.planner.ocp import cross3
from graspbench.planner.palm import PalmCandidate, offset_half
from graspbench.planner.result import Contact
from graspbench.planner.scenario import method_options
from graspbench.planner.styles import (
    ENVELOPE_KINDS,
    WEIGHT_CHECKED_KINDS,
    GraspStyle,
    StyleContact,
    max_held_mass,
)
from graspbench.planner.wholebody import payload_of, reach

FloatArray = NDArray[np.float64]

#: faces meeting at a contact's edge or vertex at more than this angle make it an edge contact
SHARP_EDGE = float(np.radians(10.0))
#: [m] an object point nearer than this to a face's boundary lies on an edge or a vertex
_ON_EDGE = 1e-6
#: [m] below this link-object gap the nearest-point direction is not trusted for the normal
_GAP_MIN = 1e-7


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
    rng : the seeded generator of the samples; the planner gives each palm candidate its own
        (:func:`graspbench.planner.planner.candidate_stream`).
    streams : label -> how many candidates of that label had a stream of their own.
    """

    robot: Any
    target: Any
    object_pose: FloatArray
    environment: list[Any]
    cfg: dict[str, Any]
    rng: np.random.Generator
    counts: dict[str, int] = field(default_factory=dict)
    streams: dict[str, int] = field(default_factory=dict)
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
    exact: Any = None
    accepted_untested: bool = False
    held: float | None = None  # held_mass of ``contacts`` when Algorithm 1 weighed them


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
    return _probe_links(scene, q, links, guard, tol)[:3]


def _probe_links(
    scene: Scene, q: FloatArray, links: list[str], guard: list[str], tol: float = 0.0
) -> tuple[bool, Any, str, dict[str, float]]:
    """:func:`_probe`, and the distance [m] of each of ``links`` it measured.

    Every one of ``links`` is measured when none of them penetrates.
    """
    col = _collision()
    best, which = None, links[0]
    blocked = False
    hit = False
    each: dict[str, float] = {}
    for g in col.link_geometries(scene.robot, q, sorted(set(guard) | set(links))):
        if g.link not in links:
            if not blocked and col.collide(g.obj, scene.target):
                blocked = tol <= 0.0 or col.distance(g.obj, scene.target).distance < -tol
            continue
        if hit or col.collide(g.obj, scene.target):
            hit = True
            continue
        d = col.distance(g.obj, scene.target)
        if d.distance <= 0.0:  # wholly inside the object: fcl's surfaces do not meet
            hit = True
            continue
        each[g.link] = min(each.get(g.link, np.inf), d.distance)
        if best is None or d.distance < best.distance:
            best, which = d, g.link
    return blocked, (None if hit else best), which, each


#: the closing scans (:func:`_close_contact`, :func:`_hook`) skip the probes of steps that a
#: probe before them proves cannot change the scan's outcome (:class:`_Sweep`); False: every
#: step is probed (the plain scan, the same results)
SKIP_AHEAD = True


class _Sweep:
    """What one probe proves about the configurations after it (the closing's skip-ahead).

    At the probed configuration ``q`` each watched link ``l`` is at least ``D_l`` from the
    object; a later configuration moves it by at most :func:`collision.motion_bound` ``m_l``
    (joint-to-vertex radii times the joint changes, couplings included). If every watched link
    keeps ``m_l < D_l - margin_l - SWEEP_SLACK``, no collision test of those links can answer
    differently from the one at ``q`` and every distance stays above its margin, all along the
    way there: a step of the scan landing there has the outcome the probe had (go on). Links
    whose coordinates did not change have the very poses (bits) they had at ``q``.

    ``known``: link -> (measured distance [m], margin [m]); ``lazy``: links (each with its
    margin) whose distance is measured only when a step needs it: the surface separation
    (:func:`collision.separation`, after their box gap), which bounds their collision tests.
    A step where every link but some guards is proven needs only those guards' collision
    tests (:meth:`untested`, :func:`_guard_blocked`), not the contact link's distance; the
    hook's scan keeps one proof per link, from the probe that last measured it.
    """

    def __init__(
        self,
        scene: Scene,
        q: FloatArray,
        known: dict[str, tuple[float, float]],
        lazy: dict[str, tuple[float, bool]] | None = None,
    ) -> None:
        self.scene, self.q = scene, np.array(q, dtype=float)  # a copy: scans step in place
        self.known = dict(known)
        self.lazy = dict(lazy or {})
        self._gap: dict[str, float] = {}
        self._radii: dict[tuple[str, bytes], FloatArray] = {}

    def _lower(self, link: str, need: float) -> float:
        """A lower bound of ``link``'s distance at ``q`` (see the class), measured once."""
        col = _collision()
        margin, full = self.lazy[link]
        if full:  # the distance of the probe, containment included
            d = _probe(self.scene, self.q, [link], [])[1]
            self.known[link] = (-np.inf if d is None else float(d.distance), margin)
            del self.lazy[link]
            return self.known[link][0]
        gap = self._gap_at(link)
        if gap > need:
            return gap
        geoms = col.link_geometries(self.scene.robot, self.q, [link])
        sep = min(col.separation(g.obj, self.scene.target) for g in geoms)
        self.known[link] = (sep, margin)
        del self.lazy[link]
        return sep

    def covers(self, q: FloatArray) -> bool:
        """Whether the probe at :attr:`q` proves the outcome at ``q`` (see the class)."""
        return self.untested(q, ()) == []

    def untested(self, q: FloatArray, tested: Collection[str]) -> list[str] | None:
        """The links of ``tested`` whose collision test at ``q`` the probe does not prove.

        ``tested``: guard links, whose only part in a step's outcome is their collision test
        (:func:`_guard_blocked`). None when another link is not proven (the step needs its
        full probe); ``[]`` when every link is (the outcome is the probe's). A lazy guard whose
        box gap at :attr:`q` does not prove it is tested rather than measured (a collision
        test costs a fraction of a separation; measured on the vase's five poses, 1-14 % less
        time than measuring its separation once, :meth:`covers`' way).
        """
        col = _collision()
        slack = col.SWEEP_SLACK
        dq = np.abs(q - self.q)
        moved = np.flatnonzero(dq)
        key, dq = moved.tobytes(), dq[moved]
        rest: list[str] = []
        later: list[tuple[str, float]] = []  # the guards, with how far each may move
        for link in [*self.known, *self.lazy]:
            r = self._radii.get((link, key))
            if r is None:  # the same coordinates move at every step of a scan
                r = self._radii[(link, key)] = col.sweep_radii(self.scene.robot, link)[moved]
            move = float(r @ dq)
            if move == 0.0:
                continue  # its coordinates did not change: the probe's very poses
            if link in tested:
                later.append((link, move))  # after every other link is proven
                continue
            if link in self.known:
                dist, margin = self.known[link]
            else:
                margin = self.lazy[link][0]
                dist = self._lower(link, move + margin + slack)
            if not move < dist - margin - slack:
                return None
        for link, move in later:
            if link in self.known:
                dist, margin = self.known[link]
            else:  # the box gap, else the test (a fraction of a separation's cost)
                margin, dist = self.lazy[link][0], self._gap_at(link)
            if not move < dist - margin - slack:
                rest.append(link)
        return rest

    def lower(self, q: FloatArray, link: str) -> float:
        """A lower bound [m] of a known link's distance at ``q``: at :attr:`q`, less its motion."""
        col = _collision()
        dq = np.abs(q - self.q)
        moved = np.flatnonzero(dq)
        if len(moved) == 0:
            return self.known[link][0]
        r = col.sweep_radii(self.scene.robot, link)[moved]
        return self.known[link][0] - float(r @ dq[moved])

    def _gap_at(self, link: str) -> float:
        """The gap [m] between ``link``'s box and the object's at :attr:`q` (a lower bound)."""
        if link not in self._gap:
            col = _collision()
            geoms = col.link_geometries(self.scene.robot, self.q, [link])
            bounds = self.scene.target.world_bounds()
            self._gap[link] = min(col.box_gap(g.obj.world_bounds(), bounds) for g in geoms)
        return self._gap[link]


def _guard_blocked(scene: Scene, q: FloatArray, guard: list[str], tol: float = 0.0) -> bool:
    """:func:`_probe`'s first answer for ``guard`` alone: one enters the object beyond ``tol``."""
    col = _collision()
    for g in col.link_geometries(scene.robot, q, guard):
        if col.collide(g.obj, scene.target):
            if tol <= 0.0 or col.distance(g.obj, scene.target).distance < -tol:
                return True
    return False


def _link_object(scene: Scene, q: FloatArray, link: str) -> Any:
    return _probe(scene, q, [link], [])[1]


def _links_touch_object(scene: Scene, q: FloatArray, links: list[str]) -> bool:
    col = _collision()
    return any(col.collide(g.obj, scene.target) for g in col.link_geometries(scene.robot, q, links))


def links_in_environment(
    robot: Any, q: FloatArray, links: list[str] | None, environment: list[Any]
) -> str | None:
    """The first of ``links`` (all links: None) that touches the environment at ``q``, or None."""
    if not environment:
        return None
    col = _collision()
    geoms = col.link_geometries(robot, q, links)
    # collide's box test for every pair at once; fcl tests only the pairs whose boxes meet,
    # link by link as before
    apart = col.boxes_apart([g.obj for g in geoms], environment)
    for i, j in zip(*np.nonzero(~apart), strict=True):  # by link, then by object, as before
        if col.collide(geoms[i].obj, environment[j]):
            return str(geoms[i].link)
    return None


def _touches_environment(scene: Scene, q: FloatArray, links: list[str] | None) -> bool:
    return links_in_environment(scene.robot, q, links, scene.environment) is not None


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


def _penetrates(scene: Scene, q: FloatArray, links: list[str], depth: float) -> bool:
    """True if one of ``links`` touches the object (``depth`` 0) or enters it deeper [m]."""
    col = _collision()
    for g in col.link_geometries(scene.robot, q, links):
        if col.collide(g.obj, scene.target) and (
            depth <= 0.0 or col.distance(g.obj, scene.target).distance < -depth
        ):
            return True
    return False


def hand_links(robot: Any) -> list[str]:
    """The hand's links with collision geometry: the palm link and every finger link."""
    return [robot.palm_link] + [lk for v in robot.links.values() for lk in v]


_PAIRS: dict[str, list[tuple[str, str]]] = {}


def hand_pairs(robot: Any) -> list[tuple[str, str]]:
    """Pairs of hand links (palm included) that must not touch: all but adjacent links."""
    if robot.name not in _PAIRS:
        col = _collision()
        _PAIRS[robot.name] = col.self_collision_pairs(
            robot, hand_links(robot), drop_touching_at_q0=False
        )
    return _PAIRS[robot.name]


def _self_collision(robot: Any, q: FloatArray) -> tuple[str, str] | None:
    """The first pair of :func:`hand_pairs` that touches at ``q``, or None."""
    col = _collision()
    pairs = hand_pairs(robot)
    geoms: dict[str, list[Any]] = {}
    for g in col.link_geometries(robot, q, {lk for pr in pairs for lk in pr}):
        geoms.setdefault(g.link, []).append(g.obj)
    for a, b in pairs:
        if any(col.collide(ga, gb) for ga in geoms[a] for gb in geoms[b]):
            return a, b
    return None


def _segment_distance(p: FloatArray, a: FloatArray, b: FloatArray) -> float:
    ab = b - a
    t = float(np.clip((p - a) @ ab / max(float(ab @ ab), 1e-30), 0.0, 1.0))
    return float(np.linalg.norm(p - a - t * ab))


def _point_triangle_distance(p: FloatArray, tri: FloatArray) -> float:
    """Distance from ``p`` to a triangle (3, 3), all in one frame [m]."""
    a, b, c = tri
    n = cross3(b - a, c - a)
    norm = float(np.linalg.norm(n))
    if norm < 1e-30:  # a degenerate triangle: its edges
        return min(_segment_distance(p, u, v) for u, v in ((a, b), (b, c), (c, a)))
    n = n / norm
    h = float((p - a) @ n)
    x = p - h * n  # projection on the plane
    inside = all(float(cross3(v1 - v0, x - v0) @ n) >= 0.0 for v0, v1 in ((a, b), (b, c), (c, a)))
    if inside:
        return abs(h)
    edge = min(_segment_distance(x, a, b), _segment_distance(x, b, c), _segment_distance(x, c, a))
    return float(np.hypot(h, edge))


def _faces_at(target: Any, local: FloatArray) -> NDArray[np.int64]:
    """Triangles of ``target``'s mesh within :data:`_ON_EDGE` of a point in its own frame."""
    tris = target.vertices[target.faces]  # (f, 3, 3)
    near = np.all(tris.min(axis=1) - _ON_EDGE <= local, axis=1)
    near &= np.all(local <= tris.max(axis=1) + _ON_EDGE, axis=1)
    out = [
        int(f) for f in np.flatnonzero(near) if _point_triangle_distance(local, tris[f]) < _ON_EDGE
    ]
    return np.asarray(out, dtype=np.int64)


def physical_contact(target: Any, d: Any) -> tuple[FloatArray, bool]:
    """The inward contact normal of a link-object distance result, and whether it is an edge.

    The faces of the object's mesh that meet at its nearest point ``d.point_b`` (within 1 um)
    decide. All of one plane (inside a triangle, or on a seam between coplanar triangles):
    minus that face normal. Else (an edge or a vertex): the direction from the link's nearest
    point to the object's (at gaps below 0.1 um, where that direction is noise, the mean of the
    meeting faces' inward normals). Edge: the meeting faces differ by more than
    :data:`SHARP_EDGE`.
    """
    rot, t = target.pose[:3, :3], target.pose[:3, 3]
    pb, pa = np.asarray(d.point_b, float), np.asarray(d.point_a, float)
    meeting = _faces_at(target, rot.T @ (pb - t))
    if len(meeting) == 0:  # pragma: no cover - fcl's point lies on the mesh
        meeting = np.array([int(d.triangle_b)])
    normals = target.face_normals[meeting]
    cosines = np.clip(normals @ normals.T, -1.0, 1.0)
    if cosines.min() > 1.0 - 1e-12:
        return -(rot @ normals[0]), False
    sharp = bool(np.arccos(cosines.min()) > SHARP_EDGE)
    gap = pb - pa
    if float(d.distance) > _GAP_MIN and float(np.linalg.norm(gap)) > _GAP_MIN:
        return gap / np.linalg.norm(gap), sharp
    mean = normals.sum(axis=0)
    return -(rot @ mean) / np.linalg.norm(mean), sharp


def contact_from(scene: Scene, c: StyleContact | Contact, d: Any) -> Contact:
    """A :class:`Contact` of ``c``'s link from a link-object distance, with its physical normal."""
    normal, edge = physical_contact(scene.target, d)
    return Contact(
        c.finger, c.link, c.joint, np.asarray(d.point_b, float), np.asarray(d.point_a, float),
        normal, float(d.distance), edge,
    )  # fmt: skip


def link_object(scene: Scene, q: FloatArray, link: str) -> Any:
    """The nearest distance result between one link (all its geometries) and the object."""
    col = _collision()
    return min(
        (col.distance(g.obj, scene.target) for g in col.link_geometries(scene.robot, q, [link])),
        key=lambda r: r.distance,
    )


def grasp_collisions(
    scene: Scene, q: FloatArray, contacts: list[str], moving: list[str] | None = None
) -> str | None:
    """Why the grasp at ``q`` is not collision free, or None.

    ``contacts``: the contact links (they must touch, not penetrate, within ``threshold``);
    every other hand link must stay off the object (deeper than ``planner.penetration`` [m] if
    it is > 0); ``moving`` (default: the hand) and the hand must stay off the environment; no
    two non-adjacent hand links may touch.
    """
    robot, p = scene.robot, scene.cfg["planner"]
    hand = hand_links(robot)
    if _touches_environment(scene, q, sorted(set(hand) | set(moving or []))):
        return "environment"
    others = [lk for lk in hand if lk not in set(contacts)]
    if _penetrates(scene, q, others, float(p["penetration"])):
        return "object"
    for link in contacts:
        d = link_object(scene, q, link)
        if not 0.0 < d.distance < float(p["threshold"]):
            return "contact"
    if _self_collision(robot, q) is not None:
        return "self"
    return None


def clearance(scene: Scene, q: FloatArray, contacts: list[str]) -> tuple[float, list[str]]:
    """The smallest distance [m] at ``q`` and between what.

    Over the non-contact hand links and the object, every robot link and the environment, and
    the pairs of :func:`hand_pairs`; the second item names the two things.
    """
    col = _collision()
    robot = scene.robot
    best: tuple[float, list[str]] = (float("inf"), [])
    others = [lk for lk in hand_links(robot) if lk not in set(contacts)]
    hand = col.link_geometries(robot, q, others)
    i, r = col.nearest([(g.obj, scene.target) for g in hand])  # a broad phase, exact
    if r is not None:
        best = (r.distance, [hand[i].link, "object"])
    pairs = [(g, e) for g in col.link_geometries(robot, q) for e in scene.environment]
    i, r = col.nearest([(g.obj, e) for g, e in pairs])
    if r is not None and r.distance < best[0]:
        best = (r.distance, [pairs[i][0].link, pairs[i][1].name])
    d, pair = col.min_self_distance(robot, q, hand_pairs(robot))
    if pair is not None and d < best[0]:
        best = (d, list(pair))
    return float(best[0]), best[1]


# --- fingers ----------------------------------------------------------------------------------
def _close_contact(
    scene: Scene,
    q: FloatArray,
    c: StyleContact,
    guard: list[str],
    later: StyleContact | None = None,
    open_by: float | None = None,
) -> tuple[FloatArray, Any] | None:
    """Close the assigned joint of ``c`` until its link is within ``threshold`` of the object.

    The joint starts ``open_by`` (default the scenario's ``open``) [rad] before its value in
    ``q``, and opens further (doubling, up to its joint limit) while the link or a ``guard``
    link starts in the object; a step that penetrates is bisected.
    ``later`` is the finger's next contact (the distal link of an envelope finger): when its link,
    or a ``guard`` link that its joint carries (:func:`carried_by`: the middle link between the
    two contacts), touches first, that joint is opened by steps until they are all free and the
    closing goes on (the links it carries yield together: opening it frees each of them).
    Returns the configuration and the distance result, or None when the joint limit is reached,
    a ``guard`` link hits the object first, or the link touches even with the joint fully open.
    """
    capable = [c.link]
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

    # each yielding link's own proof, from the probe that last measured it (make_room's)
    room_proofs: dict[str, _Sweep] = {}
    yielding = [] if later is None else [later.link, *carried_by(robot, guard, later.joint)]

    def make_room(value: float) -> bool:
        """Open ``later``'s joint until the links it carries are clear; False if it cannot."""
        assert later is not None
        k = robot.q_index(later.joint)
        for _ in range(40):
            qq = at(value)
            # a link its proof covers is clear by more than the threshold: only the others
            need = [lk for lk in yielding
                    if lk not in room_proofs or not room_proofs[lk].covers(qq)]  # fmt: skip
            clear = True
            if need:
                _, d, _, each = _probe_links(scene, qq, need, [])
                clear = d is not None and d.distance >= threshold
                if d is None:
                    for lk in need:
                        room_proofs.pop(lk, None)
                elif SKIP_AHEAD:
                    room_proofs.update(
                        {lk: _Sweep(scene, qq, {lk: (each[lk], threshold)}) for lk in need}
                    )
            if clear:
                return True
            nxt = base[k] - later.direction * step
            if not lo[k] <= nxt <= hi[k]:
                return False
            base[k] = nxt
        return False

    def sweep(qq: FloatArray, d: Any) -> _Sweep | None:
        """What the probe at ``qq`` (contact distance ``d``) proves about the next steps.

        ``qq`` is where make_room last made room (it runs before every probe but the first):
        each yielding link's bound there, from its own proof; before it, measured when needed.
        """
        if not SKIP_AHEAD:
            return None
        known = {c.link: (float(d.distance), threshold)}
        lazy = {lk: (0.0, False) for lk in guard if lk not in known and lk not in yielding}
        if later is not None:
            for lk in yielding:
                if lk in room_proofs:
                    known[lk] = (room_proofs[lk].lower(qq, lk), threshold)
                else:
                    lazy[lk] = (threshold, True)
        return _Sweep(scene, qq, known, lazy)

    opening = float(p["open"]) if open_by is None else float(open_by)
    widest = abs(q[i] - (lo[i] if s > 0 else hi[i]))  # to the joint's opening limit
    while True:  # open further (up to the joint limit) while the finger starts in the object
        value = float(np.clip(q[i] - s * opening, lo[i], hi[i]))
        blocked, d, _ = _probe(scene, at(value), capable, guard, tol)
        if not (blocked or d is None):
            break
        if opening >= widest:
            scene.count("closing_touch_when_open")
            return None  # the finger still touches the object when fully open
        opening = min(2.0 * opening + step, widest)
    proof = sweep(at(value), d)
    tested = frozenset(guard) - set(yielding)  # guards only: a collision test each
    while True:
        scene.count("closing_steps")
        nxt = value + s * step
        if (nxt - limit) * s > 0:
            nxt = limit
        rest = None if proof is None else proof.untested(at(nxt), tested)
        if rest is not None:  # the plain scan's outcome, but for the guards not proven clear
            if rest and _guard_blocked(scene, at(nxt), rest, tol):
                scene.count("closing_guard")
                return None
            if nxt == limit:
                scene.count("closing_limit")
                return None
            value = nxt
            continue
        if later is not None and not make_room(nxt):
            scene.count("closing_no_room")
            return None
        blocked, d, _ = _probe(scene, at(nxt), capable, guard, tol)
        if d is None:  # penetrated: bisect between the last free value and this one
            free, hit = value, nxt
            for _ in range(7):
                scene.count("closing_steps")
                mid = 0.5 * (free + hit)
                rest = None if proof is None else proof.untested(at(mid), tested)
                if rest is not None:  # free, not yet in contact, unless a guard hits
                    if rest and _guard_blocked(scene, at(mid), rest, tol):
                        scene.count("closing_guard")
                        return None
                    free = mid
                    continue
                blocked_m, dm, _ = _probe(scene, at(mid), capable, guard, tol)
                if dm is None:
                    hit = mid
                    continue
                if blocked_m:
                    scene.count("closing_guard")
                    return None
                free = mid
                if dm.distance < threshold:
                    return at(mid), dm
            scene.count("closing_bisection")
            return None
        if blocked:
            scene.count("closing_guard")
            return None  # a guarded link hit the object first
        if d.distance < threshold:
            return at(nxt), d
        if nxt == limit:
            scene.count("closing_limit")
            return None
        value = nxt
        proof = sweep(at(nxt), d)


def carried_by(robot: Any, links: list[str], joint: str) -> list[str]:
    """The links of ``links`` that ``joint`` moves (it lies on their kinematic chain)."""
    k = robot.model.getJointId(joint)
    m = robot.model
    return [lk for lk in links if k in list(m.supports[m.frames[robot.frame_id(lk)].parentJoint])]


def _driver(robot: Any, link: str) -> str:
    """The independent joint that moves ``link`` (its own joint, or the joint it is coupled to)."""
    joint = robot.model.names[robot.model.frames[robot.frame_id(link)].parentJoint]
    for coupling in robot.couplings:
        if coupling.joint == joint:
            return str(coupling.driver)
    return str(joint)


def _hook(
    scene: Scene, q: FloatArray, c: StyleContact, guard: list[str], open_by: float
) -> tuple[FloatArray, tuple[Any, str, float]] | None:
    """Close a lone contact link by two joints when its own closing is blocked.

    The assigned joint brings the finger (from ``open_by`` open) until one of its links is
    within ``precontact / 3`` [m] of the object; then the joint that drives the contact link
    (its own, or the one it is coupled to) closes that link alone, the other links guarded.
    Returns the configuration and (the distance result, the joint, its closing sign).
    """
    p = scene.cfg["planner"]
    robot = scene.robot
    i = robot.q_index(c.joint)
    lo, hi = robot.joint_limits
    gap, step = float(p["precontact"]) / 3.0, float(p["step"])
    links = [c.link, *guard]
    qq = q.copy()
    qq[i] = float(np.clip(q[i] - c.direction * open_by, lo[i], hi[i]))
    qq = robot.apply_couplings(qq)
    proofs: dict[str, _Sweep] = {}  # each link's own, from the probe that last measured it
    while True:
        scene.count("closing_steps")
        need = [lk for lk in links if lk not in proofs or not proofs[lk].covers(qq)]
        if need:  # else the outcome is the probes': go on
            _, d, _, each = _probe_links(scene, qq, need, [])
            if d is None:
                return None  # a link touches the object before the finger is near
            if d.distance < gap:
                break
            if SKIP_AHEAD:
                proofs.update({lk: _Sweep(scene, qq, {lk: (each[lk], gap)}) for lk in need})
        nxt = qq[i] + c.direction * step
        if not lo[i] <= nxt <= hi[i]:
            return None
        qq[i] = nxt
        qq = robot.apply_couplings(qq)
    joint = _driver(robot, c.link)
    k = robot.q_index(joint)
    dq = qq.copy()
    dq[k] += 1e-3
    here = _probe(scene, qq, [c.link], [])[1]
    moved = _probe(scene, robot.apply_couplings(dq), [c.link], [])[1]
    if here is None or moved is None:
        return None
    sign = 1.0 if moved.distance < here.distance else -1.0
    scene.count("closing_hook")
    out = _close_contact(scene, qq, StyleContact(c.finger, c.link, joint, sign), guard, None, 0.0)
    if out is None:
        return None
    return out[0], (out[1], joint, sign)


_TIP_RADIUS: dict[tuple[str, str], float] = {}


def tip_radius(robot: Any, link: str) -> float:
    """The radius [m] of a contact link's tip: half the smallest extent of its geometry.

    Each geometry's extents in its own frame (a capsule along its axis: its length and twice
    its radius twice; a sphere: its diameter); the smallest over the link's geometries.
    """
    key = (robot.name, link)
    if key not in _TIP_RADIUS:
        geoms = _collision().link_geometries(robot, robot.q0, [link])
        _TIP_RADIUS[key] = min(0.5 * float(np.min(g.mesh.extents)) for g in geoms)
    return _TIP_RADIUS[key]


def _balls_clear(
    scene: Scene, points: FloatArray, outward: FloatArray, radius: float
) -> NDArray[np.bool_]:
    """Whether fingertip balls of ``radius`` [m] touching the object at ``points`` are clear.

    ``points``, ``outward``: (n, 3) surface points and their outward normals. Each ball is
    centred ``radius`` off the surface along the normal; clear: it touches no environment
    object (a ball whose box misses an object's box misses it; a box is tested exactly by the
    distance from the ball's centre, any other object by python-fcl).
    """
    centres = np.asarray(points, dtype=float) + radius * np.asarray(outward, dtype=float)
    clear = np.ones(len(centres), dtype=bool)
    col = _collision()
    ball = None
    for e in scene.environment:
        lo, hi = e.world_bounds()
        meets = (centres + radius >= lo) & (centres - radius <= hi)
        near = np.flatnonzero(clear & np.all(meets, axis=1))
        if len(near) == 0:
            continue
        if e.kind == "box":  # exact: the distance from each centre to the box, in its frame
            local = (centres[near] - e.pose[:3, 3]) @ e.pose[:3, :3]
            half = 0.5 * np.asarray(e.params["extents"], dtype=float)
            gap = np.linalg.norm(local - np.clip(local, -half, half), axis=1)
            clear[near[gap <= radius]] = False
            continue
        ball = col.sphere(radius) if ball is None else ball
        for k in near:
            pose = np.eye(4)
            pose[:3, 3] = centres[k]
            clear[k] = not col.collide(ball.set_pose(pose, check=False), e)
    return clear


def fingertip_target(
    scene: Scene, ref: FloatArray, closing: FloatArray, radius: float
) -> FloatArray:
    """The surface point [m, world] a fingertip aims at from its reference position ``ref``.

    A point a fingertip can touch: the tip, moving along its closing direction ``closing``
    (its velocity under the assigned joint), moves into the face there (outward normal .
    closing < 0), and a fingertip ball of ``radius`` touching there stands clear of the
    environment (:func:`_balls_clear`). Tried in turn, the first such point wins:

    1. the surface point nearest to ``ref`` (the rule before, kept wherever the tip can touch
       it);
    2. a reference inside the object (a style's posture narrower than the object, or a ring's
       tube): where the ray from ``ref`` against ``closing`` leaves the object, the point that
       the tip closing from outside meets first;
    3. the mesh's face centre nearest to ``ref`` among those that are such points.

    The nearest surface point when none is (or the tip does not move).
    """
    point, outward = scene.surface_near(ref)
    speed = float(np.linalg.norm(closing))
    if speed < 1e-12:
        return point
    v = np.asarray(closing, dtype=float) / speed
    if outward @ v < 0.0 and _balls_clear(scene, point[None], outward[None], radius)[0]:
        return point
    mesh = scene._mesh
    if bool(mesh.contains(np.asarray(ref, dtype=float)[None])[0]):
        hits, _, tri = mesh.ray.intersects_location(np.asarray(ref)[None], -v[None])
        if len(hits):
            k = int(np.argmin(np.linalg.norm(hits - ref, axis=1)))
            first, normal = np.asarray(hits[k]), np.asarray(mesh.face_normals[tri[k]])
            if normal @ v < 0.0 and _balls_clear(scene, first[None], normal[None], radius)[0]:
                scene.count("fingertip_target_moved")
                return first
    centres = np.asarray(mesh.triangles_center)
    normals = np.asarray(mesh.face_normals)
    ok = np.flatnonzero(normals @ v < 0.0)
    ok = ok[_balls_clear(scene, centres[ok], normals[ok], radius)]
    if len(ok) == 0:
        return point
    scene.count("fingertip_target_moved")
    return np.asarray(centres[ok[np.argmin(np.linalg.norm(centres[ok] - ref, axis=1))]])


#: sub-triangles per triangle edge of the lattice of touchable points (:func:`touchable_points`)
_LATTICE = 6
#: at most this many other fingertip targets are tried when a finger's links cross the object
CLEAR_TARGETS = 8
#: only this many lattice points nearest to the reference are tested for a clear ball
_NEAREST = 256


def touchable_points(
    scene: Scene,
    ref: FloatArray,
    closing: FloatArray,
    radius: float,
    facing: FloatArray | None = None,
) -> FloatArray:
    """Surface points [m, world] a fingertip can touch, nearest to ``ref`` first: (n, 3).

    The centres of a lattice on each mesh triangle (every triangle cut into ``_LATTICE``
    squared sub-triangles, their centres: inside the face, off its edges) whose face the tip
    moves into (outward normal . ``closing`` < 0, as :func:`fingertip_target`'s rule) and where a
    fingertip ball of ``radius`` stands clear of the environment (:func:`_balls_clear`); of the
    ``_NEAREST`` points nearest to ``ref``. ``facing``: only faces whose outward normal is
    within :data:`SHARP_EDGE` of it (the same face, or its tessellation's neighbours).
    """
    if scene._mesh is None:
        scene.surface_near(ref)
    mesh = scene._mesh
    v = np.asarray(closing, dtype=float)
    normals = np.asarray(mesh.face_normals)
    ok = normals @ v < 0.0
    if facing is not None:
        ok &= normals @ np.asarray(facing, dtype=float) > np.cos(SHARP_EDGE)
    faces = np.flatnonzero(ok)
    if len(faces) == 0:
        return np.zeros((0, 3))
    n = _LATTICE
    bary = [((i + 1 / 3) / n, (j + 1 / 3) / n) for i in range(n) for j in range(n - i)]
    bary += [((i + 2 / 3) / n, (j + 2 / 3) / n) for i in range(n - 1) for j in range(n - 1 - i)]
    w = np.array([(1.0 - a - b, a, b) for a, b in bary])  # (k, 3) barycentric weights
    tri = np.asarray(mesh.triangles)[faces]  # (f, 3, 3)
    pts = np.einsum("kv,fvd->fkd", w, tri).reshape(-1, 3)
    nrm = np.repeat(normals[faces], len(w), axis=0)
    order = np.argsort(np.linalg.norm(pts - np.asarray(ref, dtype=float), axis=1), kind="stable")
    pts, nrm = pts[order[:_NEAREST]], nrm[order[:_NEAREST]]
    return pts[_balls_clear(scene, pts, nrm, radius)]


def _opens_clear(scene: Scene, q: FloatArray, c: StyleContact) -> bool:
    """Whether the finger at ``q``, its assigned joint fully open, has no link in the object.

    The closing (:func:`_close_contact`) opens the assigned joint of ``c`` at most to its limit
    on the opening side; a finger whose links are in the object even there never starts
    outside it (``closing_touch_when_open``).
    """
    robot = scene.robot
    i = robot.q_index(c.joint)
    lo, hi = robot.joint_limits
    qq = q.copy()
    qq[i] = lo[i] if c.direction > 0 else hi[i]
    blocked, d, _ = _probe(scene, robot.apply_couplings(qq), [c.link], robot.links[c.finger])
    return not blocked and d is not None


def ball_aim(
    scene: Scene, q: FloatArray, link: str, tip: str, point: FloatArray, radius: float
) -> FloatArray:
    """Where the tip frame goes [m, world] for its fingertip ball to touch the object at ``point``.

    The tip frame is the distal end of the contact link; its fingertip is a ball of ``radius``
    centred ``radius`` back along the link (from the link's origin towards the tip, at ``q``).
    A ball touching the surface at ``point`` has its centre ``radius`` off it along the outward
    normal there, so the tip frame is aimed at that centre plus ``radius`` along the link. (The
    tip frame put on ``point`` itself puts the ball's centre ``radius`` back along the link: on a
    finger reaching down onto a tube, ``radius`` above the point aimed at, and the closing then
    touches the tube that much higher.) Algorithm 1 aims so on the quarters of an object about
    its hole (``OCP.rim``), where the contact's height decides force closure; elsewhere the
    tip's end goes on the target (docs/planner.md, rim boxes, says why).
    """
    _, outward = scene.surface_near(point)
    poses = scene.robot.frame_poses(q, [link, tip])
    along = poses[tip][:3, 3] - poses[link][:3, 3]
    along = along / max(float(np.linalg.norm(along)), 1e-12)
    return np.asarray(point, dtype=float) + radius * (np.asarray(outward, dtype=float) + along)


def _finger_ik(scene: Scene, q: FloatArray, finger: str, link: str, target: FloatArray) -> Any:
    from graspbench.robots import ik

    scene.count("finger_ik")
    return ik.finger_ik(scene.robot, q, finger, link, target, method="dls")


def _close_finger(
    scene: Scene, qf: FloatArray, mine: list[StyleContact], envelope: bool, open_by: float
) -> tuple[FloatArray, list[tuple[StyleContact, Any]]] | None:
    """Close a finger's contacts in order (proximal first) from ``qf``; None if one fails.

    A later contact's link yields (:func:`_close_contact`); every other link of the finger is
    guarded: it may not touch the object first. An envelope's lone contact (its thumb) whose
    own closing fails is closed by two joints (:func:`_hook`).
    """
    robot = scene.robot
    found: list[tuple[StyleContact, Any]] = []
    for n, c in enumerate(mine):
        later = mine[n + 1] if n + 1 < len(mine) else None
        skip = {c.link, later.link if later else ""}
        guard = [lk for lk in robot.links[c.finger] if lk not in skip]
        out = _close_contact(scene, qf, c, guard, later, open_by)
        if out is None and envelope and len(mine) == 1:
            out = _hook(scene, qf, c, guard, open_by)  # the envelope's thumb
        if out is None:
            return None
        qf, d = out
        found.append((StyleContact(c.finger, c.link, d[1], d[2]), d[0]) if isinstance(d, tuple)
                     else (c, d))  # fmt: skip
    return qf, found


def _opening(scene: Scene, qf: FloatArray, c: StyleContact) -> float:
    """How far [rad] a fingertip's assigned joint opens before closing: ``precontact`` of arc.

    The tip's speed along its closing arc [m/rad] at ``qf`` sets it; at most ``open``.
    """
    p = scene.cfg["planner"]
    robot = scene.robot
    tip = robot.tips[c.finger]
    k = robot.q_index(c.joint)
    dq = qf.copy()
    dq[k] += 1e-3
    moved = robot.frame_pose(robot.apply_couplings(dq), tip)[:3, 3]
    speed = float(np.linalg.norm(moved - robot.frame_pose(qf, tip)[:3, 3])) / 1e-3
    return min(float(p["precontact"]) / max(speed, 1e-6), float(p["open"]))


def _clear_target(
    scene: Scene,
    q: FloatArray,
    c: StyleContact,
    ref: FloatArray,
    closing: FloatArray,
    radius: float,
    shift: FloatArray,
    ball: bool,
    tried: FloatArray,
) -> FloatArray | None:
    """A finger posture reaching a touchable point with every link out of the object, or None.

    Algorithm 1 solves the finger IK to the fingertip target and closes from there; a posture
    whose links stay in the object with the assigned joint fully open (:func:`_opens_clear`:
    the finger reaching a side face past the object's edge) is no valid start. The other
    touchable points (:func:`touchable_points`, nearest to ``ref`` first, each at least a
    fingertip ball's ``radius`` from every point tried, ``tried`` the first) are aimed at in
    turn (+ the sample's ``shift``, the ball aimed with ``ball``, as the first target), at most
    :data:`CLEAR_TARGETS` finger IKs; the first posture that opens clear is returned.
    """
    p = scene.cfg["planner"]
    robot = scene.robot
    tip = robot.tips[c.finger]
    seen = [np.asarray(tried, dtype=float)]
    solved = 0
    _, facing = scene.surface_near(tried)
    for point in touchable_points(scene, ref, closing, radius, facing):
        if solved >= CLEAR_TARGETS:
            break
        if min(float(np.linalg.norm(point - t)) for t in seen) < radius:
            continue
        seen.append(point)
        aim = ball_aim(scene, q, c.link, tip, point, radius) if ball else point
        solved += 1
        r = _finger_ik(scene, q, c.finger, tip, aim + shift)
        if not (r.success or r.position_error < float(p["finger_ik_tol"])):
            continue
        qf = robot.apply_couplings(np.asarray(r.q))
        if _opens_clear(scene, qf, c):
            scene.count("fingertip_target_cleared")
            return qf
    return None


def _place_finger(
    scene: Scene,
    q: FloatArray,
    style: GraspStyle,
    finger: str,
    palm_pose: FloatArray,
    ball: bool = False,
) -> tuple[FloatArray, list[tuple[StyleContact, Any]]] | None:
    """Algorithm 1's inner finger loop: sample dp_i, finger IK, close onto the object.

    ``ball``: a fingertip's IK aims its ball at the target (:func:`ball_aim`), not its tip.
    A fingertip sample whose finger IK misses its target, or whose closing fails with the
    finger's links in the object even fully open, tries, once, a posture that reaches another
    touchable point of the target's face with every link out of the object
    (:func:`_clear_target`) and closes from there.
    """
    p = scene.cfg["planner"]
    robot = scene.robot
    mine = [c for c in style.contacts if c.finger == finger]
    tip = robot.tips[finger]
    envelope = style.kind in ENVELOPE_KINDS
    # fingertip styles: finger IK onto the surface; a pinch (pinch4): its reference posture
    # already lays the distal link beside the face, so it starts there (+ dp_i) as an envelope
    # does, and opens along its closing arc as a fingertip does
    fingertip = style.kind.startswith("fingertip")
    open_by = float(p["open"])
    for _ in range(int(p["finger_samples"])):
        scene.count("finger_samples")
        qf = q.copy()
        dp = scene.rng.uniform(-1.0, 1.0, 3) * float(p["finger_offset"])
        ref = robot.frame_pose(q, tip)[:3, 3]
        shift = palm_pose[:3, :3] @ dp
        if fingertip:
            # finger IK puts the tip on a surface point it can touch near its reference
            # position (+ dp_i, fingertip_target); the assigned joint is then opened so that
            # the tip backs off `precontact` [m] along its own closing arc, and closes from there
            k = robot.q_index(mine[0].joint)
            dq = q.copy()
            dq[k] += 1e-3 * mine[0].direction
            closing = robot.frame_pose(robot.apply_couplings(dq), tip)[:3, 3] - ref
            radius = tip_radius(robot, mine[0].link)
            surface = fingertip_target(scene, ref, closing, radius)
            point = surface
            if ball:  # the fingertip ball, not the tip's end, touches the target
                point = ball_aim(scene, q, mine[0].link, tip, point, radius)
            target = point + shift
        else:
            target = ref + shift
        if fingertip or float(p["finger_offset"]) > 0:
            r = _finger_ik(scene, q, finger, tip, target)
            if r.success or r.position_error < float(p["finger_ik_tol"]):
                qf = robot.apply_couplings(np.asarray(r.q))  # the closing makes up for a miss
            elif not fingertip:
                continue
            else:  # the finger does not reach the target: another point of its face
                cleared = _clear_target(
                    scene, q, mine[0], ref, closing, radius, shift, ball, surface
                )
                if cleared is None:
                    continue
                qf = cleared
        if not envelope:
            open_by = _opening(scene, qf, mine[0])
        out = _close_finger(scene, qf, mine, envelope, open_by)
        if out is None and fingertip and not _opens_clear(scene, qf, mine[0]):
            cleared = _clear_target(scene, q, mine[0], ref, closing, radius, shift, ball, surface)
            if cleared is not None:
                out = _close_finger(
                    scene, cleared, mine, envelope, _opening(scene, cleared, mine[0])
                )
        if out is None:
            continue
        qf, found = out
        # a finger closed into the table is this sample's failure, not the attempt's: the
        # next dp_i is tried (the grasp's own collision test would reject the whole attempt)
        if links_in_environment(robot, qf, robot.links[finger], scene.environment):
            scene.count("finger_in_environment")
            continue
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
def _accepts(scene: Scene, cs: ContactSet) -> tuple[bool, Any, Any, bool]:
    """The acceptance of a contact set: (accepted, the check's Quality, socp's, untested).

    The scenario's check always runs (its verdict is recorded); with fewer contacts than
    ``planner.min_contacts_tested`` the grasp is accepted whatever it says (the plugin's gripper
    shortcut, off by default). With ``planner.accept: exact`` the exact ``socp`` test must pass
    as well; its Quality is returned whenever it ran.
    """
    p = scene.cfg["planner"]
    quality = check(scene, cs)
    untested = cs.m < int(p["min_contacts_tested"])
    ok = bool(quality.force_closure) or untested
    exact = None
    if ok and p["accept"] == "exact":
        exact = quality if scene.cfg["method"] == "socp" else exact_check(scene, cs)
        ok = bool(exact.force_closure)
    return ok, quality, exact, untested


def held_mass(scene: Scene, cs: ContactSet) -> float:
    """The largest mass [kg] whose weight the contacts hold, each normal force <= ``cs.fmax``.

    Gravity is the world's ``-z`` at the object's centre of mass (its frame's origin); exact
    point-contact cones of ``cs.friction`` (:func:`~graspbench.planner.styles.max_held_mass`;
    a soft finger's torsional friction is not counted). Timed as ``weight_s``.
    """
    start = time.perf_counter()
    down = scene.object_pose[:3, :3].T @ np.array([0.0, 0.0, -1.0])
    held = max_held_mass(cs.positions, cs.normals, np.zeros(3), down, cs.friction, cs.fmax)
    scene.add_time("weight_s", time.perf_counter() - start)
    return held


def holds_weight(scene: Scene, cs: ContactSet) -> bool:
    """Whether the contacts hold the object's weight (:func:`held_mass` >= its mass)."""
    mass, _ = payload_of(scene.cfg, scene.object_pose)
    return held_mass(scene, cs) >= mass


def exact_check(scene: Scene, cs: ContactSet) -> Any:
    """The exact ``socp`` test of a contact set (timed as ``exact_s``)."""
    start = time.perf_counter()
    out = methods.evaluate(cs, method="socp")
    scene.add_time("exact_s", time.perf_counter() - start)
    return out


#: what stopped a finger's last sample (the counters of :func:`_place_finger`'s steps), in the
#: order :func:`finger_stop` breaks ties
FINGER_STOPS = (
    "closing_touch_when_open",
    "closing_no_room",
    "closing_guard",
    "closing_limit",
    "closing_bisection",
    "finger_in_environment",
)


def finger_stop(counts: Mapping[str, int], before: Mapping[str, int]) -> str:
    """What stopped a finger whose samples all failed: the step counter that grew the most.

    ``before``: those counters before the finger was placed; ``"finger_ik"`` when none grew (no
    sample's finger IK reached its target).
    """
    grown = [(counts.get(k, 0) - before.get(k, 0), -i, k) for i, k in enumerate(FINGER_STOPS)]
    n, _, key = max(grown)
    return key if n > 0 else "finger_ik"


def algorithm1(
    scene: Scene, cand: PalmCandidate, level: str, q_start: FloatArray
) -> tuple[Grasp | None, int]:
    """Run Algorithm 1 on one palm candidate; returns (grasp or None, outer iterations used).

    A candidate the body reaches only with the environment as a constraint of the whole-body
    IK (``cand.avoid``, :func:`graspbench.planner.palm.palm_candidates`) has every dp_p sample
    solved so too (without it the IK's answers near that pose go back through the fridge).
    """
    p = scene.cfg["planner"]
    robot = scene.robot
    style = cand.match.style
    hand_idx = robot.q_indices(list(style.posture))
    hand_ref = np.array(list(style.posture.values()))
    env_links = moving_links(robot, level)  # the others stand where they stood
    grc_rot = cand.grc_pose[:3, :3]
    half = offset_half(p["palm_offset"])
    attempts = 0
    for _ in range(int(p["attempts"])):
        if time.perf_counter() > scene.deadline:
            break
        attempts += 1
        solved = None
        for _ in range(int(p["arm_samples"])):
            dp_p = scene.rng.uniform(-1, 1, 3) * half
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
                environment=scene.environment if cand.avoid else (),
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
        pairs: list[tuple[StyleContact, Any]] = []
        ok = True
        for finger in style.fingers:
            before = {k: scene.counts.get(k, 0) for k in FINGER_STOPS}
            out = _place_finger(scene, q, style, finger, palm_pose, cand.match.ocp.rim)
            if out is None:
                scene.count(f"finger_stop:{finger}:{finger_stop(scene.counts, before)}")
                ok = False
                break
            q, placed = out
            pairs.extend(placed)
        scene.add_time("fingers_s", time.perf_counter() - t0)
        if not ok:
            scene.count("rejected_fingers")
            continue
        t0 = time.perf_counter()
        links = [c.link for c, _ in pairs]
        why = grasp_collisions(scene, q, links)
        scene.add_time("collision_s", time.perf_counter() - t0)
        if why is not None:
            scene.count(f"rejected_{why}")
            continue
        # the contacts at the final posture (every finger has closed)
        found = [contact_from(scene, c, link_object(scene, q, c.link)) for c, _ in pairs]
        cs = contact_set(scene, found)
        accepted, quality, exact, untested = _accepts(scene, cs)
        weighed = bool(p["hold_weight"]) or style.kind in WEIGHT_CHECKED_KINDS
        weighed = weighed or cand.match.weighed  # a style tried above its mass range
        held = held_mass(scene, cs) if accepted and weighed else None
        if held is not None and held < payload_of(scene.cfg, scene.object_pose)[0]:
            scene.count("rejected_weight_not_held")  # force closure, not this weight
            continue
        if accepted:
            grasp = Grasp(q, palm_pose, cs, found, quality, r.squat, exact, untested, held)
            return grasp, attempts
        scene.count("rejected_check" if exact is None else "rejected_exact")
    return None, attempts
