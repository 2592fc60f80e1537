"""Objects to grasp: built-in shapes and user meshes, each in its frame at the centre of mass.

Every :class:`GraspObject` holds a watertight ``trimesh.Trimesh`` in the object frame, whose
origin is the centre of mass (uniform density) and whose ``z`` axis is the object's up axis (the
built-in shapes stand on their ``-z`` end). Masses are of the full object [kg].
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import trimesh
from numpy.typing import NDArray

from graspbench.exceptions import ModelError

MESH_SUFFIXES = (".obj", ".stl", ".ply", ".off")


@dataclass
class GraspObject:
    """An object to grasp.

    Attributes
    ----------
    name : str
    mesh : trimesh.Trimesh
        Surface in the object frame [m], origin at the centre of mass, watertight.
    mass : float
        [kg].
    kind : str
        ``"cylinder"``, ``"revolved"``, ``"box"``, ``"capsule"``, ``"mug"`` or ``"mesh"``
        (user file).
    dims : dict[str, float]
        The parameters it was built from [m] (radius, height, extents, ...).
    source : str
        ``"builtin"`` or the file it was read from.
    scale : float
        Factor applied to the file's units to get metres (1.0 for built-in shapes).
    """

    name: str
    mesh: trimesh.Trimesh
    mass: float
    kind: str
    dims: dict[str, float] = field(default_factory=dict)
    source: str = "builtin"
    scale: float = 1.0

    @property
    def extents(self) -> NDArray[np.float64]:
        """Axis-aligned size of the mesh in the object frame, shape (3,) [m]."""
        return np.asarray(self.mesh.extents, dtype=float)

    @property
    def bottom_offset(self) -> float:
        """Height of the centre of mass above the object's lowest point [m]."""
        return float(-self.mesh.bounds[0, 2])

    def pose_on(self, surface_height: float, xy: tuple[float, float] = (0.0, 0.0), yaw=0.0):
        """World pose (4, 4) of the object standing upright on a surface at ``surface_height``.

        Parameters
        ----------
        surface_height : float
            Height [m] of the supporting surface (e.g. ``table(...).surface_height``).
        xy : (2,) position [m] of the centre of mass on the surface.
        yaw : rotation [rad] about the vertical.
        """
        pose = trimesh.transformations.rotation_matrix(float(yaw), [0.0, 0.0, 1.0])
        pose[:3, 3] = [xy[0], xy[1], surface_height + self.bottom_offset]
        return pose

    def surface_points(self, count: int, seed: int = 0) -> tuple[NDArray, NDArray]:
        """``count`` points sampled uniformly on the surface and their OUTWARD face normals.

        Returns
        -------
        points : ndarray, shape (count, 3) [m]
        normals : ndarray, shape (count, 3), unit, pointing out of the object
        """
        points, faces = trimesh.sample.sample_surface(self.mesh, count, seed=seed)
        return np.asarray(points), np.asarray(self.mesh.face_normals[faces])


def _finish(name: str, mesh: trimesh.Trimesh, mass: float, kind: str, dims: dict) -> GraspObject:
    mesh = mesh.copy()
    mesh.merge_vertices()
    mesh.fix_normals()
    if not mesh.is_watertight or mesh.volume <= 0:  # pragma: no cover - a bug in a builder
        raise ModelError(f"built-in object {name!r} is not a closed solid")
    mesh.apply_translation(-mesh.center_mass)
    return GraspObject(name=name, mesh=mesh, mass=float(mass), kind=kind, dims=dims)


def _check_positive(name: str, **values: float) -> None:
    for key, value in values.items():
        if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            raise ModelError(f"{name}: {key} must be a positive number [SI], got {value!r}")


def cylinder(name: str = "cylinder", radius=0.03, height=0.1, mass=0.2) -> GraspObject:
    """A solid cylinder about z (radius, height [m], mass [kg])."""
    _check_positive(name, radius=radius, height=height, mass=mass)
    mesh = trimesh.creation.cylinder(radius=radius, height=height, sections=48)
    return _finish(name, mesh, mass, "cylinder", {"radius": radius, "height": height})


def revolved(name: str, profile: list[tuple[float, float]], mass: float) -> GraspObject:
    """A solid of revolution about z from a profile of ``(radius, z)`` points [m], bottom first.

    The profile is closed on the axis at both ends (a watertight solid).
    """
    pts = np.asarray(profile, dtype=float)
    if pts.ndim != 2 or pts.shape[1] != 2 or len(pts) < 2 or np.any(pts[:, 0] <= 0):
        raise ModelError(f"{name}: profile must be (n >= 2, 2) (radius > 0, z) points")
    _check_positive(name, mass=mass)
    line = np.vstack([[0.0, pts[0, 1]], pts, [0.0, pts[-1, 1]]])
    mesh = trimesh.creation.revolve(line, sections=48)
    dims = {"radius_max": float(pts[:, 0].max()), "height": float(np.ptp(pts[:, 1]))}
    return _finish(name, mesh, mass, "revolved", dims)


def box(name: str = "box", extents=(0.06, 0.10, 0.16), mass=0.3) -> GraspObject:
    """A solid box of ``extents`` (x, y, z) [m]."""
    ex = tuple(float(e) for e in extents)
    _check_positive(name, x=ex[0], y=ex[1], z=ex[2], mass=mass)
    mesh = trimesh.creation.box(extents=ex)
    return _finish(name, mesh, mass, "box", {"x": ex[0], "y": ex[1], "z": ex[2]})


def capsule(name: str = "capsule", radius=0.025, length=0.08, mass=0.2) -> GraspObject:
    """A solid capsule about z: a cylinder of ``length`` [m] capped by two half spheres.

    The caps have the cylinder's ``radius`` [m]; the total height is ``length + 2 radius``.
    """
    _check_positive(name, radius=radius, length=length, mass=mass)
    mesh = trimesh.creation.capsule(height=length, radius=radius, count=[24, 24])
    dims = {"radius": radius, "length": length, "height": length + 2 * radius}
    return _finish(name, mesh, mass, "capsule", dims)


def _tube(path: NDArray, radius: float, sides: int = 8) -> trimesh.Trimesh:
    """A closed tube of ``radius`` along a polyline ``path`` (n, 3) lying in the x-z plane."""
    n = len(path)
    tangents = np.gradient(path, axis=0)
    tangents /= np.linalg.norm(tangents, axis=1, keepdims=True)
    side = np.array([0.0, 1.0, 0.0])  # normal of the x-z plane
    ang = 2 * np.pi * np.arange(sides) / sides
    rings = []
    for k in range(n):
        u = np.cross(side, tangents[k])
        rings.append(path[k] + radius * (np.outer(np.cos(ang), u) + np.outer(np.sin(ang), side)))
    verts = np.vstack([*rings, path[0], path[-1]])
    faces = []
    for k in range(n - 1):
        for j in range(sides):
            a, b = k * sides + j, k * sides + (j + 1) % sides
            faces += [[a, b + sides, b], [a, a + sides, b + sides]]
    c0, c1 = n * sides, n * sides + 1
    for j in range(sides):
        faces.append([c0, j, (j + 1) % sides])
        last = (n - 1) * sides
        faces.append([c1, last + (j + 1) % sides, last + j])
    mesh = trimesh.Trimesh(verts, np.array(faces), process=True)
    mesh.fix_normals()
    return mesh


def mug(name: str = "mug", radius=0.04, height=0.095, wall=0.005, mass=0.35) -> GraspObject:
    """A mug: a revolved cup (open top, walls ``wall`` thick) with a handle on its +x side.

    The handle is a separate closed tube whose ends go into the wall, so the mesh is two
    overlapping closed shells (watertight; the volume counts the small overlap twice).
    """
    _check_positive(name, radius=radius, height=height, wall=wall, mass=mass)
    r_in, h = radius - wall, height
    profile = np.array(
        [[0, 0], [radius, 0], [radius, h], [r_in, h], [r_in, wall], [0, wall]], dtype=float
    )
    cup = trimesh.creation.revolve(profile, sections=48)
    # handle: a tube along a half circle in the x-z plane, centred on the wall
    r_h, tube = 0.32 * h, 0.006
    th = np.linspace(-np.pi / 2, np.pi / 2, 17)
    x0 = radius - 0.5 * wall
    path = np.c_[x0 + r_h * np.cos(th), np.zeros_like(th), h / 2 + r_h * np.sin(th)]
    handle = _tube(path, tube)
    mesh: Any = trimesh.util.concatenate([cup, handle])
    if not mesh.is_watertight:  # pragma: no cover
        raise ModelError(f"built-in object {name!r} is not closed")
    vol = float(cup.volume + handle.volume)
    if vol <= 0:  # pragma: no cover
        raise ModelError(f"built-in object {name!r} has no volume")
    mesh.apply_translation(-mesh.center_mass)
    return GraspObject(
        name=name,
        mesh=mesh,
        mass=float(mass),
        kind="mug",
        dims={"radius": radius, "height": height, "wall": wall, "handle_radius": r_h},
    )


def _pet_bottle(mass: float = 0.53) -> GraspObject:
    # 500 ml PET bottle: body r 34 mm, shoulder, neck r 13 mm; 21 cm tall
    prof = [(0.030, 0.0), (0.034, 0.004), (0.034, 0.150), (0.028, 0.165), (0.018, 0.178),
            (0.013, 0.185), (0.013, 0.210)]  # fmt: skip
    return revolved("pet_bottle", prof, mass)


def _vase(mass: float = 0.6) -> GraspObject:
    # three regions: a wide belly (r 55 mm), a narrow waist (r 30 mm), a flared top (r 45 mm)
    prof = [(0.040, 0.0), (0.055, 0.030), (0.055, 0.080), (0.030, 0.120), (0.030, 0.160),
            (0.045, 0.200), (0.045, 0.230)]  # fmt: skip
    obj = revolved("vase", prof, mass)
    obj.dims.update({"belly_radius": 0.055, "waist_radius": 0.030, "top_radius": 0.045})
    return obj


BUILTINS: dict[str, Callable[..., GraspObject]] = {
    # 200 ml can: 53 mm diameter, 94 mm tall; 350 ml: 66 mm, 122 mm (full masses)
    "can_200ml": lambda **kw: cylinder(
        "can_200ml", **{"radius": 0.0265, "height": 0.094, "mass": 0.22, **kw}
    ),
    "can_350ml": lambda **kw: cylinder(
        "can_350ml", **{"radius": 0.033, "height": 0.122, "mass": 0.37, **kw}
    ),
    "pet_bottle": lambda **kw: _pet_bottle(**kw),
    "vase": lambda **kw: _vase(**kw),
    "box": lambda **kw: box("box", **kw),
    "mug": lambda **kw: mug("mug", **kw),
    # a 200 ml drink carton (40 x 63 x 105 mm), a 6.5 cm cube, a marker-thin rod, a capsule
    "juice_box": lambda **kw: box(
        "juice_box", **{"extents": (0.04, 0.063, 0.105), "mass": 0.22, **kw}
    ),
    "cube": lambda **kw: box("cube", **{"extents": (0.065, 0.065, 0.065), "mass": 0.2, **kw}),
    "thin_cylinder": lambda **kw: cylinder(
        "thin_cylinder", **{"radius": 0.012, "height": 0.18, "mass": 0.08, **kw}
    ),
    "capsule": lambda **kw: capsule("capsule", **kw),
}


def available() -> list[str]:
    """Names of the built-in objects accepted by :func:`load`."""
    return list(BUILTINS)


def _guess_scale(extent: float) -> tuple[float, str]:
    """Factor to metres from the largest extent of a mesh in unknown units."""
    if extent > 30.0:
        return 1e-3, "mm"
    if extent > 1.5:
        return 1e-2, "cm"
    return 1.0, "m"


_UNITS = {"m": 1.0, "cm": 1e-2, "mm": 1e-3}


def load_mesh(
    path: str | Path,
    *,
    mass: float | None = None,
    density: float = 500.0,
    units: str = "auto",
    name: str | None = None,
    require_watertight: bool = True,
) -> GraspObject:
    """Read a user mesh (OBJ, STL, PLY, OFF) as a :class:`GraspObject`.

    Parameters
    ----------
    path : file to read.
    mass : [kg]; default ``density * volume``.
    density : [kg/m^3], used when ``mass`` is None.
    units : ``"m"``, ``"cm"``, ``"mm"`` or ``"auto"``: guess from the largest extent
        (> 30 -> mm, > 1.5 -> cm, else m; a guess other than metres warns).
    name : default the file's stem.
    require_watertight : reject open meshes (their volume and centre of mass are undefined).

    Raises
    ------
    ModelError
        Missing, unreadable or empty file, unknown suffix, open mesh, bad units or mass.
    """
    p = Path(path)
    if p.suffix.lower() not in MESH_SUFFIXES:
        raise ModelError(f"{p}: unsupported mesh type {p.suffix!r}; use one of {MESH_SUFFIXES}")
    if not p.is_file():
        raise ModelError(f"{p}: no such mesh file")
    if units not in (*_UNITS, "auto"):
        raise ModelError(f"units must be one of {[*_UNITS, 'auto']}, got {units!r}")
    try:
        loaded: Any = trimesh.load(str(p), force="mesh", process=True)
    except Exception as error:  # trimesh raises many types for corrupt files
        raise ModelError(f"{p}: could not read the mesh ({type(error).__name__}: {error})") from (
            error
        )
    if not isinstance(loaded, trimesh.Trimesh) or len(loaded.faces) == 0:
        raise ModelError(f"{p}: the file holds no triangles (empty or not a mesh)")
    mesh = loaded
    if not np.all(np.isfinite(mesh.vertices)):
        raise ModelError(f"{p}: vertices contain NaN or inf")
    mesh.merge_vertices()
    if require_watertight and not mesh.is_watertight:
        raise ModelError(
            f"{p}: the mesh is not watertight (open edges), so its volume and centre of mass "
            "are undefined; repair it (e.g. trimesh.repair.fill_holes) or pass "
            "require_watertight=False with mass="
        )
    extent = float(mesh.extents.max())
    if extent <= 0:
        raise ModelError(f"{p}: the mesh is degenerate (zero extent)")
    if units == "auto":
        scale, unit = _guess_scale(extent)
        if unit != "m":
            warnings.warn(
                f"{p}: largest extent {extent:g} looks like {unit}; scaled by {scale:g} to metres "
                "(pass units=... to silence)",
                stacklevel=2,
            )
    else:
        scale = _UNITS[units]
    mesh.apply_scale(scale)
    trimesh.repair.fix_normals(mesh)
    if mesh.is_watertight:
        if mesh.volume < 0:
            mesh.invert()
        com = mesh.center_mass
        volume = float(mesh.volume)
    else:
        com, volume = mesh.centroid, 0.0
    if mass is None:
        if volume <= 0:
            raise ModelError(f"{p}: the mesh encloses no volume; pass mass= explicitly")
        mass = density * volume
    _check_positive(str(p), mass=mass)
    mesh.apply_translation(-np.asarray(com))
    return GraspObject(
        name=name or p.stem,
        mesh=mesh,
        mass=float(mass),
        kind="mesh",
        dims={"extent": float(mesh.extents.max())},
        source=str(p),
        scale=scale,
    )


def load(name_or_path: str | Path, **kwargs: Any) -> GraspObject:
    """A built-in object by name (see :func:`available`) or a mesh file by path.

    Keyword arguments go to the builder (e.g. ``mass=``, ``radius=``) or to :func:`load_mesh`.
    An unknown name raises :class:`ModelError` listing the built-in names and mesh suffixes.
    """
    key = str(name_or_path)
    if key in BUILTINS:
        try:
            return BUILTINS[key](**kwargs)
        except TypeError as error:
            raise ModelError(f"object {key!r}: bad option ({error})") from error
    if isinstance(name_or_path, Path) or Path(key).suffix.lower() in MESH_SUFFIXES:
        return load_mesh(name_or_path, **kwargs)
    raise ModelError(
        f"unknown object {key!r}; built-in objects: {available()}, or a mesh file path "
        f"ending in one of {MESH_SUFFIXES}"
    )
