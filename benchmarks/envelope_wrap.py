"""Which envelope fingers close onto a cylinder or a sphere of a given diameter.

The floating hand stands in an envelope style's reference posture; the object (a cylinder with
its axis along the palm's y, or a sphere) has its near surface on GRCdes's palm-side face and is
centred on GRCdes, moved by ``dx`` [m] along the opposition axis (the palm's x; Algorithm 1's
dp_p spans +-``planner.palm_offset[0]``). Each finger runs Algorithm 1's finger loop
(:func:`graspbench.planner.algorithm._place_finger`: dp_i, finger IK, the closing of each contact
link) ``samples`` times, one dp_i each, seeded; printed: the fraction of samples whose contacts
all closed, per finger, and how the others ended (the closing counters).

    python benchmarks/envelope_wrap.py envelope4-mid cylinder 0.065,0.085 --dx 0,-0.01
"""

from __future__ import annotations

import argparse
from collections import Counter
from itertools import product
from typing import Any

import numpy as np
import trimesh

from graspbench.planner import algorithm
from graspbench.planner.scenario import load_scenario
from graspbench.planner.styles import load_styles
from graspbench.robots import collision, load


def wrap(
    robot: Any, style: Any, shape: str, diameter: float, dx: float, samples: int, dz: float = 0.0
) -> dict[str, tuple[float, dict[str, int]]]:
    """finger -> (fraction of samples closed, closing counters of the samples)."""
    q = robot.q0.copy()
    q[robot.q_indices(list(style.posture))] = list(style.posture.values())
    q = robot.apply_couplings(q)
    palm = robot.frame_pose(q, robot.palm_frame)
    g = style.grc_des
    centre = g.center + np.array([dx, 0.0, dz + 0.5 * diameter - 0.5 * g.edges[2]])
    pose = palm @ trimesh.transformations.translation_matrix(centre)
    if shape == "cylinder":
        mesh = trimesh.creation.cylinder(radius=0.5 * diameter, height=0.3, sections=128)
        pose = pose @ trimesh.transformations.rotation_matrix(np.pi / 2, [1.0, 0.0, 0.0])
    else:
        mesh = trimesh.creation.icosphere(subdivisions=4, radius=0.5 * diameter)
    target = collision.from_mesh(mesh, pose, name="object")
    cfg = load_scenario({"object": {"name": "can_200ml"}})
    cfg["planner"]["finger_samples"] = 1
    out = {}
    for finger in style.fingers:
        ends: Counter[str] = Counter()
        closed = 0
        for seed in range(samples):
            scene = algorithm.Scene(robot, target, pose, [], cfg, np.random.default_rng(seed))
            closed += algorithm._place_finger(scene, q, style, finger, palm) is not None
            ends.update({k: v for k, v in scene.counts.items()
                         if k.startswith("closing_") and k != "closing_steps"})  # fmt: skip
        out[finger] = (closed / samples, dict(ends))
    return out


def main() -> None:
    """Print one line per (diameter, dx)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("style")
    ap.add_argument("shape", choices=["cylinder", "sphere"])
    ap.add_argument("diameters", help="comma-separated [m]")
    ap.add_argument("--dx", default="0", help="comma-separated offsets along the opposition [m]")
    ap.add_argument("--dz", default="0", help="comma-separated offsets along the approach [m]")
    ap.add_argument("--samples", type=int, default=8)
    args = ap.parse_args()
    robot = load("floating_hdh")
    style = next(s for s in load_styles("hdh") if s.name == args.style)
    for diameter in [float(v) for v in args.diameters.split(",")]:
        for dx, dz in product(*[[float(v) for v in a.split(",")] for a in (args.dx, args.dz)]):
            res = wrap(robot, style, args.shape, diameter, dx, args.samples, dz)
            cells = ", ".join(f"{f} {v[0]:.2f} {v[1]}" for f, v in res.items())
            where = f"D {1000 * diameter:.0f} mm dx {1000 * dx:+.0f} mm dz {1000 * dz:+.0f} mm"
            print(f"{style.name} {args.shape} {where}: {cells}")


if __name__ == "__main__":
    main()
