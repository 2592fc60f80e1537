"""A compiled damped-least-squares loop for one finger's position IK (numba; not a check).

The planner's fingertip placement (:func:`graspbench.robots.ik.finger_ik`, ``method="dls"``)
moves the independent joints ``x`` of one finger so that a point of one of its links reaches a
world position. Its kinematics is a serial chain of revolute joints hanging from one parent
frame whose world pose ``base`` the other joints fix. For chain joint ``i`` with placement
``M_i`` (its parent joint's frame to its own at zero angle) and unit axis ``a_i`` (its own
frame), and the link frame's placement ``F`` on the last chain joint:

    T_0 = base,  T_i = T_{i-1} M_i Rot(a_i, q_i),  p(x) = (T_n F) point,

with the chain's angles ``q = C x + c`` (``C`` folds the couplings: a driven joint is ``ratio``
times its driver plus ``offset``; a joint that does not move takes its value in ``c``). The
velocity of ``p`` along joint ``i`` is ``w_i x (p - o_i)`` with ``w_i`` the joint's world axis and
``o_i`` its world origin, so the point's Jacobian in ``x`` is ``J = [w_i x (p - o_i)]_i C``.
Each iteration is the loop of the pinocchio version (:func:`graspbench.robots.ik._finger_dls_pin`)
step for step: stop once ``|target - p| < 1e-10``; else ``dx = J^T (J J^T + 1e-6 I)^-1 (target -
p)``, ``x = clip(x + dx, lo, hi)``. The 3 x 3 system is solved by Cholesky (it is symmetric
positive definite); the answers agree with the pinocchio loop to rounding (tests/test_ik.py).
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_linalg import kernel

#: the damping of the normal equations and the stopping distance [m] (the pinocchio loop's)
DAMPING = 1e-6
STOP = 1e-10


@kernel
def _rotation(axis: np.ndarray, angle: float, out: np.ndarray) -> None:
    """Rodrigues' rotation matrix of ``angle`` [rad] about the unit ``axis`` into ``out``."""
    x, y, z = axis[0], axis[1], axis[2]
    c, s = math.cos(angle), math.sin(angle)
    v = 1.0 - c
    out[0, 0] = c + x * x * v
    out[0, 1] = x * y * v - z * s
    out[0, 2] = x * z * v + y * s
    out[1, 0] = y * x * v + z * s
    out[1, 1] = c + y * y * v
    out[1, 2] = y * z * v - x * s
    out[2, 0] = z * x * v - y * s
    out[2, 1] = z * y * v + x * s
    out[2, 2] = c + z * z * v


@kernel
def _compose(rot: np.ndarray, pos: np.ndarray, m: np.ndarray) -> None:
    """``(rot, pos) <- (rot, pos) * m`` for a homogeneous ``m`` (4, 4), in place."""
    for r in range(3):
        a0, a1, a2 = rot[r, 0], rot[r, 1], rot[r, 2]
        pos[r] += a0 * m[0, 3] + a1 * m[1, 3] + a2 * m[2, 3]
        for c in range(3):
            rot[r, c] = a0 * m[0, c] + a1 * m[1, c] + a2 * m[2, c]


@kernel
def chain_point(
    base: np.ndarray,
    placements: np.ndarray,
    axes: np.ndarray,
    frame: np.ndarray,
    point: np.ndarray,
    angles: np.ndarray,
    origins: np.ndarray,
    world_axes: np.ndarray,
) -> np.ndarray:
    """World position of ``point`` on the chain's link at joint ``angles`` (the docstring's p).

    Fills ``origins[i]`` and ``world_axes[i]`` with joint ``i``'s world origin and axis.
    ``base``, ``placements[i]`` and ``frame`` are homogeneous (4, 4) matrices.
    """
    rot = np.empty((3, 3))
    pos = np.empty(3)
    for r in range(3):
        pos[r] = base[r, 3]
        for c in range(3):
            rot[r, c] = base[r, c]
    turn = np.zeros((4, 4))
    for i in range(placements.shape[0]):
        _compose(rot, pos, placements[i])
        for r in range(3):
            origins[i, r] = pos[r]
            world_axes[i, r] = (
                rot[r, 0] * axes[i, 0] + rot[r, 1] * axes[i, 1] + rot[r, 2] * axes[i, 2]
            )
        _rotation(axes[i], angles[i], turn)
        _compose(rot, pos, turn)
    _compose(rot, pos, frame)
    out = np.empty(3)
    for r in range(3):
        out[r] = rot[r, 0] * point[0] + rot[r, 1] * point[1] + rot[r, 2] * point[2] + pos[r]
    return out


@kernel
def finger_dls(
    base: np.ndarray,
    placements: np.ndarray,
    axes: np.ndarray,
    frame: np.ndarray,
    point: np.ndarray,
    coupling: np.ndarray,
    constant: np.ndarray,
    target: np.ndarray,
    x0: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    max_iterations: int,
) -> tuple[np.ndarray, int]:
    """The damped-least-squares loop of the module docstring; returns ``(x, iterations)``.

    ``coupling`` (n, k) and ``constant`` (n,) give the chain's angles ``C x + c``.
    """
    n, k = coupling.shape
    x = x0.copy()
    origins = np.empty((n, 3))
    world_axes = np.empty((n, 3))
    jv = np.empty((3, n))
    jac = np.empty((3, k))
    normal = np.empty((3, 3))
    angles = np.empty(n)
    it = 0
    for step in range(1, max_iterations + 1):
        it = step
        for i in range(n):
            s = constant[i]
            for c in range(k):
                s += coupling[i, c] * x[c]
            angles[i] = s
        p = chain_point(base, placements, axes, frame, point, angles, origins, world_axes)
        err = target - p
        if math.sqrt(err[0] * err[0] + err[1] * err[1] + err[2] * err[2]) < STOP:
            break
        for i in range(n):
            r = p - origins[i]
            w = world_axes[i]
            jv[0, i] = w[1] * r[2] - w[2] * r[1]
            jv[1, i] = w[2] * r[0] - w[0] * r[2]
            jv[2, i] = w[0] * r[1] - w[1] * r[0]
        for a in range(3):
            for c in range(k):
                s = 0.0
                for i in range(n):
                    s += jv[a, i] * coupling[i, c]
                jac[a, c] = s
        for a in range(3):
            for b in range(3):
                s = 0.0
                for c in range(k):
                    s += jac[a, c] * jac[b, c]
                normal[a, b] = s
            normal[a, a] += DAMPING
        y = _solve3_spd(normal, err)
        for c in range(k):
            v = x[c] + jac[0, c] * y[0] + jac[1, c] * y[1] + jac[2, c] * y[2]
            x[c] = min(max(v, lo[c]), hi[c])
    return x, it


@kernel
def _solve3_spd(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """``a^-1 b`` for a symmetric positive definite 3 x 3 ``a`` (Cholesky, lower part)."""
    l00 = math.sqrt(a[0, 0])
    l10 = a[1, 0] / l00
    l20 = a[2, 0] / l00
    l11 = math.sqrt(a[1, 1] - l10 * l10)
    l21 = (a[2, 1] - l20 * l10) / l11
    l22 = math.sqrt(a[2, 2] - l20 * l20 - l21 * l21)
    z0 = b[0] / l00
    z1 = (b[1] - l10 * z0) / l11
    z2 = (b[2] - l20 * z0 - l21 * z1) / l22
    out = np.empty(3)
    out[2] = z2 / l22
    out[1] = (z1 - l21 * out[2]) / l11
    out[0] = (z0 - l10 * out[1] - l20 * out[2]) / l00
    return out
