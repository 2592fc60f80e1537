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


@pytest.mark.parametrize("method", ["lp", "ray_shooting"])
def test_checks_run_after_another_instance_fixed_a_two_thread_scheduler(method):
    expected = gb.evaluate(RING, method)
    highspy.Highs.resetThreadScheduler(True)
    _solve_with_threads(2)
    q = gb.evaluate(RING, method)
    assert q.status == "optimal" and q.margin == pytest.approx(expected.margin, rel=1e-9)


def test_lp_after_ray_shooting_in_a_fresh_process():
    code = (
        "import numpy as np, graspbench as gb\n"
        "th = 2 * np.pi * np.arange(3) / 3\n"
        "p = np.c_[np.cos(th), np.sin(th), np.zeros(3)] * 0.05\n"
        "cs = gb.ContactSet(p, -p, friction=0.5)\n"
        "gb.evaluate(cs, 'ray_shooting')\n"
        "q = gb.evaluate(cs, 'lp')\n"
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
