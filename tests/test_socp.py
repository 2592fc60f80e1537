"""The exact SOCP check: known answers, residuals, an independent cvxpy model, solver errors."""

from __future__ import annotations

import numpy as np
import pytest
from grasps import FORM_CLOSURE_BOX_N, FORM_CLOSURE_BOX_P

import graspbench as gb
from graspbench.methods import _clarabel, socp
from graspbench.wrench import grasp_matrix, grasp_rank

BOX_P, BOX_N = FORM_CLOSURE_BOX_P, FORM_CLOSURE_BOX_N


def ring(m=3, mu=0.5, radius=0.05, **kw):
    th = 2 * np.pi * np.arange(m) / m
    p = radius * np.c_[np.cos(th), np.sin(th), np.zeros(m)]
    return gb.ContactSet(p, -p, mu, **kw)


def cvxpy_s_star(cs):
    """The SOCP of DESIGN.md written independently in cvxpy (over grasp_matrix)."""
    import cvxpy as cp  # here: every xdist worker collects this module, few run this

    gm = grasp_matrix(cs)
    f = cp.Variable(gm.n)
    s = cp.Variable()
    cons = [gm.matrix @ f == 0, sum(f[b.start] for b in gm.blocks) == cs.m]
    for i, b in enumerate(gm.blocks):
        fn = f[b.start]
        mu = float(cs.friction[i])
        parts = []
        if gm.friction_columns[i]:
            parts.append(f[b.start + 1 : b.start + 3])
        if gm.torsion_columns[i]:
            scale = (mu if mu > 0 else 1.0) / float(cs.torsional_friction[i])
            parts.append(scale * f[b.stop - 1 : b.stop])
        lead = mu * fn if gm.friction_columns[i] else fn
        if parts:
            cons.append(cp.SOC(lead - s, cp.hstack(parts)))
        else:
            cons.append(fn >= s)
    prob = cp.Problem(cp.Maximize(s), cons)
    prob.solve(solver=cp.CLARABEL)
    return prob.status, (None if s.value is None else float(s.value))


@pytest.mark.parametrize("mu", [0.1, 0.5, 1.3])
def test_three_contacts_at_120_degrees_s_star_is_mu(mu):
    q = gb.evaluate(ring(3, mu), "socp")
    assert q.force_closure
    assert q.status == "optimal"
    assert q.margin == pytest.approx(mu, abs=1e-7)
    assert q.extras["rank"] == 6
    assert q.residual().ok(1e-6)


def test_two_antipodal_point_contacts_rank_5():
    p = np.array([[0.05, 0, 0], [-0.05, 0, 0]])
    for mu in (0.5, 3.0):
        q = gb.evaluate(gb.ContactSet(p, -p, mu), "socp")
        assert q.extras["rank"] == 5
        assert not q.force_closure
        assert q.status == "rank_deficient"
        assert q.margin <= 0.0


def test_two_antipodal_soft_fingers():
    p = np.array([[0.05, 0, 0], [-0.05, 0, 0]])
    soft = gb.ContactSet(p, -p, 0.5, model="soft", torsional_friction=0.01)
    q = gb.evaluate(soft, "socp")
    assert q.extras["rank"] == 6
    assert q.force_closure
    # f_n = 1, no tangential force, no torsion: s* = mu
    assert q.margin == pytest.approx(0.5, abs=1e-7)
    assert q.residual().ok(1e-6)
    no_torsion = gb.ContactSet(p, -p, 0.5, model="soft", torsional_friction=0.0)
    q0 = gb.evaluate(no_torsion, "socp")
    assert q0.extras["rank"] == 5
    assert (q0.force_closure, q0.status) == (False, "rank_deficient")


def test_seven_frictionless_contacts_form_closure():
    cs = gb.ContactSet(BOX_P, BOX_N, 0.0)
    q = gb.evaluate(cs, "socp")
    assert q.force_closure
    assert q.margin == pytest.approx(0.875, abs=1e-6)
    assert q.residual().ok(1e-6)
    assert q.force.shape == (7,)  # one column per frictionless contact
    for drop in range(7):  # six frictionless contacts are never form closure
        keep = [i for i in range(7) if i != drop]
        assert not gb.evaluate(gb.ContactSet(BOX_P[keep], BOX_N[keep], 0.0), "socp").force_closure


def test_one_contact_is_never_force_closure():
    for mu in (0.0, 0.5, 5.0):
        q = gb.evaluate(gb.ContactSet([[0.0, 0.0, 0.05]], [[0.0, 0.0, -1.0]], mu), "socp")
        assert not q.force_closure
        assert q.margin <= 0.0
    soft = gb.ContactSet([[0, 0, 0.05]], [[0, 0, -1]], 1.0, model="soft", torsional_friction=0.02)
    assert not gb.evaluate(soft, "socp").force_closure


def test_box_held_on_one_face_only():
    corners = np.array([[0.4, 0.4], [-0.4, 0.4], [-0.4, -0.4], [0.4, -0.4]])
    p = np.c_[corners, np.full(4, -0.5)]
    cs = gb.ContactSet(p, np.tile([0.0, 0.0, 1.0], (4, 1)), 0.8)
    q = gb.evaluate(cs, "socp")
    assert grasp_rank(cs) == 6
    assert not q.force_closure
    assert q.status == "infeasible"
    assert q.margin == float("-inf")


def test_build_socp_matches_a_dense_model_from_grasp_matrix():
    rng = np.random.default_rng(4)
    for trial in range(30):
        m = int(rng.integers(1, 6))
        v = rng.normal(size=(m, 3))
        p, n = 0.05 * v, -v + 0.3 * rng.normal(size=(m, 3))
        mu = rng.uniform(0.2, 1.0, size=m) * (rng.random(m) < 0.7)
        if trial % 2:
            mut = rng.uniform(0.0, 0.02, size=m) * (rng.random(m) < 0.7)
            cs = gb.ContactSet(p, n, mu, model="soft", torsional_friction=mut)
        else:
            cs = gb.ContactSet(p, n, mu)
        gm = grasp_matrix(cs)
        _, q, a, b, cones, nf = socp.build_socp(cs)
        assert nf == gm.n
        dense = a.toarray()
        np.testing.assert_allclose(dense[:6, : gm.n], gm.matrix, atol=1e-15)
        assert b[6] == m
        assert np.array_equal(
            dense[6, : gm.n] != 0, np.isin(np.arange(gm.n), [bl.start for bl in gm.blocks])
        )
        assert q[-1] == -1.0
        sizes = [bl.stop - bl.start for bl in gm.blocks]
        n_soc = sum(size > 1 for size in sizes)
        assert len(cones) == 1 + n_soc + (min(sizes) == 1)
        assert dense.shape == (7 + sum(sizes), gm.n + 1)


def test_matches_independent_cvxpy_model():
    rng = np.random.default_rng(12)
    for trial in range(12):
        m = int(rng.integers(2, 6))
        v = rng.normal(size=(m, 3))
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        mu = rng.uniform(0.2, 1.0, size=m)
        if trial % 3 == 2:
            mu = mu * (rng.random(m) < 0.5)
        if trial % 3 == 1:
            cs = gb.ContactSet(
                0.05 * v,
                -v + 0.3 * rng.normal(size=(m, 3)),
                mu,
                model="soft",
                torsional_friction=rng.uniform(0.001, 0.02, size=m),
            )
        else:
            cs = gb.ContactSet(0.05 * v, -v + 0.3 * rng.normal(size=(m, 3)), mu)
        q = gb.evaluate(cs, "socp")
        status, s_ref = cvxpy_s_star(cs)
        if q.status == "infeasible":
            assert status == "infeasible"
            continue
        assert status == "optimal"
        assert q.extras["s_star"] == pytest.approx(s_ref, abs=1e-6)
        res = q.residual()
        assert res.equilibrium < 1e-6
        if q.extras["s_star"] > 0:  # strictly inside every cone
            assert res.cone <= 1e-6


def test_residual_of_returned_force_on_random_grasps():
    rng = np.random.default_rng(9)
    checked = 0
    for _ in range(80):
        v = rng.normal(size=(4, 3))
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        cs = gb.ContactSet(0.05 * v, -v + 0.3 * rng.normal(size=(4, 3)), 0.7)
        q = gb.evaluate(cs, "socp")
        if q.force_closure:
            checked += 1
            assert q.residual().ok(1e-6)
            assert q.residual().normal_sum == pytest.approx(4.0, abs=1e-6)
    assert checked > 10


def test_library_errors_become_solver_error(monkeypatch):
    def boom(*args, **kwargs):
        raise RuntimeError("kkt factorisation exploded")

    monkeypatch.setattr(socp.clarabel, "DefaultSolver", boom)
    with pytest.raises(gb.SolverError, match="kkt factorisation exploded") as info:
        gb.evaluate(ring(3), "socp")
    assert isinstance(info.value.__cause__, RuntimeError)


def test_solver_that_stops_reports_failure(monkeypatch):
    class Stopped:
        status = socp.clarabel.SolverStatus.MaxIterations
        iterations = 100
        x = [0.0] * 10

    class Solver:
        def __init__(self, *args):
            pass

        def solve(self):
            return Stopped()

    monkeypatch.setattr(socp.clarabel, "DefaultSolver", Solver)
    q = gb.evaluate(ring(3), "socp")
    assert (q.force_closure, q.status) == (False, "solver_failed")
    assert np.isnan(q.margin)  # an unanswered check carries no margin
    assert "MaxIterations" in q.extras["solver_status"]


@pytest.mark.parametrize(
    ("options", "needle"),
    [({"tol": 0.0}, "tol"), ({"max_iter": 0}, "max_iter"), ({"eps": 1}, "accepted")],
)
def test_bad_options(options, needle):
    with pytest.raises(gb.OptionError, match=needle):
        gb.evaluate(ring(3), "socp", **options)


def test_falls_back_to_scipy_matrices_when_clarabel_wants_them(monkeypatch):
    real = socp.clarabel.DefaultSolver
    calls = []

    def picky(p, q, a, b, cones, settings):
        calls.append(type(a).__name__)
        if not hasattr(a, "tocsc"):
            raise AttributeError("'Csc' object has no attribute 'tocsc'")
        return real(p, q, a, b, cones, settings)

    monkeypatch.setattr(_clarabel, "_light_csc", [True])
    monkeypatch.setattr(socp.clarabel, "DefaultSolver", picky)
    q = gb.evaluate(ring(3, 0.5), "socp")
    assert q.margin == pytest.approx(0.5, abs=1e-7)
    assert calls == ["Csc", "csc_matrix"]
    assert _clarabel._light_csc == [False]
    gb.evaluate(ring(3, 0.5), "socp")
    assert calls[-1] == "csc_matrix"


def test_rank_certificate_agrees_with_the_svd_and_never_certifies_a_deficient_matrix():
    # checked against numpy's SVD count (RANK_TOL), not the eigenvalue route it replaces
    from graspbench.methods._common import rank6_certified
    from graspbench.wrench import RANK_TOL

    rng = np.random.default_rng(3)
    certified = 0
    for k in range(400):
        g = rng.normal(size=(6, 12))
        u, s, vt = np.linalg.svd(g, full_matrices=False)
        # singular value ratios from 1 down to 1e-12 (rank 5 to the SVD below 1e-9), never
        # exactly at 1e-9, where two SVDs may round either way
        s[-1] = s[0] * 10.0 ** -(12 * (k + 0.5) / 400)
        g = (u * s) @ vt
        svd_rank = int(np.sum(np.linalg.svd(g, compute_uv=False) > RANK_TOL * s[0]))
        if rank6_certified(g):
            certified += 1
            assert svd_rank == 6, (k, s[-1] / s[0])
        assert socp.rank(g) == svd_rank, (k, s[-1] / s[0])
    # ratios above ~1e-5 are certified; the rest went to the SVD and still got its answer
    assert 150 <= certified <= 250, certified
    assert not rank6_certified(np.zeros((6, 12)))
    assert not rank6_certified(rng.normal(size=(6, 5)))  # at most rank 5


def test_single_problem_g_and_rank_agree_with_grasp_rank_near_degenerate_grasps():
    # three contacts pulled onto one line by eps: rank 6 well away from it, rank 5 on it; the
    # certificate holds only where the SVD counts rank 6, the rest goes to the SVD
    from graspbench.wrench import grasp_rank

    base = np.array([[0.05, 0.0, 0.0], [-0.05, 0.0, 0.0], [0.0, 0.05, 0.0]])
    certified = 0
    for eps in (1.0, 1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 0.0):
        p = base.copy()
        p[2, 1] *= eps
        for model in ("point", "soft"):
            kw = {"model": "soft", "torsional_friction": 0.01} if model == "soft" else {}
            cs = gb.ContactSet(p, -p + [0.0, 0.0, 0.01], 0.5, **kw)
            st, g, _, ok = socp.single_problem(cs)
            np.testing.assert_allclose(g, grasp_matrix(cs).matrix, atol=1e-15)
            rank = grasp_rank(cs)
            certified += ok
            assert not ok or rank == 6, (eps, model)
            assert gb.evaluate(cs, "socp").extras["rank"] == rank, (eps, model)
    assert 2 <= certified < 16, certified


def varied_grasps(count, seed):
    """Seeded grasps of 1-8 contacts: point or soft, some frictionless or without torsion,
    some nearly collinear (rank deficient), a centre off the origin."""
    rng = np.random.default_rng(seed)
    out = []
    for k in range(count):
        m = int(rng.integers(1, 9))
        p = rng.normal(size=(m, 3)) * 0.05
        if k % 5 == 4:
            p[:, 1:] *= 10.0 ** -float(rng.integers(0, 14))
        n = -p + 0.3 * rng.normal(size=(m, 3))
        mu = rng.uniform(0.0, 1.0, m)
        mu[rng.random(m) < 0.3] = 0.0
        kw = {"center": rng.normal(size=3) * 0.01}
        if k % 3 == 0:
            mut = rng.uniform(0.0, 0.02, m)
            mut[rng.random(m) < 0.3] = 0.0
            kw.update(model="soft", torsional_friction=mut)
        out.append(gb.ContactSet(p, n, mu, **kw))
    return out


def test_single_problem_is_the_batch_arithmetic_bit_for_bit():
    # single_problem gathers G and A's values from one buffer; the batch path (_columns,
    # _values: concatenation, column order, CSC source index) is the computation it replaced:
    # the same bits, signed zeros included, so Clarabel gets the same data
    from graspbench.bench import sphere_grasps

    grasps = varied_grasps(300, 11) + sphere_grasps(4, 50, 2)
    for cs in grasps:
        st, g, values, _ = socp.single_problem(cs)
        tors = None if cs.torsional_friction is None else cs.torsional_friction[None]
        gamma = np.array([cs.torque_scale])
        g_ref = socp._columns(cs.positions[None], cs.frames[None], cs.center[None], gamma, st)
        v_ref = socp._values(g_ref, cs.friction[None], tors, st)[0]
        assert g.shape == (6, st.n) and values.shape == (st.nnz,)
        assert g.tobytes() == g_ref[0].tobytes(), cs
        assert values.tobytes() == v_ref.tobytes(), cs
    # all-friction point contacts skip building the pattern: the same cached structure
    cs = grasps[-1]
    assert socp._structure_of(cs) is socp._structure(*socp._kinds(cs))


def test_rank_certificate_proves_its_ratio_at_every_scale_and_width():
    # certified => sigma_min / sigma_max > RANK_CERTIFY (what the docstring proves), checked by
    # numpy's SVD on ratios swept densely across the threshold, at scales 1e-60..1e60, widths
    # n = 6..600; matrices outside the guarded range of |G|_F^2 are never certified
    from graspbench.methods._common import RANK_CERTIFY, rank6_certified

    rng = np.random.default_rng(5)
    certified = refused = 0
    for k in range(600):
        n = (6, 12, 28, 600)[k % 4]
        g = rng.normal(size=(6, n))
        u, s, vt = np.linalg.svd(g, full_matrices=False)
        s[-1] = s[0] * RANK_CERTIFY * 10.0 ** (2.0 * k / 600 - 0.5)  # 0.3x .. 30x the bound
        scale = 10.0 ** float(rng.uniform(-60, 60))
        g = ((u * s) @ vt) * scale
        sv = np.linalg.svd(g, compute_uv=False)
        ok = rank6_certified(g)
        certified += ok
        refused += not ok
        if ok:
            assert sv[-1] > RANK_CERTIFY * sv[0], (k, sv[-1] / sv[0])
        if sv[-1] < RANK_CERTIFY * sv[0]:
            assert not ok, k
    assert certified > 150 and refused > 150, (certified, refused)
    g = rng.normal(size=(6, 12))
    assert rank6_certified(g)
    assert not rank6_certified(g * 1e-80)  # |G|_F^2 below 1e-150: left to the SVD
    assert not rank6_certified(g * 1e80)
    assert not rank6_certified(g[:5])  # not 6 rows
    assert socp.rank(g * 1e-80) == socp.rank(g * 1e80) == 6  # the SVD still answers


def test_evaluate_copies_the_checks_quality_as_replace_would(monkeypatch):
    import dataclasses

    from graspbench import methods

    kept = gb.Quality(True, 0.25, status="optimal", extras={"s_star": 0.25})
    spec = methods.get_spec("socp")
    monkeypatch.setitem(
        methods._registry, "socp", dataclasses.replace(spec, run=lambda cs, **o: kept)
    )
    cs = ring(3)
    q = gb.evaluate(cs, "socp")
    ref = dataclasses.replace(
        kept,
        method="socp",
        options={"tol": 1e-8, "max_iter": 100},
        solve_time=q.solve_time,
        contacts=cs,
    )
    assert q == ref and q is not kept
    assert (kept.method, kept.options, kept.solve_time, kept.contacts) == ("", {}, 0.0, None)
    # an undecided status gets no verdict, whatever the check returned
    late = gb.Quality(True, 0.3, status="timeout")
    monkeypatch.setitem(
        methods._registry, "socp", dataclasses.replace(spec, run=lambda cs, **o: late)
    )
    q = gb.evaluate(cs, "socp")
    assert (q.force_closure, np.isnan(q.margin), q.status) == (False, True, "timeout")
    assert (late.force_closure, late.margin) == (True, 0.3)

    class Tagged(gb.Quality):
        pass

    tagged = Tagged(False, 0.0, status="solver_failed")
    monkeypatch.setitem(
        methods._registry, "socp", dataclasses.replace(spec, run=lambda cs, **o: tagged)
    )
    q = gb.evaluate(cs, "socp")
    assert type(q) is Tagged and q.status == "solver_failed"
    assert (q.force_closure, np.isnan(q.margin), q.method) == (False, True, "socp")


def test_default_options_are_validated_once_and_handed_out_as_new_dicts(monkeypatch):
    import dataclasses

    from graspbench import methods

    first = methods.resolve_options("socp", {})
    first["tol"] = 5.0  # the caller's copy: the next call still gets the defaults
    assert methods.resolve_options("socp", {}) == {"tol": 1e-8, "max_iter": 100}
    checked = []
    spec = dataclasses.replace(
        methods.get_spec("socp"),
        options={"tol": 1e-6, "max_iter": 7},
        check_options=lambda o: checked.append(dict(o)),
    )
    monkeypatch.setitem(methods._registry, "socp", spec)
    assert methods.resolve_options("socp", {}) == {"tol": 1e-6, "max_iter": 7}
    assert methods.resolve_options("socp", {}) == {"tol": 1e-6, "max_iter": 7}
    assert len(checked) == 1  # a new spec is checked once, then its checked defaults copied
    spec.options["max_iter"] = 9  # defaults changed in place: checked again
    assert methods.resolve_options("socp", {})["max_iter"] == 9
    assert len(checked) == 2
    monkeypatch.undo()
    assert methods.resolve_options("socp", {}) == {"tol": 1e-8, "max_iter": 100}
