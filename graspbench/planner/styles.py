"""Grasp styles: reference postures with their grasping rectangular convexes (seed sec. 3.1).

A style (``fingertip3``, ``fingertip4``, ``envelope4``, ``envelope3`` or ``pinch4``, each
``-small``, ``-mid`` or ``-large``; the fingertip kinds also ``-xlarge`` and ``-xxlarge``,
:data:`WIDE_SIZES`) is a reference posture of the hand with

- the finger links that touch the object, each with the joint assigned to it (closed by small
  steps until the link touches, sec. 3.5) and the sign of the closing motion;
- three grasping rectangular convexes (GRC) in the palm frame: ``max`` (the largest box the
  fingers can hold without hitting it), ``min`` and ``des`` (the smallest and the desired box);
- the approach vector (an outer normal of the GRC, in the palm frame: the palm's ``z``);
- the range of object mass the style may hold [kg] (eq. 4-5).

The data live in ``data/<hand>_styles.yaml``. For the ``hdh`` hand the file is DERIVED from the
hand's geometry by :func:`derive_styles` (``python -m graspbench.planner.styles`` rewrites it):
each posture is solved by least squares so that the contact links lie on a reference cylinder of
diameter ``D`` (axis along the palm's ``y``, the fingers' spread direction), and the GRC edges are
measured by forward kinematics. An envelope's cylinder axis (GRCdes's centre) is where its
posture wraps it: moved from its spec's ``x`` into the hand until every finger's solved posture
has its contact links within the closing's contact distance of the cylinder and its other
links clear of it (:func:`_derive_one`); the fingers' proximal and distal links, coupled 1:1 at
PIP and DIP, cannot both touch a cylinder farther out without the middle link meeting it first.

- ``x`` (the thumb-finger opposition): ``D`` at the reference posture; ``max`` / ``min`` add the
  change of the thumb-to-fingertip distance along ``x`` when the assigned joints are opened by
  :data:`OPEN` / closed by :data:`CLOSE` [rad];
- ``y`` (spread): ``des`` spans the finger contacts plus two link radii, ``min`` plus one (every
  finger must find the object), ``max`` is :data:`OPEN_SIDE` (nothing limits it);
- ``z`` (along the approach): ``des = D``; ``min`` 1 cm; ``max`` from the palm surface out to
  :data:`OPEN_SIDE` (the box is open on the side away from the palm).

``pinch4`` (our kind, :func:`_derive_pinch`) is the flat pinch this hand makes on a box too
heavy for its fingertip styles: its reference shape is a box, not a cylinder. The thumb's
distal link presses one flat face and the three fingers' distal links the opposite face, all at
one depth below the palm, the fingers reaching over the near face's edge (their first links are
15 mm behind the palm surface and 50 mm long, so a finger laid along a face would meet it with
its middle link first). Its mass limit is measured, not set: the weight its reference contacts
hold along the approach at the seed's friction and fmax (:func:`max_held_mass`); and because a
pinch holds by friction alone, Algorithm 1 accepts a pinch grasp only where the contacts it
found hold the object's weight (:data:`WEIGHT_CHECKED_KINDS`).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache
from itertools import product
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from numpy.typing import NDArray

from graspbench.exceptions import ConfigError

FloatArray = NDArray[np.float64]

DATA = Path(__file__).parent / "data"
KINDS = ("fingertip3", "fingertip4", "envelope4", "envelope3", "pinch4")
#: the family of each kind (how a failure message names the styles a weighed round searched)
FAMILY = {"fingertip3": "fingertip", "fingertip4": "fingertip", "envelope4": "envelope",
          "envelope3": "envelope", "pinch4": "pinch"}  # fmt: skip
#: the seed's three kinds (sec. 3.1); in its three sizes (:data:`SIZES`) they are the seed's nine
#: styles (:func:`is_seed`), and every other style is offered only after them
SEED_KINDS = ("fingertip3", "fingertip4", "envelope4")
#: the seed's three sizes of every kind (sec. 4.1: nine reference postures)
SIZES = ("small", "mid", "large")
#: our wider sizes of the fingertip kinds (reference diameters 80 and 95 mm, where the seed's
#: largest is 55 mm): for bodies wider than an envelope wraps (80 mm), light enough for
#: fingertips or weighed above the range (:func:`~graspbench.planner.selection.heavier_fingertips`).
#: Not the seed's styles (:func:`is_seed`): offered in the round after them
WIDE_SIZES = ("xlarge", "xxlarge")
#: the sizes each kind comes in
SIZES_OF = {k: SIZES + WIDE_SIZES if k.startswith("fingertip") else SIZES for k in KINDS}
#: opening [rad] of the assigned joints that measures GRCmax
OPEN = 0.4
#: closing [rad] of the assigned joints that measures GRCmin
CLOSE = 0.3
#: extent [m] of GRCmax along the directions the hand does not bound
OPEN_SIDE = 0.30
#: angle [rad] round the reference cylinder (0: the fingertips' side, pi/2: away from the palm)
#: where the envelope's thumb tip is put; its middle links then lie along the cylinder
THUMB_WRAP = np.radians(160.0)
#: clearance [m] between the palm surface and GRCmax
PALM_CLEARANCE = 0.005
#: least gap [m] between a finger link that is not adjacent to the palm and the palm box in a
#: reference posture (the hand must not collide with itself)
PALM_GAP = 0.006
#: gap [m] between a pinch finger's non-contact links and the reference box (the contact link
#: touches first when closing), and between a heavy pinch's end spheres and the far side of the
#: round section it grips (:func:`pinch_max_tilt`, where a lying object meets its support)
WRAP_GAP = 0.004
#: clearance [m] of an envelope finger's middle link from the reference cylinder while its
#: proximal and distal links touch it: the closing's contact distance (the scenario's
#: ``planner.threshold``), so the middle link stays clear wherever within it the contacts stop.
#: (WRAP_GAP cannot hold there: the middle link starts at the PIP knuckle, which stands only
#: 1-3 mm off a cylinder the proximal link touches, 12-17 mm before its end)
WRAP_CLEAR = 0.001
#: how far [m] a solved envelope finger's contact links may be off the cylinder (either way)
#: for the posture to count as wrapping it (its middle link clear of it): the closing's
#: contact distance, within which a closing link counts as touching
WRAP_TOL = 0.001
#: the envelope's cylinder axis is moved from its _SPECS x into the hand (towards the palm, -x)
#: by steps of WRAP_SHIFT_STEP [m], at most WRAP_SHIFT_MAX [m], until every finger wraps it
WRAP_SHIFT_STEP = 0.001
WRAP_SHIFT_MAX = 0.03


@dataclass(frozen=True)
class GRC:
    """A grasping rectangular convex in the palm frame.

    Attributes
    ----------
    center : (3,) box centre in the palm frame [m].
    rotation : (3, 3) box axes in the palm frame (columns).
    edges : (3,) edge lengths along those axes [m] (x: opposition, y: spread, z: approach).
    """

    center: FloatArray
    rotation: FloatArray
    edges: FloatArray

    @property
    def pose(self) -> FloatArray:
        """(4, 4) pose of the box in the palm frame."""
        out = np.eye(4)
        out[:3, :3] = self.rotation
        out[:3, 3] = self.center
        return out


@dataclass(frozen=True)
class StyleContact:
    """One contact link of a style.

    Attributes
    ----------
    finger : finger name.
    link : link (body frame) that touches the object.
    joint : the joint assigned to the link, closed until the link touches.
    direction : +1 or -1, the sign of the joint motion that closes the link onto the object.
    """

    finger: str
    link: str
    joint: str
    direction: float


@dataclass(frozen=True)
class GraspStyle:
    """A reference grasp of one hand (see the module docstring).

    Attributes
    ----------
    name : ``"<kind>-<size>"``.
    kind, size : one of :data:`KINDS`, one of :data:`SIZES`.
    hand : the hand the posture belongs to.
    fingers : fingers used, thumb first.
    contacts : the contact links.
    posture : joint name -> reference angle [rad] (hand joints only, couplings applied).
    grc_max, grc_min, grc_des : the three GRCs.
    approach : (3,) approach vector in the palm frame (unit).
    mass_min, mass_max : admissible object mass [kg].
    diameter : diameter of the reference cylinder the posture was solved for [m] (a pinch:
        the separation of its reference box's two faces).
    """

    name: str
    kind: str
    size: str
    hand: str
    fingers: tuple[str, ...]
    contacts: tuple[StyleContact, ...]
    posture: dict[str, float]
    grc_max: GRC
    grc_min: GRC
    grc_des: GRC
    approach: FloatArray
    mass_min: float
    mass_max: float
    diameter: float

    def to_dict(self) -> dict[str, Any]:
        """Plain-Python form (the YAML record)."""

        def grc(g: GRC) -> dict[str, Any]:
            return {
                "center": [round(float(x), 5) for x in g.center],
                "edges": [round(float(x), 5) for x in g.edges],
            }

        return {
            "kind": self.kind,
            "size": self.size,
            "fingers": list(self.fingers),
            "diameter": round(self.diameter, 5),
            "contacts": [
                {"finger": c.finger, "link": c.link, "joint": c.joint, "direction": c.direction}
                for c in self.contacts
            ],
            "posture": {k: round(float(v), 5) for k, v in self.posture.items()},
            "grc": {"max": grc(self.grc_max), "min": grc(self.grc_min), "des": grc(self.grc_des)},
            "approach": [float(x) for x in self.approach],
            "mass": [self.mass_min, self.mass_max],
        }


def _vec(value: Any, where: str, n: int = 3) -> FloatArray:
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise ConfigError(f"{where}: expected {n} numbers, got {value!r}") from error
    if arr.shape != (n,) or not np.isfinite(arr).all():
        raise ConfigError(f"{where}: expected {n} finite numbers, got {value!r}")
    return arr


def style_from_dict(name: str, hand: str, rec: dict[str, Any], where: str) -> GraspStyle:
    """One style from its YAML record; :class:`ConfigError` naming the key if it is bad."""
    try:
        kind, size = str(rec["kind"]), str(rec["size"])
        if kind not in KINDS or size not in SIZES_OF[kind]:
            raise ConfigError(
                f"{where}.{name}: kind/size {kind!r}/{size!r} not in {KINDS} / that kind's sizes"
                f" {SIZES_OF.get(kind, SIZES)}"
            )
        grcs = {}
        for key in ("max", "min", "des"):
            g = rec["grc"][key]
            edges = _vec(g["edges"], f"{where}.{name}.grc.{key}.edges")
            if np.any(edges <= 0):
                raise ConfigError(f"{where}.{name}.grc.{key}.edges: must be > 0, got {edges}")
            grcs[key] = GRC(_vec(g["center"], f"{where}.{name}.grc.{key}.center"), np.eye(3), edges)
        approach = _vec(rec["approach"], f"{where}.{name}.approach")
        mass = _vec(rec["mass"], f"{where}.{name}.mass", 2)
        contacts = tuple(
            StyleContact(str(c["finger"]), str(c["link"]), str(c["joint"]), float(c["direction"]))
            for c in rec["contacts"]
        )
    except KeyError as error:
        raise ConfigError(f"{where}.{name}: missing key {error.args[0]!r}") from None
    return GraspStyle(
        name=name,
        kind=kind,
        size=size,
        hand=hand,
        fingers=tuple(rec["fingers"]),
        contacts=contacts,
        posture={str(k): float(v) for k, v in rec["posture"].items()},
        grc_max=grcs["max"],
        grc_min=grcs["min"],
        grc_des=grcs["des"],
        approach=approach / np.linalg.norm(approach),
        mass_min=float(mass[0]),
        mass_max=float(mass[1]),
        diameter=float(rec.get("diameter", 0.0)),
    )


@cache
def _load_cached(hand: str) -> tuple[GraspStyle, ...]:
    path = DATA / f"{hand}_styles.yaml"
    if not path.is_file():
        known = sorted(p.name.removesuffix("_styles.yaml") for p in DATA.glob("*_styles.yaml"))
        raise ConfigError(f"no grasp styles for hand {hand!r}; hands with styles: {known}")
    # libyaml's safe loader where PyYAML has it (about 9x faster on this file), the same document
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    doc = yaml.load(path.read_text(), Loader=loader)
    return tuple(style_from_dict(name, hand, rec, path.name) for name, rec in doc["styles"].items())


def load_styles(hand: str = "hdh", names: list[str] | None = None) -> list[GraspStyle]:
    """The grasp styles of a hand (all, or those named), in file order."""
    styles = list(_load_cached(hand))
    if names is None:
        return styles
    by_name = {s.name: s for s in styles}
    unknown = [n for n in names if n not in by_name]
    if unknown:
        raise ConfigError(f"unknown grasp style(s) {unknown}; styles of {hand!r}: {list(by_name)}")
    return [by_name[n] for n in names]


def is_seed(style: GraspStyle) -> bool:
    """Whether ``style`` is one of the seed's nine reference postures (its kinds and sizes)."""
    return style.kind in SEED_KINDS and style.size in SIZES


# --- derivation from the hand geometry ---------------------------------------------------------

#: (kind, size) -> (reference diameter D [m], x of the far contacts (fingertip) or the
#: outermost x of the cylinder axis (envelope: moved in until the posture wraps it,
#: :func:`_derive_one`) [m], z of the contact plane (fingertip) or clearance between the
#: cylinder and the palm (envelope) [m], thumb contact y [m], mass range [kg]). A fingertip
#: thumb opposes the centroid of its fingers (y = 0 for four fingers, between the index and the
#: middle for three): the normal forces then balance about the spread axis, which eq. (10)'s
#: ellipsoids, centred at fmax along each normal, demand.
_SPECS: dict[tuple[str, str], tuple[float, float, float, float, tuple[float, float]]] = {
    ("fingertip3", "small"): (0.030, 0.100, 0.07, -0.016, (0.0, 0.25)),
    ("fingertip3", "mid"): (0.045, 0.105, 0.07, -0.016, (0.0, 0.25)),
    ("fingertip3", "large"): (0.055, 0.115, 0.065, -0.016, (0.0, 0.25)),
    ("fingertip4", "small"): (0.030, 0.100, 0.07, 0.0, (0.0, 0.30)),
    ("fingertip4", "mid"): (0.045, 0.105, 0.07, 0.0, (0.0, 0.30)),
    ("fingertip4", "large"): (0.055, 0.115, 0.065, 0.0, (0.0, 0.30)),
    # our wide sizes (WIDE_SIZES): the large size's contact plane, thumb and mass range, the far
    # contacts moved out with the diameter
    ("fingertip3", "xlarge"): (0.080, 0.130, 0.065, -0.016, (0.0, 0.25)),
    ("fingertip3", "xxlarge"): (0.095, 0.140, 0.065, -0.016, (0.0, 0.25)),
    ("fingertip4", "xlarge"): (0.080, 0.130, 0.065, 0.0, (0.0, 0.30)),
    ("fingertip4", "xxlarge"): (0.095, 0.140, 0.065, 0.0, (0.0, 0.30)),
    ("envelope4", "small"): (0.050, 0.07, 0.006, -0.03, (0.20, 1.5)),
    ("envelope4", "mid"): (0.065, 0.07, 0.006, -0.03, (0.20, 1.5)),
    ("envelope4", "large"): (0.080, 0.07, 0.006, -0.03, (0.20, 1.5)),
    # the seed's envelope without the third finger (a three-finger wrap: thumb, index, middle;
    # the same posture, thumb and links, so the same derivation): for objects narrower than the
    # four fingers' spread (GRCmin's spread edge 0.074 m). Mass: from 0.2 kg as the seed's
    # envelope (lighter objects go to the fingertip styles), up to the envelope4's 1.5 kg
    # scaled by its contact links at the same fmax, 5 of 7: 1.07 kg.
    ("envelope3", "small"): (0.050, 0.07, 0.006, -0.03, (0.20, 1.07)),
    ("envelope3", "mid"): (0.065, 0.07, 0.006, -0.03, (0.20, 1.07)),
    ("envelope3", "large"): (0.080, 0.07, 0.006, -0.03, (0.20, 1.07)),
}
_FINGER_Y = {"index": -0.032, "middle": 0.0, "third": 0.032}
#: why each kind's mass range [kg] is what it is (written into the styles file)
MASS_BASIS = {
    "fingertip3": "0-0.25 kg: the seed's setting (its 0.15 kg can plans fingertip3/4)",
    "fingertip4": "0-0.30 kg: the seed's setting (its 0.35 kg can plans envelope4)",
    "envelope4": "0.20-1.5 kg: the seed's setting (its 0.35 kg can and 0.5 kg bottle plan it)",
    "envelope3": "0.20-1.07 kg: from 0.2 kg as envelope4 (lighter objects take the fingertip"
    " styles); up to envelope4's 1.5 kg scaled by the contact links that carry the load at the"
    " same fmax each, 5 of 7",
    "pinch4": "0 up to the weight its reference contacts hold along the approach (the object"
    " hanging below the palm) at friction 0.5 and fmax 5 N, measured by max_held_mass for each"
    " size: one thumb contact caps the squeeze at fmax, so friction on the two faces carries at"
    " most 2 mu fmax = 5 N (0.51 kg), less where the thumb and fingers touch at unequal depths;"
    " Algorithm 1 also checks the weight at each grasp found (WEIGHT_CHECKED_KINDS)",
}


def _segment_box_gaps(points: FloatArray, centre: FloatArray, half: FloatArray) -> FloatArray:
    """Signed distances [m] from the segments between consecutive ``points`` to a box.

    ``points`` (n, 3), the box axis-aligned (centre, half extents, all in one frame); each
    segment is sampled at 11 points; (n - 1,) distances, negative inside.
    """
    along = np.linspace(0.0, 1.0, 11)[None, :, None]
    a, b = points[:-1, None, :], points[1:, None, :]
    e = np.abs(a + along * (b - a) - centre) - half
    sdf = np.sqrt((np.maximum(e, 0.0) ** 2).sum(axis=2)) + np.minimum(e.max(axis=2), 0.0)
    return np.asarray(sdf.min(axis=1))


def _opening_grcs(
    robot: Any,
    q: FloatArray,
    contacts: Sequence[StyleContact],
    opposition: Callable[[FloatArray], float],
    des: GRC,
    width_min: float,
) -> tuple[GRC, GRC]:
    """GRCmax and GRCmin of a style from its reference posture ``q`` (forward kinematics).

    Every contact's joint is opened by :data:`OPEN` (closed by :data:`CLOSE`) against its
    closing direction, within its limits; the opposition measured by ``opposition`` then grows
    (shrinks) from GRCdes's by as much. GRCmax: that opening along x, :data:`OPEN_SIDE` across,
    centred :data:`PALM_CLEARANCE` + half of it out from the palm; GRCmin: the closed opposition
    (at least 5 mm) x ``width_min`` x 1 cm, at GRCdes's centre across and out.
    """
    lo, hi = robot.joint_limits

    def moved(delta: float) -> FloatArray:
        qq = q.copy()
        for c in contacts:
            i = robot.q_index(c.joint)
            qq[i] = np.clip(q[i] + c.direction * delta, lo[i], hi[i])
        return robot.apply_couplings(qq)

    d_ref, ref = float(des.edges[0]), opposition(q)
    ex_max = d_ref + opposition(moved(-OPEN)) - ref
    ex_min = max(d_ref + opposition(moved(CLOSE)) - ref, 0.005)
    cx, cy, cz = des.center
    grc_max = GRC(np.array([cx, 0.0, PALM_CLEARANCE + OPEN_SIDE / 2]), np.eye(3),
                  np.array([ex_max, OPEN_SIDE, OPEN_SIDE]))  # fmt: skip
    grc_min = GRC(np.array([cx, cy, cz]), np.eye(3), np.array([ex_min, width_min, 0.01]))
    return grc_max, grc_min


def _derive_one(
    robot: Any, kind: str, size: str, solved: dict[bytes, FloatArray] | None = None
) -> GraspStyle:  # pragma: no cover - offline
    """One style; ``solved`` memoises each finger's least-squares solution by its problem.

    A finger's problem (its joints, target, cylinder and kind) is the same in ``envelope4`` and
    ``envelope3`` of one size, so the memo solves it once.

    An envelope's postures are solved for the cylinder axis at the spec's ``x``, then at
    :data:`WRAP_SHIFT_STEP` steps into the hand (towards the palm), and the first axis at which
    every finger's solution wraps it is kept (GRCdes's centre): contact links within
    :data:`WRAP_TOL` of the cylinder (the link capsules' gaps, the distal capsule ending at its
    end sphere), the other links clear of it. Why: a finger's residual asks its proximal and
    distal links on the cylinder and its middle link :data:`WRAP_CLEAR` off; with the axis at
    70 mm the tangent from the MCP meets the 50 mm proximal link 36-42 mm out, the PIP knuckle
    stands 0.9-2.7 mm off the cylinder, and with PIP and DIP coupled 1:1 the middle link meets
    the cylinder before the distal link does: the least squares left the proximal links
    3.9-4.6 mm off, and Algorithm 1's closing at GRCdes's centre did not close the outer fingers
    (docs/planner.md, 2026-12-23). Deeper in the hand the tangent point moves in along the
    proximal link and the PIP knuckle stands farther off. :class:`RuntimeError` when no axis
    within :data:`WRAP_SHIFT_MAX` is wrapped.
    """
    import pinocchio as pin
    from scipy.optimize import least_squares

    from graspbench.robots.hdh_urdf import FINGER_RADIUS as r

    d_ref, x_far, z_axis, thumb_y, mass = _SPECS[(kind, size)]
    envelope = kind in ENVELOPE_KINDS
    three = kind in ("fingertip3", "envelope3")
    fingers = ("thumb", "index", "middle") if three else tuple(robot.fingers)
    solved = {} if solved is None else solved
    radius = d_ref / 2
    # fingertip: the far-side finger tips touch at x_far, the thumb tip at x_far - D, in the plane
    # z = 0.045; envelope: links around a cylinder resting PALM_CLEARANCE + r off the palm
    cx = x_far - radius if not envelope else x_far
    cz = z_axis if not envelope else radius + z_axis  # envelope: z_axis = palm clearance
    palm = robot.palm_frame
    q = robot.q0.copy()

    # the frames of one finger (and the palm's) are computed together: a residual reads one
    # finger's links at a time, so the other fingers' frames would be computed for nothing
    groups = {name: [palm, *robot.links[name], robot.tips[name]] for name in robot.fingers}
    group_of = {f: name for name, frames in groups.items() for f in frames[1:]}
    slot = {f: k for frames in groups.values() for k, f in enumerate(frames)}
    ids = {name: [robot.frame_id(f) for f in frames] for name, frames in groups.items()}
    memo: dict[str, Any] = {"key": None, "points": {}}

    def chain(qq: FloatArray, finger: str) -> FloatArray:
        """The palm-frame origins of ``finger``'s frames at ``qq`` (one FK pass, kept for this q).

        Row 0 is the palm's, then the finger's links and tip.
        """
        key = qq.tobytes()
        if memo["key"] != key:
            memo["key"], memo["points"] = key, {}
        points = memo["points"].get(finger)
        if points is None:
            pin.framesForwardKinematics(robot.model, robot.data, robot.apply_couplings(qq))
            frames = robot.data.oMf
            origins = np.array([frames[i].translation for i in ids[finger]])
            points = (origins - origins[0]) @ frames[ids[finger][0]].rotation  # R^T (p - t)
            points.setflags(write=False)  # shared by every caller at this q
            memo["points"][finger] = points
        return points

    def palm_point(qq: FloatArray, frame: str) -> FloatArray:
        """``frame``'s origin in the palm frame at ``qq``."""
        if frame == palm:
            return np.zeros(3)
        return chain(qq, group_of[frame])[slot[frame]]

    from graspbench.robots.hdh_urdf import PALM_EXTENTS, PALM_ORIGIN

    palm_half = 0.5 * np.asarray(PALM_EXTENTS)
    palm_centre = np.array([palm_half[0], 0.0, 0.0]) - np.asarray(PALM_ORIGIN)  # palm frame

    def palm_gaps(points: FloatArray) -> FloatArray:
        """Signed distances [m] to the palm box of the segments between consecutive ``points``."""
        return _segment_box_gaps(points, palm_centre, palm_half)

    def segs(points: FloatArray, c: FloatArray) -> FloatArray:
        """Distances (palm x-z plane) from the segments of ``points`` to the axis through c.

        The axis is the palm-y line through ``c``; one distance per consecutive pair of points.
        """
        xz = points[:, ::2]
        a, ab = xz[:-1], xz[1:] - xz[:-1]
        ac = c[::2] - a
        t = np.clip((ac * ab).sum(axis=1) / np.maximum((ab * ab).sum(axis=1), 1e-12), 0.0, 1.0)
        gap = t[:, None] * ab - ac
        return np.sqrt((gap * gap).sum(axis=1))

    def seg(qq: FloatArray, a: str, b: str, c: FloatArray) -> float:
        """Distance from the segment a-b to the cylinder axis (the palm-y line through c)."""
        return float(segs(np.array([palm_point(qq, a), palm_point(qq, b)]), c)[0])

    def capsule_gaps(qq: FloatArray, finger: str, c: FloatArray) -> FloatArray:
        """The gaps [m] of ``finger``'s link capsules to the reference cylinder (axis through c).

        One per link, base first; the distal capsule's axis ends at its end sphere's centre,
        ``r`` before the tip frame (:func:`_pad`).
        """
        points = chain(qq, finger)[1:]
        return segs(np.vstack([points[:-1], _pad(points, r)]), c) - (radius + r)

    lo, hi = robot.joint_limits

    def solve(finger: str, cx: float) -> FloatArray:
        """``finger``'s actuated joint values solved by least squares, the axis at ``cx``.

        Memoised in ``solved`` by the problem (the residual reads ``finger``'s frames only, so
        the other fingers' joints do not enter it).
        """
        joints = [j for j in robot.fingers[finger] if j in robot.actuated_joints]
        idx = robot.q_indices(joints)
        y = thumb_y if finger == "thumb" else _FINGER_Y[finger]
        links = robot.links[finger] + [robot.tips[finger]]
        base = robot.q0.copy()
        center = np.array([cx, y, cz])
        pairs = [(-2, -1)] if finger == "thumb" else [(0, 1), (-2, -1)]
        side = -1.0 if finger == "thumb" else 1.0
        target = np.array([cx + side * radius, y, cz])
        if envelope and finger == "thumb":  # it wraps the side opposite the fingers
            ang = THUMB_WRAP
            target = np.array([cx + (radius + r) * np.cos(ang), y, cz + (radius + r) * np.sin(ang)])

        def res(
            x: FloatArray,
            base: FloatArray = base,
            idx: Any = idx,
            links: Any = links,
            center: FloatArray = center,
            pairs: Any = pairs,
            target: FloatArray = target,
            wrap: bool = envelope and finger != "thumb",
            thumb_wrap: bool = envelope and finger == "thumb",
            finger: str = finger,
        ) -> Any:
            qq = base.copy()
            qq[idx] = x
            points = chain(qq, finger)[1:]  # the rows of ``links``
            to_axis = segs(points, center)  # segment k: links[k] - links[k + 1]
            # no link that is not adjacent to the palm within PALM_GAP of the palm box
            off_palm = np.maximum(0.0, r + PALM_GAP - palm_gaps(points[1:]))
            if thumb_wrap:
                # the envelope's thumb: the distal capsule's end on the cylinder, its other
                # links WRAP_CLEAR off it, the tip round the cylinder by THUMB_WRAP (softer)
                tip_d = points[-1]
                end = _pad(points, r)
                d = np.array([float(np.linalg.norm((end - center)[::2])) - (radius + r)])
                inside = np.maximum(0.0, radius + r + WRAP_CLEAR - to_axis[: len(links) - 2])
                where = 0.1 * (tip_d - target)
                return np.concatenate((3.0 * d, 3.0 * inside, where, 3.0 * off_palm, 0.003 * x))
            if wrap:
                # the contact links on the cylinder, the middle link WRAP_CLEAR off it (the
                # distal capsule's axis ends at its end sphere's centre, r before the tip)
                to_axis = segs(np.vstack([points[:-1], _pad(points, r)]), center)
                touching = [a % len(links) for a, _ in pairs]
                d = to_axis[touching] - (radius + r)
                others = [k for k in range(len(links) - 1) if k not in touching]
                inside = np.maximum(0.0, radius + r + WRAP_CLEAR - to_axis[others])
                return np.concatenate((d, 3.0 * inside, 3.0 * off_palm, 0.003 * x))
            # fingertips, and the envelope's thumb: the tip on the far side of the cylinder;
            # no segment of the finger inside the cylinder but the touching ones
            keep_out = np.maximum(0.0, radius + r + 0.002 - to_axis[: len(links) - 2])
            return np.concatenate((points[-1] - target, 3.0 * keep_out, 3.0 * off_palm, 0.01 * x))

        starts = [np.full(len(idx), 0.5)]
        if envelope and finger == "thumb":  # several starts: the wrap has local minima
            starts += [np.array(x) for x in product([0.0, 0.8, 1.6], [-0.3, 0.3, 0.8],
                                                     [0.0, 0.6], [0.2, 1.0])]  # fmt: skip
        key = repr((finger, envelope, base.tobytes(), target.tobytes(), center.tobytes())).encode()
        if key not in solved:
            solved[key] = min(
                (
                    least_squares(res, np.clip(x0, lo[idx], hi[idx]), bounds=(lo[idx], hi[idx]))
                    for x0 in starts
                ),
                key=lambda o: float(o.cost),
            ).x
        return np.asarray(solved[key])

    def wraps(cx: float) -> bool:
        """Whether every finger's solved posture wraps the cylinder with its axis at ``cx``.

        It puts the finger's contact links (a finger's proximal and distal links, the thumb's
        distal) within :data:`WRAP_TOL` of the cylinder and its other links clear of it.
        """
        for finger in (*fingers[1:], fingers[0]):  # the thumb's solution costs the most
            qq = robot.q0.copy()
            own = [j for j in robot.fingers[finger] if j in robot.actuated_joints]
            qq[robot.q_indices(own)] = solve(finger, cx)
            gaps = capsule_gaps(qq, finger, np.array([cx, 0.0, cz]))
            touching = [len(gaps) - 1] if finger == "thumb" else [0, len(gaps) - 1]
            others = [k for k in range(len(gaps)) if k not in touching]
            if np.max(np.abs(gaps[touching])) >= WRAP_TOL or np.min(gaps[others]) <= 0.0:
                return False
        return True

    if envelope:  # the axis moves into the hand until the fingers wrap it (see the docstring)
        shifts = np.arange(0.0, WRAP_SHIFT_MAX + 1e-9, WRAP_SHIFT_STEP)
        at = next((float(x_far - dx) for dx in shifts if wraps(float(x_far - dx))), None)
        if at is None:
            raise RuntimeError(
                f"{kind}-{size}: no axis x in [{x_far - WRAP_SHIFT_MAX:.3f}, {x_far:.3f}] m at "
                "which every finger wraps the reference cylinder"
            )
        cx = at

    contacts: list[StyleContact] = []
    thumb_sign = 1.0
    for finger in fingers:
        joints = [j for j in robot.fingers[finger] if j in robot.actuated_joints]
        idx = robot.q_indices(joints)
        y = thumb_y if finger == "thumb" else _FINGER_Y[finger]
        links = robot.links[finger] + [robot.tips[finger]]
        center = np.array([cx, y, cz])
        q[idx] = solve(finger, cx)
        q = robot.apply_couplings(q)
        # contact links and their assigned joints; the sign closes the link onto the object
        if envelope and finger != "thumb":
            pairs_links = [(links[0], joints[1]), (links[-2], joints[2])]
        elif finger == "thumb" and envelope:
            # the thumb's joint and closing sign that, closing from OPEN before the posture,
            # brings the distal link onto the reference cylinder first, with the other links
            # farthest off it at that moment
            best: tuple[float, str, float] | None = None
            for j in joints:
                k = robot.q_index(j)
                for sgn in (1.0, -1.0):
                    start = float(np.clip(q[k] - sgn * OPEN, lo[k], hi[k]))
                    if abs(start - q[k]) < 0.5 * OPEN:
                        continue  # the limit leaves no room to open that way
                    end = float(np.clip(q[k] + sgn * CLOSE, lo[k], hi[k]))
                    for value in np.linspace(start, end, 41):
                        qo = q.copy()
                        qo[k] = value
                        qo = robot.apply_couplings(qo)
                        gaps = list(capsule_gaps(qo, finger, center))
                        if min(gaps) <= 0.0:
                            # the distal link first; score: the others' gap
                            if gaps[-1] <= 0.0 and value != start:
                                score = min(gaps[:-1])
                                if best is None or score > best[0]:
                                    best = (score, j, sgn)
                            break
            if best is None:  # no joint brings the distal link first: the one that opens most
                for j in joints:
                    k = robot.q_index(j)
                    for sgn in (1.0, -1.0):
                        qo = q.copy()
                        qo[k] = np.clip(q[k] - sgn * OPEN, lo[k], hi[k])
                        if abs(qo[k] - q[k]) < 0.5 * OPEN:
                            continue
                        qo = robot.apply_couplings(qo)
                        clear = float(np.min(capsule_gaps(qo, finger, center)))
                        if best is None or clear > best[0]:
                            best = (clear, j, sgn)
            assert best is not None
            thumb_sign = best[2]
            pairs_links = [(robot.links[finger][-1], best[1])]
        else:
            # the flexion joint whose motion moves the tip most squarely towards the axis
            def aligned(j: str, qq: FloatArray = q, links: list[str] = links) -> float:
                dq = qq.copy()
                dq[robot.q_index(j)] += 1e-3
                here = palm_point(qq, links[-1])[[0, 2]]
                v = palm_point(robot.apply_couplings(dq), links[-1])[[0, 2]] - here
                inward = np.array([cx, cz]) - here
                norm = float(np.linalg.norm(v) * np.linalg.norm(inward))
                return abs(float(v @ inward)) / max(norm, 1e-12)

            options = joints if finger == "thumb" else joints[1:3]
            pairs_links = [(robot.links[finger][-1], max(options, key=aligned))]
        for link, joint in pairs_links:
            contacts.append(StyleContact(finger, link, joint, 0.0))

    axis_point = np.array([cx, 0.0, cz])

    def point(qq: FloatArray, c: StyleContact) -> FloatArray:
        chain = robot.links[c.finger] + [robot.tips[c.finger]]
        k = chain.index(c.link)
        if not envelope or c.finger == "thumb":
            return palm_point(qq, chain[-1])
        return 0.5 * (palm_point(qq, chain[k]) + palm_point(qq, chain[k + 1]))

    def opposition(qq: FloatArray) -> float:
        if not envelope:
            tips = [palm_point(qq, robot.tips[f]) for f in fingers]
            return float(np.mean([t[0] for t in tips[1:]]) - tips[0][0])
        d = [np.linalg.norm((point(qq, c) - axis_point)[[0, 2]]) for c in contacts]
        return float(2 * (np.mean(d) - r))

    # closing direction: the sign of the joint motion that brings the link nearer the axis
    def axis_distance(qq: FloatArray, c: StyleContact) -> float:
        chain = robot.links[c.finger] + [robot.tips[c.finger]]
        k = chain.index(c.link)
        if envelope and c.finger != "thumb":  # the link's segment
            return seg(qq, chain[k], chain[k + 1], axis_point)
        return float(np.linalg.norm((palm_point(qq, chain[-1]) - axis_point)[[0, 2]]))

    signed = []
    for c in contacts:
        i = robot.q_index(c.joint)
        dq = q.copy()
        dq[i] += 1e-3
        nearer = axis_distance(robot.apply_couplings(dq), c) < axis_distance(q, c)
        sign = 1.0 if nearer else -1.0
        if c.finger == "thumb" and envelope:
            sign = thumb_sign
        signed.append(StyleContact(c.finger, c.link, c.joint, sign))
    finger_y = [_FINGER_Y[f] for f in fingers if f != "thumb"]
    spread = max(finger_y) - min(finger_y)
    des = GRC(
        np.array([cx, float(np.mean(finger_y)), cz]),
        np.eye(3),
        np.array([d_ref, spread + 2 * r, d_ref]),
    )
    grc_max, grc_min = _opening_grcs(robot, q, signed, opposition, des, spread + r)
    posture = {j: float(q[robot.q_index(j)]) for j in robot.hand_joints}
    return GraspStyle(
        name=f"{kind}-{size}",
        kind=kind,
        size=size,
        hand=robot.name,
        fingers=fingers,
        contacts=tuple(signed),
        posture=posture,
        grc_max=grc_max,
        grc_min=grc_min,
        grc_des=des,
        approach=np.array([0.0, 0.0, 1.0]),
        mass_min=mass[0],
        mass_max=mass[1],
        diameter=d_ref,
    )


#: size -> (face separation D [m], x of the thumb's face [m], depth z of the contacts [m], depth
#: z of the box's near face [m]), all in the palm frame, for the ``pinch4`` styles
_PINCH_SPECS: dict[str, tuple[float, float, float, float]] = {
    "small": (0.045, 0.015, 0.07, 0.05),
    "mid": (0.060, 0.015, 0.07, 0.05),
    "large": (0.070, 0.015, 0.07, 0.05),
}
#: the contact model at which a pinch's mass limit is measured (the seed's: friction, fmax [N])
PINCH_LOAD = (0.5, 5.0)
#: gravity [m/s^2]
GRAVITY = 9.81
#: kinds that hold their object by friction on two faces alone: their mass limit is measured
#: for one direction of gravity, so Algorithm 1 accepts their grasps only where the contacts
#: found hold the object's weight (:func:`max_held_mass`, the scenario's friction and fmax)
WEIGHT_CHECKED_KINDS = ("pinch4",)
#: kinds whose reference object is a box, not a cylinder: their contacts press on two faces
#: parallel to the approach, at one depth (the pinch); :func:`graspbench.planner.palm.nominal_poses`
#: places that depth where a round object's section is widest along the opposition axis
FACE_KINDS = ("pinch4",)
#: kinds that wrap a cylinder with the fingers' proximal and distal links (the power grasps):
#: the planner's last two rounds put their palm against the object (``palm.envelope_press``)
ENVELOPE_KINDS = ("envelope3", "envelope4")


def max_held_mass(
    points: FloatArray,
    normals: FloatArray,
    center: FloatArray,
    gravity: FloatArray,
    friction: float | FloatArray = PINCH_LOAD[0],
    fmax: float = PINCH_LOAD[1],
) -> float:
    """The largest mass [kg] whose weight point contacts hold, exact friction cones.

    Maximises ``m`` over contact forces ``f_i`` with ``sum f_i = -m g``, ``sum (p_i - center)
    x f_i = 0``, ``|f_i - (f_i.n_i) n_i| <= friction f_i.n_i`` and ``f_i.n_i <= fmax``: an SOCP,
    solved with Clarabel's own API (variables ``[m, f_1, ..., f_k]``; 6 equalities, one
    second-order cone ``(mu f.n, f.u, f.v)`` per contact in its tangent frame ``u, v``, and
    ``fmax - f.n >= 0``, ``m >= 0``). ``points``, ``normals`` (k, 3) (normals inward, unit),
    ``center`` (3,) the centre of mass and ``gravity`` (3,) the direction of gravity, all in one
    frame; friction mu (scalar or (k,)), fmax [N]. 0 when the contacts hold no weight in that
    direction (or the solver gives no answer).
    """
    import clarabel
    from scipy import sparse

    from graspbench.contacts import tangent_basis
    from graspbench.methods._clarabel import settings as clarabel_settings
    from graspbench.wrench import skew

    p = np.asarray(points, dtype=float) - np.asarray(center, dtype=float)
    n = np.asarray(normals, dtype=float)
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    k = len(p)
    g = GRAVITY * np.asarray(gravity, dtype=float) / np.linalg.norm(gravity)
    mu = np.broadcast_to(np.asarray(friction, dtype=float), (k,))
    t1, t2 = tangent_basis(n)
    nv = 1 + 3 * k
    rows = [np.concatenate((g[:, None], np.tile(np.eye(3), (1, k))), axis=1)]  # sum f + m g = 0
    moment = np.zeros((3, nv))
    for i, arm in enumerate(p):
        moment[:, 1 + 3 * i : 4 + 3 * i] = skew(arm)  # sum arm x f = 0
    rows.append(moment)
    cone = np.zeros((3 * k, nv))
    cap = np.zeros((k, nv))
    for i in range(k):
        u, v, w = t1[i], t2[i], n[i]
        cols = slice(1 + 3 * i, 4 + 3 * i)
        cone[3 * i, cols] = -mu[i] * w  # s = (mu f.n, f.u, f.v) in the cone
        cone[3 * i + 1, cols] = -u
        cone[3 * i + 2, cols] = -v
        cap[i, cols] = w  # s = fmax - f.n >= 0
    nonneg_m = np.zeros((1, nv))
    nonneg_m[0, 0] = -1.0  # s = m >= 0
    a = np.vstack([*rows, cone, cap, nonneg_m])
    b = np.concatenate([np.zeros(6 + 3 * k), np.full(k, float(fmax)), [0.0]])
    q = np.zeros(nv)
    q[0] = -1.0
    cones = [clarabel.ZeroConeT(6)]
    cones += [clarabel.SecondOrderConeT(3) for _ in range(k)]
    cones.append(clarabel.NonnegativeConeT(k + 1))
    solver = clarabel.DefaultSolver(
        sparse.csc_matrix((nv, nv)), q, sparse.csc_matrix(a), b, cones,
        clarabel_settings(1e-9, 1e-9, 1e-9),
    )  # fmt: skip
    sol = solver.solve()
    if sol.status not in (clarabel.SolverStatus.Solved, clarabel.SolverStatus.AlmostSolved):
        return 0.0
    return max(float(sol.x[0]), 0.0)


def _finger_points(robot: Any, q: FloatArray, finger: str) -> FloatArray:
    """Palm-frame origins at ``q``: the palm (row 0), ``finger``'s links and its tip (n, 3)."""
    import pinocchio as pin

    pin.framesForwardKinematics(robot.model, robot.data, robot.apply_couplings(q))
    frames = (robot.palm_frame, *robot.links[finger], robot.tips[finger])
    ids = [robot.frame_id(f) for f in frames]
    origins = np.array([robot.data.oMf[i].translation for i in ids])
    return np.asarray((origins - origins[0]) @ robot.data.oMf[ids[0]].rotation)


def _pad(points: FloatArray, radius: float) -> FloatArray:
    """Centre of the distal capsule's end sphere: ``radius`` back from the tip along the link."""
    tip, base = points[-1], points[-2]
    return np.asarray(tip - radius * (tip - base) / np.linalg.norm(tip - base))


def pinch_contacts(
    robot: Any, posture: dict[str, float], fingers: tuple[str, ...]
) -> tuple[FloatArray, FloatArray]:
    """A pinch posture's contacts in the palm frame: points (m, 3) [m] and inward normals (m, 3).

    Each finger's point is its distal end sphere's side facing the other face: ``+x`` of the
    sphere's centre for the thumb (which pushes along ``+x``), ``-x`` for the other fingers.
    """
    from graspbench.robots.hdh_urdf import FINGER_RADIUS as r

    q = robot.q0.copy()
    q[robot.q_indices(list(posture))] = list(posture.values())
    q = robot.apply_couplings(q)
    inward = np.array([[1.0 if f == "thumb" else -1.0, 0.0, 0.0] for f in fingers])
    centres = np.array([_pad(_finger_points(robot, q, f), r) for f in fingers])
    return centres + r * inward, inward


#: step [rad] of the contact tilts at which a pinch's held mass is tabulated
#: (:func:`pinch_tilt_masses`)
PINCH_TILT_STEP = np.radians(1.0)


def pinch_tilt_masses(style: GraspStyle) -> FloatArray:
    """What a pinch style's reference contacts hold [kg] with their normals tilted to the palm.

    Entry ``k`` is the mass held (:func:`max_held_mass`, :data:`PINCH_LOAD`, the weight along
    the approach through GRCdes's centre) when every reference contact (:func:`pinch_contacts`)
    keeps its point but its inward normal turns by ``k`` :data:`PINCH_TILT_STEP` from the
    opposition axis towards the palm: the contacts of a round section placed that far below its
    widest chord, where the surface faces the palm and carries the weight partly by its normal
    force. Tilts 0 to 60 degrees; entry 0 is the flat faces' limit (the style's mass range).
    Computed from ``style``'s own posture, fingers and GRCdes (a style of a user's file as well
    as a packaged one), once per distinct style.
    """
    key = (style.hand, tuple(sorted(style.posture.items())), style.fingers,
           style.grc_des.center.tobytes())  # fmt: skip
    if key not in _TILT_MASSES:
        from graspbench.robots import load

        points, normals = pinch_contacts(load(style.hand), style.posture, style.fingers)
        gravity = np.array([0.0, 0.0, 1.0])
        out = []
        for tilt in np.arange(0.0, np.radians(60.0) + 1e-9, PINCH_TILT_STEP):
            turned = np.cos(tilt) * normals - np.sin(tilt) * gravity  # towards the palm: -z
            out.append(max_held_mass(points, turned, style.grc_des.center, gravity))
        _TILT_MASSES[key] = np.asarray(out)
    return _TILT_MASSES[key]


_TILT_MASSES: dict[tuple[Any, ...], FloatArray] = {}


def pinch_max_tilt(radius: float) -> float:
    """The deepest contact tilt [rad] of a pinch on a round section of ``radius`` [m].

    A finger's distal end sphere (radius ``r``, :data:`~graspbench.robots.hdh_urdf.FINGER_RADIUS`)
    touching the section at the tilt ``t`` below its widest chord has its centre ``(radius + r)
    sin t`` below it; the sphere stays :data:`WRAP_GAP` short of the section's far side
    (``radius`` below the chord, where a lying object meets its support):
    ``sin t <= (radius - r - WRAP_GAP) / (radius + r)``; 0 for a section too small for that.
    """
    from graspbench.robots.hdh_urdf import FINGER_RADIUS as r

    if not radius > 0.0:
        raise ConfigError(f"a round section's radius must be > 0 m, got {radius!r}")
    return float(np.arcsin(np.clip((radius - r - WRAP_GAP) / (radius + r), 0.0, 1.0)))


def pinch_depth(radius: float) -> float:
    """How far [m] past a round section's widest chord a pinch's end spheres go at most.

    The centres' depth at :func:`pinch_max_tilt`, ``(radius + r) sin t = radius - r -``
    :data:`WRAP_GAP` (0 when negative): the spheres' lowest points :data:`WRAP_GAP` short of
    the section's far side.
    """
    from graspbench.robots.hdh_urdf import FINGER_RADIUS as r

    if not radius > 0.0:
        raise ConfigError(f"a round section's radius must be > 0 m, got {radius!r}")
    return max(0.0, radius - r - WRAP_GAP)


def round_section_radius(style: GraspStyle, box: Any) -> float | None:
    """The radius [m] of the round section a face-pressing style grips across, or None.

    For a style of :data:`FACE_KINDS` on a body of revolution (``box.axis_of_revolution``, an
    :class:`~graspbench.planner.ocp.OCP`), half the box's smallest edge across the axis; None
    for another style or box.
    """
    axis = getattr(box, "axis_of_revolution", None)
    if style.kind not in FACE_KINDS or axis is None:
        return None
    across = [e for a, e in zip(box.rotation.T, box.edges, strict=True) if abs(a @ axis) < 0.5]
    return 0.5 * float(min(across)) if across else None


#: [rad] the heavy pinch's approach is straight down to within this (the box's PCA axes are
#: level to rounding on a lying object): :func:`pinch_tilt_masses` holds for the weight along
#: the approach, and a box tilted about its axis of revolution (the turned round's, or a roll
#: pointing straight ahead, which :meth:`~graspbench.planner.ocp.OCP.turned_to` leaves as
#: PCA gave it) would put part of the weight across it
PINCH_LEVEL = math.radians(0.1)


def lies_level(box: Any) -> bool:
    """Whether a body of revolution's box lies with its axis level and a face straight up.

    The heavy pinch (:func:`mass_limit`, ``palm._slide``) approaches from straight above;
    within :data:`PINCH_LEVEL` of it.
    """
    axis = getattr(box, "axis_of_revolution", None)
    if axis is None:
        return False
    up = float(np.abs(np.asarray(box.rotation)[2]).max())  # the most upward face's normal z
    return abs(float(axis[2])) <= math.sin(PINCH_LEVEL) and up >= math.cos(PINCH_LEVEL)


def mass_limit(style: GraspStyle, box: Any) -> float:
    """The largest object mass [kg] a style may hold on a box (the upper bound of eq. 4-5).

    The style's ``mass_max``; for a pinch across a body of revolution
    (:func:`round_section_radius`) what its reference contacts hold at the deepest tilt
    (:func:`pinch_max_tilt`, :func:`pinch_tilt_masses`) when that is more, rounded down to 10 g:
    below the widest chord the inward normals face the palm, so the normal forces carry part of
    the weight and the 2 mu fmax of flat faces no longer bounds it (5 N at fmax 5 N, mu 0.5;
    0.60, 0.68 and 0.83 kg at 5, 10 and 20 degrees); only for a box that lies level
    (:func:`lies_level`: its axis level, a face straight up, where the pinch approaches from
    above), as no other face offers that pose (``palm._slide``). An upper bound: the contacts
    a closing finds lie at or above the asked tilt, and Algorithm 1 weighs every pinch grasp
    (:data:`WEIGHT_CHECKED_KINDS`).
    """
    radius = round_section_radius(style, box)
    if radius is None or not lies_level(box):
        return style.mass_max  # the table holds for the weight along a straight-down approach
    masses = pinch_tilt_masses(style)
    k = min(int(pinch_max_tilt(radius) / PINCH_TILT_STEP + 1e-9), len(masses) - 1)
    return max(style.mass_max, float(np.floor(masses[k] * 100.0) / 100.0))


def _derive_pinch(
    robot: Any, size: str, solved: dict[bytes, FloatArray] | None = None
) -> GraspStyle:  # pragma: no cover - offline
    """A ``pinch4`` style: thumb and fingers on two parallel flat faces, at one depth.

    The reference shape is a box (not a cylinder): two faces ``D`` apart, normal to the palm's
    ``x`` (the thumb's at ``x_a``, the fingers' at ``x_a + D``), its near face ``z_near`` below
    the palm. Each finger's posture is solved by least squares so that its distal link touches
    its face with the side of its end sphere at depth ``z_c`` (the thumb opposite the fingers'
    centroid, y = 0), every other link of it :data:`WRAP_GAP` off the box and
    :data:`PALM_GAP` off the palm (the fingers reach over the near face's edge). The assigned
    joint is the one that moves the end sphere most squarely onto its face; its sign closes.
    GRCs as for the fingertip styles (``x`` by opening and closing the assigned joints), with
    GRCdes ``2 (z_c - z_near)`` deep so that the palm stands ``z_near`` off the near face. The
    mass range is ``[0, m]``, ``m`` the weight the reference contacts hold along the approach
    (the object hanging below the palm, its centre of mass on the GRCdes centre line) at the
    seed's contact model (:data:`PINCH_LOAD`), by :func:`max_held_mass`, rounded down to 10 g.
    ``solved`` memoises each finger's solution by its problem (the thumb's is the same in every
    size: it sees only its own face, a half-space).
    """
    from scipy.optimize import least_squares

    from graspbench.robots.hdh_urdf import FINGER_RADIUS as r
    from graspbench.robots.hdh_urdf import PALM_EXTENTS, PALM_ORIGIN

    d_ref, x_a, z_c, z_near = _PINCH_SPECS[size]
    x_b = x_a + d_ref
    palm_half = 0.5 * np.asarray(PALM_EXTENTS)
    palm_centre = np.array([palm_half[0], 0.0, 0.0]) - np.asarray(PALM_ORIGIN)
    far = 10.0  # [m] the box seen by one side's links: a half-space beyond its face, below z_near
    fingers = tuple(robot.fingers)
    lo, hi = robot.joint_limits
    q = robot.q0.copy()
    solved = {} if solved is None else solved
    pads: dict[str, FloatArray] = {}
    contacts: list[StyleContact] = []
    for finger in fingers:
        joints = [j for j in robot.fingers[finger] if j in robot.actuated_joints]
        idx = robot.q_indices(joints)
        thumb = finger == "thumb"
        inward = 1.0 if thumb else -1.0  # the direction the link pushes its face
        face = x_a if thumb else x_b
        y = 0.0 if thumb else _FINGER_Y[finger]
        target = np.array([face - inward * r, y, z_c])
        slab_x = face + inward * far / 2
        box_centre = np.array([slab_x, 0.0, z_near + far / 2])
        box_half = np.full(3, far / 2)
        base = q.copy()

        def res(x: FloatArray, base: FloatArray = base, idx: Any = idx, finger: str = finger,
                target: FloatArray = target, centre: FloatArray = box_centre,
                half: FloatArray = box_half) -> FloatArray:  # fmt: skip
            qq = base.copy()
            qq[idx] = x
            points = _finger_points(robot, qq, finger)[1:]
            pad = _pad(points, r)
            gaps = _segment_box_gaps(np.vstack([points[:-1], pad]), centre, half)
            keep = np.maximum(0.0, r + WRAP_GAP - gaps[:-1])  # every link but the distal
            touch = np.maximum(0.0, r - gaps[-1:])  # the distal link outside its face
            off_palm = np.maximum(
                0.0, r + PALM_GAP - _segment_box_gaps(points[1:], palm_centre, palm_half)
            )
            return np.concatenate(
                (pad - target, 3.0 * keep, 3.0 * touch, 3.0 * off_palm, 0.003 * x)
            )

        if thumb:
            starts = [np.array(x) for x in product([0.0, 0.8, 1.6], [-0.3, 0.3, 0.8],
                                                     [0.0, 0.6], [0.2, 1.0])]  # fmt: skip
        else:
            starts = [np.full(len(idx), 0.5), np.array([0.0, 0.3, 1.0]), np.array([0.0, 0.8, 0.6])]
        key = repr(("pinch", finger, base.tobytes(), target.tobytes(), box_centre.tobytes()))
        if key.encode() not in solved:
            solved[key.encode()] = min(
                (least_squares(res, np.clip(x0, lo[idx], hi[idx]), bounds=(lo[idx], hi[idx]))
                 for x0 in starts),
                key=lambda o: float(o.cost),
            ).x  # fmt: skip
        q[idx] = solved[key.encode()]
        q = robot.apply_couplings(q)
        pads[finger] = _pad(_finger_points(robot, q, finger), r)
        # the joint that moves the end sphere most squarely onto the face, and its closing sign
        options = joints if thumb else joints[1:3]
        moves = {}
        for j in options:
            dq = q.copy()
            dq[robot.q_index(j)] += 1e-3
            v = _pad(_finger_points(robot, dq, finger), r) - pads[finger]
            moves[j] = float(v[0] * inward) / max(float(np.linalg.norm(v)), 1e-12)
        joint = max(options, key=lambda j: abs(moves[j]))
        contacts.append(StyleContact(finger, robot.links[finger][-1], joint,
                                     1.0 if moves[joint] > 0 else -1.0))  # fmt: skip

    def opposition(qq: FloatArray) -> float:
        x = [float(_pad(_finger_points(robot, qq, f), r)[0]) for f in fingers]
        return float(np.mean(x[1:]) - x[0] - 2 * r)

    finger_y = [_FINGER_Y[f] for f in fingers if f != "thumb"]
    spread = max(finger_y) - min(finger_y)
    cx = 0.5 * (x_a + x_b)
    des = GRC(
        np.array([cx, float(np.mean(finger_y)), z_c]),
        np.eye(3),
        np.array([d_ref, spread + 2 * r, 2 * (z_c - z_near)]),
    )
    grc_max, grc_min = _opening_grcs(robot, q, contacts, opposition, des, spread + r)
    posture = {j: float(q[robot.q_index(j)]) for j in robot.hand_joints}
    points, normals = pinch_contacts(robot, posture, fingers)
    held = max_held_mass(points, normals, des.center, np.array([0.0, 0.0, 1.0]))
    return GraspStyle(
        name=f"pinch4-{size}",
        kind="pinch4",
        size=size,
        hand=robot.name,
        fingers=fingers,
        contacts=tuple(contacts),
        posture=posture,
        grc_max=grc_max,
        grc_min=grc_min,
        grc_des=des,
        approach=np.array([0.0, 0.0, 1.0]),
        mass_min=0.0,
        mass_max=float(np.floor(held * 100.0) / 100.0),
        diameter=d_ref,
    )


def derive_styles(hand: str = "hdh") -> list[GraspStyle]:  # pragma: no cover - offline
    """The reference styles of a hand (every kind x size), solved from its geometry."""
    from graspbench.robots import load

    robot = load(hand)
    solved: dict[bytes, FloatArray] = {}
    return [
        _derive_pinch(robot, s, solved) if k == "pinch4" else _derive_one(robot, k, s, solved)
        for k in KINDS
        for s in SIZES_OF[k]
    ]


def write_styles(hand: str = "hdh") -> Path:  # pragma: no cover - offline
    """Rewrite ``data/<hand>_styles.yaml`` from :func:`derive_styles`."""
    styles = derive_styles(hand)
    doc = {
        "hand": hand,
        "note": "derived by `python -m graspbench.planner.styles`; palm frame, SI units",
        "mass_basis": MASS_BASIS,
        "styles": {s.name: s.to_dict() for s in styles},
    }
    path = DATA / f"{hand}_styles.yaml"
    DATA.mkdir(exist_ok=True)
    path.write_text(yaml.safe_dump(doc, sort_keys=False, width=100))
    _load_cached.cache_clear()
    return path


if __name__ == "__main__":  # pragma: no cover
    print(write_styles())
