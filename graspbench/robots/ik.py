"""Inverse kinematics: palm pose of the arm, fingertip positions, whole body with squatting.

- :func:`arm_ik`: damped least squares (Levenberg-Marquardt) on the 6-D pose error
  ``log6(oMf^-1 T)`` with joint limits (clamped steps) and seeded random restarts.
- :func:`finger_ik`: a fingertip (or any point of a finger link) to a position, with the coupled
  distal joint and joint limits: a casadi NLP solved with Ipopt whose kinematics come from the
  hand's URDF through adam-robotics (casadi-symbolic), or ``method="dls"`` (damped least
  squares on pinocchio's Jacobian with the couplings folded in).
- :func:`whole_body_ik`: the arm plus the torso joints (twist, bend) plus a virtual
  shoulder-height joint (the pelvis height: a squat), then leg joint angles that keep both feet
  where they were on the floor.

Every result is an :class:`IKResult` whose ``q`` has the couplings applied and lies within the
joint limits.
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from graspbench.exceptions import ModelError
from graspbench.robots import balance
from graspbench.robots.collision import check_pose

FloatArray = NDArray[np.float64]


@dataclass
class IKResult:
    """Result of an IK solve.

    Attributes
    ----------
    success : bool
        Errors within the requested tolerances (and, for the whole body, feet on the floor).
    q : ndarray, shape (nq,)
        Best configuration found (within joint limits, couplings applied).
    position_error : float
        [m] distance between the reached and the target position.
    rotation_error : float
        [rad] angle between the reached and the target orientation (NaN when not a target).
    iterations : int
        Solver iterations (all restarts together).
    extras : dict
        Method details (restarts, squat depth, leg angles, ...).
    """

    success: bool
    q: FloatArray
    position_error: float
    rotation_error: float
    iterations: int
    extras: dict[str, Any] = field(default_factory=dict)


def _check_pose(pose: Any) -> pin.SE3:
    arr = check_pose(pose)
    return pin.SE3(arr[:3, :3], arr[:3, 3])


def _pose_errors(current: pin.SE3, target: pin.SE3) -> tuple[float, float]:
    pos = float(np.linalg.norm(current.translation - target.translation))
    rot = float(np.linalg.norm(pin.log3(current.rotation.T @ target.rotation)))
    return pos, rot


@dataclass
class _PoseTask:
    """A frame pose target over some one-dof joints (plus optional extra coordinates)."""

    robot: Any
    target: pin.SE3
    fid: int
    qidx: NDArray[np.int64]
    vidx: NDArray[np.int64]
    lo: FloatArray
    hi: FloatArray
    extra_q: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    extra_v: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, dtype=np.int64))
    extra_lo: FloatArray = field(default_factory=lambda: np.zeros(0))
    extra_hi: FloatArray = field(default_factory=lambda: np.zeros(0))

    @classmethod
    def over(cls, robot: Any, target: pin.SE3, frame: str, joints: Sequence[str]) -> _PoseTask:
        qidx = robot.q_indices(joints)
        lo, hi = robot.joint_limits
        return cls(robot, target, robot.frame_id(frame), qidx, robot.v_indices(joints),
                   lo[qidx], hi[qidx])  # fmt: skip


def _dls_pose(
    task: _PoseTask, q: FloatArray, max_iterations: int, tol_position: float, tol_rotation: float
) -> tuple[FloatArray, int, float, float]:
    """Levenberg-Marquardt on log6 with clamped steps; returns (q, iterations, pos, rot)."""
    model, data = task.robot.model, task.robot.data
    cols = np.r_[task.vidx, task.extra_v].astype(np.int64)
    n = len(task.qidx)
    q = q.copy()
    pos_err = rot_err = np.inf
    it = 0
    for it in range(1, max_iterations + 1):  # noqa: B007
        pin.framesForwardKinematics(model, data, q)
        current = data.oMf[task.fid]
        err_se3 = current.actInv(task.target)
        err = pin.log6(err_se3).vector
        pos_err, rot_err = _pose_errors(current, task.target)
        if pos_err < tol_position and rot_err < tol_rotation:
            break
        jac = pin.computeFrameJacobian(model, data, q, task.fid, pin.LOCAL)[:, cols]
        jac = pin.Jlog6(err_se3) @ jac
        lam = 1e-4 * float(err @ err) + 1e-8
        dq = np.linalg.solve(jac.T @ jac + lam * np.eye(len(cols)), jac.T @ err)
        step = float(np.max(np.abs(dq)))
        if step > 0.5:
            dq *= 0.5 / step
        q[task.qidx] = np.clip(q[task.qidx] + dq[:n], task.lo, task.hi)
        if len(task.extra_q):
            q[task.extra_q] = np.clip(q[task.extra_q] + dq[n:], task.extra_lo, task.extra_hi)
    return q, it, pos_err, rot_err


def _solve_with_restarts(
    task: _PoseTask,
    q: FloatArray,
    restarts: int,
    seed: int,
    max_iterations: int,
    tol_position: float,
    tol_rotation: float,
) -> tuple[FloatArray, float, float, int, int]:
    """DLS from ``q``, then from seeded random starts; returns (q, pos, rot, iters, attempts)."""
    rng = np.random.default_rng(seed)
    best: tuple[float, FloatArray, float, float] | None = None
    total, attempt = 0, 0
    start = q.copy()
    for attempt in range(1, restarts + 2):  # noqa: B007
        q_try, it, pe, re = _dls_pose(task, start, max_iterations, tol_position, tol_rotation)
        total += it
        score = pe + 0.1 * re
        if best is None or score < best[0]:
            best = (score, q_try, pe, re)
        if pe < tol_position and re < tol_rotation:
            break
        start = q.copy()
        start[task.qidx] = rng.uniform(np.maximum(task.lo, -np.pi), np.minimum(task.hi, np.pi))
        if len(task.extra_q):
            start[task.extra_q] = rng.uniform(task.extra_lo, task.extra_hi)
    assert best is not None
    return best[1], best[2], best[3], total, attempt


def arm_ik(
    robot: Any,
    q_init: Any,
    target_pose: Any,
    frame: str | None = None,
    joints: Sequence[str] | None = None,
    *,
    tol_position: float = 1e-4,
    tol_rotation: float = 1e-3,
    max_iterations: int = 100,
    restarts: int = 20,
    seed: int = 0,
) -> IKResult:
    """Move ``joints`` (default the arm) so that ``frame`` (default the palm) reaches a pose.

    Parameters
    ----------
    robot : Robot
    q_init : ndarray, shape (nq,)
        Start; the other joints keep their values.
    target_pose : ndarray, shape (4, 4)
        World pose for ``frame`` [m].
    frame : default ``robot.palm_frame``.
    joints : default ``robot.arm_joints`` (for ``floating_hdh`` the six palm coordinates).
    tol_position, tol_rotation : success tolerances [m], [rad].
    max_iterations : per attempt; ``restarts`` further attempts start from seeded random
        configurations of ``joints`` within their limits.

    Returns
    -------
    IKResult
        ``extras["attempts"]`` counts the attempts used.
    """
    q = robot.check_q(q_init)
    target = _check_pose(target_pose)
    frame = frame or robot.palm_frame
    names = list(joints) if joints is not None else list(robot.arm_joints)
    if not names:
        raise ModelError(f"robot {robot.name!r} has no arm joints; pass joints=[...]")
    lo_all, hi_all = robot.joint_limits
    task = _PoseTask.over(robot, target, frame, names)
    q_best, pe, re, total, attempt = _solve_with_restarts(
        task, np.clip(q, lo_all, hi_all), restarts, seed, max_iterations, tol_position,
        tol_rotation,
    )  # fmt: skip
    return IKResult(
        success=bool(pe < tol_position and re < tol_rotation),
        q=robot.apply_couplings(q_best),
        position_error=pe,
        rotation_error=re,
        iterations=total,
        extras={"attempts": attempt, "frame": frame, "joints": names},
    )


# --- finger IK --------------------------------------------------------------------------------
def _finger_variables(robot: Any, finger: str) -> tuple[list[str], FloatArray, FloatArray]:
    """Independent joints of a finger and their bounds (drivers limited by what they drive)."""
    driven = {c.joint: c for c in robot.couplings}
    joints = [j for j in robot.fingers[finger] if j not in driven]
    lo_all, hi_all = robot.joint_limits
    lo = lo_all[robot.q_indices(joints)].copy()
    hi = hi_all[robot.q_indices(joints)].copy()
    for c in robot.couplings:
        if c.driver in joints and c.ratio != 0:
            k = joints.index(c.driver)
            a = (lo_all[robot.q_index(c.joint)] - c.offset) / c.ratio
            b = (hi_all[robot.q_index(c.joint)] - c.offset) / c.ratio
            lo[k], hi[k] = max(lo[k], min(a, b)), min(hi[k], max(a, b))
    return joints, lo, hi


def _hand_urdf(robot: Any) -> tuple[str, str]:
    """URDF text of the hand alone and its root link (for adam-robotics)."""
    from graspbench.robots import model as m

    if robot.hand_base == "hdh_base":
        return m.HDH_URDF.read_text(), "hdh_base"
    if robot.hand_base == "palm_link":
        return m._erd("allegro_hand_description/urdf/allegro_right_hand.urdf").read_text(), (
            "palm_link"
        )
    raise ModelError(f"no hand URDF known for {robot.name!r}")  # pragma: no cover


@functools.cache
def _finger_solver(robot_key: str, hand_base: str, finger_joints: tuple[str, ...],
                   independent: tuple[str, ...], couplings: tuple[tuple[str, str, float, float],
                   ...], link: str, urdf: str) -> Any:  # fmt: skip
    import casadi as ca
    from adam.casadi import KinDynComputations

    try:
        kin = KinDynComputations(urdf, list(finger_joints))  # root: the URDF's root link
        fk = kin.forward_kinematics_fun(link)
    except Exception as error:  # adam raises plain exceptions for unknown links
        raise ModelError(f"adam-robotics could not build kinematics of {link!r}: {error}") from (
            error
        )
    n = len(independent)
    x = ca.SX.sym("x", n)
    target = ca.SX.sym("target", 3)
    x0 = ca.SX.sym("x0", n)
    point = ca.SX.sym("point", 3)
    full = []
    for j in finger_joints:
        if j in independent:
            full.append(x[independent.index(j)])
        else:
            c = next(c for c in couplings if c[0] == j)
            full.append(c[2] * x[independent.index(c[1])] + c[3])
    qf = ca.vertcat(*full)
    pose = fk(ca.SX.eye(4), qf)
    p = pose[:3, :3] @ point + pose[:3, 3]
    # squared error in mm^2 plus a tiny pull towards the start (picks one of many solutions)
    cost = ca.sumsqr((p - target) * 1e3) + 1e-3 * ca.sumsqr(x - x0)
    nlp = {"x": x, "p": ca.vertcat(target, x0, point), "f": cost}
    opts: dict[str, Any] = {
        "expand": True,  # SX evaluation (measured ~10-20 % faster than MX here)
        "ipopt.mu_strategy": "adaptive",  # fewer iterations on the redundant thumb
        "ipopt.print_level": 0,
        "print_time": False,
        "ipopt.sb": "yes",
        "ipopt.tol": 1e-9,
        "ipopt.acceptable_tol": 1e-7,
        "ipopt.max_iter": 100,
    }
    fname = "finger_ik_" + "".join(ch if ch.isalnum() else "x" for ch in f"{robot_key}{link}")
    solver = ca.nlpsol(fname, "ipopt", nlp, opts)
    position = ca.Function("position", [x, point], [p])
    return solver, position


def finger_ik(
    robot: Any,
    q: Any,
    finger: str,
    link: str | None = None,
    target_position: Any = None,
    *,
    point: Any = None,
    method: str = "ipopt",
    tol_position: float = 1e-4,
    max_iterations: int = 200,
    restarts: int = 2,
    seed: int = 0,
) -> IKResult:
    """Move one finger so that a point of one of its links reaches a world position.

    Parameters
    ----------
    robot : Robot
    q : ndarray, shape (nq,)
        Current configuration (fixes the hand's pose and the other fingers).
    finger : finger name (``robot.fingers``).
    link : a link of that finger or its tip frame; default the tip (``robot.tips[finger]``).
    target_position : ndarray, shape (3,)
        World position [m].
    point : ndarray, shape (3,), optional
        The point in the link frame [m] (default its origin).
    method : ``"ipopt"`` (casadi NLP, kinematics from adam-robotics) or ``"dls"``.
    tol_position : success tolerance [m].
    max_iterations : DLS iterations per attempt (Ipopt stops at 100).
    restarts : further attempts from seeded random finger configurations, made only while
        the target is not reached (an unreachable target costs ``1 + restarts`` solves).

    Returns
    -------
    IKResult
        ``rotation_error`` is NaN (no orientation target); ``extras["joints"]`` lists the
        independent joints moved; the coupled distal joint follows its driver.
    """
    qc = robot.check_q(q)
    if finger not in robot.fingers:
        raise ModelError(f"robot {robot.name!r} has no finger {finger!r}; fingers: "
                         f"{list(robot.fingers)}")  # fmt: skip
    link = link or robot.tips[finger]
    if link not in robot.links[finger] and link != robot.tips[finger]:
        raise ModelError(
            f"{link!r} is not a link of finger {finger!r}; links: "
            f"{robot.links[finger] + [robot.tips[finger]]}"
        )
    tgt = np.asarray(target_position, dtype=float)
    if tgt.shape != (3,) or not np.all(np.isfinite(tgt)):
        raise ModelError(f"target_position must be a finite (3,) vector, got {tgt!r}")
    pt = np.zeros(3) if point is None else np.asarray(point, dtype=float).reshape(3)
    joints, lo, hi = _finger_variables(robot, finger)
    qidx = robot.q_indices(joints)
    if method not in ("ipopt", "dls"):
        raise ModelError(f"finger_ik method must be 'ipopt' or 'dls', got {method!r}")
    rng = np.random.default_rng(seed)
    start = np.clip(qc[qidx], lo, hi)
    best: tuple[float, FloatArray] | None = None
    iters, status, attempt = 0, "", 0
    for attempt in range(1, restarts + 2):  # noqa: B007
        if method == "ipopt":
            x, it, status = _finger_ipopt(robot, qc, finger, link, tgt, pt, joints, start, lo, hi)
        else:
            x, it = _finger_dls(robot, qc, link, tgt, pt, joints, start, lo, hi, max_iterations)
            status = "dls"
        iters += it
        q_try = qc.copy()
        q_try[qidx] = np.clip(x, lo, hi)
        q_try = robot.apply_couplings(q_try)
        reached = robot.frame_pose(q_try, link)
        err = float(np.linalg.norm(reached[:3, :3] @ pt + reached[:3, 3] - tgt))
        if best is None or err < best[0]:
            best = (err, q_try)
        if err < tol_position:
            break
        start = rng.uniform(lo, hi)  # a fresh start: the finger may have stalled at a limit
    assert best is not None
    err, q_out = best
    return IKResult(
        success=err < tol_position,
        q=q_out,
        position_error=err,
        rotation_error=float("nan"),
        iterations=iters,
        extras={
            "joints": joints,
            "link": link,
            "method": method,
            "status": status,
            "attempts": attempt,
        },
    )


def _finger_ipopt(robot, q, finger, link, target, point, joints, x0, lo, hi):
    urdf, base = _hand_urdf(robot)
    couplings = tuple((c.joint, c.driver, c.ratio, c.offset) for c in robot.couplings)
    solver, _ = _finger_solver(
        robot.name, base, tuple(robot.fingers[finger]), tuple(joints), couplings, link, urdf
    )
    base_pose = robot.frame_pose(q, robot.hand_base)
    target_in_base = base_pose[:3, :3].T @ (target - base_pose[:3, 3])
    try:
        sol = solver(x0=x0, lbx=lo, ubx=hi, p=np.r_[target_in_base, x0, point])
    except RuntimeError as error:  # pragma: no cover - Ipopt crash
        raise ModelError(f"Ipopt failed in finger_ik: {error}") from error
    stats = solver.stats()
    return np.array(sol["x"]).reshape(-1), int(stats.get("iter_count", 0)), stats["return_status"]


def _finger_dls(robot, q, link, target, point, joints, x0, lo, hi, max_iterations):
    fid = robot.frame_id(link)
    qidx = robot.q_indices(joints)
    qc = q.copy()
    qc[qidx] = x0
    qc = robot.apply_couplings(qc)
    it = 0
    for it in range(1, max_iterations + 1):  # noqa: B007
        pose = robot.frame_pose(qc, link)
        p = pose[:3, :3] @ point + pose[:3, 3]
        err = target - p
        if np.linalg.norm(err) < 1e-10:
            break
        jac = pin.computeFrameJacobian(robot.model, robot.data, qc, fid, pin.LOCAL_WORLD_ALIGNED)
        jv = jac[:3] - _skew(pose[:3, :3] @ point) @ jac[3:]  # velocity of the offset point
        j = robot.coupled_jacobian(jv, joints)
        dq = j.T @ np.linalg.solve(j @ j.T + 1e-6 * np.eye(3), err)
        qc[qidx] = np.clip(qc[qidx] + dq, lo, hi)
        qc = robot.apply_couplings(qc)
    return qc[qidx], it


def _skew(v: FloatArray) -> FloatArray:
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


# --- whole body -------------------------------------------------------------------------------
def _root_z_index(robot: Any) -> tuple[int, int]:
    if not robot.leg_joints or not robot.model.existJointName("root_joint"):
        raise ModelError(f"whole_body_ik needs a humanoid with legs; {robot.name!r} has none")
    jid = robot.model.getJointId("root_joint")
    return int(robot.model.idx_qs[jid]) + 2, int(robot.model.idx_vs[jid]) + 2


def legs_ik(
    robot: Any, q: Any, foot_poses: dict[str, FloatArray], tol: float = 1e-6
) -> tuple[FloatArray, dict[str, float], bool]:
    """Leg joint angles that put each foot at its world pose for the pelvis pose in ``q``.

    Returns ``(q, {side: pose error}, success)``; the leg joints stay within their limits.
    """
    q = robot.check_q(q).copy()
    errors: dict[str, float] = {}
    for side, joints in robot.leg_joints.items():
        target = _check_pose(foot_poses[side])
        task = _PoseTask.over(robot, target, robot.feet[side], joints)
        q, _, pe, re = _dls_pose(task, q, 100, tol, tol)
        errors[side] = pe + re
    return q, errors, all(e < 10 * tol for e in errors.values())


@functools.cache
def _max_squat(robot_key: str, model_id: int) -> float:  # noqa: ARG001 - cache key
    from graspbench.robots.model import load

    robot = load(robot_key)
    iz, _ = _root_z_index(robot)
    feet = {s: robot.frame_pose(robot.q0, f) for s, f in robot.feet.items()}
    ok, bad = 0.0, 0.6
    for _ in range(14):  # bisection on the depth the legs can reach [m]
        mid = 0.5 * (ok + bad)
        q = robot.q0.copy()
        q[iz] -= mid
        _, _, success = legs_ik(robot, q, feet)
        ok, bad = (mid, bad) if success else (ok, mid)
    return ok


def max_squat_depth(robot: Any) -> float:
    """Deepest squat [m] below the reference pelvis height with both feet kept on the floor."""
    return _max_squat(robot.name, id(robot.model))


def whole_body_ik(
    robot: Any,
    q_init: Any,
    target_pose: Any,
    use_torso: bool = True,
    use_squat: bool = True,
    *,
    frame: str | None = None,
    tol_position: float = 1e-4,
    tol_rotation: float = 1e-3,
    max_iterations: int = 150,
    restarts: int = 20,
    seed: int = 0,
    min_balance_margin: float | None = 0.0,
) -> IKResult:
    """Palm pose IK with the arm, the torso (twist, bend) and a squat, feet fixed.

    The virtual shoulder-height joint is the pelvis height (moving the whole upper body
    vertically, within ``[-max_squat_depth, 0]`` of ``q_init``'s height); once the upper body
    reaches the target, :func:`legs_ik` turns that height into leg joint angles with both
    feet at their ``q_init`` poses. A solution counts as a success only if the robot also stands
    statically balanced: its centre of mass at least ``min_balance_margin`` [m] inside the
    support polygon of its soles (:func:`graspbench.robots.balance.balance_margin`; None: not
    checked, only reported).

    Returns
    -------
    IKResult
        ``extras``: ``squat_depth`` [m] (>= 0, how far the pelvis went down), ``leg_angles``
        (joint name -> [rad]), ``torso_angles``, ``foot_errors`` (side -> pose error),
        ``com`` (3,) [m] and ``balance_margin`` [m] at the solution, ``balanced``, and ``joints``
        (the upper-body joints used).
    """
    q = robot.check_q(q_init)
    target = _check_pose(target_pose)
    frame = frame or robot.palm_frame
    iz, vz = _root_z_index(robot)
    names = list(robot.arm_joints) + (list(robot.torso_joints) if use_torso else [])
    z0 = float(q[iz])
    depth_max = max_squat_depth(robot) if use_squat else 0.0
    feet = {s: robot.frame_pose(q, f) for s, f in robot.feet.items()}
    task = _PoseTask.over(robot, target, frame, names)
    if use_squat:
        task.extra_q, task.extra_v = np.array([iz]), np.array([vz])
        task.extra_lo, task.extra_hi = np.array([z0 - depth_max]), np.array([z0])
    q_best, pe, re, total, attempt = _solve_with_restarts(
        task, q, restarts, seed, max_iterations, tol_position, tol_rotation
    )
    q_legs, foot_errors, feet_ok = legs_ik(robot, q_best, feet)
    # the legs do not move the pelvis, so the palm error is unchanged; recheck anyway
    pe, re = _pose_errors(pin.SE3(robot.frame_pose(q_legs, frame)), target)
    leg_names = [j for side in robot.leg_joints.values() for j in side]
    q_out = robot.apply_couplings(q_legs)
    com = balance.center_of_mass(robot, q_out)
    margin = balance.balance_margin(robot, q_out, com)
    balanced = min_balance_margin is None or margin >= min_balance_margin
    return IKResult(
        success=bool(pe < tol_position and re < tol_rotation and feet_ok and balanced),
        q=q_out,
        position_error=pe,
        rotation_error=re,
        iterations=total,
        extras={
            "squat_depth": float(z0 - q_legs[iz]),
            "max_squat_depth": depth_max,
            "leg_angles": {j: float(q_legs[robot.q_index(j)]) for j in leg_names},
            "torso_angles": {j: float(q_legs[robot.q_index(j)]) for j in robot.torso_joints},
            "foot_errors": foot_errors,
            "feet_on_floor": feet_ok,
            "com": com,
            "balance_margin": margin,
            "balanced": balanced,
            "attempts": attempt,
            "joints": names,
        },
    )
