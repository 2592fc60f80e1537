"""Static balance of a standing humanoid: centre of mass over the support polygon of its feet.

The seed paper's whole-body fallback adds "joints which can move without losing humanoid body
balance" (Harada et al., section 3.4). Standing still on both feet, a humanoid is statically
balanced when the ground projection of its centre of mass lies inside the support polygon, the
convex hull of its soles. This module measures that for the robots with feet (Talos):

- :func:`sole_corners`: the sole's rectangle in the sole frame, from the foot link's collision
  mesh (its bounding box in x and y; Talos: 0.221 m x 0.134 m);
- :func:`support_polygon`: the convex hull (counter-clockwise, world x-y) of both soles at q;
- :func:`support_halfplanes`: the same polygon as outward normals and offsets (``A c <= b``), the
  form a linear constraint on the centre of mass takes;
- :func:`center_of_mass`: the whole-body centre of mass (pinocchio), world frame [m], with an
  optional payload (a held object: its mass at its centre of mass);
- :func:`balance_margin`: the signed distance [m] of the centre of mass's projection from the
  polygon's boundary, > 0 inside.

A static criterion only: no dynamics (ZMP), no friction at the feet. A grasped object counts as
a point mass at its centre of mass (``payload``).
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray
from scipy.spatial import ConvexHull

from graspbench.exceptions import ModelError

FloatArray = NDArray[np.float64]


def _require_feet(robot: Any) -> None:
    if not getattr(robot, "feet", None):
        raise ModelError(f"robot {robot.name!r} has no feet: balance applies to humanoids only")


#: (id(model), side) -> (model, the sole's corners (4, 2), the same at z = 0 (4, 3))
_SOLES: dict[tuple[int, str], tuple[Any, FloatArray, FloatArray]] = {}


def _sole_rectangle(robot: Any, side: str) -> FloatArray:
    model, geometry = robot.model, robot.geometry
    frame = model.frames[model.getFrameId(robot.feet[side])]
    joint = frame.parentJoint
    sole_inv = frame.placement.inverse()  # joint frame -> sole frame
    points = []
    for obj in geometry.geometryObjects:
        if obj.parentJoint != joint:
            continue
        geom = obj.geometry
        geom.computeLocalAABB()
        lo, hi = np.asarray(geom.aabb_local.min_), np.asarray(geom.aabb_local.max_)
        for corner in np.array(np.meshgrid(*zip(lo, hi, strict=True))).T.reshape(-1, 3):
            points.append(sole_inv.act(obj.placement.act(corner)))
    if not points:
        raise ModelError(f"robot {robot.name!r}: no collision geometry on the {side} foot")
    xy = np.asarray(points)[:, :2]
    (x0, y0), (x1, y1) = xy.min(axis=0), xy.max(axis=0)
    out = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]])
    out.setflags(write=False)
    return out


def sole_corners(robot: Any, side: str) -> FloatArray:
    """(4, 2) corners [m] of the ``side`` sole's rectangle in its sole frame (x forward)."""
    _require_feet(robot)
    if side not in robot.feet:
        raise ModelError(f"robot {robot.name!r}: no foot {side!r}; feet: {sorted(robot.feet)}")
    return _sole(robot, side)[1]


def _sole(robot: Any, side: str) -> tuple[Any, FloatArray, FloatArray]:
    """The ``_SOLES`` entry of a foot: (model, corners (4, 2), corners at z = 0 (4, 3))."""
    key = (id(robot.model), side)
    if key not in _SOLES:  # the model is kept with its entry, so its id stays unique
        xy = _sole_rectangle(robot, side)
        xyz = np.c_[xy, np.zeros(4)]
        xyz.setflags(write=False)
        _SOLES[key] = (robot.model, xy, xyz)
    return _SOLES[key]


#: id(polygon) -> (polygon, its edges, unit outward normals, offsets, unit inward normals):
#: a cached polygon (:data:`_POLYGONS`) is met again at every query with the feet where they were
_EDGES: dict[int, tuple[FloatArray, FloatArray, FloatArray, FloatArray, FloatArray]] = {}


def _edges(poly: FloatArray) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """(edges, unit outward normals, their offsets, unit inward normals) of a polygon."""
    hit = _EDGES.get(id(poly))
    if hit is None or hit[0] is not poly:
        if len(_EDGES) > 256:
            _EDGES.clear()
        edges = np.roll(poly, -1, axis=0) - poly
        norms = np.linalg.norm(edges, axis=1)[:, None]
        outward = np.c_[edges[:, 1], -edges[:, 0]] / norms
        inward = np.c_[-edges[:, 1], edges[:, 0]] / norms
        offsets = np.einsum("ij,ij->i", outward, poly)
        for arr in (edges, outward, offsets, inward):
            arr.setflags(write=False)  # shared by every query at these feet
        hit = _EDGES[id(poly)] = (poly, edges, outward, offsets, inward)
    return hit[1], hit[2], hit[3], hit[4]


#: (id(model), the soles' corners) -> (model, polygon): the feet rarely move between queries
#: (a whole-body IK keeps them where they stand), and qhull costs ~1 ms
_POLYGONS: dict[tuple[int, bytes], tuple[Any, FloatArray]] = {}


def support_polygon(robot: Any, q: Any) -> FloatArray:
    """(K, 2) vertices [m], counter-clockwise, of the convex hull of both soles at ``q``."""
    _require_feet(robot)
    corners = []
    poses = robot.frame_poses(q, list(robot.feet.values()))
    for side, frame in robot.feet.items():
        pose = poses[frame]
        local = _sole(robot, side)[2]  # the sole's corners at z = 0 in its frame
        corners.append((local @ pose[:3, :3].T + pose[:3, 3])[:, :2])
    points = np.vstack(corners)
    key = (id(robot.model), points.tobytes())
    hit = _POLYGONS.get(key)
    if hit is None:
        if len(_POLYGONS) > 256:
            _POLYGONS.clear()
        polygon = points[ConvexHull(points).vertices]  # qhull: counter-clockwise in 2-D
        polygon.setflags(write=False)
        hit = _POLYGONS[key] = (robot.model, polygon)
    return hit[1]


def support_halfplanes(robot: Any, q: Any) -> tuple[FloatArray, FloatArray]:
    """The support polygon at ``q`` as ``(A, b)``: a point c (x-y) is inside iff ``A c <= b``.

    ``A`` (K, 2) holds the edges' unit outward normals, ``b`` (K,) their offsets [m]; a point is
    ``d`` inside every edge iff ``A c <= b - d``.
    """
    _, normals, offsets, _ = _edges(support_polygon(robot, q))
    return normals, offsets


def check_payload(payload: Any) -> tuple[float, FloatArray] | None:
    """``payload`` as ``(mass [kg] >= 0, point (3,) [m])`` or None; a clear error otherwise."""
    if payload is None:
        return None
    try:
        mass, point = payload
        mass = float(mass)
        point = np.asarray(point, dtype=float).reshape(3)
    except (TypeError, ValueError):
        raise ModelError(f"payload must be (mass [kg], point (3,) [m]), got {payload!r}") from None
    if not (np.isfinite(mass) and mass >= 0.0 and np.all(np.isfinite(point))):
        raise ModelError(f"payload needs a finite mass >= 0 and a finite point, got {payload!r}")
    return mass, point


def center_of_mass(robot: Any, q: Any, payload: Any = None) -> FloatArray:
    """(3,) whole-body centre of mass [m] in the world frame at ``q``.

    ``payload``: ``(mass [kg], point (3,) [m])`` of a held object, added at its world point.
    """
    data = robot.data if robot.data is not None else robot.model.createData()  # 1.8 ms to make
    com = np.asarray(pin.centerOfMass(robot.model, data, robot.check_q(q)), dtype=float).copy()
    extra = check_payload(payload)
    if extra is None or extra[0] == 0.0:
        return com
    total = float(data.mass[0])
    return (total * com + extra[0] * extra[1]) / (total + extra[0])


def balance_margin(robot: Any, q: Any, com: FloatArray | None = None, payload: Any = None) -> float:
    """Signed distance [m] of the centre of mass from the support polygon's boundary, in x-y.

    Positive inside (statically balanced, by how much), negative outside (by how far). ``com``:
    the centre of mass at ``q`` when the caller has it already (else computed here, with
    ``payload``: ``(mass [kg], point (3,) [m])`` of a held object).
    """
    poly = support_polygon(robot, q)
    c = (center_of_mass(robot, q, payload) if com is None else np.asarray(com, dtype=float))[:2]
    edges, _, _, normals = _edges(poly)  # inward normals
    signed = np.einsum("ij,ij->i", c - poly, normals)
    if np.all(signed >= 0.0):
        return float(signed.min())
    # outside: the distance to the nearest point of the polygon's boundary
    t = np.clip(np.einsum("ij,ij->i", c - poly, edges) / np.einsum("ij,ij->i", edges, edges), 0, 1)
    nearest = poly + t[:, None] * edges
    return -float(np.min(np.linalg.norm(nearest - c, axis=1)))


__all__ = [
    "balance_margin",
    "center_of_mass",
    "check_payload",
    "sole_corners",
    "support_halfplanes",
    "support_polygon",
]
