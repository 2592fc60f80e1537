"""pytest-benchmark timings of the exact-cone and polyhedral distance checks (not tests).

Borst's expansion, ray shooting, the LMI test (both forms) and the QP distance; and ``borst``
on the symmetric grasps where an inner polytope creeps (the README's 3-contact tripod over
mu = 0.05 to 1e6, the same tripod with one contact turned by 1 mrad (nearly symmetric), two
antipodal soft fingers at two torque scales; each round one call, under ``max_time`` 5 s, with
its rounds, pieces, symmetry group order, status and bounds in ``extra_info``). Run with
``python -m pytest benchmarks/test_bench_exact_cones.py`` (``--benchmark-only`` etc. as
needed). Grasps: the seeded random sphere grasps of ``graspbench bench`` (m = 4, mu = 0.5), the
first ``N_GRASPS`` force-closure ones, so that every check does its full work. Each benchmark
round evaluates all of them; ``extra_info["per_grasp_s"]`` is the median round over the count.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

import graspbench as gb
from graspbench.bench import soft_pair, sphere_grasps, tripod

pytestmark = pytest.mark.benchmark

N_GRASPS = 5


def _closure_grasps(m: int = 4, count: int = N_GRASPS) -> list[gb.ContactSet]:
    out = [cs for cs in sphere_grasps(m, 60, seed=0) if gb.evaluate(cs, "socp").force_closure]
    return out[:count]


GRASPS = _closure_grasps()


def _all(method: str, options: dict) -> list[gb.Quality]:
    return [gb.evaluate(cs, method, **options) for cs in GRASPS]


CASES = {
    "borst_linf_exact": ("borst", {"norm": "linf", "tol": 1e-3}),
    "borst_l1_exact": ("borst", {"norm": "l1", "tol": 1e-3}),
    "borst_linf_k8": ("borst", {"norm": "linf", "edges": 8, "tol": 1e-3}),
    "ray_shooting": ("ray_shooting", {}),
    "lmi_cvxpy": ("lmi", {"form": "cvxpy"}),
    "lmi_direct": ("lmi", {"form": "direct"}),
    "qp_distance_clarabel": ("qp_distance", {"solver": "clarabel"}),
    "qp_distance_daqp": ("qp_distance", {"solver": "daqp"}),
}


@pytest.mark.parametrize("case", list(CASES))
def test_check_m4(benchmark, case):
    method, options = CASES[case]
    _all(method, options)  # warm
    results = benchmark(_all, method, options)
    benchmark.extra_info["per_grasp_s"] = benchmark.stats.stats.median / len(GRASPS)
    assert all(q.force_closure for q in results)


def test_linf_hull_k8_m4(benchmark):
    # 9^4 = 6,561 Minkowski points per grasp: one round over the first three grasps
    sets = GRASPS[:3]
    results = benchmark.pedantic(
        lambda: [gb.evaluate(cs, "linf_hull", edges=8) for cs in sets], rounds=1, iterations=1
    )
    benchmark.extra_info["per_grasp_s"] = benchmark.stats.stats.median / len(sets)
    exact = [gb.evaluate(cs, "borst", norm="linf", edges=8, tol=1e-9).margin for cs in sets]
    assert [q.margin for q in results] == pytest.approx(exact, abs=1e-6)


def _turned_tripod(mu: float, turn: float) -> gb.ContactSet:
    """The tripod with its second contact turned by ``turn`` rad: only a mirror stays exact."""
    th = 2 * np.pi * np.arange(3) / 3 + np.array([0.0, turn, 0.0])
    p = np.c_[np.cos(th), np.sin(th), np.zeros(3)] * 0.05
    return gb.ContactSet(p, -p, friction=mu)


SYMMETRIC = {f"tripod_mu{mu:g}": tripod(mu) for mu in (0.05, 0.2, 0.5, 1, 2, 5, 10, 100, 1e6)}
SYMMETRIC |= {"soft_pair_default_scale": soft_pair(None), "soft_pair_unit_scale": soft_pair(1.0)}
# nearly symmetric: the one symmetry domain does not apply, the expansion and pieces do
SYMMETRIC |= {"tripod_turned_1mrad_mu0.5": _turned_tripod(0.5, 1e-3)}


@pytest.mark.parametrize("case", list(SYMMETRIC))
def test_borst_symmetric_grasps(benchmark, case):
    cs = SYMMETRIC[case]
    q = benchmark.pedantic(
        gb.evaluate, args=(cs, "borst"), kwargs={"max_time": 5.0}, rounds=3, iterations=1
    )
    e = q.extras
    benchmark.extra_info.update(
        rounds=e["rounds"],
        pieces=e["branch_relaxations"],
        symmetries=e["symmetries"],
        status=q.status,
        lower=q.margin,
        upper=e["upper"],
        load=os.getloadavg(),
    )
    assert q.force_closure
