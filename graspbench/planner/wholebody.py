"""Whole-body fallback of the seed (sec. 3.4): arm, then waist, then squat.

Each level is a joint list for the inverse kinematics of the palm: ``arm`` uses the arm alone
(or the six free coordinates of a floating hand); ``waist`` adds the torso's twist and bend
joints; ``squat`` adds the legs, so the pelvis moves: down (the robot squats, which lowers the
shoulder, the seed's dp_s), forward, sideways and about the vertical (it leans and turns on its
legs), with both feet where they stand. The whole-body levels keep the robot statically
balanced, with the grasped object's mass at its centre of mass (a constraint of the IK,
:func:`graspbench.robots.ik.whole_body_ik`). The planner tries every palm candidate at one level
before it moves to the next; :func:`unreached` says, measured, which limit stopped the body.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from graspbench.exceptions import ConfigError

FloatArray = NDArray[np.float64]

LEVELS = ("arm", "waist", "squat")


@dataclass(frozen=True)
class ReachResult:
    """The IK answer of one fallback level.

    Attributes
    ----------
    success : whether the palm reached the target pose.
    q : (nq,) configuration (couplings applied).
    position_error, rotation_error : residuals [m], [rad].
    squat : pelvis drop [m] below the standing posture (``robot.q0``), >= 0.
    balance_margin : centre of mass (object included) inside the soles' polygon [m]
        (None for robots without feet or at the arm level).
    limit : which limit stopped a failed whole-body IK, measured ("" unless diagnosed).
    """

    success: bool
    q: FloatArray
    position_error: float
    rotation_error: float
    squat: float = 0.0
    balance_margin: float | None = None
    limit: str = ""


def levels_for(robot: Any, requested: list[str] | tuple[str, ...]) -> list[str]:
    """The fallback levels that apply to ``robot`` (no torso: no waist; floating: arm only)."""
    bad = [lv for lv in requested if lv not in LEVELS]
    if bad:
        raise ConfigError(f"planner.fallbacks: {bad} not in {list(LEVELS)}")
    out = []
    for lv in requested:
        if lv != "arm" and (robot.floating or not robot.torso_joints):
            continue
        out.append(lv)
    return out


_MASSES: dict[str, float] = {}


def payload_of(cfg: dict[str, Any], object_pose: FloatArray) -> tuple[float, FloatArray]:
    """The grasped object as a balance payload: ``(mass [kg], centre of mass (3,) [m])``.

    The mass is the scenario's ``object.mass`` or, when that is null, the object's own; the
    centre of mass is the object frame's origin (every object's frame sits at it).
    """
    mass = cfg["object"].get("mass")
    if mass is None:
        name = str(cfg["object"]["name"])
        if name not in _MASSES:
            from graspbench import objects

            _MASSES[name] = float(objects.load(name).mass)
        mass = _MASSES[name]
    return float(mass), np.asarray(object_pose, dtype=float)[:3, 3].copy()


def squat_depth(robot: Any, q: FloatArray) -> float:
    """Pelvis drop [m] of ``q`` below the standing posture ``robot.q0`` (0 without legs)."""
    if robot.floating or not robot.leg_joints or not robot.model.existJointName("root_joint"):
        return 0.0
    iz = int(robot.model.idx_qs[robot.model.getJointId("root_joint")]) + 2
    return max(0.0, float(robot.q0[iz] - np.asarray(q)[iz]))


def reach(
    robot: Any,
    level: str,
    q_init: FloatArray,
    palm_pose: FloatArray,
    *,
    restarts: int = 4,
    seed: int = 0,
    max_iterations: int = 100,
    payload: tuple[float, FloatArray] | None = None,
    diagnose: bool = False,
    environment: Sequence[Any] = (),
) -> ReachResult:
    """Solve the palm IK at one fallback level.

    Parameters
    ----------
    robot : a :class:`graspbench.robots.Robot`.
    level : one of :data:`LEVELS`.
    q_init : (nq,) initial configuration.
    palm_pose : (4, 4) target pose of the palm frame in the world.
    restarts, seed : seeded random restarts of the IK.
    max_iterations : iterations of each IK attempt.
    payload : ``(mass [kg], point (3,) [m])``: the grasped object, for the balance.
    diagnose : measure which limit stopped a failed whole-body IK (``limit``).
    environment : collision objects (world frame) that the whole-body levels keep the body's
        links clear of, as constraints of the IK (the hand's links and those fixed to the palm
        excepted: the palm pose places them); none by default (the planner rejects answers
        that touch the environment instead).
    """
    from graspbench.robots import ik

    if level == "arm":
        r = ik.arm_ik(
            robot, q_init, palm_pose, restarts=restarts, seed=seed, max_iterations=max_iterations
        )
        q = np.asarray(r.q)
        return ReachResult(
            bool(r.success), q, float(r.position_error), float(r.rotation_error),
            squat_depth(robot, q),
        )  # fmt: skip
    if level not in LEVELS:
        raise ConfigError(f"fallback level {level!r} not in {list(LEVELS)}")
    r = ik.whole_body_ik(
        robot,
        q_init,
        palm_pose,
        use_torso=True,
        use_squat=level == "squat",
        restarts=restarts,
        seed=seed,
        max_iterations=max_iterations,
        payload=payload,
        diagnose=diagnose,
        environment=environment,
        avoid_links=body_links(robot, level) if environment else (),
    )
    return ReachResult(
        bool(r.success),
        np.asarray(r.q),
        float(r.position_error),
        float(r.rotation_error),
        float(r.extras["squat_depth"]),
        float(r.extras["balance_margin"]),
        str(r.extras.get("limit", "")),
    )


def body_links(robot: Any, level: str) -> list[str]:
    """The links a level's joints move, less the hand's and those fixed to the palm."""
    from graspbench.planner.algorithm import hand_links, moving_links

    hand = set(hand_links(robot))
    wrist = robot.model.getJointId(robot.arm_joints[-1]) if robot.arm_joints else -1
    fixed = {robot.model.frames[g.parentFrame].name for g in robot.geometry.geometryObjects
             if g.parentJoint == wrist}  # fmt: skip
    return [lk for lk in moving_links(robot, level) if lk not in hand and lk not in fixed]


def unreached(
    robot: Any,
    level: str,
    q_init: FloatArray,
    matches: list[Any],
    boxes_world: list[Any],
    payload: tuple[float, FloatArray] | None = None,
    tries: int = 3,
    environment: Sequence[Any] = (),
) -> str:
    """Which limit keeps the body from the nominal palm poses at ``level``, measured.

    The ``tries`` nominal palm poses of lowest eq. (3) cost (plus fit) are solved with the
    diagnosis on (:func:`graspbench.robots.ik.whole_body_ik`). A pose reached with the body
    (any link the level moves, the hand included) touching the ``environment`` is a collision.
    Returned: the text for the pose the palm came nearest to (a collision counts as reached),
    or "" if the level has no whole-body IK or a pose is reached free of the environment.

    Parameters
    ----------
    matches : style / box pairs (:func:`graspbench.planner.selection.select_styles`).
    boxes_world : the OCPs in the world frame, indexed by region.
    environment : collision objects of the environment (world frame).
    """
    from graspbench.planner.palm import nominal_poses
    from graspbench.robots import collision

    if level == "arm" or robot.floating or not robot.torso_joints:
        return ""
    nominal = [c for m in matches for c in nominal_poses(m, boxes_world[m.ocp.region])]
    nominal.sort(key=lambda c: c.match.cost + c.fit)
    best: ReachResult | None = None
    hit: tuple[str, str] | None = None
    for cand in nominal[:tries]:
        r = reach(robot, level, q_init, cand.palm_pose, restarts=2, payload=payload, diagnose=True)
        if r.success:
            hit = collision.touching(robot, _in_style(robot, r.q, cand), list(environment))
            if hit is None:
                return ""
            continue
        if best is None or r.position_error < best.position_error:
            best = r
    if hit is not None:
        return f"at the {level} level, collision: the {hit[0]} touches {hit[1]} at the palm pose"
    return "" if best is None else f"at the {level} level, {best.limit}"


def _in_style(robot: Any, q: FloatArray, cand: Any) -> FloatArray:
    """``q`` with the hand in the candidate style's reference posture (as Algorithm 1 sets it)."""
    posture = cand.match.style.posture
    out = np.asarray(q, dtype=float).copy()
    out[robot.q_indices(list(posture))] = list(posture.values())
    return np.asarray(robot.apply_couplings(out))


def wrist_norm(robot: Any, q: FloatArray) -> float:
    """Norm of the wrist joint angles [rad]: the last three arm joints (0 for a floating hand)."""
    if robot.floating or len(robot.arm_joints) < 3:
        return 0.0
    idx = robot.q_indices(robot.arm_joints[-3:])
    return float(np.linalg.norm(np.asarray(q)[idx]))
