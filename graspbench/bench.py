"""``graspbench bench``: how long each installed force-closure check takes.

Timing follows ``DESIGN.md``: sequential, warm (one untimed call first), ``perf_counter_ns``
around ``evaluate(...)`` alone (the registry's overhead included, as users call it), many
repeats, medians. The grasps are seeded random contacts on a sphere. Four parts:

1. median time per check for every installed method (registry-driven) and every size m; a check
   that refuses a size (:class:`graspbench.ProblemTooLarge`) shows as ``refused``;
2. the batch throughput (grasps/s of ``evaluate_batch``) of every check with a batch form, from a
   ContactBatch and from raw arrays; for the exact checks (``socp``, ``cascade``) beside a Python
   loop of ``evaluate(cs, "socp")`` over the same grasps in the same run, with the cascade's split
   (certified positive, certified negative, rank, solved) and its disagreements with ``socp``;
3. ``socp`` through Clarabel's own API against the same SOCP written in cvxpy (a new problem per
   call, and a cached parametrised problem re-solved), with the ratio and the largest s* gap;
4. ``l1_hull`` against qhull's own time (scipy ``ConvexHull``) on the same primitive wrenches;
5. the solvers' own floors on the m = 4 grasps (:func:`solver_floors`): Clarabel's update and
   solve for ``socp``, HiGHS's passModel and run and the dense simplex for ``lp``;

and the speed targets at m = 4 (:data:`TARGETS`) beside this run's wall and cpu figures.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import lru_cache, partial
from pathlib import Path
from statistics import median
from typing import Any

import numpy as np

from graspbench.contacts import ContactBatch, ContactSet
from graspbench.exceptions import GraspbenchError, OptionError, ProblemTooLarge

DEFAULT_SIZES = (3, 4, 5)


def sphere_grasps(
    m: int, count: int, seed: int = 0, *, radius: float = 0.05, friction: float = 0.5
) -> list[ContactSet]:
    """``count`` seeded random grasps of ``m`` point contacts on a sphere of ``radius`` [m].

    Positions uniform on the sphere; normals inward, tilted by a random perturbation (so that
    some grasps are force closure and some are not).
    """
    rng = np.random.default_rng([seed, m])
    out = []
    for _ in range(count):
        v = rng.normal(size=(m, 3))
        v /= np.linalg.norm(v, axis=1, keepdims=True)
        normals = -v + 0.3 * rng.normal(size=(m, 3))
        out.append(ContactSet(radius * v, normals, friction))
    return out


@dataclass
class Timing:
    """Per-call times of one thing [s]; ``note`` says why there are none (refused, error).

    ``times`` is wall time (perf_counter_ns); ``cpu`` the process CPU time of the same calls
    (process_time_ns), less sensitive to other jobs on a shared machine.
    """

    times: list[float] = field(default_factory=list)
    cpu: list[float] = field(default_factory=list)
    note: str = ""

    @property
    def median(self) -> float:
        """Median time [s] (nan without times)."""
        return median(self.times) if self.times else float("nan")

    @property
    def p90(self) -> float:
        """90th percentile [s] (nan without times)."""
        return float(np.percentile(self.times, 90)) if self.times else float("nan")

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready summary (microseconds)."""
        return {
            "median_us": self.median * 1e6,
            "p90_us": self.p90 * 1e6,
            "cpu_median_us": (median(self.cpu) if self.cpu else float("nan")) * 1e6,
            "min_us": (min(self.times) if self.times else float("nan")) * 1e6,
            "calls": len(self.times),
            "note": self.note,
        }


def tripod(mu: float) -> ContactSet:
    """The README's grasp: 3 point contacts at 120 degrees on a 5 cm sphere, inward normals."""
    th = 2 * np.pi * np.arange(3) / 3
    p = np.c_[np.cos(th), np.sin(th), np.zeros(3)] * 0.05
    return ContactSet(p, -p, friction=mu)


def soft_pair(torque_scale: float | None = None) -> ContactSet:
    """Two antipodal soft fingers, mu 0.2, torsional friction 0.02 m (symmetric about the axis)."""
    p = np.array([[0.05, 0.0, 0.0], [-0.05, 0.0, 0.0]])
    return ContactSet(
        p, -p, friction=0.2, model="soft", torsional_friction=0.02, torque_scale=torque_scale
    )


def time_calls(
    call: Callable[[Any], Any],
    items: Sequence[Any],
    repeats: int,
    budget: float,
    min_time: float = 0.0,
) -> Timing:
    """Time ``call(item)`` round-robin over ``items``, within ``budget`` [s].

    ``repeats`` rounds, then more rounds until ``min_time`` [s] has been spent (so that fast
    calls are sampled over a longer stretch of a shared machine). One untimed warm-up call on
    the first item; at least one timed call whatever the budget.
    """
    out = Timing()
    call(items[0])
    spent = 0.0
    rounds = 0
    while rounds < repeats or spent < min_time:
        rounds += 1
        for item in items:
            cpu = time.process_time_ns()
            start = time.perf_counter_ns()
            call(item)
            dt = (time.perf_counter_ns() - start) * 1e-9
            out.cpu.append((time.process_time_ns() - cpu) * 1e-9)
            out.times.append(dt)
            spent += dt
            if spent > budget:
                return out
    return out


def time_method(
    method: str,
    grasps: Sequence[ContactSet],
    repeats: int,
    budget: float,
    min_time: float = 0.0,
) -> Timing:
    """Median-ready times of ``evaluate(cs, method)``; refusals and errors become a note."""
    from graspbench.methods import evaluate

    try:
        return time_calls(lambda cs: evaluate(cs, method), grasps, repeats, budget, min_time)
    except ProblemTooLarge as error:
        return Timing(note=f"refused: {error}")
    except GraspbenchError as error:
        return Timing(note=f"error: {type(error).__name__}: {error}")


def ellipsoid_throughput(
    batch_size: int, repeats: int, seed: int = 0, m: int = 4
) -> dict[str, Any]:
    """Grasps per second of the ellipsoid batch form (``evaluate_batch``) at size m."""
    from graspbench.methods import evaluate_batch

    batch = ContactBatch(sphere_grasps(m, batch_size, seed + 1))
    evaluate_batch(batch, "ellipsoid")
    times, cpus = [], []
    for _ in range(max(1, min(repeats, 7))):
        cpu = time.process_time_ns()
        start = time.perf_counter_ns()
        evaluate_batch(batch, "ellipsoid")
        times.append((time.perf_counter_ns() - start) * 1e-9)
        cpus.append((time.process_time_ns() - cpu) * 1e-9)
    t = median(times)
    return {
        "m": m,
        "batch": batch_size,
        "median_s": t,
        "grasps_per_s": batch_size / t,
        "cpu_grasps_per_s": batch_size / median(cpus),
    }


def _rate(call: Callable[[], Any], count: int, repeats: int) -> dict[str, float]:
    """Median wall and cpu rate [per s] of ``call()`` handling ``count`` grasps (one warm call)."""
    call()
    times, cpus = [], []
    for _ in range(max(1, repeats)):
        cpu = time.process_time_ns()
        start = time.perf_counter_ns()
        call()
        times.append((time.perf_counter_ns() - start) * 1e-9)
        cpus.append((time.process_time_ns() - cpu) * 1e-9)
    return {
        "median_s": median(times),
        "grasps_per_s": count / median(times),
        "cpu_grasps_per_s": count / median(cpus),
    }


def wilson(k: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """95 % Wilson score interval of the rate k / n."""
    if n == 0:
        return (float("nan"), float("nan"))
    p = k / n
    den = 1.0 + z * z / n
    mid = (p + z * z / (2 * n)) / den
    half = z * float(np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))) / den
    # exact ends at k = 0 and k = n (rounding would leave ~1e-18 there)
    lo = 0.0 if k == 0 else max(0.0, mid - half)
    hi = 1.0 if k == n else min(1.0, mid + half)
    return (lo, hi)


def batch_throughput(
    methods: Sequence[str],
    batch_size: int,
    exact_batch_size: int,
    repeats: int,
    seed: int = 0,
    m: int = 4,
) -> dict[str, Any]:
    """Grasps per second of ``evaluate_batch`` for every check in ``methods`` with a batch form.

    Each check runs on seeded sphere grasps (``exact_batch_size`` of them for ``socp`` and
    ``cascade``, else ``batch_size``) given as a ContactBatch and as raw arrays (built before the
    timer). The exact checks are set beside a Python loop of ``evaluate(cs, "socp")`` over the
    same grasps, timed in the same run; the cascade's split counts which step decided each
    verdict, and its verdicts are compared with ``socp``'s outside the boundary band
    ``|s*| <= 1e-6``.
    """
    from graspbench.methods import evaluate, evaluate_batch, get_spec

    out: dict[str, Any] = {"m": m}
    exact = [name for name in methods if name in ("socp", "cascade")]
    for name in methods:
        if get_spec(name).batch is None:
            continue
        size = exact_batch_size if name in exact else batch_size
        sets = sphere_grasps(m, size, seed + 1)
        batch = ContactBatch(sets)
        arrays = {
            "positions": batch.positions,
            "normals": batch.normals,
            "friction": batch.friction,
        }
        reps = max(1, min(repeats, 3 if name in exact else 7))
        entry: dict[str, Any] = {"batch": size}
        for label, given in (("contact_batch", batch), ("raw_arrays", arrays)):
            entry[label] = _rate(partial(evaluate_batch, given, name), size, reps)
        out[name] = entry
    if exact:
        sets = sphere_grasps(m, exact_batch_size, seed + 1)
        loop = _rate(lambda: [evaluate(cs, "socp") for cs in sets], exact_batch_size, 1)
        out["socp_loop"] = {"batch": exact_batch_size, **loop}
        for name in exact:
            out[name]["x_socp_loop"] = (
                out[name]["contact_batch"]["grasps_per_s"] / loop["grasps_per_s"]
            )
            out[name]["x_socp_loop_cpu"] = (
                out[name]["contact_batch"]["cpu_grasps_per_s"] / loop["cpu_grasps_per_s"]
            )
    if "cascade" in out:
        sets = sphere_grasps(m, exact_batch_size, seed + 1)
        batch = ContactBatch(sets)
        casc = evaluate_batch(batch, "cascade")
        truth = [evaluate(cs, "socp") for cs in sets]
        names, counts = np.unique(casc.extras["decided_by"], return_counts=True)
        split = {}
        for label, k in zip(names.tolist(), counts.tolist(), strict=True):
            lo, hi = wilson(k, exact_batch_size)
            split[label] = {"count": k, "rate": k / exact_batch_size, "wilson95": [lo, hi]}
        compared = wrong = 0
        for q, fc in zip(truth, casc.force_closure.tolist(), strict=True):
            s_star = q.extras.get("s_star", 0.0)
            if q.status != "rank_deficient" and abs(s_star) <= 1e-6:
                continue
            compared += 1
            wrong += int(fc != q.force_closure)
        out["cascade"]["split"] = split
        out["cascade"]["compared"] = compared
        out["cascade"]["wrong_verdicts"] = wrong
        out["cascade"]["wrong_wilson95"] = list(wilson(wrong, compared))
    return out


# ---------------------------------------------------------------- the SOCP through cvxpy
def _split(cs: ContactSet) -> Any:
    from graspbench.wrench import grasp_matrix

    gm = grasp_matrix(cs)
    if cs.model != "point" or not all(gm.friction_columns):
        raise OptionError("the cvxpy comparison takes point contacts with friction only")
    return gm.matrix


def _s_value(prob: Any, s: Any) -> float:
    """s* of a solved cvxpy problem; -inf when it is infeasible (as ``socp`` reports), else nan."""
    if s.value is not None:
        return float(s.value)
    return float("-inf") if str(prob.status).startswith("infeasible") else float("nan")


def _gap(a: float, b: float) -> float:
    """|a - b|, 0 when both are -inf (both infeasible), inf when only one is."""
    if np.isneginf(a) and np.isneginf(b):
        return 0.0
    return float(abs(a - b)) if np.isfinite(a) and np.isfinite(b) else float("inf")


def socp_cvxpy_fresh(cs: ContactSet) -> float:
    """s* of the force-closure SOCP of ``DESIGN.md`` built and solved anew in cvxpy (Clarabel)."""
    import cvxpy as cp

    g = _split(cs)
    m = cs.m
    f = cp.Variable(3 * m)
    s = cp.Variable()
    cons = [g @ f == 0, cp.sum(f[0::3]) == m]
    for i in range(m):
        cons.append(cp.SOC(float(cs.friction[i]) * f[3 * i] - s, f[3 * i + 1 : 3 * i + 3]))
    prob = cp.Problem(cp.Maximize(s), cons)
    prob.solve(solver=cp.CLARABEL)
    return _s_value(prob, s)


@lru_cache(maxsize=16)
def _cvxpy_cached(m: int) -> tuple[Any, Any, Any, Any]:
    import cvxpy as cp

    g = cp.Parameter((6, 3 * m))
    mu = cp.Parameter(m, nonneg=True)
    f = cp.Variable(3 * m)
    s = cp.Variable()
    cons = [g @ f == 0, cp.sum(f[0::3]) == m]
    for i in range(m):
        cons.append(cp.SOC(mu[i] * f[3 * i] - s, f[3 * i + 1 : 3 * i + 3]))
    return cp.Problem(cp.Maximize(s), cons), g, mu, s


def socp_cvxpy_cached(cs: ContactSet) -> float:
    """s* of the same SOCP: one parametrised cvxpy problem per m, re-solved with new data."""
    import cvxpy as cp

    prob, g, mu, s = _cvxpy_cached(cs.m)
    g.value = _split(cs)
    mu.value = np.asarray(cs.friction)
    prob.solve(solver=cp.CLARABEL)
    return _s_value(prob, s)


def socp_comparison(
    grasps: Sequence[ContactSet], repeats: int, budget: float, min_time: float = 0.0
) -> dict[str, Any]:
    """Clarabel API (``evaluate(cs, "socp")``) against the cvxpy models on the same grasps."""
    from graspbench.methods import evaluate

    def s_api(cs: ContactSet) -> float:
        return float(evaluate(cs, "socp").extras["s_star"])

    values = [(s_api(cs), socp_cvxpy_fresh(cs), socp_cvxpy_cached(cs)) for cs in grasps]
    gap = max((max(_gap(a, b), _gap(a, c)) for a, b, c in values), default=float("nan"))
    infeasible = sum(1 for a, _, _ in values if np.isneginf(a))
    api = time_calls(s_api, grasps, repeats, budget, min_time)
    fresh = time_calls(socp_cvxpy_fresh, grasps, repeats, budget, min_time)
    cached = time_calls(socp_cvxpy_cached, grasps, repeats, budget, min_time)
    return {
        "m": grasps[0].m,
        "clarabel_api": api.as_dict(),
        "cvxpy_new_problem": fresh.as_dict(),
        "cvxpy_cached_problem": cached.as_dict(),
        "ratio_new": fresh.median / api.median,
        "ratio_cached": cached.median / api.median,
        "max_s_gap": gap,
        "grasps": len(values),
        "infeasible": infeasible,
    }


def hull_comparison(
    grasps: Sequence[ContactSet], repeats: int, budget: float, min_time: float = 0.0
) -> dict[str, Any]:
    """``evaluate(cs, "l1_hull")`` against scipy's ``ConvexHull`` on the same primitive wrenches.

    The points (edges = 8) are computed before the timer; qhull gets the options l1_hull uses.
    Timed over all grasps and over the force-closure ones alone (where l1_hull needs no
    distance computation after the hull).
    """
    from scipy.spatial import ConvexHull, QhullError

    from graspbench.methods import evaluate
    from graspbench.wrench import stacked_primitive_wrenches

    try:
        from graspbench.methods._hull import QHULL_OPTIONS as options
    except ImportError:  # pragma: no cover - depends on l1_hull's helpers
        options = None
    points = {id(cs): stacked_primitive_wrenches(cs, 8)[0] for cs in grasps}
    usable = []  # qhull's own call must succeed on the points (it raises on flat sets)
    for cs in grasps:
        try:
            ConvexHull(points[id(cs)], qhull_options=options)
        except QhullError:
            continue
        usable.append(cs)
    grasps = usable
    if not grasps:
        return {"qhull_options": options, "note": "no full-dimensional point set"}
    fc = [cs for cs in grasps if evaluate(cs, "l1_hull").force_closure]
    out: dict[str, Any] = {"m": grasps[0].m, "qhull_options": options, "fc_grasps": len(fc)}
    for label, sets in (("all", list(grasps)), ("fc", fc)):
        if not sets:
            continue
        method = time_calls(lambda cs: evaluate(cs, "l1_hull"), sets, repeats, budget, min_time)
        qhull = time_calls(
            lambda cs: ConvexHull(points[id(cs)], qhull_options=options),
            sets,
            repeats,
            budget,
            min_time,
        )
        out[label] = {
            "l1_hull": method.as_dict(),
            "qhull": qhull.as_dict(),
            "ratio": method.median / qhull.median,
        }
    return out


# ---------------------------------------------------------------------- solver floors
def solver_floors(
    grasps: Sequence[ContactSet], repeats: int, budget: float, min_time: float = 0.0
) -> dict[str, Any]:
    """The solvers' own calls on the grasps' problems, beside the checks that make them.

    ``socp``: Clarabel's data update of A on the reused solver and its ``solve()``, the
    problems built before the timer (settings as ``socp`` uses them), and Clarabel's
    ``solve()`` alone on unchanged data. ``lp``: HiGHS's ``passModel`` and ``run`` on the same
    LPs (``lp(solver="highs")``), and the compiled dense simplex alone. The difference to the
    check's own median is the Python around the solver.
    """
    from graspbench.methods import _clarabel, socp
    from graspbench.methods import lp as lp_method
    from graspbench.methods._highs import run as run_highs

    out: dict[str, Any] = {"m": grasps[0].m}
    problems = [socp.single_problem(cs) for cs in grasps]
    st = problems[0][0]
    if all(p[0] is st for p in problems):  # one structure: one reused solver
        p, q, a, b, cones = socp._problem(st, problems[0][2])
        solver = _clarabel._build(p, q, a, b, cones, socp._settings(1e-8, 100))
        values = [pr[2].tolist() for pr in problems]

        def update_solve(k: int) -> None:
            solver.update(A=values[k])
            solver.solve()

        index = list(range(len(grasps)))
        out["clarabel_update_solve"] = time_calls(
            update_solve, index, repeats, budget, min_time
        ).as_dict()
        out["clarabel_solve"] = time_calls(
            lambda _k: solver.solve(), index, repeats, budget, min_time
        ).as_dict()
    points = []
    for cs in grasps:
        uniform = cs.model == "point" and float(cs.friction.min()) > 0.0
        points.append(
            lp_method._point_contact_data(cs, 8)[0]
            if uniform
            else lp_method.primitive_points(cs, 8)
        )
    h = lp_method._highs()

    def highs(k: int) -> None:
        h.passModel(lp_method._lp(points[k]))
        run_highs(h)

    index = list(range(len(grasps)))
    out["highs_pass_run"] = time_calls(highs, index, repeats, budget, min_time).as_dict()
    out["dense_simplex"] = time_calls(
        lambda k: lp_method._dense(points[k]), index, repeats, budget, min_time
    ).as_dict()
    out["lp_highs"] = time_calls(
        lambda k: lp_method.run(grasps[k], solver="highs"), index, repeats, budget, min_time
    ).as_dict()
    return out


# ---------------------------------------------------------------------- targets
#: the speed targets of the exact checks and the ellipsoid at m = 4: (label, where in the
#: result, the wall and cpu keys there, "min" (at least) or "max" (at most), the bound)
TARGETS: tuple[tuple[str, tuple[str, ...], str, str, str, float], ...] = (
    (
        "cascade batch [grasps/s]",
        ("batches", "cascade", "contact_batch"),
        "grasps_per_s",
        "cpu_grasps_per_s",
        "min",
        100_000.0,
    ),
    (
        "cascade batch / socp loop",
        ("batches", "cascade"),
        "x_socp_loop",
        "x_socp_loop_cpu",
        "min",
        10.0,
    ),
    (
        "ellipsoid batch [grasps/s]",
        ("ellipsoid_batch",),
        "grasps_per_s",
        "cpu_grasps_per_s",
        "min",
        1_500_000.0,
    ),
    ("socp median [us]", ("methods", "socp", "4"), "median_us", "cpu_median_us", "max", 70.0),
    ("lp median [us]", ("methods", "lp", "4"), "median_us", "cpu_median_us", "max", 150.0),
    (
        "cascade median / socp median",
        ("methods",),
        "cascade_over_socp",
        "cascade_over_socp_cpu",
        "max",
        0.5,
    ),
)


def targets(result: dict[str, Any]) -> list[dict[str, Any]]:
    """Each speed target of :data:`TARGETS` beside this run's figures (wall and cpu).

    ``met`` judges the wall figure (None when the run did not measure it); the cpu figure is
    printed beside it, since wall times on a loaded machine say little.
    """
    methods = result.get("methods", {})
    ratios: dict[str, float] = {}
    try:
        casc, sp = methods["cascade"]["4"], methods["socp"]["4"]
        ratios = {
            "cascade_over_socp": casc["median_us"] / sp["median_us"],
            "cascade_over_socp_cpu": casc["cpu_median_us"] / sp["cpu_median_us"],
        }
    except (KeyError, ZeroDivisionError):
        pass
    out = []
    for label, path, wall_key, cpu_key, kind, bound in TARGETS:
        node: Any = result
        for key in path:
            node = node.get(key, {}) if isinstance(node, dict) else {}
        if path == ("methods",):
            node = ratios
        wall = node.get(wall_key) if isinstance(node, dict) else None
        cpu = node.get(cpu_key) if isinstance(node, dict) and cpu_key else None
        met = None
        if wall is not None and np.isfinite(wall):
            met = bool(wall >= bound) if kind == "min" else bool(wall <= bound)
        out.append(
            {"target": label, "kind": kind, "bound": bound, "wall": wall, "cpu": cpu, "met": met}
        )
    return out


# ---------------------------------------------------------------------- the command
def run_bench(
    *,
    methods: Sequence[str] | None = None,
    sizes: Sequence[int] = DEFAULT_SIZES,
    grasps: int = 10,
    repeats: int = 20,
    budget: float = 3.0,
    min_time: float = 0.5,
    batch_size: int = 20_000,
    exact_batch_size: int = 5_000,
    seed: int = 0,
    progress: Callable[[str], None] | None = None,
) -> dict[str, Any]:
    """Run every part of the benchmark; returns a JSON-ready dict."""
    from graspbench.methods import available_methods, get_spec

    names = available_methods() if methods is None else list(methods)
    for name in names:
        get_spec(name)  # MethodNotFound lists the installed ones
    say = progress or (lambda _msg: None)
    sets = {m: sphere_grasps(m, grasps, seed) for m in sizes}
    per_method: dict[str, dict[str, Any]] = {}
    for name in names:
        per_method[name] = {}
        for m in sizes:
            say(f"{name} m={m}")
            per_method[name][str(m)] = time_method(
                name, sets[m], repeats, budget, min_time
            ).as_dict()
    out: dict[str, Any] = {
        "machine": {
            "python": platform.python_version(),
            "platform": platform.platform(),
            "cpus": os.cpu_count(),
            "load_average": list(os.getloadavg()) if hasattr(os, "getloadavg") else None,
        },
        "settings": {
            "sizes": list(sizes),
            "grasps": grasps,
            "repeats": repeats,
            "budget_s": budget,
            "min_time_s": min_time,
            "seed": seed,
            "friction": 0.5,
            "batch_size": batch_size,
            "exact_batch_size": exact_batch_size,
        },
        "methods": per_method,
    }
    m4 = 4 if 4 in sets else sizes[0]
    if any(get_spec(name).batch is not None for name in names):
        say("batch forms")
        out["batches"] = batch_throughput(names, batch_size, exact_batch_size, repeats, seed, m4)
    if "ellipsoid" in names:
        out["ellipsoid_batch"] = ellipsoid_throughput(batch_size, repeats, seed, m4)
    if "socp" in names:
        say("socp: Clarabel API vs cvxpy")
        out["socp_vs_cvxpy"] = socp_comparison(
            sets.get(m4) or sphere_grasps(m4, grasps, seed), repeats, budget, min_time
        )
    if "socp" in names or "lp" in names:
        say("solver floors: Clarabel and HiGHS alone")
        out["solver_floors"] = solver_floors(
            sets.get(m4) or sphere_grasps(m4, grasps, seed), repeats, budget, min_time
        )
    if "l1_hull" in names:
        out["l1_hull_vs_qhull"] = []
        for m in sizes:
            say(f"l1_hull vs qhull m={m}")
            out["l1_hull_vs_qhull"].append(hull_comparison(sets[m], repeats, budget, min_time))
    if hasattr(os, "getloadavg"):
        out["machine"]["load_average_end"] = list(os.getloadavg())
    out["targets"] = targets(out)
    return out


def _us(value: float) -> str:
    if not np.isfinite(value):
        return "-"
    return f"{value:,.1f}" if value < 1e4 else f"{value:,.0f}"


def print_report(result: dict[str, Any]) -> None:
    """Rich tables of a :func:`run_bench` result."""
    from rich.console import Console
    from rich.table import Table

    console = Console(width=140)
    sizes = result["settings"]["sizes"]
    console.print(
        "[bold]median time per check[/] \\[us]: wall (process cpu), warm evaluate() calls on"
        " seeded random grasps on a sphere, mu = 0.5"
    )
    table = Table()
    table.add_column("method")
    for m in sizes:
        table.add_column(f"m={m}", justify="right")
    for name, cells in result["methods"].items():
        row = []
        for m in sizes:
            c = cells[str(m)]
            if c["calls"]:
                row.append(f"{_us(c['median_us'])} ({_us(c['cpu_median_us'])})")
            else:
                row.append("refused" if c["note"].startswith("refused") else "error")
        table.add_row(name, *row)
    console.print(table)
    if "ellipsoid_batch" in result:
        e = result["ellipsoid_batch"]
        console.print(
            f"ellipsoid batch (m={e['m']}, {e['batch']:,} grasps): "
            f"{e['grasps_per_s']:,.0f} grasps/s wall, {e['cpu_grasps_per_s']:,.0f} per cpu-second"
            f" ({e['median_s'] * 1e3:.1f} ms per batch)"
        )
    if "batches" in result:
        _print_batches(console, result["batches"])
    if "socp_vs_cvxpy" in result:
        s = result["socp_vs_cvxpy"]
        console.print(f"[bold]socp, m={s['m']}[/]: Clarabel API vs the same SOCP in cvxpy")
        t = Table()
        for col in ("formulation", "median \\[us]", "p90 \\[us]", "x slower than API"):
            t.add_column(col, justify="right" if col != "formulation" else "left")
        t.add_row("Clarabel API (socp)", _us(s["clarabel_api"]["median_us"]),
                  _us(s["clarabel_api"]["p90_us"]), "1.0")  # fmt: skip
        t.add_row("cvxpy, new problem", _us(s["cvxpy_new_problem"]["median_us"]),
                  _us(s["cvxpy_new_problem"]["p90_us"]), f"{s['ratio_new']:.1f}")  # fmt: skip
        t.add_row("cvxpy, cached problem", _us(s["cvxpy_cached_problem"]["median_us"]),
                  _us(s["cvxpy_cached_problem"]["p90_us"]), f"{s['ratio_cached']:.1f}")  # fmt: skip
        console.print(t)
        console.print(
            f"largest |s* gap| between the formulations: {s['max_s_gap']:.1e} over"
            f" {s['grasps']} grasps, {s['infeasible']} of them infeasible (s* = -inf; the gap is"
            " inf if the formulations disagree on that)"
        )
    if "l1_hull_vs_qhull" in result:
        console.print(
            "[bold]l1_hull vs qhull[/] (scipy ConvexHull) on the same primitive wrenches \\[us]"
        )
        t = Table()
        for col in ("m", "grasps", "l1_hull", "qhull", "ratio"):
            t.add_column(col, justify="right")
        for h in result["l1_hull_vs_qhull"]:
            if "m" not in h:
                continue
            for label in ("all", "fc"):
                if label in h:
                    c = h[label]
                    t.add_row(str(h["m"]), label, _us(c["l1_hull"]["median_us"]),
                              _us(c["qhull"]["median_us"]), f"{c['ratio']:.2f}")  # fmt: skip
        console.print(t)
    if "solver_floors" in result:
        f = result["solver_floors"]
        parts = [
            f"{label} {_us(f[key]['median_us'])} ({_us(f[key]['cpu_median_us'])})"
            for key, label in (
                ("clarabel_update_solve", "Clarabel update + solve"),
                ("clarabel_solve", "Clarabel solve alone"),
                ("highs_pass_run", "HiGHS passModel + run"),
                ("lp_highs", "lp(solver=highs)"),
                ("dense_simplex", "dense simplex alone"),
            )
            if key in f
        ]
        console.print(f"[bold]solver floors[/], m={f['m']} \\[us], wall (cpu): " + ", ".join(parts))
    if "targets" in result:
        _print_targets(console, result["targets"])
    load = result["machine"].get("load_average")
    if load:
        end = result["machine"].get("load_average_end")
        tail = f", at the end: {end[0]:.2f}" if end else ""
        console.print(
            f"load average at start: {load[0]:.2f}{tail} ({result['machine']['cpus']} cpus)"
        )


def _print_targets(console: Any, rows: list[dict[str, Any]]) -> None:
    from rich.markup import escape
    from rich.table import Table

    console.print("[bold]speed targets[/] (m = 4; met: judged on the wall figure of this run)")
    t = Table()
    for col in ("target", "bound", "wall", "cpu", "met"):
        t.add_column(col, justify="left" if col == "target" else "right")

    def fmt(v: Any) -> str:
        if v is None or not np.isfinite(v):
            return "-"
        return f"{v:,.2f}" if abs(v) < 100 else f"{v:,.0f}"

    for r in rows:
        bound = (">= " if r["kind"] == "min" else "<= ") + fmt(r["bound"])
        met = "not measured" if r["met"] is None else ("yes" if r["met"] else "no")
        t.add_row(escape(r["target"]), bound, fmt(r["wall"]), fmt(r["cpu"]), met)
    console.print(t)


def _per_s(rate: dict[str, float]) -> str:
    return f"{rate['grasps_per_s']:,.0f} ({rate['cpu_grasps_per_s']:,.0f})"


def _print_batches(console: Any, b: dict[str, Any]) -> None:
    from rich.table import Table

    console.print(
        f"[bold]batch forms[/] (evaluate_batch, m={b['m']}): grasps/s wall (per cpu-second)"
    )
    t = Table()
    for col in ("method", "grasps", "ContactBatch", "raw arrays", "x socp loop"):
        t.add_column(col, justify="left" if col == "method" else "right")
    for name, e in b.items():
        if not isinstance(e, dict) or "contact_batch" not in e:
            continue
        ratio = f"{e['x_socp_loop']:.1f}" if "x_socp_loop" in e else "-"
        cells = [_per_s(e["contact_batch"]), _per_s(e["raw_arrays"])]
        t.add_row(name, f"{e['batch']:,}", *cells, ratio)
    if "socp_loop" in b:
        loop = b["socp_loop"]
        t.add_row("socp, Python loop", f"{loop['batch']:,}", _per_s(loop), "-", "1.0")
    console.print(t)
    c = b.get("cascade", {})
    if "split" in c:
        parts = ", ".join(
            f"{label} {v['rate']:.1%} [{v['wilson95'][0]:.1%}, {v['wilson95'][1]:.1%}]"
            for label, v in c["split"].items()
        )
        lo, hi = c["wrong_wilson95"]
        console.print(
            f"cascade split (95 % Wilson): {parts}; {c['wrong_verdicts']} wrong verdicts of"
            f" {c['compared']} against socp outside |s*| <= 1e-6 ([{lo:.2%}, {hi:.2%}])"
        )


def _int_list(text: str) -> list[int]:
    try:
        values = [int(v) for v in text.split(",") if v.strip()]
    except ValueError as error:
        raise argparse.ArgumentTypeError(f"expected integers like 3,4,5, got {text!r}") from error
    if not values or min(values) < 1:
        raise argparse.ArgumentTypeError(f"expected integers >= 1, got {text!r}")
    return values


def register(sub: Any) -> None:
    """Add the ``bench`` sub-command."""
    p = sub.add_parser("bench", help="time every installed force-closure check")
    p.add_argument("--repeats", type=int, default=20, help="timed rounds over the grasps")
    p.add_argument("--grasps", type=int, default=10, help="seeded random grasps per size")
    p.add_argument("--sizes", type=_int_list, default=list(DEFAULT_SIZES), help="e.g. 3,4,5")
    p.add_argument("--methods", default=None, help="comma-separated names (default: all)")
    p.add_argument("--budget", type=float, default=3.0, help="seconds per method and size")
    p.add_argument(
        "--min-time", type=float, default=0.5, help="keep sampling fast calls this long [s]"
    )
    p.add_argument(
        "--batch-size", type=int, default=20_000, help="batch size of the approximate checks"
    )
    p.add_argument(
        "--exact-batch-size", type=int, default=5_000, help="batch size of socp and cascade"
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", metavar="OUT", default=None, help="also write the results here")
    p.set_defaults(func=_run)


def _run(args: argparse.Namespace) -> int:
    from rich.console import Console

    if (
        min(args.repeats, args.grasps, args.batch_size, args.exact_batch_size) < 1
        or args.budget <= 0
    ):
        raise OptionError(
            "--repeats, --grasps, --batch-size, --exact-batch-size must be >= 1 and --budget > 0"
        )
    if args.min_time < 0:
        raise OptionError(f"--min-time: {args.min_time} must be >= 0 [s]")
    methods = None if args.methods is None else [s for s in args.methods.split(",") if s]
    out = None
    if args.json:  # checked before the run, so that a bad path costs no measurement
        out = Path(args.json)
        try:
            out.parent.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise OptionError(f"--json {args.json}: cannot create its folder ({error})") from None
        if out.is_dir():
            raise OptionError(f"--json {args.json}: is a folder, expected a file name")
    console = Console(stderr=True)
    result = run_bench(
        methods=methods,
        sizes=args.sizes,
        grasps=args.grasps,
        repeats=args.repeats,
        budget=args.budget,
        min_time=args.min_time,
        batch_size=args.batch_size,
        exact_batch_size=args.exact_batch_size,
        seed=args.seed,
        progress=lambda msg: console.log(msg),
    )
    print_report(result)
    if out is not None:
        tmp = out.with_name(out.name + ".tmp")
        tmp.write_text(json.dumps(result, indent=2) + "\n", encoding="utf-8")
        tmp.replace(out)  # atomic: an old file is replaced whole or not at all
    return 0


__all__ = [
    "TARGETS",
    "batch_throughput",
    "hull_comparison",
    "run_bench",
    "socp_comparison",
    "socp_cvxpy_cached",
    "socp_cvxpy_fresh",
    "solver_floors",
    "sphere_grasps",
    "targets",
    "time_calls",
    "wilson",
]
