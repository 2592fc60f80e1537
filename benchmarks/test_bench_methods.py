"""pytest-benchmark timings of every installed check (not part of the test command).

Run with ``python -m pytest benchmarks`` (add ``--benchmark-only``, ``--benchmark-json OUT``, or
``-k socp`` as needed). The grasps are those of ``graspbench bench``: seeded random contacts on a
sphere, mu = 0.5. Checks that refuse a size (ProblemTooLarge) are skipped.
"""

from __future__ import annotations

import numpy as np
import pytest

import graspbench as gb
from graspbench.bench import (
    socp_cvxpy_cached,
    socp_cvxpy_fresh,
    sphere_grasps,
)

pytestmark = pytest.mark.benchmark

SIZES = (3, 4, 5)


def _grasp(m: int) -> gb.ContactSet:
    # the first force-closure grasp of the seeded set, so every check does its full work
    sets = sphere_grasps(m, 40, seed=0)
    for cs in sets:
        if gb.evaluate(cs, "socp").force_closure:
            return cs
    return sets[0]


@pytest.mark.parametrize("m", SIZES)
@pytest.mark.parametrize("method", gb.available_methods())
def test_method(benchmark, method, m):
    cs = _grasp(m)
    try:
        gb.evaluate(cs, method)  # warm, and find out whether the size is refused
    except gb.ProblemTooLarge as error:
        pytest.skip(f"{method} refuses m={m}: {error}")
    if method == "linf_hull" and m >= 4:
        q = benchmark.pedantic(gb.evaluate, args=(cs, method), rounds=2, iterations=1)
    else:
        q = benchmark(gb.evaluate, cs, method)
    assert isinstance(q, gb.Quality)


def test_ellipsoid_batch_m4(benchmark):
    batch = gb.ContactBatch(sphere_grasps(4, 20_000, seed=1))
    result = benchmark.pedantic(
        gb.evaluate_batch, args=(batch, "ellipsoid"), rounds=5, iterations=1, warmup_rounds=1
    )
    benchmark.extra_info["grasps_per_s"] = len(batch) / benchmark.stats.stats.median
    assert len(result) == len(batch)


@pytest.mark.parametrize("form", ["clarabel_api", "cvxpy_new", "cvxpy_cached"])
def test_socp_formulations_m4(benchmark, form):
    cs = _grasp(4)
    call = {
        "clarabel_api": lambda c: gb.evaluate(c, "socp").extras["s_star"],
        "cvxpy_new": socp_cvxpy_fresh,
        "cvxpy_cached": socp_cvxpy_cached,
    }[form]
    s = benchmark(call, cs)
    assert np.isclose(s, gb.evaluate(cs, "socp").extras["s_star"], atol=1e-6)
