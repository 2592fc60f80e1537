"""Grasps whose answer is known by hand, checked in every method where it is method-independent."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

import graspbench as gb
from graspbench.methods import get_spec

METHODS = gb.available_methods()
#: methods whose verdict on a clear-cut grasp must be the exact one (approximations may differ)
FAITHFUL = [m for m in METHODS if get_spec(m).family in ("exact", "polyhedral")]
MINE = ["l1_hull", "linf_hull", "lp"]
R = 0.05  # [m] object radius


def _options(method: str, cs: gb.ContactSet) -> dict[str, Any]:
    """Keep linf_hull's (edges + 1)^m points small in tests (729 at most)."""
    return {"edges": 4} if method == "linf_hull" and cs.m > 3 else {}


def _eval(cs: gb.ContactSet, method: str) -> gb.Quality:
    return gb.evaluate(cs, method=method, **_options(method, cs))


def antipodal(mu: float, **kwargs: Any) -> gb.ContactSet:
    p = [[0.0, 0.0, R], [0.0, 0.0, -R]]
    return gb.ContactSet(p, [[0.0, 0.0, -1.0], [0.0, 0.0, 1.0]], friction=mu, **kwargs)


def equator(m: int = 3, mu: float = 0.5, **kwargs: Any) -> gb.ContactSet:
    th = 2.0 * np.pi * np.arange(m) / m
    p = np.c_[np.cos(th), np.sin(th), np.zeros(m)] * R
    return gb.ContactSet(p, -p, friction=mu, **kwargs)


def one_face(mu: float) -> gb.ContactSet:
    """Four fingers on the top face of a box, all pushing down."""
    p = [[0.02, 0.02, R], [-0.02, 0.02, R], [-0.02, -0.02, R], [0.02, -0.03, R]]
    return gb.ContactSet(p, [[0.0, 0.0, -1.0]] * 4, friction=mu)


#: seven frictionless contacts on the faces of the cube [-1, 1]^3 (scaled by R) in form closure
FORM_CLOSURE_POINTS = np.array(
    [
        [1.0, -0.5, 0.5],
        [-1.0, 0.5, -0.5],
        [-0.5, 1.0, -0.5],
        [0.5, -1.0, 0.0],
        [0.5, -0.5, 1.0],
        [0.0, 0.0, -1.0],
        [0.5, 0.0, 1.0],
    ]
)
FORM_CLOSURE_NORMALS = np.array(
    [[-1, 0, 0], [1, 0, 0], [0, -1, 0], [0, 1, 0], [0, 0, -1], [0, 0, 1], [0, 0, -1]], dtype=float
)


def form_closure(drop: int | None = None) -> gb.ContactSet:
    keep = [i for i in range(7) if i != drop]
    return gb.ContactSet(FORM_CLOSURE_POINTS[keep] * R, FORM_CLOSURE_NORMALS[keep], friction=0.0)


# ---------------------------------------------------------------- two antipodal contacts
@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("mu", [0.2, 1.0, 5.0])
def test_two_antipodal_point_contacts_never_fc(method: str, mu: float) -> None:
    cs = antipodal(mu)
    assert gb.wrench.grasp_rank(cs) == 5
    q = _eval(cs, method)
    assert not q.force_closure
    assert q.margin <= 0.0
    if method in ("socp", *MINE):
        assert q.status == "rank_deficient"


@pytest.mark.parametrize("method", ["socp", *MINE])
def test_two_antipodal_point_contacts_rank_deficient_status(method: str) -> None:
    q = _eval(antipodal(1.0), method)
    assert q.status == "rank_deficient"
    assert q.extras["rank"] == 5


@pytest.mark.parametrize("method", FAITHFUL)
def test_two_antipodal_soft_fingers_fc(method: str) -> None:
    cs = antipodal(1.0, model="soft", torsional_friction=0.01)
    assert gb.wrench.grasp_rank(cs) == 6
    q = _eval(cs, method)
    assert q.force_closure
    assert q.margin > 0.0


@pytest.mark.parametrize("method", FAITHFUL)
def test_two_antipodal_soft_fingers_without_torsion_not_fc(method: str) -> None:
    q = _eval(antipodal(1.0, model="soft", torsional_friction=0.0), method)
    assert not q.force_closure


def test_soft_antipodal_exact_values() -> None:
    cs = antipodal(1.0, model="soft", torsional_friction=0.01)
    # f_n = 1 at each finger, no tangential force: s* = mu
    assert gb.evaluate(cs, method="socp").margin == pytest.approx(1.0, abs=1e-6)
    # symmetric: uniform weights over the 2 (8 + 2) primitives are feasible, and t* <= 1/N
    assert gb.evaluate(cs, method="lp").margin == pytest.approx(1.0 / 20.0, abs=1e-9)


# ---------------------------------------------------------------- three contacts at 120 deg
@pytest.mark.parametrize("method", METHODS)
def test_three_contacts_on_equator_fc(method: str) -> None:
    q = _eval(equator(3, mu=0.5), method)
    assert q.force_closure
    assert q.margin > 0.0


@pytest.mark.parametrize("mu", [0.1, 0.5, 1.0])
def test_three_contacts_on_equator_known_margins(mu: float) -> None:
    cs = equator(3, mu=mu)
    # normals through the centre and summing to 0: f_n = 1, f_t = 0 gives s* = mu (the bound)
    assert gb.evaluate(cs, method="socp").margin == pytest.approx(mu, abs=1e-6)
    for edges in (3, 4, 8):
        # uniform weights 1/N are feasible, and t* <= 1/N always
        t_star = gb.evaluate(cs, method="lp", edges=edges).margin
        assert t_star == pytest.approx(1.0 / (3 * edges), abs=1e-9)


@pytest.mark.parametrize("method", METHODS)
def test_three_frictionless_contacts_on_equator_not_fc(method: str) -> None:
    q = _eval(equator(3, mu=0.0), method)
    assert not q.force_closure


def test_equator_l1_below_linf_below_m_times_l1() -> None:
    cs = equator(3, mu=0.5)
    e1 = gb.evaluate(cs, method="l1_hull").margin
    einf = gb.evaluate(cs, method="linf_hull").margin
    assert 0.0 < e1 <= einf <= 3 * e1


# ---------------------------------------------------------------- box held on one face
@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("mu", [0.5, 3.0])
def test_box_on_one_face_not_fc(method: str, mu: float) -> None:
    q = _eval(one_face(mu), method)
    assert not q.force_closure
    assert q.margin <= 0.0


def test_box_on_one_face_l1_distance_is_one() -> None:
    # every primitive wrench has force -1 along z, so the distance is >= 1; it is exactly 1:
    # the fingers' xy positions surround the origin, so weights over the cone rings (each ring
    # averaging to its pure normal force) cancel the xy-forces and the torques.
    q = gb.evaluate(one_face(0.5), method="l1_hull")
    assert q.status == "degenerate"  # all points on the hyperplane f_z = -1
    assert q.margin == pytest.approx(-1.0, abs=1e-6)
    lp = gb.evaluate(one_face(0.5), method="lp")
    assert lp.status == "infeasible" and lp.margin == float("-inf")


# ---------------------------------------------------------------- form closure
def test_form_closure_configuration_is_valid() -> None:
    cs = form_closure()
    assert gb.wrench.grasp_rank(cs) == 6
    q = gb.evaluate(cs, method="socp")
    assert q.force_closure and q.margin > 0.5
    # any six of the seven cannot be in form closure (at least seven are needed)
    for drop in range(7):
        assert not gb.evaluate(form_closure(drop), method="socp").force_closure


@pytest.mark.parametrize("method", FAITHFUL)
def test_seven_frictionless_contacts_form_closure(method: str) -> None:
    q = _eval(form_closure(), method)
    assert q.force_closure
    assert q.margin > 0.0


@pytest.mark.parametrize("method", MINE)
@pytest.mark.parametrize("drop", [0, 3, 6])
def test_six_frictionless_contacts_not_form_closure(method: str, drop: int) -> None:
    q = _eval(form_closure(drop), method)
    assert not q.force_closure
    assert q.margin <= 0.0


def test_form_closure_polyhedral_values_do_not_depend_on_edges() -> None:
    # frictionless contacts have their normal alone, whatever the number of cone edges
    cs = form_closure()
    for method in MINE:
        a = gb.evaluate(cs, method=method, edges=3).margin
        b = gb.evaluate(cs, method=method, edges=12).margin
        assert a == pytest.approx(b, rel=1e-9), method
    # seven points: the L-inf set is the zonotope of seven segments, 2^7 points
    assert gb.evaluate(cs, method="linf_hull").extras["points"] == 128


# ---------------------------------------------------------------- rank < 6 never passes
def _rank_deficient(seed: int) -> gb.ContactSet:
    """Two point contacts, or any number on one line: no torque about that line, rank <= 5."""
    rng = np.random.default_rng(seed)
    if seed % 2 == 0:
        p = rng.normal(size=(2, 3)) * R
        n = -p + 0.3 * R * rng.normal(size=(2, 3))
        return gb.ContactSet(p, n, friction=3.0)
    m = 3 + seed % 3
    axis = rng.normal(size=3)
    p = np.outer(rng.uniform(-1.0, 1.0, m), axis / np.linalg.norm(axis)) * R
    return gb.ContactSet(p, rng.normal(size=(m, 3)), friction=2.0)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("seed", range(6))
def test_rank_deficient_grasps_never_pass(method: str, seed: int) -> None:
    cs = _rank_deficient(seed)
    assert gb.wrench.grasp_rank(cs) <= 5
    q = _eval(cs, method)
    assert not q.force_closure
    assert q.margin <= 0.0
    if method in ("socp", *MINE):
        assert q.status == "rank_deficient"
