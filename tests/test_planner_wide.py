"""The fingertip kinds' wide sizes (styles.WIDE_SIZES, 2026-12-24): reference postures solved
for 80 and 95 mm, beyond the seed's largest fingertip (55 mm) and the widest cylinder the
envelope wraps (80 mm; 85 mm has no wrapping posture, docs/planner.md)."""

from __future__ import annotations

import numpy as np
import pytest

from graspbench.exceptions import ConfigError
from graspbench.planner.scenario import load_scenario
from graspbench.planner.selection import other_kinds, select_styles
from graspbench.planner.styles import WIDE_SIZES, is_seed, load_styles, style_from_dict


def test_the_wide_sizes_are_fingertips_of_80_and_95_mm_and_not_the_seeds():
    styles = {s.name: s for s in load_styles("hdh")}
    for kind in ("fingertip3", "fingertip4"):
        large = styles[f"{kind}-large"]
        for size, d in zip(WIDE_SIZES, (0.080, 0.095), strict=True):
            s = styles[f"{kind}-{size}"]
            assert not is_seed(s) and is_seed(large)
            assert s.diameter == pytest.approx(d)
            assert s.grc_des.edges[0] == pytest.approx(d)  # the opposition, as the others'
            assert s.grc_max.edges[0] > large.grc_max.edges[0]
            assert (s.mass_min, s.mass_max) == (large.mass_min, large.mass_max)
            assert [c.link for c in s.contacts] == [c.link for c in large.contacts]  # distal


def test_a_wide_size_of_an_envelope_is_refused_by_the_styles_file():
    rec = {"kind": "envelope4", "size": "xlarge"}
    with pytest.raises(ConfigError, match="that kind's sizes"):
        style_from_dict("envelope4-xlarge", "hdh", rec, "styles")


def test_the_wide_sizes_wait_for_the_seeds_styles():
    # a 90 mm box of 0.2 kg: the seed's styles fit it, so select_styles offers only them; the
    # wide fingertips come with the other kinds, in the round after
    from graspbench.planner.ocp import OCP

    box = OCP(np.zeros(3), np.eye(3), np.array([0.09, 0.06, 0.10]))
    styles = load_styles("hdh")
    first = select_styles(styles, [box], 0.2)
    assert first and all(is_seed(m.style) for m in first)
    later = {m.style.name for m in other_kinds(styles, [box], 0.2, first)}
    assert {"fingertip4-xlarge", "fingertip4-xxlarge"} <= later


def test_an_ellipsoid_on_a_high_shelf_plans_with_a_wide_fingertip():
    # heldout15 22_ellipsoid_shelf111 (90 x 79 x 69 mm, 0.27 kg, a 1.11 m fridge shelf), its
    # own pose: before the wide sizes no style planned it (564 attempts, stopped at the fingers
    # and the environment)
    from graspbench.planner.planner import plan

    cfg = load_scenario("experiments/scenarios/heldout15/22_ellipsoid_shelf111.yaml",
                        ["planner.accept=exact"])  # fmt: skip
    r = plan(cfg, method="socp")
    assert r.success, r.message
    assert r.style == "fingertip4-xlarge" and r.exact_force_closure
    assert "beyond the seed's nine (fingertip4-xlarge) after the seed's styles found none" in (
        r.message
    )
    assert all(c.endswith("distal") for c in r.contacts_on)
