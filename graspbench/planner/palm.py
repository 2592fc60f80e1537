"""Nominal palm poses (seed sec. 3.2, Fig. 7).

For a style matched to an OCP box, each free face of the box gives four GRC orientations: the
GRC's approach face parallel to the box face (approach vector = minus the face's outer normal),
its opposition axis along ``u``, ``v``, ``-u`` or ``-v`` of the face. An orientation is kept
when GRCmax can contain the box moving along the approach vector, i.e. the box's two extents
across the approach fit within GRCmax's (and, a planner choice of ours, are at least GRCmin's,
so that every finger of the style finds the object). The GRCdes centre is put on the box centre
across the approach; along it, GRCdes is slid towards the face when the box is deeper than
GRCdes (not a pinch's across a body of revolution: :func:`_slide`). The palm pose follows from
the GRCdes pose in the palm frame. A pose where the hand, in the style's reference posture,
would stand in the environment (a side approach to a short object on a table: the palm or the
lower fingers in the table top), and stays there with the palm moved to any face centre of
Algorithm 1's dp_p box, is dropped before any IK (:func:`hand_in_environment`): Algorithm 1
could only reject it on every attempt, and it would take the place of an approach the
environment leaves free (from above). The IK is solved at the rest; an answer where a link the
fallback level moves, other than the hand's, touches the environment (the forearm through a
fridge's side wall) is dropped for the same reason, unless the style has fewer candidates than
its slots without it: then the whole-body IK is solved again with the environment as a
constraint (:func:`_reach_clear`: at a low fridge shelf the body reaches the pose squatting
deeper, the elbow under the ceiling), and Algorithm 1 solves its IK for that candidate so too;
the candidates are ranked by wrist-joint norm plus ``cost_weight`` times (eq. (3)'s ``l_ij``
plus the oriented fit of the box in the GRC, see :class:`PalmCandidate`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from graspbench.planner.ocp import OCP, Face, cross3
from graspbench.planner.selection import StyleMatch
from graspbench.planner.styles import (
    ENVELOPE_KINDS,
    FACE_KINDS,
    GraspStyle,
    lies_level,
    pinch_depth,
)
from graspbench.planner.wholebody import ReachResult, reach, wrist_norm

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class PalmCandidate:
    """A nominal palm pose for one style on one face of one box.

    Attributes
    ----------
    match : the style / box pair (eq. 1-5).
    face : index (0..5) of the box face the palm approaches.
    rotation : 0..3, the quarter turn of the GRC about the approach vector.
    grc_pose : (4, 4) world pose of GRCdes.
    palm_pose : (4, 4) world pose of the palm frame.
    fit : |oriented edges of the box - GRCdes edges| [m]: across the approach the box's extents
        along the GRC's x and y, along it the box's depth (a planner choice of ours that breaks
        the ties eq. (3) leaves between the faces and turns of one box).
    reach : the IK answer at the nominal pose (None before the IK is solved).
    wrist : wrist-joint norm of that IK answer [rad].
    score : ranking key (smaller first).
    avoid : whether the body reaches the pose only with the environment as a constraint of
        the whole-body IK (:func:`_reach_clear`); Algorithm 1 then solves its IK so too.
    turn : (about a body of revolution's axis, about the approach) [rad] of a pose turned off
        the box's faces and quarter turns (:func:`graspbench.planner.turns.turned_poses`).
    pitch : the turn [rad] of the GRC about its opposition axis off the face's own approach, of
        a pitched pose (:func:`pitched_poses`).
    """

    match: StyleMatch
    face: int
    rotation: int
    grc_pose: FloatArray
    palm_pose: FloatArray
    fit: float = 0.0
    reach: ReachResult | None = None
    wrist: float = 0.0
    score: float = 0.0
    avoid: bool = False
    turn: tuple[float, float] = (0.0, 0.0)
    pitch: float = 0.0

    @property
    def name(self) -> str:
        """Label ``style@region/face/rotation``, ``/t<deg>/p<deg>`` turned, ``/x<deg>`` pitched."""
        out = f"{self.match.style.name}@r{self.match.ocp.region}/f{self.face}/q{self.rotation}"
        if self.turn != (0.0, 0.0):
            out += f"/t{np.degrees(self.turn[0]):.0f}/p{np.degrees(self.turn[1]):.0f}"
        if self.pitch != 0.0:
            out += f"/x{np.degrees(self.pitch):.0f}"
        return out

    @property
    def group(self) -> tuple[int, int, int, tuple[float, float], float]:
        """(region, face, rotation, turn, pitch): the poses of one group differ by a few cm."""
        return (self.match.ocp.region, self.face, self.rotation, self.turn, self.pitch)


def grc_orientations(face: Face) -> list[tuple[int, FloatArray, float, float]]:
    """The four GRC frames on a face: (k, rotation (3, 3), extent along x, extent along y)."""
    z = -face.normal
    out = []
    for k, (x, ex, ey) in enumerate(
        (
            (face.u, face.extent_u, face.extent_v),
            (face.v, face.extent_v, face.extent_u),
            (-face.u, face.extent_u, face.extent_v),
            (-face.v, face.extent_v, face.extent_u),
        )
    ):
        y = cross3(z, x)
        out.append((k, np.stack([x, y, z], axis=1), ex, ey))
    return out


#: the kinds whose fingers wrap the section across the spread axis (GRC y), the envelopes: the
#: thumb and the fingers close in the GRC's x-z plane, over the box faces whose normals are +-x
WRAP_KINDS = ENVELOPE_KINDS


def wrap_free(box: OCP, across: FloatArray) -> bool:
    """Whether both faces of ``box`` whose outer normals lie along +-``across`` are free.

    An enveloping grasp (section 4.1: the thumb's distal link, the fingers' 2nd and 4th links)
    wraps the section in the GRC's x-z plane: from the palm on the approached face, the thumb
    closes over one of the two faces along the GRC's x, the fingers over the other. A face
    that is not free (:func:`~graspbench.planner.ocp.mark_touching`) is covered by another
    region of the object (the vase's waist under its flared top) or by the environment (a
    roll's side on the table, the palm beside it): the thumb or the fingers would have to
    close through it. The seed offers the palm no covered face (section 3.2); this asks the
    same of the faces an envelope's links close over.
    """
    axis = int(np.argmax(np.abs(box.rotation.T @ across)))
    return bool(box.free[2 * axis] and box.free[2 * axis + 1])


def nominal_poses(match: StyleMatch, box: OCP, room: float = 0.0) -> list[PalmCandidate]:
    """Every face x rotation of ``box`` (world frame, free faces only) whose extents fit the GRCs.

    Parameters
    ----------
    match : the style / box pair; ``box`` is the same box placed in the world.
    box : the OCP in the world frame (its ``free`` flags decide the faces offered).
    room : [m] how far Algorithm 1's dp_p may move the palm along the approach (the half-width
        ``planner.palm_offset[2]``): a pressed envelope's palm (``match.pressed``) stands that
        far off the box's face (:func:`envelope_press`).
    """
    style = match.style
    gmax, gmin, gdes = style.grc_max.edges, style.grc_min.edges, style.grc_des.edges
    palm_from_grc = style.grc_des.pose
    grc_from_palm = np.linalg.inv(palm_from_grc)
    out = []
    for face in box.free_faces():
        slide = _slide(style, box, face, match.mass)
        if slide is None:
            continue  # the style's contacts on this face cannot hold the object's weight
        if match.pressed:
            slide -= envelope_press(style, room)
        center = box.center + slide * face.normal
        for k, rot, ex, ey in grc_orientations(face):
            if not (gmax[0] > ex and gmax[1] > ey):
                continue  # Fig. 7 (b), (d): GRCmax cannot contain the box
            if not (ex > gmin[0] and ey > gmin[1]):
                continue  # the fingers of the style would not all find the box
            if style.kind in WRAP_KINDS and not wrap_free(box, rot[:, 0]):
                continue  # the thumb or the fingers would wrap over a covered face
            grc = np.eye(4)
            grc[:3, :3] = rot
            grc[:3, 3] = center
            fit = float(np.linalg.norm(np.array([ex, ey, face.depth]) - gdes))
            out.append(PalmCandidate(match, face.index, k, grc, grc @ grc_from_palm, fit))
    return out


#: pitches [deg] of a pitched pose about the GRC's opposition axis, off its face's approach:
#: the sector (-45, 45] about each face, so the faces around one opposition axis tile the
#: full turn once (the box's own pose, 0, is the earlier rounds')
PITCH_DEGREES = (15.0, 30.0, 45.0, -15.0, -30.0)


def pitched_poses(match: StyleMatch, box: OCP) -> list[PalmCandidate]:
    """Palm poses turned about the GRC's opposition axis, off the box's faces' own approaches.

    A humanoid takes a small box standing on a high table from above and in front, the hand
    pitched down, its fingers on the box's two side faces: the approach and the fingers'
    spread turn together about the opposition axis, which stays normal to the two faces the
    thumb and the fingers press. The contact normals are those of the box's own pose on the
    same faces (the grasp's opposition does not change); what changes is where the hand and
    the forearm stand against the environment, and where the fingers land on the faces.

    For each free face of ``box`` (world frame) and each of its GRC orientations
    (:func:`grc_orientations`) whose extent along the opposition axis fits GRCmax and reaches
    GRCmin (as :func:`nominal_poses`), the GRC is turned about its x axis by each of
    :data:`PITCH_DEGREES`. In the plane across the opposition axis the box is the face's
    ``extent_y`` x ``depth`` rectangle; the turned pose is kept when the box's extent across
    the turned approach fits GRCmax and, GRCdes's centre slid from the box centre towards the
    palm until GRCdes's far half-depth meets the box's far side along the turned approach (no
    slide when GRCdes is as deep), both ends of GRCmin's extent along the turned spread lie
    on the rectangle: every finger of the style lands on the face, the pad's centre half a
    pad inside its edge as the box's own poses require (``extent_y > GRCmin_y``). Not for a
    body of revolution (the turned round's, :func:`graspbench.planner.turns.turned_poses`:
    across its axis a pitch moves the fingers off the widest chord, along it the section is
    the same at every turn), nor on a face :func:`_slide` gives no pose, nor for an envelope
    whose wrap crosses a covered face (:func:`wrap_free`; the pitch keeps x). Each candidate's
    ``pitch`` is the turn [rad]; ``fit`` as :func:`nominal_poses`, with the box's extents
    along the turned axes.
    """
    if box.axis_of_revolution is not None:
        return []
    style = match.style
    gmax, gmin, gdes = style.grc_max.edges, style.grc_min.edges, style.grc_des.edges
    grc_from_palm = np.linalg.inv(style.grc_des.pose)
    out = []
    for face in box.free_faces():
        if _slide(style, box, face, match.mass) is None:
            continue  # the style's contacts on this face cannot hold the object's weight
        for k, rot, ex, ey in grc_orientations(face):
            if not gmin[0] < ex < gmax[0]:
                continue  # the opposition as in nominal_poses
            if style.kind in WRAP_KINDS and not wrap_free(box, rot[:, 0]):
                continue  # a pitch about x keeps the faces an envelope wraps over
            half = 0.5 * np.array([ey, face.depth])  # the rectangle across the opposition
            for phi in np.radians(PITCH_DEGREES):
                c, s = float(np.cos(phi)), float(np.sin(phi))
                spread, approach = np.array([c, s]), np.array([-s, c])  # in (y, z) of rot
                across = abs(c) * ey + abs(s) * face.depth
                deep = abs(s) * ey + abs(c) * face.depth
                if not across < gmax[1]:
                    continue  # Fig. 7 (b), (d): GRCmax cannot contain the box
                centre = -max(0.0, 0.5 * (deep - gdes[2])) * approach
                ends = [centre + t * 0.5 * gmin[1] * spread for t in (-1.0, 1.0)]
                if any(bool(np.any(np.abs(e) > half)) for e in ends):
                    continue  # a finger of the style would miss the face
                turned = rot.copy()
                turned[:, 1] = c * rot[:, 1] + s * rot[:, 2]
                turned[:, 2] = -s * rot[:, 1] + c * rot[:, 2]
                grc = np.eye(4)
                grc[:3, :3] = turned
                grc[:3, 3] = box.center + rot[:, 1:] @ centre
                fit = float(np.linalg.norm(np.array([ex, across, deep]) - gdes))
                pose = PalmCandidate(match, face.index, k, grc, grc @ grc_from_palm, fit)
                out.append(replace(pose, pitch=float(phi)))
    return out


def _slide(style: GraspStyle, box: OCP, face: Face, mass: float = 0.0) -> float | None:
    """How far [m] GRCdes's centre lies from the box centre towards ``face``, along its normal.

    GRCdes is slid towards the face the palm approaches when the box is deeper than GRCdes
    (half the difference). Not for a style that presses two faces parallel to the approach
    (:data:`~graspbench.planner.styles.FACE_KINDS`, the pinch) approaching a body of revolution
    across its axis: the box's faces along the opposition axis touch the round section only at
    its middle depth, the widest chord, where the surface normals lie along the opposition
    axis, so GRCdes stays at the box centre. Slid, the pinch's contacts land where the inward
    normals lean towards the palm: on a roll lying under a top approach, 4-38 degrees below
    horizontal (heldout5 36_roll_table093), steeper than or near the friction cone (26.6
    degrees at mu 0.5), and the grasps hold 0.03-0.31 kg (``styles.max_held_mass``); at the
    equator two faces carry up to 2 mu fmax (0.51 kg at fmax 5 N).

    An object heavier than that (``mass`` above the style's ``mass_max``, which eq. 4-5 admit
    by :func:`~graspbench.planner.styles.mass_limit`) approached from above (``face`` the box's
    most upward face, the box lying level, :func:`~graspbench.planner.styles.lies_level`, so
    the weight pulls along the approach) is gripped below the widest
    chord instead, where the inward normals face the palm and the normal forces carry part of
    the weight: GRCdes's centre goes past the box centre by
    :func:`~graspbench.planner.styles.pinch_depth`, the deepest tilt that keeps the fingertips
    off the section's far side. The deepest, not
    the least tilt whose reference contacts would hold the mass: the closing fingers touch
    with their distal links' sides above the asked depth (heldout6 19_roll_table098, 61 mm,
    0.61 kg: asked 10 degrees, the contacts stood at -1 to 19 degrees), and the least tilt
    (6 degrees) gave no grasp that holds the roll in 96 attempts where the deepest (24
    degrees) plans at once. On every other face such a pinch has its contacts on faces parallel
    to the weight or at the chord, where friction carries at most what the style's mass range
    states: None, the face offers it no pose (eq. 4-5 for that face).
    """
    axis = box.axis_of_revolution
    across = axis is not None and abs(float(axis @ face.normal)) < 0.5
    if style.kind in FACE_KINDS and mass >= style.mass_max:  # eq. 4-5 took it by mass_limit
        up = across and face.normal[2] >= np.abs(box.rotation[2]).max() - 1e-9
        if up and lies_level(box):  # the weight along the approach, as the table has it
            return -pinch_depth(0.5 * face.depth)
        return None
    if style.kind in FACE_KINDS and across:
        return 0.0
    return max(0.0, 0.5 * (face.depth - float(style.grc_des.edges[2])))


def envelope_press(style: GraspStyle, room: float = 0.0) -> float:
    """How much nearer [m] than its reference cylinder an envelope's palm goes to the object.

    The style's reference posture wraps a cylinder whose near side stands off the palm's
    surface (the palm frame's z = 0 plane) by GRCdes's near face, ``c_z - d_z / 2`` (6 mm for
    the hdh hand's envelopes). That standoff is right for the reference cylinder only: each
    finger's proximal link, turning about its first joint (15 mm behind the palm's surface),
    can touch a section of radius ``r`` whose centre lies ``D`` from that joint only where the
    tangent from the joint, ``sqrt(D**2 - (r + t)**2)`` (``t`` the link's half-thickness),
    falls within the link's length (50 mm); otherwise its distal link meets the object first,
    and no opening of the distal joint (its limit is straight) lets the proximal link touch
    (``closing_no_room``). A round object narrows away from the palm's middle (a sphere of 94
    mm: 69 mm across under the outer fingers, 32 mm to either side; a revolved body's region
    whose box is set by its widest section), so those fingers' sections lie deeper than the
    box's face and their tangents 54-60 mm long at the reference standoff. A power grasp holds
    the object against the palm (seed sec. 4.1: the whole hand wraps it): the palm goes to the
    object until the box's face lies ``room`` off it, the dp_p half-width along the approach,
    so that no sample of Algorithm 1 puts the palm past the face. Never negative; 0 for a style
    not of :data:`~graspbench.planner.styles.ENVELOPE_KINDS`. The planner offers these poses in
    its last two rounds (``StyleMatch.pressed``, ``planner._rounds``), after every round at the
    reference standoff found none, so a scene planned before is planned as before.
    """
    if style.kind not in ENVELOPE_KINDS:
        return 0.0
    near = float(style.grc_des.pose[2, 3]) - 0.5 * float(style.grc_des.edges[2])
    return max(0.0, near - float(room))


_HAND_AT_PALM: dict[tuple[str, str], list[tuple[str, FloatArray]]] = {}


def _hand_from_palm(robot: Any, style: GraspStyle) -> list[tuple[str, FloatArray]]:
    """(geometry name, its pose in the palm frame) of every hand link in the style's posture."""
    from graspbench.planner.algorithm import hand_links  # it imports this module
    from graspbench.robots import collision

    key = (robot.name, style.name)
    if key not in _HAND_AT_PALM:
        q = robot.q0.copy()
        q[robot.q_indices(list(style.posture))] = list(style.posture.values())
        q = robot.apply_couplings(q)
        palm_inv = np.linalg.inv(robot.frame_pose(q, robot.palm_frame))
        _HAND_AT_PALM[key] = [
            (g.name, palm_inv @ g.pose)
            for g in collision.link_geometries(robot, q, hand_links(robot))
        ]
    return _HAND_AT_PALM[key]


def hand_in_environment(
    robot: Any, style: GraspStyle, palm_pose: FloatArray, environment: Sequence[Any]
) -> str | None:
    """The first hand link that touches the environment with the palm at ``palm_pose``, or None.

    The hand stands in ``style``'s reference posture (python-fcl on the hand's meshes, the same
    test Algorithm 1 applies to every palm pose it reaches); ``environment``: collision objects
    of :mod:`graspbench.robots.collision` in the world frame.
    """
    if not environment:
        return None
    from graspbench.robots import collision

    # a box prefilter: only links whose world box meets an environment object's box can touch
    lo, hi = _hand_boxes(robot, style)
    rot, t = palm_pose[:3, :3], palm_pose[:3, 3]
    centre = 0.5 * (lo + hi) @ rot.T + t
    half = 0.5 * (hi - lo) @ np.abs(rot).T
    env = np.array([e.world_bounds() for e in environment])  # (m, 2, 3), every box at once
    env_centre, env_half = 0.5 * (env[:, 0] + env[:, 1]), 0.5 * (env[:, 1] - env[:, 0])
    gap = np.abs(centre[:, None] - env_centre[None]) <= half[:, None] + env_half[None]
    near = gap.all(axis=2).any(axis=1)
    if not near.any():
        return None
    objects = _hand_objects(robot)
    for k, (name, pose) in enumerate(_hand_from_palm(robot, style)):
        if not near[k]:
            continue
        link, obj = objects[name]
        obj.set_pose(palm_pose @ pose, check=False)
        if any(collision.collide(obj, e) for e in environment):
            return str(link)
    return None


#: id(geometry model) -> (the model, geometry name -> (link, collision object) of the hand)
_HAND_OBJECTS: dict[int, tuple[Any, dict[str, tuple[str, Any]]]] = {}


def _hand_objects(robot: Any) -> dict[str, tuple[str, Any]]:
    """Geometry name -> (link, collision object) of every hand link, looked up once per model.

    The objects :func:`collision.link_geometries` returns (one per geometry, whatever ``q``);
    :func:`hand_in_environment` poses them itself, and every query poses them anew.
    """
    from graspbench.planner.algorithm import hand_links
    from graspbench.robots import collision

    entry = _HAND_OBJECTS.get(id(robot.geometry))
    if entry is None or entry[0] is not robot.geometry:
        geoms = collision.link_geometries(robot, robot.q0, hand_links(robot))
        entry = (robot.geometry, {g.name: (g.link, g.obj) for g in geoms})
        _HAND_OBJECTS[id(robot.geometry)] = entry
    return entry[1]


_HAND_BOXES: dict[tuple[str, str], tuple[FloatArray, FloatArray]] = {}


def _hand_boxes(robot: Any, style: GraspStyle) -> tuple[FloatArray, FloatArray]:
    """(lo, hi), each (n, 3): every hand link's box in the palm frame, in the style's posture.

    In the order of :func:`_hand_from_palm`; each box holds its link's true shape.
    """
    key = (robot.name, style.name)
    if key not in _HAND_BOXES:
        from graspbench.planner.algorithm import hand_links
        from graspbench.robots import collision

        geoms = {g.name: g for g in collision.link_geometries(robot, robot.q0, hand_links(robot))}
        bounds = np.array(
            [
                geoms[name].obj.set_pose(pose, check=False).world_bounds()
                for name, pose in _hand_from_palm(robot, style)
            ]
        )
        _HAND_BOXES[key] = (bounds[:, 0], bounds[:, 1])
    return _HAND_BOXES[key]


def offset_half(palm_offset: Any) -> FloatArray:
    """``planner.palm_offset`` as the (3,) half-widths [m] of Algorithm 1's dp_p box (GRC x, y, z).

    One number is the same half-width along all three axes.
    """
    return np.broadcast_to(np.asarray(palm_offset, dtype=float), (3,))


def _hand_clear(
    robot: Any, cand: PalmCandidate, environment: Sequence[Any], palm_offset: Sequence[float]
) -> bool:
    """Whether the hand of a nominal pose is clear of the environment at some palm offset.

    Tried: the nominal pose, then the pose moved to each face centre of Algorithm 1's dp_p box
    (``palm_offset`` half-widths [m] along the GRC's x, y, z), first clear one wins.
    """
    half = offset_half(palm_offset)
    shifts = [np.zeros(3)] + [s * half[k] * np.eye(3)[k] for k in range(3) for s in (1, -1)]
    rot = cand.grc_pose[:3, :3]
    for dp in shifts:
        pose = cand.palm_pose.copy()
        pose[:3, 3] -= rot @ dp  # as Algorithm 1 moves the palm by dp_p
        if hand_in_environment(robot, cand.match.style, pose, environment) is None:
            return True
    return False


def _body_in_environment(robot: Any, q: FloatArray, level: str, environment: Sequence[Any]) -> bool:
    """Whether a link the level moves, not of the hand, touches the environment at ``q``.

    As Algorithm 1 tests every palm pose it reaches (an arm that reaches into a fridge through
    its side wall rejects every attempt of the candidate); the hand is screened before the IK,
    at the palm offsets Algorithm 1 samples (:func:`_hand_clear`).
    """
    if not environment:
        return False
    from graspbench.planner.algorithm import hand_links, links_in_environment, moving_links

    hand = set(hand_links(robot))
    body = [lk for lk in moving_links(robot, level) if lk not in hand]
    return links_in_environment(robot, np.asarray(q), body, list(environment)) is not None


def _reach_clear(
    robot: Any,
    level: str,
    q_init: FloatArray,
    palm_pose: FloatArray,
    environment: Sequence[Any],
    restarts: int,
) -> ReachResult | None:
    """The whole-body IK of ``palm_pose`` with the body kept off the environment, or None.

    For a nominal pose whose free IK answer puts a body link in the environment: the whole
    body can often reach the same palm pose another way (at a low fridge shelf the free answer
    squats little and lifts the elbow into the ceiling, or swings the forearm through the side
    wall, where a deeper squat or a turn of the pelvis leaves the links inside the compartment).
    The IK is solved again from ``q_init`` with the environment as a constraint of every step
    (:func:`graspbench.planner.wholebody.reach` with ``environment``: each body link the level
    moves may approach an environment object only down to a clearance), and kept if it
    reaches the pose with no moving body link touching the environment. None at the arm level
    (the arm's IK has no such constraint) or when it does not.
    """
    if level == "arm" or not environment:
        return None
    r = reach(robot, level, q_init, palm_pose, restarts=restarts, max_iterations=60,
              environment=environment)  # fmt: skip
    if not r.success or _body_in_environment(robot, r.q, level, environment):
        return None
    return r


_REACH: dict[str, tuple[str, float]] = {}


def arm_reach(robot: Any, samples: int = 400, seed: int = 0) -> tuple[str, float]:
    """(shoulder frame, largest shoulder-to-wrist distance [m]) over random arm configurations.

    A palm pose whose wrist is farther than that from the shoulder is skipped without an IK.
    """
    if robot.name in _REACH:
        return _REACH[robot.name]
    jid = robot.model.getJointId(robot.arm_joints[0])
    shoulder = next(f.name for f in robot.model.frames if f.parentJoint == jid)
    rng = np.random.default_rng(seed)
    far = 0.0
    for _ in range(samples):
        q = robot.random_configuration(rng, robot.arm_joints)
        poses = robot.frame_poses(q, [shoulder, robot.hand_base])
        far = max(
            far, float(np.linalg.norm(poses[robot.hand_base][:3, 3] - poses[shoulder][:3, 3]))
        )
    _REACH[robot.name] = (shoulder, far)
    return _REACH[robot.name]


def palm_candidates(
    robot: Any,
    matches: Sequence[StyleMatch],
    boxes_world: Sequence[OCP],
    q_init: FloatArray,
    level: str = "arm",
    *,
    cost_weight: float = 10.0,
    limit: int | None = None,
    per_style: int | None = None,
    screen: int = 24,
    group_miss: float = 0.05,
    environment: Sequence[Any] = (),
    palm_offset: Sequence[float] = (0.0, 0.0, 0.0),
    deferred: list[PalmCandidate] | None = None,
    poses: Sequence[PalmCandidate] | None = None,
    screened: list[PalmCandidate] | None = None,
) -> list[PalmCandidate]:
    """Nominal palm poses where the IK at ``level`` solves, best first.

    The nominal poses of all matches are visited by increasing eq. (3) cost; those whose wrist
    is out of the arm's reach (arm level) are skipped, the IK is solved for at most ``screen``
    (region, face, rotation) groups (see the code comment), and the solved ones are ranked by
    wrist-joint norm + ``cost_weight`` * (cost + fit).

    Parameters
    ----------
    robot : the robot.
    matches : style / box pairs from :func:`graspbench.planner.selection.select_styles`.
    boxes_world : the OCPs in the world frame, indexed by region.
    q_init : (nq,) initial configuration of the IK.
    level : fallback level (``arm``, ``waist`` or ``squat``).
    cost_weight : weight [rad/m] of eq. (3)'s cost (plus the fit) against the wrist norm.
    limit : keep at most this many candidates.
    per_style : keep at most this many candidates of each style.
    screen : solve the IK for at most this many (region, face, rotation) groups.
    group_miss : skip a group whose first IK misses by more than this [m].
    environment : collision objects of the environment (world frame); a nominal pose where the
        hand in the style's posture touches one of them is dropped before its IK
        (:func:`hand_in_environment`) unless it is clear at one of the face centres of the
        ``palm_offset`` box (Algorithm 1's dp_p half-widths [m]), and so is an IK answer where a
        link the level moves touches the environment, unless a style's slots (``per_style``,
        ``limit``) stay empty without it: then, in eq. (3) order, such a pose is solved again
        with the environment as a constraint of the whole-body IK (:func:`cleared_candidates`;
        such a candidate has ``avoid`` set).
    deferred : a list to receive those poses instead (the free candidates alone are returned):
        the planner tries the free ones first and :func:`cleared_candidates` only after them.
    poses : the nominal poses to visit, in this order, instead of those of ``matches`` by eq.
        (3), already screened for the hand (the turned poses of
        :func:`graspbench.planner.turns.turned_candidates`).
    screened : a list to receive the nominal poses dropped because the hand stands in the
        environment at every palm offset tried (:func:`_hand_clear`; not with ``poses``).
    """
    if poses is None:
        room = float(offset_half(palm_offset)[2])
        nominal = [c for m in matches for c in nominal_poses(m, boxes_world[m.ocp.region], room)]
        nominal.sort(key=lambda c: c.match.cost + c.fit)
        clear = [_hand_clear(robot, c, environment, palm_offset) for c in nominal]
        if screened is not None:
            screened.extend(c for c, ok in zip(nominal, clear, strict=True) if not ok)
        nominal = [c for c, ok in zip(nominal, clear, strict=True) if ok]
    else:  # screened by their maker (turns.turned_candidates), once for every level
        nominal = list(poses)
    reach_check = None
    if not robot.floating and level == "arm":
        shoulder, far = arm_reach(robot)
        base_from_palm = np.linalg.solve(
            robot.frame_pose(robot.q0, robot.palm_frame),
            robot.frame_pose(robot.q0, robot.hand_base),
        )
        origin = robot.frame_pose(q_init, shoulder)[:3, 3]
        reach_check = (origin, far, base_from_palm)
    # poses of one (region, face, rotation) differ by a few cm: the first (lowest cost) is
    # solved from q_init, the others from its solution; a group whose first IK misses by more
    # than `group_miss` [m] is skipped
    groups: dict[tuple[int, int, int, tuple[float, float], float], ReachResult | None] = {}
    effort = 0 if level == "arm" else 1  # the whole body has more joints to start from
    found: list[PalmCandidate] = []
    blocked: list[PalmCandidate] = []
    solved = 0
    for cand in nominal:
        if reach_check is not None:
            origin, far, base_from_palm = reach_check
            wrist = (cand.palm_pose @ base_from_palm)[:3, 3]
            if np.linalg.norm(wrist - origin) > far:
                continue
        key = cand.group
        if key in groups:
            head = groups[key]
            if head is None:
                continue
            r = reach(robot, level, head.q, cand.palm_pose, restarts=0, max_iterations=60)
        else:
            if solved >= screen:
                continue
            solved += 1
            r = reach(robot, level, q_init, cand.palm_pose, restarts=effort, max_iterations=60)
            groups[key] = r if (r.success or r.position_error < group_miss) else None
        if not r.success:
            continue
        if _body_in_environment(robot, r.q, level, environment):
            blocked.append(cand)
            continue
        found.append(_ranked(cand, r, robot, cost_weight))
    kept = _best(found, per_style, limit)
    if deferred is not None:
        deferred.extend(blocked)
        return kept
    more = cleared_candidates(
        robot, blocked, kept, level, q_init, cost_weight=cost_weight, limit=limit,
        per_style=per_style, environment=environment,
    )  # fmt: skip
    return _best(kept + more, per_style, limit)


def cleared_candidates(
    robot: Any,
    blocked: Sequence[PalmCandidate],
    kept: Sequence[PalmCandidate],
    level: str,
    q_init: FloatArray,
    *,
    cost_weight: float = 10.0,
    limit: int | None = None,
    per_style: int | None = None,
    environment: Sequence[Any] = (),
    missed: set[tuple[str, Any]] | None = None,
) -> list[PalmCandidate]:
    """Blocked nominal poses reached again clear of the environment, for the slots left empty.

    ``blocked``: poses (in eq. (3) order) whose free IK answer at ``level`` puts a moving body
    link in the environment (:func:`palm_candidates` with ``deferred``); ``kept``: the level's
    candidates. Each blocked pose of a style with fewer than ``per_style`` candidates, while
    there are fewer than ``limit`` in all, is solved again with the environment as a constraint
    of the whole-body IK (:func:`_reach_clear`), once per (style kind, region, face, rotation)
    group whose solve fails (the sizes of a kind put the palm within a few mm of one another;
    kinds differ by their GRCdes offsets, a pinch's palm 25 mm higher and 25 mm back from an
    envelope's on heldout4 21_roll_shelf070, so one kind's failure says nothing of another's).
    A scene with enough free approaches is planned as without it. Returned: the new candidates
    (``avoid`` set), best first. ``missed``: the (kind, group) keys whose solve failed, shared
    with a later call on the same level (filled in; a group that failed is not solved again).
    """
    effort = 0 if level == "arm" else 1
    found = list(kept)
    now = _best(found, per_style, limit)
    missed = set() if missed is None else missed
    for cand in blocked:
        style = cand.match.style.name
        full = per_style is not None and sum(c.match.style.name == style for c in now) >= per_style
        key = (cand.match.style.kind, cand.group)
        if full or key in missed or (limit is not None and len(now) >= limit):
            continue
        r = _reach_clear(robot, level, q_init, cand.palm_pose, environment, effort)
        if r is None:
            missed.add(key)
        else:
            found.append(_ranked(cand, r, robot, cost_weight, avoid=True))
            now = _best(found, per_style, limit)
    return [c for c in now if c.avoid]


def _ranked(
    cand: PalmCandidate, r: ReachResult, robot: Any, cost_weight: float, avoid: bool = False
) -> PalmCandidate:
    """``cand`` with its IK answer, wrist norm and ranking score (:func:`palm_candidates`)."""
    w = wrist_norm(robot, r.q)
    score = w + cost_weight * (cand.match.cost + cand.fit)
    return replace(cand, reach=r, wrist=w, score=score, avoid=avoid)


def _best(
    found: Sequence[PalmCandidate], per_style: int | None, limit: int | None
) -> list[PalmCandidate]:
    """The best-scored candidates, at most ``per_style`` of each style and ``limit`` in all."""
    ordered = sorted(found, key=lambda c: c.score)
    if per_style is not None:
        seen: dict[str, int] = {}
        kept = []
        for c in ordered:
            n = seen.get(c.match.style.name, 0)
            if n < per_style:
                kept.append(c)
                seen[c.match.style.name] = n + 1
        ordered = kept
    return ordered if limit is None else ordered[:limit]
