"""The ellipsoid check (seed eq. (9)-(10)) against an independent evaluation written here."""

from __future__ import annotations

import math

import numpy as np
import pytest
from grasps import FORM_CLOSURE_BOX_N, FORM_CLOSURE_BOX_P

import graspbench as gb
from graspbench.wrench import grasp_rank

CT = 1.0 / math.sqrt(2.0)


def reference_f(cs, alpha=CT, tangential=CT, fmax=None, wrench=None, mu_t_axis=True):
    """Eq. (10) with plain loops: explicit A_i, its explicit inverse, G A^-1 G^T inverted."""
    fm = cs.fmax if fmax is None else fmax
    m = cs.m
    soft = cs.model == "soft"
    k = 4 if soft else 3
    g = np.zeros((6, k * m))
    a_inv = np.zeros((k * m, k * m))
    centre = np.zeros(k * m)
    for i in range(m):
        r = cs.positions[i] - cs.center
        for j in range(3):
            e = np.zeros(3)
            e[j] = 1.0
            g[:3, k * i + j] = e
            g[3:, k * i + j] = cs.torque_scale * np.cross(r, e)
        u = cs.frames[i]
        a_t = tangential * cs.friction[i] * fm
        a_n = alpha * fm
        a = u @ np.diag([1 / a_t**2, 1 / a_t**2, 1 / a_n**2]) @ u.T
        block = np.linalg.inv(a)
        if soft:
            g[3:, k * i + 3] = cs.torque_scale * cs.normals[i]
            a_tau = tangential * cs.torsional_friction[i] * fm
            full = np.zeros((4, 4))
            full[:3, :3] = block
            full[3, 3] = a_tau**2
            block = full
        a_inv[k * i : k * i + k, k * i : k * i + k] = block
        centre[k * i : k * i + 3] = fm * cs.normals[i]
    w = np.zeros(6)
    if wrench is not None:
        w = -np.asarray(wrench, dtype=float)
        w[3:] *= cs.torque_scale
    d = w - g @ centre
    return float(d @ np.linalg.inv(g @ a_inv @ g.T) @ d)


def random_grasp(rng, m, *, soft=False, mu=None):
    v = rng.normal(size=(m, 3))
    v /= np.linalg.norm(v, axis=1, keepdims=True)
    normals = -v + 0.4 * rng.normal(size=(m, 3))
    friction = rng.uniform(0.2, 1.0, size=m) if mu is None else mu
    if soft:
        return gb.ContactSet(
            0.05 * v,
            normals,
            friction,
            model="soft",
            torsional_friction=rng.uniform(0.001, 0.02, size=m),
        )
    return gb.ContactSet(0.05 * v, normals, friction, fmax=rng.uniform(0.5, 5.0))


def ring(m=3, mu=0.5, beta=0.0, radius=0.05, **kw):
    th = 2 * np.pi * np.arange(m) / m
    radial = np.c_[np.cos(th), np.sin(th), np.zeros(m)]
    normals = -radial * np.cos(beta) + np.array([0.0, 0.0, np.sin(beta)])
    return gb.ContactSet(radius * radial, normals, mu, **kw)


@pytest.mark.parametrize("m", [3, 4, 5, 6])
def test_matches_independent_evaluation(m):
    rng = np.random.default_rng(100 + m)
    for _ in range(15):
        cs = random_grasp(rng, m)
        options = {"alpha": rng.uniform(0.2, 0.9), "tangential": rng.uniform(0.3, 1.0)}
        q = gb.evaluate(cs, "ellipsoid", **options)
        ref = reference_f(cs, **options)
        assert q.status == "optimal"
        assert q.extras["f_value"] == pytest.approx(ref, rel=1e-8, abs=1e-10)
        assert q.margin == pytest.approx(m - ref, rel=1e-8, abs=1e-9)
        assert q.force_closure == (m - ref > 0)


def test_matches_independent_evaluation_with_wrench_fmax_threshold():
    rng = np.random.default_rng(7)
    for _ in range(10):
        cs = random_grasp(rng, 4)
        wrench = rng.normal(size=6) * np.array([1, 1, 1, 0.02, 0.02, 0.02])
        q = gb.evaluate(cs, "ellipsoid", wrench=wrench, fmax=3.0, threshold=0.01)
        ref = reference_f(cs, fmax=3.0, wrench=wrench)
        assert q.margin == pytest.approx(4 - ref - 0.01, rel=1e-8, abs=1e-9)


@pytest.mark.parametrize("gamma", [0.5, 5.0, 200.0])
def test_matches_independent_evaluation_any_torque_scale(gamma):
    rng = np.random.default_rng(int(gamma * 10))
    for soft in (False, True):
        for _ in range(5):
            cs = random_grasp(rng, 4, soft=soft).replace(torque_scale=gamma)
            wrench = rng.normal(size=6) * 0.1
            q = gb.evaluate(cs, "ellipsoid", wrench=wrench)
            bq = gb.evaluate_batch(gb.ContactBatch([cs]), "ellipsoid", wrench=wrench)
            ref = reference_f(cs, wrench=wrench)
            assert q.margin == pytest.approx(4 - ref, rel=1e-7, abs=1e-8)
            assert bq.margin[0] == pytest.approx(q.margin, rel=1e-9, abs=1e-9)


def test_soft_finger_matches_independent_evaluation():
    rng = np.random.default_rng(11)
    for m in (2, 3, 4):
        for _ in range(5):
            cs = random_grasp(rng, m, soft=True)
            q = gb.evaluate(cs, "ellipsoid")
            assert q.status == "optimal"
            assert q.margin == pytest.approx(m - reference_f(cs), rel=1e-8, abs=1e-9)


def test_three_contacts_at_120_degrees():
    cs = ring(3, mu=0.5)
    q = gb.evaluate(cs, "ellipsoid")
    # the centres fmax n_i balance exactly: f(0) = 0, margin = m
    assert q.force_closure
    assert q.margin == pytest.approx(3.0, abs=1e-12)
    assert gb.evaluate(cs, "ellipsoid", threshold=0.25).margin == pytest.approx(2.75, abs=1e-12)


def test_gravity_wrench_reduces_the_margin():
    cs = ring(3, mu=0.5, fmax=5.0)
    weight = np.array([0.0, 0.0, -9.81 * 0.3, 0.0, 0.0, 0.0])  # 300 g
    q = gb.evaluate(cs, "ellipsoid", wrench=weight)
    assert q.margin == pytest.approx(3.0 - reference_f(cs, wrench=weight), rel=1e-10)
    assert 0 < q.margin < 3.0
    heavy = gb.evaluate(cs, "ellipsoid", wrench=20 * weight)  # 6 kg: too heavy
    assert not heavy.force_closure


def test_antipodal_pair_is_rank_deficient():
    p = np.array([[0.05, 0, 0], [-0.05, 0, 0]])
    for mu in (0.5, 5.0):
        q = gb.evaluate(gb.ContactSet(p, -p, mu), "ellipsoid")
        assert not q.force_closure
        assert q.status == "rank_deficient"
        assert q.margin == 0.0


@pytest.mark.parametrize("soft", [False, True])
def test_one_contact_is_rank_deficient(soft):
    kw = {"model": "soft", "torsional_friction": 0.01} if soft else {}
    cs = gb.ContactSet([[0.0, 0.0, 0.05]], [[0.0, 0.0, -1.0]], 0.5, **kw)
    q = gb.evaluate(cs, "ellipsoid")
    assert (q.force_closure, q.status, q.margin) == (False, "rank_deficient", 0.0)
    bq = gb.evaluate_batch(gb.ContactBatch([cs, cs]), "ellipsoid")
    assert bq.status == ("rank_deficient", "rank_deficient")
    assert not bq.force_closure.any()


def test_rank_deficient_grasps_never_pass():
    """Contacts on one line (rank <= 5) with large friction: never FC, single or batch."""
    rng = np.random.default_rng(3)
    sets = []
    for _ in range(60):
        m = 4
        z = rng.uniform(-0.05, 0.05, size=m)
        normals = rng.normal(size=(m, 3))
        sets.append(gb.ContactSet(np.c_[np.zeros(m), np.zeros(m), z], normals, 3.0))
    for cs in sets:
        assert grasp_rank(cs) < 6
        q = gb.evaluate(cs, "ellipsoid", threshold=0.0)
        assert (q.force_closure, q.status) == (False, "rank_deficient")
        assert q.margin <= 0.0
    bq = gb.evaluate_batch(gb.ContactBatch(sets), "ellipsoid")
    assert not bq.force_closure.any()
    assert set(bq.status) == {"rank_deficient"}
    assert np.all(bq.margin <= 0.0)


def test_rank_deficient_never_certified_by_the_fast_batch_path():
    """Rotated collinear grasps: M is singular only to rounding, so the batched inverse succeeds
    for most of them; its trace bound must never certify rank 6."""
    from scipy.spatial.transform import Rotation

    rng = np.random.default_rng(31)
    statuses = set()
    for k in range(40):
        z = rng.uniform(-0.05, 0.05, size=4)
        line = gb.ContactSet(np.c_[np.zeros(4), np.zeros(4), z], rng.normal(size=(4, 3)), 3.0)
        rotation = Rotation.random(random_state=k).as_matrix()
        cs = line.transformed(rotation, rng.normal(size=3) * 0.01)
        assert grasp_rank(cs) == 5
        bq = gb.evaluate_batch(gb.ContactBatch([cs]), "ellipsoid")
        statuses.add(bq.status[0])
        assert not bq.force_closure[0]
        assert gb.evaluate(cs, "ellipsoid").status == "rank_deficient"
    assert statuses == {"rank_deficient"}


def test_near_degenerate_grasps_follow_grasp_rank():
    """Rank decided by the SVD of G when the Cholesky certificate is not conclusive."""
    rng = np.random.default_rng(5)
    sets = []
    for eps in (1e-3, 1e-6, 1e-8, 1e-10, 1e-12, 0.0):
        for _ in range(4):
            z = np.linspace(-0.05, 0.05, 4)
            p = np.c_[eps * rng.normal(size=4), eps * rng.normal(size=4), z]
            n = rng.normal(size=(4, 3))
            n[:, 2] = 0.0
            sets.append(gb.ContactSet(p, n, 1.0))
    bq = gb.evaluate_batch(gb.ContactBatch(sets), "ellipsoid")
    seen = set()
    for k, cs in enumerate(sets):
        q = gb.evaluate(cs, "ellipsoid")
        full = grasp_rank(cs) == 6
        seen.add(full)
        assert (q.status == "optimal") == full
        assert bq.status[k] == q.status
        # cond(H) reaches 4e8 at eps = 1e-10: both forms agree (and match a 50-digit
        # evaluation) to about cond(H) * 1e-16 * f ~ 1e-7, not better
        assert bq.margin[k] == pytest.approx(q.margin, rel=1e-6, abs=1e-6)
    assert seen == {True, False}


def test_frictionless_form_closure_box():
    """Seven frictionless contacts on a unit box: flat ellipsoids (A^-1 only), a verdict."""
    p, n = FORM_CLOSURE_BOX_P, FORM_CLOSURE_BOX_N
    cs = gb.ContactSet(p, n, 0.0)
    assert grasp_rank(cs) == 6
    assert gb.evaluate(cs, "socp").force_closure
    q = gb.evaluate(cs, "ellipsoid")
    assert q.status == "optimal"
    # independent: M = sum a_n^2 v v^T (a flat ellipsoid), d = -fmax sum v
    pairs = zip(p, n, strict=True)
    v = np.vstack([np.r_[ni, np.cross(pi, ni) * cs.torque_scale] for pi, ni in pairs])
    a_n = CT  # alpha fmax with fmax = 1
    mat = a_n**2 * v.T @ v
    d = -v.sum(axis=0)
    assert q.extras["f_value"] == pytest.approx(d @ np.linalg.solve(mat, d), rel=1e-9)
    assert q.margin == pytest.approx(7 - q.extras["f_value"], rel=1e-12)
    # five of them: rank 5 at most
    assert gb.evaluate(gb.ContactSet(p[2:], n[2:], 0.0), "ellipsoid").status == "rank_deficient"


def test_soft_fingers_antipodal_need_torsion():
    p = np.array([[0.05, 0, 0], [-0.05, 0, 0]])
    with_t = gb.ContactSet(p, -p, 0.8, model="soft", torsional_friction=0.01)
    q = gb.evaluate(with_t, "ellipsoid")
    assert q.status == "optimal"
    assert q.force_closure
    assert q.margin == pytest.approx(2 - reference_f(with_t), abs=1e-9)
    without = gb.ContactSet(p, -p, 0.8, model="soft", torsional_friction=0.0)
    assert gb.evaluate(without, "ellipsoid").status == "rank_deficient"


@pytest.mark.parametrize("soft", [False, True])
@pytest.mark.parametrize("m", [2, 3, 4, 5])
def test_batch_equals_single(m, soft):
    rng = np.random.default_rng(1000 + 10 * m + soft)
    sets = [random_grasp(rng, m, soft=soft) for _ in range(120)]
    if not soft:  # mix in frictionless contacts
        sets += [random_grasp(rng, m, mu=rng.choice([0.0, 0.5], size=m)) for _ in range(40)]
    options = {"threshold": 0.01, "wrench": [0.1, 0.0, -0.5, 0.001, 0.0, 0.002], "fmax": 2.0}
    bq = gb.evaluate_batch(gb.ContactBatch(sets), "ellipsoid", **options)
    single = [gb.evaluate(cs, "ellipsoid", **options) for cs in sets]
    assert list(bq.status) == [q.status for q in single]
    np.testing.assert_array_equal(bq.force_closure, [q.force_closure for q in single])
    np.testing.assert_allclose(bq.margin, [q.margin for q in single], rtol=1e-9, atol=1e-9)
    assert 0 < bq.force_closure.sum() < len(sets) or m == 2


@pytest.mark.parametrize("soft", [False, True])
def test_frame_free_batch_equals_single(soft):
    """The batch form builds M without contact frames in a compiled kernel: the same margins
    (1e-10) and statuses as the single form, rank-deficient and frictionless grasps mixed in,
    at non-default alpha, c_t, fmax and wrench."""
    rng = np.random.default_rng(77)
    sets = [random_grasp(rng, 4, soft=soft, mu=rng.choice([0.0, 0.6], size=4)) for _ in range(40)]
    p = np.array([[0.05, 0, 0], [-0.05, 0, 0], [0.05, 0, 0], [-0.05, 0, 0]])
    sets.insert(
        13,
        gb.ContactSet(
            p, -p, 0.5, **({"model": "soft", "torsional_friction": 0.01} if soft else {})
        ),
    )
    for options in (
        {},
        {"alpha": 0.5, "tangential": 0.6, "fmax": 3.0, "wrench": [0, 0, -1, 0.01, 0, 0]},
    ):
        bq = gb.evaluate_batch(gb.ContactBatch(sets), "ellipsoid", **options)
        single = [gb.evaluate(cs, "ellipsoid", **options) for cs in sets]
        assert list(bq.status) == [q.status for q in single]
        assert ("rank_deficient" in bq.status) == (not soft)  # soft: torsion gives rank 6
        np.testing.assert_allclose(bq.margin, [q.margin for q in single], rtol=1e-10, atol=1e-10)


def test_ellipsoid_inside_cone_iff_alpha2_plus_ct2_le_1():
    """The one-ellipsoid model is inside the exact cone for the defaults (0.75 <= 1)."""
    mu = 0.4
    u = np.linspace(-1, 1, 2001)  # (f_n - fmax) / a_n along the boundary
    for alpha, ct, inside in ((0.5, CT, True), (0.8, 0.7, False), (0.6, 0.8, True)):
        f_n = 1.0 + alpha * u
        f_t = ct * mu * np.sqrt(1 - u**2)
        assert bool(np.all(f_t <= mu * f_n + 1e-12)) == inside


def plugin_combination_values(cs, wrench=None):
    """f_c(w) for each of the 2^m choices, written from the plugin's matrices directly.

    The plugin stores INVERSE SQUARED semi-axes: E1 diag(1/(mu fmax)^2/(1 - 0.5),
    1/(mu fmax)^2/(1 - 0.5), 1/fmax^2/0.5) centred at fmax n, E2 diag(1/fmax^2, 1/fmax^2,
    1/(fmax/2)^2) centred at fmax n / 2; soft fingers add 1/(mu fmax en)^2/(1 - 0.5) (E1) and
    1/(fmax en)^2 (E2) on the torsion column gamma [0; n].
    """
    fm, m, mu = cs.fmax, cs.m, cs.friction
    soft = cs.model == "soft"
    k = 4 if soft else 3
    g = np.zeros((6, k * m))
    for i in range(m):
        r = cs.positions[i] - cs.center
        for j in range(3):
            g[:3, k * i + j] = np.eye(3)[j]
            g[3:, k * i + j] = cs.torque_scale * np.cross(r, np.eye(3)[j])
        if soft:
            g[3:, k * i + 3] = cs.torque_scale * cs.normals[i]
    w = np.zeros(6) if wrench is None else -np.asarray(wrench, dtype=float)
    w[3:] *= cs.torque_scale
    out = {}
    for combo in np.ndindex(*(2,) * m):
        a = np.zeros((k * m, k * m))
        centre = np.zeros(k * m)
        for i, c in enumerate(combo):
            if c == 0:
                inv_sq = [1 / (mu[i] * fm) ** 2 / 0.5] * 2 + [1 / fm**2 / 0.5]
            else:
                inv_sq = [1 / fm**2, 1 / fm**2, 1 / (fm / 2) ** 2]
            u = np.eye(k)
            u[:3, :3] = cs.frames[i]
            if soft:
                en = cs.torsional_friction[i]
                inv_sq.append(1 / (mu[i] * fm * en) ** 2 / 0.5 if c == 0 else 1 / (fm * en) ** 2)
            a[k * i : k * i + k, k * i : k * i + k] = u @ np.diag(inv_sq) @ u.T
            centre[k * i : k * i + 3] = (1.0 if c == 0 else 0.5) * fm * cs.normals[i]
        d = w - g @ centre
        out[tuple(1 + c for c in combo)] = float(d @ np.linalg.inv(g @ np.linalg.inv(a) @ g.T) @ d)
    return out


def plugin_running_value(values, m):
    """The plugin's running result over the choices, its control flow restated (the distance
    magnitudes replaced by m - f_c, which has the same sign): negative as soon as one choice has
    the wrench outside, and an inside choice can never raise it again."""
    ming = 1000.0
    for f in values:
        if f >= m:  # outside
            temp = -(f - m)
            if ming < temp or ming > 0:
                ming = temp
        else:
            temp = m - f
            if temp <= 0:
                temp = 1000.0
            if temp < ming:
                ming = temp
    return ming


def test_plugin_ellipsoids_have_the_plugins_semi_axes():
    """Points on E1 and E2 of one contact, built from hand-written semi-axes, lie on the
    boundary of the check's own per-contact ellipsoids (x^T A x = 1 with A from its M)."""
    from graspbench.methods import ellipsoid

    fm, mu, en = 5.0, 0.4, 0.02
    n = np.array([0.0, 0.6, -0.8])
    cs = gb.ContactSet(
        [[0.0, -0.03, 0.04]],
        [n],
        mu,
        model="soft",
        torsional_friction=en,
        fmax=fm,
        torque_scale=1.0,
    )
    prob = ellipsoid._problem_single(cs, None, None)
    m_mat, d, combos = prob.two()
    t1, t2 = cs.frames[0][:, 0], cs.frames[0][:, 1]
    semi = {
        (0,): ([mu * fm / np.sqrt(2)] * 2 + [fm / np.sqrt(2)], mu * fm * en / np.sqrt(2), 1.0),
        (1,): ([fm, fm, fm / 2], fm * en, 0.5),
    }
    for k, combo in enumerate(combos):
        axes, a_tau, height = semi[combo]
        centre = height * fm * n
        # the check's centre wrench: d = -fmax * (centre height) * G n
        np.testing.assert_allclose(-d[0, k][:3], centre, atol=1e-12)
        # M = W A^-1 W^T over the one contact, W the wrench map of a force f and a torsion
        # tau at p: [f; p x f + tau n] (6 x 4, rank 4): A^-1 = W^+ M W^+T
        w = np.zeros((6, 4))
        w[:3, :3] = np.eye(3)
        p = cs.positions[0]
        for j in range(3):
            w[3:, j] = np.cross(p, np.eye(3)[j])
        w[3:, 3] = n
        a_inv = np.linalg.pinv(w) @ m_mat[0, k] @ np.linalg.pinv(w).T  # (4, 4): A^-1
        a = np.linalg.inv(a_inv)
        for s, direction in ((axes[0], t1), (axes[1], t2), (axes[2], n)):
            x = np.r_[s * direction, 0.0]
            assert x @ a @ x == pytest.approx(1.0, rel=1e-9)
        x = np.array([0.0, 0.0, 0.0, a_tau])
        assert x @ a @ x == pytest.approx(1.0, rel=1e-9)


def test_plugin_e1_is_inscribed_and_e2_leaves_the_cone():
    fmax = 5.0
    u = np.linspace(-1, 1, 4001)
    for mu in (0.5, 1.0, 3.0):
        # E2: centre 0.5 fmax n, semi-axes (fmax, fmax, 0.5 fmax)
        f_n = 0.5 * fmax + 0.5 * fmax * u
        f_t = fmax * np.sqrt(1 - u**2)
        assert np.any(f_t > mu * f_n + 1e-9)  # outside the cone, near the apex for every mu
        # E1: centre fmax n, semi-axes (mu fmax, mu fmax, fmax) / sqrt 2: inside, touching
        g_n = fmax + fmax / np.sqrt(2) * u
        g_t = mu * fmax / np.sqrt(2) * np.sqrt(1 - u**2)
        assert np.all(g_t <= mu * g_n + 1e-9)
        assert np.min(mu * g_n - g_t) == pytest.approx(0.0, abs=1e-4 * mu * fmax)


@pytest.mark.parametrize("soft", [False, True])
def test_variant_two_is_the_plugins_control_flow(soft):
    """On random grasps: the verdict is the sign of the plugin's running value, the margin
    min_c (m - f_c) under "all" and max_c under "any", f_c from the plugin's own matrices."""
    rng = np.random.default_rng(21)
    seen = {"all_fails_any_passes": 0, "both_pass": 0}
    for _ in range(25):
        m = int(rng.integers(3, 6))
        cs = random_grasp(rng, m, soft=soft)
        if soft:
            cs = gb.ContactSet(
                cs.positions,
                cs.normals,
                cs.friction,
                model="soft",
                torsional_friction=cs.torsional_friction,
                fmax=5.0,
            )
        values = plugin_combination_values(cs)
        q_all = gb.evaluate(cs, "ellipsoid", variant="two")
        q_any = gb.evaluate(cs, "ellipsoid", variant="two", rule="any")
        assert q_all.force_closure == (plugin_running_value(values.values(), m) > 0)
        worst = max(values, key=values.get)
        best = min(values, key=values.get)
        assert q_all.margin == pytest.approx(m - values[worst], rel=1e-8, abs=1e-9)
        assert q_any.margin == pytest.approx(m - values[best], rel=1e-8, abs=1e-9)
        assert q_all.extras["combination"] == worst
        assert q_any.extras["combination"] == best
        assert q_all.extras["outside"] == sum(f >= m for f in values.values())
        assert q_any.force_closure == any(f < m for f in values.values())
        if q_any.force_closure and not q_all.force_closure:
            seen["all_fails_any_passes"] += 1
        if q_all.force_closure:
            seen["both_pass"] += 1
    assert seen["all_fails_any_passes"] > 0 and seen["both_pass"] > 0


def test_one_choice_passes_another_fails_all_rejects_any_accepts():
    """Three contacts at 120 degrees, normals tilted 1 rad out of their plane: force closure
    needs mu >= tan(1) = 1.56, and mu = 0.5 here. E2 at every contact (2, 2, 2) contains the
    zero wrench, E1 at every contact (1, 1, 1) does not (by hand: the three E2 centres cancel
    in force and torque only in the plane, and the E1 ones push along z)."""
    cs = ring(3, mu=0.5, beta=1.0, fmax=5.0, torque_scale=5.0)
    values = plugin_combination_values(cs)
    assert values[(2, 2, 2)] < 3 <= values[(1, 1, 1)]
    assert not gb.evaluate(cs, "socp").force_closure
    all_ = gb.evaluate(cs, "ellipsoid", variant="two", threshold=0.01)
    any_ = gb.evaluate(cs, "ellipsoid", variant="two", rule="any", threshold=0.01)
    assert not all_.force_closure  # the plugin as written rejects it (right)
    assert all_.extras["combination"] == (1, 1, 1) and all_.extras["outside"] == 4
    assert all_.margin == pytest.approx(3 - values[(1, 1, 1)] - 0.01, rel=1e-9)
    assert any_.force_closure  # the union reading claims closure: a false positive
    assert any_.extras["combination"] == (2, 2, 2)
    assert any_.margin == pytest.approx(3 - values[(2, 2, 2)] - 0.01, rel=1e-9)
    assert not gb.evaluate(cs, "ellipsoid").force_closure  # variant one rejects it too


def test_variant_two_few_contacts_are_tested_not_skipped():
    """The plugin's planner skips grasps of < 3 contacts; the check does not: two point
    contacts are rank deficient, two soft fingers pressing hard enough pass."""
    p = np.array([[0.05, 0, 0], [-0.05, 0, 0]])
    pair = gb.evaluate(gb.ContactSet(p, -p, 0.5), "ellipsoid", variant="two")
    assert (pair.force_closure, pair.status, pair.margin) == (False, "rank_deficient", 0.0)
    one = gb.evaluate(gb.ContactSet(p[:1], -p[:1], 0.5), "ellipsoid", variant="two")
    assert (one.force_closure, one.status) == (False, "rank_deficient")
    soft = gb.ContactSet(p, -p, 0.8, model="soft", torsional_friction=0.05)
    q = gb.evaluate(soft, "ellipsoid", variant="two")
    assert q.status == "optimal"
    assert q.margin == pytest.approx(2 - max(plugin_combination_values(soft).values()), rel=1e-9)


@pytest.mark.parametrize("rule", ["all", "any"])
@pytest.mark.parametrize("soft", [False, True])
def test_variant_two_batch_equals_single(rule, soft):
    rng = np.random.default_rng(8)
    sets = [random_grasp(rng, 4, soft=soft) for _ in range(30)]
    kw = {"variant": "two", "rule": rule, "threshold": 0.01}
    bq = gb.evaluate_batch(gb.ContactBatch(sets), "ellipsoid", **kw)
    single = [gb.evaluate(cs, "ellipsoid", **kw) for cs in sets]
    np.testing.assert_allclose(bq.margin, [q.margin for q in single], rtol=1e-9, atol=1e-9)
    assert bq.force_closure.tolist() == [q.force_closure for q in single]


def test_variant_two_any_accepts_at_least_what_all_accepts():
    rng = np.random.default_rng(9)
    sets = [random_grasp(rng, 4) for _ in range(60)]
    all_ = gb.evaluate_batch(sets, "ellipsoid", variant="two")
    any_ = gb.evaluate_batch(sets, "ellipsoid", variant="two", rule="any")
    assert np.all(any_.margin >= all_.margin)
    assert any_.force_closure.sum() > all_.force_closure.sum()


def test_variant_two_counts_every_combination():
    rng = np.random.default_rng(10)
    cs = random_grasp(rng, 5)
    from graspbench.methods import ellipsoid

    m_mat, d, combos = ellipsoid._problem_single(cs, None, None).two()
    assert m_mat.shape == (1, 32, 6, 6) and len(set(combos)) == 32
    assert len(plugin_combination_values(cs)) == 32


@pytest.mark.parametrize(
    ("options", "needle"),
    [
        ({"alpha": 0.0}, "alpha"),
        ({"alpha": "big"}, "alpha"),
        ({"tangential": -1.0}, "tangential"),
        ({"fmax": 0.0}, "fmax"),
        ({"fmax": float("inf")}, "fmax"),
        ({"threshold": -0.1}, "threshold"),
        ({"variant": "three"}, "variant"),
        ({"wrench": [1.0, 2.0]}, "wrench"),
        ({"wrench": [0, 0, np.nan, 0, 0, 0]}, "wrench"),
        ({"wrench": "heavy"}, "wrench"),
        ({"min_contacts": 3}, "accepted options"),
        ({"rule": "any"}, "rule"),
        ({"variant": "two", "rule": "some"}, "rule"),
        ({"variant": "two", "alpha": 0.3}, "alpha"),
        ({"gamma": 1.0}, "accepted options"),
    ],
)
def test_bad_options_raise(options, needle):
    with pytest.raises(gb.OptionError, match=needle):
        gb.evaluate(ring(3), "ellipsoid", **options)


def test_variant_two_refuses_more_combinations_than_it_can_hold() -> None:
    rng = np.random.default_rng(4)
    p = rng.normal(size=(21, 3))
    p *= 0.05 / np.linalg.norm(p, axis=1, keepdims=True)
    cs = gb.ContactSet(p, -p, friction=0.5)
    with pytest.raises(gb.ProblemTooLarge, match=r"21 contacts give 2\^21 = 2,097,152"):
        gb.evaluate(cs, "ellipsoid", variant="two")
    assert gb.evaluate(cs, "ellipsoid").force_closure  # variant one has no such limit


def test_variant_two_batch_in_chunks_equals_the_single_form() -> None:
    from graspbench.methods import ellipsoid

    rng = np.random.default_rng(8)
    m = 12  # 4,096 combinations: 64 grasps per chunk, so 70 grasps take two chunks
    assert ellipsoid._BATCH_SYSTEMS // 2**m < 70
    sets = []
    for _ in range(70):
        p = rng.normal(size=(m, 3))
        p *= 0.05 / np.linalg.norm(p, axis=1, keepdims=True)
        sets.append(gb.ContactSet(p, -p + 0.4 * rng.normal(size=(m, 3)), friction=0.4))
    batch = gb.evaluate_batch(sets, "ellipsoid", variant="two")
    single = [gb.evaluate(cs, "ellipsoid", variant="two") for cs in sets]
    assert np.allclose(batch.margin, [q.margin for q in single], rtol=1e-12, atol=1e-12)
    assert batch.force_closure.tolist() == [q.force_closure for q in single]


def test_fig8_cases_err_both_ways_and_the_stand_in_contains_the_minkowski_sum():
    """paper_figs/fig_ellipsoid_sum.py draws what it claims: (a) a wrench eq. (10) accepts
    outside the sum of the cones, (b) one it rejects inside it; the stand-in holds the exact
    Minkowski sum of the two contact ellipses (f <= m = 2 on its boundary)."""
    import runpy
    from pathlib import Path

    fig = runpy.run_path(
        str(Path(__file__).resolve().parents[1] / "paper_figs" / "fig_ellipsoid_sum.py"),
        run_name="not_main",
    )
    too_much, too_little = fig["cases"]()
    assert too_much.stand_in_value(too_much.wrench) < 2.0
    assert not too_much.in_cone_sum(too_much.wrench)
    assert too_much.outside_distance(too_much.wrench) > 0.01  # [N], not a rounding artefact
    assert too_little.stand_in_value(too_little.wrench) > 2.0
    assert too_little.in_cone_sum(too_little.wrench)
    for case in (too_much, too_little):
        rim = fig["_minkowski"](case)
        assert max(case.stand_in_value(p) for p in rim.T) <= 2.0 + 1e-9


@pytest.mark.parametrize("soft", [False, True])
def test_variant_two_compiled_batch_equals_single_with_rank_deficient_and_frictionless(soft):
    # the kernel certifies rank 6 itself and leaves the rest to the SVD: statuses, verdicts and
    # margins as the single form, with a wrench, for grasps on a line and frictionless contacts
    # (a frictionless soft finger makes some of E1's systems singular: f there is rounding)
    rng = np.random.default_rng(12)
    mus = [0.3, 0.6] if soft else [0.0, 0.6]
    sets = [random_grasp(rng, 4, soft=soft, mu=rng.choice(mus, size=4)) for _ in range(20)]
    p = np.array([[0.05, 0, 0], [-0.05, 0, 0], [0.03, 0, 0], [-0.02, 0, 0]])
    kw = {"model": "soft", "torsional_friction": 0.01} if soft else {}
    sets.insert(5, gb.ContactSet(p, -np.sign(p[:, :1]) * [1.0, 0, 0], 0.5, **kw))
    options = {"variant": "two", "wrench": [0, 0, -1.0, 0.01, 0, 0], "threshold": 0.01}
    bq = gb.evaluate_batch(gb.ContactBatch(sets), "ellipsoid", **options)
    single = [gb.evaluate(cs, "ellipsoid", **options) for cs in sets]
    assert list(bq.status) == [q.status for q in single]
    # on a line, point contacts have no torque about it; soft fingers' torsion gives one
    assert bq.status[5] == ("optimal" if soft else "rank_deficient")
    assert bq.force_closure.tolist() == [q.force_closure for q in single]
    np.testing.assert_allclose(bq.margin, [q.margin for q in single], rtol=1e-9, atol=1e-9)
