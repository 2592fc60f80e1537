"""Rim boxes: the quarters of an object with a hole through it (a flat ring), one box each.

A flat ring wider than the hand's opening cannot be held across its diameter: from above, the
fingertips of the widest style open to about 0.115 m between their tip centres (GRCmax), and
a fingertip ball of radius rho on the outer wall of a ring of outer diameter D needs D + 2 rho
(0.125-0.135 m for the 0.105-0.115 m rings). Its tube can be held across its width instead:
a finger through the hole on the inner wall and the others on the outer wall, squeezing along
the radius, where the two walls' normals are opposed. The whole object's OCP offers no such
approach: its GRC centre is the hole's centre.

So an object whose OCP has a hole through its centre along the box's shortest axis (the line
through the box centre along that axis meets no surface: :func:`has_hole`) is also split into
four quarters about that axis (:func:`rim_boxes`): quarter ``d`` holds the surface where
``(x - c) . d >= |(x - c) . e|`` (``d``, ``e`` the box's two other axes, both signs), bounded
by its own box with axes ``d``, ``e`` and the hole's axis. Only the faces across the hole's axis
are offered (the palm above the tube, the opposition axis along the radius where the box is
narrow enough for a style); the side faces are the whole object's, already offered. The
planner tries these boxes in a last round (:func:`rim_matches`), after the object's own boxes
found no grasp, so no scene the object's boxes plan changes.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace
from typing import Any

import numpy as np
import trimesh
from numpy.typing import NDArray

from graspbench.planner.ocp import OCP, _axes_box, _slab, mark_touching
from graspbench.planner.selection import StyleMatch, select_styles
from graspbench.planner.styles import GraspStyle, is_seed

FloatArray = NDArray[np.float64]


def has_hole(mesh: trimesh.Trimesh, box: OCP) -> bool:
    """Whether the line through ``box``'s centre along its shortest axis misses ``mesh``.

    ``mesh`` and ``box`` in one frame; a hole through the object there (a flat ring, a washer):
    the centre lies outside the object and rays from it both ways along the axis hit no face.
    """
    centre = np.asarray(box.center, dtype=float)[None]
    if bool(mesh.contains(centre)[0]):
        return False
    axis = np.asarray(box.rotation[:, 2], dtype=float)
    rays = np.stack([axis, -axis])
    hits = mesh.ray.intersects_any(np.repeat(centre, 2, axis=0), rays)
    return not bool(np.any(hits))


def rim_boxes(mesh: trimesh.Trimesh, box: OCP, first_region: int) -> list[OCP]:
    """The four quarter boxes of an object with a hole (:func:`has_hole`), or [] without one.

    Parameters
    ----------
    mesh : the object's surface, in ``box``'s frame [m].
    box : the object's OCP (one region); its shortest axis is the hole's.
    first_region : region index of the first quarter (the others follow): after the object's
        own regions, so that a planner's box list can hold both.

    Returns
    -------
    list of OCP, one per quarter ``d`` in ``(+a0, +a1, -a0, -a1)`` (``a0``, ``a1`` the box's
    two longer axes): the box of the surface where ``(x - c) . d >= |(x - c) . e|``, with axes
    ``d``, ``e`` and the hole's axis; only its two faces across the hole's axis are free.
    """
    if not has_hole(mesh, box):
        return []
    c = np.asarray(box.center, dtype=float)
    a0, a1, h = (np.asarray(box.rotation[:, k], dtype=float) for k in range(3))
    out = []
    for k, (d, e) in enumerate(((a0, a1), (a1, -a0), (-a0, -a1), (-a1, a0))):
        part = _slab(mesh, c, (d - e) / np.sqrt(2.0), 0.0, np.inf)
        part = _slab(part, c, (d + e) / np.sqrt(2.0), 0.0, np.inf)
        points = np.asarray(part.vertices, dtype=float)
        quarter = _axes_box(np.stack([d, e, h], axis=1), c, points, first_region + k)
        along = int(np.argmax(np.abs(quarter.rotation.T @ h)))
        free = tuple(k // 2 == along for k in range(6))
        out.append(replace(quarter, free=free, rim=True))
    return out


def rim_matches(
    styles: Sequence[GraspStyle], boxes: Sequence[OCP], mass: float
) -> list[StyleMatch]:
    """Every (style, box) pair that passes eq. (1), (2), (4), (5), ranked by eq. (3).

    All kinds together: the matches of the seed's kinds and of the others
    (:func:`select_styles` of each), by cost. The rounds that follow both rounds of the
    object's own boxes use it: the rim round on the quarters about a hole, and the turned round
    (planner._rounds) on the boxes of a body of revolution.
    """
    seed = [s for s in styles if is_seed(s)]
    rest = [s for s in styles if not is_seed(s)]
    found = select_styles(seed, boxes, mass) + select_styles(rest, boxes, mass)
    return sorted(found, key=lambda m: m.cost)


def rim_round(
    world: dict[str, Any], boxes: Sequence[OCP], styles: Sequence[GraspStyle]
) -> list[StyleMatch]:
    """The planner's last round: every style on the rim boxes of a one-region object, or [].

    ``world``: the planner's world (:func:`graspbench.planner.planner.build_world`, with
    ``world_boxes``); ``boxes``: the object's OCPs in its own frame. The quarters
    (:func:`rim_boxes`) are placed at the object's pose, their faces marked where the
    environment covers them (:func:`graspbench.planner.ocp.mark_touching`, each quarter alone:
    the quarters overlap near the hole), and appended to ``world["world_boxes"]``, where the
    palm candidates look them up by region. Matches by :func:`rim_matches`.
    """
    if len(boxes) != 1:
        return []
    placed = list(world["world_boxes"])
    quarters = rim_boxes(world["object"].mesh, boxes[0], len(placed))
    if not quarters:
        return []
    pose = np.asarray(world["object_pose"], dtype=float)
    env = [e.fcl_object for e in world["env_objects"]]
    for q in quarters:
        placed.append(mark_touching([q.transformed(pose)], env)[0])
    world["world_boxes"] = placed
    return rim_matches(styles, quarters, float(world["mass"]))
