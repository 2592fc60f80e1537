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


# ---------------------------------------------------------------- unanswered checks
def _failing(spec, status):
    def run(cs, **options):
        # a check that stopped without an answer but still reports a (meaningless) margin
        return gb.Quality(False, -0.25, status=status)

    return dataclasses.replace(spec, run=run)


@pytest.mark.parametrize("status", ["solver_failed", "timeout"])
@pytest.mark.parametrize("method", gb.available_methods())
def test_an_unanswered_check_carries_no_verdict(method, status, monkeypatch):
    from graspbench import methods

    monkeypatch.setitem(methods._registry, method, _failing(methods.get_spec(method), status))
    cs = gb.ContactSet(P3, -P3, friction=0.5)
    q = gb.evaluate(cs, method)
    assert (q.force_closure, q.status) == (False, status)
    assert np.isnan(q.margin)
    batch = gb.evaluate_batch([cs, cs], method)
    assert batch.force_closure.tolist() == [False, False]
    assert np.isnan(batch.margin).all()


@pytest.mark.parametrize("method", ["socp", "cascade"])
def test_a_stopped_solver_gives_no_verdict_alone_or_in_a_batch(method):
    # a grasp that neither certificate decides, so that the cascade also reaches the solver
    cs = gb.ContactSet(
        [[0.05, 0, 0], [-0.05, 0, 0], [0, 0.05, 0]], [[-1, 0.2, 0], [1, 0, 0.3], [0, -1, 0]], 0.3
    )
    assert gb.evaluate(cs, "cascade").extras["decided_by"] == "socp"
    q = gb.evaluate(cs, method, max_iter=1)
    assert (q.force_closure, q.status) == (False, "solver_failed")
    assert np.isnan(q.margin)
    batch = gb.evaluate_batch(gb.ContactBatch([cs, cs]), method, max_iter=1)
    assert batch.status == ("solver_failed", "solver_failed")
    assert not batch.force_closure.any() and np.isnan(batch.margin).all()


# ---------------------------------------------------------------- options
def test_numpy_numbers_are_accepted_as_options():
    cs = gb.ContactSet(P3, -P3, friction=0.5)
    plain = gb.evaluate(cs, "lp", edges=8)
    q = gb.evaluate(cs, "lp", edges=np.int64(8))
    assert q.options["edges"] == 8 and type(q.options["edges"]) is int
    assert q.margin == plain.margin
    s = gb.evaluate(cs, "socp", tol=np.float64(1e-8), max_iter=np.int32(100))
    assert type(s.options["tol"]) is float and type(s.options["max_iter"]) is int
    assert s.margin == gb.evaluate(cs, "socp").margin


@pytest.mark.parametrize(
    ("method", "options", "needle"),
    [
        ("lp", {"edges": True}, "integer"),
        ("lp", {"edges": np.bool_(True)}, "integer"),
        ("lp", {"edges": 8.0}, "integer"),
        ("socp", {"tol": 1e-8 + 0j}, "number"),
        ("socp", {"tol": float("nan")}, "nan"),
        ("socp", {"tol": True}, "number"),
    ],
)
def test_bools_complex_and_nan_are_refused_as_options(method, options, needle):
    cs = gb.ContactSet(P3, -P3, friction=0.5)
    with pytest.raises(gb.OptionError, match=needle):
        gb.evaluate(cs, method, **options)


# ---------------------------------------------------------------- raw arrays
def _arrays(b=40, m=4, seed=0):
    from graspbench.bench import sphere_grasps

    sets = sphere_grasps(m, b, seed=seed)
    return sets, np.stack([c.positions for c in sets]), np.stack([c.normals for c in sets])


@pytest.mark.parametrize("method", ["ellipsoid", "socp", "cascade", "lp"])
def test_raw_arrays_give_the_answers_of_contact_sets(method):
    from graspbench.methods import ArrayBatch

    sets, p, n = _arrays()
    ref = gb.evaluate_batch(gb.ContactBatch(sets), method)
    for given in ({"positions": p, "normals": n, "friction": 0.5}, ArrayBatch(p, n, 0.5)):
        out = gb.evaluate_batch(given, method)
        assert out.force_closure.tolist() == ref.force_closure.tolist()
        np.testing.assert_allclose(out.margin, ref.margin, rtol=1e-9, atol=1e-10)


def test_raw_soft_arrays_and_per_contact_friction():
    from graspbench.methods import ArrayBatch

    sets, p, n = _arrays(b=20, seed=3)
    mu = np.linspace(0.2, 0.9, 20 * 4).reshape(20, 4)
    batch = ArrayBatch(p, n, mu, model="soft", torsional_friction=0.01, torque_scale=20.0)
    singles = [
        gb.evaluate(
            gb.ContactSet(
                p[k], n[k], mu[k], model="soft", torsional_friction=0.01, torque_scale=20.0
            ),
            "socp",
        )
        for k in range(20)
    ]
    out = gb.evaluate_batch(batch, "socp")
    assert out.force_closure.tolist() == [q.force_closure for q in singles]
    np.testing.assert_allclose(out.margin, [q.margin for q in singles], rtol=1e-8, atol=1e-9)
    assert batch[3].model == "soft" and batch[3].torque_scale == 20.0


@pytest.mark.parametrize(
    ("change", "needle"),
    [
        ({"positions": np.zeros((4, 3))}, r"positions: expected shape \(b, m, 3\)"),
        ({"normals": np.ones((5, 4, 3))}, "normals: expected shape"),
        ({"positions": "nan"}, "positions"),
        ({"friction": -0.1}, "friction: grasp 0, contact 0"),
        ({"friction": np.ones(3)}, "friction: expected a scalar"),
        ({"model": "hard"}, "model"),
        ({"model": "soft"}, "torsional_friction: required"),
        ({"torsional_friction": 0.01}, "only meaningful for model='soft'"),
        ({"center": np.zeros(2)}, "center: expected shape"),
        ({"torque_scale": 0.0}, "torque_scale: grasp 0"),
        ({"fmax": -1.0}, "fmax: grasp 0"),
        ({"colour": 1}, "unknown contact-array keys"),
    ],
)
def test_bad_raw_arrays_are_named(change, needle):
    _, p, n = _arrays(b=6)
    data = {"positions": p, "normals": n, "friction": 0.5, **change}
    with pytest.raises(gb.ContactSetError, match=needle):
        gb.evaluate_batch(data, "cascade")


def test_bad_raw_values_name_the_grasp_and_contact():
    _, p, n = _arrays(b=6)
    p = p.copy()
    p[2, 1, 0] = np.nan
    with pytest.raises(gb.ContactSetError, match=r"positions: value at index \(2, 1, 0\)"):
        gb.evaluate_batch({"positions": p, "normals": n}, "socp")
    n = n.copy()
    n[4, 3] = 0.0
    with pytest.raises(gb.ContactSetError, match="normals: grasp 4, contact 3"):
        gb.evaluate_batch({"positions": np.nan_to_num(p), "normals": n}, "socp")
    with pytest.raises(gb.ContactSetError, match="complex"):
        gb.evaluate_batch({"positions": p.astype(complex), "normals": n}, "socp")
    with pytest.raises(gb.ContactSetError, match="expected ContactSets"):
        gb.evaluate_batch(p, "socp")
