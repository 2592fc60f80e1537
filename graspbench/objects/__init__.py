"""Objects to grasp (built-in shapes, user meshes) and environments (table, fridge).

``load(name_or_path)`` gives a :class:`GraspObject` whose mesh is in the object frame with its
origin at the centre of mass; ``table(...)`` and ``fridge(...)`` give :class:`Environment` boxes
in the world frame.
"""

from __future__ import annotations

from graspbench.objects.environment import Box, Environment, fridge, table
from graspbench.objects.shapes import GraspObject, available, load, load_mesh

__all__ = [
    "Box",
    "Environment",
    "GraspObject",
    "available",
    "fridge",
    "load",
    "load_mesh",
    "table",
]
