"""``graspbench models``: list every robot, hand and object with its joint counts and sizes."""

from __future__ import annotations

import argparse
import json
from typing import Any


def register(sub: Any) -> None:
    """Add the ``models`` sub-command."""
    p = sub.add_parser("models", help="list the robots, hands and objects with their sizes")
    p.add_argument("--json", action="store_true", help="print JSON instead of tables")
    p.set_defaults(func=_run)


def robot_rows() -> list[dict[str, Any]]:
    """One summary per robot: joint counts, hand length and span [m]."""
    import numpy as np

    from graspbench.robots import available, load

    rows = []
    for name in available():
        r = load(name)
        row = r.summary()
        palm = r.frame_pose(r.q0, r.palm_frame)
        tips = np.array([r.frame_pose(r.q0, t)[:3, 3] for t in r.tips.values()])
        base = r.frame_pose(r.q0, r.hand_base)[:3, 3]
        row["hand_length_m"] = round(float(np.max(np.linalg.norm(tips - base, axis=1))), 4)
        spread = tips - palm[:3, 3]
        row["hand_span_m"] = round(float(np.ptp(spread @ palm[:3, 1])), 4)
        rows.append(row)
    return rows


def object_rows() -> list[dict[str, Any]]:
    """One summary per built-in object: size [m], volume [ml], mass [kg], faces."""
    from graspbench.objects import available, load

    rows = []
    for name in available():
        o = load(name)
        rows.append(
            {
                "name": name,
                "kind": o.kind,
                "size_m": [round(float(v), 4) for v in o.extents],
                "volume_ml": round(float(o.mesh.volume) * 1e6, 1),
                "mass_kg": o.mass,
                "faces": len(o.mesh.faces),
            }
        )
    return rows


def _run(args: argparse.Namespace) -> int:
    robots, objects = robot_rows(), object_rows()
    if args.json:
        print(json.dumps({"robots": robots, "objects": objects}, indent=2))
        return 0
    from rich.console import Console
    from rich.table import Table

    console = Console(width=160)
    t = Table(title=f"{len(robots)} robots and hands")
    cols = ("name", "nq", "nv", "hand", "actuated", "arm", "torso", "legs", "fingers",
            "length [m]", "span [m]", "geometries")  # fmt: skip
    for c in cols:
        t.add_column(c, overflow="fold")
    for r in robots:
        fingers = " ".join(f"{k}:{v}" for k, v in r["fingers"].items())
        t.add_row(
            r["name"], str(r["nq"]), str(r["nv"]), str(r["hand_joints"]),
            str(r["actuated_hand_joints"]), str(r["arm_joints"]), str(r["torso_joints"]),
            str(r["leg_joints"]), fingers, f"{r['hand_length_m']:.3f}",
            f"{r['hand_span_m']:.3f}", str(r["geometries"]),
        )  # fmt: skip
    console.print(t)
    for r in robots:
        console.print(f"  {r['name']}: {r['description']}")
    t = Table(title=f"{len(objects)} built-in objects")
    for c in ("name", "kind", "size x y z [m]", "volume [ml]", "mass [kg]", "faces"):
        t.add_column(c)
    for o in objects:
        size = " x ".join(f"{v:.3f}" for v in o["size_m"])
        t.add_row(o["name"], o["kind"], size, f"{o['volume_ml']:.0f}", f"{o['mass_kg']:.2f}",
                  str(o["faces"]))  # fmt: skip
    console.print(t)
    console.print("user meshes: graspbench.objects.load(path) for .obj .stl .ply .off")
    return 0
