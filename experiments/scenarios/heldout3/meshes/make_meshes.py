"""Write the user meshes of the third held-out scenes (trimesh primitives, reproducible).

- ``ring.stl``: a torus lying flat (a doughnut), major radius 38 mm, tube radius 14 mm;
- ``cone.obj``: a truncated cone narrowing upwards (a funnel stand), r 40 mm at the foot,
  12 mm at the top, 110 mm tall;
- ``penta.stl``: a pentagonal prism standing up, circumradius 33 mm, 120 mm tall (in mm, so
  the unit is guessed as a user's would be);
- ``roll.obj``: a cylinder lying on its side (a rolling pin piece), r 28 mm, 160 mm long;
- ``pear.stl``: a solid of revolution, wide at the foot and narrow at the neck (a pear);
- ``wedge.obj``: a door wedge, 90 mm long, 45 mm wide, rising from 4 mm to 30 mm;
- ``dice.stl``: a small cube with 26 mm sides;
- ``slab.obj``: a tall narrow box (a small cereal pack), 50 x 120 x 180 mm;
- ``gem.stl``: an icosahedron of circumradius 36 mm resting on a face.

Run: python experiments/scenarios/heldout3/meshes/make_meshes.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

HERE = Path(__file__).resolve().parent


def ring() -> trimesh.Trimesh:
    """A torus about z, major radius 38 mm, tube radius 14 mm, metres."""
    return trimesh.creation.torus(
        major_radius=0.038, minor_radius=0.014, major_sections=48, minor_sections=16
    )


def cone() -> trimesh.Trimesh:
    """A truncated cone, r 40 mm at z = 0 and 12 mm at z = 110 mm, metres."""
    angles = np.linspace(0.0, 2.0 * np.pi, 40, endpoint=False)
    ring_xy = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    low = np.column_stack([0.040 * ring_xy, np.zeros(len(ring_xy))])
    high = np.column_stack([0.012 * ring_xy, np.full(len(ring_xy), 0.110)])
    return trimesh.convex.convex_hull(np.vstack([low, high]))


def penta() -> trimesh.Trimesh:
    """A pentagonal prism about z, circumradius 33 mm, 120 mm tall, in millimetres."""
    angles = 2.0 * np.pi * np.arange(5) / 5.0
    xy = 33.0 * np.stack([np.cos(angles), np.sin(angles)], axis=1)
    points = [np.column_stack([xy, np.full(5, z)]) for z in (0.0, 120.0)]
    return trimesh.convex.convex_hull(np.vstack(points))


def roll() -> trimesh.Trimesh:
    """A cylinder r 28 mm, 160 mm long, its axis along x (lying), metres."""
    mesh = trimesh.creation.cylinder(radius=0.028, height=0.160, sections=40)
    mesh.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [0.0, 1.0, 0.0]))
    return mesh


def pear() -> trimesh.Trimesh:
    """A pear: revolved profile, r 36 mm at its widest (z 30 mm), 14 mm at the neck, metres."""
    profile = np.array(
        [
            [0.0, 0.0],
            [0.022, 0.002],
            [0.033, 0.014],
            [0.036, 0.030],
            [0.032, 0.048],
            [0.022, 0.066],
            [0.016, 0.082],
            [0.014, 0.096],
            [0.008, 0.106],
            [0.0, 0.108],
        ]
    )
    return trimesh.creation.revolve(profile, sections=40)


def wedge() -> trimesh.Trimesh:
    """A door wedge along x: 90 mm long, 45 mm wide, 4 mm tall at x = 0, 30 mm at x = 90 mm."""
    points = []
    for y in (-0.0225, 0.0225):
        points += [[0.0, y, 0.0], [0.090, y, 0.0], [0.0, y, 0.004], [0.090, y, 0.030]]
    return trimesh.convex.convex_hull(np.array(points))


def dice() -> trimesh.Trimesh:
    """A cube with 26 mm sides, metres."""
    return trimesh.creation.box(extents=(0.026, 0.026, 0.026))


def slab() -> trimesh.Trimesh:
    """A box 50 x 120 x 180 mm (thin along x), metres."""
    return trimesh.creation.box(extents=(0.050, 0.120, 0.180))


def gem() -> trimesh.Trimesh:
    """An icosahedron of circumradius 36 mm, turned to rest on one face, metres."""
    mesh = trimesh.creation.icosahedron()
    mesh.apply_scale(0.036)
    normal = mesh.face_normals[0]
    turn = trimesh.geometry.align_vectors(normal, [0.0, 0.0, -1.0])
    mesh.apply_transform(turn)
    return mesh


def main() -> None:
    """Write every mesh beside this script."""
    ring().export(HERE / "ring.stl")
    cone().export(HERE / "cone.obj")
    penta().export(HERE / "penta.stl")
    roll().export(HERE / "roll.obj")
    pear().export(HERE / "pear.stl")
    wedge().export(HERE / "wedge.obj")
    dice().export(HERE / "dice.stl")
    slab().export(HERE / "slab.obj")
    gem().export(HERE / "gem.stl")


if __name__ == "__main__":
    main()
