"""The HiGHS-based checks keep working whatever else in the process set up HiGHS first."""

from __future__ import annotations

import subprocess
import sys

import highspy
import numpy as np
import pytest

import graspbench as gb
from graspbench.methods import _highs

TH = 2 * np.pi * np.arange(3) / 3
P3 = np.c_[np.cos(TH), np.sin(TH), np.zeros(3)] * 0.05
RING = gb.ContactSet(P3, -P3, friction=0.5)  # force closure; lp's t* = 1/24 for k = 8


def _solve_with_threads(threads: int) -> None:
    """A tiny LP solved by a fresh instance asking for ``threads``: fixes the global scheduler."""
    h = highspy.Highs()
    h.silent()
    h.setOptionValue("threads", threads)
    lp = highspy.HighsLp()
    lp.num_col_, lp.num_row_ = 1, 0
    lp.col_cost_ = np.array([1.0])
    lp.col_lower_, lp.col_upper_ = np.array([0.0]), np.array([1.0])
    h.passModel(lp)
    h.run()


@pytest.mark.parametrize(("method", "options"), [("lp", {"solver": "highs"}), ("ray_shooting", {})])
def test_checks_run_after_another_instance_fixed_a_two_thread_scheduler(method, options):
    expected = gb.evaluate(RING, method, **options)
    highspy.Highs.resetThreadScheduler(True)
    _solve_with_threads(2)
    q = gb.evaluate(RING, method, **options)
    assert q.status == "optimal" and q.margin == pytest.approx(expected.margin, rel=1e-9)


def test_lp_after_ray_shooting_in_a_fresh_process():
    code = (
        "import numpy as np, graspbench as gb\n"
        "th = 2 * np.pi * np.arange(3) / 3\n"
        "p = np.c_[np.cos(th), np.sin(th), np.zeros(3)] * 0.05\n"
        "cs = gb.ContactSet(p, -p, friction=0.5)\n"
        "gb.evaluate(cs, 'ray_shooting')\n"
        "q = gb.evaluate(cs, 'lp', solver='highs')\n"
        "print(q.status, repr(q.margin))\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    status, margin = done.stdout.split()  # two words: no HiGHS banner on stdout
    assert status == "optimal" and float(margin) == pytest.approx(1 / 24, rel=1e-9)


def test_thread_instances_are_silent_and_reused():
    a = _highs.thread_highs("test", presolve="off")
    assert _highs.thread_highs("test") is a

    def option(name):
        value = a.getOptionValue(name)  # highspy 1.16: (status, value)
        return value[1] if isinstance(value, tuple) else value

    assert option("threads") == 1 and option("output_flag") is False and option("presolve") == "off"


def test_lp_dense_simplex_gives_highs_t_star():
    # the compiled dense simplex against HiGHS on the same LPs: point contacts, frictionless ones
    # mixed in, soft fingers, and two-contact (rank-deficient) grasps; t* to 1e-12, and both say
    # infeasible on the same grasps (the dense method hands those to HiGHS)
    from graspbench.bench import sphere_grasps

    rng = np.random.default_rng(11)
    sets = []
    for m in (2, 4, 5):
        sets += sphere_grasps(m, 20, seed=3)
        v = rng.normal(size=(8, m, 3))
        v /= np.linalg.norm(v, axis=2, keepdims=True)
        n = -v + 0.3 * rng.normal(size=v.shape)
        for k in range(8):
            mu = np.where(rng.random(m) < 0.4, 0.0, 0.6)
            sets.append(gb.ContactSet(0.05 * v[k], n[k], mu))
            mut = rng.uniform(0.0, 0.02, size=m)
            sets.append(gb.ContactSet(0.05 * v[k], n[k], 0.5, model="soft", torsional_friction=mut))
    dense_answers = 0
    for cs in sets:
        q = gb.evaluate(cs, "lp")
        ref = gb.evaluate(cs, "lp", solver="highs")
        assert q.status == ref.status and q.force_closure == ref.force_closure
        a, b = q.extras["t_star"], ref.extras["t_star"]
        assert a == b if np.isinf(b) else abs(a - b) <= 1e-12, (a, b)
        dense_answers += q.extras.get("solver") != "highs"
    assert dense_answers >= 0.8 * len(sets), (dense_answers, len(sets))
