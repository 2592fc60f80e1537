"""Contact sets: the one input that every force-closure check takes.

Conventions (``DESIGN.md``): SI units; positions in the object frame [m]; normals point INTO the
object (the direction in which a finger pushes); torques about ``center`` scaled by
``torque_scale`` gamma [1/m], by default ``1 / max_i |p_i - center|``.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

from graspbench.exceptions import ContactSetError

Model = Literal["point", "soft"]
MODELS: tuple[str, ...] = ("point", "soft")

FloatArray = NDArray[np.float64]


def _frozen(a: NDArray[Any]) -> FloatArray:
    out = np.array(a, dtype=float, copy=True)
    out.setflags(write=False)
    return out


def _refuse_complex(value: Any, field: str) -> None:
    """Refuse complex input: converting it to float would drop the imaginary part silently."""
    if isinstance(value, complex | np.complexfloating):
        raise ContactSetError(f"{field}: {value!r} is complex; a real number is needed")
    try:
        raw = np.asarray(value)
    except (TypeError, ValueError):
        return  # ragged or odd input: the float conversion names it
    if np.iscomplexobj(raw):
        raise ContactSetError(
            f"{field}: complex values (dtype {raw.dtype}, shape {raw.shape}); real numbers are"
            " needed (the imaginary part would be dropped)"
        )


def _as_float_array(value: ArrayLike, field: str) -> FloatArray:
    _refuse_complex(value, field)
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise ContactSetError(f"{field}: cannot be read as numbers ({value!r})") from error
    return arr


def _check_finite(arr: FloatArray, field: str) -> None:
    bad = ~np.isfinite(arr)
    if bad.any():
        idx = tuple(int(i) for i in np.argwhere(bad)[0])
        raise ContactSetError(
            f"{field}: value at index {idx if len(idx) > 1 else idx[0]} is {float(arr[idx])!r};"
            f" every entry must be finite (shape {arr.shape})"
        )


def _per_contact(value: ArrayLike, m: int, field: str, *, minimum: float = 0.0) -> FloatArray:
    arr = _as_float_array(value, field)
    if arr.ndim == 0:
        arr = np.full(m, float(arr))
    if arr.shape != (m,):
        raise ContactSetError(
            f"{field}: expected a scalar or shape ({m},) for {m} contacts, got shape {arr.shape}"
        )
    _check_finite(arr, field)
    below = np.flatnonzero(arr < minimum)
    if below.size:
        i = int(below[0])
        raise ContactSetError(
            f"{field}: value at index {i} is {float(arr[i])!r}; must be >= {minimum}"
        )
    return arr


def tangent_basis(normals: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Deterministic unit tangents ``t1, t2`` with ``(t1, t2, n)`` right-handed.

    Parameters
    ----------
    normals : (m, 3) unit normals.

    Returns
    -------
    t1, t2 : (m, 3) each.
    """
    n = np.atleast_2d(normals)
    # the world axis least aligned with n, so that the cross product is well conditioned
    axis = np.eye(3)[np.argmin(np.abs(n), axis=1)]
    t1 = np.cross(axis, n)
    t1 /= np.linalg.norm(t1, axis=1, keepdims=True)
    t2 = np.cross(n, t1)
    return t1, t2


@dataclass(frozen=True, eq=False, init=False)
class ContactSet:
    """An immutable set of m contacts on one object.

    Parameters
    ----------
    positions : (m, 3) contact points in the object frame [m].
    normals : (m, 3) inward contact normals; any non-zero length, normalised here.
    friction : scalar or (m,) Coulomb friction coefficients mu >= 0; ``0`` is frictionless.
    model : ``"point"`` (point contact with friction) or ``"soft"`` (soft finger, elliptic model).
    torsional_friction : scalar or (m,) torsional friction mu_t [m] (soft finger only, required).
    center : (3,) point about which torques are taken [m]; default the origin (centre of mass).
    torque_scale : gamma [1/m] multiplying ``p x f``; default ``1 / max_i |p_i - center|``.
    fmax : maximum normal force of one finger [N] (used by the ellipsoid check).
    tangents : optional (m, 3) first tangent t1 of each contact frame (projected on the tangent
        plane and normalised); default a deterministic choice. Pass it to make polyhedral cones
        rotate with the grasp (``transformed`` does).

    Attributes
    ----------
    frames : (m, 3, 3) contact frames whose columns are ``t1, t2, n``.
    """

    positions: FloatArray
    normals: FloatArray
    friction: FloatArray
    model: str
    torsional_friction: FloatArray | None
    center: FloatArray
    torque_scale: float
    fmax: float
    frames: FloatArray

    def __init__(
        self,
        positions: ArrayLike,
        normals: ArrayLike,
        friction: ArrayLike = 0.5,
        model: str = "point",
        torsional_friction: ArrayLike | None = None,
        center: ArrayLike | None = None,
        torque_scale: float | None = None,
        fmax: float = 1.0,
        tangents: ArrayLike | None = None,
    ) -> None:
        p = _as_float_array(positions, "positions")
        n = _as_float_array(normals, "normals")
        if p.ndim == 1 and p.shape == (3,):
            p = p[None, :]
        if n.ndim == 1 and n.shape == (3,):
            n = n[None, :]
        if p.ndim != 2 or p.shape[1] != 3:
            raise ContactSetError(f"positions: expected shape (m, 3), got shape {p.shape}")
        if n.ndim != 2 or n.shape[1] != 3:
            raise ContactSetError(f"normals: expected shape (m, 3), got shape {n.shape}")
        m = p.shape[0]
        if m == 0:
            raise ContactSetError("positions: a contact set needs at least one contact (m = 0)")
        if n.shape[0] != m:
            raise ContactSetError(
                f"normals: {n.shape[0]} normals for {m} positions (shapes {n.shape} and {p.shape})"
            )
        _check_finite(p, "positions")
        _check_finite(n, "normals")
        lengths = np.linalg.norm(n, axis=1)
        zero = np.flatnonzero(lengths < 1e-12)
        if zero.size:
            i = int(zero[0])
            raise ContactSetError(
                f"normals: normal at index {i} is {n[i].tolist()} (zero length); normals must be"
                " non-zero"
            )
        n = n / lengths[:, None]
        mu = _per_contact(friction, m, "friction")
        if model not in MODELS:
            raise ContactSetError(f"model: {model!r} is not one of {list(MODELS)}")
        mut: FloatArray | None = None
        if model == "soft":
            if torsional_friction is None:
                raise ContactSetError(
                    "torsional_friction: required for model='soft' (scalar or (m,) in [m])"
                )
            mut = _per_contact(torsional_friction, m, "torsional_friction")
        elif torsional_friction is not None:
            raise ContactSetError(
                "torsional_friction: only meaningful for model='soft'; got "
                f"{torsional_friction!r} with model='point'"
            )
        c = np.zeros(3) if center is None else _as_float_array(center, "center")
        if c.shape != (3,):
            raise ContactSetError(f"center: expected shape (3,), got shape {c.shape}")
        _check_finite(c, "center")
        if torque_scale is None:
            radius = float(np.max(np.linalg.norm(p - c, axis=1)))
            gamma = 1.0 / radius if radius > 1e-12 else 1.0
        else:
            gamma = _scalar(torque_scale, "torque_scale")
            if gamma <= 0:
                raise ContactSetError(f"torque_scale: {gamma!r} must be > 0 [1/m]")
        fm = _scalar(fmax, "fmax")
        if fm <= 0:
            raise ContactSetError(f"fmax: {fm!r} must be > 0 [N]")
        if tangents is None:
            t1, t2 = tangent_basis(n)
        else:
            t = _as_float_array(tangents, "tangents")
            if t.shape != (m, 3):
                raise ContactSetError(f"tangents: expected shape ({m}, 3), got shape {t.shape}")
            _check_finite(t, "tangents")
            t = t - np.sum(t * n, axis=1, keepdims=True) * n
            tl = np.linalg.norm(t, axis=1)
            bad = np.flatnonzero(tl < 1e-9)
            if bad.size:
                i = int(bad[0])
                raise ContactSetError(
                    f"tangents: tangent at index {i} is parallel to its normal or zero"
                )
            t1 = t / tl[:, None]
            t2 = np.cross(n, t1)
        frames = np.stack([t1, t2, n], axis=2)
        for name, value in (
            ("positions", _frozen(p)),
            ("normals", _frozen(n)),
            ("friction", _frozen(mu)),
            ("model", model),
            ("torsional_friction", None if mut is None else _frozen(mut)),
            ("center", _frozen(c)),
            ("torque_scale", float(gamma)),
            ("fmax", float(fm)),
            ("frames", _frozen(frames)),
        ):
            object.__setattr__(self, name, value)

    # ------------------------------------------------------------------ views
    @property
    def m(self) -> int:
        """Number of contacts."""
        return int(self.positions.shape[0])

    def __len__(self) -> int:
        return self.m

    @property
    def tangents(self) -> FloatArray:
        """(m, 3) first tangent t1 of each contact frame."""
        return self.frames[:, :, 0]

    @property
    def lever_arms(self) -> FloatArray:
        """(m, 3) ``p_i - center`` [m]."""
        return self.positions - self.center

    def describe(self) -> dict[str, Any]:
        """Plain-Python description (JSON-ready) of this contact set."""
        out: dict[str, Any] = {
            "positions": self.positions.tolist(),
            "normals": self.normals.tolist(),
            "friction": self.friction.tolist(),
            "model": self.model,
            "center": self.center.tolist(),
            "torque_scale": self.torque_scale,
            "fmax": self.fmax,
            "tangents": self.tangents.tolist(),
        }
        if self.torsional_friction is not None:
            out["torsional_friction"] = self.torsional_friction.tolist()
        return out

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ContactSet:
        """Inverse of :meth:`describe` (unknown keys are an error)."""
        allowed = {
            "positions",
            "normals",
            "friction",
            "model",
            "torsional_friction",
            "center",
            "torque_scale",
            "fmax",
            "tangents",
        }
        extra = set(data) - allowed
        if extra:
            raise ContactSetError(
                f"unknown contact-set keys {sorted(extra)}; accepted: {sorted(allowed)}"
            )
        return cls(**data)

    # --------------------------------------------------------------- changes
    def replace(self, **changes: Any) -> ContactSet:
        """A copy with some fields changed (``torque_scale=None`` recomputes the default)."""
        fields: dict[str, Any] = {
            "positions": self.positions,
            "normals": self.normals,
            "friction": self.friction,
            "model": self.model,
            "torsional_friction": self.torsional_friction,
            "center": self.center,
            "torque_scale": self.torque_scale,
            "fmax": self.fmax,
            "tangents": self.tangents,
        }
        fields.update(changes)
        return ContactSet(**fields)

    def transformed(self, rotation: ArrayLike, translation: ArrayLike) -> ContactSet:
        """The same grasp seen after a rigid motion ``x -> R x + t`` (centre and frames move too).

        Parameters
        ----------
        rotation : (3, 3) rotation matrix R.
        translation : (3,) translation t [m].
        """
        r = np.asarray(rotation, dtype=float)
        t = np.asarray(translation, dtype=float)
        return self.replace(
            positions=self.positions @ r.T + t,
            normals=self.normals @ r.T,
            center=self.center @ r.T + t,
            tangents=self.tangents @ r.T,
        )

    def permuted(self, order: Sequence[int]) -> ContactSet:
        """The same grasp with its contacts listed in another order."""
        idx = np.asarray(order, dtype=int)
        if sorted(idx.tolist()) != list(range(self.m)):
            raise ContactSetError(f"order: {list(idx)} is not a permutation of range({self.m})")
        return self.replace(
            positions=self.positions[idx],
            normals=self.normals[idx],
            friction=self.friction[idx],
            torsional_friction=None
            if self.torsional_friction is None
            else self.torsional_friction[idx],
            tangents=self.tangents[idx],
        )

    def __repr__(self) -> str:
        mu = self.friction
        mu_text = f"{mu[0]:g}" if np.all(mu == mu[0]) else np.array2string(mu, precision=3)
        return (
            f"ContactSet(m={self.m}, model={self.model!r}, friction={mu_text},"
            f" torque_scale={self.torque_scale:.4g}, fmax={self.fmax:g})"
        )


def _scalar(value: Any, field: str) -> float:
    _refuse_complex(value, field)
    try:
        out = float(value)
    except (TypeError, ValueError) as error:
        raise ContactSetError(f"{field}: {value!r} is not a number") from error
    if not np.isfinite(out):
        raise ContactSetError(f"{field}: {out!r} must be finite")
    return out


class ContactBatch(Sequence[ContactSet]):
    """Many contact sets of the same size m and model, stacked for vectorised checks.

    Attributes
    ----------
    positions, normals : (b, m, 3)
    friction : (b, m)
    torsional_friction : (b, m) or None
    center : (b, 3)
    torque_scale, fmax : (b,)
    frames : (b, m, 3, 3)
    """

    def __init__(self, sets: Sequence[ContactSet]) -> None:
        if len(sets) == 0:
            raise ContactSetError("batch: needs at least one contact set")
        m, model = sets[0].m, sets[0].model
        for i, cs in enumerate(sets):
            if not isinstance(cs, ContactSet):
                raise ContactSetError(f"batch: item {i} is {type(cs).__name__}, not ContactSet")
            if cs.m != m or cs.model != model:
                raise ContactSetError(
                    f"batch: item {i} has m={cs.m}, model={cs.model!r}; the batch needs every"
                    f" set with m={m}, model={model!r}"
                )
        self._sets = tuple(sets)
        self.m = m
        self.model = model
        self.positions = _frozen(np.stack([cs.positions for cs in sets]))
        self.normals = _frozen(np.stack([cs.normals for cs in sets]))
        self.friction = _frozen(np.stack([cs.friction for cs in sets]))
        self.torsional_friction = (
            None if model != "soft" else _frozen(np.stack([cs.torsional_friction for cs in sets]))  # type: ignore[misc]
        )
        self.center = _frozen(np.stack([cs.center for cs in sets]))
        self.torque_scale = _frozen(np.array([cs.torque_scale for cs in sets]))
        self.fmax = _frozen(np.array([cs.fmax for cs in sets]))
        self.frames = _frozen(np.stack([cs.frames for cs in sets]))

    def __len__(self) -> int:
        return len(self._sets)

    def __getitem__(self, index: int) -> ContactSet:  # type: ignore[override]
        return self._sets[index]

    def __iter__(self) -> Iterator[ContactSet]:
        return iter(self._sets)

    def __repr__(self) -> str:
        return f"ContactBatch(b={len(self)}, m={self.m}, model={self.model!r})"


__all__ = ["MODELS", "ContactBatch", "ContactSet", "tangent_basis"]
