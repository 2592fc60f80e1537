"""Check that every scene of the fourth held-out set loads and rests inside its environment.

For each scene of ``planner_heldout4.yaml`` and each of the experiment's seeded poses (the
overrides :func:`graspbench.planner.dataset.pose_overrides` gives the plans), the scenario is
loaded (:func:`graspbench.planner.scenario.load_scenario`) and its world built
(:func:`graspbench.planner.planner.build_world`); then, with the object's mesh at its world
pose:

- its lowest point is on the supporting surface (within 1e-6 m);
- every vertex lies above the table top or the shelf, at least 0.01 m inside its edges (and
  the fridge's side and back walls), and, in a fridge, at least 0.08 m below the ceiling;
- fcl's separation from every environment part other than the one it stands on is at least
  0.01 m;
- a millimetre file was read as millimetres (its scale is 1e-3) and the mass is 0.03-1.2 kg;
- its OCP boxes build (:func:`graspbench.planner.planner.object_boxes`, no grasp is sought).

Nothing is planned. Run from the repository root:
``python experiments/scenarios/heldout4/check_heldout4.py``; it prints one line per pose and
exits with status 1 if any check fails.
"""

from __future__ import annotations

import sys
import warnings
from pathlib import Path

import numpy as np

from graspbench.planner.dataset import load_experiment, pose_overrides, scenario_path
from graspbench.planner.planner import build_world, object_boxes
from graspbench.planner.scenario import load_scenario
from graspbench.robots import collision

HERE = Path(__file__).resolve().parent
EXPERIMENT = HERE / "planner_heldout4.yaml"
INSIDE, CEILING, APART = 0.01, 0.08, 0.01  # [m]


def problems(cfg: dict, world: dict) -> list[str]:
    """What is wrong with a loaded scene's object placement (empty when nothing is)."""
    found = []
    obj, env = world["object"], cfg["environment"]
    pose = np.asarray(world["object_pose"])
    points = np.asarray(obj.mesh.vertices) @ pose[:3, :3].T + pose[:3, 3]
    surface = world["environment"].surface_height
    if abs(points[:, 2].min() - surface) > 1e-6:
        found.append(f"lowest point {points[:, 2].min():.4f} m, surface {surface:.4f} m")
    front = float(env["distance"])
    if env["kind"] == "table":
        depth, width = (float(v) for v in env["size"])
        support = "top"
    else:
        depth, width = float(env["depth"]), float(env["width"])
        support = "shelf"
        top = surface + float(env["clearance"]) - CEILING
        if points[:, 2].max() > top:
            found.append(f"top {points[:, 2].max():.3f} m above {top:.3f} m")
    x, y = points[:, 0], points[:, 1]
    if x.min() < front + INSIDE or x.max() > front + depth - INSIDE:
        found.append(f"x {x.min():.3f}..{x.max():.3f} m leaves {front:.3f}..{front + depth:.3f}")
    if np.abs(y).max() > width / 2 - INSIDE:
        found.append(f"|y| up to {np.abs(y).max():.3f} m, half width {width / 2:.3f} m")
    for part in world["env_objects"]:
        if part.name.endswith("/" + support):
            continue
        gap = collision.separation(world["target"], part)
        if gap < APART:
            found.append(f"{gap:.4f} m from {part.name}")
    if not 0.03 <= world["mass"] <= 1.2:
        found.append(f"mass {world['mass']} kg")
    return found


def main(experiment: Path = EXPERIMENT) -> int:
    """Check every scene at every pose; print one line each; 0 if all pass, else 1.

    ``experiment``: the set's experiment file (default this set's; pass another set's, such
    as ``experiments/scenarios/heldout5/planner_heldout5.yaml``, as the script's argument).
    """
    cfg = load_experiment(str(experiment))
    here = Path(experiment).resolve().parent
    p = cfg["dataset"]
    failed = 0
    for name in p["scenarios"]:
        file = scenario_path(name, here)
        base = load_scenario(file)
        for k in range(int(p["poses"])):
            scen = load_scenario(file, pose_overrides(base, k, int(cfg["seed"]), p))
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                world = build_world(scen)
            millimetres = any("looks like mm" in str(w.message) for w in caught)
            found = problems(scen, world)
            if not object_boxes(scen, world)[0]:
                found.append("no OCP box")
            if millimetres != (world["object"].scale == 1e-3) or world["object"].scale not in (
                1.0,
                1e-3,
            ):
                found.append(f"scale {world['object'].scale:g}")
            failed += bool(found)
            units = "mm" if millimetres else "m"
            print(f"{base['name']:28s} pose {k} [{units}] " + ("; ".join(found) or "ok"))
    print(f"{failed} failing of {len(p['scenarios']) * int(p['poses'])} poses")
    return int(failed > 0)


if __name__ == "__main__":
    sys.exit(main(Path(sys.argv[1]) if len(sys.argv) > 1 else EXPERIMENT))
