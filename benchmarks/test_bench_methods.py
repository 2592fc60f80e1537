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


BATCH_SIZES = {"ellipsoid": 20_000, "socp": 2_000, "cascade": 5_000}


@pytest.mark.parametrize("form", ["contact_batch", "raw_arrays"])
@pytest.mark.parametrize(
    "method", [n for n in gb.available_methods() if gb.methods.get_spec(n).batch is not None]
)
def test_batch_m4(benchmark, method, form):
    sets = sphere_grasps(4, BATCH_SIZES.get(method, 20_000), seed=1)
    batch = gb.ContactBatch(sets)
    given = batch if form == "contact_batch" else {
        "positions": batch.positions, "normals": batch.normals, "friction": batch.friction
    }  # fmt: skip
    rounds = 5 if method not in ("socp", "cascade") else 3
    result = benchmark.pedantic(
        gb.evaluate_batch, args=(given, method), rounds=rounds, iterations=1, warmup_rounds=1
    )
    if benchmark.stats is not None:  # None under --benchmark-disable
        benchmark.extra_info["grasps_per_s"] = len(sets) / benchmark.stats.stats.median
    if "decided_by" in result.extras:
        names, counts = np.unique(result.extras["decided_by"], return_counts=True)
        benchmark.extra_info["split"] = dict(zip(names.tolist(), counts.tolist(), strict=True))
    assert len(result) == len(sets)


def test_socp_python_loop_m4(benchmark):
    # the reference of the exact batch forms: one evaluate() call per grasp
    sets = sphere_grasps(4, BATCH_SIZES["socp"], seed=1)
    results = benchmark.pedantic(
        lambda: [gb.evaluate(cs, "socp") for cs in sets], rounds=1, iterations=1
    )
    if benchmark.stats is not None:
        benchmark.extra_info["grasps_per_s"] = len(sets) / benchmark.stats.stats.median
    assert len(results) == len(sets)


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


def test_ellipsoid_variant_two_batch_m4(benchmark):
    # the authors' plugin (2^4 ellipsoid choices per grasp) through its compiled batch form
    sets = sphere_grasps(4, 2_000, seed=1)
    batch = gb.ContactBatch(sets)
    result = benchmark.pedantic(
        gb.evaluate_batch,
        args=(batch, "ellipsoid"),
        kwargs={"variant": "two"},
        rounds=5,
        iterations=1,
        warmup_rounds=1,
    )
    if benchmark.stats is not None:
        benchmark.extra_info["grasps_per_s"] = len(sets) / benchmark.stats.stats.median
    assert len(result) == len(sets)
