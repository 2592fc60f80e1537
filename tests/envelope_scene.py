"""The floating hand in an envelope style's reference posture and its reference cylinder."""

from __future__ import annotations

from typing import Any

import numpy as np
import trimesh

from graspbench.planner import algorithm
from graspbench.planner.scenario import load_scenario
from graspbench.robots import collision


def reference_scene(robot: Any, style: Any, dx: float = 0.0, seed: int = 0) -> tuple[Any, Any]:
    """(Algorithm 1's scene, the posture q): a cylinder of the style's reference diameter.

    Its axis along the palm's y, its near surface on GRCdes's palm-side face, centred on GRCdes
    and moved ``dx`` [m] along the opposition (the palm's x); the scenario of the 200 ml can
    (its planner settings), the scene's generator seeded with ``seed``.
    """
    q = robot.q0.copy()
    q[robot.q_indices(list(style.posture))] = list(style.posture.values())
    q = robot.apply_couplings(q)
    g = style.grc_des
    centre = g.center + np.array([dx, 0.0, 0.5 * style.diameter - 0.5 * g.edges[2]])
    mesh = trimesh.creation.cylinder(radius=0.5 * style.diameter, height=0.3, sections=128)
    pose = (
        robot.frame_pose(q, robot.palm_frame)
        @ trimesh.transformations.translation_matrix(centre)
        @ trimesh.transformations.rotation_matrix(np.pi / 2, [1.0, 0.0, 0.0])
    )
    target = collision.from_mesh(mesh, pose, name="object")
    cfg = load_scenario({"object": {"name": "can_200ml"}})
    return algorithm.Scene(robot, target, pose, [], cfg, np.random.default_rng(seed)), q
