"""Planner-made grasps for the harness, and the planner experiment (checks inside the planner).

:func:`planner_cases` plans seeded object poses of some scenarios and returns the grasps found,
as the harness's ``dataset: {kind: planner, params: {...}}`` expects. :func:`run_experiment`
plans every pose once per force-closure check and tabulates, per check, the success rate, the
planning time, the time spent in the check and how often the check accepted a grasp that the
exact ``socp`` test rejects (``experiments/planner_methods.yaml``).
"""

from __future__ import annotations

import copy
import time
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from graspbench.contacts import ContactSet
from graspbench.exceptions import ConfigError, GraspbenchError
from graspbench.planner.scenario import load_scenario, parse_set

DEFAULT_SCENARIOS = [
    "experiments/scenarios/can_breast.yaml",
    "experiments/scenarios/can_waist.yaml",
]

_PARAMS = {
    "scenarios": DEFAULT_SCENARIOS,  # scenario files (see scenario_path for relative ones)
    "poses": 3,  # seeded object poses per scenario
    "jitter_xy": 0.03,  # half-width [m] of the uniform object position offset
    "jitter_yaw": 3.14159,  # half-width [rad] of the uniform yaw
    "method": None,  # force-closure check of the planner (default: each scenario's)
    "set": {},  # overrides merged into every scenario (same keys as --set)
}


def scenario_path(path: str | Path, base_dir: str | Path | None = None) -> Path:
    """Where a scenario file named in an experiment lies.

    A relative path is looked up first in ``base_dir`` (the experiment file's folder, as the
    harness reads relative dataset files) and then in the working directory.

    Raises
    ------
    ConfigError
        When neither place holds the file (both places are named).
    """
    given = Path(path)
    if given.is_absolute():
        tried = [given]
    else:
        tried = ([Path(base_dir) / given] if base_dir is not None else []) + [Path.cwd() / given]
    for candidate in tried:
        if candidate.is_file():
            return candidate
    raise ConfigError(
        f"scenario file {str(path)!r} does not exist (looked in: "
        + ", ".join(str(c) for c in tried)
        + ")"
    )


def _params(params: Mapping[str, Any]) -> dict[str, Any]:
    unknown = sorted(set(params) - set(_PARAMS))
    if unknown:
        raise ConfigError(f"planner dataset params: unknown {unknown}; accepted: {sorted(_PARAMS)}")
    out = copy.deepcopy(_PARAMS)
    out.update(params)
    if not isinstance(out["poses"], int) or out["poses"] < 1:
        raise ConfigError(
            f"planner dataset params: poses must be an integer >= 1, not {out['poses']!r}"
        )
    return out


def pose_overrides(scenario: dict[str, Any], k: int, seed: int, p: Mapping[str, Any]) -> dict:
    """Overrides of the ``k``-th seeded pose: object position and yaw jittered, planner seed."""
    rng = np.random.default_rng([seed, k])
    xy = np.asarray(scenario["object"]["xy"], dtype=float)
    if k > 0:  # pose 0 is the scenario's own
        xy = xy + rng.uniform(-1, 1, 2) * float(p["jitter_xy"])
    yaw = float(scenario["object"]["yaw"]) + (
        float(rng.uniform(-1, 1) * float(p["jitter_yaw"])) if k > 0 else 0.0
    )
    return {"object": {"xy": xy.round(4).tolist(), "yaw": round(yaw, 4)},
            "planner": {"seed": int(seed * 1000 + k)}}  # fmt: skip


def _merge(a: dict[str, Any], b: Mapping[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(a)
    for k, v in b.items():
        out[k] = _merge(out[k], v) if isinstance(v, Mapping) and isinstance(out.get(k), dict) else v
    return out


def _refinement_columns(r: Any) -> dict[str, Any]:
    """Refinement record of a plan as table columns (NaN/None when refinement was off)."""
    info = None if r is None else r.refinement
    if not info:
        return {"refine_kept": None, "refine_gain": np.nan, "refine_s": np.nan}
    after = info.get("margin_after")
    gain = float(after) - float(info["margin_before"]) if info.get("kept") and after else 0.0
    return {
        "refine_kept": bool(info.get("kept")),
        "refine_gain": gain,
        "refine_s": float(info.get("time_s", np.nan)),
    }


def planner_cases(
    params: Mapping[str, Any], seed: int, base_dir: str | Path | None = None
) -> list[tuple[str, ContactSet, dict]]:
    """Grasps planned for seeded object poses of some scenarios.

    Parameters
    ----------
    params : ``scenarios`` (list of YAML paths), ``poses`` (per scenario), ``jitter_xy`` [m],
        ``jitter_yaw`` [rad], ``method`` (the planner's check), ``set`` (overrides).
    seed : the experiment seed (poses and the planner's samples derive from it).
    base_dir : the experiment file's folder: relative scenario paths are looked up there first,
        then in the working directory (:func:`scenario_path`).

    Returns
    -------
    list of (case id, contact set, descriptors): descriptors hold ``scenario``, ``style``,
    ``fallback``, ``region``, ``planner_method``, ``planner_margin``, ``exact_force_closure``,
    ``pose``. Poses where the planner found no grasp are left out.
    """
    from graspbench.planner.planner import plan

    p = _params(params)
    out = []
    for path in p["scenarios"]:
        base = load_scenario(scenario_path(path, base_dir), p["set"])
        for k in range(int(p["poses"])):
            over = pose_overrides(base, k, seed, p)
            r = plan(_merge(base, over), method=p["method"])
            if not r.success or r.contacts is None:
                continue
            out.append(
                (
                    f"{base['name']}-{k:03d}",
                    r.contacts,
                    {
                        "scenario": base["name"],
                        "style": r.style,
                        "fallback": r.fallback,
                        "region": r.region,
                        "planner_method": r.method,
                        "planner_margin": r.margin,
                        "exact_force_closure": r.exact_force_closure,
                        "pose": k,
                    },
                )
            )
    return out


# --- the planner experiment ---------------------------------------------------------------------
_EXPERIMENT = {
    "name": "planner_methods",
    "seed": 0,
    "methods": "all",  # or a list of names
    "options": {},  # method -> options (merged over the scenarios' own)
    "dataset": {},  # planner_cases params (scenarios, poses, jitter_xy, jitter_yaw, set)
    "executor": {},  # where the plans run: kind local | processes | dask, workers, address
    "out": "results/planner/planner_methods",
}

#: (scenario as planned, check, scenario name, pose) of one plan of the experiment
PlanTask = tuple[dict[str, Any], str, str, int]
_WARM: set[str] = set()  # robots this process has planned with once (models and meshes loaded)


def plan_row(task: PlanTask) -> dict[str, Any]:
    """Plan one pose with one check: the experiment's row (runs in a worker; it pickles).

    The first plan of a process with a robot is repeated untimed first, so that no row pays
    for loading the models and meshes.
    """
    from graspbench.planner.planner import plan

    scen, name, scenario, k = task
    robot = str(scen.get("robot"))
    if robot not in _WARM:
        try:
            plan(copy.deepcopy(scen), method=name)
        except GraspbenchError:
            pass  # the timed call below reports it
        _WARM.add(robot)
    try:
        r = plan(scen, method=name)
        err = ""
    except GraspbenchError as error:  # a check refusing the input is a row too
        r, err = None, f"{type(error).__name__}: {error}"
    return {
        "method": name,
        "scenario": scenario,
        "pose": k,
        "success": bool(r is not None and r.success),
        "style": None if r is None else r.style,
        "fallback": None if r is None else r.fallback,
        "total_s": np.nan if r is None else r.timings["total_s"],
        "force_closure_s": np.nan if r is None else r.timings["force_closure_s"],
        "checks": 0 if r is None else r.counts.get("checks", 0),
        "exact_force_closure": None if r is None else r.exact_force_closure,
        "clearance_mm": np.nan if r is None or r.clearance is None else 1e3 * r.clearance,
        "mass_kg": np.nan if r is None or r.mass is None else r.mass,
        "held_mass_kg": np.nan if r is None or r.held_mass is None else r.held_mass,
        **_refinement_columns(r),
        "message": "" if r is None or r.success else r.message,
        "error": err,
    }


def _crashed_plan(task: PlanTask, why: str) -> dict[str, Any]:
    scen, name, scenario, k = task
    return {"method": name, "scenario": scenario, "pose": k, "success": False, "style": None,
            "fallback": None, "total_s": np.nan, "force_closure_s": np.nan, "checks": 0,
            "exact_force_closure": None, "clearance_mm": np.nan, "mass_kg": np.nan,
            "held_mass_kg": np.nan, **_refinement_columns(None),
            "message": "", "error": f"crashed: {why}"}  # fmt: skip


def _executor(cfg: Mapping[str, Any], where: str) -> Any:
    from pydantic import ValidationError

    from graspbench.harness.config import ExecutorConfig

    try:
        return ExecutorConfig.model_validate(dict(cfg))
    except ValidationError as error:
        bad = "; ".join(
            f"executor.{'.'.join(str(x) for x in e['loc'])}: {e.get('input')!r} is invalid:"
            f" {e['msg']}"
            for e in error.errors()
        )
        raise ConfigError(
            f"{where}: {bad}; accepted keys: {list(ExecutorConfig.model_fields)}"
        ) from None


def load_experiment(
    path: str | Path, overrides: Iterable[str] | Mapping[str, Any] = ()
) -> dict[str, Any]:
    """The planner experiment config: defaults, the file, then ``--set`` overrides."""
    file = Path(path)
    if not file.is_file():
        raise ConfigError(f"experiment file {file} does not exist")
    try:
        doc = yaml.safe_load(file.read_text()) or {}
    except yaml.YAMLError as error:
        raise ConfigError(f"{file}: not valid YAML ({error})") from None
    extra = overrides if isinstance(overrides, Mapping) else parse_set(overrides)
    cfg = copy.deepcopy(_EXPERIMENT)
    for src, where in ((doc, str(file)), (extra, f"{file} (--set)")):
        unknown = sorted(set(src) - set(_EXPERIMENT))
        if unknown:
            raise ConfigError(f"{where}: unknown key(s) {unknown}; accepted: {sorted(_EXPERIMENT)}")
        cfg = _merge(cfg, src)
    return cfg


def run_experiment(
    path: str | Path,
    overrides: Iterable[str] | Mapping[str, Any] = (),
    *,
    out: str | Path | None = None,
) -> str:
    """Plan every pose with every check; write ``<out>.csv`` and ``<out>.md``; return the table.

    Rows: one per (check, scenario, pose) with success, style, fallback, total and check time,
    the check's verdict and the exact verdict of the grasp it accepted. The plans run on the
    experiment's ``executor`` (``local``, ``processes`` or ``dask``, as the harness's labels do:
    :func:`graspbench.harness.executors.map_tasks`); each process plans once untimed before its
    first row, so no row pays for loading models, and the rows do not depend on where they ran.
    The summary per check: success rate and exact-verified rate (each with its 95 % Wilson
    interval), median planning time, median time in the check, median clearance [mm] of the
    grasps found, and the number of accepted grasps that ``socp`` rejects. A failed plan's row
    keeps its message (which limit stopped it).
    """
    import pandas as pd

    from graspbench.harness.executors import map_tasks
    from graspbench.harness.report import rate_cell
    from graspbench.methods import available_methods

    cfg = load_experiment(path, overrides)
    names = available_methods() if cfg["methods"] == "all" else list(cfg["methods"])
    unknown = sorted(set(names) - set(available_methods()))
    if unknown:
        raise ConfigError(f"methods: {unknown} not installed; installed: {available_methods()}")
    p = _params(cfg["dataset"])
    executor = _executor(cfg["executor"], str(path))
    folder = Path(path).resolve().parent
    files = [scenario_path(s, folder) for s in p["scenarios"]]
    tasks: list[PlanTask] = []
    for file in files:
        base = load_scenario(file, p["set"])
        for k in range(int(p["poses"])):
            over = pose_overrides(base, k, int(cfg["seed"]), p)
            for name in names:
                scen = _merge(base, over)
                if name in cfg["options"]:
                    scen["options"] = {**scen["options"], name: cfg["options"][name]}
                tasks.append((scen, name, base["name"], k))
    start = time.perf_counter()
    rows = list(map_tasks(plan_row, tasks, executor, on_crash=_crashed_plan))
    df = pd.DataFrame(rows).sort_values(["method", "scenario", "pose"]).reset_index(drop=True)
    ok = df[df["success"]]
    summary = (
        df.groupby("method")
        .agg(
            plans=("success", "size"),
            success_rate=("success", "mean"),
            median_total_ms=("total_s", lambda s: 1e3 * float(np.nanmedian(s))),
            median_check_ms=("force_closure_s", lambda s: 1e3 * float(np.nanmedian(s))),
        )
        .reset_index()
    )

    def rate_column(flags: Any) -> list[str]:
        """Per check, the rate of a boolean row column with its 95 % Wilson interval."""
        counts = flags.groupby(df["method"]).agg(["sum", "size"])
        return [rate_cell(int(counts.loc[m, "sum"]), int(counts.loc[m, "size"]))
                for m in summary["method"]]  # fmt: skip

    summary.insert(3, "success_95ci", rate_column(df["success"]))
    verified = df["success"] & df["exact_force_closure"].eq(True)
    summary.insert(4, "exact_verified_95ci", rate_column(verified))
    held = df["success"] & (df["held_mass_kg"] >= df["mass_kg"])
    summary.insert(5, "holds_weight_95ci", rate_column(held))
    clearance = ok.groupby("method")["clearance_mm"].median()
    summary["median_clearance_mm"] = summary["method"].map(clearance)
    false_accept = ok.assign(bad=ok["exact_force_closure"].eq(False)).groupby("method")["bad"].sum()
    summary["accepted_but_not_fc"] = summary["method"].map(false_accept).fillna(0).astype(int)
    refined = df[df["refine_kept"].notna()]
    if len(refined):  # planner.refine was on: what the refinement gained and cost, per check
        by = refined.groupby("method")
        summary["refined_kept"] = summary["method"].map(by["refine_kept"].sum()).astype("Int64")
        summary["median_margin_gain"] = summary["method"].map(by["refine_gain"].median())
        summary["median_refine_ms"] = summary["method"].map(1e3 * by["refine_s"].median())
    target = Path(out or cfg["out"])
    target.parent.mkdir(parents=True, exist_ok=True)
    df.to_csv(target.with_suffix(".csv"), index=False)
    elapsed = time.perf_counter() - start
    text = (
        f"# {cfg['name']}: force-closure checks inside the planner\n\n"
        f"{len(p['scenarios'])} scenarios x {p['poses']} seeded poses x {len(names)} checks,"
        f" seed {cfg['seed']}; executor {executor.kind}; run time {elapsed:.0f} s."
        " `exact_verified`: plans whose grasp the exact socp test also accepts;"
        " `holds_weight`: plans whose contacts hold the object's weight with every normal"
        " force <= fmax (exact friction cones; force closure alone bounds no force);"
        " `median_clearance_mm`: over the plans that succeeded;"
        " `accepted_but_not_fc`: grasps the check accepted that the exact socp test rejects.\n\n"
        + _markdown(summary)
        + "\n"
    )
    target.with_suffix(".md").write_text(text)
    return text


def _markdown(df: Any) -> str:
    """A pandas frame as a Markdown table (numbers with 3 significant digits)."""

    def cell(v: Any) -> str:
        if isinstance(v, float | np.floating):
            return f"{float(v):.3g}"
        return str(v)

    head = "| " + " | ".join(map(str, df.columns)) + " |"
    rule = "|" + "|".join("---" for _ in df.columns) + "|"
    body = ["| " + " | ".join(cell(v) for v in row) + " |" for row in df.itertuples(index=False)]
    return "\n".join([head, rule, *body])
