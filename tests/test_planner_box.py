"""A 0.3 kg box (60 x 100 x 160 mm) on a table, held by a flat pinch (the ``pinch4`` styles).

Too heavy for the seed's fingertip styles (eq. 4-5). Since the envelopes' postures wrap their
reference cylinders (``styles._derive_one``, 2026-12-23) envelope4-large holds it (arm level),
so the pinch is planned here among the fingertip and pinch styles alone (``planner.styles``):
it grasps the box from above, the thumb's distal link on one large face, the fingers' distal
links on the other, at about one depth. Tolerances: contacts
within the scenario's 1 mm threshold and not penetrating (python-fcl distances > 0); the normals
are the box's face normals (horizontal, within 1e-9); the held weight is the exact SOCP of
:func:`max_held_mass` at the scenario's friction 0.5 and fmax 5 N.
"""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from graspbench.contacts import ContactSet
from graspbench.planner.algorithm import holds_weight
from graspbench.planner.planner import plan
from graspbench.planner.styles import GRAVITY, SIZES, load_styles, max_held_mass


@pytest.fixture(scope="module")
def box_plan():
    styles = [f"{k}-{s}" for k in ("fingertip3", "fingertip4", "pinch4") for s in SIZES]
    overrides = ["planner.accept=exact", f"planner.styles=[{','.join(styles)}]"]
    return plan("experiments/scenarios/box_table075.yaml", overrides, method="socp")


def test_the_box_is_held_by_a_pinch_when_the_fingertip_styles_cannot_take_it(box_plan):
    r = box_plan
    assert r.success and r.exact_force_closure and r.exact_margin > 0
    assert r.style.startswith("pinch4-")
    assert r.contacts_on == ["thumb_distal", "index_distal", "middle_distal", "third_distal"]


def test_the_pinch_contacts_lie_on_two_opposite_faces_without_penetration(box_plan):
    r = box_plan
    threshold = 0.001
    assert all(0.0 < c.distance < threshold for c in r.found)
    assert r.edge_contacts == 0
    assert r.clearance > 0.0  # no other hand link in the object, no link in the table
    # in the box frame: the thumb on one 100 x 160 face, the fingers on the other (x = -+30 mm)
    cs = r.contacts
    np.testing.assert_allclose(np.abs(cs.positions[:, 0]), 0.03, atol=1e-6)
    assert cs.positions[0, 0] * cs.positions[1:, 0].min() < 0  # thumb opposite the fingers
    np.testing.assert_allclose(np.abs(cs.normals[:, 0]), 1.0, atol=1e-9)
    # below the top edge (z = +80 mm), not on it
    assert np.all(cs.positions[:, 2] < 0.08 - 0.005)


def test_the_pinch_holds_the_box_weight_at_the_scene_fmax(box_plan):
    r = box_plan
    cs = r.contacts
    down = r.object_pose[:3, :3].T @ np.array([0.0, 0.0, -1.0])
    held = max_held_mass(cs.positions, cs.normals, np.zeros(3), down, 0.5, 5.0)
    assert held >= 0.3
    # and the style's own limit, measured on its reference posture, admits 0.3 kg
    style = load_styles("hdh", [r.style])[0]
    assert style.mass_min < 0.3 < style.mass_max <= 2 * 0.5 * 5.0 / GRAVITY


def test_max_held_mass_of_a_pinch_is_the_friction_of_its_squeeze():
    # thumb at x = -30 mm, three fingers at +30 mm, all at one depth: the thumb's fmax caps
    # the squeeze, friction on both faces carries 2 mu fmax = 5 N
    thumb = [-0.03, 0.0, 0.0]
    fingers = [[0.03, y, 0.0] for y in (-0.032, 0.0, 0.032)]
    normals = [[1.0, 0.0, 0.0]] + [[-1.0, 0.0, 0.0]] * 3
    down = np.array([0.0, 0.0, -1.0])
    ideal = max_held_mass(np.array([thumb, *fingers]), np.array(normals), np.zeros(3), down)
    assert ideal == pytest.approx(2 * 0.5 * 5.0 / GRAVITY, rel=1e-4)
    # the fingers 10 mm higher than the thumb: the normal forces' couple takes
    # fmax * 10 mm / 30 mm of the faces' friction, 5 (1 - 1/3) N
    high = [[0.03, y, 0.01] for y in (-0.032, 0.0, 0.032)]
    lower = max_held_mass(np.array([thumb, *high]), np.array(normals), np.zeros(3), down)
    assert lower == pytest.approx(5.0 * (1 - 1 / 3) / GRAVITY, rel=1e-3)
    # gravity across the faces is carried by normal forces: towards the fingers' face by the
    # three fingers (3 fmax), towards the thumb's by the thumb alone (fmax)
    pts, nrm = np.array([thumb, *fingers]), np.array(normals)
    to_fingers = max_held_mass(pts, nrm, np.zeros(3), np.array([1.0, 0.0, 0.0]))
    to_thumb = max_held_mass(pts, nrm, np.zeros(3), np.array([-1.0, 0.0, 0.0]))
    assert to_fingers == pytest.approx(15.0 / GRAVITY, rel=1e-3)
    assert to_thumb == pytest.approx(5.0 / GRAVITY, rel=1e-3)


def test_holds_weight_compares_the_held_mass_with_the_scene_object():
    positions = np.array([[-0.03, 0.0, 0.0]] + [[0.03, y, 0.0] for y in (-0.032, 0.0, 0.032)])
    normals = np.array([[1.0, 0.0, 0.0]] + [[-1.0, 0.0, 0.0]] * 3)
    cs = ContactSet(positions, normals, friction=0.5, fmax=5.0)

    def scene(mass: float, pose: np.ndarray) -> SimpleNamespace:
        return SimpleNamespace(cfg={"object": {"mass": mass}}, object_pose=pose,
                               add_time=lambda key, s: None)  # fmt: skip

    upright = np.eye(4)
    assert holds_weight(scene(0.5, upright), cs)  # 0.51 kg held
    assert not holds_weight(scene(0.52, upright), cs)
    # the same contacts with the box turned so that gravity runs along the fingers' spread
    turned = np.eye(4)
    turned[:3, :3] = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])
    held = max_held_mass(positions, normals, np.zeros(3), turned[:3, :3].T @ [0, 0, -1.0])
    assert holds_weight(scene(held - 1e-3, turned), cs)
    assert not holds_weight(scene(held + 1e-3, turned), cs)
