"""Distances between links, objects and the environment with python-fcl.

A :class:`CollisionObject` wraps one python-fcl geometry (a primitive or a triangle mesh) with
its world pose and a triangle mesh of its surface. :func:`distance` returns the signed distance,
the nearest points and the OUTWARD surface normal of the second object at its nearest point:

- ``normal_b`` points OUT of ``b`` (from ``b``'s surface into free space, towards ``a`` when they
  are apart). A finger pushing on an object ``b`` at ``point_b`` pushes along ``-normal_b``,
  which is graspbench's contact normal convention (normals INTO the object).
- If ``b`` is a mesh, ``normal_b`` is the normal of the mesh face fcl reports as the nearest
  (its triangle id ``b2``), as the seed did with PQP; when the nearest point lies on an edge
  or vertex (shared by several faces), the face among those sharing it whose normal points
  most towards ``a`` (fcl reports any one of them). If ``b`` is a primitive (sphere, capsule,
  box, cylinder), it is the analytic normal at ``point_b`` (fcl's GJK places nearest points
  of curved primitives to ~1e-5 m, so such normals are good to ~1e-3 rad).
- Separated: ``distance > 0``. Touching or penetrating: ``distance = -depth <= 0``; for two
  primitives the depth is fcl's exact signed distance; with a mesh it is the depth of the
  deepest vertex of one body inside the other (fcl alone reads 0 for penetrating meshes): a
  convex body (every finger link, boxes, cans) uses its face planes (exact, well under 1 ms),
  a non-convex one every vertex against every triangle, compiled (about a millisecond; use
  :func:`collide` for a yes/no answer in 5 us). A body wholly inside another (which fcl,
  measuring between surfaces, reads as apart) is detected and reported as penetrating.
- Two convex surfaces (not both primitives: every finger link against a box, can or sphere)
  are measured as solids by fcl's GJK on their polytopes, about ten times cheaper than
  triangle against triangle, and taken only where the plane between its nearest points proves
  the distance to 1 nm (:data:`GJK_CERTIFIED`); otherwise (GJK stopped short, a few cm away)
  by the BVH. :func:`collide` and :func:`separation` test such pairs as solids too.

Frames: every point and normal is in the world frame [m].

python-fcl quirk this module works around: for a primitive against a mesh, python-fcl 0.7
returns nearest points swapped and in local frames; such pairs are therefore computed mesh
against mesh (the primitive tessellated), which gives world points and triangle ids.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from typing import Any

import fcl
import numpy as np
import trimesh
from numpy.typing import NDArray

from graspbench.exceptions import ModelError

FloatArray = NDArray[np.float64]

PRIMITIVES = ("sphere", "capsule", "box", "cylinder")


def _bvh(mesh: trimesh.Trimesh) -> Any:
    model = fcl.BVHModel()
    model.beginModel(len(mesh.vertices), len(mesh.faces))
    model.addSubModel(np.asarray(mesh.vertices, float), np.asarray(mesh.faces, np.int32))
    model.endModel()
    return model


#: id(mesh) -> (the mesh, its BVH) and id(mesh) -> (the mesh, is it convex): a mesh's BVH and
#: its convexity test cost milliseconds each, and the planner builds the same object and
#: environment anew for every plan; both are made on first need (a robot link that no query
#: reaches past the box test never builds either). The mesh is kept with its entry (its id
#: stays unique); meshes are read, never changed, by this module.
_BVHS: dict[int, tuple[trimesh.Trimesh, Any]] = {}
_CONVEX: dict[int, tuple[trimesh.Trimesh, bool]] = {}


def _bvh_of(mesh: trimesh.Trimesh) -> Any:
    """The fcl BVH model of ``mesh``, built once per mesh object."""
    entry = _BVHS.get(id(mesh))
    if entry is None or entry[0] is not mesh:
        entry = _BVHS[id(mesh)] = (mesh, _bvh(mesh))
    return entry[1]


_CONVEX_GEOMETRY: dict[int, tuple[trimesh.Trimesh, Any]] = {}
#: two convex surfaces (not both primitives) are measured and tested as solids by fcl's GJK on
#: their polytopes (:func:`_convex_distance`); False: as triangle surfaces by the BVH, as every
#: other mesh pair is
CONVEX_GJK = True


def _convex_of(mesh: trimesh.Trimesh) -> Any:
    """The fcl convex polytope of a convex ``mesh`` (its vertices and faces), built once."""
    entry = _CONVEX_GEOMETRY.get(id(mesh))
    if entry is None or entry[0] is not mesh:
        faces = np.asarray(mesh.faces, dtype=np.int64)
        flat = np.hstack([np.full((len(faces), 1), 3, dtype=np.int64), faces]).ravel()
        geometry = fcl.Convex(np.asarray(mesh.vertices, dtype=float), len(faces), flat)
        entry = _CONVEX_GEOMETRY[id(mesh)] = (mesh, geometry)
    return entry[1]


def _is_convex(mesh: trimesh.Trimesh) -> bool:
    """Whether ``mesh`` is convex (trimesh's test), computed once per mesh object."""
    entry = _CONVEX.get(id(mesh))
    if entry is None or entry[0] is not mesh:
        entry = _CONVEX[id(mesh)] = (mesh, bool(mesh.is_convex))
    return entry[1]


def _tf(pose: FloatArray) -> Any:
    return fcl.Transform(np.ascontiguousarray(pose[:3, :3]), np.ascontiguousarray(pose[:3, 3]))


def check_pose(pose: Any) -> FloatArray:
    """``pose`` as a checked (4, 4) homogeneous matrix (identity for None)."""
    if pose is None:
        return np.eye(4)
    arr = np.asarray(pose, dtype=float)
    if arr.shape != (4, 4) or not np.all(np.isfinite(arr)):
        raise ModelError(f"pose must be a finite (4, 4) homogeneous matrix, got shape {arr.shape}")
    rot = arr[:3, :3]
    if not np.allclose(rot @ rot.T, np.eye(3), atol=1e-6) or np.linalg.det(rot) < 0:
        raise ModelError("pose rotation is not a proper rotation matrix")
    return arr


@dataclass
class CollisionObject:
    """A python-fcl geometry at a world pose, with its surface mesh.

    Attributes
    ----------
    kind : ``"mesh"``, ``"sphere"``, ``"capsule"``, ``"box"`` or ``"cylinder"``.
    mesh : trimesh.Trimesh
        Surface in the object's own frame (for primitives, a fine tessellation).
    pose : ndarray, shape (4, 4)
        World pose of the object's frame. Change it with :meth:`set_pose`.
    params : dict
        Primitive sizes [m] (``radius``, ``length``, ``extents``).
    name : str
    """

    kind: str
    mesh: trimesh.Trimesh
    pose: FloatArray
    params: dict[str, Any] = field(default_factory=dict)
    name: str = ""
    geometry: Any = None  # the fcl geometry used for primitive-primitive queries
    _fcl: Any = None
    _fcl_mesh: Any = None
    _fcl_convex: Any = None
    _neighbours: dict[int, NDArray[np.int64]] = field(default_factory=dict)
    _moved: bool = False  # the pose changed since fcl's transform was set
    _bounds: FloatArray | None = None  # world_bounds at the current pose
    _box: tuple[float, ...] | None = None  # the same six numbers as Python floats

    def __post_init__(self) -> None:
        self.pose = check_pose(self.pose)
        # plain arrays: trimesh's cached properties cost ~10 us per access (hashing)
        self.face_normals = np.array(self.mesh.face_normals, dtype=float)
        self.faces = np.array(self.mesh.faces, dtype=np.int64)
        self.vertices = np.array(self.mesh.vertices, dtype=float)
        self._plane_tol = 1e-7 + 1e-6 * float(np.ptp(self.vertices, axis=0).max())
        self._face_offsets = np.einsum(
            "ij,ij->i", self.face_normals, self.vertices[self.faces[:, 0]]
        )
        lo, hi = self.vertices.min(axis=0), self.vertices.max(axis=0)
        if self.kind in ("sphere", "capsule", "cylinder"):  # the true shape's box, not the
            r = float(self.params["radius"])  # tessellation's (which lies inside it)
            half_z = r if self.kind == "sphere" else 0.5 * float(self.params["length"])
            half_z += r if self.kind == "capsule" else 0.0
            lo, hi = np.array([-r, -r, -half_z]), np.array([r, r, half_z])
        self._center, self._half = 0.5 * (lo + hi), 0.5 * (hi - lo)
        if self.kind != "mesh":  # a mesh's fcl object (its BVH) is built on first need
            self._fcl = fcl.CollisionObject(self.geometry, _tf(self.pose))

    @property
    def convex(self) -> bool:
        """Whether the surface is convex (then penetration depths use its face planes)."""
        return _is_convex(self.mesh)

    @property
    def is_primitive(self) -> bool:
        """True for spheres, capsules, boxes and cylinders."""
        return self.kind in PRIMITIVES

    @property
    def fcl_object(self) -> Any:
        """The ``fcl.CollisionObject`` (primitive or BVH) at the current pose."""
        if self.kind == "mesh":
            return self.mesh_object()
        if self._moved:
            self._sync()
        return self._fcl

    def mesh_object(self) -> Any:
        """An ``fcl.CollisionObject`` of the surface mesh (built on first use) at the pose."""
        if self._fcl_mesh is None:
            self._fcl_mesh = fcl.CollisionObject(_bvh_of(self.mesh), _tf(self.pose))
            if self.kind == "mesh":  # one fcl object, now at the current pose
                self._fcl = self._fcl_mesh
                # still moved if a polytope built before it stands at an older pose
                self._moved = self._moved and self._fcl_convex is not None
            return self._fcl_mesh
        if self._moved:
            self._sync()
        return self._fcl_mesh

    def convex_object(self) -> Any:
        """An ``fcl.CollisionObject`` of the surface as a convex polytope, at the pose.

        Only for a :attr:`convex` surface (the caller tests it): fcl's GJK then measures the
        distance between the solids, where the BVH measures between the triangles.
        """
        if self._fcl_convex is None:
            self._fcl_convex = fcl.CollisionObject(_convex_of(self.mesh), _tf(self.pose))
            return self._fcl_convex
        if self._moved:
            self._sync()
        return self._fcl_convex

    def set_pose(self, pose: Any, check: bool = True) -> CollisionObject:
        """Move the object to a world ``pose`` (4, 4); returns self.

        fcl's transform follows on the next query (building one costs ~10 us, and a robot's
        links are all moved at every configuration while a query may need a few of them).
        """
        self.pose = check_pose(pose) if check else pose
        self._moved = True
        self._bounds = self._box = None
        return self

    def _sync(self) -> None:
        tf = _tf(self.pose)
        if self._fcl is not None:
            self._fcl.setTransform(tf)
        if self._fcl_mesh is not None and self._fcl_mesh is not self._fcl:
            self._fcl_mesh.setTransform(tf)
        if self._fcl_convex is not None:
            self._fcl_convex.setTransform(tf)
        self._moved = False

    def neighbours(self, tri: int) -> NDArray[np.int64]:
        """Faces sharing a vertex with triangle ``tri`` (itself included)."""
        out = self._neighbours.get(tri)
        if out is None:
            vf = self.mesh.vertex_faces[self.faces[tri]]
            out = np.unique(vf[vf >= 0]).astype(np.int64)
            self._neighbours[tri] = out
        return out

    def world_bounds(self) -> FloatArray:
        """World axis-aligned bounds of the object, shape (2, 3) [m] (from its local box).

        They contain the object (for a sphere, capsule or cylinder the true shape, not only
        its tessellation); computed once per pose.
        """
        if self._bounds is None:
            rot = self.pose[:3, :3]
            center = rot @ self._center + self.pose[:3, 3]
            half = np.abs(rot) @ self._half
            self._bounds = np.array([center - half, center + half])
        return self._bounds

    def box(self) -> tuple[float, ...]:
        """:meth:`world_bounds` as six floats ``(xmin, ymin, zmin, xmax, ymax, zmax)`` [m].

        For tests of a few numbers: Python's comparisons of floats cost far less than numpy's
        calls on arrays of three.
        """
        if self._box is None:
            self._box = tuple(self.world_bounds().ravel().tolist())
        return self._box

    def world_mesh(self) -> trimesh.Trimesh:
        """The surface mesh moved to the world frame."""
        out = self.mesh.copy()
        out.apply_transform(self.pose)
        return out


# --- constructors ---------------------------------------------------------------------------
def _positive(what: str, **values: float) -> None:
    for key, value in values.items():
        if not (np.isfinite(value) and value > 0):
            raise ModelError(f"{what}: {key} must be > 0 [m], got {value!r}")


def from_mesh(mesh: trimesh.Trimesh, pose: Any = None, name: str = "") -> CollisionObject:
    """A triangle mesh (in its own frame) at a world ``pose``."""
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise ModelError(f"collision mesh {name!r} must be a non-empty trimesh.Trimesh")
    return CollisionObject("mesh", mesh, check_pose(pose), name=name)


_TESSELLATIONS: dict[tuple[Any, ...], trimesh.Trimesh] = {}


def _tessellation(key: tuple[Any, ...], make: Any) -> trimesh.Trimesh:
    """The surface mesh of a primitive of one kind and size, made once (then shared, read)."""
    if key not in _TESSELLATIONS:
        _TESSELLATIONS[key] = make()
    return _TESSELLATIONS[key]


def sphere(radius: float, pose: Any = None, name: str = "") -> CollisionObject:
    """A sphere of ``radius`` [m] centred at the pose's origin."""
    _positive("sphere", radius=radius)
    mesh = _tessellation(
        ("sphere", radius), lambda: trimesh.creation.icosphere(subdivisions=4, radius=radius)
    )
    return CollisionObject(
        "sphere", mesh, check_pose(pose), {"radius": radius}, name, fcl.Sphere(radius)
    )


def capsule(radius: float, length: float, pose: Any = None, name: str = "") -> CollisionObject:
    """A capsule along the pose's z axis: segment ``length`` [m] centred at the origin."""
    _positive("capsule", radius=radius, length=length)
    mesh = _tessellation(
        ("capsule", radius, length),
        lambda: trimesh.creation.capsule(height=length, radius=radius, count=[48, 24]),
    )
    params = {"radius": radius, "length": length}
    return CollisionObject(
        "capsule", mesh, check_pose(pose), params, name, fcl.Capsule(radius, length)
    )


def box(extents: Sequence[float], pose: Any = None, name: str = "") -> CollisionObject:
    """A box of ``extents`` (x, y, z) [m] centred at the pose's origin."""
    ex = [float(e) for e in extents]
    if len(ex) != 3:
        raise ModelError(f"box extents must have 3 entries, got {len(ex)}")
    _positive("box", x=ex[0], y=ex[1], z=ex[2])
    mesh = _tessellation(("box", *ex), lambda: trimesh.creation.box(extents=ex))
    return CollisionObject("box", mesh, check_pose(pose), {"extents": ex}, name, fcl.Box(*ex))


def cylinder(radius: float, length: float, pose: Any = None, name: str = "") -> CollisionObject:
    """A cylinder along the pose's z axis, ``length`` [m] centred at the origin."""
    _positive("cylinder", radius=radius, length=length)
    mesh = _tessellation(
        ("cylinder", radius, length),
        lambda: trimesh.creation.cylinder(radius=radius, height=length, sections=96),
    )
    params = {"radius": radius, "length": length}
    return CollisionObject(
        "cylinder", mesh, check_pose(pose), params, name, fcl.Cylinder(radius, length)
    )


def from_object(obj: Any, pose: Any = None) -> CollisionObject:
    """A :class:`graspbench.objects.GraspObject` (its mesh) at a world ``pose``."""
    return from_mesh(obj.mesh, pose, name=obj.name)


def from_environment(env: Any) -> list[CollisionObject]:
    """One exact box per part of a :class:`graspbench.objects.Environment`."""
    return [box(list(b.extents), b.pose, name=f"{env.name}/{n}") for n, b in env.parts.items()]


# --- queries --------------------------------------------------------------------------------
@dataclass(frozen=True)
class DistanceResult:
    """Result of :func:`distance` (world frame, metres).

    Attributes
    ----------
    distance : float
        > 0 apart, <= 0 touching or penetrating (minus the depth).
    point_a, point_b : ndarray, shape (3,)
        Nearest points on ``a`` and ``b`` (when penetrating: the deepest point and its
        projection on the other surface).
    normal_b : ndarray, shape (3,)
        Unit outward normal of ``b`` at ``point_b`` (see module docstring).
    triangle_b : int
        Triangle of ``b``'s mesh that gave the normal, -1 for a primitive.
    """

    distance: float
    point_a: FloatArray
    point_b: FloatArray
    normal_b: FloatArray
    triangle_b: int = -1

    @property
    def in_collision(self) -> bool:
        """True if touching or penetrating."""
        return self.distance <= 0.0


_DREQ = fcl.DistanceRequest(enable_nearest_points=True, enable_signed_distance=True)


def _face_normal_world(obj: CollisionObject, tri: int) -> FloatArray:
    n = obj.face_normals[tri]
    return np.asarray(obj.pose[:3, :3] @ n, dtype=float)


def _best_face(obj: CollisionObject, tri: int, point: FloatArray, towards: FloatArray) -> int:
    """The reported triangle, or a better one sharing ``point``.

    If ``point`` lies on an edge or vertex shared with other faces, the face among them whose
    normal is closest to ``towards`` (world, unit).
    """
    rot, t = obj.pose[:3, :3], obj.pose[:3, 3]
    local_u = rot.T @ towards
    if obj.face_normals[tri] @ local_u > 0.9999:
        return tri
    best = _on_plane_towards(obj, rot.T @ (point - t), local_u, obj.neighbours(tri))
    return tri if best is None else best  # None: a numerical corner


def _on_plane_towards(
    obj: CollisionObject,
    local_p: FloatArray,
    local_u: FloatArray,
    cand: NDArray[np.int64] | None = None,
) -> int | None:
    """The face through ``local_p`` most along ``local_u``, among ``cand`` (default: all faces).

    The faces whose planes pass through the point (within tolerance), the first of them if
    ``local_u`` is zero. Both in the object's frame; None when no plane of ``cand`` does.
    """
    normals = obj.face_normals if cand is None else obj.face_normals[cand]
    offsets = obj._face_offsets if cand is None else obj._face_offsets[cand]
    on = np.flatnonzero(np.abs(normals @ local_p - offsets) < obj._plane_tol)
    if len(on) == 0:
        return None
    faces = on if cand is None else cand[on]
    return int(faces[int(np.argmax(normals[on] @ local_u))])


def _unit(v: FloatArray) -> FloatArray | None:
    norm = math.sqrt(float(v @ v))  # numpy's norm of a vector, to the bit, without its overhead
    return v / norm if norm > 1e-12 else None


def distance(a: CollisionObject, b: CollisionObject) -> DistanceResult:
    """Signed distance between ``a`` and ``b`` with nearest points and ``b``'s outward normal.

    See the module docstring for the normal and penetration conventions.
    """
    primitive_pair = a.is_primitive and b.is_primitive
    if CONVEX_GJK and not primitive_pair and a.convex and b.convex:
        proven = _convex_distance(a, b)
        if proven is not None:
            return proven
    oa, ob = (a.fcl_object, b.fcl_object) if primitive_pair else (a.mesh_object(), b.mesh_object())
    res = fcl.DistanceResult()
    try:
        d = float(fcl.distance(oa, ob, _DREQ, res))
    except Exception as error:  # pragma: no cover - fcl failure
        raise ModelError(f"fcl distance failed for {a.name!r}, {b.name!r}: {error}") from error
    pa, pb = np.array(res.nearest_points[0], float), np.array(res.nearest_points[1], float)
    if d > 0.0:
        tri = -1 if primitive_pair else int(res.b2)
        normal = None
        if b.kind == "mesh" and tri >= 0:
            gap = _unit(pa - pb)
            if gap is not None:
                tri = _best_face(b, tri, pb, gap)
            normal = _face_normal_world(b, tri)
        if normal is None:
            normal = _primitive_normal(b, pb, pa)
        if normal is None:  # pragma: no cover - distance > 0 with equal points
            normal = _face_normal_world(b, max(tri, 0))
        if not primitive_pair and _contained(a, b, pa, pb, normal, int(res.b1)):
            return _mesh_penetration(a, b)
        return DistanceResult(d, pa, pb, normal, tri if b.kind == "mesh" else -1)
    if primitive_pair:
        return _primitive_penetration(a, b, d, pa, pb)
    return _mesh_penetration(a, b)


#: [m] a GJK distance is taken only when the separating plane through its nearest points
#: proves it to this much (:func:`_gjk`); otherwise the triangle BVH measures the pair
GJK_CERTIFIED = 1e-9


def _gjk(a: CollisionObject, b: CollisionObject, request: Any) -> tuple[float, Any, float]:
    """The GJK distance (fcl) between two convex solids, its result, and a proven lower bound.

    libccd's GJK stops within a tolerance of the distance (measured: exact to rounding below
    2 mm, up to 6e-5 m too far at 3-10 cm on finger links against a sphere). The plane normal to
    the gap between its nearest points bounds the distance from below by the two bodies'
    support values along it (their vertices: any unit direction gives such a bound for convex
    bodies); where GJK is exact the bound equals it. 0 when the solids touch or overlap.
    """
    res = fcl.DistanceResult()
    try:
        d = float(fcl.distance(a.convex_object(), b.convex_object(), request, res))
    except Exception as error:  # pragma: no cover - fcl failure
        raise ModelError(f"fcl distance failed for {a.name!r}, {b.name!r}: {error}") from error
    if d <= 0.0:
        return d, res, 0.0
    gap = np.asarray(res.nearest_points[0], float) - np.asarray(res.nearest_points[1], float)
    unit = _unit(gap)
    if unit is None:  # pragma: no cover - distance > 0 with equal points
        return d, res, 0.0
    ra, rb = a.pose[:3, :3], b.pose[:3, :3]
    low_a = float((a.vertices @ (ra.T @ unit)).min()) + float(a.pose[:3, 3] @ unit)
    high_b = float((b.vertices @ (rb.T @ unit)).max()) + float(b.pose[:3, 3] @ unit)
    return d, res, max(low_a - high_b, 0.0)


def _convex_distance(a: CollisionObject, b: CollisionObject) -> DistanceResult | None:
    """:func:`distance` for two convex surfaces (not both primitives) by GJK, if proven.

    Between two convex solids GJK's distance and nearest points are the ones the triangle BVH
    gives (to rounding where the nearest points are unique; among equally near points where
    two faces are parallel, possibly another of them), at a fraction of its cost; a body
    inside the other is not apart (GJK measures solids), so no containment test follows.
    None when the separating-plane bound does not prove the distance to
    :data:`GJK_CERTIFIED` (the caller then asks the BVH). ``b``'s normal: the face through
    ``point_b`` most towards ``a`` (a mesh), or the primitive's own
    (:func:`_primitive_normal`); penetration as for any mesh (:func:`_mesh_penetration`).
    """
    d, res, low = _gjk(a, b, _DREQ)
    if d <= 0.0:
        return _mesh_penetration(a, b)
    if d - low > GJK_CERTIFIED:
        return None
    pa, pb = np.array(res.nearest_points[0], float), np.array(res.nearest_points[1], float)
    gap = _unit(pa - pb)
    if b.kind != "mesh":
        normal = _primitive_normal(b, pb, pa)
        if normal is None:  # pragma: no cover - distance > 0 with equal points
            normal = gap if gap is not None else np.array([0.0, 0.0, 1.0])
        return DistanceResult(d, pa, pb, normal, -1)
    tri = _face_through(b, pb, gap)
    return DistanceResult(d, pa, pb, _face_normal_world(b, tri), tri)


def _face_through(obj: CollisionObject, point: FloatArray, towards: FloatArray | None) -> int:
    """The face of a convex ``obj`` whose plane holds ``point`` (world), most towards ``towards``.

    On a convex surface the faces whose planes pass through a surface point are the faces that
    hold it (one inside a face, its neighbours on an edge or vertex): :func:`_best_face`'s
    choice without a reported triangle. The nearest plane if none is within tolerance.
    """
    rot, t = obj.pose[:3, :3], obj.pose[:3, 3]
    local_p = rot.T @ (point - t)
    best = _on_plane_towards(obj, local_p, np.zeros(3) if towards is None else rot.T @ towards)
    if best is None:  # pragma: no cover - GJK's point off every plane
        return int(np.argmin(np.abs(obj.face_normals @ local_p - obj._face_offsets)))
    return best


def _contained(
    a: CollisionObject, b: CollisionObject, pa: FloatArray, pb: FloatArray, normal_b, tri_a: int
) -> bool:
    """True if one body lies inside the other although their surfaces are apart.

    fcl measures mesh-mesh distance between surfaces, so a link wholly inside an object reads
    as separated. Then ``a``'s nearest point lies behind ``b``'s nearest face (or the reverse).
    """
    gap = pa - pb
    if float(normal_b @ gap) < 0.0:
        return True
    ba, bb = a.box(), b.box()
    if (
        bb[0] < ba[0]
        or bb[1] < ba[1]
        or bb[2] < ba[2]
        or bb[3] > ba[3]
        or bb[4] > ba[4]
        or (bb[5] > ba[5])
    ):
        return False  # b does not fit inside a's box
    back = _unit(pb - pa)
    if back is None:  # pragma: no cover
        return False
    normal_a: FloatArray | None = None
    if a.kind == "mesh" and tri_a >= 0:
        normal_a = _face_normal_world(a, _best_face(a, tri_a, pa, back))
    else:
        normal_a = _primitive_normal(a, pa, pb)
    return normal_a is not None and float(normal_a @ back) < 0.0


def _primitive_normal(b: CollisionObject, pb: FloatArray, pa: FloatArray) -> FloatArray | None:
    """Outward normal of a primitive ``b`` at its surface point ``pb`` (world).

    Spheres, capsules and cylinder sides use their core (centre, segment, axis), which is
    insensitive to GJK's ~1e-6 m error in the nearest points; otherwise the gap direction.
    """
    rot, t = b.pose[:3, :3], b.pose[:3, 3]
    local = rot.T @ (pb - t)
    gap = _unit(pa - pb)
    core = None
    if b.kind == "sphere":
        core = np.zeros(3)
    elif b.kind == "capsule":
        half = 0.5 * b.params["length"]
        core = np.array([0.0, 0.0, np.clip(local[2], -half, half)])
    elif b.kind == "cylinder":
        half, radius = 0.5 * b.params["length"], b.params["radius"]
        on_side = abs(abs(local[2]) - half) > 1e-5 and abs(np.hypot(*local[:2]) - radius) < 1e-5
        on_cap = abs(abs(local[2]) - half) < 1e-5 and np.hypot(*local[:2]) < radius - 1e-5
        if on_side:
            core = np.array([0.0, 0.0, local[2]])
        elif on_cap:
            return rot @ np.array([0.0, 0.0, np.sign(local[2])])
    if core is not None:
        n = _unit(local - core)
        if n is not None:
            return rot @ n
    return gap


def _primitive_penetration(
    a: CollisionObject, b: CollisionObject, d: float, pa: FloatArray, pb: FloatArray
) -> DistanceResult:
    req = fcl.CollisionRequest(num_max_contacts=16, enable_contact=True)
    res = fcl.CollisionResult()
    fcl.collide(a.fcl_object, b.fcl_object, req, res)
    if res.contacts:
        c = max(res.contacts, key=lambda c: c.penetration_depth)
        normal = -np.asarray(c.normal, float)  # fcl's normal points from a to b
        depth = max(float(c.penetration_depth), -d)
        return DistanceResult(-depth, pa, pb, normal / np.linalg.norm(normal), -1)
    gap = _unit(pa - pb)
    return DistanceResult(min(d, 0.0), pa, pb, gap if gap is not None else np.zeros(3), -1)


def _deepest_inside(points: FloatArray, body: CollisionObject) -> tuple[float, int, FloatArray]:
    """Deepest of world ``points`` inside ``body``: (depth [m], point index, outward normal).

    A convex body (every finger link, boxes, cans) uses its face planes: exact and fast. Other
    bodies measure the points inside their bounding box against every triangle
    (:func:`graspbench.methods._jit_mesh.deepest_inside`, about a millisecond). Depth <= 0
    means no point is inside.
    """
    rot, t = body.pose[:3, :3], body.pose[:3, 3]
    local = (points - t) @ rot
    if body.convex:
        signed = local @ body.face_normals.T - body._face_offsets  # (n, faces): > 0 outside
        worst = signed.max(axis=1)
        k = int(np.argmin(worst))
        return float(-worst[k]), k, rot @ body.face_normals[int(np.argmax(signed[k]))]
    lo, hi = body.vertices.min(axis=0), body.vertices.max(axis=0)
    near = np.flatnonzero(np.all((local >= lo) & (local <= hi), axis=1))
    if len(near) == 0:
        return 0.0, -1, np.zeros(3)
    from graspbench.methods._jit_mesh import deepest_inside

    # the largest signed distance (> 0 inside) of those points to the mesh, exact to rounding:
    # every triangle's nearest point, the sign by the winding number (compiled; trimesh's
    # signed_distance, used before, was measured up to 6e-6 m off and several times slower)
    sd, j, tri = deepest_inside(np.ascontiguousarray(local[near]), body.vertices, body.faces)
    if sd <= 0:
        return float(sd), -1, np.zeros(3)
    return float(sd), int(near[j]), rot @ body.face_normals[int(tri)]


def _mesh_penetration(a: CollisionObject, b: CollisionObject) -> DistanceResult:
    """Depth of the deepest vertex of one body inside the other (both meshes)."""
    best: tuple[float, Any, Any, Any, int] = (0.0, None, None, None, -1)  # depth, pa, pb, nb, tri
    va = a.vertices @ a.pose[:3, :3].T + a.pose[:3, 3]
    vb = b.vertices @ b.pose[:3, :3].T + b.pose[:3, 3]
    depth, k, nb = _deepest_inside(va, b)  # a's vertices inside b
    if depth > best[0]:
        tri = int(np.argmax(b.face_normals @ (b.pose[:3, :3].T @ nb)))
        best = (depth, va[k], va[k] + depth * nb, nb, tri)
    depth, k, na = _deepest_inside(vb, a)  # b's vertices inside a
    if depth > best[0]:
        tri = int(np.argmax(b.face_normals @ (b.pose[:3, :3].T @ -na)))
        best = (depth, vb[k] + depth * na, vb[k], -na, tri)
    depth, pa, pb, nb, tri = best
    if pa is None:  # touching within tolerance, no vertex inside: report contact at 0
        req = fcl.CollisionRequest(num_max_contacts=1, enable_contact=True)
        res = fcl.CollisionResult()
        fcl.collide(a.mesh_object(), b.mesh_object(), req, res)
        if res.contacts:
            c = res.contacts[0]
            tri = int(c.b2)
            nb = _face_normal_world(b, tri) if tri >= 0 else -np.asarray(c.normal, float)
            p = np.asarray(c.pos, float)
            return DistanceResult(-float(c.penetration_depth), p, p, nb, tri)
        return DistanceResult(0.0, np.zeros(3), np.zeros(3), np.zeros(3), -1)
    return DistanceResult(-depth, np.asarray(pa), np.asarray(pb), np.asarray(nb, float), tri)


_CREQ = fcl.CollisionRequest(num_max_contacts=1, enable_contact=False)


def _apart(ba: tuple[float, ...], bb: tuple[float, ...]) -> bool:
    """Whether two boxes of :meth:`CollisionObject.box` are apart along some axis."""
    return (
        ba[0] > bb[3] or ba[1] > bb[4] or ba[2] > bb[5]
        or bb[0] > ba[3] or bb[1] > ba[4] or bb[2] > ba[5]
    )  # fmt: skip


def boxes_apart(a: Sequence[CollisionObject], b: Sequence[CollisionObject]) -> NDArray[np.bool_]:
    """(len(a), len(b)): :func:`_apart` for every pair at once (the same comparisons, floats)."""
    ba = np.array([o.box() for o in a]).reshape(-1, 6)
    bb = np.array([o.box() for o in b]).reshape(-1, 6)
    return (
        (ba[:, None, 0] > bb[None, :, 3]) | (ba[:, None, 1] > bb[None, :, 4])
        | (ba[:, None, 2] > bb[None, :, 5]) | (bb[None, :, 0] > ba[:, None, 3])
        | (bb[None, :, 1] > ba[:, None, 4]) | (bb[None, :, 2] > ba[:, None, 5])
    )  # fmt: skip


def collide(a: CollisionObject, b: CollisionObject) -> bool:
    """True if ``a`` and ``b`` touch or overlap (fcl collision test, no distance).

    Objects whose world boxes (:meth:`CollisionObject.world_bounds`) are apart do not touch,
    and fcl is not asked. Two convex surfaces are tested as solids (GJK: a body inside the other
    touches it); other meshes as triangle surfaces (a body wholly inside reads apart).
    """
    if _apart(a.box(), b.box()):
        return False
    req = _CREQ
    if a.is_primitive and b.is_primitive:
        oa, ob = a.fcl_object, b.fcl_object
    elif CONVEX_GJK and a.convex and b.convex:  # GJK on the solids (a body inside touches)
        oa, ob = a.convex_object(), b.convex_object()
    else:
        oa, ob = a.mesh_object(), b.mesh_object()
    return bool(fcl.collide(oa, ob, req, fcl.CollisionResult()) > 0)


_SREQ = fcl.DistanceRequest()  # the distance only: no nearest points, no signed distance


def separation(a: CollisionObject, b: CollisionObject) -> float:
    """The distance [m] between the surfaces of ``a`` and ``b``, 0 where they touch.

    fcl's distance between the same two objects :func:`collide` tests (meshes, or two
    primitives), without the nearest points, normals or penetration depth of :func:`distance`.
    A motion of either body by less than it (less fcl's error, see :data:`SWEEP_SLACK`) cannot
    make :func:`collide` answer True. It is no containment test: a body wholly inside the other
    has a separation > 0 (and does not collide either).
    """
    if a.is_primitive and b.is_primitive:
        oa, ob = a.fcl_object, b.fcl_object
    elif CONVEX_GJK and a.convex and b.convex:  # the solids, as collide tests them
        return _gjk(a, b, _DREQ)[2]  # proven from below (GJK's own value may be too far)
    else:
        oa, ob = a.mesh_object(), b.mesh_object()
    return max(float(fcl.distance(oa, ob, _SREQ, fcl.DistanceResult())), 0.0)


# --- robot links ----------------------------------------------------------------------------
@dataclass
class LinkGeometry:
    """One collision geometry of a robot link at a configuration.

    Attributes
    ----------
    link : str
        Link (pinocchio body frame) name.
    name : str
        Geometry name in the pinocchio GeometryModel.
    mesh : trimesh.Trimesh
        Surface in the geometry's own frame.
    pose : ndarray, shape (4, 4)
        World pose of the geometry.
    obj : CollisionObject
        Ready for :func:`distance` (at ``pose``).
    """

    link: str
    name: str
    mesh: trimesh.Trimesh
    pose: FloatArray
    obj: CollisionObject


def _from_coal(gobj: Any) -> CollisionObject:
    """A CollisionObject (at identity) from a pinocchio geometry object."""
    geom = gobj.geometry
    cls = type(geom).__name__
    name = str(gobj.name)
    if cls.startswith("BVHModel") or cls == "Convex":
        path = str(gobj.meshPath)
        try:
            loaded: Any = trimesh.load(path, force="mesh")
        except Exception as error:
            raise ModelError(f"could not read collision mesh {path}: {error}") from error
        loaded.apply_scale(np.asarray(gobj.meshScale, float))
        return from_mesh(loaded, None, name)
    if cls == "Box":
        return box(list(2 * np.asarray(geom.halfSide, float)), None, name)
    if cls == "Sphere":
        return sphere(float(geom.radius), None, name)
    if cls == "Capsule":
        return capsule(float(geom.radius), 2 * float(geom.halfLength), None, name)
    if cls == "Cylinder":
        return cylinder(float(geom.radius), 2 * float(geom.halfLength), None, name)
    raise ModelError(f"geometry {name!r}: unsupported collision type {cls}")


_CACHE: dict[int, dict[str, Any]] = {}
_DEFAULT_PAIRS: dict[int, list[tuple[str, str]]] = {}


def _robot_cache(robot: Any) -> dict[str, Any]:
    """Geometry name -> (link, joint id, placement (4, 4), CollisionObject), per model.

    Robots loaded under the same name share these objects (their poses are set by every
    query), so results stay valid until the next query on that model.
    """
    key = id(robot.geometry)
    cache = _CACHE.get(key)
    if cache is None:
        cache = {}
        gm = robot.geometry
        for gobj in gm.geometryObjects:
            link = robot.model.frames[gobj.parentFrame].name
            cache[str(gobj.name)] = (
                link,
                int(gobj.parentJoint),
                np.array(gobj.placement.homogeneous),
                _from_coal(gobj),
            )
        _CACHE[key] = cache
    return cache


def link_geometries(robot: Any, q: Any, links: Iterable[str] | None = None) -> list[LinkGeometry]:
    """Collision geometries of ``robot`` at ``q`` (all links, or those in ``links``).

    In the order of the robot's geometry model, whatever the order of ``links``.
    """
    cache = _robot_cache(robot)
    key = id(robot.geometry)
    entries = _ENTRIES.get(key)
    if entries is None or entries[0] is not cache:
        entries = _ENTRIES[key] = (cache, [(n, *v) for n, v in cache.items()], {})
    table, chosen = entries[1], entries[2]
    wanted = None if links is None else tuple(links)
    rows = chosen.get(wanted)
    if rows is None:
        if wanted is None:
            rows = table
        else:
            known = {row[1] for row in table}
            missing = set(wanted) - known
            if missing:
                raise ModelError(
                    f"links without collision geometry on {robot.name!r}: {sorted(missing)}; "
                    f"links with geometry: {sorted(known)}"
                )
            rows = [row for row in table if row[1] in set(wanted)]
        if len(chosen) < 512:  # the link lists a program asks for are few
            chosen[wanted] = rows
    q = robot.check_q(q)
    qb = q.tobytes()
    memo = _POSES.get(key)
    if memo is None or memo[0] != qb:  # the poses of another configuration: start anew
        memo = _POSES[key] = (qb, {})
    poses = memo[1]
    todo = [row for row in rows if row[0] not in poses]
    if todo:
        _place(robot, q, todo, poses)
    out = []
    for name, link, _, _, obj in rows:
        pose, bounds, box = poses[name]
        if obj.pose is not pose:  # a product of rigid transforms, its box computed with it
            obj.set_pose(pose, check=False)
            obj._bounds, obj._box = bounds, box
        out.append(LinkGeometry(link, name, obj.mesh, pose, obj))
    return out


#: up to this many geometries are placed one by one (measured: a batch costs about as much as
#: three to four single placements with their boxes)
_FEW = 3


def _place(robot: Any, q: FloatArray, rows: list[tuple[Any, ...]], poses: dict[str, Any]) -> None:
    """World pose and box of each geometry of ``rows`` at ``q``, into ``poses`` (batched).

    One forward-kinematics pass, one product of the stacked joint and placement transforms,
    and every box at once (small numpy calls cost far more than their arithmetic).
    """
    data = robot.fk(q)
    if len(rows) <= _FEW:  # a batch costs more than it saves: boxes on demand
        for name, _, joint, placement, _ in rows:
            pose = data.oMi[joint].homogeneous @ placement
            pose.setflags(write=False)
            poses[name] = (pose, None, None)
        return
    joints: dict[int, Any] = {}
    for row in rows:
        if row[2] not in joints:
            joints[row[2]] = data.oMi[row[2]].homogeneous
    world = np.matmul(
        np.array([joints[row[2]] for row in rows]), np.array([row[3] for row in rows])
    )
    world.setflags(write=False)
    rot, t = world[:, :3, :3], world[:, :3, 3]
    # as world_bounds computes them, to the last bit
    centre = np.matmul(rot, np.array([row[4]._center for row in rows])[:, :, None])[..., 0] + t
    half = np.matmul(np.abs(rot), np.array([row[4]._half for row in rows])[:, :, None])[..., 0]
    bounds = np.stack([centre - half, centre + half], axis=1)  # (n, 2, 3)
    boxes = bounds.reshape(len(rows), 6).tolist()
    for k, row in enumerate(rows):
        poses[row[0]] = (world[k], bounds[k], tuple(boxes[k]))


#: id(geometry model) -> (its geometry cache, [(name, link, joint, placement, object)] in the
#: model's order, the rows chosen for each tuple of links asked for)
_ENTRIES: dict[int, tuple[dict[str, Any], list[tuple[Any, ...]], dict[Any, list[Any]]]] = {}


#: id(geometry model) -> (the bytes of the last q, geometry name -> (world pose, world_bounds,
#: box) at that q):
#: the planner asks for the same configuration's links several times (every palm pose is
#: screened with the hand in one posture; the clearance reads a grasp's links twice)
_POSES: dict[int, tuple[bytes, dict[str, Any]]] = {}


def touching(
    robot: Any, q: Any, obstacles: Sequence[CollisionObject], links: Iterable[str] | None = None
) -> tuple[str, str] | None:
    """The first link (of ``links``, default all with geometry) touching an obstacle at ``q``.

    Returns ``(link, obstacle name)`` or None (fcl's collision test, no distance).
    """
    if not obstacles:
        return None
    for g in link_geometries(robot, q, links):
        for o in obstacles:
            if collide(g.obj, o):
                return g.link, o.name
    return None


def _min_result(results: Iterable[DistanceResult]) -> DistanceResult | None:
    best = None
    for r in results:
        if best is None or r.distance < best.distance:
            best = r
    return best


def box_gap(bounds_a: FloatArray, bounds_b: FloatArray) -> float:
    """The distance [m] between two axis-aligned boxes (2, 3) (0 when they overlap).

    A lower bound of the distance between any two bodies inside them.
    """
    gap = np.maximum(0.0, np.maximum(bounds_a[0] - bounds_b[1], bounds_b[0] - bounds_a[1]))
    return math.sqrt(float(gap @ gap))


#: [m] the slack a swept-motion bound keeps from a measured distance before it concludes that
#: a motion changes no collision test: fcl's GJK places the nearest points of curved primitive
#: pairs to about 1e-5 m (module docstring); mesh pairs (every link against a mesh object) are
#: measured triangle against triangle, exact to rounding (about 1e-15 m)
SWEEP_SLACK = 1e-5

_REVOLUTE = ("JointModelRX", "JointModelRY", "JointModelRZ", "JointModelRevoluteUnaligned")
_SWEEP: dict[tuple[int, str], FloatArray] = {}


def sweep_radii(robot: Any, link: str) -> FloatArray:
    """How far [m] a point of ``link``'s geometry moves per radian of each coordinate, (nq,).

    Entry ``j``: an upper bound, over every configuration, of the distance from joint ``j``'s
    origin (on its axis) to a point of the link's collision geometry: the largest distance
    from the link's own joint origin to a corner of each geometry's box, plus the lengths of
    the joint-to-joint offsets down the chain from ``j`` (the triangle inequality; each offset
    is a fixed translation in its parent joint's frame). A point turned by ``dq`` about an axis
    at most ``r`` from it moves at most ``r |dq|``, so the link moves at most
    ``sum_j r_j |dq_j|`` (:func:`motion_bound`) between two configurations on any path where
    each coordinate moves monotonically. 0 for a coordinate that does not move the link;
    ``inf`` where a joint on the chain is not a revolute one (its offsets vary with q).
    """
    key = (id(robot.geometry), link)
    out = _SWEEP.get(key)
    if out is not None:
        return out
    model = robot.model
    out = np.zeros(model.nq)
    rows = [v for v in _robot_cache(robot).values() if v[0] == link]
    if not rows:
        raise ModelError(f"link {link!r} of {robot.name!r} has no collision geometry")
    for _, joint, placement, obj in rows:
        signs = np.array(list(itertools.product((-1.0, 1.0), repeat=3)))
        corners = (obj._center + signs * obj._half) @ placement[:3, :3].T + placement[:3, 3]
        reach = float(np.sqrt((corners**2).sum(axis=1)).max())
        j = joint
        while j > 0:
            jm = model.joints[j]
            idx = slice(jm.idx_q, jm.idx_q + jm.nq)
            if jm.shortname() not in _REVOLUTE:
                for k in [j, *_ancestors(model, j)]:
                    km = model.joints[k]
                    out[km.idx_q : km.idx_q + km.nq] = np.inf
                break
            out[idx] = np.maximum(out[idx], reach)
            reach += float(np.linalg.norm(model.jointPlacements[j].translation))
            j = int(model.parents[j])
    out.setflags(write=False)
    _SWEEP[key] = out
    return out


def _ancestors(model: Any, j: int) -> list[int]:
    out = []
    j = int(model.parents[j])
    while j > 0:
        out.append(j)
        j = int(model.parents[j])
    return out


def motion_bound(robot: Any, link: str, q_a: FloatArray, q_b: FloatArray) -> float:
    """An upper bound [m] of how far any point of ``link`` moves from ``q_a`` to ``q_b``.

    ``sum_j r_j |q_b[j] - q_a[j]|`` with :func:`sweep_radii`: the largest displacement of a
    link point along any path on which each joint moves monotonically from one value to the
    other (the closing scans' steps), driven joints of couplings included (they are
    coordinates of ``q`` like any other). 0 if no coordinate that moves the link changed.
    """
    dq = np.abs(np.asarray(q_b, float) - np.asarray(q_a, float))
    moved = np.flatnonzero(dq)
    if len(moved) == 0:
        return 0.0
    r = sweep_radii(robot, link)[moved]
    return float(r @ dq[moved]) if np.any(r) else 0.0


def nearest(
    pairs: Sequence[tuple[CollisionObject, CollisionObject]],
) -> tuple[int, DistanceResult | None]:
    """The pair of smallest signed distance and its :func:`distance` result (exact).

    A broad phase: the pairs are visited by increasing gap between their world boxes
    (:meth:`CollisionObject.world_bounds`); once that gap is no smaller than the best distance
    found, no later pair can be nearer, and none is measured. Returns ``(-1, None)`` for no
    pairs; of equally near pairs, the one with the smaller box gap (then the earlier) wins.
    """
    bounds: dict[int, FloatArray] = {}
    for a, b in pairs:
        for o in (a, b):
            if id(o) not in bounds:
                bounds[id(o)] = o.world_bounds()
    gaps = [box_gap(bounds[id(a)], bounds[id(b)]) for a, b in pairs]
    best_i, best = -1, None
    for i in sorted(range(len(pairs)), key=gaps.__getitem__):
        if best is not None and gaps[i] >= best.distance:
            break
        r = distance(*pairs[i])
        if best is None or r.distance < best.distance:
            best_i, best = i, r
    return best_i, best


def link_distances(
    robot: Any, q: Any, obstacle: CollisionObject | Sequence[CollisionObject], links=None
) -> dict[str, DistanceResult]:
    """Distance from each link to an obstacle (one object or several, e.g. an environment).

    Links default to every touching finger link and the palm; each result is the smallest over
    the link's geometries and over the obstacles. ``normal_b`` is the obstacle's outward normal.
    """
    obstacles = [obstacle] if isinstance(obstacle, CollisionObject) else list(obstacle)
    if not obstacles:
        raise ModelError("link_distances needs at least one obstacle")
    if links is None:
        links = [robot.palm_link] + [lk for v in robot.links.values() for lk in v]
    out: dict[str, DistanceResult] = {}
    for g in link_geometries(robot, q, links):
        best = nearest([(g.obj, o) for o in obstacles])[1]
        if best is not None and (g.link not in out or best.distance < out[g.link].distance):
            out[g.link] = best
    return out


def link_object_distance(robot: Any, q: Any, link: str, obj: CollisionObject) -> DistanceResult:
    """Distance from one link to one object (``normal_b`` = the object's outward normal)."""
    return link_distances(robot, q, obj, [link])[link]


def environment_distances(
    robot: Any, q: Any, env: Sequence[CollisionObject], links=None
) -> dict[str, DistanceResult]:
    """Distance from each link (default: all links with geometry) to the nearest env part."""
    if links is None:
        links = sorted({v[0] for v in _robot_cache(robot).values()})
    return link_distances(robot, q, env, links)


def _adjacent(robot: Any, link_a: str, link_b: str) -> bool:
    """Same joint, or one link is the nearest link-with-geometry above the other."""
    m = robot.model
    with_geometry = {v[1] for v in _robot_cache(robot).values()}
    ja = m.frames[robot.frame_id(link_a)].parentJoint
    jb = m.frames[robot.frame_id(link_b)].parentJoint

    def geometric_parent(j: int) -> int:
        j = m.parents[j]
        while j > 0 and j not in with_geometry:
            j = m.parents[j]
        return int(j)

    return bool(ja == jb or geometric_parent(ja) == jb or geometric_parent(jb) == ja)


def self_collision_pairs(
    robot: Any, links: Iterable[str] | None = None, drop_touching_at_q0: bool = True
) -> list[tuple[str, str]]:
    """Pairs of links to test for self-collision.

    All pairs among ``links`` (default: the hand's links, palm included) except links on the
    same joint, adjacent links, and (``drop_touching_at_q0``) pairs already touching at the
    reference configuration ``robot.q0`` (overlapping model geometry, as an SRDF would
    disable them).
    """
    cache = _robot_cache(robot)
    if links is None:
        hand = {robot.palm_link} | {lk for v in robot.links.values() for lk in v}
        links = sorted({v[0] for v in cache.values() if v[0] in hand})
    names = list(links)
    pairs = [(a, b) for a, b in itertools.combinations(names, 2) if not _adjacent(robot, a, b)]
    if drop_touching_at_q0:
        at_q0 = self_distances(robot, robot.q0, pairs)
        pairs = [p for p in pairs if p in at_q0 and at_q0[p].distance > 0.0]
    return pairs


def _default_pairs(robot: Any) -> list[tuple[str, str]]:
    key = id(robot.geometry)
    if key not in _DEFAULT_PAIRS:
        _DEFAULT_PAIRS[key] = self_collision_pairs(robot)
    return _DEFAULT_PAIRS[key]


def self_distances(
    robot: Any, q: Any, pairs: Sequence[tuple[str, str]] | None = None
) -> dict[tuple[str, str], DistanceResult]:
    """Distance of every pair in ``pairs`` (default :func:`self_collision_pairs`) at ``q``."""
    if pairs is None:
        pairs = _default_pairs(robot)
    needed = {lk for p in pairs for lk in p}
    geoms: dict[str, list[LinkGeometry]] = {}
    for g in link_geometries(robot, q, needed):
        geoms.setdefault(g.link, []).append(g)
    out: dict[tuple[str, str], DistanceResult] = {}
    for la, lb in pairs:
        best = _min_result(distance(ga.obj, gb.obj) for ga in geoms[la] for gb in geoms[lb])
        if best is not None:
            out[(la, lb)] = best
    return out


def min_self_distance(robot: Any, q: Any, pairs=None) -> tuple[float, tuple[str, str] | None]:
    """The smallest self distance [m] at ``q`` and the pair of links that has it.

    ``pairs`` as for :func:`self_distances`; only the pairs that may be the nearest are
    measured (:func:`nearest`), so this is much cheaper than the minimum of all distances.
    """
    if pairs is None:
        pairs = _default_pairs(robot)
    needed = {lk for p in pairs for lk in p}
    geoms: dict[str, list[Any]] = {}
    for g in link_geometries(robot, q, needed):
        geoms.setdefault(g.link, []).append(g.obj)
    objects, labels = [], []
    for la, lb in pairs:
        for ga in geoms[la]:
            for gb in geoms[lb]:
                objects.append((ga, gb))
                labels.append((la, lb))
    i, best = nearest(objects)
    if best is None:
        return float("inf"), None
    return best.distance, labels[i]
