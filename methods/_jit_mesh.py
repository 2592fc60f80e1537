"""Compiled signed distances of points to a closed triangle mesh (numba; not a check).

The planner's penetration depth of a robot link in a non-convex object
(:func:`graspbench.robots.collision._deepest_inside`) is the largest signed distance of the
link's vertices inside the object. For a point ``p`` and a mesh of triangles ``T_k``:

- the unsigned distance is ``min_k |p - c_k(p)|``, with ``c_k(p)`` the point of ``T_k`` nearest
  ``p`` (Ericson, *Real-Time Collision Detection*, sec. 5.1.5: the Voronoi region of ``p``
  among the triangle's vertices, edges and face), and the nearest triangle is the first ``k``
  reaching it;
- the sign is the mesh's winding number about ``p``, ``w(p) = sum_k Omega_k(p) / (4 pi)``, with
  ``Omega_k`` the signed solid angle of ``T_k`` seen from ``p`` (Van Oosterom and Strackee 1983,
  ``tan(Omega / 2) = a . (b x c) / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|)`` for the vertices
  ``a, b, c`` relative to ``p``): 1 inside a closed mesh whose faces turn outwards, 0 outside
  (-1 inside if they turn inwards). ``p`` is inside where ``|w| > 1/2``, and its signed distance
  is then ``+min``, else ``-min`` (positive inside, as ``trimesh.proximity.signed_distance``).

Every point against every triangle: ``n m`` nearest-point and solid-angle evaluations, under a
millisecond for a finger link's hundred vertices against a thousand triangles.
"""

from __future__ import annotations

import math

import numpy as np

from graspbench.methods._jit_linalg import kernel


@kernel
def _nearest_sq(
    px: float, py: float, pz: float, a: np.ndarray, b: np.ndarray, c: np.ndarray
) -> float:
    """The squared distance from ``p`` to the triangle ``a b c`` (Ericson's Voronoi regions)."""
    abx, aby, abz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    acx, acy, acz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
    apx, apy, apz = px - a[0], py - a[1], pz - a[2]
    d1 = abx * apx + aby * apy + abz * apz
    d2 = acx * apx + acy * apy + acz * apz
    if d1 <= 0.0 and d2 <= 0.0:  # vertex a
        return apx * apx + apy * apy + apz * apz
    bpx, bpy, bpz = px - b[0], py - b[1], pz - b[2]
    d3 = abx * bpx + aby * bpy + abz * bpz
    d4 = acx * bpx + acy * bpy + acz * bpz
    if d3 >= 0.0 and d4 <= d3:  # vertex b
        return bpx * bpx + bpy * bpy + bpz * bpz
    vc = d1 * d4 - d3 * d2
    if vc <= 0.0 and d1 >= 0.0 and d3 <= 0.0:  # edge ab
        v = d1 / (d1 - d3)
        qx, qy, qz = apx - v * abx, apy - v * aby, apz - v * abz
        return qx * qx + qy * qy + qz * qz
    cpx, cpy, cpz = px - c[0], py - c[1], pz - c[2]
    d5 = abx * cpx + aby * cpy + abz * cpz
    d6 = acx * cpx + acy * cpy + acz * cpz
    if d6 >= 0.0 and d5 <= d6:  # vertex c
        return cpx * cpx + cpy * cpy + cpz * cpz
    vb = d5 * d2 - d1 * d6
    if vb <= 0.0 and d2 >= 0.0 and d6 <= 0.0:  # edge ac
        w = d2 / (d2 - d6)
        qx, qy, qz = apx - w * acx, apy - w * acy, apz - w * acz
        return qx * qx + qy * qy + qz * qz
    va = d3 * d6 - d5 * d4
    if va <= 0.0 and (d4 - d3) >= 0.0 and (d5 - d6) >= 0.0:  # edge bc
        w = (d4 - d3) / ((d4 - d3) + (d5 - d6))
        bcx, bcy, bcz = c[0] - b[0], c[1] - b[1], c[2] - b[2]
        qx, qy, qz = bpx - w * bcx, bpy - w * bcy, bpz - w * bcz
        return qx * qx + qy * qy + qz * qz
    denom = 1.0 / (va + vb + vc)  # the face
    v = vb * denom
    w = vc * denom
    qx = apx - v * abx - w * acx
    qy = apy - v * aby - w * acy
    qz = apz - v * abz - w * acz
    return qx * qx + qy * qy + qz * qz


@kernel
def _solid_angle(
    px: float, py: float, pz: float, a: np.ndarray, b: np.ndarray, c: np.ndarray
) -> float:
    """The signed solid angle of the triangle ``a b c`` seen from ``p`` (Van Oosterom-Strackee)."""
    ax, ay, az = a[0] - px, a[1] - py, a[2] - pz
    bx, by, bz = b[0] - px, b[1] - py, b[2] - pz
    cx, cy, cz = c[0] - px, c[1] - py, c[2] - pz
    la = math.sqrt(ax * ax + ay * ay + az * az)
    lb = math.sqrt(bx * bx + by * by + bz * bz)
    lc = math.sqrt(cx * cx + cy * cy + cz * cz)
    det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
    dab = ax * bx + ay * by + az * bz
    dac = ax * cx + ay * cy + az * cz
    dbc = bx * cx + by * cy + bz * cz
    return 2.0 * math.atan2(det, la * lb * lc + dab * lc + dac * lb + dbc * la)


@kernel
def _winding(px: float, py: float, pz: float, vertices: np.ndarray, faces: np.ndarray) -> float:
    """``4 pi`` times the mesh's winding number about ``p`` (the sum of its solid angles)."""
    wind = 0.0
    for k in range(faces.shape[0]):
        a, b, c = vertices[faces[k, 0]], vertices[faces[k, 1]], vertices[faces[k, 2]]
        wind += _solid_angle(px, py, pz, a, b, c)
    return wind


@kernel
def _spheres(vertices: np.ndarray, faces: np.ndarray) -> tuple:
    """Each triangle's bounding sphere: its centroid and the farthest vertex's distance."""
    m = faces.shape[0]
    centre = np.empty((m, 3))
    radius = np.empty(m)
    for k in range(m):
        for r in range(3):
            centre[k, r] = (
                vertices[faces[k, 0], r] + vertices[faces[k, 1], r] + vertices[faces[k, 2], r]
            ) / 3.0
        far = 0.0
        for v in range(3):
            dx = vertices[faces[k, v], 0] - centre[k, 0]
            dy = vertices[faces[k, v], 1] - centre[k, 1]
            dz = vertices[faces[k, v], 2] - centre[k, 2]
            far = max(far, dx * dx + dy * dy + dz * dz)
        radius[k] = math.sqrt(far) * (1.0 + 1e-12) + 1e-15  # rounding: never inside the truth
    return centre, radius


@kernel
def deepest_inside(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> tuple:
    """The largest signed distance among ``points`` (n >= 1), its point and nearest triangle.

    The largest of the points' signed distances (see the module), with the point and the
    nearest triangle of its first maximum: the unsigned distances of all points first (a triangle
    whose bounding sphere lies no nearer than the best so far is skipped: it cannot be
    strictly nearer), then the winding number of the points from the farthest down, until
    one is inside (the deepest); when none is, the largest signed distance is minus the
    smallest unsigned one.
    """
    n, m = points.shape[0], faces.shape[0]
    centre, radius = _spheres(vertices, faces)
    dist = np.empty(n)
    near = np.empty(n, dtype=np.int64)
    for i in range(n):
        px, py, pz = points[i, 0], points[i, 1], points[i, 2]
        best, arg = math.inf, -1
        for k in range(m):
            dx, dy, dz = px - centre[k, 0], py - centre[k, 1], pz - centre[k, 2]
            low = math.sqrt(dx * dx + dy * dy + dz * dz) - radius[k]
            if low > 0.0 and low * low >= best:
                continue
            d2 = _nearest_sq(px, py, pz, vertices[faces[k, 0]], vertices[faces[k, 1]],
                             vertices[faces[k, 2]])  # fmt: skip
            if d2 < best:
                best, arg = d2, k
        dist[i], near[i] = math.sqrt(best), arg
    order = np.argsort(-dist, kind="mergesort")  # farthest first; ties in index order
    for j in range(n):
        i = order[j]
        if abs(_winding(points[i, 0], points[i, 1], points[i, 2], vertices, faces)) > 2.0 * math.pi:
            return dist[i], i, near[i]
    i = int(np.argmin(dist))
    return -dist[i], i, near[i]
