"""A pinch on a round object heavier than two flat faces hold: contacts below the widest chord.

Known answers built by hand: a roll 61 mm across (heldout6 19_roll_table098's size) lying along
world x under a top approach, and a box lying on a table. On flat vertical faces one thumb
contact caps the squeeze at fmax, so friction carries at most 2 mu fmax (0.51 kg at 5 N, mu
0.5) whatever the other links do; below a round section's widest chord the inward normals face
the palm and the normal forces carry part of the weight.
"""

from __future__ import annotations

import numpy as np
import pytest

from graspbench.planner import palm
from graspbench.planner.ocp import OCP
from graspbench.planner.selection import match
from graspbench.planner.styles import (
    load_styles,
    mass_limit,
    max_held_mass,
    pinch_depth,
    pinch_max_tilt,
    pinch_tilt_masses,
)

RADIUS = 0.0306
CENTRE = np.array([0.5, 0.0, 1.0])
FLAT = 2 * 0.5 * 5.0 / 9.81  # 2 mu fmax / g [kg]


def _box(axis_of_revolution: np.ndarray | None) -> OCP:
    """A 173 x 61 x 61 mm box lying along world x (a roll when it has an axis of revolution)."""
    return OCP(CENTRE, np.eye(3), np.array([0.173, 2 * RADIUS, 2 * RADIUS]),
               axis_of_revolution=axis_of_revolution)  # fmt: skip


def _style(name: str):  # type: ignore[no-untyped-def]
    return load_styles("hdh", [name])[0]


def test_tilted_reference_contacts_hold_more_and_the_flat_limit_is_the_styles():
    masses = pinch_tilt_masses(_style("pinch4-mid"))
    assert masses[0] == pytest.approx(0.510, abs=0.002)  # 2 mu fmax / g; the style's range 0.50
    assert masses[10] == pytest.approx(0.679, abs=0.003)  # 10 degrees below the chord
    assert masses[20] == pytest.approx(0.827, abs=0.003)
    assert np.all(np.diff(masses[:40]) > 0)


def test_deepest_tilt_keeps_the_fingertips_off_the_far_side():
    # (R - r - gap) / (R + r) = (30.6 - 10 - 4) / 40.6 mm: 24.1 degrees, end spheres 16.6 mm deep
    assert np.degrees(pinch_max_tilt(RADIUS)) == pytest.approx(24.13, abs=0.01)
    assert pinch_depth(RADIUS) == pytest.approx(0.0166, abs=1e-9)
    assert pinch_max_tilt(0.012) == 0.0 and pinch_depth(0.012) == 0.0  # too small to go under


def test_eq_4_5_admit_a_heavy_roll_to_the_pinch_not_a_heavy_box():
    roll, box = _box(np.array([1.0, 0.0, 0.0])), _box(None)
    pinch = _style("pinch4-mid")
    assert mass_limit(pinch, roll) == 0.87  # 24 degrees: 0.877 kg, rounded down
    assert mass_limit(pinch, box) == pinch.mass_max == 0.5
    assert match(pinch, roll, 0.61) is not None
    assert match(pinch, box, 0.61) is None
    envelope = _style("envelope3-mid")
    assert mass_limit(envelope, roll) == envelope.mass_max  # other kinds keep their range


def test_a_heavy_roll_is_pinched_below_its_axis_from_above_only_a_light_one_at_it():
    roll = _box(np.array([1.0, 0.0, 0.0]))
    pinch = _style("pinch4-mid")

    def heights(mass: float) -> dict[float, set[float]]:
        """GRCdes heights [m] by the approach's world z (-1: from above)."""
        m = match(pinch, roll, mass)
        assert m is not None
        out: dict[float, set[float]] = {}
        for c in palm.nominal_poses(m, roll):
            out.setdefault(round(float(c.grc_pose[2, 2]), 6), set()).add(
                round(float(c.grc_pose[2, 3]), 6)
            )
        return out

    light = heights(0.34)  # within the flat limit: at the axis from above and below, as before
    assert light[-1.0] == light[1.0] == {CENTRE[2]}
    # heavier: from above only (the weight along the approach), the contacts 16.6 mm below
    # the axis; from below or the sides the contacts could hold no more than on flat faces
    assert heights(0.61) == {-1.0: {round(CENTRE[2] - 0.0166, 6)}}


def test_no_grasp_with_one_thumb_contact_holds_more_than_two_mu_fmax_on_a_lying_box():
    # the thumb on face -x, six finger links on face +x and on the top face and its far edge
    # (normals from horizontal to straight down): a box on a table has no face that pushes up
    rng = np.random.default_rng(0)
    best = 0.0
    for _ in range(200):
        points, normals = [[-0.048, 0.0, rng.uniform(-0.015, 0.025)]], [[1.0, 0.0, 0.0]]
        for _ in range(6):
            t = rng.uniform(0.0, np.pi / 2)
            points.append([0.048, rng.uniform(-0.05, 0.05), rng.uniform(-0.015, 0.025)])
            normals.append([-np.cos(t), 0.0, -np.sin(t)])
        got = max_held_mass(
            np.array(points), np.array(normals), np.zeros(3), np.array([0, 0, -1.0])
        )
        best = max(best, got)
    assert best <= FLAT + 1e-6
    # the bound is met: the thumb and three fingertips at one height, horizontal normals
    points = np.array([[-0.048, 0.0, 0.0]] + [[0.048, y, 0.0] for y in (-0.032, 0.0, 0.032)])
    normals = np.array([[1.0, 0.0, 0.0]] + [[-1.0, 0.0, 0.0]] * 3)
    flat = max_held_mass(points, normals, np.zeros(3), np.array([0.0, 0.0, -1.0]))
    assert flat == pytest.approx(FLAT, rel=1e-4)


def test_the_heavy_pinch_needs_a_level_roll_and_a_positive_radius():
    from graspbench.exceptions import ConfigError

    pinch = _style("pinch4-mid")
    # a standing roll: no face across its axis looks up, so no pose of it holds more
    standing = OCP(CENTRE, np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]),
                   np.array([0.173, 2 * RADIUS, 2 * RADIUS]),
                   axis_of_revolution=np.array([0.0, 0.0, 1.0]))  # fmt: skip
    assert mass_limit(pinch, standing) == pinch.mass_max
    assert match(pinch, standing, 0.61) is None  # eq. 4-5 name it as ruled out by mass
    # the lying roll turned 30 degrees about its axis: the top face leans, the weight with it
    c, s = np.cos(np.radians(30.0)), np.sin(np.radians(30.0))
    turned = OCP(CENTRE, np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]]),
                 np.array([0.173, 2 * RADIUS, 2 * RADIUS]),
                 axis_of_revolution=np.array([1.0, 0.0, 0.0]))  # fmt: skip
    assert mass_limit(pinch, turned) == pinch.mass_max
    level = _box(np.array([1.0, 0.0, 0.0]))
    m = match(pinch, level, 0.61)
    assert m is not None and palm.nominal_poses(m, level)  # from above, below the chord
    for bad in (0.0, -0.01):
        with pytest.raises(ConfigError, match="radius"):
            pinch_depth(bad)
        with pytest.raises(ConfigError, match="radius"):
            pinch_max_tilt(bad)


def test_the_tilt_table_is_the_given_styles_own():
    from dataclasses import replace

    pinch = _style("pinch4-mid")
    renamed = replace(pinch, name="my-pinch")  # a user's style file: no packaged name
    assert np.array_equal(pinch_tilt_masses(renamed), pinch_tilt_masses(pinch))
    assert mass_limit(renamed, _box(np.array([1.0, 0.0, 0.0]))) == 0.87
