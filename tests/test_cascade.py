"""The certified cascade: exact verdicts, each certificate rechecked here from scratch.

Tolerances: verdicts must equal ``socp``'s on every grasp with |s*| > 1e-6 (the boundary band is
excluded: there the answer is the solver's tolerance). Certificates are recomputed with numpy in
this file, not with graspbench's code: ``|G f|_inf <= 1e-9`` for the internal force, every cone
slack at least the reported lower bound (to 1e-12), and every support value of the separating
direction below zero. Bounds hold against socp's s* within 1e-7 (socp's own accuracy).
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from grasps import FORM_CLOSURE_BOX_N, FORM_CLOSURE_BOX_P, support_from_scratch

import graspbench as gb
from graspbench.bench import sphere_grasps
from graspbench.contacts import ContactBatch
from graspbench.methods import cascade

P2 = np.array([[0.05, 0.0, 0.0], [-0.05, 0.0, 0.0]])


def ring(m=3, mu=0.5, radius=0.05, **kw):
    th = 2 * np.pi * np.arange(m) / m
    p = radius * np.c_[np.cos(th), np.sin(th), np.zeros(m)]
    return gb.ContactSet(p, -p, mu, **kw)


# ------------------------------------------------------------ independent recomputation
def grasp_matrix_from_scratch(cs):
    """G over the wrench basis of DESIGN.md: f_n, [f_t1, f_t2] if mu > 0, [tau] if soft."""
    cols = []
    g = cs.torque_scale
    for i in range(cs.m):
        t1, t2, n = cs.frames[i, :, 0], cs.frames[i, :, 1], cs.frames[i, :, 2]
        r = cs.positions[i] - cs.center
        vecs = [n] + ([t1, t2] if cs.friction[i] > 0 else [])
        for v in vecs:
            cols.append(np.r_[v, g * np.cross(r, v)])
        if cs.torsional_friction is not None and cs.torsional_friction[i] > 0:
            cols.append(np.r_[0.0, 0.0, 0.0, g * n])
    return np.array(cols).T


def slacks_from_scratch(cs, f):
    """Per-contact cone slack mu f_n - |(f_t, (mu / mu_t) tau)| (mu read as 1 if mu = 0)."""
    out, j = [], 0
    for i in range(cs.m):
        mu = float(cs.friction[i])
        lead = mu if mu > 0 else 1.0
        fn = f[j]
        j += 1
        rest = []
        if mu > 0:
            rest += [f[j], f[j + 1]]
            j += 2
        if cs.torsional_friction is not None and cs.torsional_friction[i] > 0:
            rest.append(lead / cs.torsional_friction[i] * f[j])
            j += 1
        out.append(lead * fn - np.linalg.norm(rest))
    assert j == f.size
    return np.array(out)


def check_certificate(cs, q, s_star):
    """Recheck the certificate of a cascade answer; return the path that decided it."""
    path = q.extras["decided_by"]
    if path == "certified_positive":
        f = q.force
        g = grasp_matrix_from_scratch(cs)
        assert np.max(np.abs(g @ f)) <= 1e-9
        fn_sum = sum(f[j] for j in normal_indices(cs))
        assert fn_sum == pytest.approx(cs.m, rel=1e-12)
        assert slacks_from_scratch(cs, f).min() >= q.margin - 1e-12
        assert 0.0 < q.margin <= s_star + 1e-7  # a lower bound on s*
    elif path == "certified_negative":
        u = np.array(q.extras["direction"])
        assert np.linalg.norm(u) == pytest.approx(1.0)
        h = support_from_scratch(cs, u)
        assert h.max() < 0.0
        assert h.max() == pytest.approx(q.extras["max_support"], abs=1e-12)
        assert q.margin < 0.0 and q.margin >= s_star - 1e-7  # an upper bound on s*
    return path


def normal_indices(cs):
    out, j = [], 0
    for i in range(cs.m):
        out.append(j)
        j += 1 + 2 * (cs.friction[i] > 0)
        if cs.torsional_friction is not None and cs.torsional_friction[i] > 0:
            j += 1
    return out


# ------------------------------------------------------------------ hand-built cases
def test_rank_deficient_grasp_is_decided_by_rank():
    q = gb.evaluate(gb.ContactSet(P2, -P2, 0.5), "cascade")
    assert (q.force_closure, q.status, q.margin) == (False, "rank_deficient", 0.0)
    assert q.extras["decided_by"] == "rank" and q.extras["rank"] == 5


@pytest.mark.parametrize("mu", [0.1, 0.5, 1.3])
def test_symmetric_ring_is_certified_positive_with_the_exact_s_star(mu):
    cs = ring(3, mu)
    q = gb.evaluate(cs, "cascade")
    assert q.force_closure and q.extras["decided_by"] == "certified_positive"
    # the projection is the cone axes themselves: s* = mu, and the bound is tight
    assert q.margin == pytest.approx(mu, abs=1e-9)
    assert check_certificate(cs, q, mu) == "certified_positive"
    assert q.residual().ok(1e-9)


def test_all_fingers_pushing_one_way_is_certified_negative_and_infeasible():
    corners = np.array([[0.4, 0.4], [-0.4, 0.4], [-0.4, -0.4], [0.4, -0.4]])
    cs = gb.ContactSet(np.c_[corners, np.full(4, -0.5)], np.tile([0, 0, 1.0], (4, 1)), 0.8)
    q = gb.evaluate(cs, "cascade")
    assert q.extras["decided_by"] == "certified_negative"
    assert not q.force_closure and q.margin == float("-inf")  # socp: infeasible
    assert gb.evaluate(cs, "socp").status == "infeasible"
    assert check_certificate(cs, q, float("-inf")) == "certified_negative"


def test_tilted_one_sided_grasp_has_a_finite_upper_bound():
    p = np.array([[0.05, 0.0, -0.02], [-0.03, 0.04, -0.02], [-0.02, -0.04, -0.02]])
    n = np.array([[-0.3, 0.0, 1.0], [0.2, -0.3, 1.0], [0.1, 0.3, 1.0]])
    cs = gb.ContactSet(p, n, 0.3)
    q = gb.evaluate(cs, "cascade")
    s_star = gb.evaluate(cs, "socp").extras["s_star"]
    assert q.extras["decided_by"] == "certified_negative"
    assert np.isfinite(q.margin) and q.margin < 0
    check_certificate(cs, q, s_star)


def test_undecided_grasps_go_to_socp_with_its_answer():
    grasps = sphere_grasps(4, 80, seed=4)
    seen = 0
    for cs in grasps:
        q = gb.evaluate(cs, "cascade")
        if q.extras["decided_by"] != "socp":
            continue
        r = gb.evaluate(cs, "socp")
        assert (q.force_closure, q.margin, q.status) == (r.force_closure, r.margin, r.status)
        assert q.extras["s_star"] == r.extras["s_star"]
        seen += 1
    assert seen >= 5


def test_soft_fingers_and_frictionless_contacts():
    soft = gb.ContactSet(P2, -P2, 0.5, model="soft", torsional_friction=0.01)
    q = gb.evaluate(soft, "cascade")
    assert q.force_closure and q.extras["decided_by"] == "certified_positive"
    assert check_certificate(soft, q, 0.5) == "certified_positive"
    no_torsion = gb.ContactSet(P2, -P2, 0.5, model="soft", torsional_friction=0.0)
    assert gb.evaluate(no_torsion, "cascade").extras["decided_by"] == "rank"
    box = gb.ContactSet(FORM_CLOSURE_BOX_P, FORM_CLOSURE_BOX_N, 0.0)
    qb = gb.evaluate(box, "cascade")
    assert qb.force_closure and qb.force is not None and qb.force.shape == (7,)
    assert 0.0 < qb.margin <= 0.875 + 1e-7  # socp: s* = 0.875
    for drop in range(7):  # six frictionless contacts are never form closure
        keep = [i for i in range(7) if i != drop]
        cs = gb.ContactSet(FORM_CLOSURE_BOX_P[keep], FORM_CLOSURE_BOX_N[keep], 0.0)
        assert not gb.evaluate(cs, "cascade").force_closure


def test_positive_certificate_needs_more_than_the_decision_tolerance():
    # s* = mu: at 3e-8 it is below socp's boundary band (10 tol = 1e-7), at 1e-6 above it
    low = gb.evaluate(ring(3, 3e-8), "cascade")
    assert (low.force_closure, low.margin) == (False, 0.0)
    assert low.extras["decided_by"] == "socp"
    high = gb.evaluate(ring(3, 1e-6), "cascade")
    assert high.force_closure and high.margin == pytest.approx(1e-6, abs=1e-8)
    mid = gb.evaluate(ring(3, 1e-2), "cascade")
    assert mid.force_closure and mid.extras["decided_by"] == "certified_positive"


# ------------------------------------------------------------------ many seeded grasps
@functools.cache
def dataset():
    """2,300 seeded grasps (m 3-6; random friction, soft, frictionless mixed in), built on first
    use (not at collection: every xdist worker collects this module)."""
    sets = []
    for m in (3, 4, 5, 6):
        sets += sphere_grasps(m, 300, seed=20 + m)
    rng = np.random.default_rng(7)
    for cs in sphere_grasps(4, 300, seed=31):
        sets.append(cs.replace(friction=rng.uniform(0.05, 1.5, size=4)))
    for cs in sphere_grasps(4, 300, seed=32):
        sets.append(cs.replace(model="soft", torsional_friction=rng.uniform(0.0, 0.03)))
    for cs in sphere_grasps(5, 200, seed=33):
        mu = np.where(rng.random(5) < 0.4, 0.0, 0.6)
        sets.append(cs.replace(friction=mu))
    return sets


def test_agrees_with_socp_on_thousands_of_seeded_grasps():
    paths = {name: 0 for name in cascade.DECIDED_BY}
    compared = 0
    for cs in dataset():
        r = gb.evaluate(cs, "socp")
        s_star = r.extras.get("s_star", 0.0)
        q = gb.evaluate(cs, "cascade")
        path = check_certificate(cs, q, s_star)
        paths[path] += 1
        if r.status != "rank_deficient" and abs(s_star) <= 1e-6:
            continue  # the boundary band
        compared += 1
        assert q.force_closure == r.force_closure, (cs, q.extras, r.extras)
        assert (q.margin > 0) == (r.margin > 0)
    assert compared >= 1600
    # every path decides a share of these grasps
    assert min(paths.values()) > 0, paths
    assert paths["certified_positive"] + paths["certified_negative"] > 0.5 * len(dataset())


@pytest.mark.parametrize("model", ["point", "soft"])
def test_batch_equals_single(model):
    grasps = [cs for cs in dataset() if cs.model == model and cs.m == 4][:150]
    batch = gb.evaluate_batch(ContactBatch(grasps), "cascade")
    singles = [gb.evaluate(cs, "cascade") for cs in grasps]
    assert batch.force_closure.tolist() == [q.force_closure for q in singles]
    # the batch form's interior-point method ("ipm") decides some of what the single form
    # solves with socp; its margin is its certificate's bound, of the same sign
    ipm = batch.extras["decided_by"] == "ipm"
    rest = [q for q, i in zip(singles, ipm, strict=True) if not i]
    assert all(q.extras["decided_by"] == "socp" for q, i in zip(singles, ipm, strict=True) if i)
    assert [st for st, i in zip(batch.status, ipm, strict=True) if not i] == [
        q.status for q in rest
    ]
    assert batch.extras["decided_by"][~ipm].tolist() == [q.extras["decided_by"] for q in rest]
    np.testing.assert_allclose(batch.margin[~ipm], [q.margin for q in rest], rtol=1e-8, atol=1e-9)
    ipm_margins = [q.margin for q, i in zip(singles, ipm, strict=True) if i]
    assert ((batch.margin[ipm] > 0) == (np.array(ipm_margins) > 0)).all()


def _extreme_grasps(count=240, seed=123):
    """Seeded grasps far from the sphere's defaults: m 1-16, mu 1e-3-1e6 with frictionless
    contacts, soft fingers with and without torsion, torque scales 1e-2-1e3, radii 1 mm-10 m."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(count):
        m = int(rng.choice([1, 2, 3, 4, 5, 7, 10, 16]))
        v = rng.normal(size=(m, 3))
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        normals = -v + rng.uniform(0, 1) * rng.normal(size=(m, 3))
        mu = 10 ** rng.uniform(-3, 3, size=m) * (rng.random(m) > 0.2)
        if rng.random() < 0.1:
            mu = np.full(m, 1e6)
        kw = {}
        if rng.random() < 0.3:
            mut = 10 ** rng.uniform(-4, -1, size=m) * (rng.random(m) > 0.2)
            kw = {"model": "soft", "torsional_friction": mut}
        scale = None if rng.random() < 0.5 else 10 ** rng.uniform(-2, 3)
        radius = 10 ** rng.uniform(-3, 1)
        out.append(gb.ContactSet(radius * v, normals, mu, torque_scale=scale, **kw))
    return out


def test_extreme_grasps_agree_with_socp_and_batch_with_single():
    grasps = _extreme_grasps()
    singles = []
    for cs in grasps:
        q = gb.evaluate(cs, "cascade")
        r = gb.evaluate(cs, "socp")
        singles.append(q)
        s_star = r.extras.get("s_star", 0.0)
        check_certificate(cs, q, s_star)
        if r.status == "rank_deficient" or abs(s_star) > 1e-6:
            assert q.force_closure == r.force_closure
    groups: dict[tuple[int, str], list[int]] = {}
    for k, cs in enumerate(grasps):
        groups.setdefault((cs.m, cs.model), []).append(k)
    for idx in groups.values():
        batch = gb.evaluate_batch(ContactBatch([grasps[k] for k in idx]), "cascade")
        assert batch.force_closure.tolist() == [singles[k].force_closure for k in idx]
        names = ["socp" if n == "ipm" else n for n in batch.extras["decided_by"].tolist()]
        assert names == [singles[k].extras["decided_by"] for k in idx]


def test_batch_reads_the_boundary_band_as_socp_does():
    # grasps whose s* is 0 to socp's accuracy: the batch form's IPM bounds s* <= tol there and
    # answers "not force closure" with margin 0.0, socp's verdict and margin on them
    grasps = sphere_grasps(4, 600, seed=5)
    truth = [gb.evaluate(cs, "socp") for cs in grasps]
    band = [k for k, r in enumerate(truth) if abs(r.extras.get("s_star", 1.0)) <= 1e-9]
    assert len(band) >= 3
    bq = gb.evaluate_batch(ContactBatch([grasps[k] for k in band]), "cascade")
    assert not bq.force_closure.any() and not any(truth[k].force_closure for k in band)
    assert np.all(bq.margin == 0.0)
    assert "ipm" in set(bq.extras["decided_by"])
