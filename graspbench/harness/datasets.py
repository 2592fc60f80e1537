"""Datasets of contact sets, each case seeded, reproducible and named by an id.

Kinds (see :mod:`graspbench.harness.config`):

- ``random``: m contacts drawn uniformly over the surface of an analytic primitive (sphere, box,
  cylinder, capsule: exact normals) or a trimesh mesh (torus, annulus, a coarse icosphere, a
  cone: face normals), with a mu and a contact model drawn from the config's lists.
- ``boundary``: for a random grasp, bisect mu to where the exact ``socp`` margin crosses zero
  (mu*), then the cases at ``mu* (1 - delta)`` and ``mu* (1 + delta)``.
- ``file``: a JSON list of grasps (``id``, ``positions``, ``normals``, ``friction`` and
  optionally ``model``, ``torsional_friction``, ``center``, ``torque_scale``).
- ``planner``: grasps made by ``graspbench.planner.dataset.planner_cases``.
- ``mixture``: several of the above; ids are prefixed ``p<part>-``.

Case ``i`` of part ``j`` is drawn from ``numpy.random.default_rng([seed, j, i])``, so it does not
change when ``n`` grows. Normals point into the object; the object's centroid is the origin.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from functools import cached_property, lru_cache
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from graspbench.contacts import ContactSet
from graspbench.exceptions import ConfigError, ContactSetError, GraspbenchError
from graspbench.harness.config import (
    MESH_SHAPES,
    BoundaryDataset,
    FileDataset,
    MixtureDataset,
    PlannerDataset,
    RandomDataset,
)

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class Case:
    """One grasp of a dataset.

    Attributes
    ----------
    id : unique case id (the ``case`` column).
    contacts : the contact set.
    descriptors : ``source``, ``shape`` and any other plain values describing the case.
    """

    id: str
    contacts: ContactSet
    descriptors: dict[str, Any] = field(default_factory=dict)

    @cached_property  # computed once per case (a resumed run and every row ask for it)
    def fingerprint(self) -> str:
        """SHA-1 of the contact set's canonical JSON (a resumed run drops rows of changed cases)."""
        text = json.dumps(self.contacts.describe(), sort_keys=True, separators=(",", ":"))
        return hashlib.sha1(text.encode()).hexdigest()[:16]


# ----------------------------------------------------------------------------- surfaces
def _unit(rng: np.random.Generator, n: int) -> FloatArray:
    u = rng.normal(size=(n, 3))
    return u / np.linalg.norm(u, axis=1, keepdims=True)


def _sphere(rng: np.random.Generator, n: int, r: float) -> tuple[FloatArray, FloatArray]:
    u = _unit(rng, n)
    return r * u, u


def _box(rng: np.random.Generator, n: int, size: float) -> tuple[FloatArray, FloatArray]:
    half = size * np.array([1.0, 0.7, 0.5])
    areas = np.array([half[1] * half[2], half[0] * half[2], half[0] * half[1]])
    axis = rng.choice(3, size=n, p=areas / areas.sum())
    sign = rng.choice([-1.0, 1.0], size=n)
    p = rng.uniform(-1.0, 1.0, size=(n, 3)) * half
    p[np.arange(n), axis] = sign * half[axis]
    out = np.zeros((n, 3))
    out[np.arange(n), axis] = sign
    return p, out


def _cylinder(
    rng: np.random.Generator, n: int, r: float, h: float, caps: str
) -> tuple[FloatArray, FloatArray]:
    """A side of radius r and half-height h, closed by flat caps or hemispheres."""
    side = 2 * np.pi * r * 2 * h
    ends = 2 * np.pi * r**2 if caps == "flat" else 4 * np.pi * r**2
    on_side = rng.uniform(size=n) < side / (side + ends)
    p = np.zeros((n, 3))
    out = np.zeros((n, 3))
    th = rng.uniform(0, 2 * np.pi, size=n)
    ring = np.c_[np.cos(th), np.sin(th), np.zeros(n)]
    p[on_side] = r * ring[on_side] + np.c_[0 * th, 0 * th, rng.uniform(-h, h, size=n)][on_side]
    out[on_side] = ring[on_side]
    end = ~on_side
    k = int(end.sum())
    if caps == "flat":
        rad = r * np.sqrt(rng.uniform(size=k))
        sign = rng.choice([-1.0, 1.0], size=k)
        p[end] = np.c_[rad * np.cos(th[end]), rad * np.sin(th[end]), sign * h]
        out[end] = np.c_[np.zeros(k), np.zeros(k), sign]
    else:
        u = _unit(rng, k)
        p[end] = r * u + np.c_[np.zeros(k), np.zeros(k), np.sign(u[:, 2]) * h]
        out[end] = u
    return p, out


@lru_cache(maxsize=16)
def _mesh(shape: str, size: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Triangles (f, 3, 3), outward face normals (f, 3) and face areas (f,) of a mesh."""
    import trimesh

    if shape == "torus":
        mesh = trimesh.creation.torus(major_radius=size, minor_radius=0.35 * size)
    elif shape == "annulus":
        mesh = trimesh.creation.annulus(r_min=0.5 * size, r_max=size, height=0.8 * size)
    elif shape == "icosphere":
        mesh = trimesh.creation.icosphere(subdivisions=1, radius=size)
    elif shape == "cone":
        mesh = trimesh.creation.cone(radius=0.8 * size, height=2 * size)
    else:  # pragma: no cover - the config only lets mesh names through
        raise ConfigError(f"shape {shape!r} is not a mesh; accepted: {list(MESH_SHAPES)}")
    mesh.apply_translation(-mesh.center_mass)
    tri = np.asarray(mesh.triangles, dtype=float)
    return tri, np.asarray(mesh.face_normals, dtype=float), np.asarray(mesh.area_faces, dtype=float)


def _mesh_surface(
    rng: np.random.Generator, n: int, shape: str, size: float
) -> tuple[FloatArray, FloatArray]:
    tri, normals, areas = _mesh(shape, size)
    face = rng.choice(len(areas), size=n, p=areas / areas.sum())
    a, b = rng.uniform(size=(2, n))
    flip = a + b > 1
    a[flip], b[flip] = 1 - a[flip], 1 - b[flip]
    t = tri[face]
    p = t[:, 0] + a[:, None] * (t[:, 1] - t[:, 0]) + b[:, None] * (t[:, 2] - t[:, 0])
    return p, normals[face]


def sample_surface(
    shape: str, n: int, size: float, rng: np.random.Generator
) -> tuple[FloatArray, FloatArray]:
    """``n`` points uniform over a shape's surface and the INWARD normals there.

    Parameters
    ----------
    shape : a name from :data:`graspbench.harness.config.SHAPES`.
    n : number of points.
    size : object size [m] (sphere radius, box half-length, ...).
    rng : the random generator.

    Returns
    -------
    positions : (n, 3) [m], centroid at the origin.
    normals : (n, 3) unit inward normals.
    """
    if shape == "sphere":
        p, out = _sphere(rng, n, size)
    elif shape == "box":
        p, out = _box(rng, n, size)
    elif shape == "cylinder":
        p, out = _cylinder(rng, n, 0.6 * size, size, "flat")
    elif shape == "capsule":
        p, out = _cylinder(rng, n, 0.5 * size, 0.6 * size, "round")
    else:
        p, out = _mesh_surface(rng, n, shape, size)
    return p, -out


def _source(shape: str) -> str:
    return "mesh" if shape in MESH_SHAPES else "primitive"


def _pick(rng: np.random.Generator, values: list[Any]) -> Any:
    return values[int(rng.integers(len(values)))]


def _random_grasp(
    rng: np.random.Generator,
    shapes: list[str],
    ms: list[int],
    models: list[str],
    mu: float,
    mu_t: float,
    size: float,
) -> tuple[ContactSet, str]:
    shape = str(_pick(rng, shapes))
    m = int(_pick(rng, ms))
    model = str(_pick(rng, models))
    p, n = sample_surface(shape, m, size, rng)
    cs = ContactSet(
        p, n, friction=mu, model=model, torsional_friction=mu_t if model == "soft" else None
    )
    return cs, shape


def describe_case(cs: ContactSet) -> dict[str, Any]:
    """The descriptor columns every case has: m, mu, model, torque_scale."""
    return {
        "m": cs.m,
        "mu": float(np.mean(cs.friction)),
        "model": cs.model,
        "torque_scale": cs.torque_scale,
    }


def random_cases(cfg: RandomDataset, seed: int, part: int = 0) -> list[Case]:
    """Cases of a ``random`` dataset (see the module docstring)."""
    cases = []
    for i in range(cfg.n):
        rng = np.random.default_rng([seed, part, i])
        mu = float(_pick(rng, cfg.mu))
        cs, shape = _random_grasp(
            rng, list(cfg.shapes), cfg.m, list(cfg.models), mu, cfg.torsional_friction, cfg.size
        )
        cases.append(Case(f"random-{i:05d}", cs, {"source": _source(shape), "shape": shape}))
    return cases


def _socp_margin(cs: ContactSet) -> float:
    from graspbench.methods import evaluate

    return float(evaluate(cs, "socp").margin)


def critical_friction(cs: ContactSet, mu_max: float, iterations: int = 40) -> float | None:
    """The mu* where the exact margin of ``cs`` (same mu on every contact) crosses zero.

    Returns None when the grasp is force closure already at mu = 0 or not even at ``mu_max``.
    The margin is nondecreasing in mu (larger cones only enlarge the feasible set).
    """
    if _socp_margin(cs.replace(friction=mu_max)) <= 0 or _socp_margin(cs.replace(friction=0.0)) > 0:
        return None
    lo, hi = 0.0, mu_max
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if _socp_margin(cs.replace(friction=mid)) > 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def _clear_sides(cs: ContactSet, mu_star: float, deltas: list[float], min_margin: float) -> bool:
    """True when every case is clearly on its side: s* >= min_margin above, <= -min_margin below.

    Grasps whose s* stays at 0 over a range of mu (a contact that can carry no force, ...) have
    no sharp boundary; their "above" cases would be force closure only by solver noise.
    """
    for delta in deltas:
        above = _socp_margin(cs.replace(friction=mu_star * (1 + delta)))
        below = _socp_margin(cs.replace(friction=mu_star * (1 - delta)))
        if above < min_margin or below > -min_margin:
            return False
    return True


def boundary_cases(
    cfg: BoundaryDataset, seed: int, part: int = 0, attempts: int = 200
) -> list[Case]:
    """Cases of a ``boundary`` dataset: pairs just below and above mu* (see the module docstring).

    Raises
    ------
    ConfigError
        When no grasp with a crossing in (0, mu_max) is found in ``attempts`` draws.
    """
    cases = []
    for i in range(cfg.n):
        rng = np.random.default_rng([seed, part, i])
        for _ in range(attempts):
            cs, shape = _random_grasp(
                rng, list(cfg.shapes), cfg.m, list(cfg.models), cfg.mu_max,
                cfg.torsional_friction, cfg.size,
            )  # fmt: skip
            mu_star = critical_friction(cs, cfg.mu_max)
            if mu_star is not None and _clear_sides(cs, mu_star, cfg.deltas, cfg.min_margin):
                break
        else:
            raise ConfigError(
                f"dataset (boundary): no grasp among {attempts} draws has a clear force-closure"
                f" boundary in mu in (0, {cfg.mu_max}); raise mu_max, lower min_margin or"
                " change shapes/m"
            )
        for delta in cfg.deltas:
            for side, factor in (("below", 1 - delta), ("above", 1 + delta)):
                case = cs.replace(friction=mu_star * factor)
                descriptors = {
                    "source": "boundary",
                    "shape": shape,
                    "side": side,
                    "delta": delta,
                    "mu_star": mu_star,
                }
                cases.append(Case(f"boundary-{i:05d}-{delta:g}-{side}", case, descriptors))
    return cases


_FILE_KEYS = ("id", "positions", "normals", "friction", "model", "torsional_friction", "center",
              "torque_scale", "fmax", "tangents")  # fmt: skip


def file_cases(cfg: FileDataset, base_dir: Path) -> list[Case]:
    """Cases read from a JSON file (relative paths from ``base_dir``).

    Raises
    ------
    ConfigError
        Naming the file and the grasp index for an unreadable file, a missing or unknown key,
        a duplicate id or a bad contact set.
    """
    path = Path(cfg.path)
    if not path.is_absolute():
        path = base_dir / path
    try:
        data = json.loads(path.read_text())
    except OSError as error:
        raise ConfigError(f"dataset.path: cannot read {path} ({error.strerror})") from None
    except json.JSONDecodeError as error:
        raise ConfigError(f"{path}: not valid JSON ({error})") from None
    if not isinstance(data, list):
        raise ConfigError(f"{path}: expected a JSON list of grasps, got {type(data).__name__}")
    if not data:
        raise ConfigError(
            f"{path}: dataset.path: the file holds an empty list; a file dataset needs at least"
            " one grasp ({id, positions, normals, friction})"
        )
    cases = []
    seen: set[str] = set()
    for index, item in enumerate(data):
        where = f"{path}: [{index}]"
        if not isinstance(item, dict):
            raise ConfigError(f"{where}: expected an object, got {type(item).__name__}")
        missing = [k for k in ("id", "positions", "normals", "friction") if k not in item]
        if missing:
            raise ConfigError(f"{where}: missing key(s) {missing}")
        unknown = sorted(set(item) - set(_FILE_KEYS))
        if unknown:
            raise ConfigError(
                f"{where}: unknown key(s) {unknown}; accepted keys: {list(_FILE_KEYS)}"
            )
        case_id = str(item["id"])
        if case_id in seen:
            raise ConfigError(f"{where}.id: {case_id!r} is used twice; ids must be unique")
        seen.add(case_id)
        try:
            cs = ContactSet(**{k: v for k, v in item.items() if k != "id"})
        except ContactSetError as error:
            raise ConfigError(f"{where} (id {case_id!r}): {error}") from None
        cases.append(Case(case_id, cs, {"source": "file", "shape": ""}))
    return cases


def planner_dataset(cfg: PlannerDataset, seed: int, base_dir: Path | None = None) -> list[Case]:
    """Cases made by the planner (``graspbench.planner.dataset.planner_cases``).

    Relative scenario paths are looked up in ``base_dir`` (the experiment file's folder), then
    in the working directory.
    """
    try:
        from graspbench.planner.dataset import planner_cases
    except ImportError as error:
        raise ConfigError(
            "dataset.kind: 'planner': the planner dataset is not available in this installation"
            f" (graspbench.planner.dataset.planner_cases cannot be imported: {error})"
        ) from None
    cases = []
    try:
        made = planner_cases(dict(cfg.params), seed, base_dir)
    except GraspbenchError as error:
        raise ConfigError(f"dataset.params: the planner refused them: {error}") from None
    for case_id, cs, descriptors in made:
        info = {"source": "planner", "shape": "", **dict(descriptors)}
        cases.append(Case(str(case_id), cs, info))
    return cases


def build_dataset(cfg: Any, seed: int, base_dir: Path, part: int = 0) -> list[Case]:
    """Every case of a dataset config, sorted by id.

    Parameters
    ----------
    cfg : a dataset model of :mod:`graspbench.harness.config`.
    seed : the experiment seed.
    base_dir : folder of the experiment file (relative file paths are read from there).
    part : index of the part in a mixture (keeps the parts' random streams apart).
    """
    if isinstance(cfg, MixtureDataset):
        cases = []
        for j, sub in enumerate(cfg.parts):
            for case in build_dataset(sub, seed, base_dir, part=j):
                cases.append(Case(f"p{j}-{case.id}", case.contacts, case.descriptors))
    elif isinstance(cfg, RandomDataset):
        cases = random_cases(cfg, seed, part)
    elif isinstance(cfg, BoundaryDataset):
        cases = boundary_cases(cfg, seed, part)
    elif isinstance(cfg, FileDataset):
        cases = file_cases(cfg, base_dir)
    elif isinstance(cfg, PlannerDataset):
        cases = planner_dataset(cfg, seed, base_dir)
    else:  # pragma: no cover - the config admits only these kinds
        raise ConfigError(f"dataset: unknown kind {type(cfg).__name__}")
    ids = [c.id for c in cases]
    if len(set(ids)) != len(ids):
        dup = sorted({i for i in ids if ids.count(i) > 1})[:5]
        raise ConfigError(f"dataset: duplicate case ids {dup}")
    return sorted(cases, key=lambda c: c.id)


__all__ = [
    "Case",
    "boundary_cases",
    "build_dataset",
    "critical_friction",
    "describe_case",
    "file_cases",
    "planner_dataset",
    "random_cases",
    "sample_surface",
]
