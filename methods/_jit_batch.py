"""Compiled pieces of :class:`graspbench.methods._batch.ArrayBatch` (numba; not a check).

Unit normals, torque scales and contact frames of raw arrays in one pass each, IEEE arithmetic
as written (the numbers of the numpy expressions they replace: numpy's broadcasts and
reductions over an axis of length 3 cost several times the arithmetic). Imported on the first
ArrayBatch; compiled once per machine and cached in ``__pycache__``.
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_linalg import kernel


@kernel
def unit_normals(normals: np.ndarray, out: np.ndarray) -> int:
    """``out = n / |n|`` per contact of (b, m, 3); the flat index of the first zero normal, or -1.

    ``|n| = sqrt((x^2 + y^2) + z^2)``; a length below 1e-12 counts as zero (nothing is
    written after it).
    """
    b, m = normals.shape[:2]
    for k in range(b):
        for c in range(m):
            x, y, z = normals[k, c, 0], normals[k, c, 1], normals[k, c, 2]
            length = math.sqrt(x * x + y * y + z * z)
            if length < 1e-12:
                return k * m + c
            out[k, c, 0] = x / length
            out[k, c, 1] = y / length
            out[k, c, 2] = z / length
    return -1


@kernel
def default_scale(positions: np.ndarray, center: np.ndarray, out: np.ndarray) -> None:
    """``out[k] = 1 / max_i |p_i - c|`` per grasp (1 where that radius is below 1e-12)."""
    b, m = positions.shape[:2]
    for k in range(b):
        radius = 0.0
        for c in range(m):
            x = positions[k, c, 0] - center[k, 0]
            y = positions[k, c, 1] - center[k, 1]
            z = positions[k, c, 2] - center[k, 2]
            radius = max(radius, math.sqrt(x * x + y * y + z * z))
        out[k] = 1.0 / radius if radius > 1e-12 else 1.0


@kernel
def tangent_frames(normals: np.ndarray, out: np.ndarray) -> None:
    """(b, m, 3, 3) frames ``t1, t2, n`` of unit normals (columns), as ``tangent_basis``.

    ``t1 = e x n / |e x n|`` with e the first world axis least aligned with n, ``t2 = n x t1``.
    """
    b, m = normals.shape[:2]
    for k in range(b):
        for c in range(m):
            n0, n1, n2 = normals[k, c, 0], normals[k, c, 1], normals[k, c, 2]
            a0, a1, a2 = abs(n0), abs(n1), abs(n2)
            if a0 <= a1 and a0 <= a2:  # e_0 x n = (0, -n2, n1)
                t0, t1, t2 = 0.0, -n2, n1
            elif a1 <= a2:  # e_1 x n = (n2, 0, -n0)
                t0, t1, t2 = n2, 0.0, -n0
            else:  # e_2 x n = (-n1, n0, 0)
                t0, t1, t2 = -n1, n0, 0.0
            length = math.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
            t0, t1, t2 = t0 / length, t1 / length, t2 / length
            out[k, c, 0, 0], out[k, c, 1, 0], out[k, c, 2, 0] = t0, t1, t2
            out[k, c, 0, 1] = n1 * t2 - n2 * t1
            out[k, c, 1, 1] = n2 * t0 - n0 * t2
            out[k, c, 2, 1] = n0 * t1 - n1 * t0
            out[k, c, 0, 2], out[k, c, 1, 2], out[k, c, 2, 2] = n0, n1, n2
