"""Palm poses turned about a body of revolution (the planner's turned round).

A body of revolution (the OCP's ``axis_of_revolution``) has no orientation of its own about its
axis: its box, turned about the axis by any angle, bounds it as well (the section is round), so
the palm may approach it from any direction across the axis, from above, from the side and
every angle between, and the fingers then close across the axis exactly as on a box face. The
box's own faces offer four of those directions (one every quarter turn); :func:`turned_poses`
offers the approaches between them, ``AXIS_STEPS`` per quarter turn.

A palm turned about its own approach by an angle ``psi`` other than the box's quarter turns
closes its opposition axis at ``psi`` from the across-axis direction. On a round section the
surface normals stay across the axis wherever the fingers touch, so the push along the
opposition axis leans ``psi`` off the inward normal: within the friction cone while
``tan psi <= mu``. The turned poses take ``psi`` in ``[-atan mu, atan mu]`` (``PSI_STEPS`` a side),
and the section's chord along the turned opposition axis, ``D / cos psi``, must fit GRCmax and
reach GRCmin as the box's extent does (:func:`graspbench.planner.palm.nominal_poses`).

Why (2026-12-23, lying rolls and capsules on fridge shelves, the axis pointing into the
fridge): the HDH hand's opposition axis is its forearm's (the wrist 0.21 m and the elbow 0.47
m behind GRCdes along it, the wrist's side bend ``arm_right_7`` at most 0.70 rad), so across
a roll that points into the fridge the box's rotations put the forearm across the
compartment, where the elbow meets the ceiling or a wall; turned by ``psi`` the forearm leans
towards the fridge's front. Which of the turned poses the arm reaches is the whole-body IK's
to find; they are offered fewest forearm links in the environment first, the wrist straight
(:func:`by_forearm`). Only after every other round found no grasp
(:func:`graspbench.planner.planner._rounds`), and only where the environment stopped some
attempt before (:func:`stopped_by_environment`), so no plan found without them changes.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import replace
from typing import Any

import numpy as np
import trimesh
from numpy.typing import NDArray

from graspbench.planner.ocp import OCP
from graspbench.planner.palm import (
    PalmCandidate,
    _hand_clear,
    nominal_poses,
    offset_half,
    pitched_poses,
)
from graspbench.planner.selection import StyleMatch
from graspbench.planner.styles import _FINGER_Y

FloatArray = NDArray[np.float64]

#: approach directions offered per quarter turn about the axis of revolution (the box's own
#: face and the turns between, every 15 degrees)
AXIS_STEPS = 6
#: turns of the opposition axis about the approach on each side of the box's, up to atan(mu)
PSI_STEPS = 3


def _turn(angle: float, axis: FloatArray) -> FloatArray:
    return np.asarray(trimesh.transformations.rotation_matrix(angle, axis)[:3, :3], dtype=float)


def turned_poses(
    match: StyleMatch, box: OCP, friction: float, room: float = 0.0
) -> list[PalmCandidate]:
    """Palm poses across a body of revolution's axis, turned about it and about the approach.

    For each turn ``theta = j * 90 / AXIS_STEPS`` degrees (``j = 0 .. AXIS_STEPS - 1``) of
    ``box`` (world frame) about its ``axis_of_revolution``, the nominal poses
    (:func:`~graspbench.planner.palm.nominal_poses`, every face of the turned box) whose approach
    and opposition axes both lie across the axis, each turned about its approach by ``psi``
    in ``k / PSI_STEPS * atan(friction)`` (``k = -PSI_STEPS .. PSI_STEPS``), less the box's
    own poses (``theta = psi = 0``). A turned opposition axis must find the round section's
    extent along it within GRCmax and beyond GRCmin: ``D / cos psi`` at every spread ``s``
    across it, centred ``s tan psi`` off the thumb's line, so ``D / cos psi + s_max |tan psi|``
    with ``s_max`` the style's farthest finger from the thumb's plane (the reference spread,
    ``styles._FINGER_Y``). ``[]`` for a box that
    is not a body of revolution. Each candidate's ``turn`` is ``(theta, psi)`` [rad].
    ``room``: Algorithm 1's dp_p half-width along the approach [m] (``nominal_poses``).
    """
    axis = box.axis_of_revolution
    if axis is None:
        return []
    a = np.asarray(axis, dtype=float)
    style = match.style
    gmax, gmin = style.grc_max.edges, style.grc_min.edges
    grc_from_palm = np.linalg.inv(style.grc_des.pose)
    limit = math.atan(friction)
    spread = max((abs(_FINGER_Y.get(c.finger, 0.0)) for c in style.contacts), default=0.0)
    psis = [k / PSI_STEPS * limit for k in range(-PSI_STEPS, PSI_STEPS + 1)]
    out = []
    for j in range(AXIS_STEPS):
        theta = j * 0.5 * math.pi / AXIS_STEPS
        turned = replace(box, rotation=_turn(theta, a) @ box.rotation, free=(True,) * 6)
        for cand in nominal_poses(match, turned, room):
            rot = cand.grc_pose[:3, :3]
            if abs(float(rot[:, 2] @ a)) > 0.5 or abs(float(rot[:, 0] @ a)) > 0.5:
                continue  # the approach or the opposition along the axis
            chord = float(box.edges[1])  # the round section's diameter
            for psi in psis:
                if j == 0 and psi == 0.0:
                    continue  # the box's own pose (an earlier round's)
                # across the turned opposition the section spans D / cos psi at every spread
                # s, its middle shifted by s tan psi: the hand opens from the thumb (s = 0) to
                # the farthest finger's side
                width = chord / math.cos(psi) + spread * abs(math.tan(psi))
                if not gmin[0] < width < gmax[0]:
                    continue
                grc = cand.grc_pose.copy()
                grc[:3, :3] = _turn(psi, rot[:, 2]) @ rot
                out.append(
                    replace(cand, grc_pose=grc, palm_pose=grc @ grc_from_palm, turn=(theta, psi))
                )
    return out


_FOREARM: dict[str, list[tuple[Any, FloatArray]]] = {}


def _forearm(robot: Any) -> list[tuple[Any, FloatArray]]:
    """(collision geometry, its pose in the palm frame) of each forearm link, the wrist straight.

    The forearm: the arm's links that its elbow (the fourth joint from the end) carries, less
    the hand's, at the rest posture with the wrist's three joints at zero.
    """
    if robot.name not in _FOREARM:
        from graspbench.planner.algorithm import carried_by, hand_links, moving_links
        from graspbench.robots import collision

        hand = set(hand_links(robot))
        arm = [lk for lk in moving_links(robot, "arm") if lk not in hand]
        links = carried_by(robot, arm, robot.arm_joints[-4])
        q = robot.q0.copy()
        q[robot.q_indices(robot.arm_joints[-3:])] = 0.0
        palm_inv = np.linalg.inv(robot.frame_pose(q, robot.palm_frame))
        _FOREARM[robot.name] = [  # private objects: the link cache's are not moved here
            (replace(g, obj=_copy(g.obj)), palm_inv @ g.pose)
            for g in collision.link_geometries(robot, q, links)
        ]
    return _FOREARM[robot.name]


def _copy(obj: Any) -> Any:
    """A collision object of its own (fcl objects not shared) with ``obj``'s shape and pose."""
    from graspbench.robots.collision import CollisionObject

    return CollisionObject(obj.kind, obj.mesh, obj.pose.copy(), dict(obj.params), obj.name,
                           obj.geometry)  # fmt: skip


def forearm_in_environment(robot: Any, palm_pose: FloatArray, environment: Sequence[Any]) -> int:
    """How many forearm links touch ``environment`` with the palm at ``palm_pose``, wrist straight.

    The forearm's links (:func:`_forearm`) placed where a straight wrist puts them behind the
    palm (python-fcl, as :func:`graspbench.planner.palm.hand_in_environment` places the hand).
    """
    from graspbench.robots import collision

    hits = 0
    for g, pose in _forearm(robot):
        g.obj.set_pose(palm_pose @ pose, check=False)
        hits += any(collision.collide(g.obj, e) for e in environment)
    return hits


def by_forearm(
    robot: Any, cands: Sequence[PalmCandidate], environment: Sequence[Any]
) -> list[PalmCandidate]:
    """``cands`` ordered by how many forearm links a straight wrist puts in the environment.

    Fewest first (:func:`forearm_in_environment`), ties in eq. (3)'s order (cost plus fit):
    the wrist can bend (``arm_right_6`` 1.40 rad, ``arm_right_7`` 0.70 rad on TALOS), so a
    forearm in the environment at a straight wrist does not rule a pose out, but a pose whose
    straight forearm already leaves the compartment is the likelier to be reached clear. A
    priority, not a filter; measured against eq. (3)'s order alone (2026-12-23, socp): the
    poses the constrained IK reaches clear rank 8th and 5th of 130 (face, rotation, turn)
    groups on heldout6 37_capsule_lying_shelf049 (7th and 15th by eq. 3), and the four
    scenes the round plans plan in both orders (24_capsule_lying_shelf080 pose 1 at the waist
    level in 8.4 s CPU in this one, at the squat level in 16.4 s by eq. 3).
    """
    if robot.floating or len(robot.arm_joints) < 4 or not environment:
        return sorted(cands, key=lambda c: c.match.cost + c.fit)
    hits = [forearm_in_environment(robot, c.palm_pose, environment) for c in cands]
    order = sorted(range(len(cands)), key=lambda i: (hits[i], cands[i].match.cost + cands[i].fit))
    return [cands[i] for i in order]


def turned_candidates(
    robot: Any,
    matches: Sequence[StyleMatch],
    boxes_world: Sequence[OCP],
    friction: float,
    environment: Sequence[Any],
    palm_offset: Sequence[float],
) -> list[PalmCandidate]:
    """The turned round's nominal poses: :func:`turned_poses` of every match, the hand clear.

    Kept where the hand in the style's posture is clear of ``environment`` at the nominal pose
    or at a face centre of Algorithm 1's dp_p box (``palm_offset`` half-widths [m];
    :func:`graspbench.planner.palm.palm_candidates` screens the box's own poses so), ordered
    by :func:`by_forearm`. ``boxes_world``: the OCPs in the world frame, indexed by region;
    ``friction``: the contacts' mu.
    """
    room = float(offset_half(palm_offset)[2])
    poses = [c for m in matches for c in turned_poses(m, boxes_world[m.ocp.region], friction, room)]
    return _screened(robot, poses, environment, palm_offset)


def pitched_candidates(
    robot: Any,
    matches: Sequence[StyleMatch],
    boxes_world: Sequence[OCP],
    environment: Sequence[Any],
    palm_offset: Sequence[float],
) -> list[PalmCandidate]:
    """The pitched round's nominal poses: :func:`~graspbench.planner.palm.pitched_poses`.

    Of every match, kept where the hand in the style's posture is clear of ``environment`` at
    the nominal pose or at a face centre of Algorithm 1's dp_p box (``palm_offset``), ordered
    by :func:`by_forearm` as the turned round's (:func:`turned_candidates`).
    """
    poses = [c for m in matches for c in pitched_poses(m, boxes_world[m.ocp.region])]
    return _screened(robot, poses, environment, palm_offset)


def _screened(
    robot: Any,
    poses: Sequence[PalmCandidate],
    environment: Sequence[Any],
    palm_offset: Sequence[float],
) -> list[PalmCandidate]:
    """``poses`` whose hand is clear of ``environment`` at some dp_p offset, by :func:`by_forearm`.

    The later rounds' screen (:func:`turned_candidates`, :func:`pitched_candidates`), once for
    every level: :func:`graspbench.planner.palm._hand_clear` at ``palm_offset``.
    """
    clear = [c for c in poses if _hand_clear(robot, c, environment, palm_offset)]
    return by_forearm(robot, clear, environment)


#: the counters of an environment that stopped an attempt, a finger sample or a nominal pose
ENVIRONMENT_STOPS = ("rejected_environment", "finger_in_environment", "blocked_by_environment")


def stopped_by_environment(counts: Mapping[str, int], screened: bool = False) -> bool:
    """Whether the environment stopped some of the box's own palm poses.

    ``counts``: the scene's counters. True when the environment stopped something: an attempt
    of Algorithm 1 (``rejected_environment``), a finger sample that closed into it
    (``finger_in_environment``), or a nominal pose whose free IK answer put a moving body link
    in it (``blocked_by_environment``). The turned and pitched rounds are offered only then:
    turning the palm changes where the arm, the hand and the fingers' wrap stand against the
    environment; an object the IK does not reach at all (too far) is not reached turned.

    Other rejections alongside no longer keep them out (2026-12-23 evening). The earlier rule
    asked that nothing else had stopped an attempt, on the reading that the fingers close on
    the same round section at every turn; but the table or shelf does not turn with the palm,
    and of the 33 seen poses that failed, offering the rounds wherever some attempt met the
    environment planned six: a lying roll on a table whose envelope thumb closed into the table
    top (heldout10 11_roll_table083 p0 and p1, turned, envelope4), lying rolls on shelves
    (heldout10 12_roll_shelf101 p1, heldout9 21_roll_shelf114 p1, heldout6 27_roll_shelf110
    p0) and heldout7 03_prism8_shelf053 p1 (pitched), each with fingers that also failed.

    ``screened``: a nominal pose the hand screen dropped before any IK
    (``screened_by_environment``, :func:`graspbench.planner.palm.palm_candidates`) counts as
    stopped by the environment too (the pitched round's rule: a small box on a high table
    offers no pose at all, every side approach putting the hand in the table top).
    """
    met = sum(counts.get(k, 0) for k in ENVIRONMENT_STOPS)
    if screened:
        met += counts.get("screened_by_environment", 0)
    return met > 0
