"""Experiment configuration: YAML -> typed models (pydantic) -> the list of runs.

An experiment file has the top-level keys ``name``, ``seed``, ``dataset``, ``methods``,
``ground_truth``, ``timing``, ``executor`` and ``output``::

    name: mine
    seed: 7
    dataset: {kind: file, path: my_grasps.json}
    methods: [{name: socp}, {name: ellipsoid, alpha: [0.3, 0.5]}, {name: l1_hull, edges: [4, 8]}]

A list under a method option expands into a sweep (the product over every listed option);
``methods: all`` means every installed check with its defaults, and an entry ``{name: all}`` in
a list means every installed check not named elsewhere in the list. A method entry may also say
``optional: true`` (skip it when not installed) and ``max_contacts: N`` (cases with more contacts
are recorded as ``skipped``). Every error is a
:class:`~graspbench.exceptions.ConfigError` naming the file, the key path, the bad value and the
accepted values. ``--set key.path=value`` (:func:`apply_override`) changes any key before the
file is validated; the value is read as YAML.
"""

from __future__ import annotations

import itertools
import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal, get_args

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from graspbench.exceptions import ConfigError, GraspbenchError

#: analytic primitives (exact surface normals) and trimesh meshes (face normals)
PRIMITIVE_SHAPES = ("sphere", "box", "cylinder", "capsule")
MESH_SHAPES = ("torus", "annulus", "icosphere", "cone")
SHAPES = PRIMITIVE_SHAPES + MESH_SHAPES
#: keys of a method entry that are not options of the check
RESERVED_METHOD_KEYS = ("name", "optional", "max_contacts")
Shape = Literal["sphere", "box", "cylinder", "capsule", "torus", "annulus", "icosphere", "cone"]
ContactModel = Literal["point", "soft"]


def _all_shapes() -> list[Shape]:
    return list(get_args(Shape))


def _primitive_shapes() -> list[Shape]:
    return [s for s in get_args(Shape) if s in PRIMITIVE_SHAPES]


def _both_models() -> list[ContactModel]:
    return ["point", "soft"]


Norm = Literal["l1", "linf"]


def _both_norms() -> list[Norm]:
    return ["l1", "linf"]


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid")


class RandomDataset(_Strict):
    """Random contacts on primitives and meshes.

    Attributes
    ----------
    n : number of cases.
    shapes : object shapes to sample from (analytic primitives and trimesh meshes).
    m : contact counts to draw from.
    mu : friction coefficients to draw from (the same mu on every contact of a case).
    models : contact models to draw from.
    torsional_friction : mu_t [m] of soft fingers.
    size : object size [m] (sphere radius, half the box edge, ...).
    """

    kind: Literal["random"]
    n: int = Field(default=100, ge=1)
    shapes: list[Shape] = Field(default_factory=_all_shapes, min_length=1)
    m: list[Annotated[int, Field(ge=1, le=64)]] = Field(
        default_factory=lambda: [2, 3, 4, 5, 6, 7, 8], min_length=1
    )
    mu: list[Annotated[float, Field(ge=0.0)]] = Field(
        default_factory=lambda: [0.2, 0.5, 1.0], min_length=1
    )
    models: list[ContactModel] = Field(default_factory=_both_models, min_length=1)
    torsional_friction: float = Field(default=0.005, gt=0.0)
    size: float = Field(default=0.05, gt=0.0)


class BoundaryDataset(_Strict):
    """Cases just either side of the force-closure boundary in mu.

    For a random grasp (drawn as in :class:`RandomDataset`), mu is bisected to where the exact
    (``socp``) margin crosses zero, mu*; the cases are the grasp at ``mu* (1 - delta)`` (not force
    closure) and ``mu* (1 + delta)`` (force closure), for each delta. A grasp whose cases are not
    at least ``min_margin`` from zero in s* is redrawn (its boundary is flat, not sharp).
    """

    kind: Literal["boundary"]
    n: int = Field(default=20, ge=1, description="number of grasps (each gives 2 cases per delta)")
    deltas: list[Annotated[float, Field(gt=0.0, lt=1.0)]] = Field(
        default_factory=lambda: [0.05], min_length=1
    )
    shapes: list[Shape] = Field(default_factory=_primitive_shapes, min_length=1)
    m: list[Annotated[int, Field(ge=2, le=64)]] = Field(
        default_factory=lambda: [3, 4, 5, 6], min_length=1
    )
    models: list[ContactModel] = Field(default_factory=_both_models, min_length=1)
    mu_max: float = Field(default=2.0, gt=0.0, description="upper end of the bisection bracket")
    min_margin: float = Field(
        default=1e-4, ge=0.0, description="|s*| each side must clear (else the grasp is redrawn)"
    )
    torsional_friction: float = Field(default=0.005, gt=0.0)
    size: float = Field(default=0.05, gt=0.0)


class FileDataset(_Strict):
    """Grasps read from a JSON file (a list of objects with ``id``, ``positions``, ...).

    A relative ``path`` is read relative to the experiment file's folder.
    """

    kind: Literal["file"]
    path: str


class PlannerDataset(_Strict):
    """Grasps made by the planner (``graspbench.planner.dataset.planner_cases``)."""

    kind: Literal["planner"]
    params: dict[str, Any] = Field(default_factory=dict)


class MixtureDataset(_Strict):
    """Several datasets together; case ids are prefixed with the part's ``name``."""

    kind: Literal["mixture"]
    parts: list[
        Annotated[
            RandomDataset | BoundaryDataset | FileDataset | PlannerDataset,
            Field(discriminator="kind"),
        ]
    ] = Field(min_length=1)


DatasetConfig = Annotated[
    RandomDataset | BoundaryDataset | FileDataset | PlannerDataset | MixtureDataset,
    Field(discriminator="kind"),
]


class GroundTruthConfig(_Strict):
    """Exact labels of every case.

    Attributes
    ----------
    options : options of the ``socp`` ground truth.
    exact_epsilon : also record exact-cone epsilon from ``borst``: ``"auto"`` when it is
        installed, ``true`` to require it, ``false`` to skip it.
    epsilon_norms : which epsilons (``l1``: ``exact_eps_l1``, ``linf``: ``exact_eps_linf``).
    """

    options: dict[str, Any] = Field(default_factory=dict)
    exact_epsilon: bool | Literal["auto"] = "auto"
    epsilon_norms: list[Norm] = Field(default_factory=_both_norms)


class TimingConfig(_Strict):
    """How checks are timed (sequentially, warm, perf_counter_ns around ``evaluate``).

    Attributes
    ----------
    repeats : timed calls per case after one untimed warm call; the median is kept.
    budget : [s] when the warm call alone takes longer, its time is kept and not repeated.
    warm : ``false`` drops the untimed warm call: the first timed call gives the row its answer,
        so ``repeats: 1`` is one call per row (for sweeps whose point is the rates, not the
        times: their times are then first calls on each case).
    time_limit : [s] a call running longer is interrupted (status ``timeout``; an epsilon label
        is left empty); also the time charged to a failure in the shifted geometric mean.
    shift : [s] shift of the shifted geometric mean.
    """

    repeats: int = Field(default=3, ge=1)
    budget: float = Field(default=0.25, gt=0.0)
    warm: bool = True
    time_limit: float = Field(default=10.0, gt=0.0)
    shift: float = Field(default=1e-5, gt=0.0)


class ExecutorConfig(_Strict):
    """Where ground-truth labelling runs (timing always runs sequentially here).

    Attributes
    ----------
    kind : ``local`` (this process), ``processes`` (a process pool) or ``dask``.
    workers : worker count of ``processes`` and of the dask LocalCluster.
    address : a dask scheduler address (``tcp://host:8786``); default a LocalCluster.
    chunk : cases per task.
    """

    kind: Literal["local", "processes", "dask"] = "local"
    workers: int = Field(default=2, ge=1)
    address: str | None = None
    chunk: int = Field(default=25, ge=1)


class OutputConfig(_Strict):
    """Where results go (relative paths are relative to the working directory).

    Attributes
    ----------
    dir : results folder: results.csv, results.parquet, report.md, config.yaml, figures/
        (default ``runs/<name>``, a folder git ignores; ``--output`` overrides both).
    checkpoint_seconds : [s] the table is rewritten at least this often during a run.
    checkpoint_rows : ... or after this many new rows.
    parquet : also write results.parquet.
    figures : draw the figures at the end of the run: ``true`` (every ``paper_figs/fig_*.py``),
        ``false``, or a list of figure names (``accuracy_vs_time`` draws
        ``paper_figs/fig_accuracy_vs_time.py``).
    """

    dir: str | None = None
    checkpoint_seconds: float = Field(default=5.0, gt=0.0)
    checkpoint_rows: int = Field(default=200, ge=1)
    parquet: bool = True
    figures: bool | list[str] = True

    @field_validator("figures")
    @classmethod
    def _figure_names(cls, value: bool | list[str]) -> bool | list[str]:
        if isinstance(value, bool):
            return value
        from graspbench.harness.report import figure_names

        known = figure_names()
        unknown = [name for name in value if name not in known]
        if unknown and known:  # (without the figure scripts the run says so when it draws)
            raise ValueError(
                f"unknown figure {unknown[0]!r} (figures: {', '.join(known)}, or true / false)"
            )
        return list(dict.fromkeys(value))


class ExperimentConfig(_Strict):
    """A whole experiment file."""

    name: str = Field(min_length=1)
    seed: int = 0
    dataset: DatasetConfig
    methods: Literal["all"] | list[dict[str, Any]] = "all"
    ground_truth: GroundTruthConfig = Field(default_factory=GroundTruthConfig)
    timing: TimingConfig = Field(default_factory=TimingConfig)
    executor: ExecutorConfig = Field(default_factory=ExecutorConfig)
    output: OutputConfig = Field(default_factory=OutputConfig)

    @field_validator("output", mode="before")
    @classmethod
    def _output_string(cls, value: Any) -> Any:
        if value is None:
            return {}
        return {"dir": value} if isinstance(value, str) else value

    @field_validator("methods", mode="before")
    @classmethod
    def _methods_none(cls, value: Any) -> Any:
        return "all" if value is None else value


# ----------------------------------------------------------------------------- method runs
@dataclass(frozen=True)
class MethodRun:
    """One method with one setting of its options.

    Attributes
    ----------
    method : registered name.
    options : resolved options (defaults filled in).
    settings : canonical JSON of ``options`` (the ``settings`` column of the results).
    max_contacts : cases with more contacts are recorded as ``skipped`` (None: no cap).
    """

    method: str
    options: dict[str, Any]
    settings: str
    max_contacts: int | None = None


def canonical_settings(options: Mapping[str, Any]) -> str:
    """Canonical JSON (sorted keys, no spaces) of a method's options."""
    return json.dumps(dict(options), sort_keys=True, separators=(",", ":"), default=str)


def expand_methods(config: ExperimentConfig, source: str = "<config>") -> list[MethodRun]:
    """Every (method, settings) of the config, options resolved against the installed checks.

    Raises
    ------
    ConfigError
        For an unknown method (unless the entry says ``optional: true``), an unknown option or
        a bad option value; the message names the entry's key path.
    """
    from graspbench.methods import available_methods, resolve_options

    installed = available_methods()
    entries: list[dict[str, Any]]
    if config.methods == "all":
        entries = [{"name": name} for name in installed]
    else:
        entries = []
        named = {e.get("name") for e in config.methods if isinstance(e, dict)}
        for entry in config.methods:
            if isinstance(entry, dict) and entry.get("name") == "all":
                if set(entry) - {"name"}:
                    raise ConfigError(
                        f"{source}: methods: the entry {{name: all}} takes no options"
                        f" (got {sorted(set(entry) - {'name'})})"
                    )
                entries += [{"name": n} for n in installed if n not in named]
            else:
                entries.append(entry)
    runs: list[MethodRun] = []
    seen: set[tuple[str, str]] = set()
    for index, entry in enumerate(entries):
        where = f"methods[{index}]"
        if not isinstance(entry, dict) or "name" not in entry:
            raise ConfigError(
                f"{source}: {where}: {entry!r} must be a mapping with a 'name' key"
                " (for example {name: socp})"
            )
        name = entry["name"]
        if name not in installed:
            if entry.get("optional", False):
                continue
            raise ConfigError(
                f"{source}: {where}.name: {name!r} is not an installed method; accepted values:"
                f" {installed} (add 'optional: true' to skip it when missing)"
            )
        max_contacts = entry.get("max_contacts")
        if max_contacts is not None and (
            isinstance(max_contacts, bool) or not isinstance(max_contacts, int) or max_contacts < 1
        ):
            raise ConfigError(
                f"{source}: {where}.max_contacts: {max_contacts!r} must be a positive integer"
            )
        options = {k: v for k, v in entry.items() if k not in RESERVED_METHOD_KEYS}
        swept = {k: v for k, v in options.items() if isinstance(v, list)}
        fixed = {k: v for k, v in options.items() if not isinstance(v, list)}
        for key, values in swept.items():
            if not values:
                raise ConfigError(f"{source}: {where}.{key}: an empty list sweeps nothing")
        keys = list(swept)
        for combo in itertools.product(*(swept[k] for k in keys)):
            chosen = {**fixed, **dict(zip(keys, combo, strict=True))}
            try:
                resolved = resolve_options(name, chosen)
            except GraspbenchError as error:
                raise ConfigError(f"{source}: {where} ({name}): {error}") from None
            run = MethodRun(name, resolved, canonical_settings(resolved), max_contacts)
            if (name, run.settings) not in seen:
                seen.add((name, run.settings))
                runs.append(run)
    if not runs:
        raise ConfigError(f"{source}: methods: no installed method to run; installed: {installed}")
    return runs


# ----------------------------------------------------------------------------- loading
class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader, reading ``1e-6`` as a float (YAML 1.2) rather than a string."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(
        r"""^(?:[-+]?(?:[0-9][0-9_]*)\.[0-9_]*(?:[eE][-+]?[0-9]+)?
        |[-+]?(?:[0-9][0-9_]*)(?:[eE][-+]?[0-9]+)
        |\.[0-9_]+(?:[eE][-+]?[0-9]+)?
        |[-+]?\.(?:inf|Inf|INF)
        |\.(?:nan|NaN|NAN))$""",
        re.X,
    ),
    list("-+0123456789."),
)


def read_yaml(text: str) -> Any:
    """Parse YAML text (safe; ``1e-6`` is a float)."""
    return yaml.load(text, Loader=_Loader)  # a SafeLoader subclass: safe


def _format_loc(loc: Sequence[Any]) -> str:
    out = ""
    for part in loc:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += f".{part}" if out else str(part)
    return out


def _model_at(parent: Sequence[Any], data: Any) -> type[BaseModel] | None:
    """The pydantic model of the mapping at key path ``parent`` (for its accepted keys)."""
    dataset_models: dict[str, type[BaseModel]] = {
        "random": RandomDataset,
        "boundary": BoundaryDataset,
        "file": FileDataset,
        "planner": PlannerDataset,
        "mixture": MixtureDataset,
    }
    sections: dict[str, type[BaseModel]] = {
        "ground_truth": GroundTruthConfig,
        "timing": TimingConfig,
        "executor": ExecutorConfig,
        "output": OutputConfig,
    }
    if not parent:
        return ExperimentConfig
    node = data
    for part in parent:
        try:
            node = node[part]
        except (KeyError, IndexError, TypeError):
            return None
    if isinstance(node, dict) and node.get("kind") in dataset_models:
        return dataset_models[node["kind"]]
    if len(parent) == 1 and isinstance(parent[0], str):
        return sections.get(parent[0])
    return None


_DATASET_TAGS = ("random", "boundary", "file", "planner", "mixture")


def _explain(error: ValidationError, data: Any, source: str) -> str:
    lines = []
    for item in error.errors():
        loc = [p for p in item["loc"] if p not in _DATASET_TAGS]
        path = _format_loc(loc) or "(top level)"
        value = item.get("input")
        msg = item["msg"]
        if item["type"] == "extra_forbidden":
            model = _model_at(loc[:-1], data)
            accepted = list(model.model_fields) if model is not None else []
            lines.append(f"{path}: unknown key (value {value!r}); accepted keys: {accepted}")
        elif item["type"] == "missing":
            lines.append(f"{path}: required key is missing")
        elif item["type"] == "union_tag_invalid":
            lines.append(
                f"{path}.kind: {item.get('ctx', {}).get('tag')!r} is not a dataset kind;"
                " accepted values: ['random', 'boundary', 'file', 'planner', 'mixture']"
            )
        elif item["type"] == "union_tag_not_found":
            lines.append(
                f"{path}: needs a 'kind'; accepted values:"
                " ['random', 'boundary', 'file', 'planner', 'mixture']"
            )
        else:
            lines.append(f"{path}: {value!r} is invalid: {msg}")
    head = f"{source}: invalid experiment config"
    return (
        head
        + ("" if len(lines) > 1 else ": " + lines[0])
        + ("".join(f"\n  - {line}" for line in lines) if len(lines) > 1 else "")
    )


def parse_override(text: str) -> tuple[list[str | int], Any]:
    """Split ``key.path=value`` into its path and its YAML-parsed value."""
    if "=" not in text:
        raise ConfigError(f"--set {text!r}: expected key.path=value (for example timing.repeats=5)")
    key, raw = text.split("=", 1)
    key = key.strip()
    if not key:
        raise ConfigError(f"--set {text!r}: the key is empty")
    try:
        value = read_yaml(raw) if raw.strip() else ""
    except yaml.YAMLError as error:
        raise ConfigError(f"--set {text!r}: the value is not valid YAML ({error})") from None
    path: list[str | int] = [int(p) if p.lstrip("-").isdigit() else p for p in key.split(".")]
    return path, value


def apply_override(data: dict[str, Any], text: str) -> None:
    """Apply one ``--set key.path=value`` to the raw config mapping, in place."""
    path, value = parse_override(text)
    node: Any = data
    for depth, part in enumerate(path[:-1]):
        where = ".".join(str(p) for p in path[: depth + 1])
        if isinstance(node, dict):
            nxt = node.get(part)
            if not isinstance(nxt, dict | list):
                nxt = {}
                node[part] = nxt
            node = nxt
        elif isinstance(node, list) and isinstance(part, int) and -len(node) <= part < len(node):
            node = node[part]
        else:
            raise ConfigError(f"--set {text!r}: {where} does not index into {node!r}")
    last = path[-1]
    if isinstance(node, dict):
        node[last] = value
    elif isinstance(node, list) and isinstance(last, int) and -len(node) <= last < len(node):
        node[last] = value
    else:
        raise ConfigError(f"--set {text!r}: cannot set {last!r} inside {node!r}")


def validate_config(data: Any, source: str = "<config>") -> ExperimentConfig:
    """Validate a raw mapping into an :class:`ExperimentConfig` (ConfigError otherwise)."""
    if not isinstance(data, dict):
        raise ConfigError(
            f"{source}: the file must hold a mapping of keys, got {type(data).__name__}"
        )
    try:
        return ExperimentConfig.model_validate(data)
    except ValidationError as error:
        raise ConfigError(_explain(error, data, source)) from None


def load_config(path: str | Path, overrides: Sequence[str] = ()) -> tuple[ExperimentConfig, Path]:
    """Read, override and validate an experiment file.

    Returns
    -------
    The config and the folder of the file (relative dataset paths are read from there).
    """
    p = Path(path)
    try:
        text = p.read_text()
    except OSError as error:
        raise ConfigError(f"{p}: cannot read the experiment file ({error.strerror})") from None
    try:
        data = read_yaml(text)
    except yaml.YAMLError as error:
        raise ConfigError(f"{p}: not valid YAML ({error})") from None
    if data is None:
        data = {}
    if isinstance(data, dict):
        for text_override in overrides:
            apply_override(data, text_override)
    return validate_config(data, str(p)), p.resolve().parent


def effective_config(config: ExperimentConfig, runs: Sequence[MethodRun]) -> dict[str, Any]:
    """The config as run: defaults filled in and ``methods`` as the explicit expanded list."""
    data = config.model_dump(mode="json")
    entries = []
    for run in runs:
        entry: dict[str, Any] = {"name": run.method, **run.options}
        if run.max_contacts is not None:
            entry["max_contacts"] = run.max_contacts
        entries.append(entry)
    data["methods"] = entries
    return data


__all__ = [
    "MESH_SHAPES",
    "PRIMITIVE_SHAPES",
    "SHAPES",
    "BoundaryDataset",
    "ExecutorConfig",
    "ExperimentConfig",
    "FileDataset",
    "GroundTruthConfig",
    "MethodRun",
    "MixtureDataset",
    "OutputConfig",
    "PlannerDataset",
    "RandomDataset",
    "TimingConfig",
    "apply_override",
    "canonical_settings",
    "effective_config",
    "expand_methods",
    "load_config",
    "parse_override",
    "validate_config",
]
