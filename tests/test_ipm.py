"""The batched interior-point method: certified answers only, each rechecked here from scratch.

Tolerances: verdicts must equal ``socp``'s on every decided grasp with |s*| > 1e-6 (the
boundary band is excluded: there the answer is the solver's tolerance). The certificates are
recomputed with numpy in this file, not with graspbench's code: ``|G f|_inf <= 1e-9`` for the
internal force, every cone slack at least the reported lower bound (to 1e-12), and every support
value of the separating direction below zero. Bounds hold against socp's s* within 1e-7 (socp's
own accuracy); with a requested gap of 1e-7, s* itself is within 1e-6 of socp's.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest
from grasps import support_from_scratch

import graspbench as gb
from graspbench.bench import sphere_grasps
from graspbench.contacts import ContactBatch
from graspbench.methods import _ipm
from graspbench.methods._batch import grasp_arrays

FLOOR = 1e-7  # socp's band, 10 tol at tol = 1e-8


@functools.cache
def groups() -> list[list[gb.ContactSet]]:
    """Seeded grasps, m 3-8: point, random friction, soft (some without torsion), frictionless
    mixed in; one list per (m, model) so that each is one batch. Built on first use (not at
    collection: every xdist worker collects this module)."""
    rng = np.random.default_rng(7)
    out = []
    for m in range(3, 9):
        base = sphere_grasps(m, 160, seed=40 + m)
        out.append(base[:40])
        out.append([cs.replace(friction=rng.uniform(0.05, 1.5, size=m)) for cs in base[40:80]])
        out.append(
            [
                cs.replace(
                    model="soft",
                    torsional_friction=rng.uniform(0.0, 0.03, size=m) * (rng.random(m) > 0.2),
                )
                for cs in base[80:120]
            ]
        )
        out.append(
            [cs.replace(friction=np.where(rng.random(m) < 0.4, 0.0, 0.6)) for cs in base[120:]]
        )
    return out


def _solve(grasps, **kw):
    return _ipm.solve_certified(*grasp_arrays(ContactBatch(grasps)), floor=FLOOR, **kw)


def _truth(grasps):
    return [gb.evaluate(cs, "socp") for cs in grasps]


@functools.cache
def answers() -> list[tuple[list[gb.ContactSet], _ipm.IpmAnswer, list[gb.Quality]]]:
    """``(grasps, the method's answers, socp's)`` per group of :func:`groups`, built once."""
    return [(grasps, _solve(grasps), _truth(grasps)) for grasps in groups()]


# ------------------------------------------------------------ independent recomputation
def frame_matrix_from_scratch(cs):
    """G over every contact's frame: columns [v; gamma r x v] for t1, t2, n, [gamma n] if soft,
    with the columns outside the wrench basis (no friction, no torsion) zero."""
    cols = []
    g = cs.torque_scale
    for i in range(cs.m):
        r = cs.positions[i] - cs.center
        for k in range(3):
            v = cs.frames[i, :, k]
            keep = k == 2 or cs.friction[i] > 0
            cols.append(np.r_[v, g * np.cross(r, v)] * keep)
        if cs.torsional_friction is not None:
            keep = cs.torsional_friction[i] > 0
            cols.append(np.r_[0.0, 0.0, 0.0, g * cs.frames[i, :, 2]] * keep)
    return np.array(cols).T


def slacks_from_scratch(cs, f):
    """mu f_n - |(f_t, (mu / mu_t) tau)| per contact (mu read as 1 without friction)."""
    w = 3 if cs.torsional_friction is None else 4
    f = f.reshape(cs.m, w)
    out = []
    for i in range(cs.m):
        mu = float(cs.friction[i])
        lead = mu if mu > 0 else 1.0
        rest = list(f[i, :2]) if mu > 0 else []
        if w == 4 and cs.torsional_friction[i] > 0:
            rest.append(lead / cs.torsional_friction[i] * f[i, 3])
        out.append(lead * f[i, 2] - np.linalg.norm(rest))
    return np.array(out)


# ------------------------------------------------------------ tests
def test_verdicts_agree_with_socp_on_thousands_of_seeded_grasps():
    compared = decided = total = 0
    for grasps, ans, truth in answers():
        total += len(grasps)
        for k, r in enumerate(truth):
            if not ans.decided[k]:
                continue
            decided += 1
            s_star = r.extras.get("s_star", 0.0)
            if r.status != "rank_deficient" and abs(s_star) <= 1e-6:
                continue  # the boundary band
            compared += 1
            assert bool(ans.force_closure[k]) == r.force_closure, (grasps[k], r.extras)
    assert total == 960
    assert compared >= 800
    # the method takes most grasps off Clarabel
    assert decided >= 0.85 * total, decided


def test_bounds_bracket_socp_s_star():
    for _grasps, ans, truth in answers():
        for k, r in enumerate(truth):
            if not ans.decided[k] or r.status not in ("optimal", "inaccurate"):
                continue
            s_star = r.extras["s_star"]
            assert ans.s_lower[k] <= s_star + 1e-7
            assert ans.s_upper[k] >= s_star - 1e-7
            assert ans.s_lower[k] <= ans.s_star[k] <= ans.s_upper[k]


def test_certificates_recheck_from_scratch():
    positives = negatives = 0
    for grasps, ans, _ in answers():
        for k, cs in enumerate(grasps):
            if not ans.decided[k]:
                continue
            if ans.force_closure[k]:
                positives += 1
                f = ans.force[k]
                g = frame_matrix_from_scratch(cs)
                assert np.abs(g @ f).max() <= 1e-9
                w = g.shape[1] // cs.m
                assert f.reshape(cs.m, w)[:, 2].sum() == pytest.approx(cs.m, rel=1e-12)
                assert slacks_from_scratch(cs, f).min() >= ans.s_lower[k] - 1e-12
                assert ans.s_lower[k] > FLOOR
            else:
                negatives += 1
                u = ans.direction[k]
                assert np.linalg.norm(u) == pytest.approx(1.0, rel=1e-12)
                assert support_from_scratch(cs, u).max() < 0.0
                assert ans.s_upper[k] < -FLOOR
    assert positives > 100 and negatives > 100, (positives, negatives)


def test_requested_gap_gives_s_star_within_1e_6_of_clarabel():
    grasps = [cs for group in groups()[:8] for cs in group if cs.m == 3 or cs.m == 4]
    grasps = [cs for cs in grasps if cs.model == "point"][:120]
    ans = _solve(grasps, gap=1e-7)
    checked = 0
    for k, r in enumerate(_truth(grasps)):
        if ans.decided[k] and r.status == "optimal":
            checked += 1
            assert abs(ans.s_star[k] - r.extras["s_star"]) <= 1e-6
    assert checked >= 90


def test_boundary_and_rank_deficient_grasps_are_handed_on():
    # sphere grasps whose s* is 0 to socp's accuracy: no certificate may hold on them
    grasps = sphere_grasps(4, 600, seed=5)
    truth = _truth(grasps)
    band = [k for k, r in enumerate(truth) if abs(r.extras.get("s_star", 1.0)) <= 1e-8]
    assert len(band) >= 3
    ans = _solve([grasps[k] for k in band])
    assert not ans.decided.any()
    # asked to, the method reads a dual bound inside the band as socp does: not force closure
    tol = FLOOR / 10
    ans = _solve([grasps[k] for k in band], band=tol)
    assert ans.decided.sum() >= len(band) / 2, (ans.decided.sum(), len(band))
    assert not ans.force_closure.any()
    assert np.all(ans.s_upper[ans.decided] <= tol)
    # four frictionless contacts in a plane (rank 3) and a two-finger pinch (rank 5)
    th = 2 * np.pi * np.arange(4) / 4
    p = 0.05 * np.c_[np.cos(th), np.sin(th), np.zeros(4)]
    assert not _solve([gb.ContactSet(p, -p, 0.0)]).decided[0]
    assert not _solve([gb.ContactSet(p[[0, 2]], -p[[0, 2]], 0.5)]).decided[0]


def test_few_iterations_hand_on_and_decide_nothing_wrong():
    grasps, _, truth = answers()[1]
    ans = _solve(grasps, max_iter=2)
    assert (~ans.decided).sum() > 0
    for k, r in enumerate(truth):
        if ans.decided[k] and abs(r.extras.get("s_star", 0.0)) > 1e-6:
            assert bool(ans.force_closure[k]) == r.force_closure


def test_caller_bound_on_sigma_min_gives_certificates_that_recheck_from_scratch():
    # the cascade's batch form hands over its own G and its rank certificate's sigma_min bound
    # (nan where it proved none): every answer must still recheck from scratch
    from graspbench.methods import cascade

    grasps = [cs for group in groups() for cs in group if cs.m == 4 and cs.model == "point"]
    arrays = grasp_arrays(ContactBatch(grasps))
    cert = cascade.certify(*arrays, FLOOR)
    sigma = np.array(cert.sigma_lb)
    sigma[::7] = np.nan  # unknown here: the method finds its own bound
    ans = _ipm.solve_certified(*arrays, floor=FLOOR, g=cert.g, sigma_lb=sigma)
    truth = _truth(grasps)
    checked = 0
    for k, cs in enumerate(grasps):
        if not ans.decided[k]:
            continue
        checked += 1
        r = truth[k]
        if r.status != "rank_deficient" and abs(r.extras.get("s_star", 0.0)) > 1e-6:
            assert bool(ans.force_closure[k]) == r.force_closure
        if ans.force_closure[k]:
            f = ans.force[k]
            assert np.abs(frame_matrix_from_scratch(cs) @ f).max() <= 1e-9
            assert slacks_from_scratch(cs, f).min() >= ans.s_lower[k] - 1e-12
        else:
            assert support_from_scratch(cs, ans.direction[k]).max() < 0.0
    assert checked >= 0.85 * len(grasps), (checked, len(grasps))
