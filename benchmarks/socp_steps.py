"""Where the time of one ``evaluate(cs, "socp")`` goes, step by step; optionally against a revision.

    python benchmarks/socp_steps.py [--rounds 20] [--seed 0] [--against REV]

Each step of the single call is timed twice on ``sphere_grasps(4, 200, seed)``: inside the
pipeline (as a call runs it, after the previous call's Clarabel solve) and alone (the step
repeated over the 200 grasps in a loop of its own). With ``--against REV`` the call is also timed
as it was at git revision REV (its ``methods/socp.py`` and ``methods/_common.py`` loaded from git,
run under the front door of that time: every option validated, ``dataclasses.replace``), the
two interleaved grasp by grasp in this one process, and every answer compared bit for bit.
Medians [us] of wall time (perf_counter_ns); the load average is printed.
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib.util
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

import graspbench as gb
from graspbench.bench import sphere_grasps
from graspbench.methods import _clarabel, _filled, get_spec, resolve_options, socp
from graspbench.methods._common import rank6_certified
from graspbench.quality import DECIDED_STATUSES

ROOT = Path(__file__).resolve().parents[1]
pc = time.perf_counter_ns


def median_us(values: list[int]) -> float:
    return statistics.median(values) / 1000


def steps(grasps: list[Any], rounds: int) -> None:
    names = (
        "front door: contacts, spec, options",
        "structure lookup",
        "buffer of the grasp's numbers",
        "gathers of G and A's values",
        "rank 6 certificate",
        "Csc and settings",
        "Clarabel: reused solver, update, solve",
        "answer: the Quality",
        "copy into evaluate's Quality",
    )
    inside: dict[str, list[int]] = {n: [] for n in names}
    for _ in range(rounds):
        for cs in grasps:
            t = [pc()]
            spec = get_spec("socp")
            opts = resolve_options("socp", {})
            t.append(pc())
            st = socp._structure_of(cs)
            t.append(pc())
            buf = socp._buffer(cs, st)
            t.append(pc())
            g, values = buf[st.g_src], buf[st.v_src]
            t.append(pc())
            rank = 6 if rank6_certified(g) else socp.svd_rank(g)
            t.append(pc())
            p, q, a, b, cones = socp._problem(st, values)
            settings = socp._settings(1e-8, 100)
            t.append(pc())
            sol = _clarabel.solve_reusing(id(st), p, q, a, b, cones, settings)
            t.append(pc())
            answer = socp._answer(sol, rank, st.n, 1e-8)
            t.append(pc())
            _filled(answer, {"method": spec.name, "options": opts, "contacts": cs})
            t.append(pc())
            for k, name in enumerate(names):
                inside[name].append(t[k + 1] - t[k])
    # alone: each step over the 200 grasps in its own loop, on data made beforehand
    st = socp._structure_of(grasps[0])
    bufs = [socp._buffer(cs, st) for cs in grasps]
    gs = [buf[st.g_src] for buf in bufs]
    vals = [buf[st.v_src] for buf in bufs]
    lists = [v.tolist() for v in vals]
    settings = socp._settings(1e-8, 100)
    socp._solve(st, vals[0], 1e-8, 100)
    solver = _clarabel._reused.solvers[(socp.clarabel.DefaultSolver, id(st), id(settings))]
    sols = [socp._solve(st, v, 1e-8, 100) for v in vals]
    answers = [socp._answer(s, 6, st.n, 1e-8) for s in sols]
    opts = resolve_options("socp", {})
    alone_calls = (
        lambda k: (get_spec("socp"), resolve_options("socp", {})),
        lambda k: socp._structure_of(grasps[k]),
        lambda k: socp._buffer(grasps[k], st),
        lambda k: (bufs[k][st.g_src], bufs[k][st.v_src]),
        lambda k: rank6_certified(gs[k]),
        lambda k: (socp._problem(st, vals[k]), socp._settings(1e-8, 100)),
        lambda k: (solver.update(A=lists[k]), solver.solve()),
        lambda k: socp._answer(sols[k], 6, st.n, 1e-8),
        lambda k: _filled(answers[k], {"method": "socp", "options": opts}),
    )
    alone = {}
    for name, call in zip(names, alone_calls, strict=True):
        times = []
        for _ in range(rounds):
            for k in range(len(grasps)):
                t0 = pc()
                call(k)
                times.append(pc() - t0)
        alone[name] = median_us(times)
    whole = []
    for _ in range(rounds):
        for cs in grasps:
            t0 = pc()
            gb.evaluate(cs, "socp")
            whole.append(pc() - t0)
    print(f"load {os.getloadavg()[0]:.2f}; step medians [us], 200 grasps x {rounds} rounds")
    print("| step | in the pipeline | alone |\n|---|---|---|")
    for name in names:
        print(f"| {name} | {median_us(inside[name]):.1f} | {alone[name]:.1f} |")
    total_in = sum(median_us(v) for v in inside.values())
    print(f"| sum of the medians | {total_in:.1f} | {sum(alone.values()):.1f} |")
    print(f"| evaluate(cs, 'socp') | {median_us(whole):.1f} | |")


def varied_grasps(count: int, seed: int) -> list[Any]:
    """The test suite's varied grasps (``tests/test_socp.py``): soft, frictionless, rank
    deficient."""
    sys.path.insert(0, str(ROOT / "tests"))
    from test_socp import varied_grasps as grasps

    return list(grasps(count, seed))


def load_revision(rev: str) -> Any:
    """``methods/socp.py`` of ``rev`` as a module, with ``rank6_certified`` of the same rev."""
    folder = Path(tempfile.mkdtemp(prefix="socp_rev_"))
    modules = {}
    for name in ("_common", "socp"):
        text = subprocess.run(
            ["git", "-C", str(ROOT), "show", f"{rev}:methods/{name}.py"],
            check=True,
            capture_output=True,
            text=True,
        ).stdout
        path = folder / f"{name}_at_rev.py"
        path.write_text(text)
        spec = importlib.util.spec_from_file_location(f"{name}_at_rev", path)
        assert spec is not None and spec.loader is not None
        modules[name] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(modules[name])
    modules["socp"].rank6_certified = modules["_common"].rank6_certified
    return modules["socp"]


def against(rev: str, grasps: list[Any], rounds: int) -> None:
    old = load_revision(rev)
    spec = get_spec("socp")
    nan = float("nan")

    def before(cs: Any) -> Any:  # evaluate() of that time around the old module's run
        opts = {**spec.options}
        assert spec.check_options is not None
        spec.check_options(opts)
        start = pc()
        q = old.run(cs, **opts)
        elapsed = (pc() - start) * 1e-9
        if q.status not in DECIDED_STATUSES:
            return dataclasses.replace(
                q, force_closure=False, margin=nan, method="socp", options=opts,
                solve_time=elapsed, contacts=cs,
            )  # fmt: skip
        return dataclasses.replace(q, method="socp", options=opts, solve_time=elapsed, contacts=cs)

    def bits(q: Any) -> tuple[Any, ...]:
        extras = {k: np.float64(v).tobytes() if k == "s_star" else v for k, v in q.extras.items()}
        margin = "nan" if math.isnan(q.margin) else np.float64(q.margin).tobytes()
        force = None if q.force is None else q.force.tobytes()
        return q.force_closure, q.status, margin, sorted(extras.items()), force

    checked = grasps + sphere_grasps(4, 5000, 3) + varied_grasps(1500, 7)
    differ = 0
    statuses: dict[str, int] = {}
    for cs in checked:
        now = gb.evaluate(cs, "socp")
        statuses[now.status] = statuses.get(now.status, 0) + 1
        differ += bits(before(cs)) != bits(now)
    print(
        f"answers differing in any bit (verdict, status, margin, extras, force): {differ} of"
        f" {len(checked)} (the 200, sphere_grasps(4, 5000, 3), the tests' varied_grasps(1500,"
        f" 7); {statuses})"
    )
    times: dict[str, list[int]] = {"before": [], "after": []}
    calls = {"before": before, "after": lambda cs: gb.evaluate(cs, "socp")}
    for r in range(rounds):
        for k, cs in enumerate(grasps):
            order = ("before", "after") if (r + k) % 2 == 0 else ("after", "before")
            for name in order:
                t0 = pc()
                calls[name](cs)
                times[name].append(pc() - t0)
    print(
        f"load {os.getloadavg()[0]:.2f}; evaluate(cs, 'socp') at {rev} and now, interleaved,"
        f" 200 grasps x {rounds} rounds: median {median_us(times['before']):.1f} ->"
        f" {median_us(times['after']):.1f} us (min {min(times['before']) / 1000:.1f} ->"
        f" {min(times['after']) / 1000:.1f})"
    )


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--against", metavar="REV", help="git revision to compare with")
    args = parser.parse_args(argv)
    grasps = sphere_grasps(4, 200, args.seed)
    for cs in grasps:
        gb.evaluate(cs, "socp")
    steps(grasps, args.rounds)
    if args.against:
        against(args.against, grasps, args.rounds)


if __name__ == "__main__":
    main(sys.argv[1:])
