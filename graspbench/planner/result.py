"""The planner's answer: what it found (or why not), and how long each stage took."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from graspbench.contacts import ContactSet

FloatArray = NDArray[np.float64]


@dataclass
class Contact:
    """One contact found by Algorithm 1 (world frame, for checking and rendering).

    Attributes
    ----------
    finger, link, joint : the finger, its touching link and the joint closed onto the object.
    point : (3,) contact point on the object surface, world frame [m].
    link_point : (3,) nearest point of the link [m].
    normal : (3,) inward contact normal, world frame: the face normal inside a face, the
        direction from ``link_point`` to ``point`` on an edge or a vertex.
    distance : link-object distance at the final posture [m].
    edge : True if ``point`` lies on a sharp edge or vertex of the object's mesh.
    """

    finger: str
    link: str
    joint: str
    point: FloatArray
    link_point: FloatArray
    normal: FloatArray
    distance: float
    edge: bool = False


@dataclass
class PlanResult:
    """Result of :func:`graspbench.planner.plan`.

    Attributes
    ----------
    success : whether a grasp passed the scenario's acceptance: its check (``planner.accept:
        check``), or its check and the exact ``socp`` test (``exact``).
    message : what happened (the reason when it failed).
    scenario : the scenario name.
    method, options : the force-closure check and its options.
    style : e.g. ``"fingertip4-mid"`` (None on failure).
    region, face, rotation : OCP region, box face and quarter turn of the accepted palm pose.
    fallback : ``"arm"``, ``"waist"`` or ``"squat"``.
    squat : shoulder lowering [m] when squatting.
    balance_margin : [m] how far the centre of mass lies inside the support polygon of the feet
        at the final posture (None for a robot without feet); the waist and squat levels accept
        only postures with a margin >= 0 (``graspbench.robots.balance``).
    palm_pose : (4, 4) world pose of the palm.
    object_pose : (4, 4) world pose of the object.
    q : (nq,) the configuration, couplings applied.
    joint_names : the one-dof joints of the robot.
    joints : joint name -> angle [rad] (or position [m]) of every one-dof joint.
    contacts : the ContactSet (object frame) that was checked.
    found : the contacts with links and world points.
    force_closure, margin : the chosen check's verdict and margin.
    exact_force_closure, exact_margin : the exact ``socp`` verdict and margin of the accepted
        grasp (None when no grasp was found).
    accept : ``"check"`` or ``"exact"`` (``planner.accept``).
    accepted_untested : True if the grasp had fewer contacts than
        ``planner.min_contacts_tested`` and was accepted whatever its check said.
    clearance : [m] the smallest distance between a non-contact hand link and the object, any
        robot link and the environment, or two non-adjacent hand links (None on failure).
    clearance_between : the two things at that distance.
    mass : the object's mass [kg] (None on failure).
    held_mass : the largest mass [kg] whose weight (world ``-z`` at the object's centre of
        mass) the accepted contacts hold with every normal force at most the contact set's
        ``fmax`` and exact point-contact friction cones
        (:func:`graspbench.planner.styles.max_held_mass`; None on failure). Force closure says
        the grasp resists every wrench with forces large enough; ``held_mass >= mass`` says
        it holds this object's weight within the scenario's force limit.
    edge_contacts : how many contacts lie on a sharp edge or vertex of the object.
    attempts : outer iterations of Algorithm 1 over all candidates and levels.
    counts : IK calls, finger samples, checks run, candidates tried.
    timings : seconds per stage (``total_s``, ``force_closure_s``, ...).
    refinement : with ``planner.refine``: margin before/after, kept, reason, time (refine.py).
    """

    success: bool
    message: str
    scenario: str
    method: str
    options: dict[str, Any]
    style: str | None = None
    region: int | None = None
    face: int | None = None
    rotation: int | None = None
    fallback: str | None = None
    squat: float = 0.0
    balance_margin: float | None = None
    palm_pose: FloatArray | None = None
    object_pose: FloatArray | None = None
    q: FloatArray | None = None
    joint_names: list[str] = field(default_factory=list)
    joints: dict[str, float] = field(default_factory=dict)
    contacts: ContactSet | None = None
    found: list[Contact] = field(default_factory=list)
    force_closure: bool = False
    margin: float = math.nan
    exact_force_closure: bool | None = None
    exact_margin: float | None = None
    accept: str = "check"
    accepted_untested: bool = False
    clearance: float | None = None
    clearance_between: list[str] = field(default_factory=list)
    mass: float | None = None
    held_mass: float | None = None
    attempts: int = 0
    counts: dict[str, int] = field(default_factory=dict)
    timings: dict[str, float] = field(default_factory=dict)
    regions: int = 0
    candidates: list[str] = field(default_factory=list)
    refinement: dict[str, Any] | None = None

    @property
    def contacts_on(self) -> list[str]:
        """The links that touch the object, one per contact."""
        return [c.link for c in self.found]

    @property
    def edge_contacts(self) -> int:
        """How many contacts lie on a sharp edge or vertex of the object."""
        return sum(1 for c in self.found if c.edge)

    @property
    def holds_weight(self) -> bool | None:
        """Whether the grasp holds the object's weight within ``fmax`` (None on failure)."""
        if self.held_mass is None or self.mass is None:
            return None
        return self.held_mass >= self.mass

    @property
    def exact_rejected(self) -> bool:
        """True if the grasp was accepted by its check and rejected by the exact test."""
        return self.success and self.exact_force_closure is False

    @property
    def kind(self) -> str | None:
        """The style without its size: ``fingertip3``, ``fingertip4`` or ``envelope4``."""
        return None if self.style is None else self.style.split("-")[0]

    def to_dict(self) -> dict[str, Any]:
        """JSON-ready summary (numbers as plain floats)."""

        def arr(a: Any) -> Any:
            return None if a is None else np.asarray(a, dtype=float).round(9).tolist()

        cs = self.contacts
        contacts = None
        if cs is not None:
            contacts = {
                "positions": arr(cs.positions),
                "normals": arr(cs.normals),
                "friction": arr(cs.friction),
                "model": cs.model,
                "torsional_friction": arr(cs.torsional_friction),
                "torque_scale": cs.torque_scale,
                "fmax": cs.fmax,
                "links": [c.link for c in self.found],
                "joints": [c.joint for c in self.found],
                "distance": [float(c.distance) for c in self.found],
                "edge": [bool(c.edge) for c in self.found],
            }
        margin = None if not math.isfinite(self.margin) else float(self.margin)
        return {
            "success": bool(self.success),
            "message": self.message,
            "scenario": self.scenario,
            "method": self.method,
            "options": _plain(self.options),
            "style": self.style,
            "kind": self.kind,
            "region": self.region,
            "regions": self.regions,
            "face": self.face,
            "rotation": self.rotation,
            "fallback": self.fallback,
            "squat": float(self.squat),
            "balance_margin": self.balance_margin,
            "palm_pose": arr(self.palm_pose),
            "object_pose": arr(self.object_pose),
            "joints": {k: float(v) for k, v in self.joints.items()},
            "contacts": contacts,
            "force_closure": bool(self.force_closure),
            "margin": margin,
            "exact_force_closure": self.exact_force_closure,
            "exact_margin": self.exact_margin,
            "accept": self.accept,
            "accepted_untested": bool(self.accepted_untested),
            "contacts_on": self.contacts_on,
            "edge_contacts": self.edge_contacts,
            "clearance": self.clearance,
            "clearance_between": list(self.clearance_between),
            "mass": self.mass,
            "held_mass": self.held_mass,
            "attempts": self.attempts,
            "counts": dict(self.counts),
            "timings": {k: float(v) for k, v in self.timings.items()},
            "candidates": list(self.candidates),
            "refinement": None if self.refinement is None else _plain(self.refinement),
        }

    def write_json(self, path: str | Path) -> Path:
        """Write :meth:`to_dict` as JSON to ``path``."""
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(self.to_dict(), indent=2) + "\n")
        return out


def _plain(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value
