"""Optional refinement of an accepted grasp: maximise the ellipsoid margin (seed eq. 10).

After Algorithm 1 accepts a grasp, a casadi NLP solved by Ipopt moves the joints of the
contacting fingers (independent joints within their limits; coupled distal joints follow their
drivers) to maximise the margin ``m - f(w) - delta_f`` of eq. (10), written as a casadi
expression of the contact positions. The finger kinematics are the casadi functions that
:func:`graspbench.robots.ik.finger_ik` builds from the hand's URDF with adam-robotics.

The approximation (documented, checked afterwards):

- each contact is the material point of its link nearest to the object; it may slide parallel to
  the object's tangent plane at its contact (normal held fixed), at most half the planner's
  contact ``threshold`` above the plane and never below it, within a trust region
  ``|dp| <= planner.refine_radius`` (5 mm by default) and with every joint within
  ``radius / 1 cm`` rad of its start, both halved up to ``planner.refine_halvings`` times while
  the result is rejected;
- after the solve the refined grasp is rejected if a moved point left the surface by more than
  the planner's contact ``threshold``, if a contact link is no longer within ``threshold`` of
  the object or penetrates it, or if the hand now collides (the planner's
  ``grasp_collisions``); the contacts are then re-measured at the refined posture, with their
  physical normals (``physical_contact``);
- options: those of the planner's check when it is ``ellipsoid``, else the seed defaults
  (variant one). Variant two (the plugin's test over 2^m ellipsoid choices, not smooth) is
  optimised for the choice that decided the verdict at the start (with ``rule="all"`` the
  worst one); the refined grasp is then re-checked by the full test.

The refined grasp is kept only if the exact ``socp`` test and the planner's own check pass and the
(exact, numpy) ellipsoid margin improved; otherwise the original grasp is kept and the reason is
recorded.
"""

from __future__ import annotations

import time
from typing import Any

import numpy as np
from numpy.typing import NDArray

import graspbench.methods as methods
from graspbench.planner.algorithm import (
    Grasp,
    Scene,
    check,
    contact_from,
    contact_set,
    grasp_collisions,
    link_object,
)
from graspbench.planner.result import Contact
from graspbench.planner.scenario import method_options

FloatArray = NDArray[np.float64]

_SEED_OPTIONS: dict[str, Any] = {"variant": "one"}
#: [m] joint trust region = contact trust region / _LEVER (about a finger link's length)
_LEVER = 0.01


def ellipsoid_options(cfg: dict[str, Any]) -> dict[str, Any]:
    """The ellipsoid options of the refinement: the planner's if its check is ``ellipsoid``."""
    if cfg["method"] == "ellipsoid":
        return methods.resolve_options("ellipsoid", method_options(cfg))
    return methods.resolve_options("ellipsoid", dict(_SEED_OPTIONS))


def _axes(
    friction: FloatArray, fm: float, opts: dict[str, Any], combo: tuple[int, ...] | None
) -> tuple[FloatArray, FloatArray]:
    """(m, 3) semi-axes along t1, t2, n [N] and (m,) centre heights (over fmax) per contact."""
    m = len(friction)
    axes = np.empty((m, 3))
    heights = np.ones(m)
    if opts["variant"] == "one":
        axes[:, :2] = (opts["tangential"] * friction * fm)[:, None]
        axes[:, 2] = opts["alpha"] * fm
        return axes, heights
    assert combo is not None
    r2 = np.sqrt(0.5)
    for i, k in enumerate(combo):  # 1: E1 (mu fm, mu fm, fm) / sqrt 2 at fm n; 2: E2
        if k == 1:
            axes[i] = (r2 * friction[i] * fm, r2 * friction[i] * fm, r2 * fm)
        else:
            axes[i], heights[i] = (fm, fm, 0.5 * fm), 0.5
    return axes, heights


def margin_expression(positions: Any, cs: Any, opts: dict[str, Any], combo: Any = None) -> Any:
    """Eq. (10) margin as a casadi expression of the (3, m) contact positions (object frame).

    Frames, friction, fmax and the centre come from the ContactSet ``cs``; computed with torque
    scale 1 (``f`` does not depend on gamma). Point contacts, or soft ones with variant one.
    """
    import casadi as ca

    m = cs.m
    fm = cs.fmax if opts["fmax"] is None else float(opts["fmax"])
    axes, heights = _axes(np.asarray(cs.friction, dtype=float), fm, opts, combo)
    mat = ca.SX.zeros(6, 6)
    centre = ca.SX.zeros(6, 1)
    for i in range(m):
        arm = positions[:, i] - ca.DM(cs.center)
        frame = ca.DM(cs.frames[i])  # columns t1, t2, n
        cols = ca.vertcat(frame, ca.horzcat(*[ca.cross(arm, frame[:, k]) for k in range(3)]))
        h = cols @ ca.diag(ca.DM(axes[i]))
        mat += h @ h.T
        centre += heights[i] * cols[:, 2]
        if cs.torsional_friction is not None and opts["variant"] == "one":
            a_tau = opts["tangential"] * float(cs.torsional_friction[i]) * fm
            tors = ca.DM(np.r_[np.zeros(3), cs.normals[i]])
            mat += a_tau**2 * (tors @ tors.T)
    d = -fm * centre
    if opts["wrench"] is not None:
        d -= ca.DM(np.asarray(opts["wrench"], dtype=float))
    f = ca.dot(d, ca.solve(mat, d))
    return m - f - float(opts["threshold"])


def _fingers(
    robot: Any, found: list[Contact]
) -> tuple[list[str], list[str], FloatArray, FloatArray]:
    """Contacting fingers, their independent joints and the joints' bounds."""
    from graspbench.robots.ik import _finger_variables

    fingers = list(dict.fromkeys(c.finger for c in found))
    joints: list[str] = []
    lo: list[float] = []
    hi: list[float] = []
    for f in fingers:
        j, a, b = _finger_variables(robot, f)
        joints += j
        lo += a.tolist()
        hi += b.tolist()
    return fingers, joints, np.array(lo), np.array(hi)


def _position_function(robot: Any, finger: str, link: str, joints: list[str]) -> Any:
    """ik.py's casadi FK ``(x_finger, point_in_link) -> hand-base point``, and its joints in x."""
    from graspbench.robots.ik import _finger_solver, _finger_variables, _hand_urdf

    urdf, base = _hand_urdf(robot)
    couplings = tuple((c.joint, c.driver, c.ratio, c.offset) for c in robot.couplings)
    own, _, _ = _finger_variables(robot, finger)
    _, position = _finger_solver(
        robot.name, base, tuple(robot.fingers[finger]), tuple(own), couplings, link, urdf
    )
    return position, [joints.index(j) for j in own]


def refine_grasp(scene: Scene, grasp: Grasp) -> tuple[Grasp, dict[str, Any]]:
    """Refine an accepted grasp; returns (the grasp to keep, a record of what happened).

    The record holds ``margin_before``, ``margin_after`` (the exact ellipsoid margins with the
    options of :func:`ellipsoid_options`; ``margin_after`` is None when no candidate was
    built), ``kept``, ``reason``, ``moved_mm`` (largest contact displacement [mm]), ``status``
    (Ipopt's), ``iterations`` and ``time_s``.
    """
    import casadi as ca

    t0 = time.perf_counter()
    robot, cfg = scene.robot, scene.cfg
    p = cfg["planner"]
    opts = ellipsoid_options(cfg)
    cs0 = grasp.contacts
    before = methods.evaluate(cs0, method="ellipsoid", **opts)
    info: dict[str, Any] = {
        "margin_before": float(before.margin), "margin_after": None, "kept": False,
        "reason": "", "moved_mm": 0.0, "status": None, "iterations": 0, "radius_mm": None,
        "options": opts, "tries": [],
    }  # fmt: skip

    def done(g: Grasp, reason: str, kept: bool = False) -> tuple[Grasp, dict[str, Any]]:
        info.update(kept=kept, reason=reason, time_s=time.perf_counter() - t0)
        return g, info

    if opts["variant"] == "two" and cs0.model == "soft":
        return done(grasp, "variant two takes point contacts only")
    combo = before.extras.get("combination") if opts["variant"] == "two" else None
    if opts["variant"] == "two" and combo is None:
        return done(grasp, "the ellipsoid check found no valid combination to start from")
    fingers, joints, lo, hi = _fingers(robot, grasp.found)
    qidx = robot.q_indices(joints)
    x0 = np.clip(grasp.q[qidx], lo, hi)
    base = robot.frame_pose(grasp.q, robot.hand_base)
    to_obj = np.linalg.inv(scene.object_pose) @ base  # hand base -> object frame (fixed)
    x = ca.SX.sym("x", len(joints))
    world_to_obj = np.linalg.inv(scene.object_pose)
    cols, cons, local = [], [], []
    radius = float(p["refine_radius"])
    for i, c in enumerate(grasp.found):
        link_pose = robot.frame_pose(grasp.q, c.link)
        r = link_pose[:3, :3].T @ (c.link_point - link_pose[:3, 3])  # its nearest point
        local.append(r)
        position, idx = _position_function(robot, c.finger, c.link, joints)
        pb = position(ca.vertcat(*[x[k] for k in idx]), ca.DM(r))
        po = ca.DM(to_obj[:3, :3]) @ pb + ca.DM(to_obj[:3, 3])
        start = world_to_obj[:3, :3] @ c.link_point + world_to_obj[:3, 3]
        cols.append(po + ca.DM(cs0.positions[i] - start))  # the contact moves with the link
        cons += [
            ca.dot(ca.DM(cs0.normals[i]), po - ca.DM(cs0.positions[i])),
            ca.sumsqr(po - ca.DM(start)) * 1e6,  # [mm^2]
        ]
    margin = margin_expression(ca.horzcat(*cols), cs0, opts, combo and tuple(combo))
    m = len(grasp.found)
    nlp = {"x": x, "f": -margin, "g": ca.vertcat(*cons)}
    solver = ca.nlpsol("refine_margin", "ipopt", nlp, {
        "expand": True, "print_time": False, "ipopt.print_level": 0, "ipopt.sb": "yes",
        "ipopt.max_iter": int(p["refine_iterations"]), "ipopt.tol": 1e-8,
    })  # fmt: skip
    reason = ""
    for k in range(int(p["refine_halvings"]) + 1):  # backtrack: halve the trust region
        info["radius_mm"] = radius * 1e3 / 2**k
        # height over the tangent plane (the normal points inward): at most half the threshold
        lbg = np.column_stack([np.full(m, -0.5 * float(p["threshold"])), np.zeros(m)]).ravel()
        ubg = np.column_stack([np.zeros(m), np.full(m, info["radius_mm"] ** 2)]).ravel()
        try:
            step = info["radius_mm"] * 1e-3 / _LEVER  # joints move at most this far [rad]
            lbx, ubx = np.maximum(lo, x0 - step), np.minimum(hi, x0 + step)
            sol = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
        except RuntimeError as error:  # Ipopt crashed (e.g. a singular M): keep the original
            return done(grasp, f"Ipopt failed: {error}")
        stats = solver.stats()
        info["status"] = stats["return_status"]
        info["iterations"] += int(stats.get("iter_count", 0))
        q = grasp.q.copy()
        q[qidx] = np.clip(np.asarray(sol["x"], dtype=float).reshape(-1), lo, hi)
        q = robot.apply_couplings(q)
        refined, reason = _accept(scene, grasp, q, local, before, info)
        info["tries"].append((info["radius_mm"], -float(sol["f"]), info["margin_after"], reason))
        if refined is not None:
            return done(refined, reason, kept=True)
    return done(grasp, reason)


def _accept(
    scene: Scene, grasp: Grasp, q: FloatArray, local: list[FloatArray], before: Any,
    info: dict[str, Any],
) -> tuple[Grasp | None, str]:  # fmt: skip
    """Re-project the moved contacts and re-check them: (the refined grasp or None, why)."""
    robot, p = scene.robot, scene.cfg["planner"]
    threshold = float(p["threshold"])
    found: list[Contact] = []
    info["moved_mm"], info["margin_after"] = 0.0, None
    for c, r in zip(grasp.found, local, strict=True):
        pose = robot.frame_pose(q, c.link)
        moved = pose[:3, :3] @ r + pose[:3, 3]
        point, outward = scene.surface_near(moved)
        gap = float(np.linalg.norm(moved - point))
        if gap > threshold:
            return None, f"{c.link} left the surface by {gap * 1e3:.2f} mm"
        d = link_object(scene, q, c.link)
        if not 0.0 < d.distance < threshold:  # touching, not penetrating
            return None, f"{c.link} at {d.distance * 1e3:.2f} mm from the object"
        found.append(contact_from(scene, c, d))
        info["moved_mm"] = max(info["moved_mm"], float(np.linalg.norm(moved - c.link_point)) * 1e3)
    why = grasp_collisions(scene, q, [c.link for c in found])
    if why is not None:
        return None, f"the refined hand collides ({why})"
    cs = contact_set(scene, found)
    after = methods.evaluate(cs, method="ellipsoid", **info["options"])
    info["margin_after"] = float(after.margin)
    if not after.margin > before.margin:
        return None, "the margin did not improve"
    if not methods.evaluate(cs, method="socp").force_closure:
        return None, "the exact socp test rejects the refined grasp"
    quality = check(scene, cs) if scene.cfg["method"] != "ellipsoid" else after
    if not quality.force_closure:
        return None, f"the planner's check {scene.cfg['method']!r} rejects it"
    refined = Grasp(q, grasp.palm_pose, cs, found, quality, grasp.squat)
    return refined, "margin improved; socp passes"
