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
import math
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
    """Levenberg-Marquardt on log6 with clamped steps; returns (q, iterations, pos, rot).

    The errors come from the same log6: its rotation part is ``log3(R^T R_target)`` and the
    norm of the relative translation is the distance of the two origins. An attempt stops
    once it has stalled (:data:`_STALL` steps in a row that gained less than 2 % on the best
    ``pos + 0.1 rot``): a joint limit or the target's distance holds it.
    """
    model, data = task.robot.model, task.robot.data
    fid = task.fid
    cols = np.r_[task.vidx, task.extra_v].astype(np.int64)
    idx = np.r_[task.qidx, task.extra_q].astype(np.int64)
    lo, hi = np.r_[task.lo, task.extra_lo], np.r_[task.hi, task.extra_hi]
    eye = np.eye(len(cols))
    q = q.copy()
    best = (np.inf, q.copy(), np.inf, np.inf)
    stall, it = 0, 0
    for it in range(1, max_iterations + 1):  # noqa: B007
        pin.computeJointJacobians(model, data, q)  # the kinematics, once per step
        pin.updateFramePlacement(model, data, fid)
        err_se3 = data.oMf[fid].actInv(task.target)
        err = pin.log6(err_se3).vector
        gap = err_se3.translation
        pos_err, rot_err = math.sqrt(gap @ gap), math.sqrt(err[3:] @ err[3:])
        score = pos_err + 0.1 * rot_err
        if score < best[0]:
            stall = stall + 1 if score > 0.98 * best[0] else 0
            best = (score, q.copy(), pos_err, rot_err)
        else:
            stall += 1
        if (pos_err < tol_position and rot_err < tol_rotation) or stall >= _STALL:
            break
        jac = pin.Jlog6(err_se3) @ pin.getFrameJacobian(model, data, fid, pin.LOCAL)[:, cols]
        lam = 1e-4 * float(err @ err) + 1e-8
        dq = np.linalg.solve(jac.T @ jac + lam * eye, jac.T @ err)
        step = float(np.abs(dq).max())
        if step > 0.5:
            dq *= 0.5 / step
        q[idx] = np.clip(q[idx] + dq, lo, hi)
    return best[1], it, best[2], best[3]


#: an attempt of the damped least squares stops after this many steps in a row without progress
_STALL = 8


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
    """The finger's damped-least-squares loop: compiled where its chain allows, else pinocchio.

    The compiled loop (:mod:`graspbench.methods._jit_finger`) computes the same iterations as
    :func:`_finger_dls_pin` from the chain's joint placements and axes (:func:`_finger_chain`),
    with one forward-kinematics pass of the whole robot for the chain's base; the pinocchio loop
    stays for chains the compiled one does not model (a joint that is not a 1-dof revolute).
    """
    chain = _finger_chain(robot, link, tuple(joints))
    if chain is None:
        return _finger_dls_pin(robot, q, link, target, point, joints, x0, lo, hi, max_iterations)
    from graspbench.methods._jit_finger import finger_dls

    base_joint, placements, axes, frame, coupling, rows, moved, offsets = chain
    qc = robot.apply_couplings(q)
    pin.forwardKinematics(robot.model, robot.data, qc)
    base = np.array(robot.data.oMi[base_joint].homogeneous)
    constant = np.where(moved, offsets, qc[rows])  # the joints x does not move keep their values
    x, it = finger_dls(base, placements, axes, frame, np.asarray(point, dtype=float), coupling,
                       constant, np.asarray(target, dtype=float), np.asarray(x0, dtype=float),
                       np.asarray(lo, dtype=float), np.asarray(hi, dtype=float),
                       int(max_iterations))  # fmt: skip
    return x, int(it)


#: (model id, link, joints) -> the compiled loop's chain data, or None (see :func:`_finger_chain`)
_CHAINS: dict[tuple[int, str, tuple[str, ...]], Any] = {}


def _finger_chain(robot: Any, link: str, joints: tuple[str, ...]) -> Any:
    """The chain of revolute joints carrying ``link``, from the topmost of ``joints`` down.

    The chain ends at the joint of ``link``'s frame. Returns ``(base joint id, placements (n, 4,
    4), axes (n, 3), frame placement (4, 4), coupling (n, k), q rows (n,), moved (n,), offsets
    (n,))``, chain joint ``i`` root first: its angle is ``(coupling @ x)[i] + offsets[i]`` where
    ``moved[i]`` (one of ``joints``, or driven by one), else its own value in ``q``; a joint of
    ``joints`` below the link has a zero column. None when no joint of ``joints`` carries the
    link or a chain joint is not a 1-dof revolute joint (the compiled loop then does not model
    it).
    """
    key = (id(robot.model), link, joints)
    if key in _CHAINS:
        return _CHAINS[key]
    model, data = robot.model, robot.data
    frame = model.frames[robot.frame_id(link)]
    path = [int(frame.parentJoint)]
    while path[-1] > 0:
        path.append(int(model.parents[path[-1]]))
    ids = {int(model.getJointId(j)) for j in joints}
    result: Any = None
    on_path = ids & set(path)  # a joint below the link has a zero column: x keeps it
    if on_path:
        chain = path[: max(path.index(i) for i in on_path) + 1][::-1]
        pin.forwardKinematics(model, data, robot.q0)
        subspaces = [np.array(data.joints[j].S).reshape(6, -1) for j in chain]
        revolute = all(
            model.nqs[j] == 1 and model.nvs[j] == 1 and not np.any(sub[:3, 0])
            for j, sub in zip(chain, subspaces, strict=True)
        )
        if revolute:
            names = [model.names[j] for j in chain]
            pos = {n: c for c, n in enumerate(joints)}
            coupling = np.zeros((len(chain), len(joints)))
            offsets = np.zeros(len(chain))
            for i, n in enumerate(names):
                if n in pos:
                    coupling[i, pos[n]] = 1.0
            for c in robot.couplings:
                if c.joint in names and c.driver in pos:
                    coupling[names.index(c.joint), pos[c.driver]] = c.ratio
                    offsets[names.index(c.joint)] = c.offset
            axes = np.array([sub[3:, 0] / np.linalg.norm(sub[3:, 0]) for sub in subspaces])
            result = (
                int(model.parents[chain[0]]),
                np.array([model.jointPlacements[j].homogeneous for j in chain]),
                axes,
                np.array(frame.placement.homogeneous),
                coupling,
                np.array([int(model.idx_qs[j]) for j in chain], dtype=np.int64),
                np.any(coupling != 0.0, axis=1),
                offsets,
            )
    _CHAINS[key] = result
    return result


def _finger_dls_pin(robot, q, link, target, point, joints, x0, lo, hi, max_iterations):
    """The damped-least-squares loop on pinocchio's whole-robot kinematics (every iteration)."""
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


# --- whole body: differential IK, one QP per step ----------------------------------------------
_ROOT = "root_joint"
#: a step moves no coordinate by more than this [rad or m] (a trust region for far targets)
_MAX_STEP = 0.5
#: the centre-of-mass constraint keeps this much [m] more than asked, for its linearisation
_COM_SLACK = 0.002


@dataclass(frozen=True)
class _Body:
    """A reduced pinocchio model of the joints a whole-body IK moves (the others locked).

    ``slices`` maps each kept joint: (reduced q index, full q index, nq).
    """

    model: Any
    data: Any
    slices: tuple[tuple[int, int, int], ...]
    joints: tuple[str, ...]
    floating: bool

    def reduce(self, q: FloatArray) -> FloatArray:
        out = np.empty(self.model.nq)
        for r, f, n in self.slices:
            out[r : r + n] = q[f : f + n]
        return out

    def expand(self, qr: FloatArray, q: FloatArray) -> FloatArray:
        out = q.copy()
        for r, f, n in self.slices:
            out[f : f + n] = qr[r : r + n]
        return out


_BODIES: dict[tuple[Any, ...], tuple[Any, _Body]] = {}


def _q_range(model: Any, joint: str) -> NDArray[np.int64]:
    jid = model.getJointId(joint)
    return np.arange(model.idx_qs[jid], model.idx_qs[jid] + model.nqs[jid])


_LOWER: dict[tuple[str, int], tuple[Any, NDArray[np.int64]]] = {}


def _lower_indices(robot: Any) -> NDArray[np.int64]:
    """The q indices of the root and the legs (cached per model, kept with its entry)."""
    key = (robot.name, id(robot.model))
    if key not in _LOWER:
        lower = [_ROOT] + [j for side in robot.leg_joints.values() for j in side]
        _LOWER[key] = (robot.model, np.concatenate([_q_range(robot.model, j) for j in lower]))
    return _LOWER[key][1]


def _body(robot: Any, joints: Sequence[str], floating: bool, q: FloatArray) -> _Body:
    """The reduced model over ``joints`` (+ the root and legs if ``floating``), cached.

    Locked joints keep their ``robot.q0`` values, except a locked root and locked legs, which
    keep ``q``'s (the robot stands where it stands).
    """
    model = robot.model
    lower = [_ROOT] + [j for side in robot.leg_joints.values() for j in side]
    keep = list(joints) + (lower if floating else [])
    fixed_idx = np.zeros(0, dtype=int)
    if not floating:  # the root and the legs stay where q has them
        fixed_idx = _lower_indices(robot)
    key = (robot.name, id(model), tuple(keep), np.round(q[fixed_idx], 9).tobytes())
    if key in _BODIES:
        return _BODIES[key][1]
    ref = robot.q0.copy()
    ref[fixed_idx] = q[fixed_idx]
    lock = [model.getJointId(n) for n in model.names[1:] if n not in keep]
    reduced = pin.buildReducedModel(model, lock, ref)
    slices = []
    for j in range(1, reduced.njoints):
        jf = model.getJointId(reduced.names[j])
        slices.append((int(reduced.idx_qs[j]), int(model.idx_qs[jf]), int(reduced.nqs[j])))
    body = _Body(reduced, reduced.createData(), tuple(slices), tuple(keep), floating)
    _BODIES[key] = (model, body)  # the model is kept with its entry, so its id stays unique
    return body


def _pink_limits(body: _Body, held: _Balance | None, limited: bool) -> list[Any]:
    """The limits for pink: the joint limits (if ``limited``), the balance (if ``held``)."""
    from pink.limits import ConfigurationLimit, Limit

    class ComInPolygon(Limit):
        def compute_qp_inequalities(self, configuration: Any, dt: float) -> Any:  # noqa: ARG002
            assert held is not None
            return held.inequality(configuration.model, configuration.data, configuration.q)

    out: list[Any] = [ConfigurationLimit(body.model)] if limited else []
    return out + ([ComInPolygon()] if held is not None else [])


@dataclass
class _Attempt:
    q: FloatArray  # reduced configuration
    position_error: float
    rotation_error: float
    foot_error: float
    iterations: int

    @property
    def score(self) -> float:
        return self.position_error + 0.1 * self.rotation_error + self.foot_error


@dataclass(frozen=True)
class _Balance:
    """Balance as a linear constraint: the centre of mass (with a payload) in ``A c <= b``."""

    a: FloatArray
    b: FloatArray
    payload: tuple[float, FloatArray] | None

    def inequality(self, model: Any, data: Any, q: FloatArray) -> tuple[FloatArray, FloatArray]:
        """``(G, h)`` with ``G dq <= h`` the linearised constraint at ``q``.

        ``data`` must hold ``computeJointJacobians(model, data, q)``.
        """
        # after computeJointJacobians at q (the IK's step did it): no second kinematics pass
        jac = pin.jacobianCenterOfMass(model, data, False)[:2]
        com = np.asarray(data.com[0][:2])
        if self.payload is not None and self.payload[0] > 0.0:
            w = float(data.mass[0]) / (float(data.mass[0]) + self.payload[0])
            com = w * com + (1.0 - w) * self.payload[1][:2]
            jac = w * jac
        return self.a @ jac, self.b - self.a @ com


@dataclass(frozen=True)
class _Avoid:
    """The environment as linear constraints: each near link point keeps ``margin`` [m] off.

    At every step, each of ``links`` whose world box comes within ``active`` [m] of an
    environment object's is measured (python-fcl); a pair nearer than ``active`` gives
    ``n . (J_p dq) >= margin - d``: the link's nearest point ``p`` may approach the object
    along its outward normal ``n`` by no more than the distance it has above ``margin``.
    """

    robot: Any
    q_full: FloatArray  # the full configuration the reduced one expands into
    links: tuple[str, ...]
    environment: tuple[Any, ...]
    margin: float
    active: float

    def inequality(self, body: _Body, data: Any, qr: FloatArray) -> tuple[FloatArray, FloatArray]:
        """``(G, h)`` with ``G dq <= h``, rows for the near pairs at ``qr`` (maybe none).

        ``data`` must hold ``computeJointJacobians(body.model, data, qr)``.
        """
        from graspbench.robots import collision

        model = body.model
        q = body.expand(qr, self.q_full)
        rows, rhs = [], []
        geoms = collision.link_geometries(self.robot, q, self.links)
        if not geoms or not self.environment:
            return np.zeros((0, model.nv)), np.zeros(0)
        # a pair apart by ``active`` along one axis has a box gap of at least that (the gap is
        # the norm of the axes' gaps): only the other pairs' gaps are computed, as before
        a = np.array([g.obj.world_bounds() for g in geoms])  # (n, 2, 3)
        b = np.array([e.world_bounds() for e in self.environment])  # (m, 2, 3)
        axis_gap = np.maximum(a[:, None, 0] - b[None, :, 1], b[None, :, 0] - a[:, None, 1])
        near_boxes = ~np.any(axis_gap >= self.active, axis=2)  # (n, m)
        for i, g in enumerate(geoms):
            if not near_boxes[i].any():
                continue
            if not model.existFrame(g.link):  # pragma: no cover - a link of a locked joint
                continue
            for j, e in enumerate(self.environment):
                if not near_boxes[i, j]:
                    continue
                if collision.box_gap(g.obj.world_bounds(), e.world_bounds()) >= self.active:
                    continue
                d = collision.distance(g.obj, e)
                if d.distance >= self.active:
                    continue
                fid = model.getFrameId(g.link)
                pin.updateFramePlacement(model, data, fid)
                jac = pin.getFrameJacobian(model, data, fid, pin.LOCAL_WORLD_ALIGNED)
                arm = np.asarray(d.point_a) - data.oMf[fid].translation
                point_jac = jac[:3] - _skew(arm) @ jac[3:]  # velocity of the link point
                rows.append(-(np.asarray(d.normal_b) @ point_jac))
                rhs.append(d.distance - self.margin)
        if not rows:
            return np.zeros((0, model.nv)), np.zeros(0)
        return np.array(rows), np.array(rhs)


#: a QP attempt stops after this many steps in a row without 2 % progress
_STALL_QP = 8

#: task weights: palm position [1/m] and orientation [1/rad], posture [1/rad]
_W_PALM = np.array([1.0, 1.0, 1.0, 0.2, 0.2, 0.2])
_W_POSTURE = 1e-3


_ONE_DOF: dict[int, tuple[_Body, tuple[Any, ...]]] = {}


def _one_dof(body: _Body) -> tuple[Any, ...]:
    """(q indices, v indices, lower, upper limits, posture Hessian) of the one-dof joints.

    The posture term ``|w (q_ref - q)|^2`` over them has a constant diagonal Hessian. Cached
    per body (kept with its entry, so its id stays unique).
    """
    if id(body) not in _ONE_DOF:
        model = body.model
        q_idx = np.array([model.idx_qs[j] for j in range(1, model.njoints) if model.nqs[j] == 1])
        v_idx = np.array([model.idx_vs[j] for j in range(1, model.njoints) if model.nvs[j] == 1])
        lo, hi = model.lowerPositionLimit[q_idx], model.upperPositionLimit[q_idx]
        posture_hess = np.zeros((model.nv, model.nv))
        posture_hess[v_idx, v_idx] = _W_POSTURE**2
        _ONE_DOF[id(body)] = (body, (q_idx, v_idx, lo, hi, posture_hess))
    return _ONE_DOF[id(body)][1]


def _solve_qp_ik(
    body: _Body,
    qr: FloatArray,
    frame: str,
    target: pin.SE3,
    feet: dict[str, pin.SE3],
    balance_limit: _Balance | None,
    posture: FloatArray,
    max_iterations: int,
    tol_position: float,
    tol_rotation: float,
    joint_limits: bool = True,
    avoid: _Avoid | None = None,
) -> _Attempt:
    """Differential IK, one QP per step (DAQP), from ``qr`` until converged or stalled.

    Each step minimises ``|W (J dq - e)|^2`` over the palm's pose error (log6 in the palm frame)
    plus a small posture term, subject to the joint limits (and a trust region of
    ``_MAX_STEP`` per coordinate) as bounds, the soles' pose errors as equalities
    (``J_sole dq = e_sole``), the pelvis upright (a floating body: it drops, shifts and turns
    about the vertical, but does not tilt) and the balance as a linear inequality; then
    ``q <- q (+) dq``.
    """
    import daqp

    model, data = body.model, body.data
    nv = model.nv
    fid = model.getFrameId(frame)
    frames = [(fid, target)] + [(model.getFrameId(n), pose) for n, pose in feet.items()]
    q_idx, v_idx, lo, hi, posture_hess = _one_dof(body)
    w2 = _W_PALM**2
    # constraint rows, fixed for the whole solve: balance (<=), the soles and the upright
    # pelvis (equalities); DAQP takes the bounds first, then the rows of `a_mat`
    n_balance = 0 if balance_limit is None else len(balance_limit.b)
    n_rows = n_balance + 6 * len(feet) + (2 if body.floating else 0)
    a_mat = np.zeros((n_rows, nv))
    bupper = np.empty(nv + n_rows)
    blower = np.empty(nv + n_rows)
    blower[nv : nv + n_balance] = -1e30
    sense = np.zeros(nv + n_rows, dtype=np.intc)
    sense[nv + n_balance :] = 5  # equality rows
    diagonal = np.diag_indices(nv)
    q = qr.copy()

    def evaluate(q: FloatArray) -> tuple[_Attempt, list[tuple[FloatArray, FloatArray]]]:
        pin.computeJointJacobians(model, data, q)
        rows = []
        errors = []
        for frame_id, pose in frames:  # the palm first, then the soles
            pin.updateFramePlacement(model, data, frame_id)
            err_se3 = data.oMf[frame_id].actInv(pose)
            err = pin.log6(err_se3).vector
            jac = pin.Jlog6(err_se3) @ pin.getFrameJacobian(model, data, frame_id, pin.LOCAL)
            rows.append((jac, err))
            gap = err_se3.translation  # its norm: the distance of the two origins
            errors.append((math.sqrt(gap @ gap), math.sqrt(err[3:] @ err[3:])))  # [m], [rad]
        fe = max((a + 0.1 * b for a, b in errors[1:]), default=0.0)
        return _Attempt(q.copy(), errors[0][0], errors[0][1], fe, 0), rows

    best, rows = evaluate(q)
    stall, it = 0, 0
    for it in range(1, max_iterations + 1):  # noqa: B007
        if (
            best.position_error < tol_position
            and best.rotation_error < tol_rotation
            and best.foot_error < 1e-6
        ):
            break
        palm_jac, palm_err = rows[0]
        weighted = w2[:, None] * palm_jac
        lam = 1e-6 + 1e-4 * float(palm_err @ (w2 * palm_err))
        hess = palm_jac.T @ weighted  # + the posture's Hessian + lam on the diagonal, in place
        hess += posture_hess
        hess[diagonal] += lam
        grad = -(weighted.T @ palm_err)
        q_one = q[q_idx]
        grad[v_idx] -= _W_POSTURE**2 * (posture[q_idx] - q_one)
        upper, lower = bupper[:nv], blower[:nv]
        upper.fill(_MAX_STEP)
        lower.fill(-_MAX_STEP)
        if joint_limits:
            upper[v_idx] = np.minimum(_MAX_STEP, hi - q_one)
            lower[v_idx] = np.maximum(-_MAX_STEP, lo - q_one)
        k = 0
        if balance_limit is not None:
            g, h = balance_limit.inequality(model, data, q)
            a_mat[:n_balance] = g
            bupper[nv : nv + n_balance] = h
            k = n_balance
        for foot_jac, foot_err in rows[1:]:  # the soles stay where they are: equalities
            a_mat[k : k + 6] = foot_jac
            bupper[nv + k : nv + k + 6] = foot_err
            blower[nv + k : nv + k + 6] = foot_err
            k += 6
        if body.floating:  # the pelvis stays upright (it may drop, shift and turn): equalities
            g, h = _upright(data.oMi[1].rotation, nv)
            a_mat[k : k + 2] = g
            bupper[nv + k : nv + k + 2] = h
            blower[nv + k : nv + k + 2] = h
        if avoid is None:
            dq, _, flag, _ = daqp.solve(hess, grad, a_mat, bupper, blower, sense)
        else:  # the environment's rows (as many as near pairs) ahead of the others
            g_env, h_env = avoid.inequality(body, data, q)
            n_env = len(h_env)
            dq, _, flag, _ = daqp.solve(
                hess,
                grad,
                np.vstack([g_env, a_mat]),
                np.concatenate([bupper[:nv], h_env, bupper[nv:]]),
                np.concatenate([blower[:nv], np.full(n_env, -1e30), blower[nv:]]),
                np.concatenate([sense[:nv], np.zeros(n_env, dtype=np.intc), sense[nv:]]),
            )
        if flag <= 0:  # no step satisfies the constraints (the balance cannot hold)
            break
        q = pin.integrate(model, q, np.asarray(dq))
        now, rows = evaluate(q)
        now.iterations = it
        best, stall = _progress(best, now, stall)
        if stall >= _STALL_QP:  # no longer converging: a limit (or the target's distance) holds it
            break
    best.iterations = it
    return best


def _progress(best: _Attempt, now: _Attempt, stall: int) -> tuple[_Attempt, int]:
    """The better attempt and the stall count (steps that gained less than 2 %)."""
    if now.score < best.score - 1e-7:
        return now, (stall + 1 if now.score > 0.98 * best.score else 0)
    return best, stall + 1


def _upright(rot: FloatArray, nv: int) -> tuple[FloatArray, FloatArray]:
    """``(G, h)``: ``G dq = h`` turns the free flyer's z axis back to the vertical.

    ``rot`` is the free flyer's orientation (world); its angular velocity is
    ``omega = rot v[3:6]``, whose components across the current z axis ``z`` are set to the
    rotation vector ``z x e_z`` that makes it vertical.
    """
    z = rot[:, 2]
    err = np.array([z[1], -z[0], 0.0])  # z x e_z
    x_axis = np.array([z[2], 0.0, -z[0]])  # e_y x z
    x_axis /= math.sqrt(x_axis @ x_axis)
    y_axis = np.array(
        [
            z[1] * x_axis[2] - z[2] * x_axis[1],
            z[2] * x_axis[0] - z[0] * x_axis[2],
            z[0] * x_axis[1] - z[1] * x_axis[0],
        ]
    )  # z x x_axis (numpy's cross costs more than the rest of this function)
    across = np.array([x_axis, y_axis])
    g = np.zeros((2, nv))
    g[:, 3:6] = across @ rot
    return g, across @ err


def _solve_pink(
    body: _Body,
    qr: FloatArray,
    frame: str,
    target: pin.SE3,
    feet: dict[str, pin.SE3],
    limits: list[Any],
    posture: FloatArray,
    max_iterations: int,
    tol_position: float,
    tol_rotation: float,
) -> _Attempt:
    """Differential IK by pink (one QP per step) from ``qr`` until converged or stalled."""
    import pink
    from pink.exceptions import PinkError
    from pink.tasks import FrameTask, PostureTask

    conf = pink.Configuration(body.model, body.data, qr.copy(), copy_data=False)
    palm = FrameTask(frame, position_cost=1.0, orientation_cost=0.2, lm_damping=1e-4)
    palm.set_target(target)
    tasks: list[Any] = [palm]
    for name, pose in feet.items():
        foot = FrameTask(name, position_cost=100.0, orientation_cost=100.0)
        foot.set_target(pose)
        tasks.append(foot)
    rest = PostureTask(cost=1e-3)
    rest.set_target(posture)
    tasks.append(rest)

    def errors() -> tuple[float, float, float]:
        pe, re = _pose_errors(conf.get_transform_frame_to_world(frame), target)
        fe = 0.0
        for name, pose in feet.items():
            a, b = _pose_errors(conf.get_transform_frame_to_world(name), pose)
            fe = max(fe, a + 0.1 * b)
        return pe, re, fe

    best = _Attempt(conf.q.copy(), *errors(), 0)
    stall, it = 0, 0
    for it in range(1, max_iterations + 1):  # noqa: B007
        if best.position_error < tol_position and best.rotation_error < tol_rotation:
            break
        try:
            v = pink.solve_ik(conf, tasks, 1.0, solver="daqp", limits=limits, safety_break=False)
        except PinkError:  # the QP has no solution (e.g. the balance constraint cannot hold)
            break
        step = float(np.max(np.abs(v))) if len(v) else 0.0
        if step > _MAX_STEP:
            v = v * (_MAX_STEP / step)
        conf.integrate_inplace(v, 1.0)
        now = _Attempt(conf.q.copy(), *errors(), it)
        best, stall = _progress(best, now, stall)
        if stall >= 8:  # no longer converging: a limit (or the target's distance) holds it
            break
    best.iterations = it
    return best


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
    max_iterations: int = 60,
    restarts: int = 20,
    seed: int = 0,
    min_balance_margin: float | None = 0.0,
    payload: Any = None,
    diagnose: bool = False,
    method: str = "qp",
    environment: Sequence[Any] = (),
    avoid_links: Sequence[str] = (),
    clearance: float = 0.005,
) -> IKResult:
    """Palm pose IK of the whole body: arm, torso (twist, bend) and legs (squat), feet fixed.

    A differential IK solved as one quadratic programme per step (on a reduced pinocchio model
    of the moving joints): the palm's pose is the task, the soles keep their ``q_init``
    poses (high-weight tasks), a small posture task pulls towards the standing posture
    ``robot.q0``, the joint limits and the balance are constraints. Balance: the centre of
    mass, with ``payload`` (a held object's mass at its centre of mass), stays at least
    ``min_balance_margin`` [m] inside the support polygon of the soles
    (:func:`graspbench.robots.balance.support_halfplanes`; None: not constrained, only
    reported). ``use_squat`` moves the pelvis freely (6 coordinates; the legs follow, so the
    robot squats, leans and turns on its legs); without it the pelvis and legs stay as in
    ``q_init``; ``use_torso`` adds the torso's joints. Attempts start from ``q_init``, then from
    ``restarts`` seeded random arm (and torso) configurations, until one succeeds.

    Parameters
    ----------
    payload : ``(mass [kg], point (3,) [m])`` of a held object, or None.
    diagnose : on failure, measure which limit stopped the IK (``extras["limit"]``): the
        palm's residual is measured again with the balance constraint and with the joint
        limits relaxed, and the limit whose relaxation reaches the target is named.
    method : ``"qp"`` (the above, each step's QP built here and solved by DAQP), ``"pink"``
        (the same tasks and constraints through pink, if installed: 10x slower per step) or
        ``"dls"``: damped least squares over the arm, torso and a virtual pelvis-height joint,
        legs solved afterwards, balance only checked at the end (no diagnosis). The last two
        are kept to compare against.
    environment, avoid_links, clearance : ``method="qp"`` only: each of ``avoid_links`` keeps
        ``clearance`` [m] off every collision object of ``environment`` (world frame), as a
        linear constraint of each step's QP for the pairs within 5 cm (see :class:`_Avoid`);
        none by default. The answer's ``extras["environment_distance"]`` [m] is then the
        smallest link-environment distance at the answer.

    Returns
    -------
    IKResult
        ``extras``: ``squat_depth`` [m] (>= 0, how far the pelvis is below its standing height
        in ``robot.q0``), ``leg_angles`` (joint name -> [rad]), ``torso_angles``,
        ``foot_errors`` (side -> pose error), ``feet_on_floor``, ``com`` (3,) [m] (with the
        payload), ``balance_margin`` [m], ``balanced``, ``attempts``, ``joints`` (the moved
        joints) and, with ``diagnose``, ``limit`` (text, "" on success).
    """
    q = robot.check_q(q_init)
    target = _check_pose(target_pose)
    frame = frame or robot.palm_frame
    iz, _ = _root_z_index(robot)
    extra = balance.check_payload(payload)
    if method not in ("qp", "pink", "dls"):
        raise ModelError(f"whole_body_ik method must be 'qp', 'pink' or 'dls', got {method!r}")
    if method == "pink":
        try:
            import pink  # noqa: F401
        except ImportError:
            raise ModelError("whole_body_ik: method pink needs pin-pink installed") from None
    if method == "dls":
        q_dls, total, attempt, joints = _whole_body_dls(
            robot, q, target, frame, use_torso, use_squat, tol_position, tol_rotation,
            max_iterations, restarts, seed,
        )  # fmt: skip
        return _whole_body_result(
            robot,
            q,
            q_dls,
            target,
            frame,
            tol_position,
            tol_rotation,
            min_balance_margin,
            extra,
            total,
            attempt,
            joints,
            None,
        )
    names = list(robot.arm_joints) + (list(robot.torso_joints) if use_torso else [])
    body = _body(robot, names, use_squat, q)
    feet = {}
    if use_squat:
        feet = {f: pin.SE3(p) for f, p in robot.frame_poses(q, list(robot.feet.values())).items()}
    held: _Balance | None = None
    if min_balance_margin is not None:
        a, b = balance.support_halfplanes(robot, q)
        held = _Balance(a, b - min_balance_margin - _COM_SLACK, extra)
    posture = body.reduce(robot.q0)
    avoid = None
    if len(environment) and len(avoid_links) and method == "qp":
        if not (math.isfinite(clearance) and clearance >= 0.0):
            raise ModelError(
                f"whole_body_ik: clearance must be a distance >= 0 [m], got {clearance}"
            )
        avoid = _Avoid(robot, q, tuple(avoid_links), tuple(environment), float(clearance), 0.05)

    def solve(start: FloatArray, iterations: int, balanced: bool = True, limited: bool = True):
        """One attempt from ``start``; ``balanced``/``limited``: keep those constraints."""
        keep = held if balanced else None
        if method == "pink":
            return _solve_pink(_unlimited(body) if not limited else body, start, frame, target,
                               feet, _pink_limits(body, keep, limited), posture, iterations,
                               tol_position, tol_rotation)  # fmt: skip
        return _solve_qp_ik(body, start, frame, target, feet, keep, posture, iterations,
                            tol_position, tol_rotation, joint_limits=limited,
                            avoid=avoid)  # fmt: skip

    lo, hi = body.model.lowerPositionLimit, body.model.upperPositionLimit
    start = np.clip(body.reduce(q), lo, hi)
    moved = np.concatenate([_q_range(body.model, j) for j in names])  # the arm (and torso)
    rng = np.random.default_rng(seed)
    best: _Attempt | None = None
    total, attempt = 0, 0
    for attempt in range(1, restarts + 2):  # noqa: B007
        a_try = solve(start, max_iterations)
        total += a_try.iterations
        if best is None or a_try.score < best.score:
            best = a_try
        if _reached(a_try, tol_position, tol_rotation):
            break
        start = np.clip(body.reduce(robot.q0), lo, hi)
        start[moved] = rng.uniform(np.maximum(lo[moved], -np.pi), np.minimum(hi[moved], np.pi))
    assert best is not None
    q_out = np.clip(body.expand(best.q, q), *robot.joint_limits)
    diagnosis = None
    if diagnose:
        diagnosis = (body, best, solve, held is not None, max_iterations)
    out = _whole_body_result(
        robot, q, q_out, target, frame, tol_position, tol_rotation, min_balance_margin, extra,
        total, attempt, body.joints, diagnosis,
    )  # fmt: skip
    if avoid is not None:
        from graspbench.robots import collision

        # the smallest over every (link, object) pair: one broad phase over all of them, so
        # that only the pairs whose boxes come nearer than the nearest distance are measured
        geoms = collision.link_geometries(robot, out.q, list(avoid_links))
        _, near = collision.nearest([(g.obj, e) for g in geoms for e in environment])
        out.extras["environment_distance"] = np.inf if near is None else near.distance
    return out


def _whole_body_result(
    robot: Any,
    q: FloatArray,
    q_out: FloatArray,
    target: pin.SE3,
    frame: str,
    tol_position: float,
    tol_rotation: float,
    min_balance_margin: float | None,
    extra: tuple[float, FloatArray] | None,
    total: int,
    attempt: int,
    joints: Sequence[str],
    diagnosis: tuple[Any, ...] | None,
) -> IKResult:
    """The checks every whole-body answer passes: palm errors, feet, balance (full model)."""
    iz, _ = _root_z_index(robot)
    q_out = robot.apply_couplings(q_out)
    soles = list(robot.feet.values())
    before = robot.frame_poses(q, soles)
    after = robot.frame_poses(q_out, [frame, *soles])
    pe, re = _pose_errors(pin.SE3(after[frame]), target)
    foot_errors = {
        side: sum(_pose_errors(pin.SE3(after[f]), pin.SE3(before[f])))
        for side, f in robot.feet.items()
    }
    feet_ok = all(e < 1e-3 for e in foot_errors.values())
    com = balance.center_of_mass(robot, q_out, extra)
    margin = balance.balance_margin(robot, q_out, com)
    balanced = min_balance_margin is None or margin >= min_balance_margin
    success = bool(pe < tol_position and re < tol_rotation and feet_ok and balanced)
    leg_names = [j for side in robot.leg_joints.values() for j in side]
    extras: dict[str, Any] = {
        "squat_depth": max(0.0, float(robot.q0[iz] - q_out[iz])),
        "leg_angles": {j: float(q_out[robot.q_index(j)]) for j in leg_names},
        "torso_angles": {j: float(q_out[robot.q_index(j)]) for j in robot.torso_joints},
        "foot_errors": foot_errors,
        "feet_on_floor": feet_ok,
        "com": com,
        "balance_margin": margin,
        "balanced": balanced,
        "attempts": attempt,
        "joints": list(joints),
    }
    if diagnosis is not None:
        body, best, solve, constrained, max_iterations = diagnosis
        extras["limit"] = "" if success else _diagnose(
            robot, body, best, solve, constrained, max_iterations, tol_position, tol_rotation,
            min_balance_margin, margin,
        )  # fmt: skip
    return IKResult(success, q_out, pe, re, total, extras)


def _reached(a: _Attempt, tol_position: float, tol_rotation: float) -> bool:
    return (
        a.position_error < tol_position
        and a.rotation_error < tol_rotation
        and (a.foot_error < 1e-3)
    )


def _at_limits(body: _Body, qr: FloatArray, tol: float = 1e-3) -> list[str]:
    """Names of the joints of ``body`` within ``tol`` of a position limit at ``qr``."""
    out = []
    lo, hi = body.model.lowerPositionLimit, body.model.upperPositionLimit
    for j in range(1, body.model.njoints):
        if body.model.nqs[j] != 1:
            continue
        k = int(body.model.idx_qs[j])
        if qr[k] - lo[k] < tol or hi[k] - qr[k] < tol:
            out.append(str(body.model.names[j]))
    return out


def _diagnose(
    robot: Any,
    body: _Body,
    best: _Attempt,
    solve: Any,
    constrained: bool,
    max_iterations: int,
    tol_position: float,
    tol_rotation: float,
    min_balance_margin: float | None,
    margin: float,
) -> str:
    """Which limit stopped the IK, measured: the residual again with each limit relaxed."""

    def residual(a: _Attempt) -> str:
        return f"{100 * a.position_error:.1f} cm, {np.degrees(a.rotation_error):.0f} deg"

    if _reached(best, tol_position, tol_rotation):  # reached, but not balanced (the final check)
        return (f"balance: the palm reaches its target, but the centre of mass stands "
                f"{100 * margin:.1f} cm from the edge of the soles' polygon (needs "
                f"{100 * (min_balance_margin or 0.0):.1f} cm inside)")  # fmt: skip
    stuck = _at_limits(body, best.q)
    legs = {j for side in robot.leg_joints.values() for j in side}
    tries = [("joint limits", True, False)] + ([("balance", False, True)] if constrained else [])
    found = []
    for what, balanced, limited in tries:
        relaxed = solve(best.q, 2 * max_iterations, balanced=balanced, limited=limited)
        found.append((what, relaxed, _reached(relaxed, tol_position, tol_rotation)))
    names = []
    for what, relaxed, ok in found:
        if not ok:
            continue
        label = "balance (centre of mass at the edge of the soles' polygon)"
        if what == "joint limits":
            at_legs = [j for j in stuck if j in legs]
            label = f"squat depth ({', '.join(at_legs)} at a limit)" if at_legs else (
                f"joint limits ({', '.join(stuck) or 'none at a bound'})")  # fmt: skip
        names.append(f"{label}, without which it reaches ({residual(relaxed)})")
    if names:
        return f"palm {residual(best)} from its target, stopped by " + "; and by ".join(names)
    worst = min(found, key=lambda t: t[1].score)[1]
    return (
        f"reach: the palm stays {residual(best)} from its target, and {residual(worst)} "
        "with the joint limits or the balance relaxed: out of reach from where it stands"
    )


_UNLIMITED: dict[int, tuple[_Body, _Body]] = {}


def _unlimited(body: _Body) -> _Body:
    """``body`` with its joint limits removed (to measure what the limits cost)."""
    if id(body) not in _UNLIMITED:
        model = pin.Model(body.model)
        model.lowerPositionLimit = np.full(model.nq, -1e6)
        model.upperPositionLimit = np.full(model.nq, 1e6)
        free = _Body(model, model.createData(), body.slices, body.joints, body.floating)
        _UNLIMITED[id(body)] = (body, free)
    return _UNLIMITED[id(body)][1]


def _whole_body_dls(
    robot: Any,
    q: FloatArray,
    target: pin.SE3,
    frame: str,
    use_torso: bool,
    use_squat: bool,
    tol_position: float,
    tol_rotation: float,
    max_iterations: int,
    restarts: int,
    seed: int,
) -> tuple[FloatArray, int, int, tuple[str, ...]]:
    """Whole body by hand-written damped least squares (the alternative to compare with).

    The arm, torso and a virtual pelvis-height joint (within ``[-max_squat_depth, 0]`` of the
    standing height), then :func:`legs_ik` for the legs; balance is only checked afterwards.
    Returns (q, iterations, attempts, joints).
    """
    iz, vz = _root_z_index(robot)
    names = list(robot.arm_joints) + (list(robot.torso_joints) if use_torso else [])
    z_stand = float(robot.q0[iz])
    depth_max = max_squat_depth(robot) if use_squat else 0.0
    feet = {s: robot.frame_pose(q, f) for s, f in robot.feet.items()}
    task = _PoseTask.over(robot, target, frame, names)
    if use_squat:
        task.extra_q, task.extra_v = np.array([iz]), np.array([vz])
        task.extra_lo, task.extra_hi = np.array([z_stand - depth_max]), np.array([z_stand])
    start = q.copy()
    if use_squat:
        start[iz] = np.clip(start[iz], z_stand - depth_max, z_stand)
    q_best, _, _, total, attempt = _solve_with_restarts(
        task, start, restarts, seed, max_iterations, tol_position, tol_rotation
    )
    q_legs, _, _ = legs_ik(robot, q_best, feet)
    return q_legs, total, attempt, tuple(names)
