"""Planning scenarios: a YAML file merged over defaults, with ``--set key=value`` overrides.

Keys (all optional except ``object``; dotted paths are what ``--set`` takes)::

    name: can_breast
    robot: talos_hdh                 # or floating_hdh
    object: {name: can_200ml, mass: 0.15, xy: [0.45, -0.2], yaw: 0.0, max_regions: 3}
    environment: {kind: table, height: 1.05, distance: 0.35}   # kind: table | fridge | none
    method: ellipsoid                # any installed check, reached through graspbench.evaluate
    options: {ellipsoid: {variant: two, threshold: 0.01}}   # method name -> its options
    contact: {friction: 0.5, model: point, torsional_friction: null, fmax: 5.0, torque_scale: 5.0}
    planner: {seed: 0, attempts: 20, ...}                      # see DEFAULTS["planner"]
    expect: {style: fingertip4, fallback: arm}                 # what the seed reports (tests)

Values given with ``--set`` are parsed as YAML (``--set planner.seed=3``, ``--set method=socp``).
"""

from __future__ import annotations

import copy
import math
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import yaml

from graspbench.exceptions import ConfigError
from graspbench.planner.wholebody import LEVELS

DEFAULTS: dict[str, Any] = {
    "name": "scenario",
    "robot": "talos_hdh",
    "object": {
        "name": "can_200ml",
        "mass": None,
        "xy": [0.45, -0.2],
        "yaw": 0.0,
        "max_regions": 3,
        "region": None,
    },  # fmt: skip
    "environment": {
        "kind": "table",
        "height": 0.72,
        "distance": 0.35,
        "size": [0.6, 1.0],
        "shelf_height": 0.5,
        "clearance": 0.30,
        "depth": 0.45,
        "width": 0.5,
    },  # fmt: skip
    "method": "ellipsoid",
    # method -> its options; the authors' plugin: two ellipsoids, delta_f 0.01 (DESIGN.md)
    "options": {"ellipsoid": {"variant": "two", "threshold": 0.01}},
    "contact": {
        "friction": 0.5,
        "model": "point",
        "torsional_friction": None,
        "fmax": 5.0,
        "torque_scale": 5.0,
    },  # fmt: skip
    "planner": {
        "seed": 0,
        "styles": None,  # all styles of the hand
        "fallbacks": ["arm", "waist", "squat"],
        "candidates": 8,  # palm candidates tried per level
        "per_style": 2,  # at most this many of them per style
        "attempts": 12,  # outer loop of Algorithm 1 per candidate
        "arm_samples": 4,  # inner loop: dp_p / dp_s samples until the arm IK solves
        "finger_samples": 2,  # m of Algorithm 1: dp_i samples per finger
        # dp_p: half-widths [m] of its uniform box along the GRC's x (opposition), y (spread)
        # and z (approach)
        "palm_offset": [0.006, 0.02, 0.003],
        "finger_offset": 0.004,  # dp_i: half-width [m]
        "open": 0.35,  # the assigned joint starts this far open [rad] (envelope)
        "finger_ik_tol": 0.01,  # a finger IK that misses by less is used (the closing follows) [m]
        "precontact": 0.015,  # fingertip IK target: this far off the surface [m] (fingertip)
        "step": 0.05,  # closing step [rad] (then bisection)
        "threshold": 0.001,  # contact distance [m]
        "penetration": 0.0,  # deepest a non-contact hand link may enter the object [m]
        "cost_weight": 10.0,  # [rad/m] eq. (3) against the wrist norm
        # check: a grasp the scenario's check passes is accepted; exact: it must also pass socp
        "accept": "check",
        # grasps of fewer contacts are accepted untested (the plugin's gripper shortcut: 3)
        "min_contacts_tested": 0,
        "max_time": 300.0,  # [s] safety limit only: the budget is `attempts`
        # true: a grasp must also hold the object's weight with every normal force <= fmax
        # (algorithm.holds_weight); the seed's rule is force closure alone (false). Grasps of
        # the kinds in styles.WEIGHT_CHECKED_KINDS (pinch4) are always checked
        "hold_weight": False,
        "refine": False,  # maximise the ellipsoid margin of the accepted grasp (refine.py)
        "refine_radius": 0.005,  # [m] trust region of each contact on its tangent plane
        "refine_iterations": 50,  # Ipopt iterations of the refinement
        "refine_halvings": 3,  # a rejected refinement is retried with the radius halved
    },
    "expect": {},
}

_FREE_KEYS = {"options", "expect"}


def method_options(cfg: dict[str, Any], method: str | None = None) -> dict[str, Any]:
    """The options of ``method`` (default the scenario's) from the ``options`` section."""
    name = method or cfg["method"]
    return dict((cfg.get("options") or {}).get(name) or {})


def _merge(base: dict[str, Any], over: Mapping[str, Any], path: str, where: str) -> None:
    for key, value in over.items():
        full = f"{path}{key}"
        if key not in base and path.rstrip(".") not in _FREE_KEYS:
            raise ConfigError(f"{where}: unknown key {full!r}; accepted: {sorted(base)}")
        if isinstance(base.get(key), dict) and path.rstrip(".") not in _FREE_KEYS:
            if not isinstance(value, Mapping):
                raise ConfigError(f"{where}: {full!r} must be a mapping, got {value!r}")
            _merge(base[key], value, full + ".", where)
        else:
            base[key] = value


def parse_set(items: Iterable[str]) -> dict[str, Any]:
    """``["a.b=1", "c=x"]`` -> ``{"a": {"b": 1}, "c": "x"}`` (values parsed as YAML)."""
    out: dict[str, Any] = {}
    for item in items:
        if "=" not in item:
            raise ConfigError(f"--set {item!r}: expected key=value")
        key, raw = item.split("=", 1)
        try:
            value = yaml.safe_load(raw)
        except yaml.YAMLError as error:
            raise ConfigError(f"--set {item!r}: value is not YAML ({error})") from None
        node = out
        parts = key.strip().split(".")
        for p in parts[:-1]:
            node = node.setdefault(p, {})
        node[parts[-1]] = value
    return out


def load_scenario(
    source: str | Path | Mapping[str, Any], overrides: Iterable[str] | Mapping[str, Any] = ()
) -> dict[str, Any]:
    """A scenario: defaults, then the file (or mapping), then the overrides.

    Raises
    ------
    ConfigError
        For a missing file, bad YAML, an unknown key (named with its path) or a bad value.
    """
    cfg = copy.deepcopy(DEFAULTS)
    if isinstance(source, Mapping):
        doc, where = dict(source), "scenario"
    else:
        path = Path(source)
        where = str(path)
        if not path.is_file():
            raise ConfigError(f"scenario file {where} does not exist")
        try:
            doc = yaml.safe_load(path.read_text()) or {}
        except yaml.YAMLError as error:
            raise ConfigError(f"{where}: not valid YAML ({error})") from None
        if not isinstance(doc, dict):
            raise ConfigError(f"{where}: expected a mapping at the top level")
        doc.setdefault("name", path.stem)
    _merge(cfg, doc, "", where)
    extra = overrides if isinstance(overrides, Mapping) else parse_set(overrides)
    _merge(cfg, extra, "", f"{where} (--set)")
    _validate(cfg, where)
    return cfg


def _is_number(value: Any) -> bool:  # finite: NaN and inf are refused with the key named
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)


def _is_int(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


# key path -> (test, what the value must be); None values are allowed where the default is None
_NUMBER_RULES: dict[str, tuple[Any, str]] = {
    "object.mass": (lambda v: v is None or (_is_number(v) and v > 0), "a mass > 0 [kg] or null"),
    "object.yaw": (_is_number, "a number [rad]"),
    "object.max_regions": (lambda v: _is_int(v) and v >= 1, "an integer >= 1"),
    "object.region": (lambda v: v is None or (_is_int(v) and v >= 0), "an integer >= 0 or null"),
    "contact.friction": (lambda v: _is_number(v) and v >= 0, "a number >= 0"),
    "contact.torsional_friction": (
        lambda v: v is None or (_is_number(v) and v >= 0),
        "a number >= 0 [m] or null",
    ),
    "contact.fmax": (lambda v: _is_number(v) and v > 0, "a number > 0 [N]"),
    "contact.torque_scale": (lambda v: _is_number(v) and v > 0, "a number > 0 [1/m]"),
    "planner.seed": (lambda v: _is_int(v) and v >= 0, "an integer >= 0"),
    "planner.refine_iterations": (lambda v: _is_int(v) and v >= 1, "an integer >= 1"),
    "planner.refine_halvings": (lambda v: _is_int(v) and v >= 0, "an integer >= 0"),
    "planner.accept": (lambda v: v in ("check", "exact"), "check or exact"),
    "planner.min_contacts_tested": (lambda v: _is_int(v) and v >= 0, "an integer >= 0"),
    "planner.refine": (lambda v: isinstance(v, bool), "true or false"),
    "planner.hold_weight": (lambda v: isinstance(v, bool), "true or false"),
}
for _key in ("candidates", "per_style", "attempts", "arm_samples", "finger_samples"):
    _NUMBER_RULES[f"planner.{_key}"] = (lambda v: _is_int(v) and v >= 1, "an integer >= 1")
for _key in ("step", "threshold", "max_time"):
    _NUMBER_RULES[f"planner.{_key}"] = (lambda v: _is_number(v) and v > 0, "> 0")
for _key in ("height", "distance", "shelf_height", "clearance", "depth", "width"):
    _NUMBER_RULES[f"environment.{_key}"] = (lambda v: _is_number(v) and v > 0, "a number > 0 [m]")
for _key in ("finger_offset", "open", "finger_ik_tol", "precontact", "penetration",
             "cost_weight", "refine_radius"):  # fmt: skip
    _NUMBER_RULES[f"planner.{_key}"] = (lambda v: _is_number(v) and v >= 0, "a number >= 0")

_VECTOR_RULES = {  # key path -> (length, lower bound or None)
    "object.xy": (2, None),
    "environment.size": (2, 0.0),
    "planner.palm_offset": (3, 0.0),
}


def _validate(cfg: dict[str, Any], where: str) -> None:
    for key, (test, what) in _NUMBER_RULES.items():
        section, name = key.split(".")
        value = cfg[section][name]
        if not test(value):
            raise ConfigError(f"{where}: {key} must be {what}, got {value!r}")
    for key, (length, low) in _VECTOR_RULES.items():
        section, name = key.split(".")
        value = cfg[section][name]
        ok = isinstance(value, list | tuple) and len(value) == length
        ok = ok and all(_is_number(v) and (low is None or v >= low) for v in value)
        if not ok:
            bound = "" if low is None else f" >= {low:g}"
            raise ConfigError(f"{where}: {key} must be {length} numbers{bound}, got {value!r}")
    fallbacks = cfg["planner"]["fallbacks"]
    if (
        not isinstance(fallbacks, list | tuple)
        or not fallbacks
        or any(f not in LEVELS for f in fallbacks)
    ):
        raise ConfigError(
            f"{where}: planner.fallbacks must be a non-empty list of {list(LEVELS)},"
            f" got {fallbacks!r}"
        )
    styles = cfg["planner"]["styles"]
    if styles is not None and (
        not isinstance(styles, list | tuple) or not all(isinstance(x, str) for x in styles)
    ):
        raise ConfigError(f"{where}: planner.styles must be a list of style names or null")
    if not isinstance(cfg["robot"], str):
        raise ConfigError(f"{where}: robot must be a name, got {cfg['robot']!r}")
    if not isinstance(cfg["object"]["name"], str):
        raise ConfigError(f"{where}: object.name must be a name or a mesh path")
    env = cfg["environment"]["kind"]
    if env not in ("table", "fridge", "none"):
        raise ConfigError(f"{where}: environment.kind {env!r} not in ['table', 'fridge', 'none']")
    if cfg["contact"]["model"] not in ("point", "soft"):
        raise ConfigError(f"{where}: contact.model {cfg['contact']['model']!r} not point|soft")
    if not isinstance(cfg["method"], str):
        raise ConfigError(f"{where}: method must be a check name, got {cfg['method']!r}")
