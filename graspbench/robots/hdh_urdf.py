"""Writer of the ``hdh`` hand URDF and its collision meshes (run once; the output is committed).

The hand follows the seed's HDH (Kaneko et al. 2007): four fingers, the thumb with 5 joints and
the index, middle and third fingers with 4 joints each, the distal joint of every finger coupled
to the joint before it (it moves with that joint: ``q_distal = q_driver``). Dimensions are about
1.2x an adult human hand.

Frames of the hand (all in metres):

- ``hdh_base``: the wrist, the mounting frame. ``+x`` points from the wrist to the fingers,
  ``+z`` out of the palm (the side the fingers flex towards), ``+y = z x x`` (the thumb sits on
  the ``-y`` side: this is a right hand).
- ``palm``: on the palm surface, 6 cm from the wrist, same axes as ``hdh_base``. Its ``z`` axis is
  the APPROACH direction: the palm normal pointing out of the palm, towards the object.
- ``<finger>_<link>``: one body frame per link; ``<finger>_tip``: the fingertip point at the end of
  the distal link.

Regenerate with ``python -m graspbench.robots.hdh_urdf`` (a test checks the committed files match).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import trimesh

ASSET_DIR = Path(__file__).parent / "assets" / "graspbench_hdh"

#: radius [m] of every finger capsule
FINGER_RADIUS = 0.010
#: palm box extents [m] (length along x, width along y, thickness along z)
PALM_EXTENTS = (0.110, 0.100, 0.030)
#: palm frame position [m] in hdh_base
PALM_ORIGIN = (0.060, 0.0, PALM_EXTENTS[2] / 2)


@dataclass(frozen=True)
class _Joint:
    name: str
    axis: tuple[float, float, float]
    lower: float
    upper: float


@dataclass(frozen=True)
class _Finger:
    name: str
    origin: tuple[float, float, float]  # base position in hdh_base [m]
    yaw: float  # rotation about z of the finger's base frame [rad]
    roll: float  # rotation about x (after yaw) of the finger's base frame [rad]
    joints: tuple[_Joint, ...]  # at the base first, then one per link
    links: tuple[tuple[str, float], ...]  # (link suffix, length [m]) from base to tip
    n_base_joints: int  # joints located at the base (before the first link with length)


_ABD = (0.0, 0.0, 1.0)
_FLEX = (0.0, -1.0, 0.0)  # positive angle curls towards +z (the palm side)
_THUMB_YAW = -0.80
#: opposition axis of the thumb: the hand's -x axis written in the thumb's base frame (which is
#: yawed by _THUMB_YAW); a positive angle lifts the thumb out of the palm plane in front of the
#: palm, turning its flexion towards the fingers
_OPPOSE = (-round(math.cos(_THUMB_YAW), 6), round(math.sin(_THUMB_YAW), 6), 0.0)


def _long_finger(name: str, y: float, x: float, lengths: tuple[float, float, float]) -> _Finger:
    return _Finger(
        name=name,
        origin=(x, y, 0.0),
        yaw=0.0,
        roll=0.0,
        joints=(
            _Joint(f"{name}_abd", _ABD, -0.35, 0.35),
            _Joint(f"{name}_mcp", _FLEX, -0.20, 1.60),
            _Joint(f"{name}_pip", _FLEX, 0.0, 1.75),
            _Joint(f"{name}_dip", _FLEX, 0.0, 1.75),  # coupled: q_dip = q_pip
        ),
        links=(("proximal", lengths[0]), ("middle", lengths[1]), ("distal", lengths[2])),
        n_base_joints=2,
    )


FINGERS: tuple[_Finger, ...] = (
    _Finger(
        name="thumb",
        origin=(0.045, -0.040, 0.0),
        yaw=_THUMB_YAW,
        roll=0.0,
        joints=(
            _Joint("thumb_rot", _OPPOSE, -0.20, 1.70),  # opposition
            _Joint("thumb_abd", _ABD, -0.50, 0.80),
            _Joint("thumb_mcp", _FLEX, -0.20, 1.20),
            _Joint("thumb_ip", _FLEX, 0.0, 1.40),
            _Joint("thumb_dip", _FLEX, 0.0, 1.40),  # coupled: q_dip = q_ip
        ),
        links=(
            ("metacarpal", 0.045),
            ("proximal", 0.036),
            ("middle", 0.028),
            ("distal", 0.026),
        ),
        n_base_joints=2,
    ),
    _long_finger("index", -0.032, 0.110, (0.050, 0.030, 0.026)),
    _long_finger("middle", 0.0, 0.112, (0.055, 0.034, 0.027)),
    _long_finger("third", 0.032, 0.108, (0.050, 0.031, 0.026)),
)

#: (driven joint, driver joint, ratio): q[driven] = ratio * q[driver]
COUPLINGS = (
    ("thumb_dip", "thumb_ip", 1.0),
    ("index_dip", "index_pip", 1.0),
    ("middle_dip", "middle_pip", 1.0),
    ("third_dip", "third_pip", 1.0),
)


def _capsule_x(length: float, radius: float, tip: bool) -> trimesh.Trimesh:
    """A convex capsule along +x from 0 to ``length`` (a tip capsule ends exactly at length)."""
    seg = length - radius if tip else length
    mesh = trimesh.creation.capsule(height=seg, radius=radius, count=[12, 8])
    mesh.apply_translation([0.0, 0.0, seg / 2])  # z from 0 to seg (cylinder part)
    rot = trimesh.transformations.rotation_matrix(np.pi / 2, [0.0, 1.0, 0.0])  # z -> x
    mesh.apply_transform(rot)
    return mesh


def _inertial(mass: float) -> str:
    i = mass * 1e-4
    return (
        f'<inertial><mass value="{mass}"/><origin xyz="0 0 0"/>'
        f'<inertia ixx="{i}" iyy="{i}" izz="{i}" ixy="0" ixz="0" iyz="0"/></inertial>'
    )


def _link(name: str, mesh: str | None, mass: float = 0.02) -> str:
    geom = ""
    if mesh is not None:
        m = f'<geometry><mesh filename="package://graspbench_hdh/meshes/{mesh}"/></geometry>'
        geom = f"<visual>{m}</visual><collision>{m}</collision>"
    return f'  <link name="{name}">{_inertial(mass)}{geom}</link>\n'


def _joint(j: _Joint, parent: str, child: str, xyz: tuple[float, ...], rpy=(0.0, 0.0, 0.0)) -> str:
    ax = " ".join(f"{a:g}" for a in j.axis)
    return (
        f'  <joint name="{j.name}" type="revolute"><parent link="{parent}"/>'
        f'<child link="{child}"/><origin xyz="{_fmt(xyz)}" rpy="{_fmt(rpy)}"/>'
        f'<axis xyz="{ax}"/><limit lower="{j.lower}" upper="{j.upper}" effort="5" '
        f'velocity="3"/></joint>\n'
    )


def _fixed(name: str, parent: str, child: str, xyz: tuple[float, ...]) -> str:
    return (
        f'  <joint name="{name}" type="fixed"><parent link="{parent}"/><child link="{child}"/>'
        f'<origin xyz="{_fmt(xyz)}" rpy="0 0 0"/></joint>\n'
    )


def _fmt(v: tuple[float, ...]) -> str:
    return " ".join(f"{x:.6g}" for x in v)


def build() -> tuple[str, dict[str, trimesh.Trimesh]]:
    """The URDF text and the collision meshes (name -> mesh in its link frame)."""
    meshes: dict[str, trimesh.Trimesh] = {}
    palm = trimesh.creation.box(extents=PALM_EXTENTS)
    palm.apply_translation([PALM_EXTENTS[0] / 2, 0.0, 0.0])
    meshes["palm.stl"] = palm
    out = ['<?xml version="1.0"?>\n<robot name="hdh">\n']
    out.append(_link("hdh_base", "palm.stl", mass=0.4))
    out.append(_link("palm", None, mass=0.001))
    out.append(_fixed("palm_joint", "hdh_base", "palm", PALM_ORIGIN))
    for f in FINGERS:
        parent = "hdh_base"
        base_links = [f"{f.name}_base{i}" for i in range(f.n_base_joints - 1)]
        chain = base_links + [f"{f.name}_{suffix}" for suffix, _ in f.links]
        lengths = [0.0] * len(base_links) + [length for _, length in f.links]
        for i, (joint, child) in enumerate(zip(f.joints, chain, strict=True)):
            if i == 0:
                xyz: tuple[float, ...] = f.origin
                rpy: tuple[float, ...] = (f.roll, 0.0, f.yaw)
            else:
                xyz, rpy = (lengths[i - 1], 0.0, 0.0), (0.0, 0.0, 0.0)
            out.append(_joint(joint, parent, child, xyz, rpy))
            if lengths[i] > 0.0:
                is_tip = i == len(chain) - 1
                mesh_name = f"{child}.stl"
                meshes[mesh_name] = _capsule_x(lengths[i], FINGER_RADIUS, tip=is_tip)
                out.append(_link(child, mesh_name))
            else:
                out.append(_link(child, None, mass=0.005))
            parent = child
        tip = f"{f.name}_tip"
        out.append(_link(tip, None, mass=0.001))
        out.append(_fixed(f"{tip}_joint", parent, tip, (lengths[-1], 0.0, 0.0)))
    out.append("</robot>\n")
    return "".join(out), meshes


def write(directory: Path = ASSET_DIR) -> Path:
    """Write ``hdh.urdf`` and ``meshes/*.stl`` into ``directory``; returns the URDF path."""
    text, meshes = build()
    (directory / "meshes").mkdir(parents=True, exist_ok=True)
    for name, mesh in meshes.items():
        mesh.export(directory / "meshes" / name)
    path = directory / "hdh.urdf"
    path.write_text(text)
    return path


if __name__ == "__main__":  # pragma: no cover
    print(write())
