"""Object convex polygons (OCP): oriented boxes around an object or its regions (seed sec. 3.1).

The OCP of a point set is the box whose axes are the eigenvectors of the covariance matrix of the
surface points and whose extents are the points' extents along those axes. A complex object (the
seed's vase) is first split into regions along its longest principal axis, where the radius
profile (distance of the surface from that axis, per slice) changes: a piecewise-constant fit of
the profile by dynamic programming, keeping a split only where neighbouring regions' radii differ
by at least ``min_ratio``.

A box face is *free* (offered to the palm, sec. 3.2) unless it touches another region's box or
the environment covers its centre (the table the object stands on, a shelf, ...).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

import fcl
import numpy as np
import trimesh
from numpy.typing import ArrayLike, NDArray

from graspbench.exceptions import ModelError

FloatArray = NDArray[np.float64]


def cross3(a: ArrayLike, b: ArrayLike) -> FloatArray:
    """``numpy.cross`` of two 3-vectors, to the bit, without its array machinery.

    The same products and differences (``a1 b2 - a2 b1``, ...), each rounded as numpy rounds
    them; a sixth of ``numpy.cross``'s time on 3-vectors (1.7 against 11 us), which the
    planner takes by the hundred thousand (faces, GRC frames, point-triangle distances).
    """
    a0, a1, a2 = (float(x) for x in np.asarray(a, dtype=float))
    b0, b1, b2 = (float(x) for x in np.asarray(b, dtype=float))
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


#: relative eigenvalue gap under which two principal axes count as one degenerate subspace
_DEGENERATE = 0.05


@dataclass(frozen=True)
class Face:
    """One face of an OCP box.

    Attributes
    ----------
    index : 0..5; face ``k`` has outer normal ``(+1 if k even else -1) * axis[k // 2]``.
    normal : (3,) outer unit normal.
    center : (3,) centre of the face [m].
    u, v : (3,) unit in-plane axes (``u x v = normal``).
    extent_u, extent_v : edge lengths of the face along u and v [m].
    depth : edge length of the box along the normal [m].
    """

    index: int
    normal: FloatArray
    center: FloatArray
    u: FloatArray
    v: FloatArray
    extent_u: float
    extent_v: float
    depth: float


@dataclass(frozen=True)
class OCP:
    """An oriented box around (a region of) an object.

    Attributes
    ----------
    center : (3,) box centre [m].
    rotation : (3, 3) columns are the box axes, longest edge first (right-handed).
    edges : (3,) full edge lengths [m], decreasing.
    region : index of the region of the object (0 for an object that is not split).
    free : (6,) whether each face is offered to the palm.
    axis_of_revolution : (3,) unit axis when the surface covariance has two equal eigenvalues
        (a body of revolution: can, bottle, vase), else None. About that axis PCA fixes no
        orientation; :meth:`turned_to` chooses one.
    rim : whether the box bounds a quarter of an object about its hole
        (:mod:`graspbench.planner.rim`), where fingertips aim their balls at the target.
    """

    center: FloatArray
    rotation: FloatArray
    edges: FloatArray
    region: int = 0
    free: tuple[bool, ...] = field(default=(True,) * 6)
    axis_of_revolution: FloatArray | None = None
    rim: bool = False

    @property
    def pose(self) -> FloatArray:
        """(4, 4) homogeneous pose of the box frame."""
        out = np.eye(4)
        out[:3, :3] = self.rotation
        out[:3, 3] = self.center
        return out

    def face(self, k: int) -> Face:
        """Face ``k`` (0..5) of the box."""
        axis, sign = divmod(k, 2)
        s = 1.0 if sign == 0 else -1.0
        n = s * self.rotation[:, axis]
        iu, iv = (axis + 1) % 3, (axis + 2) % 3
        u = self.rotation[:, iu]
        v = cross3(n, u)
        return Face(
            index=k,
            normal=n,
            center=self.center + 0.5 * self.edges[axis] * n,
            u=u,
            v=v,
            extent_u=float(self.edges[iu]),
            extent_v=float(self.edges[iv]),
            depth=float(self.edges[axis]),
        )

    def faces(self) -> list[Face]:
        """All six faces, free or not."""
        return [self.face(k) for k in range(6)]

    def free_faces(self) -> list[Face]:
        """The faces offered to the palm."""
        return [self.face(k) for k in range(6) if self.free[k]]

    def transformed(self, pose: ArrayLike) -> OCP:
        """The box expressed in another frame: ``pose`` (4, 4) maps this frame to that one."""
        t = np.asarray(pose, dtype=float)
        axis = self.axis_of_revolution
        return replace(
            self,
            center=t[:3, :3] @ self.center + t[:3, 3],
            rotation=t[:3, :3] @ self.rotation,
            axis_of_revolution=None if axis is None else t[:3, :3] @ axis,
        )

    def turned_to(self, direction: ArrayLike) -> OCP:
        """A body of revolution's box turned about its axis so that its faces meet ``direction``.

        The box is turned by the smallest angle (at most 45 degrees) that makes one of its side
        faces normal to ``direction`` projected on the plane across the axis, so the choice
        does not depend on how the object happens to be turned about its axis. Any other box,
        or a direction along the axis, is returned unchanged.
        """
        a = self.axis_of_revolution
        if a is None:
            return self
        d = np.asarray(direction, dtype=float)
        d = d - (d @ a) * a
        if np.linalg.norm(d) < 1e-9:
            return self
        d /= np.linalg.norm(d)
        along = int(np.argmax(np.abs(self.rotation.T @ a)))
        c = self.rotation[:, (along + 1) % 3]  # a side-face normal
        phi = math.atan2(float(np.cross(c, d) @ a), float(c @ d))  # turns c onto d
        theta = (phi + math.pi / 4) % (math.pi / 2) - math.pi / 4  # the nearest quarter turn
        if abs(theta) < 1e-12:
            return self
        turn = trimesh.transformations.rotation_matrix(theta, a)[:3, :3]
        return replace(self, rotation=turn @ self.rotation)

    def contains(self, points: ArrayLike, tol: float = 1e-9) -> NDArray[np.bool_]:
        """(k,) whether each of (k, 3) points lies in the box (with tolerance ``tol`` [m])."""
        local = (np.atleast_2d(np.asarray(points, dtype=float)) - self.center) @ self.rotation
        return np.all(np.abs(local) <= 0.5 * self.edges + tol, axis=1)


def _degenerate_groups(values: FloatArray) -> list[list[int]]:
    """Indices of decreasing ``values`` grouped where neighbours coincide (``_DEGENERATE``)."""
    scale = max(float(values[0]), 1e-18)
    groups: list[list[int]] = [[0]]
    for i in range(1, len(values)):
        if abs(values[i] - values[groups[-1][-1]]) <= _DEGENERATE * scale:
            groups[-1].append(i)
        else:
            groups.append([i])
    return groups


def _canonical_axes(values: FloatArray, vectors: FloatArray) -> FloatArray:
    """Eigenvectors with degenerate subspaces aligned with the frame axes (deterministic)."""
    order = np.argsort(values)[::-1]
    values, vectors = values[order], vectors[:, order].copy()
    for g in _degenerate_groups(values):
        if len(g) == 1:
            continue
        basis = vectors[:, g]
        proj = basis @ basis.T  # projector on the degenerate subspace
        chosen: list[FloatArray] = []
        for e in np.eye(3)[np.argsort(-np.linalg.norm(proj, axis=0))]:
            w = proj @ e
            for c in chosen:
                w = w - (w @ c) * c
            if np.linalg.norm(w) > 1e-6:
                chosen.append(w / np.linalg.norm(w))
            if len(chosen) == len(g):
                break
        vectors[:, g] = np.stack(chosen, axis=1)
    for i in range(3):  # sign: largest component positive
        if vectors[np.argmax(np.abs(vectors[:, i])), i] < 0:
            vectors[:, i] *= -1
    return vectors


def _axes_box(axes: FloatArray, mean: FloatArray, extent_points: FloatArray, region: int) -> OCP:
    local = (extent_points - mean) @ axes
    lo, hi = local.min(axis=0), local.max(axis=0)
    edges = hi - lo
    order = np.argsort(-edges, kind="stable")
    axes, lo, hi, edges = axes[:, order], lo[order], hi[order], edges[order]
    if np.linalg.det(axes) < 0:
        axes = axes.copy()
        axes[:, 2] *= -1
        lo[2], hi[2] = -hi[2], -lo[2]
    center = mean + axes @ (0.5 * (lo + hi))
    return OCP(center=center, rotation=axes, edges=edges, region=region)


def ocp_from_points(points: ArrayLike, region: int = 0) -> OCP:
    """The OCP of a point set: PCA axes, extents of the points, longest edge first.

    Parameters
    ----------
    points : (k, 3) surface points [m], k >= 4.
    region : region index stored on the box.
    """
    p = np.asarray(points, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3 or p.shape[0] < 4 or not np.isfinite(p).all():
        raise ModelError(f"OCP: need (k >= 4, 3) finite points, got shape {p.shape}")
    mean = p.mean(axis=0)
    values, vectors = np.linalg.eigh(np.cov((p - mean).T))
    return _axes_box(_canonical_axes(values, vectors), mean, p, region)


def surface_moments(mesh: trimesh.Trimesh) -> tuple[FloatArray, FloatArray]:
    """Exact mean (3,) and covariance (3, 3) of points uniform on a mesh's surface [m, m^2].

    A triangle (a, b, c) contributes ``E[x] = (a + b + c) / 3`` and
    ``E[x x^T] = (a a^T + b b^T + c c^T + s s^T) / 12`` with ``s = a + b + c``, weighted by area.
    """
    tri = np.asarray(mesh.triangles, dtype=float)
    area = np.asarray(mesh.area_faces, dtype=float)
    total = float(area.sum())
    if tri.size == 0 or total <= 0 or not np.isfinite(tri).all():
        raise ModelError("OCP: the mesh has no faces of positive area")
    s = tri.sum(axis=1)
    mean = (area[:, None] * s).sum(axis=0) / (3.0 * total)
    second = np.einsum("f,fvi,fvj->ij", area, tri, tri) + np.einsum("f,fi,fj->ij", area, s, s)
    cov = second / (12.0 * total) - np.outer(mean, mean)
    return mean, cov


def _revolution_axis(values: FloatArray, vectors: FloatArray) -> FloatArray | None:
    """The eigenvector apart when exactly two eigenvalues coincide (:func:`_degenerate_groups`)."""
    order = np.argsort(values)[::-1]
    groups = _degenerate_groups(values[order])
    if sorted(len(g) for g in groups) != [1, 2]:  # none equal, or all three (a sphere)
        return None
    (apart,) = next(g for g in groups if len(g) == 1)
    return np.asarray(vectors[:, order[apart]], dtype=float)


def _upright_axes(cov: FloatArray) -> FloatArray:
    """Box axes with the frame's z kept: the eigenvectors of the covariance's x-y block, and z."""
    values, vectors = np.linalg.eigh(cov[:2, :2])
    flat = np.zeros((3, 3))
    flat[:2, :2] = vectors
    flat[2, 2] = 1.0
    return _canonical_axes(np.r_[values, -1.0], flat)


def ocp_from_mesh(mesh: trimesh.Trimesh, region: int = 0) -> OCP:
    """The OCP of a mesh: eigenvectors of its exact surface covariance, extents of its vertices.

    The seed's OCP is the smallest box holding the object, found from the covariance's
    eigenvectors. An attachment (a mug's handle) tilts those axes away from the frame's z,
    the vertical of an object standing on a support (:meth:`GraspObject.pose_on`); the box
    whose axes are z and the eigenvectors of the covariance across z is then smaller, its
    bottom face lies on the support and its top face is level. The smaller of the two boxes is
    the OCP (the principal one on a tie, up to ``1e-6`` of its volume: rounding).
    """
    mean, cov = surface_moments(mesh)
    values, vectors = np.linalg.eigh(cov)
    vertices = np.asarray(mesh.vertices, dtype=float)
    box = _axes_box(_canonical_axes(values, vectors), mean, vertices, region)
    upright = _axes_box(_upright_axes(cov), mean, vertices, region)
    if float(np.prod(upright.edges)) < (1.0 - 1e-6) * float(np.prod(box.edges)):
        box = upright  # the principal axes were tilted
    axis = _revolution_axis(values, vectors)
    if axis is not None and not _round_about(box, axis, vertices):
        axis = None  # equal moments but not round (a square prism): its faces fix the box
    return replace(box, axis_of_revolution=axis)


def _round_about(box: OCP, axis: FloatArray, vertices: FloatArray, tol: float = 0.02) -> bool:
    """Whether the vertices' extents across ``axis`` stay the box's at every turn about it."""
    along = int(np.argmax(np.abs(box.rotation.T @ axis)))
    iu, iv = (along + 1) % 3, (along + 2) % 3
    u, v = box.rotation[:, iu], box.rotation[:, iv]
    width = max(float(box.edges[iu]), float(box.edges[iv]), 1e-12)
    for theta in (math.pi / 8, math.pi / 4, 3 * math.pi / 8):
        c, s = math.cos(theta), math.sin(theta)
        for w, edge in ((c * u + s * v, box.edges[iu]), (c * v - s * u, box.edges[iv])):
            if abs(float(np.ptp(vertices @ w)) - float(edge)) > tol * width:
                return False
    return True


def _segment_profile(radius: FloatArray, k: int) -> list[int]:
    """Cut indices of the least-squares piecewise-constant fit of ``radius`` by ``k`` segments."""
    n = len(radius)
    c1 = np.concatenate([[0.0], np.cumsum(radius)])
    c2 = np.concatenate([[0.0], np.cumsum(radius**2)])
    best = np.full((k + 1, n + 1), np.inf)
    back = np.zeros((k + 1, n + 1), dtype=int)
    best[0, 0] = 0.0
    for j in range(1, k + 1):
        for b in range(j, n + 1):
            a = np.arange(j - 1, b)
            s = c1[b] - c1[a]
            c = best[j - 1, a] + c2[b] - c2[a] - s * s / (b - a)
            i = int(np.argmin(c))
            best[j, b], back[j, b] = c[i], a[i]
    cuts = [n]
    for j in range(k, 0, -1):
        cuts.append(int(back[j, cuts[-1]]))
    return sorted(cuts)


def _clip_polygon(poly: list[FloatArray], d: list[float]) -> list[FloatArray]:
    """Sutherland-Hodgman: keep the part of a polygon where the signed value ``d >= 0``."""
    out: list[FloatArray] = []
    n = len(poly)
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        dp, dq = d[i], d[(i + 1) % n]
        if dp >= 0:
            out.append(p)
        if (dp >= 0) != (dq >= 0):
            out.append(p + (dp / (dp - dq)) * (q - p))
    return out


def _slab(
    mesh: trimesh.Trimesh, origin: FloatArray, axis: FloatArray, lo: float, hi: float
) -> trimesh.Trimesh:
    """The part of a mesh's surface with ``lo <= (x - origin) . axis <= hi`` (triangles clipped)."""
    tri = np.asarray(mesh.triangles, dtype=float)
    t = (tri - origin) @ axis
    inside = np.all((t >= lo) & (t <= hi), axis=1)
    cross = ~inside & np.any((t >= lo), axis=1) & np.any((t <= hi), axis=1)
    kept = [tri[inside]]
    for f in np.flatnonzero(cross):
        poly = list(tri[f])
        for plane in (lo, hi):
            if not np.isfinite(plane) or len(poly) < 3:
                continue
            sign = 1.0 if plane == lo else -1.0
            d = [sign * (float((p - origin) @ axis) - plane) for p in poly]
            poly = _clip_polygon(poly, d)
        if len(poly) >= 3:
            kept.append(
                np.array([[poly[0], poly[i], poly[i + 1]] for i in range(1, len(poly) - 1)])
            )
    triangles = np.concatenate(kept, axis=0) if kept else np.empty((0, 3, 3))
    return trimesh.Trimesh(**trimesh.triangles.to_kwargs(triangles), process=False)


def _split_axis(box: OCP) -> int:
    """The box axis :func:`split_regions` cuts along: a body's axis of revolution, else the longest.

    A body of revolution's radius varies along its axis only; across it, the profile is the
    chord of every section at once and says nothing of a neck or a shoulder. When such a body
    is wider than it is tall (a squat vase), its longest box axis lies across it.
    """
    if box.axis_of_revolution is None:
        return 0
    return int(np.argmax(np.abs(box.rotation.T @ box.axis_of_revolution)))


def split_regions(
    mesh: trimesh.Trimesh,
    max_regions: int = 3,
    *,
    min_ratio: float = 1.3,
    min_fraction: float = 0.1,
    bins: int = 64,
    samples: int = 4000,
    seed: int = 0,
) -> list[OCP]:
    """OCP boxes of an object, split into up to ``max_regions`` regions along one axis.

    The axis is a body of revolution's own, any other body's longest (:func:`_split_axis`).

    Parameters
    ----------
    mesh : the object's surface (object frame) [m].
    max_regions : upper bound on the number of regions (1: a single box).
    min_ratio : neighbouring regions are kept apart only if their mean radii differ by this
        factor (larger / smaller).
    min_fraction : a region spans at least this fraction of the object's length.
    bins : slices of the radius profile.
    samples : surface points sampled (seeded) to measure the radius profile.
    seed : seed of the surface sampling.

    Returns
    -------
    list of OCP (each from the exact surface moments of its slab of the mesh), ordered along the
    split axis, with the faces between regions marked not free.
    """
    if max_regions < 1:
        raise ModelError(f"max_regions: {max_regions!r} must be >= 1")
    whole = ocp_from_mesh(mesh)
    if max_regions == 1:
        return [whole]
    along = _split_axis(whole)
    axis = whole.rotation[:, along]
    sampled, _ = trimesh.sample.sample_surface(mesh, samples, seed=seed)
    points = np.asarray(sampled, dtype=float)
    t = (points - whole.center) @ axis
    radial = np.linalg.norm((points - whole.center) - np.outer(t, axis), axis=1)
    half = 0.5 * whole.edges[along]
    edges = np.linspace(-half, half, bins + 1)
    which = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, bins - 1)
    profile = np.full(bins, np.nan)
    for b in range(bins):
        if np.any(which == b):
            profile[b] = np.percentile(radial[which == b], 90)
    good = np.isfinite(profile)
    profile = np.where(
        good, profile, np.interp(np.arange(bins), np.flatnonzero(good), profile[good])
    )
    min_bins = max(1, int(np.ceil(min_fraction * bins)))
    cuts = [0, bins]
    for k in range(max_regions, 1, -1):
        candidate = _segment_profile(profile, k)
        lengths = np.diff(candidate)
        means = [profile[a:b].mean() for a, b in zip(candidate[:-1], candidate[1:], strict=True)]
        ratios = [
            max(a, b) / max(min(a, b), 1e-9) for a, b in zip(means[:-1], means[1:], strict=True)
        ]
        if lengths.min() >= min_bins and min(ratios) >= min_ratio:
            cuts = candidate
            break
    if len(cuts) == 2:
        return [whole]
    boxes: list[OCP] = []
    for r, (a, b) in enumerate(zip(cuts[:-1], cuts[1:], strict=True)):
        lo = edges[a] if a > 0 else -np.inf
        hi = edges[b] if b < bins else np.inf
        part = _slab(mesh, whole.center, axis, lo, hi)
        if len(part.faces) == 0:
            raise ModelError(f"OCP: region {r} of the split is empty")
        boxes.append(ocp_from_mesh(part, region=r))
    return mark_touching(boxes)


def _box_object(edges: ArrayLike, pose: FloatArray) -> fcl.CollisionObject:
    e = np.maximum(np.asarray(edges, dtype=float), 1e-6)
    return fcl.CollisionObject(fcl.Box(*e), fcl.Transform(pose[:3, :3], pose[:3, 3]))


def _face_slab(box: OCP, k: int, thickness: float, size: float = 0.98) -> fcl.CollisionObject:
    """A slab ``thickness`` [m] thick on face ``k``'s outer side, ``size`` times the face wide."""
    f = box.face(k)
    pose = np.eye(4)
    pose[:3, :3] = np.stack([f.u, f.v, f.normal], axis=1)
    pose[:3, 3] = f.center + 0.5 * thickness * f.normal
    return _box_object([size * f.extent_u, size * f.extent_v, thickness], pose)


def _touches(slab: fcl.CollisionObject, other: fcl.CollisionObject) -> bool:
    request = fcl.CollisionRequest()
    result = fcl.CollisionResult()
    return bool(fcl.collide(slab, other, request, result) > 0)


def mark_touching(
    boxes: Sequence[OCP],
    environment: Sequence[fcl.CollisionObject] = (),
    *,
    tol: float = 0.005,
) -> list[OCP]:
    """Boxes with ``free`` updated for the faces that touch something.

    A face is not free if a slab ``tol`` [m] thick on its outer side touches another box, or if
    the environment (python-fcl collision objects in the same frame as the boxes) covers the
    face's centre, where the palm approaches it: the slab's middle, ``tol`` wide. A face that
    the environment only grazes at its rim (the side of a box tilted by an off-centre handle,
    its lower corner in the table) stays free; the hand's own collision test at each palm pose
    (:func:`graspbench.planner.palm.hand_in_environment`) decides there.
    """
    others = [_box_object(b.edges, b.pose) for b in boxes]
    out = []
    for i, box in enumerate(boxes):
        free = list(box.free)
        for k in range(6):
            if not free[k]:
                continue
            slab = _face_slab(box, k, tol)
            hit = any(_touches(slab, o) for j, o in enumerate(others) if j != i)
            if environment and not hit:
                f = box.face(k)
                middle = _face_slab(box, k, tol, tol / max(min(f.extent_u, f.extent_v), tol))
                hit = any(_touches(middle, e) for e in environment)
            free[k] = not hit
        out.append(replace(box, free=tuple(free)))
    return out
