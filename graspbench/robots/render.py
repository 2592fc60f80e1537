"""Pictures of a robot, objects, contacts and friction cones: a PNG (matplotlib) or a GLB.

Scene items (``objects``) may be any of:

- a :class:`graspbench.objects.GraspObject` (drawn at the identity pose),
- a ``(GraspObject or trimesh.Trimesh, pose (4, 4))`` pair,
- a :class:`graspbench.robots.collision.CollisionObject` (at its pose),
- a :class:`graspbench.objects.Environment`, or a ``trimesh.Trimesh`` in the world frame.

Contacts: a :class:`graspbench.ContactSet` (positions and inward normals in the object frame)
placed with ``contact_pose`` (4, 4), or ``(positions (m, 3), normals (m, 3))`` in the world frame
with ``friction``. Each friction cone is drawn with its apex at the contact, opening along the
inward normal (the directions a finger may push in), half-angle ``atan(mu)``.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import trimesh
from numpy.typing import NDArray

from graspbench.exceptions import ModelError

FloatArray = NDArray[np.float64]

#: named viewpoints: (elevation, azimuth) [deg] of matplotlib's camera
VIEWS = {
    "front": (10.0, 180.0),
    "side": (10.0, 90.0),
    "top": (89.0, 180.0),
    "iso": (25.0, 135.0),
}

_ROBOT_RGBA = (0.55, 0.6, 0.7, 0.55)
_OBJECT_RGBA = (0.9, 0.55, 0.2, 0.6)
_ENV_RGBA = (0.6, 0.5, 0.4, 0.25)
_CONTACT_RGBA = (0.85, 0.1, 0.1, 1.0)


def _scene_meshes(objects: Iterable[Any] | None) -> list[tuple[trimesh.Trimesh, tuple]]:
    from graspbench.objects import Environment, GraspObject
    from graspbench.robots.collision import CollisionObject

    out: list[tuple[trimesh.Trimesh, tuple]] = []
    for item in objects or []:
        if isinstance(item, GraspObject):
            out.append((item.mesh.copy(), _OBJECT_RGBA))
        elif isinstance(item, Environment):
            out.append((item.mesh, _ENV_RGBA))
        elif isinstance(item, CollisionObject):
            out.append((item.world_mesh(), _OBJECT_RGBA))
        elif isinstance(item, trimesh.Trimesh):
            out.append((item.copy(), _OBJECT_RGBA))
        elif isinstance(item, tuple) and len(item) == 2:
            shape, pose = item
            mesh = shape.mesh if isinstance(shape, GraspObject) else shape
            if not isinstance(mesh, trimesh.Trimesh):
                raise ModelError(f"scene item ({type(shape).__name__}, pose): not a mesh")
            placed = mesh.copy()
            placed.apply_transform(np.asarray(pose, dtype=float))
            out.append((placed, _OBJECT_RGBA))
        else:
            raise ModelError(
                f"cannot draw a {type(item).__name__}; pass GraspObject, (mesh, pose), "
                "CollisionObject, Environment or trimesh.Trimesh"
            )
    return out


def _contacts_world(
    contacts: Any, contact_pose: Any, friction: float | Sequence[float]
) -> tuple[FloatArray, FloatArray, FloatArray]:
    if contacts is None:
        z = np.zeros((0, 3))
        return z, z, np.zeros(0)
    if hasattr(contacts, "positions") and hasattr(contacts, "normals"):
        pose = np.eye(4) if contact_pose is None else np.asarray(contact_pose, dtype=float)
        p = np.asarray(contacts.positions) @ pose[:3, :3].T + pose[:3, 3]
        n = np.asarray(contacts.normals) @ pose[:3, :3].T
        mu = np.asarray(contacts.friction, dtype=float).reshape(-1)
        return p, n, np.broadcast_to(mu, (len(p),)).copy()
    try:
        positions, normals = contacts
    except (TypeError, ValueError):
        raise ModelError("contacts must be a ContactSet or a (positions, normals) pair") from None
    p, n = np.asarray(positions, dtype=float), np.asarray(normals, dtype=float)
    if p.ndim != 2 or p.shape[1] != 3 or n.shape != p.shape:
        raise ModelError(f"contact positions/normals must be (m, 3), got {p.shape}, {n.shape}")
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    mu = np.broadcast_to(np.asarray(friction, dtype=float), (len(p),)).copy()
    return p, n, mu


def _cone_rays(p: FloatArray, n: FloatArray, mu: float, length: float, k: int = 12) -> FloatArray:
    """End points (k, 3) of the cone's boundary rays from apex ``p`` along ``n``."""
    from graspbench.contacts import tangent_basis

    t1, t2 = tangent_basis(n[None, :])
    th = 2 * np.pi * np.arange(k) / k
    dirs = n[None, :] + mu * (np.cos(th)[:, None] * t1 + np.sin(th)[:, None] * t2)
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    return p + length * dirs


def _clip(mesh: trimesh.Trimesh, center: FloatArray, half: float) -> trimesh.Trimesh | None:
    """The triangles of ``mesh`` inside the cube ``|x - center| <= half`` (None if none).

    Large triangles crossing the cube are first split to a tenth of its half size, so a table
    top seen close up keeps its part in view.
    """
    lo, hi = mesh.bounds
    if np.any(lo > center + half) or np.any(hi < center - half):
        return None
    if np.all(lo >= center - half) and np.all(hi <= center + half):
        return mesh
    verts, faces = np.asarray(mesh.vertices), np.asarray(mesh.faces)
    edge = half / 10
    if float(mesh.edges_unique_length.max()) > edge:
        verts, faces = trimesh.remesh.subdivide_to_size(verts, faces, max_edge=edge, max_iter=12)
    tris = verts[faces]
    keep = np.all(np.abs(tris - center) <= half * 1.0001, axis=(1, 2))
    if not keep.any():
        return None
    return trimesh.Trimesh(verts, faces[keep], process=False)


def _robot_meshes(robot: Any, q: Any, links: Iterable[str] | None) -> list[trimesh.Trimesh]:
    return [g.obj.world_mesh() for g in robot.collision_geometries(q, links)]


def render_png(
    robot: Any,
    q: Any,
    objects: Iterable[Any] | None = None,
    contacts: Any = None,
    path: str | Path = "scene.png",
    view: str | tuple[float, float] = "iso",
    *,
    contact_pose: Any = None,
    friction: float | Sequence[float] = 0.5,
    cone_length: float = 0.03,
    links: Iterable[str] | None = None,
    focus: str = "hand",
    title: str | None = None,
    size: tuple[float, float] = (6.0, 6.0),
    dpi: int = 120,
) -> Path:
    """Draw the robot's link geometry, objects, contacts and friction cones to a PNG.

    Parameters
    ----------
    robot, q : the robot (``None`` for objects only) and its configuration (nq,).
    objects : scene items (see module docstring).
    contacts : ContactSet (with ``contact_pose``) or world ``(positions, normals)``.
    path : output file.
    view : a name in :data:`VIEWS` or ``(elevation, azimuth)`` [deg].
    friction : mu for world-frame contacts (a ContactSet carries its own).
    cone_length : length [m] of the drawn cones.
    links : robot links to draw (default all).
    focus : ``"hand"`` (frame the hand, objects and contacts) or ``"all"`` (the whole scene).

    Returns
    -------
    Path of the written PNG.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    if isinstance(view, str):
        if view not in VIEWS:
            raise ModelError(f"unknown view {view!r}; views: {list(VIEWS)} or (elev, azim)")
        elev, azim = VIEWS[view]
    else:
        elev, azim = (float(v) for v in view)
    meshes: list[tuple[trimesh.Trimesh, tuple]] = []
    hand_points: list[FloatArray] = []
    if robot is not None:
        hand = {robot.palm_link} | {lk for v in robot.links.values() for lk in v}
        for g in robot.collision_geometries(q, links):
            wm = g.obj.world_mesh()
            meshes.append((wm, _ROBOT_RGBA))
            if g.link in hand:
                hand_points.append(np.asarray(wm.vertices))
    scene = _scene_meshes(objects)
    meshes += scene
    p, n, mu = _contacts_world(contacts, contact_pose, friction)

    # framing
    if focus == "hand" and (hand_points or scene or len(p)):
        pts = hand_points + [m.vertices for m, c in scene if c is _OBJECT_RGBA] + [p]
    else:
        pts = [m.vertices for m, _ in meshes] + [p]
    allp = np.vstack([x for x in pts if len(x)]) if any(len(x) for x in pts) else np.zeros((1, 3))
    lo, hi = allp.min(axis=0), allp.max(axis=0)
    center, half = (lo + hi) / 2, max(float((hi - lo).max()) / 2, 0.02) * 1.1
    fig = plt.figure(figsize=size)
    ax: Any = fig.add_subplot(projection="3d")
    for whole, rgba in meshes:
        mesh = _clip(whole, center, half)  # matplotlib's 3-D axes do not clip
        if mesh is None:
            continue
        tris = mesh.vertices[mesh.faces]
        normals = mesh.face_normals
        shade = 0.55 + 0.45 * np.abs(normals @ np.array([0.3, -0.5, 0.8]))
        colors = np.clip(np.outer(np.clip(shade, 0, 1), rgba[:3]), 0, 1)
        coll = Poly3DCollection(tris, facecolors=np.c_[colors, np.full(len(tris), rgba[3])],
                                edgecolors="none")  # fmt: skip
        ax.add_collection3d(coll)
    for i in range(len(p)):
        ends = _cone_rays(p[i], n[i], float(mu[i]), cone_length)
        for e in ends:
            ax.plot(*np.c_[p[i], e], color=(0.1, 0.5, 0.1), lw=0.8)
        ax.plot(*np.vstack([ends, ends[:1]]).T, color=(0.1, 0.5, 0.1), lw=0.8)
        ax.plot(*np.c_[p[i], p[i] + 1.3 * cone_length * n[i]], color=_CONTACT_RGBA, lw=1.5)
    if len(p):
        ax.scatter(*p.T, color=_CONTACT_RGBA, s=18, depthshade=False)
    ax.set_xlim(center[0] - half, center[0] + half)
    ax.set_ylim(center[1] - half, center[1] + half)
    ax.set_zlim(center[2] - half, center[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.view_init(elev=elev, azim=azim)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_zlabel("z [m]")
    if title:
        ax.set_title(title)
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=dpi, bbox_inches="tight")
    plt.close(fig)
    return out


def _paint(mesh: trimesh.Trimesh, rgba: Sequence[float]) -> trimesh.Trimesh:
    """Give ``mesh`` one face colour (rgba in [0, 1])."""
    colors = np.tile((np.asarray(rgba) * 255).astype(np.uint8), (len(mesh.faces), 1))
    mesh.visual = trimesh.visual.ColorVisuals(mesh, face_colors=colors)
    return mesh


def export_glb(
    robot: Any,
    q: Any,
    objects: Iterable[Any] | None = None,
    contacts: Any = None,
    path: str | Path = "scene.glb",
    *,
    contact_pose: Any = None,
    friction: float | Sequence[float] = 0.5,
    cone_length: float = 0.03,
    links: Iterable[str] | None = None,
) -> Path:
    """Write the same scene as :func:`render_png` as a binary glTF (trimesh scene).

    Contacts become small red spheres; friction cones become translucent green cone meshes
    (apex at the contact, opening along the inward normal).
    """
    scene = trimesh.Scene()
    if robot is not None:
        for g in robot.collision_geometries(q, links):
            scene.add_geometry(_paint(g.obj.world_mesh(), _ROBOT_RGBA), node_name=f"robot/{g.name}")
    for k, (m, rgba) in enumerate(_scene_meshes(objects)):
        scene.add_geometry(_paint(m, rgba), node_name=f"object/{k}")
    p, n, mu = _contacts_world(contacts, contact_pose, friction)
    for i in range(len(p)):
        dot = trimesh.creation.icosphere(subdivisions=1, radius=0.003)
        dot.apply_translation(p[i])
        scene.add_geometry(_paint(dot, _CONTACT_RGBA), node_name=f"contact/{i}")
        radius = cone_length * float(mu[i])
        cone = trimesh.creation.cone(radius=max(radius, 1e-4), height=cone_length, sections=16)
        # trimesh's cone: base at z = 0, apex at +z; flip so the apex sits at the contact
        flip = trimesh.transformations.rotation_matrix(np.pi, [1.0, 0.0, 0.0])
        flip[:3, 3] = [0.0, 0.0, cone_length]
        align = trimesh.geometry.align_vectors([0.0, 0.0, 1.0], n[i])
        place = np.eye(4)
        place[:3, 3] = p[i]
        cone.apply_transform(place @ align @ flip)
        scene.add_geometry(_paint(cone, (0.12, 0.55, 0.12, 0.45)), node_name=f"cone/{i}")
    out = Path(path)
    out.parent.mkdir(parents=True, exist_ok=True)
    scene.export(str(out), file_type="glb")
    return out
