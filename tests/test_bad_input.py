"""Bad input raises typed graspbench errors naming what was wrong; no check crashes on odd sets."""

from __future__ import annotations

import re
from typing import Any

import numpy as np
import pytest
from scipy.spatial import QhullError

import graspbench as gb
from graspbench.methods import get_spec
from graspbench.quality import STATUSES

P3 = [[0.05, 0.0, 0.0], [-0.025, 0.04, 0.0], [-0.025, -0.04, 0.0]]
N3 = [[-1.0, 0.0, 0.0], [0.5, -0.8, 0.0], [0.5, 0.8, 0.0]]


def _with(values: list[list[float]], index: tuple[int, int], value: float) -> list[list[float]]:
    out = [list(row) for row in values]
    out[index[0]][index[1]] = value
    return out


# ---------------------------------------------------------------- ContactSet validation
@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_non_finite_positions(bad: float) -> None:
    with pytest.raises(gb.ContactSetError) as info:
        gb.ContactSet(_with(P3, (1, 2), bad), N3)
    text = str(info.value)
    assert "positions" in text and "(1, 2)" in text and str(bad) in text


def test_non_finite_normals() -> None:
    with pytest.raises(gb.ContactSetError) as info:
        gb.ContactSet(P3, _with(N3, (2, 0), float("nan")))
    text = str(info.value)
    assert "normals" in text and "(2, 0)" in text and "nan" in text


@pytest.mark.parametrize(
    ("field", "kwargs", "needle"),
    [
        ("friction", {"friction": [0.5, float("nan"), 0.5]}, "index 1 is nan"),
        ("center", {"center": [0.0, float("inf"), 0.0]}, "index 1 is inf"),
        (
            "torsional_friction",
            {"model": "soft", "torsional_friction": [0.01, 0.01, float("nan")]},
            "index 2 is nan",
        ),
        ("tangents", {"tangents": _with(N3, (0, 1), float("nan"))}, "index (0, 1) is nan"),
        ("torque_scale", {"torque_scale": float("nan")}, "nan"),
        ("fmax", {"fmax": float("inf")}, "inf"),
    ],
)
def test_non_finite_other_fields(field: str, kwargs: dict[str, Any], needle: str) -> None:
    with pytest.raises(gb.ContactSetError) as info:
        gb.ContactSet(P3, N3, **kwargs)
    text = str(info.value)
    assert text.startswith(field) and needle in text


def test_zero_normal() -> None:
    with pytest.raises(gb.ContactSetError) as info:
        gb.ContactSet(P3, [N3[0], N3[1], [0.0, 0.0, 0.0]])
    text = str(info.value)
    assert "normals" in text and "index 2" in text and "zero" in text and "[0.0, 0.0, 0.0]" in text


def test_negative_friction() -> None:
    with pytest.raises(gb.ContactSetError) as info:
        gb.ContactSet(P3, N3, friction=[0.5, -0.1, 0.3])
    text = str(info.value)
    assert "friction" in text and "index 1" in text and "-0.1" in text and ">= 0" in text
    with pytest.raises(gb.ContactSetError, match=r"friction: value at index 0 is -1\.0"):
        gb.ContactSet(P3, N3, friction=-1.0)


def test_negative_torsional_friction() -> None:
    with pytest.raises(gb.ContactSetError, match=r"torsional_friction: value at index 0 is -0\.5"):
        gb.ContactSet(P3, N3, model="soft", torsional_friction=-0.5)


def test_mismatched_lengths() -> None:
    with pytest.raises(gb.ContactSetError) as info:
        gb.ContactSet(P3, N3[:2])
    text = str(info.value)
    assert "normals" in text and "2 normals for 3 positions" in text and "(2, 3)" in text
    with pytest.raises(gb.ContactSetError, match=r"friction: expected a scalar or shape \(3,\)"):
        gb.ContactSet(P3, N3, friction=[0.5, 0.5])
    with pytest.raises(gb.ContactSetError, match=r"torsional_friction: .*shape \(2,\)"):
        gb.ContactSet(P3, N3, model="soft", torsional_friction=[0.1, 0.1])
    with pytest.raises(gb.ContactSetError, match=r"tangents: expected shape \(3, 3\)"):
        gb.ContactSet(P3, N3, tangents=N3[:2])


def test_bad_shapes() -> None:
    with pytest.raises(gb.ContactSetError, match=r"positions: expected shape \(m, 3\), got"):
        gb.ContactSet([[0.0, 1.0]], [[0.0, 1.0]])
    with pytest.raises(gb.ContactSetError, match=r"normals: expected shape \(m, 3\)"):
        gb.ContactSet(P3, [[1.0, 0.0, 0.0, 0.0]] * 3)
    with pytest.raises(gb.ContactSetError, match=r"center: expected shape \(3,\)"):
        gb.ContactSet(P3, N3, center=[0.0, 0.0])
    with pytest.raises(gb.ContactSetError, match="positions: cannot be read as numbers"):
        gb.ContactSet([["a", "b", "c"]], [[0.0, 0.0, 1.0]])


def test_no_contacts() -> None:
    with pytest.raises(gb.ContactSetError, match=r"positions: .*at least one contact \(m = 0\)"):
        gb.ContactSet(np.zeros((0, 3)), np.zeros((0, 3)))


def test_bad_model() -> None:
    with pytest.raises(gb.ContactSetError) as info:
        gb.ContactSet(P3, N3, model="rigid")
    text = str(info.value)
    assert "model" in text and "'rigid'" in text and "'point'" in text and "'soft'" in text


def test_soft_without_torsional_friction() -> None:
    with pytest.raises(gb.ContactSetError, match="torsional_friction: required for model='soft'"):
        gb.ContactSet(P3, N3, model="soft")
    with pytest.raises(gb.ContactSetError, match="torsional_friction: only meaningful"):
        gb.ContactSet(P3, N3, torsional_friction=0.01)


@pytest.mark.parametrize(
    ("kwargs", "pattern"),
    [
        ({"torque_scale": 0.0}, r"torque_scale: 0\.0 must be > 0"),
        ({"torque_scale": -2.0}, r"torque_scale: -2\.0 must be > 0"),
        ({"torque_scale": "big"}, r"torque_scale: 'big' is not a number"),
        ({"fmax": 0.0}, r"fmax: 0\.0 must be > 0"),
        ({"tangents": N3}, r"tangents: tangent at index 0 is parallel to its normal"),
    ],
)
def test_bad_scalars_and_tangents(kwargs: dict[str, Any], pattern: str) -> None:
    with pytest.raises(gb.ContactSetError, match=pattern):
        gb.ContactSet(P3, N3, **kwargs)


def test_errors_are_value_errors_and_graspbench_errors() -> None:
    with pytest.raises(ValueError):
        gb.ContactSet(P3, N3, friction=-1.0)
    with pytest.raises(gb.GraspbenchError):
        gb.ContactSet(P3, N3, friction=-1.0)


# ---------------------------------------------------------------- registry and options
def test_unknown_method_lists_installed() -> None:
    cs = gb.ContactSet(P3, N3)
    with pytest.raises(gb.MethodNotFound) as info:
        gb.evaluate(cs, method="magic")
    text = str(info.value)
    assert "'magic'" in text
    installed = gb.available_methods()
    assert {"socp", "l1_hull", "linf_hull", "lp"} <= set(installed)
    for name in installed:
        assert repr(name) in text
    with pytest.raises(gb.MethodNotFound):
        gb.evaluate_batch([cs], method="magic")


@pytest.mark.parametrize("method", gb.available_methods())
def test_unknown_option_lists_accepted(method: str) -> None:
    cs = gb.ContactSet(P3, N3)
    with pytest.raises(gb.OptionError) as info:
        gb.evaluate(cs, method=method, no_such_option=1)
    text = str(info.value)
    assert "no_such_option" in text and repr(method) in text
    for name in get_spec(method).options:
        assert f"{name}=" in text


@pytest.mark.parametrize("method", ["l1_hull", "linf_hull", "lp"])
@pytest.mark.parametrize("edges", [2, 0, 4.0, "8", True])
def test_bad_edges(method: str, edges: object) -> None:
    cs = gb.ContactSet(P3, N3)
    with pytest.raises(
        gb.OptionError, match=re.escape(f"edges: {edges!r} must be an integer >= 3")
    ):
        gb.evaluate(cs, method=method, edges=edges)


@pytest.mark.parametrize("method", ["linf_hull", "l1_hull"])
def test_bad_max_points(method: str) -> None:
    cs = gb.ContactSet(P3, N3)
    with pytest.raises(gb.OptionError, match="max_points: 0 must be an integer >= 1"):
        gb.evaluate(cs, method=method, max_points=0)


def test_l1_hull_refuses_a_hull_beyond_max_points_and_names_borst() -> None:
    th = 2 * np.pi * np.arange(4) / 4
    p = np.c_[np.cos(th), np.sin(th), 0.3 * np.cos(2 * th)] * 0.05
    cs = gb.ContactSet(p, -p, friction=0.5)  # force closure: qhull would be needed
    with pytest.raises(gb.ProblemTooLarge) as info:
        gb.evaluate(cs, method="l1_hull", edges=256)
    text = str(info.value)
    assert "1,024 primitive wrenches" in text and "max_points=1,000" in text
    assert "borst with edges=256" in text
    with pytest.raises(gb.ProblemTooLarge, match="max_points=100 "):
        gb.evaluate(cs, method="l1_hull", edges=32, max_points=100)
    assert gb.evaluate(cs, method="l1_hull", edges=32, max_points=128).force_closure
    # a grasp decided without qhull (here every wrench has f_z = -1: a flat set) is answered
    away = gb.ContactSet(p * [1, 1, 0] + [0, 0, 0.05], np.tile([0, 0, -1.0], (4, 1)), friction=0.5)
    q = gb.evaluate(away, method="l1_hull", edges=256)
    assert (q.force_closure, q.status) == (False, "degenerate") and q.margin < 0


def test_evaluate_rejects_non_contact_sets() -> None:
    with pytest.raises(gb.ContactSetError, match="expected a graspbench.ContactSet, got list"):
        gb.evaluate(P3, method="l1_hull")


def test_linf_hull_too_large_names_count_and_option() -> None:
    th = 2 * np.pi * np.arange(6) / 6
    p = np.c_[np.cos(th), np.sin(th), 0.3 * np.cos(3 * th)] * 0.05
    cs = gb.ContactSet(p, -p, friction=0.5)
    with pytest.raises(gb.ProblemTooLarge) as info:
        gb.evaluate(cs, method="linf_hull")
    text = str(info.value)
    assert "531,441 points" in text and "max_points=7,000" in text and "edges=8" in text
    with pytest.raises(gb.ProblemTooLarge, match="4,096 points"):
        gb.evaluate(cs, method="linf_hull", edges=3, max_points=4000)
    # a rank-deficient grasp gets its verdict whatever its size
    flat = gb.ContactSet(p, -p, friction=0.0)
    q = gb.evaluate(flat, method="linf_hull", max_points=1)
    assert (q.force_closure, q.status) == (False, "rank_deficient")


# ---------------------------------------------------------------- qhull errors
def _raise_qhull(message: str) -> Any:
    def fake(*args: object, **kwargs: object) -> None:
        raise QhullError(message)

    return fake


def _fc_grasp() -> gb.ContactSet:
    return gb.ContactSet(P3, N3, friction=0.5)


@pytest.mark.parametrize("method", ["l1_hull", "linf_hull"])
def test_unexpected_qhull_error_becomes_solver_error(
    method: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    import graspbench.methods._hull as hull

    monkeypatch.setattr(hull, "ConvexHull", _raise_qhull("QH6019 qhull input error: boom"))
    with pytest.raises(gb.SolverError, match="qhull failed on .* QH6019") as info:
        gb.evaluate(_fc_grasp(), method=method, edges=4)
    assert isinstance(info.value.__cause__, QhullError)


@pytest.mark.parametrize("method", ["l1_hull", "linf_hull"])
def test_flat_qhull_error_is_a_degenerate_verdict(
    method: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    import graspbench.methods._hull as hull

    monkeypatch.setattr(
        hull, "ConvexHull", _raise_qhull("QH6154 Qhull precision error: initial simplex is flat")
    )
    q = gb.evaluate(_fc_grasp(), method=method, edges=4)
    assert (q.force_closure, q.status) == (False, "degenerate")
    assert q.margin <= 0.0


def test_failed_distance_solve_gives_no_answer(monkeypatch: pytest.MonkeyPatch) -> None:
    import graspbench.methods.l1_hull as l1

    def fail(points: object) -> None:
        raise gb.SolverError("distance to the hull of 24 points: Clarabel MaxIterations")

    monkeypatch.setattr(l1, "distance_to_hull", fail)
    # every finger pushes towards -x: the origin is outside the hull
    outside = gb.ContactSet(P3, [[-1.0, 0.0, 0.0], [-1.0, 0.3, 0.0], [-1.0, -0.2, 0.1]])
    q = gb.evaluate(outside, method="l1_hull")
    # an unanswered check: not force closure, and no margin that could read as an answer
    assert (q.force_closure, q.status) == (False, "solver_failed") and np.isnan(q.margin)
    assert "MaxIterations" in q.extras["solver_status"]
    assert gb.evaluate(_fc_grasp(), method="l1_hull").force_closure  # inside: no distance


# ---------------------------------------------------------------- odd contact sets
def _odd_sets() -> dict[str, gb.ContactSet]:
    th = 2 * np.pi * np.arange(3) / 3
    ring = np.c_[np.cos(th), np.sin(th), np.zeros(3)] * 0.05
    return {
        "one": gb.ContactSet([[0.0, 0.0, 0.05]], [[0.0, 0.0, -1.0]], friction=0.8),
        "one_at_center": gb.ContactSet([[0.0, 0.0, 0.0]], [[0.0, 0.0, 1.0]]),
        "two": gb.ContactSet([[0.05, 0, 0], [-0.05, 0.01, 0]], [[-1, 0, 0], [1, 0, 0]]),
        "two_same": gb.ContactSet([[0.05, 0, 0]] * 2, [[-1, 0, 0]] * 2, friction=1.0),
        "coplanar_same_normal": gb.ContactSet(
            [[0.01, 0.0, 0.05], [-0.01, 0.02, 0.05], [0.0, -0.02, 0.05]],
            [[0.0, 0.0, -1.0]] * 3,
            friction=1.0,
        ),
        "collinear": gb.ContactSet(
            [[0.0, 0.0, -0.05], [0.0, 0.0, 0.0], [0.0, 0.0, 0.05]],
            [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
            friction=0.5,
        ),
        "repeated_fc": gb.ContactSet(
            np.vstack([ring, ring[:1]]), np.vstack([-ring, -ring[:1]]), friction=0.5
        ),
        "frictionless_three": gb.ContactSet(ring, -ring, friction=0.0),
        "soft_one": gb.ContactSet(
            [[0, 0, 0.05]], [[0, 0, -1]], friction=0.5, model="soft", torsional_friction=0.01
        ),
        "soft_two_same": gb.ContactSet(
            [[0, 0, 0.05]] * 2, [[0, 0, -1]] * 2, model="soft", torsional_friction=0.01
        ),
    }


NEVER_FC = {
    "one",
    "collinear",
    "one_at_center",
    "two",
    "two_same",
    "coplanar_same_normal",
    "frictionless_three",
    "soft_one",
    "soft_two_same",
}


@pytest.mark.parametrize("name", sorted(_odd_sets()))
@pytest.mark.parametrize("method", gb.available_methods())
def test_no_check_crashes_on_odd_sets(method: str, name: str) -> None:
    cs = _odd_sets()[name]
    # linf_hull's (k + 1)^m points: keep its default edges=8 to 3 contacts (729 points)
    options = {"edges": 4} if method == "linf_hull" and cs.m > 3 else {}
    try:
        q = gb.evaluate(cs, method=method, **options)
    except gb.ProblemTooLarge:
        assert method == "linf_hull", f"{method} refused {name}"
        return
    assert isinstance(q, gb.Quality)
    assert q.status in STATUSES
    assert q.force_closure == (q.margin > 0)
    if name in NEVER_FC:
        assert not q.force_closure, f"{method} calls {name} force closure"
    family = get_spec(method).family
    if name == "repeated_fc" and family in ("exact", "polyhedral"):
        assert q.force_closure, f"{method} misses closure of {name}"
