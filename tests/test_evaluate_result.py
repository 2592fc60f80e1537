"""``evaluate`` fills every registry field of the check's answer, the same for every check."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

import graspbench as gb
from graspbench.methods import resolve_options

TH = 2 * np.pi * np.arange(3) / 3
P3 = np.c_[np.cos(TH), np.sin(TH), np.zeros(3)] * 0.05


@pytest.mark.parametrize("method", gb.available_methods())
def test_evaluate_returns_a_complete_new_quality(method):
    cs = gb.ContactSet(P3, -P3, friction=0.5)
    q = gb.evaluate(cs, method)
    again = gb.evaluate(cs, method)
    assert type(q) is gb.Quality and q is not again
    assert q.method == method and q.options == resolve_options(method, {})
    assert q.contacts is cs and q.solve_time > 0.0
    assert q.force_closure is True and q.margin > 0.0 and q.status == "optimal"
    # the fast copy holds exactly the dataclass's fields, and they compare like a replace()
    assert set(vars(q)) == {f.name for f in dataclasses.fields(gb.Quality)}
    assert dataclasses.replace(q) == q
    with pytest.raises(dataclasses.FrozenInstanceError):
        q.margin = 1.0  # type: ignore[misc]
