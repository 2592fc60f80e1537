"""Invariance of every check: rigid motions, permutations of the contacts, uniform scaling.

A grasp moved by ``x -> R x + t`` together with its centre (``ContactSet.transformed``, whose
contact frames rotate too, so polyhedral cones keep their edges) is the same grasp: every verdict
and margin must stay. Listing the contacts in another order changes nothing. Scaling every
position, the centre and the torsional friction (a length) by s with the default torque scale
``1 / max |p_i - c|`` leaves every wrench, hence every verdict, unchanged (and every margin of
the checks that depend only on the wrenches).
"""

from __future__ import annotations

import functools
from typing import Any

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import graspbench as gb

METHODS = gb.available_methods()
#: checks whose margin is a function of the primitive or exact wrenches alone
WRENCH_ONLY = ["socp", "l1_hull", "linf_hull", "lp"]
R = 0.05  # [m]


def _options(method: str, cs: gb.ContactSet) -> dict[str, Any]:
    """Keep linf_hull's (edges + 1)^m points small in tests (256 at most here)."""
    return {"edges": 3} if method == "linf_hull" else {}


def _grasp(seed: int, m: int, soft: bool = False) -> gb.ContactSet:
    rng = np.random.default_rng(seed)
    d = rng.normal(size=(m, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    p = d * R * rng.uniform(0.7, 1.0, (m, 1)) + [0.01, -0.02, 0.005]
    n = -d + 0.3 * rng.normal(size=(m, 3))
    kwargs: dict[str, Any] = {"center": [0.01, -0.02, 0.005]}
    if soft:
        kwargs |= {"model": "soft", "torsional_friction": rng.uniform(0.0, 0.02, m)}
    return gb.ContactSet(p, n, friction=rng.uniform(0.3, 1.0, m), **kwargs)


def _clear_cases() -> list[gb.ContactSet]:
    """Seeded grasps whose exact margin is far from 0 (no verdict near a tolerance)."""
    out: list[gb.ContactSet] = []
    for seed in range(200):
        cs = _grasp(seed, m=3 + seed % 2, soft=seed % 4 == 0)  # soft ones have m = 3
        margin = gb.evaluate(cs, method="socp").margin
        if abs(margin) > 0.05 or margin == float("-inf"):
            out.append(cs)
        if len(out) == 8:
            break
    return out


CASES = _clear_cases()


@functools.cache
def _unmoved(method: str, index: int) -> gb.Quality:
    """The check on ``CASES[index]`` as given: every invariance test compares with this one."""
    cs = CASES[index]
    return gb.evaluate(cs, method=method, **_options(method, cs))


def _same(a: gb.Quality, b: gb.Quality, method: str, what: str) -> None:
    assert a.force_closure == b.force_closure, f"{method}: verdict changes under {what}"
    if np.isinf(a.margin) or np.isinf(b.margin):
        assert a.margin == b.margin, f"{method}: margin changes under {what}"
    else:
        # iterative checks are as accurate as their own ``tol`` option says
        rel = max(1e-6, float(a.options.get("tol", 0.0)))
        assert b.margin == pytest.approx(a.margin, rel=rel, abs=1e-7), f"{method}: {what}"


def test_cases_cover_both_verdicts() -> None:
    fc = [gb.evaluate(cs, method="socp").force_closure for cs in CASES]
    assert len(CASES) == 8 and 2 <= sum(fc) <= 6


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("index", range(len(CASES)))
def test_rigid_motion(method: str, index: int) -> None:
    cs = CASES[index]
    rot = Rotation.random(random_state=100 + index).as_matrix()
    shift = np.random.default_rng(index).normal(size=3) * 0.3
    moved = cs.transformed(rot, shift)
    opts = _options(method, cs)
    _same(
        _unmoved(method, index), gb.evaluate(moved, method=method, **opts), method, "a rigid motion"
    )


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("index", range(len(CASES)))
def test_permutation(method: str, index: int) -> None:
    cs = CASES[index]
    order = np.random.default_rng(index).permutation(cs.m)
    opts = _options(method, cs)
    _same(
        _unmoved(method, index),
        gb.evaluate(cs.permuted(order.tolist()), method=method, **opts),
        method,
        f"the permutation {order.tolist()}",
    )


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("scale", [0.01, 7.0])
def test_uniform_scaling_keeps_verdicts(method: str, scale: float) -> None:
    for index, cs in enumerate(CASES):
        # torsional friction mu_t is a length [m]: it scales with the grasp
        mut = None if cs.torsional_friction is None else cs.torsional_friction * scale
        scaled = cs.replace(
            positions=cs.positions * scale,
            center=cs.center * scale,
            torque_scale=None,
            torsional_friction=mut,
        )
        assert scaled.torque_scale == pytest.approx(cs.torque_scale / scale)
        a = _unmoved(method, index)
        b = gb.evaluate(scaled, method=method, **_options(method, cs))
        assert a.force_closure == b.force_closure, f"{method}: verdict changes with scale {scale}"
        if method in WRENCH_ONLY:
            _same(a, b, method, f"scaling by {scale}")


@given(st.integers(0, 2**31 - 1), st.integers(3, 5))
@settings(max_examples=25)
def test_rigid_motion_and_permutation_random(seed: int, m: int) -> None:
    # wrench-only checks on many grasps (near-zero margins included: they must match too)
    cs = _grasp(seed, m)
    rot = Rotation.random(random_state=seed % 2**32).as_matrix()
    moved = cs.transformed(rot, [0.2, -0.1, 0.4]).permuted(list(range(m))[::-1])
    for method in ["l1_hull", "lp", "socp"]:
        a = gb.evaluate(cs, method=method)
        b = gb.evaluate(moved, method=method)
        if abs(a.margin) > 1e-7:
            _same(a, b, method, "a rigid motion and a permutation")
