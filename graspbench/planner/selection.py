"""Grasp-style selection, seed eq. (1)-(5).

A style i may grasp box j if the sorted edges of GRCmax exceed those of the OCP and the OCP's
exceed those of GRCmin (eq. 1-2, elementwise, strictly) and the object mass lies in the style's
range (eq. 4-5; a pinch across a body of revolution may hold more than on flat faces:
:func:`graspbench.planner.styles.mass_limit`). Candidates are ranked by
``l_ij = |sort(e_des,i) - sort(e_o,j)|`` (eq. 3).

The seed's nine styles (its three kinds in its three sizes,
:func:`~graspbench.planner.styles.is_seed`) come first: any other style (the kinds
``envelope3``, ``pinch4``; the fingertip kinds' wide sizes, ``-xlarge`` and ``-xxlarge``) is
offered by :func:`select_styles` only for an object that none of the seed's styles fits on any
of its boxes, and by :func:`other_kinds` to the planner after the seed's styles found no grasp
at any fallback level; so it never takes a scene that the seed's styles could take.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from graspbench.planner.ocp import OCP
from graspbench.planner.styles import (
    ENVELOPE_KINDS,
    GRAVITY,
    GraspStyle,
    is_seed,
    mass_limit,
)

FloatArray = NDArray[np.float64]


def sort_desc(edges: FloatArray) -> FloatArray:
    """``sort(a)`` of the seed: the elements in decreasing order."""
    return np.sort(np.asarray(edges, dtype=float))[::-1]


@dataclass(frozen=True)
class StyleMatch:
    """A style that passed eq. (1), (2), (4) and (5) for one OCP.

    Attributes
    ----------
    style : the grasp style.
    ocp : the object box (region).
    b_max, b_min : (3,) the left-hand sides of eq. (1) and (2) [m] (all > 0).
    cost : l_ij of eq. (3) [m].
    mass : the object mass [kg] it was matched for (a pinch on a round body places its contacts
        by it: :func:`graspbench.planner.palm._slide`).
    pressed : an envelope's palm goes to the object, the box's face dp_p's half-width off it
        (:func:`graspbench.planner.palm.envelope_press`; the planner's last two rounds).
    weighed : the style's mass range did not admit the mass (:func:`heavier_fingertips`):
        Algorithm 1 accepts a grasp only if it holds the object's weight.
    """

    style: GraspStyle
    ocp: OCP
    b_max: FloatArray
    b_min: FloatArray
    cost: float
    mass: float = 0.0
    pressed: bool = False
    weighed: bool = False


def _size_bounds(style: GraspStyle, ocp: OCP) -> tuple[FloatArray, FloatArray] | None:
    """The left-hand sides of eq. (1) and (2) for one style and box, or None if one fails."""
    eo = sort_desc(ocp.edges)
    b_max = sort_desc(style.grc_max.edges) - eo
    b_min = eo - sort_desc(style.grc_min.edges)
    if np.any(b_max <= 0) or np.any(b_min <= 0):
        return None
    return b_max, b_min


def _cost(style: GraspStyle, ocp: OCP) -> float:
    """l_ij of eq. (3) [m]: how far the box's sorted edges lie from GRCdes's."""
    return float(np.linalg.norm(sort_desc(style.grc_des.edges) - sort_desc(ocp.edges)))


def match(style: GraspStyle, ocp: OCP, mass: float) -> StyleMatch | None:
    """The match of one style with one box, or None when eq. (1), (2), (4) or (5) fails."""
    bounds = _size_bounds(style, ocp)
    if bounds is None:
        return None
    # mass_limit is at least mass_max; it is measured only for a mass above that
    if not (
        mass - style.mass_min > 0
        and (style.mass_max - mass > 0 or mass_limit(style, ocp) - mass > 0)
    ):
        return None
    b_max, b_min = bounds
    return StyleMatch(style, ocp, b_max, b_min, _cost(style, ocp), mass)


def select_styles(
    styles: Sequence[GraspStyle], boxes: Sequence[OCP], mass: float
) -> list[StyleMatch]:
    """Every (style, box) pair that passes eq. (1), (2), (4), (5), ranked by eq. (3).

    Parameters
    ----------
    styles : candidate grasp styles.
    boxes : OCPs of the object (its regions).
    mass : object mass [kg].

    Returns
    -------
    list of StyleMatch, smallest ``cost`` first (ties: style order, then region). When some
    of the seed's styles fits some box, only the seed's styles are returned.
    """
    found = []
    for j, box in enumerate(boxes):
        for i, style in enumerate(styles):
            m = match(style, box, mass)
            if m is not None:
                found.append((m.cost, j, i, m))
    seed = [t for t in found if is_seed(t[3].style)]
    found = seed or found
    found.sort(key=lambda t: (t[0], t[1], t[2]))
    return [t[3] for t in found]


def other_kinds(
    styles: Sequence[GraspStyle],
    boxes: Sequence[OCP],
    mass: float,
    offered: Sequence[StyleMatch],
) -> list[StyleMatch]:
    """The matches of the styles not of the seed's nine that ``offered`` left out, ranked.

    The planner's second round: after the seed's styles (``offered``, from
    :func:`select_styles`) found no grasp at any fallback level, the other styles that pass
    eq. (1), (2), (4), (5) are tried, smallest eq. (3) cost first. Empty when ``offered``
    already holds them (none of the seed's styles fitted) or none fits.
    """
    if any(not is_seed(m.style) for m in offered):
        return []
    rest = [s for s in styles if not is_seed(s)]
    return select_styles(rest, boxes, mass)


#: the kinds :func:`heavier_fingertips` offers above their mass range
HEAVIER_KINDS = ("fingertip3", "fingertip4")


def can_carry(style: GraspStyle, mass: float, fmax: float, friction: float) -> bool:
    """Whether ``style``'s contacts could carry ``mass`` [kg] at all: a necessary condition.

    Each contact force lies in its friction cone with its normal part at most ``fmax`` [N], so
    its size is at most fmax * sqrt(1 + mu^2); the contacts together carry at most that times
    their number against gravity (3 x 5 N x 1.118 / g = 1.71 kg for three fingertips at mu 0.5).
    """
    most = len(style.contacts) * fmax * float(np.hypot(1.0, friction)) / GRAVITY
    return mass <= most


def heavier_fingertips(
    styles: Sequence[GraspStyle],
    boxes: Sequence[OCP],
    mass: float,
    fmax: float = 5.0,
    friction: float = 0.5,
) -> list[StyleMatch]:
    """The fingertip styles that fit a box (eq. 1, 2) but whose range stops below ``mass``, weighed.

    The planner's last round. The fingertip kinds' mass ranges (0-0.25 and 0-0.30 kg) are the
    seed's setting for its 0.15 kg can (section 4.1), a stand-in for what the grasp holds;
    Algorithm 1 can weigh each grasp it finds (:func:`graspbench.planner.algorithm.held_mass`,
    every normal force within ``fmax``), so once every other round found none these styles are
    tried above their range with ``weighed`` set: a grasp is accepted only if it holds the
    object. Smallest eq. (3) cost first; eq. (5) (``mass`` above ``mass_min``) still applies,
    and a mass no grasp of the style's contacts could carry (:func:`can_carry`) is not tried.
    """
    return _weighed_matches(
        [s for s in styles
         if s.kind in HEAVIER_KINDS and mass >= s.mass_max and mass - s.mass_min > 0
         and can_carry(s, mass, fmax, friction)],
        boxes, mass,
    )  # fmt: skip


def lighter_envelopes(
    styles: Sequence[GraspStyle], boxes: Sequence[OCP], mass: float
) -> list[StyleMatch]:
    """The envelope styles that fit a box (eq. 1, 2) but whose range starts above ``mass``, weighed.

    The planner's last round, for an object too light for eq. (5). The envelope kinds' lower
    bound (0.2 kg) is the seed's choice of a fingertip grasp for a light object, not a limit of
    the grasp: an envelope that holds 0.2 kg holds less. So once every other round found none,
    these styles are tried below their range with ``weighed`` set, and a grasp is accepted only
    if it holds the object (as :func:`heavier_fingertips`). Smallest eq. (3) cost first;
    eq. (4) (``mass`` below ``mass_max``) still applies.
    """
    return _weighed_matches(
        [s for s in styles
         if s.kind in ENVELOPE_KINDS and mass <= s.mass_min and s.mass_max - mass > 0],
        boxes, mass,
    )  # fmt: skip


def _weighed_matches(
    styles: Sequence[GraspStyle], boxes: Sequence[OCP], mass: float
) -> list[StyleMatch]:
    """The weighed rounds' matches of ``styles`` (their mass ranges judged by the caller).

    Each style on each box it fits (eq. 1, 2), ``weighed`` set; smallest eq. (3) cost first
    (ties: box, then style order).
    """
    found = []
    for j, box in enumerate(boxes):
        for i, style in enumerate(styles):
            bounds = _size_bounds(style, box)
            if bounds is None:
                continue
            m = StyleMatch(style, box, bounds[0], bounds[1], _cost(style, box), mass, weighed=True)
            found.append((m.cost, j, i, m))
    found.sort(key=lambda t: (t[0], t[1], t[2]))
    return [t[3] for t in found]


def ruled_out_by_mass(styles: Sequence[GraspStyle], boxes: Sequence[OCP], mass: float) -> str:
    """The styles whose GRCs admit one of ``boxes`` (eq. 1-2) but not the ``mass`` (eq. 4-5).

    A sentence for a failed plan's message, naming each such kind with its mass range (its
    sizes share it, or the range of theirs), e.g. ``"the object's 0.611 kg rules out styles that
    fit its size: fingertip3 (0-0.25 kg), pinch4 (0-0.5 kg)"``; empty when there is none.
    """
    ranges: dict[str, tuple[float, float]] = {}
    for style in styles:
        if any(match(style, box, mass) is not None for box in boxes):
            continue
        if any(_size_bounds(style, box) is not None for box in boxes):
            lo, hi = ranges.get(style.kind, (style.mass_min, style.mass_max))
            ranges[style.kind] = (min(lo, style.mass_min), max(hi, style.mass_max))
    if not ranges:
        return ""
    named = ", ".join(f"{kind} ({lo:g}-{hi:g} kg)" for kind, (lo, hi) in ranges.items())
    return f"the object's {mass:.3f} kg rules out styles that fit its size: {named}"
