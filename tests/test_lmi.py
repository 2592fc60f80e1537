"""The LMI check (Han, Trinkle & Li 2000) and its optimal grasping force."""

from __future__ import annotations

import numpy as np
import pytest

import graspbench as gb
from graspbench.methods.lmi import contact_lmi, optimal_grasping_force, svec
from graspbench.wrench import grasp_matrix


def _tripod(mu: float = 0.5) -> gb.ContactSet:
    th = 2 * np.pi * np.arange(3) / 3
    p = np.c_[np.cos(th), np.sin(th), np.zeros(3)] * 0.05
    return gb.ContactSet(p, -p, friction=mu)


def test_svec_keeps_the_trace_inner_product() -> None:
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=(2, 4, 4))
    a, b = a + a.T, b + b.T
    assert svec(a) @ svec(b) == pytest.approx(np.trace(a @ b))
    # Clarabel's order: upper triangle by columns
    m = np.arange(9.0).reshape(3, 3)
    m = m + m.T
    s2 = np.sqrt(2.0)
    expected = [m[0, 0], s2 * m[0, 1], m[1, 1], s2 * m[0, 2], s2 * m[1, 2], m[2, 2]]
    assert np.allclose(svec(m), expected)


def test_point_contact_lmi_min_eigenvalue_is_the_cone_slack() -> None:
    cs = _tripod(0.4)
    gm = grasp_matrix(cs)
    c = contact_lmi(cs, gm, 0)
    f = np.array([2.0, 0.3, -0.4])
    p = np.tensordot(f, c, axes=1)
    assert np.linalg.eigvalsh(p).min() == pytest.approx(0.4 * 2.0 - 0.5)


def test_soft_finger_lmi_min_eigenvalue_is_the_elliptic_slack() -> None:
    p = np.array([[0.05, 0.0, 0.0], [-0.05, 0.0, 0.0]])
    cs = gb.ContactSet(p, -p, friction=0.5, model="soft", torsional_friction=0.01)
    c = contact_lmi(cs, grasp_matrix(cs), 1)
    assert c.shape == (4, 4, 4)
    f = np.array([1.0, 0.1, 0.2, 0.004])
    slack = 0.5 * 1.0 - np.sqrt(0.1**2 + 0.2**2 + (0.5 / 0.01 * 0.004) ** 2)
    assert np.linalg.eigvalsh(np.tensordot(f, c, axes=1)).min() == pytest.approx(slack)


@pytest.mark.parametrize("form", ["cvxpy", "direct"])
def test_tripod_margin(form: str) -> None:
    q = gb.evaluate(_tripod(0.5), "lmi", form=form)
    exact = gb.evaluate(_tripod(0.5), "socp")
    assert q.force_closure and q.status == "optimal"
    assert q.margin == pytest.approx(exact.margin, abs=1e-6)
    assert q.residual().equilibrium < 1e-6


def test_scs_agrees_with_clarabel() -> None:
    a = gb.evaluate(_tripod(0.3), "lmi", form="cvxpy", solver="scs")
    b = gb.evaluate(_tripod(0.3), "lmi")
    assert a.margin == pytest.approx(b.margin, abs=1e-4)


def test_direct_is_the_default_form() -> None:
    q = gb.evaluate(_tripod(0.3), "lmi")
    assert q.options["form"] == "direct" and q.extras["form"] == "direct"


def test_cvxpy_form_cross_checks_the_direct_form_on_seeded_grasps() -> None:
    # point and soft contacts, m = 2..6, mixed normals: same verdict and status class, t* to 1e-6
    rng = np.random.default_rng(2026)
    closures = 0
    for k in range(24):
        m = int(rng.integers(2, 7))
        soft = k % 3 == 0
        p = rng.normal(size=(m, 3))
        p *= 0.05 / np.linalg.norm(p, axis=1)[:, None]
        n = -p + rng.normal(size=(m, 3)) * rng.choice([0.0, 0.3, 0.8])
        cs = gb.ContactSet(
            p,
            n / np.linalg.norm(n, axis=1)[:, None],
            friction=float(rng.choice([0.1, 0.3, 0.5, 1.0])),
            model="soft" if soft else "point",
            torsional_friction=0.01 if soft else None,
        )
        direct = gb.evaluate(cs, "lmi")
        modelled = gb.evaluate(cs, "lmi", form="cvxpy")
        assert direct.force_closure == modelled.force_closure
        assert (direct.status == "rank_deficient") == (modelled.status == "rank_deficient")
        td, tc = direct.extras["t_star"], modelled.extras["t_star"]
        assert td == pytest.approx(tc, abs=1e-6) or td == tc == -np.inf
        closures += direct.force_closure
    assert closures == 9  # both verdicts occur (9 of the 24 seeded grasps are force closure)


def test_two_point_contacts_are_rank_deficient() -> None:
    p = np.array([[0.05, 0.0, 0.0], [-0.05, 0.0, 0.0]])
    q = gb.evaluate(gb.ContactSet(p, -p, friction=0.8), "lmi", form="direct")
    assert not q.force_closure and q.status == "rank_deficient" and q.margin <= 0.0


def test_one_contact_has_no_internal_force() -> None:
    q = gb.evaluate(gb.ContactSet([[0.0, 0.0, 0.05]], [[0.0, 0.0, -1.0]]), "lmi")
    assert not q.force_closure and q.margin == -np.inf


def test_direct_form_needs_clarabel() -> None:
    with pytest.raises(gb.OptionError, match="direct"):
        gb.evaluate(_tripod(), "lmi", form="direct", solver="scs")
    with pytest.raises(gb.OptionError, match="form"):
        gb.evaluate(_tripod(), "lmi", form="sdp")


@pytest.mark.parametrize("form", ["direct", "cvxpy"])
def test_optimal_force_against_gravity(form: str) -> None:
    # three fingers on a horizontal circle hold 1 N: each carries 1/3 N tangentially, so the
    # least normal force is (1/3) / mu per finger
    mu = 0.5
    r = optimal_grasping_force(_tripod(mu), [0, 0, -1.0, 0, 0, 0], form=form)
    assert r.status == "optimal"
    assert r.objective == pytest.approx(3 * (1 / 3) / mu, rel=1e-6)
    assert r.normal_forces is not None
    assert np.allclose(r.normal_forces, 1 / 3 / mu, rtol=1e-5)
    assert r.residual is not None and r.residual.ok(1e-6)


def test_optimal_force_max_normal_and_margin() -> None:
    cs = _tripod(0.5)
    loose = optimal_grasping_force(cs, [0, 0, -1.0, 0, 0, 0], objective="max_normal")
    assert loose.objective == pytest.approx(2 / 3, rel=1e-6)
    # a margin 0.1 inside every cone costs extra normal force: mu f_n - |f_t| >= 0.1
    inside = optimal_grasping_force(cs, [0, 0, -1.0, 0, 0, 0], margin=0.1)
    assert inside.normal_forces is not None
    assert np.allclose(inside.normal_forces, (1 / 3 + 0.1) / 0.5, rtol=1e-5)


def test_optimal_force_infeasible_and_capped() -> None:
    # one finger pushing down cannot resist a sideways force larger than mu f_n with f_n <= 1
    cs = gb.ContactSet([[0.0, 0.0, 0.05]], [[0.0, 0.0, -1.0]], friction=0.5)
    r = optimal_grasping_force(cs, [-1.0, 0, 1.0, 0, 0, 0], fmax=1.0)
    assert r.status == "infeasible" and r.force is None and r.residual is None
    with pytest.raises(gb.OptionError, match="wrench"):
        optimal_grasping_force(cs, [0, 0, 1.0])
    with pytest.raises(gb.OptionError, match="objective"):
        optimal_grasping_force(cs, np.zeros(6), objective="min_norm")


def test_loading_the_checks_does_not_import_cvxpy():
    # cvxpy serves form="cvxpy" only; importing it costs over a second in every process
    import subprocess
    import sys

    code = "import sys, graspbench as gb; "
    code += "gb.methods.available_methods(); print('cvxpy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
