"""Write the user meshes of the planner scenarios (seeded, so the files are reproducible).

- ``pebble.stl``: a lumpy stone, an icosphere whose radius varies smoothly (seeded), in mm
  (the planner reads it as a user would, with the unit guessed from its size);
- ``hex_prism.obj``: a hexagonal prism (a pencil box), in metres.

Run: python experiments/scenarios/meshes/make_meshes.py
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import trimesh

HERE = Path(__file__).resolve().parent


def pebble(seed: int = 7) -> trimesh.Trimesh:
    """A watertight lumpy stone about 70 x 55 x 45 mm, in millimetres."""
    rng = np.random.default_rng(seed)
    mesh = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
    v = mesh.vertices
    bumps = rng.normal(size=(6, 3))
    bumps /= np.linalg.norm(bumps, axis=1, keepdims=True)
    radius = 1.0 + 0.12 * np.exp(4.0 * (v @ bumps.T - 1.0)).sum(axis=1)
    mesh.vertices = v * radius[:, None] * np.array([35.0, 27.5, 22.5])
    return mesh


def hex_prism() -> trimesh.Trimesh:
    """A hexagonal prism 44 mm across the corners and 140 mm tall, in metres."""
    return trimesh.creation.cylinder(radius=0.022, height=0.14, sections=6)


def main() -> None:
    """Write both files beside this script."""
    pebble().export(HERE / "pebble.stl")
    hex_prism().export(HERE / "hex_prism.obj")


if __name__ == "__main__":
    main()
