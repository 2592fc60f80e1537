"""Robot models: the hands (``hdh``, ``allegro``), Talos with a hand, and a floating hand.

Every model is a :class:`Robot` wrapping a pinocchio ``Model`` (kinematics, Jacobians) and its
collision ``GeometryModel`` (one or more geometries per link), with the names the planner needs:
fingers, touching links, fingertip frames, the palm frame and the joint groups.

Palm frame convention (all hands): ``z`` = approach direction, the palm normal pointing OUT of
the palm towards the object to grasp; ``x`` = from the wrist towards the fingers; ``y = z x x``.
The palm frame origin lies on the palm surface.

Coupled joints: pinocchio loads every joint as independent. :attr:`Robot.couplings` lists the
driven (distal) joints; :meth:`Robot.apply_couplings` sets ``q[driven] = ratio * q[driver] +
offset``. Every configuration returned by this package (``q0``, IK results, random samples) has
its couplings applied.
"""

from __future__ import annotations

import functools
import math
import sys
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from graspbench.exceptions import ModelError

ASSETS = Path(__file__).parent / "assets"
HDH_URDF = ASSETS / "graspbench_hdh" / "hdh.urdf"

FloatArray = NDArray[np.float64]


def _erd_share() -> Path:
    """``<site-packages>/cmeel.prefix/share`` holding example-robot-data's robots."""
    for base in sys.path:
        share = Path(base) / "cmeel.prefix" / "share"
        if (share / "example-robot-data" / "robots").is_dir():
            return share
    raise ModelError(
        "example-robot-data is not installed (no cmeel.prefix/share/example-robot-data on "
        "sys.path): `pip install example-robot-data` to load talos_* or allegro"
    )


def _erd(relative: str) -> Path:
    return _erd_share() / "example-robot-data" / "robots" / relative


@dataclass(frozen=True)
class Coupling:
    """A driven joint: ``q[joint] = ratio * q[driver] + offset``."""

    joint: str
    driver: str
    ratio: float = 1.0
    offset: float = 0.0


@dataclass
class Robot:
    """A robot or hand with its names, kinematics and collision geometry.

    Attributes
    ----------
    name : str
        The name given to :func:`graspbench.robots.load`.
    model, data : pinocchio.Model, pinocchio.Data
        Kinematic model and its work data (``data`` is overwritten by every call).
    geometry : pinocchio.GeometryModel
        Collision geometries attached to the model's frames.
    q0 : ndarray, shape (nq,)
        Reference configuration: the hand open (and Talos in half-sitting).
    fingers : dict[str, list[str]]
        Finger name -> its joint names, base to tip; the thumb is the first finger.
    links : dict[str, list[str]]
        Finger name -> names of its links (= pinocchio body frames) that may touch an object,
        base to tip; each has collision geometry.
    tips : dict[str, str]
        Finger name -> fingertip frame (a point at the end of the distal link).
    palm_frame : str
        The palm frame (z out of the palm = approach direction, x towards the fingers).
    palm_link : str
        The link carrying the palm's collision geometry.
    hand_base : str
        The frame where the hand is mounted (its wrist).
    arm_joints, torso_joints, hand_joints : list[str]
        Joint groups; ``torso_joints`` is ``[twist, bend]`` for Talos, empty otherwise; for the
        floating hand ``arm_joints`` are the six free palm coordinates.
    leg_joints : dict[str, list[str]]
        ``{"left": [...6], "right": [...6]}`` for Talos, empty otherwise.
    feet : dict[str, str]
        Foot sole frames (Talos only).
    couplings : list[Coupling]
        Driven joints (see module docstring).
    """

    name: str
    model: Any
    geometry: Any
    q0: FloatArray
    fingers: dict[str, list[str]]
    links: dict[str, list[str]]
    tips: dict[str, str]
    palm_frame: str
    palm_link: str
    hand_base: str
    arm_joints: list[str]
    hand_joints: list[str]
    couplings: list[Coupling]
    torso_joints: list[str] = field(default_factory=list)
    leg_joints: dict[str, list[str]] = field(default_factory=dict)
    feet: dict[str, str] = field(default_factory=dict)
    data: Any = None
    floating: bool = False
    description: str = ""

    def __post_init__(self) -> None:
        self.data = self.model.createData()
        self._frame_ids: dict[str, int] = {f.name: i for i, f in enumerate(self.model.frames)}
        self._coupling_idx = np.array(
            [
                (self.q_index(c.joint), self.q_index(c.driver), c.ratio, c.offset)
                for c in self.couplings
            ],
            dtype=float,
        ).reshape(-1, 4)
        lo, hi = self.joint_limits
        self.q0 = self.apply_couplings(np.clip(np.asarray(self.q0, dtype=float), lo, hi))

    # --- names and indices -------------------------------------------------------------------
    @property
    def nq(self) -> int:
        """Size of a configuration vector."""
        return int(self.model.nq)

    @property
    def nv(self) -> int:
        """Size of a velocity vector (columns of a Jacobian)."""
        return int(self.model.nv)

    @property
    def joint_names(self) -> list[str]:
        """Names of the model's joints (without pinocchio's ``universe``)."""
        return list(self.model.names)[1:]

    @property
    def frame_names(self) -> list[str]:
        """Names of every frame of the model."""
        return list(self._frame_ids)

    @property
    def actuated_joints(self) -> list[str]:
        """Hand joints that are not driven by a coupling."""
        driven = {c.joint for c in self.couplings}
        return [j for j in self.hand_joints if j not in driven]

    def frame_id(self, frame: str) -> int:
        """Pinocchio id of a frame; :class:`ModelError` listing frames if unknown."""
        try:
            return self._frame_ids[frame]
        except KeyError:
            raise ModelError(
                f"robot {self.name!r} has no frame {frame!r}; frames: {sorted(self._frame_ids)}"
            ) from None

    def _joint_id(self, joint: str) -> int:
        if not self.model.existJointName(joint):
            raise ModelError(
                f"robot {self.name!r} has no joint {joint!r}; joints: {self.joint_names}"
            )
        return int(self.model.getJointId(joint))

    def q_index(self, joint: str) -> int:
        """Index of a one-dof joint's coordinate in ``q``."""
        jid = self._joint_id(joint)
        if self.model.nqs[jid] != 1:
            raise ModelError(f"joint {joint!r} has {self.model.nqs[jid]} coordinates, not 1")
        return int(self.model.idx_qs[jid])

    def v_index(self, joint: str) -> int:
        """Index of a one-dof joint's velocity in ``v`` (a Jacobian column)."""
        jid = self._joint_id(joint)
        if self.model.nvs[jid] != 1:
            raise ModelError(f"joint {joint!r} has {self.model.nvs[jid]} velocities, not 1")
        return int(self.model.idx_vs[jid])

    def q_indices(self, joints: Iterable[str]) -> NDArray[np.int64]:
        """Indices in ``q`` of several one-dof joints, shape (n,)."""
        return np.array([self.q_index(j) for j in joints], dtype=np.int64)

    def v_indices(self, joints: Iterable[str]) -> NDArray[np.int64]:
        """Indices in ``v`` of several one-dof joints, shape (n,)."""
        return np.array([self.v_index(j) for j in joints], dtype=np.int64)

    @property
    def joint_limits(self) -> tuple[FloatArray, FloatArray]:
        """``(lower, upper)`` position limits, each shape (nq,) [rad or m]; +-inf if free."""
        lo = np.array(self.model.lowerPositionLimit, dtype=float)
        hi = np.array(self.model.upperPositionLimit, dtype=float)
        big = np.abs(lo) > 1e100
        lo[big] = -np.inf
        hi[np.abs(hi) > 1e100] = np.inf
        return lo, hi

    # --- configurations ------------------------------------------------------------------
    def check_q(self, q: Any) -> FloatArray:
        """``q`` as a float array of shape (nq,); :class:`ModelError` otherwise."""
        arr = np.asarray(q, dtype=float)
        if arr.shape != (self.nq,):
            raise ModelError(f"q has shape {arr.shape}; robot {self.name!r} needs ({self.nq},)")
        total = float(arr.sum())  # finite entries sum to a finite number (or overflow: look)
        if not math.isfinite(total) and not np.all(np.isfinite(arr)):
            raise ModelError(f"q has non-finite entries at {np.flatnonzero(~np.isfinite(arr))}")
        return arr

    def apply_couplings(self, q: Any) -> FloatArray:
        """A copy of ``q`` with every driven joint set from its driver."""
        out = np.array(q, dtype=float, copy=True)
        if len(self._coupling_idx):
            i, j = self._coupling_idx[:, 0].astype(int), self._coupling_idx[:, 1].astype(int)
            out[i] = self._coupling_idx[:, 2] * out[j] + self._coupling_idx[:, 3]
        return out

    def within_limits(self, q: Any, tol: float = 1e-9) -> bool:
        """True if ``q`` is inside the joint limits (up to ``tol``)."""
        lo, hi = self.joint_limits
        arr = self.check_q(q)
        return bool(np.all(arr >= lo - tol) and np.all(arr <= hi + tol))

    def clip(self, q: Any) -> FloatArray:
        """``q`` clipped to the joint limits, couplings applied."""
        lo, hi = self.joint_limits
        return self.apply_couplings(np.clip(self.check_q(q), lo, hi))

    def random_configuration(
        self, rng: np.random.Generator, joints: Iterable[str] | None = None
    ) -> FloatArray:
        """``q0`` with ``joints`` (default: arm and hand joints) drawn uniformly in limits."""
        names = list(joints) if joints is not None else self.arm_joints + self.actuated_joints
        q = self.q0.copy()
        lo, hi = self.joint_limits
        idx = self.q_indices(names)
        lo_i, hi_i = np.maximum(lo[idx], -np.pi), np.minimum(hi[idx], np.pi)
        q[idx] = rng.uniform(lo_i, hi_i)
        return self.clip(q)

    # --- kinematics ----------------------------------------------------------------------
    def fk(self, q: Any) -> Any:
        """Forward kinematics: updates and returns :attr:`data` (``oMi``, ``oMf`` for ``q``)."""
        pin.framesForwardKinematics(self.model, self.data, self.check_q(q))
        return self.data

    def frame_pose(self, q: Any, frame: str) -> FloatArray:
        """Pose of ``frame`` in the world, a homogeneous matrix of shape (4, 4) [m]."""
        fid = self.frame_id(frame)
        pin.framesForwardKinematics(self.model, self.data, self.check_q(q))
        return np.array(self.data.oMf[fid].homogeneous)

    def frame_poses(self, q: Any, frames: Iterable[str]) -> dict[str, FloatArray]:
        """Poses of several frames (one FK pass), each (4, 4)."""
        ids = [(f, self.frame_id(f)) for f in frames]
        pin.framesForwardKinematics(self.model, self.data, self.check_q(q))
        return {f: np.array(self.data.oMf[i].homogeneous) for f, i in ids}

    def frame_jacobian(self, q: Any, frame: str) -> FloatArray:
        """Jacobian of ``frame``, shape (6, nv), LOCAL_WORLD_ALIGNED.

        Rows 0-2 map ``v`` to the linear velocity [m/s] of the frame origin in world axes, rows
        3-5 to the angular velocity [rad/s] in world axes. Driven joints keep their own column:
        to move along a coupling, add the driven column times the ratio to the driver's.
        """
        fid = self.frame_id(frame)
        return np.array(
            pin.computeFrameJacobian(
                self.model, self.data, self.check_q(q), fid, pin.LOCAL_WORLD_ALIGNED
            )
        )

    def coupled_jacobian(self, jacobian: FloatArray, joints: Iterable[str]) -> FloatArray:
        """Columns of ``jacobian`` for the independent ``joints``, driven columns folded in.

        Parameters
        ----------
        jacobian : ndarray, shape (m, nv)
        joints : the independent joints (drivers); shape of the result (m, len(joints)).
        """
        names = list(joints)
        out = jacobian[:, self.v_indices(names)].copy()
        pos = {n: k for k, n in enumerate(names)}
        for c in self.couplings:
            if c.driver in pos:
                out[:, pos[c.driver]] += c.ratio * jacobian[:, self.v_index(c.joint)]
        return out

    def integrate(self, q: Any, v: Any) -> FloatArray:
        """``q (+) v`` on the configuration manifold (free-flyer quaternions handled)."""
        return np.array(pin.integrate(self.model, self.check_q(q), np.asarray(v, dtype=float)))

    def floating_q(self, palm_pose: Any, q: Any = None) -> FloatArray:
        """For ``floating_hdh``: ``q`` (default ``q0``) with the palm placed at ``palm_pose``.

        The six coordinates are x, y, z [m] and roll, pitch, yaw [rad] with the palm rotation
        ``Rx(roll) Ry(pitch) Rz(yaw)``; exact, no IK.
        """
        if not self.floating:
            raise ModelError(f"robot {self.name!r} is not floating; use ik.arm_ik")
        from scipy.spatial.transform import Rotation

        from graspbench.robots.collision import check_pose

        pose = check_pose(palm_pose)
        out = self.check_q(self.q0 if q is None else q).copy()
        idx = self.q_indices(self.arm_joints)
        out[idx[:3]] = pose[:3, 3]
        out[idx[3:]] = Rotation.from_matrix(pose[:3, :3]).as_euler("XYZ")
        return out

    def finger_of(self, link_or_joint: str) -> str:
        """Finger owning a link, tip frame or joint; :class:`ModelError` if none."""
        for finger, joints in self.fingers.items():
            if link_or_joint in joints or link_or_joint in self.links[finger]:
                return finger
            if self.tips[finger] == link_or_joint:
                return finger
        raise ModelError(
            f"{link_or_joint!r} belongs to no finger of {self.name!r}; links: {self.links}"
        )

    # --- collision -----------------------------------------------------------------------
    def collision_geometries(self, q: Any, links: Iterable[str] | None = None) -> list[Any]:
        """Collision geometry of every link (or of ``links``) placed at ``q``.

        Returns a list of :class:`graspbench.robots.collision.LinkGeometry` (link name, trimesh
        in the link frame, world pose (4, 4), and a ready python-fcl object at that pose).
        """
        from graspbench.robots.collision import link_geometries

        return link_geometries(self, q, links)

    def summary(self) -> dict[str, Any]:
        """Counts and sizes for ``graspbench models``."""
        return {
            "name": self.name,
            "nq": self.nq,
            "nv": self.nv,
            "hand_joints": len(self.hand_joints),
            "actuated_hand_joints": len(self.actuated_joints),
            "arm_joints": len(self.arm_joints),
            "torso_joints": len(self.torso_joints),
            "leg_joints": sum(len(v) for v in self.leg_joints.values()),
            "fingers": {f: len(j) for f, j in self.fingers.items()},
            "geometries": len(self.geometry.geometryObjects),
            "description": self.description,
        }


# --- builders ----------------------------------------------------------------------------
def _build_urdf(path: Path, package_dirs: list[str], root: Any = None) -> tuple[Any, Any]:
    try:
        if root is None:
            model = pin.buildModelFromUrdf(str(path))
        else:
            model = pin.buildModelFromUrdf(str(path), root)
        geom = pin.buildGeomFromUrdf(
            model, str(path), pin.GeometryType.COLLISION, package_dirs=package_dirs
        )
    except (RuntimeError, ValueError, OSError) as error:
        raise ModelError(f"could not load URDF {path}: {error}") from error
    return model, geom


_HDH_FINGERS = ("thumb", "index", "middle", "third")


def _hdh_parts() -> dict[str, Any]:
    from graspbench.robots import hdh_urdf as h

    fingers = {f.name: [j.name for j in f.joints] for f in h.FINGERS}
    links = {f.name: [f"{f.name}_{s}" for s, _ in f.links] for f in h.FINGERS}
    return {
        "fingers": {k: fingers[k] for k in _HDH_FINGERS},
        "links": {k: links[k] for k in _HDH_FINGERS},
        "tips": {k: f"{k}_tip" for k in _HDH_FINGERS},
        "couplings": [Coupling(d, s, r) for d, s, r in h.COUPLINGS],
        "palm_frame": "palm",
        "palm_link": "hdh_base",
        "hand_base": "hdh_base",
    }


def _allegro_parts() -> dict[str, Any]:
    groups = {"index": 0, "middle": 4, "third": 8, "thumb": 12}
    order = ("thumb", "index", "middle", "third")
    fingers = {f: [f"joint_{groups[f] + k}.0" for k in range(4)] for f in order}
    tips = {f: f"link_{groups[f] + 3}.0_tip" for f in order}
    # the fingertip spheres hang on the tip frames, so the tips are touching links too
    links = {f: [f"link_{groups[f] + k}.0" for k in range(4)] + [tips[f]] for f in order}
    return {
        "fingers": fingers,
        "links": links,
        "tips": tips,
        "couplings": [],
        "palm_frame": "palm",
        "palm_link": "palm_link",
        "hand_base": "palm_link",
    }


#: palm frame of the allegro hand in its palm_link: z (out of the palm) = +x of palm_link,
#: x (towards the fingers) = +z of palm_link, on the palm surface
_ALLEGRO_PALM = pin.SE3(
    np.array([[0.0, 0.0, 1.0], [0.0, -1.0, 0.0], [1.0, 0.0, 0.0]]),
    np.array([0.0035, 0.0, -0.045]),
)


def _load_hand(name: str) -> tuple[Any, Any, dict[str, Any]]:
    if name == "hdh":
        model, geom = _build_urdf(HDH_URDF, [str(ASSETS)])
        return model, geom, _hdh_parts()
    urdf = _erd("allegro_hand_description/urdf/allegro_right_hand.urdf")
    model, geom = _build_urdf(urdf, [str(_erd_share())])
    parent = model.frames[model.getFrameId("palm_link")]
    model.addFrame(
        pin.Frame(
            "palm",
            parent.parentJoint,
            model.getFrameId("palm_link"),
            _ALLEGRO_PALM,
            pin.FrameType.OP_FRAME,
        )
    )
    return model, geom, _allegro_parts()


def _hand_robot(name: str) -> Robot:
    model, geom, parts = _load_hand(name)
    hand_joints = [j for f in parts["fingers"].values() for j in f]
    desc = {
        "hdh": "seed's 4-finger hand (thumb 5 joints, 3 fingers x 4, distal coupled), ~1.2x human",
        "allegro": "Allegro right hand (example-robot-data): 4 fingers x 4 joints",
    }[name]
    return Robot(
        name=name,
        model=model,
        geometry=geom,
        q0=np.array(pin.neutral(model)),
        arm_joints=[],
        hand_joints=hand_joints,
        description=desc,
        **parts,
    )


FLOAT_JOINTS = ("float_x", "float_y", "float_z", "float_roll", "float_pitch", "float_yaw")


def _floating_urdf(palm_in_base: pin.SE3) -> str:
    """The hdh URDF with six free coordinates in front: x, y, z [m], then roll, pitch, yaw [rad]."""
    text = HDH_URDF.read_text()
    head, body = text.split('<robot name="hdh">\n', 1)
    chain = []
    parent = "float_world"
    chain.append(f'  <link name="{parent}"/>\n')
    axes = ("1 0 0", "0 1 0", "0 0 1", "1 0 0", "0 1 0", "0 0 1")
    for k, (joint, axis) in enumerate(zip(FLOAT_JOINTS, axes, strict=True)):
        kind, lim = ("prismatic", 3.0) if k < 3 else ("revolute", 2 * np.pi)
        child = f"{joint}_link"
        chain.append(
            f'  <link name="{child}"><inertial><mass value="0.001"/><origin xyz="0 0 0"/>'
            '<inertia ixx="1e-7" iyy="1e-7" izz="1e-7" ixy="0" ixz="0" iyz="0"/></inertial>'
            "</link>\n"
            f'  <joint name="{joint}" type="{kind}"><parent link="{parent}"/>'
            f'<child link="{child}"/><origin xyz="0 0 0" rpy="0 0 0"/><axis xyz="{axis}"/>'
            f'<limit lower="{-lim}" upper="{lim}" effort="100" velocity="1"/></joint>\n'
        )
        parent = child
    base = palm_in_base.inverse()
    rpy = pin.rpy.matrixToRpy(base.rotation)
    xyz = " ".join(f"{v:.9g}" for v in base.translation)
    rpy_s = " ".join(f"{v:.9g}" for v in rpy)
    chain.append(
        f'  <joint name="float_mount" type="fixed"><parent link="{parent}"/>'
        f'<child link="hdh_base"/><origin xyz="{xyz}" rpy="{rpy_s}"/></joint>\n'
    )
    return head + '<robot name="floating_hdh">\n' + "".join(chain) + body


def _floating_hdh() -> Robot:
    import tempfile

    from graspbench.robots import hdh_urdf as h

    palm = pin.SE3(np.eye(3), np.array(h.PALM_ORIGIN))
    with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as fh:
        fh.write(_floating_urdf(palm))
        path = Path(fh.name)
    try:
        model, geom = _build_urdf(path, [str(ASSETS)])
    finally:
        path.unlink(missing_ok=True)
    parts = _hdh_parts()
    return Robot(
        name="floating_hdh",
        model=model,
        geometry=geom,
        q0=np.array(pin.neutral(model)),
        arm_joints=list(FLOAT_JOINTS),
        hand_joints=[j for f in parts["fingers"].values() for j in f],
        floating=True,
        description="hdh with its palm pose as 6 free coordinates (x y z roll pitch yaw)",
        **parts,
    )


_TALOS_TORSO = ["torso_1_joint", "torso_2_joint"]
_TALOS_ARM = [f"arm_right_{k}_joint" for k in range(1, 8)]
_TALOS_LEGS = {side: [f"leg_{side}_{k}_joint" for k in range(1, 7)] for side in ("left", "right")}


def _half_sitting(model: Any) -> FloatArray:
    """Talos' SRDF half_sitting pose (joints missing from the SRDF stay neutral)."""
    import xml.etree.ElementTree as ET

    q = np.array(pin.neutral(model))
    root = ET.parse(_erd("talos_data/srdf/talos.srdf")).getroot()
    for state in root.iter("group_state"):
        if state.get("name") != "half_sitting":
            continue
        for j in state.iter("joint"):
            name = j.get("name", "")
            vals = np.array([float(v) for v in (j.get("value") or "").split()])
            if not model.existJointName(name):
                continue
            jid = model.getJointId(name)
            iq, nq = model.idx_qs[jid], model.nqs[jid]
            if len(vals) == nq:
                q[iq : iq + nq] = vals
    return q


#: the tool flange of Talos' right wrist: 6.37 cm below arm_right_7_link (its -z)
_FLANGE = 0.0637
#: how far past the flange (along the fingers) each hand's base frame sits [m]. hdh: at the
#: flange (the wrist's force-sensor mesh reaches 1.7 cm further and overlaps the palm's first
#: 6 mm in depth; the two are adjacent links, so self-collision ignores the pair). allegro: its
#: palm_link is at the finger end of its 9.5 cm palm box, so the box is moved past the wrist.
_MOUNT_GAP = {"hdh": 0.0, "allegro": 0.115}


def _mount_rotation(hand: str) -> FloatArray:
    """Rotation of the hand base in arm_right_7_link.

    Hand axes: x = fingers, z = palm normal. Fingers along the link's -z, palm normal along
    the link's +y or -y chosen so that the palm faces the body in half-sitting.
    """
    x_h, z_h = np.array([0.0, 0.0, -1.0]), np.array([0.0, 1.0, 0.0])
    y_h = np.cross(z_h, x_h)
    palm_axes = np.column_stack([x_h, y_h, z_h])  # palm-convention axes in the link
    if hand == "hdh":  # the hdh base has the palm frame's axes
        return palm_axes
    return palm_axes @ _ALLEGRO_PALM.rotation.T  # allegro: palm_link = palm axes * palm^-1


def _talos(hand: str) -> Robot:
    urdf = _erd("talos_data/robots/talos_reduced.urdf")
    share = str(_erd_share())
    body, body_geom = _build_urdf(urdf, [share], pin.JointModelFreeFlyer())
    q_ref = _half_sitting(body)
    locked = [body.getJointId(n) for n in ("gripper_left_joint", "gripper_right_joint")]
    body, body_geom = pin.buildReducedModel(body, body_geom, locked, q_ref)
    names = [str(g.name) for g in body_geom.geometryObjects]
    for gname in names:
        if gname.startswith("gripper_right"):
            body_geom.removeGeometryObject(gname)
    q_body = _half_sitting(body)
    hand_model, hand_geom, parts = _load_hand(hand)
    mount = pin.SE3(_mount_rotation(hand), np.array([0.0, 0.0, -_FLANGE - _MOUNT_GAP[hand]]))
    wrist = body.getFrameId("arm_right_7_link")
    try:
        model, geom = pin.appendModel(body, hand_model, body_geom, hand_geom, wrist, mount)
    except (RuntimeError, ValueError) as error:
        raise ModelError(f"could not mount {hand} on Talos: {error}") from error
    q0 = np.array(pin.neutral(model))
    for jid in range(1, body.njoints):
        name = body.names[jid]
        j2 = model.getJointId(name)
        n = body.nqs[jid]
        i_new, i_old = model.idx_qs[j2], body.idx_qs[jid]
        q0[i_new : i_new + n] = q_body[i_old : i_old + n]
    hand_joints = [j for f in parts["fingers"].values() for j in f]
    return Robot(
        name=f"talos_{hand}",
        model=model,
        geometry=geom,
        q0=q0,
        arm_joints=list(_TALOS_ARM),
        torso_joints=list(_TALOS_TORSO),
        leg_joints={k: list(v) for k, v in _TALOS_LEGS.items()},
        feet={"left": "left_sole_link", "right": "right_sole_link"},
        hand_joints=hand_joints,
        description=f"Talos (example-robot-data) in half-sitting, {hand} at the right wrist",
        **parts,
    )


_BUILDERS = {
    "hdh": lambda: _hand_robot("hdh"),
    "allegro": lambda: _hand_robot("allegro"),
    "talos_hdh": lambda: _talos("hdh"),
    "talos_allegro": lambda: _talos("allegro"),
    "floating_hdh": _floating_hdh,
}


def available() -> list[str]:
    """Names accepted by :func:`load`."""
    return list(_BUILDERS)


@functools.cache
def _cached(name: str) -> Robot:
    return _BUILDERS[name]()


def load(name: str) -> Robot:
    """Load a robot by name (``hdh``, ``allegro``, ``talos_hdh``, ``talos_allegro``, ...).

    The model is built once per process and a fresh :class:`Robot` (own ``data``) is returned
    on each call. An unknown name raises :class:`ModelError` listing the available names.
    """
    if not isinstance(name, str) or name not in _BUILDERS:
        raise ModelError(f"unknown robot {name!r}; available: {available()}")
    base = _cached(name)
    robot = Robot(
        name=base.name,
        model=base.model,
        geometry=base.geometry,
        q0=base.q0.copy(),
        fingers={k: list(v) for k, v in base.fingers.items()},
        links={k: list(v) for k, v in base.links.items()},
        tips=dict(base.tips),
        palm_frame=base.palm_frame,
        palm_link=base.palm_link,
        hand_base=base.hand_base,
        arm_joints=list(base.arm_joints),
        hand_joints=list(base.hand_joints),
        couplings=list(base.couplings),
        torso_joints=list(base.torso_joints),
        leg_joints={k: list(v) for k, v in base.leg_joints.items()},
        feet=dict(base.feet),
        floating=base.floating,
        description=base.description,
    )
    return robot
