"""Write the user meshes of the second held-out scenes (trimesh primitives, reproducible).

- ``egg.stl``: an ellipsoid 64 x 48 x 48 mm (in mm, so the unit is guessed as a user's would be);
- ``soap.obj``: a flat bar of soap, a box 90 x 58 x 32 mm with 6 mm rounded edges (metres);
- ``ball.stl``: a ball of radius 36 mm (metres);
- ``cup.obj``: a paper cup, a truncated cone r 30 mm at the foot, 41 mm at the rim, 95 mm tall;
- ``prism.stl``: a triangular prism (a chocolate bar), 52 mm sides, 150 mm long, lying down;
- ``tin.obj``: a tuna tin, a cylinder r 42 mm, 42 mm tall (short and wide).

Run: python experiments/scenarios/heldout2/meshes/make_meshes.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

HERE = Path(__file__).resolve().parent


def egg() -> trimesh.Trimesh:
    """An ellipsoid 64 x 48 x 48 mm, in millimetres."""
    mesh = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    mesh.vertices = mesh.vertices * np.array([32.0, 24.0, 24.0])
    return mesh


def soap() -> trimesh.Trimesh:
    """A 90 x 58 x 32 mm bar with rounded edges (the convex hull of corner spheres), metres."""
    r = 0.006
    half = np.array([0.045, 0.029, 0.016]) - r
    points = []
    for sx in (-1, 1):
        for sy in (-1, 1):
            for sz in (-1, 1):
                s = trimesh.creation.icosphere(subdivisions=2, radius=r)
                points.append(s.vertices + half * np.array([sx, sy, sz]))
    return trimesh.convex.convex_hull(np.vstack(points))


def ball() -> trimesh.Trimesh:
    """A sphere of radius 36 mm, metres."""
    return trimesh.creation.icosphere(subdivisions=3, radius=0.036)


def cup() -> trimesh.Trimesh:
    """A truncated cone, r 30 mm at z = 0 and 41 mm at z = 95 mm, metres."""
    angles = np.linspace(0.0, 2.0 * np.pi, 32, endpoint=False)
    ring = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    low = np.column_stack([0.030 * ring, np.zeros(len(ring))])
    high = np.column_stack([0.041 * ring, np.full(len(ring), 0.095)])
    return trimesh.convex.convex_hull(np.vstack([low, high]))


def prism() -> trimesh.Trimesh:
    """A triangular prism, 52 mm sides, 150 mm long along x, lying on one face, metres."""
    side = 0.052
    tri = np.array([[-side / 2, 0.0], [side / 2, 0.0], [0.0, side * np.sqrt(3) / 2]])
    points = [np.column_stack([np.full(3, x), tri]) for x in (-0.075, 0.075)]
    return trimesh.convex.convex_hull(np.vstack(points))


def tin() -> trimesh.Trimesh:
    """A cylinder r 42 mm, 42 mm tall, metres."""
    return trimesh.creation.cylinder(radius=0.042, height=0.042, sections=32)


def main() -> None:
    """Write every mesh beside this script."""
    egg().export(HERE / "egg.stl")
    soap().export(HERE / "soap.obj")
    ball().export(HERE / "ball.stl")
    cup().export(HERE / "cup.obj")
    prism().export(HERE / "prism.stl")
    tin().export(HERE / "tin.obj")


if __name__ == "__main__":
    main()
