"""Whole-body fallback of the seed (sec. 3.4): arm, then waist, then squat.

Each level is a joint list for the inverse kinematics of the palm: ``arm`` uses the arm alone
(or the six free coordinates of a floating hand); ``waist`` adds the torso's twist and bend
joints; ``squat`` adds the virtual joint that moves the shoulder height (the robot squats; the
IK's ``extras`` give the depth). That joint is the seed's dp_s (its vertical component, the only
one the seed varies): the IK chooses it, from seeded random restarts. The planner tries every
palm candidate at one level before it moves to the next.
"""

from __future__ import annotations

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
    squat : shoulder lowering of the virtual joint [m] (0 unless ``squat``).
    """

    success: bool
    q: FloatArray
    position_error: float
    rotation_error: float
    squat: float = 0.0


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


def reach(
    robot: Any,
    level: str,
    q_init: FloatArray,
    palm_pose: FloatArray,
    *,
    restarts: int = 4,
    seed: int = 0,
    max_iterations: int = 100,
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
    """
    from graspbench.robots import ik

    if level == "arm":
        r = ik.arm_ik(
            robot, q_init, palm_pose, restarts=restarts, seed=seed, max_iterations=max_iterations
        )
        return ReachResult(
            bool(r.success), np.asarray(r.q), float(r.position_error), float(r.rotation_error)
        )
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
    )
    depth = float((getattr(r, "extras", None) or {}).get("squat_depth", 0.0) or 0.0)
    return ReachResult(
        bool(r.success), np.asarray(r.q), float(r.position_error), float(r.rotation_error), depth
    )


def wrist_norm(robot: Any, q: FloatArray) -> float:
    """Norm of the wrist joint angles [rad]: the last three arm joints (0 for a floating hand)."""
    if robot.floating or len(robot.arm_joints) < 3:
        return 0.0
    idx = robot.q_indices(robot.arm_joints[-3:])
    return float(np.linalg.norm(np.asarray(q)[idx]))
