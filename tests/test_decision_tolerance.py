"""Margins within solver noise of zero are the boundary: never a force-closure verdict."""

from __future__ import annotations

import numpy as np
import pytest

import graspbench as gb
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


def _ring(mu: float, m: int = 3) -> gb.ContactSet:
    th = 2 * np.pi * np.arange(m) / m
    p = 0.05 * np.c_[np.cos(th), np.sin(th), np.zeros(m)]
    return gb.ContactSet(p, -p, mu)


@pytest.mark.parametrize("method", ["socp", "cascade"])
def test_an_s_star_within_solver_noise_of_zero_is_the_boundary(method: str) -> None:
    # three fingers at 120 degrees: s* = mu exactly; at mu = 3e-8 the solver's s* is positive
    # but inside socp's boundary band (10 tol = 1e-7): not force closure, margin 0
    cs = _ring(3e-8)
    s_star = gb.evaluate(cs, "socp").extras["s_star"]
    assert 0.0 < s_star <= 1e-7
    q = gb.evaluate(cs, method)
    assert (q.force_closure, q.margin, q.status) == (False, 0.0, "optimal")
    # a tighter solver tolerance narrows the band, and the same grasp is force closure
    tight = gb.evaluate(cs, method, tol=1e-10)
    assert tight.force_closure and tight.margin == pytest.approx(3e-8, abs=1e-9)


def test_socp_reports_a_rank_deficient_infeasible_grasp_as_rank_deficient() -> None:
    # two fingers pushing the same way: rank G = 5 and no internal force at all
    p = np.array([[0.03, 0.0, -0.05], [-0.03, 0.0, -0.05]])
    cs = gb.ContactSet(p, [[0, 0, 1.0], [0, 0, 1.0]], 0.5)
    q = gb.evaluate(cs, "socp")
    assert (q.force_closure, q.status, q.margin) == (False, "rank_deficient", float("-inf"))
    assert q.extras["rank"] == 5
