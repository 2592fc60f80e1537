"""Environments in the world frame: a table, a fridge with a shelf and walls.

Each :class:`Environment` is a set of named boxes (exact for python-fcl distance) in the world
frame (z up, the robot stands at the origin facing +x), plus the height of the surface objects
stand on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import trimesh
from numpy.typing import NDArray

from graspbench.exceptions import ModelError


@dataclass
class Box:
    """A box part: ``extents`` (3,) [m] and world ``pose`` (4, 4) of its centre."""

    extents: NDArray[np.float64]
    pose: NDArray[np.float64]

    def mesh(self) -> trimesh.Trimesh:
        """The box as a watertight mesh in the world frame."""
        return trimesh.creation.box(extents=self.extents, transform=self.pose)


@dataclass
class Environment:
    """Static obstacles.

    Attributes
    ----------
    name : str
    parts : dict[str, Box]
        Named boxes in the world frame.
    surface_height : float
        Height [m] of the surface objects are placed on (table top or shelf).
    surface_center : ndarray, shape (3,)
        A point [m] in the middle of that surface.
    """

    name: str
    parts: dict[str, Box]
    surface_height: float
    surface_center: NDArray[np.float64] = field(default_factory=lambda: np.zeros(3))

    @property
    def mesh(self) -> trimesh.Trimesh:
        """All parts as one mesh (each part a closed box) in the world frame."""
        out: Any = trimesh.util.concatenate([b.mesh() for b in self.parts.values()])
        return out

    def scene(self) -> trimesh.Scene:
        """A trimesh scene with one node per part."""
        geometry: Any = {name: b.mesh() for name, b in self.parts.items()}
        return trimesh.Scene(geometry)


def _box(center, extents) -> Box:
    pose = np.eye(4)
    pose[:3, 3] = center
    return Box(np.asarray(extents, dtype=float), pose)


def _positive(**values: float) -> None:
    for key, value in values.items():
        if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            raise ModelError(f"environment: {key} must be a positive number [m], got {value!r}")


def table(
    height: float = 0.72,
    size: tuple[float, float] = (0.6, 1.0),
    distance: float = 0.45,
    thickness: float = 0.03,
    leg: float = 0.04,
) -> Environment:
    """A table whose top surface is at ``height`` [m].

    Parameters
    ----------
    height : top surface height [m].
    size : (depth along x, width along y) of the top [m].
    distance : x [m] of the table's near edge (the robot stands at the origin facing +x).
    thickness, leg : top thickness and leg side [m].
    """
    _positive(height=height, depth=size[0], width=size[1], thickness=thickness, leg=leg)
    if distance < 0 or thickness >= height:
        raise ModelError(
            "table: need distance >= 0 and thickness < height, got "
            f"distance={distance}, thickness={thickness}, height={height}"
        )
    dx, dy = size
    cx = distance + dx / 2
    parts = {"top": _box([cx, 0.0, height - thickness / 2], [dx, dy, thickness])}
    lh = height - thickness
    for i, (sx, sy) in enumerate(((1, 1), (1, -1), (-1, 1), (-1, -1))):
        c = [cx + sx * (dx / 2 - leg), sy * (dy / 2 - leg), lh / 2]
        parts[f"leg{i}"] = _box(c, [leg, leg, lh])
    return Environment("table", parts, float(height), np.array([cx, 0.0, height]))


def fridge(
    shelf_height: float = 1.0,
    width: float = 0.5,
    depth: float = 0.45,
    clearance: float = 0.30,
    distance: float = 0.45,
    wall: float = 0.02,
) -> Environment:
    """A fridge compartment: a shelf at ``shelf_height`` with side walls, back wall and ceiling.

    Parameters
    ----------
    shelf_height : height [m] of the shelf's top surface.
    width, depth : inner size of the compartment [m] (y, x).
    clearance : free height above the shelf to the ceiling [m].
    distance : x [m] of the open front (the robot stands at the origin facing +x).
    wall : wall and shelf thickness [m].
    """
    _positive(shelf_height=shelf_height, width=width, depth=depth, clearance=clearance, wall=wall)
    if distance < 0:
        raise ModelError(f"fridge: distance must be >= 0, got {distance}")
    cx = distance + depth / 2
    h0, h1 = shelf_height, shelf_height + clearance
    parts = {
        "shelf": _box([cx, 0.0, h0 - wall / 2], [depth, width + 2 * wall, wall]),
        "ceiling": _box([cx, 0.0, h1 + wall / 2], [depth, width + 2 * wall, wall]),
        "back": _box([distance + depth + wall / 2, 0.0, (h0 + h1) / 2], [wall, width, h1 - h0]),
        "left": _box([cx, width / 2 + wall / 2, (h0 + h1) / 2], [depth, wall, h1 - h0]),
        "right": _box([cx, -width / 2 - wall / 2, (h0 + h1) / 2], [depth, wall, h1 - h0]),
    }
    return Environment("fridge", parts, float(h0), np.array([cx, 0.0, h0]))
