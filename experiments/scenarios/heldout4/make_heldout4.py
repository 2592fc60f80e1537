"""Draw the fourth held-out planner set: 40 scenes from stated distributions, seeded.

Scene ``i`` (0..39) is drawn by its own generator ``numpy.random.default_rng([SEED, i])``
(``SEED = 4``), in this order, every draw uniform unless said otherwise (lengths in mm in this
text, metres in the files):

1. Object family, uniformly among eight:

   - ``can``: an upright cylinder (can, glass, jar), radius 20-45, height 60-200;
   - ``box``: a box, each of its three edges 30-120 independently (a bound of 200 on the longest
     edge, asked for when the set was planned, is then always met), standing on the face of
     its first two edges;
   - ``revolved``: a solid of revolution (bottle, vase, pear), a profile of 4-6 points
     (count uniform in {4, 5, 6}): height 80-230, the first point at z = 0, the last at the
     height, the others at sorted uniform heights between; each point's radius 15-50
     independently; the profile closed on the axis at both ends (a flat foot and a flat top);
   - ``sphere`` / ``ellipsoid``: with probability 1/2 a sphere of radius 25-50, otherwise an
     ellipsoid whose three semi-axes are 25-50 independently (a subdivided icosahedron, 642
     vertices, scaled);
   - ``capsule``: radius 15-35, cylindrical length (between the caps' centres) 60-160, upright
     or lying (axis horizontal) with probability 1/2 each;
   - ``prism``: a right prism of 3-8 sides (uniform in {3, ..., 8}), regular, circumradius
     20-50, height 40-180, standing on a base;
   - ``roll``: a lying cylinder (axis horizontal), radius 15-40, length 80-200;
   - ``ring``: a torus lying flat, major radius 25-45, tube radius 8-15.

2. File: ``.stl`` or ``.obj`` with probability 1/2 each; an ``.stl`` is written in
   millimetres with probability 1/3 (the loader guesses mm from a largest extent > 30), but
   only if its largest extent exceeds 40 mm (only a box whose three edges all draw under
   40 mm can fail that; it is then written in metres); everything else in metres.
3. Mass: density 300-1200 kg/m^3 times the mesh's volume, clipped to 0.03-1.2 kg, rounded to
   the gram.
4. Environment: a table with probability 0.6 (top height 0.40-1.10 m, the default top of
   0.6 m x 1.0 m), else a fridge shelf (shelf height 0.40-1.20 m, depth 0.45 m and width 0.6 m
   as in the existing fridge scenes, clearance the larger of 0.28-0.32 m and the object's
   height + 0.08 m); ``distance`` (x of the table's or the shelf's front edge) 0.28-0.38 m.
5. Object position (its centre of mass) x 0.40-0.55 m (forward), y -0.30 to +0.15 m (the
   right hand's side is negative), yaw 0-2 pi.

Step 4's numbers (kind excepted) and step 5 are redrawn together until the object stays on
the surface: the disc of the object's horizontal radius about its centre of mass (which holds
its footprint at every yaw) must lie inside the table top or the shelf (between the fridge's
side walls and short of its back wall) with 0.04 m to spare on every side: 0.01 m of margin
plus the 0.03 m by which the experiment's seeded poses move the object along x and y
(``jitter_xy`` of ``planner_heldout4.yaml``; its yaw jitter turns the footprint inside that
disc). This rule changes the distributions of steps 4 and 5 as first asked for: y reaches
-0.30 m, the fridge's right wall, and x starts only 0.02 m beyond the farthest front edge, so
an object drawn there unconditioned would stand in the wall or overhang the edge. The
accepted x, y and distances are therefore those distributions conditioned on the object
fitting (large objects go less far right on a shelf and less near the front edge); the
environment's kind is drawn once and never redrawn, so it keeps its 60/40 split.

Written values are rounded: mass to the gram, lengths to the millimetre, yaw to the
milliradian (the fit is tested on the rounded values). Scene ``i`` is the file
``<i>_<family>_<table|shelf><surface height in cm>.yaml``, its mesh ``meshes/<i>_<family>.*``.

Every scene: ``robot: talos_hdh``, ``method: ellipsoid`` (the experiment plans with
``socp``), ``max_regions: 1`` except ``revolved`` (``max_regions: 3``). The experiment file
plans each scene at 2 poses (the scene's own and one seeded pose moved by up to 3 cm and
turned by up to pi).

Run from the repository root; it rewrites the scenes, ``meshes/`` and the experiment file:
``python experiments/scenarios/heldout4/make_heldout4.py``. Another set from the same
distributions: ``--seed 5 --set heldout5 --ordinal fifth`` writes
``experiments/scenarios/heldout5/`` (its scenes, meshes and ``planner_heldout5.yaml``). Check
the result with ``python experiments/scenarios/heldout4/check_heldout4.py`` (loads every scene;
plans none).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

HERE = Path(__file__).resolve().parent
#: how the scenario files name their meshes (paths from the repository root, as heldout3's)
MESH_PREFIX = "experiments/scenarios/heldout4/meshes"
SEED = 4
#: the set this script writes by default; ``--seed 5 --set heldout5 --ordinal fifth`` draws
#: another set from the same distributions into experiments/scenarios/heldout5/
SET, ORDINAL = "heldout4", "fourth"
COUNT = 40
FAMILIES = ("can", "box", "revolved", "ellipsoid", "capsule", "prism", "roll", "ring")
TABLE_SIZE = (0.6, 1.0)  # the scenario default (depth along x, width along y) [m]
FRIDGE_DEPTH, FRIDGE_WIDTH = 0.45, 0.6
JITTER_XY, JITTER_YAW, POSES = 0.03, 3.14159, 2
SPARE = 0.01 + JITTER_XY  # [m] kept free between the object's disc and any edge or wall


def header(seed: int = SEED, ordinal: str = ORDINAL) -> str:
    """The comment every scenario file of the set starts with."""
    return (
        f"# Held out ({ordinal} set): written before any result of it was seen; judged on, never"
        f" tuned on.\n# Drawn by make_heldout4.py (seed {seed}) from the distributions stated in"
        " its docstring.\n"
    )


HEADER = header()


@dataclass
class Scene:
    """One drawn scene: its object mesh [m] and the scenario's keys."""

    name: str
    label: str
    mesh: trimesh.Trimesh
    suffix: str
    millimetres: bool
    mass: float
    max_regions: int
    environment: dict[str, float | str]
    xy: tuple[float, float]
    yaw: float


def _u(rng: np.random.Generator, low: float, high: float) -> float:
    return float(rng.uniform(low, high))


def _lying(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """``mesh`` turned a quarter about y, so that its z axis lies along x."""
    mesh.apply_transform(trimesh.transformations.rotation_matrix(np.pi / 2, [0.0, 1.0, 0.0]))
    return mesh


def draw_object(rng: np.random.Generator) -> tuple[str, trimesh.Trimesh, int]:
    """Step 1: a family's label, its mesh [m] (z up) and ``max_regions``."""
    family = FAMILIES[int(rng.integers(len(FAMILIES)))]
    if family == "can":
        r, h = _u(rng, 0.020, 0.045), _u(rng, 0.060, 0.200)
        return "can", trimesh.creation.cylinder(radius=r, height=h, sections=48), 1
    if family == "box":
        extents = rng.uniform(0.030, 0.120, 3)
        return "box", trimesh.creation.box(extents=extents), 1
    if family == "revolved":
        n = int(rng.integers(4, 7))
        height = _u(rng, 0.080, 0.230)
        z = np.concatenate([[0.0], np.sort(rng.uniform(0.0, height, n - 2)), [height]])
        radii = rng.uniform(0.015, 0.050, n)
        line = np.vstack([[0.0, 0.0], np.column_stack([radii, z]), [0.0, height]])
        return "revolved", trimesh.creation.revolve(line, sections=48), 3
    if family == "ellipsoid":
        if rng.random() < 0.5:
            axes, label = np.full(3, _u(rng, 0.025, 0.050)), "sphere"
        else:
            axes, label = rng.uniform(0.025, 0.050, 3), "ellipsoid"
        mesh = trimesh.creation.icosphere(subdivisions=3, radius=1.0)
        mesh.apply_transform(np.diag([*axes, 1.0]))
        return label, mesh, 1
    if family == "capsule":
        r, length = _u(rng, 0.015, 0.035), _u(rng, 0.060, 0.160)
        mesh = trimesh.creation.capsule(height=length, radius=r, count=[24, 24])
        if rng.random() < 0.5:
            return "capsule", mesh, 1
        return "capsule_lying", _lying(mesh), 1
    if family == "prism":
        sides = int(rng.integers(3, 9))
        r, h = _u(rng, 0.020, 0.050), _u(rng, 0.040, 0.180)
        angles = 2.0 * np.pi * np.arange(sides) / sides
        xy = r * np.column_stack([np.cos(angles), np.sin(angles)])
        points = np.vstack([np.column_stack([xy, np.full(sides, z)]) for z in (0.0, h)])
        return f"prism{sides}", trimesh.convex.convex_hull(points), 1
    if family == "roll":
        r, length = _u(rng, 0.015, 0.040), _u(rng, 0.080, 0.200)
        return "roll", _lying(trimesh.creation.cylinder(radius=r, height=length, sections=48)), 1
    major, minor = _u(rng, 0.025, 0.045), _u(rng, 0.008, 0.015)
    mesh = trimesh.creation.torus(
        major_radius=major, minor_radius=minor, major_sections=48, minor_sections=16
    )
    return "ring", mesh, 1


def horizontal_radius(mesh: trimesh.Trimesh) -> float:
    """Largest distance [m] of a vertex from the vertical line through the centre of mass."""
    offsets = np.asarray(mesh.vertices)[:, :2] - np.asarray(mesh.center_mass)[:2]
    return float(np.linalg.norm(offsets, axis=1).max())


def surface_rectangle(env: dict[str, float | str]) -> tuple[float, float, float, float]:
    """(x min, x max, y min, y max) [m] of the table top or the shelf between the walls."""
    front = float(env["distance"])
    if env["kind"] == "table":
        depth, width = TABLE_SIZE
    else:
        depth, width = FRIDGE_DEPTH, FRIDGE_WIDTH
    return front, front + depth, -width / 2, width / 2


def fits(env: dict[str, float | str], xy: tuple[float, float], radius: float) -> bool:
    """True if the disc of ``radius`` about ``xy`` is inside the surface with SPARE to spare."""
    x0, x1, y0, y1 = surface_rectangle(env)
    reach = radius + SPARE
    return x0 + reach <= xy[0] <= x1 - reach and y0 + reach <= xy[1] <= y1 - reach


def draw_scene(i: int, seed: int = SEED) -> Scene:
    """Scene ``i``: steps 1-5 of the module docstring with ``default_rng([seed, i])``."""
    rng = np.random.default_rng([seed, i])
    label, mesh, max_regions = draw_object(rng)
    if not mesh.is_watertight or mesh.volume <= 0:  # pragma: no cover - a builder's bug
        raise RuntimeError(f"scene {i}: the {label} mesh is not a closed solid")
    suffix = ".stl" if rng.random() < 0.5 else ".obj"
    millimetres = bool(rng.random() < 1 / 3) and suffix == ".stl"
    millimetres = millimetres and float(mesh.extents.max()) > 0.040
    density = _u(rng, 300.0, 1200.0)
    mass = round(float(np.clip(density * mesh.volume, 0.03, 1.2)), 3)
    table = bool(rng.random() < 0.6)
    height = float(mesh.extents[2])
    radius = horizontal_radius(mesh)
    for _ in range(10_000):
        env: dict[str, float | str]
        if table:
            env = {"kind": "table", "height": round(_u(rng, 0.40, 1.10), 3)}
        else:
            shelf, clearance = _u(rng, 0.40, 1.20), _u(rng, 0.28, 0.32)
            env = {
                "kind": "fridge",
                "shelf_height": round(shelf, 3),
                "depth": FRIDGE_DEPTH,
                "width": FRIDGE_WIDTH,
                "clearance": round(max(clearance, height + 0.08), 3),
            }
        env["distance"] = round(_u(rng, 0.28, 0.38), 3)
        xy = (round(_u(rng, 0.40, 0.55), 3), round(_u(rng, -0.30, 0.15), 3))
        yaw = round(_u(rng, 0.0, 2.0 * math.pi), 3)
        if fits(env, xy, radius):
            break
    else:  # pragma: no cover - every family fits (radius <= 0.12 m) with a fair chance
        raise RuntimeError(f"scene {i}: no placement of the {label} fits its surface")
    level = float(env["height"] if table else env["shelf_height"])
    name = f"{i:02d}_{label}_{'table' if table else 'shelf'}{round(100 * level):03d}"
    return Scene(name, label, mesh, suffix, millimetres, mass, max_regions, env, xy, yaw)


def _number(value: float | str) -> str:
    return value if isinstance(value, str) else f"{value:g}"


def scenario_text(scene: Scene, prefix: str = MESH_PREFIX, head: str = HEADER) -> str:
    """The scenario YAML of ``scene`` (the held-out comment ``head`` first)."""
    mesh = f"{prefix}/{scene.name.split('_', 1)[0]}_{scene.label}{scene.suffix}"
    obj = (
        f"{{name: {mesh}, mass: {scene.mass:g}, xy: [{scene.xy[0]:g}, {scene.xy[1]:g}],"
        f" yaw: {scene.yaw:g}, max_regions: {scene.max_regions}}}"
    )
    env = ", ".join(f"{k}: {_number(v)}" for k, v in scene.environment.items())
    return (
        f"{head}name: {scene.name}\nrobot: talos_hdh\nobject: {obj}\n"
        f"environment: {{{env}}}\nmethod: ellipsoid\n"
    )


def experiment_text(
    scenes: list[Scene], seed: int = SEED, name: str = SET, ordinal: str = ORDINAL
) -> str:
    """``planner_<name>.yaml``: every scene with ``socp`` at POSES seeded poses."""
    lines = "".join(f"    - {s.name}.yaml\n" for s in scenes)
    return (
        f"# The {ordinal} held-out set: {len(scenes)} scenes drawn at random by make_heldout4.py"
        f" (seed {seed}) from the\n# distributions stated in its docstring (eight families of"
        " everyday one-hand objects made\n# from trimesh primitives, tables and fridge"
        " shelves) and committed before any of them was\n# planned. Each is planned with the"
        f" exact check at {POSES} seeded poses (the scenario's own, then the\n# object moved by"
        " up to 3 cm and turned about the vertical). Run once, at the end:\n"
        f"# graspbench plan --experiment experiments/scenarios/{name}/planner_{name}.yaml\n"
        f"name: planner_{name}\nseed: 0\nmethods: [socp]\ndataset:\n  scenarios:\n"
        f"{lines}  poses: {POSES}\n  jitter_xy: {JITTER_XY}\n  jitter_yaw: {JITTER_YAW}\n"
        f"out: results/planner/planner_{name}\n"
    )


def write(scenes: list[Scene], seed: int = SEED, name: str = SET, ordinal: str = ORDINAL) -> None:
    """Write each scene's mesh and YAML and the experiment file into the set's folder."""
    folder = HERE.parent / name
    meshes = folder / "meshes"
    meshes.mkdir(parents=True, exist_ok=True)
    prefix, head = f"experiments/scenarios/{name}/meshes", header(seed, ordinal)
    for scene in scenes:
        mesh = scene.mesh.copy()
        if scene.millimetres:
            mesh.apply_scale(1000.0)
        mesh.export(meshes / f"{scene.name.split('_', 1)[0]}_{scene.label}{scene.suffix}")
        (folder / f"{scene.name}.yaml").write_text(scenario_text(scene, prefix, head))
    (folder / f"planner_{name}.yaml").write_text(experiment_text(scenes, seed, name, ordinal))


def main(argv: list[str] | None = None) -> None:
    """Draw the COUNT scenes of a set (default: this one, seed 4) and write them."""
    import argparse

    parser = argparse.ArgumentParser(description=__doc__.split("\n", 1)[0])
    parser.add_argument("--seed", type=int, default=SEED, help="the set's seed (default 4)")
    parser.add_argument("--set", default=SET, help="folder under experiments/scenarios/")
    parser.add_argument("--ordinal", default=ORDINAL, help="its comment's word: fourth, fifth")
    args = parser.parse_args(argv)
    scenes = [draw_scene(i, args.seed) for i in range(COUNT)]
    write(scenes, args.seed, args.set, args.ordinal)


if __name__ == "__main__":
    main()
