"""The front door to every force-closure check: registry, ``available_methods``, ``evaluate``.

Each check is one module in this folder (installed as ``graspbench.methods``) that defines a
module-level ``SPEC = MethodSpec(...)``. A module is registered only if it imports; the reason a
module could not be imported is kept in :data:`unavailable`. The rest of graspbench (harness,
planner, CLI) reaches a check only by its name through :func:`evaluate`.
"""

from __future__ import annotations

import importlib
import pkgutil
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from graspbench.contacts import ContactBatch, ContactSet
from graspbench.exceptions import (
    ContactSetError,
    GraspbenchError,
    MethodNotFound,
    OptionError,
    SolverError,
)
from graspbench.methods._batch import ArrayBatch
from graspbench.quality import DECIDED_STATUSES, OPTIMAL, Quality

FAMILIES = ("exact", "polyhedral", "approximate")
_NAN = float("nan")


@dataclass(frozen=True)
class BatchQuality:
    """Answers of one check on a batch of contact sets.

    Attributes
    ----------
    force_closure : (b,) verdicts (False where the status is not a decided one).
    margin : (b,) signed margins (nan where the status is not a decided one).
    status : one status per contact set.
    solve_time : wall time of the whole batch [s].
    extras : per-grasp arrays a batch form reports besides (e.g. ``cascade``'s
        ``decided_by``), each of length b.
    """

    method: str
    options: dict[str, Any]
    force_closure: NDArray[np.bool_]
    margin: NDArray[np.float64]
    status: tuple[str, ...]
    solve_time: float
    extras: dict[str, Any] = field(default_factory=dict)

    def __len__(self) -> int:
        return int(self.margin.shape[0])


@dataclass(frozen=True)
class MethodSpec:
    """What a check module registers.

    Attributes
    ----------
    name : registered name, used in ``evaluate(cs, method=name)``.
    family : ``"exact"``, ``"polyhedral"`` or ``"approximate"``.
    cones : the friction-cone model (``"quadratic"``, ``"polyhedral"``, ``"ellipsoid"``).
    margin : what the signed margin means, one line.
    reference : the paper the check implements.
    run : ``run(cs, **options) -> Quality``; ``method``, ``options``, ``solve_time`` and
        ``contacts`` are filled in by :func:`evaluate`.
    options : accepted options and their defaults.
    check_options : optional validation of option values (raises :class:`OptionError`).
    batch : optional vectorised ``batch(batch, **options) -> (fc, margin, statuses[, extras])``;
        ``batch`` is a :class:`ContactBatch` or an :class:`ArrayBatch` (the same attributes).
    """

    name: str
    family: str
    cones: str
    margin: str
    reference: str
    run: Callable[..., Quality]
    options: Mapping[str, Any] = field(default_factory=dict)
    check_options: Callable[[dict[str, Any]], None] | None = None
    batch: Callable[..., tuple[Any, ...]] | None = None

    def __post_init__(self) -> None:
        if self.family not in FAMILIES:
            raise ValueError(f"{self.name}: family {self.family!r} not in {FAMILIES}")


_registry: dict[str, MethodSpec] = {}
#: module name -> why it could not be imported (missing optional dependency, ...)
unavailable: dict[str, str] = {}


def _discover() -> None:
    for info in sorted(pkgutil.iter_modules(__path__), key=lambda i: i.name):
        if info.name.startswith("_"):
            continue
        try:
            module = importlib.import_module(f"{__name__}.{info.name}")
        except ImportError as error:
            unavailable[info.name] = f"{type(error).__name__}: {error}"
            continue
        spec = getattr(module, "SPEC", None)
        if isinstance(spec, MethodSpec):
            register(spec)


def register(spec: MethodSpec) -> None:
    """Register a check (outside plug-ins may call this too); a name is registered once."""
    if spec.name in _registry and _registry[spec.name] is not spec:
        raise ValueError(f"method {spec.name!r} is already registered")
    _registry[spec.name] = spec


def available_methods() -> list[str]:
    """Names of the installed checks, sorted."""
    return sorted(_registry)


def get_spec(method: str) -> MethodSpec:
    """The :class:`MethodSpec` of an installed check; :class:`MethodNotFound` otherwise."""
    try:
        return _registry[method]
    except (KeyError, TypeError):
        extra = ""
        if unavailable:
            extra = "; not importable here: " + ", ".join(
                f"{k} ({v})" for k, v in sorted(unavailable.items())
            )
        raise MethodNotFound(
            f"unknown method {method!r}; installed methods: {available_methods()}{extra}"
        ) from None


#: method -> (its spec, a copy of its defaults, the defaults as check_options left them)
_checked_defaults: dict[str, tuple[MethodSpec, dict[str, Any], dict[str, Any]]] = {}


def resolve_options(method: str, options: Mapping[str, Any]) -> dict[str, Any]:
    """Defaults merged with ``options`` (a new dict); unknown names raise :class:`OptionError`.

    The defaults alone (no options: the common call) are validated once per method and copied
    from then on, for as long as the spec and its defaults are those validated.
    """
    spec = get_spec(method)
    if not options:
        hit = _checked_defaults.get(method)
        if hit is not None and hit[0] is spec and hit[1] == spec.options:
            return dict(hit[2])
        merged = dict(spec.options)
        if spec.check_options is not None:
            spec.check_options(merged)
        _checked_defaults[method] = (spec, dict(spec.options), dict(merged))
        return merged
    unknown = sorted(set(options).difference(spec.options)) if options else []
    if unknown:
        raise OptionError(
            f"method {method!r} has no option(s) {unknown}; accepted options: "
            + ", ".join(f"{k}={v!r}" for k, v in spec.options.items())
        )
    merged = {**spec.options, **options}
    if spec.check_options is not None:
        spec.check_options(merged)
    return merged


def _check_contacts(contacts: Any) -> ContactSet:
    if not isinstance(contacts, ContactSet):
        raise ContactSetError(
            f"contacts: expected a graspbench.ContactSet, got {type(contacts).__name__}"
        )
    return contacts


def evaluate(contacts: ContactSet, method: str, **options: Any) -> Quality:
    """Run the force-closure check ``method`` on a contact set.

    Parameters
    ----------
    contacts : the grasp.
    method : a name from :func:`available_methods`.
    **options : the check's options (see ``graspbench methods``).

    Returns
    -------
    Quality, with ``solve_time`` [s] measured with perf_counter_ns around the check alone. A
    result whose status is not a decided one (:data:`graspbench.quality.DECIDED_STATUSES`, e.g.
    ``solver_failed``) carries no verdict: ``force_closure`` False and ``margin`` nan, whatever
    the check returned.

    Raises
    ------
    MethodNotFound, OptionError, ContactSetError
        For a bad name, option or input.
    SolverError
        When a library raised unexpectedly (the original is the ``__cause__``).
    """
    cs = _check_contacts(contacts)
    spec = get_spec(method)
    opts = resolve_options(method, options)
    start = time.perf_counter_ns()
    try:
        q = spec.run(cs, **opts)
    except GraspbenchError:
        raise
    except Exception as error:  # a library failed: translate, keep the cause
        raise SolverError(f"method {method!r} failed: {type(error).__name__}: {error}") from error
    elapsed = (time.perf_counter_ns() - start) * 1e-9
    fields = {"method": method, "options": opts, "solve_time": elapsed, "contacts": cs}
    if q.status not in DECIDED_STATUSES:
        fields.update(force_closure=False, margin=_NAN)
    return _filled(q, fields)


def _filled(q: Quality, fields: dict[str, Any]) -> Quality:
    """A copy of ``q`` with ``fields`` replaced: what ``dataclasses.replace`` returns.

    A plain :class:`Quality` is copied through its instance dict (cheaper than ``replace``,
    which builds it again through ``__init__``); its checks are not run again:
    they passed when ``q`` was built, and the fields set here cannot break them (method,
    options, solve_time and contacts are not checked; ``force_closure=False`` with
    ``margin=nan`` is consistent). ``q`` itself is left as it is: a check may hand out a
    Quality it keeps. Anything else (a subclass) goes through ``dataclasses.replace``.
    """
    if type(q) is not Quality:
        return replace(q, **fields)
    out = object.__new__(Quality)
    out.__dict__.update(q.__dict__)
    out.__dict__.update(fields)
    return out


def as_batch(contacts: Any) -> ContactBatch | ArrayBatch | list[ContactSet]:
    """What :func:`evaluate_batch` accepts, as a batch (or a list of sets of mixed sizes).

    A :class:`ContactBatch` or :class:`ArrayBatch` as it is; a mapping of raw arrays with
    ContactSet's keyword names (``{"positions": (b, m, 3), "normals": (b, m, 3), "friction":
    ..., ...}``) as an :class:`ArrayBatch`; any other iterable of ContactSets as a list.
    """
    if isinstance(contacts, ContactBatch | ArrayBatch):
        return contacts
    if isinstance(contacts, Mapping):
        return ArrayBatch.from_mapping(contacts)
    if isinstance(contacts, np.ndarray | ContactSet | str | bytes):
        raise ContactSetError(
            f"contacts: expected ContactSets, a ContactBatch, an ArrayBatch or a mapping of"
            f" arrays, got {type(contacts).__name__}"
        )
    try:
        items = list(contacts)
    except TypeError:
        raise ContactSetError(
            f"contacts: expected ContactSets, a ContactBatch, an ArrayBatch or a mapping of"
            f" arrays, got {type(contacts).__name__}"
        ) from None
    return [_check_contacts(c) for c in items]


def evaluate_batch(contacts: Any, method: str, **options: Any) -> BatchQuality:
    """Run a check on many contact sets; vectorised where the method has a batch form.

    Parameters
    ----------
    contacts : a :class:`ContactBatch`, an :class:`ArrayBatch`, a mapping of raw arrays (see
        :func:`as_batch`), or any iterable of ContactSets.
    method, **options : as :func:`evaluate`.

    A batch (same m and model throughout) uses the method's batch form when it has one; anything
    else is evaluated one set at a time. As in :func:`evaluate`, a grasp whose status is not a
    decided one has ``force_closure`` False and ``margin`` nan.
    """
    spec = get_spec(method)
    opts = resolve_options(method, options)
    sets = as_batch(contacts)
    extras: dict[str, Any] = {}
    start = time.perf_counter_ns()
    if spec.batch is not None and not isinstance(sets, list):
        try:
            answer = spec.batch(sets, **opts)
        except GraspbenchError:
            raise
        except Exception as error:
            raise SolverError(
                f"method {method!r} (batch) failed: {type(error).__name__}: {error}"
            ) from error
        fc, margin, status = answer[:3]
        if len(answer) > 3:
            extras = dict(answer[3])
        statuses = tuple(status)
    else:
        results = [evaluate(cs, method, **opts) for cs in sets]
        fc = np.array([q.force_closure for q in results], dtype=bool)
        margin = np.array([q.margin for q in results], dtype=float)
        statuses = tuple(q.status for q in results)
    elapsed = (time.perf_counter_ns() - start) * 1e-9
    fc = np.asarray(fc, dtype=bool)  # the batch forms return fresh arrays: no copy here
    margin = np.asarray(margin, dtype=float)
    # all "optimal" (the common batch) is one count; else one set test, not one per grasp
    if statuses.count(OPTIMAL) != len(statuses) and not DECIDED_STATUSES.issuperset(statuses):
        undecided = np.array([s not in DECIDED_STATUSES for s in statuses], dtype=bool)
        fc = np.array(fc)  # copies: the undecided get no verdict, the method's arrays stay
        margin = np.array(margin)
        fc[undecided] = False
        margin[undecided] = _NAN
    return BatchQuality(
        method=method,
        options=opts,
        force_closure=fc,
        margin=margin,
        status=statuses,
        solve_time=elapsed,
        extras=extras,
    )


def describe_methods() -> list[dict[str, str]]:
    """One row per installed check: name, family, cones, margin meaning, reference, options."""
    return [
        {
            "name": s.name,
            "family": s.family,
            "cones": s.cones,
            "margin": s.margin,
            "reference": s.reference,
            "options": ", ".join(f"{k}={v!r}" for k, v in s.options.items()),
            "batch": "yes" if s.batch is not None else "no",
        }
        for s in (_registry[n] for n in available_methods())
    ]


_discover()

__all__ = [
    "FAMILIES",
    "ArrayBatch",
    "BatchQuality",
    "MethodSpec",
    "as_batch",
    "available_methods",
    "describe_methods",
    "evaluate",
    "evaluate_batch",
    "get_spec",
    "register",
    "resolve_options",
    "unavailable",
]
