"""Margins within solver noise of zero are the boundary: never a force-closure verdict."""

from __future__ import annotations

import pytest

from graspbench.methods._common import DECISION_TOL, decided


@pytest.mark.parametrize(
    ("margin", "expected"),
    [
        (6e-17, (False, 0.0)),  # borst's noise on a boundary grasp (seen in fc_compare)
        (2e-16, (False, 0.0)),  # ray_shooting's noise on a boundary grasp
        (DECISION_TOL, (False, 0.0)),
        (-0.25, (False, -0.25)),
        (0.0, (False, 0.0)),
        (1e-3, (True, 1e-3)),
    ],
)
def test_decided(margin: float, expected: tuple[bool, float]) -> None:
    assert decided(margin) == expected


def test_socp_tolerance_scales_with_solver_tol() -> None:
    assert decided(2e-9, tol=10 * 1e-8) == (False, 0.0)
    assert decided(2e-7, tol=10 * 1e-8) == (True, 2e-7)
