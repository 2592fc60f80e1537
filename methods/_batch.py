"""Raw arrays as a batch of contact sets, validated once for the whole batch (not a check).

:class:`ArrayBatch` carries the attributes of :class:`graspbench.contacts.ContactBatch`
(``positions``, ``normals``, ``friction``, ``torsional_friction``, ``center``, ``torque_scale``,
``fmax``, ``frames``, ``m``, ``model``), so every batch form reads either; it builds no
ContactSet unless one is asked for (``batch[i]``, or a check without a batch form).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from functools import cached_property
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from graspbench.contacts import MODELS, ContactSet
from graspbench.exceptions import ContactSetError

FloatArray = NDArray[np.float64]

#: the keyword names a mapping of raw arrays may use (those of ContactSet but ``tangents``)
FIELDS = (
    "positions",
    "normals",
    "friction",
    "model",
    "torsional_friction",
    "center",
    "torque_scale",
    "fmax",
)


def _real(value: ArrayLike, name: str) -> FloatArray:
    arr = np.asarray(value)
    if arr.dtype == object or not (
        np.issubdtype(arr.dtype, np.floating)
        or np.issubdtype(arr.dtype, np.integer)
        or arr.dtype == np.bool_
    ):
        kind = "complex" if np.iscomplexobj(arr) else str(arr.dtype)
        raise ContactSetError(f"{name}: expected real numbers, got dtype {kind}")
    out = np.asarray(arr, dtype=float)
    bad = ~np.isfinite(out)
    if bad.any():
        where = tuple(int(i) for i in np.argwhere(bad)[0])
        raise ContactSetError(
            f"{name}: value at index {where} is {float(out[where])!r}; every entry must be"
            f" finite (shape {out.shape})"
        )
    return out


def _frozen(values: FloatArray) -> FloatArray:
    """A read-only C-ordered view (a copy only if not C-ordered): one compiled signature."""
    out = np.ascontiguousarray(values).view()
    out.setflags(write=False)
    return out


def _per_contact(value: ArrayLike, b: int, m: int, name: str) -> FloatArray:
    """A scalar, (m,), (b, 1) or (b, m) value broadcast to (b, m), checked >= 0."""
    arr = _real(value, name)
    try:
        out = np.broadcast_to(arr if arr.ndim != 1 else arr[None, :], (b, m))
    except ValueError:
        raise ContactSetError(
            f"{name}: expected a scalar, shape ({m},), ({b}, 1) or ({b}, {m}) for {b} grasps of"
            f" {m} contacts, got shape {arr.shape}"
        ) from None
    low = out < 0
    if low.any():  # (argwhere only then: it costs more than the test)
        k, i = (int(x) for x in np.argwhere(low)[0])
        raise ContactSetError(
            f"{name}: grasp {k}, contact {i} has {float(out[k, i])!r}; must be >= 0"
        )
    return np.ascontiguousarray(out)


def _per_grasp(value: ArrayLike, b: int, name: str) -> FloatArray:
    arr = _real(value, name)
    try:
        out = np.broadcast_to(arr, (b,))
    except ValueError:
        raise ContactSetError(
            f"{name}: expected a scalar or shape ({b},) for {b} grasps, got shape {arr.shape}"
        ) from None
    bad = out <= 0
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise ContactSetError(f"{name}: grasp {k} has {float(out[k])!r}; must be > 0")
    return np.ascontiguousarray(out)


class ArrayBatch(Sequence[ContactSet]):
    """b grasps of m contacts each, given as arrays (the fields and units of ContactSet).

    Parameters
    ----------
    positions : (b, m, 3) contact points [m].
    normals : (b, m, 3) inward normals, any non-zero length (normalised here).
    friction : scalar, (m,), (b, 1) or (b, m) Coulomb coefficients mu >= 0.
    model : ``"point"`` or ``"soft"`` (the same for the whole batch).
    torsional_friction : like ``friction`` [m]; soft fingers only, required for them.
    center : None (the origin), (3,) or (b, 3) [m].
    torque_scale : None (``1 / max_i |p_i - center|`` per grasp), a scalar or (b,) [1/m].
    fmax : scalar or (b,) [N].

    Raises
    ------
    ContactSetError
        Naming the field, its shape and, for a bad value, the grasp and contact.
    """

    def __init__(
        self,
        positions: ArrayLike,
        normals: ArrayLike,
        friction: ArrayLike = 0.5,
        model: str = "point",
        torsional_friction: ArrayLike | None = None,
        center: ArrayLike | None = None,
        torque_scale: ArrayLike | None = None,
        fmax: ArrayLike = 1.0,
    ) -> None:
        p = _real(positions, "positions")
        n = _real(normals, "normals")
        if p.ndim != 3 or p.shape[2] != 3 or p.shape[0] == 0 or p.shape[1] == 0:
            raise ContactSetError(
                f"positions: expected shape (b, m, 3) with b, m >= 1, got shape {p.shape}"
            )
        if n.shape != p.shape:
            raise ContactSetError(
                f"normals: expected shape {p.shape} like positions, got shape {n.shape}"
            )
        b, m = p.shape[:2]
        from graspbench.methods._jit_batch import default_scale, unit_normals

        unit = np.empty(p.shape)
        zero = unit_normals(_frozen(n), unit)
        if zero >= 0:
            k, i = divmod(zero, m)
            raise ContactSetError(
                f"normals: grasp {k}, contact {i} is {n[k, i].tolist()} (zero length); normals"
                " must be non-zero"
            )
        n = unit
        if model not in MODELS:
            raise ContactSetError(f"model: {model!r} is not one of {list(MODELS)}")
        mu = _per_contact(friction, b, m, "friction")
        mut: FloatArray | None = None
        if model == "soft":
            if torsional_friction is None:
                raise ContactSetError(
                    "torsional_friction: required for model='soft' (scalar, (m,) or (b, m) in [m])"
                )
            mut = _per_contact(torsional_friction, b, m, "torsional_friction")
        elif torsional_friction is not None:
            raise ContactSetError(
                "torsional_friction: only meaningful for model='soft'; got it with model='point'"
            )
        if center is None:
            c = np.zeros((b, 3))
        else:
            c0 = _real(center, "center")
            if c0.shape not in ((3,), (b, 3)):
                raise ContactSetError(
                    f"center: expected shape (3,) or ({b}, 3), got shape {c0.shape}"
                )
            c = np.ascontiguousarray(np.broadcast_to(c0, (b, 3)))
        if torque_scale is None:
            gamma = np.empty(b)
            default_scale(_frozen(p), _frozen(c), gamma)
        else:
            gamma = _per_grasp(torque_scale, b, "torque_scale")
        self.m = m
        self.model = model
        self.positions = p
        self.normals = n
        self.friction = mu
        self.torsional_friction = mut
        self.center = c
        self.torque_scale = gamma
        self.fmax = _per_grasp(fmax, b, "fmax")
        for arr in (p, n, mu, mut, c, gamma, self.fmax):
            if arr is not None:
                arr.setflags(write=False)

    @cached_property
    def frames(self) -> FloatArray:
        """(b, m, 3, 3) contact frames, columns t1 t2 n, built on first use.

        The tangents of :func:`graspbench.contacts.tangent_basis` (the same numbers, one
        compiled pass: :mod:`graspbench.methods._jit_batch`). The frame-free batch forms (the
        ellipsoid's) never need them.
        """
        from graspbench.methods._jit_batch import tangent_frames

        out = np.empty((*self.normals.shape, 3))
        tangent_frames(_frozen(self.normals), out)
        out.setflags(write=False)
        return out

    @classmethod
    def from_mapping(cls, data: Mapping[str, Any]) -> ArrayBatch:
        """The batch of a mapping with ContactSet's keyword names (see :data:`FIELDS`)."""
        extra = sorted(set(data) - set(FIELDS))
        if extra:
            raise ContactSetError(f"unknown contact-array keys {extra}; accepted: {list(FIELDS)}")
        missing = [k for k in ("positions", "normals") if k not in data]
        if missing:
            raise ContactSetError(f"contact arrays: missing {missing}")
        return cls(**data)

    def __len__(self) -> int:
        return int(self.positions.shape[0])

    def __getitem__(self, index: int) -> ContactSet:  # type: ignore[override]
        k = range(len(self))[index]
        return ContactSet(
            self.positions[k],
            self.normals[k],
            self.friction[k],
            model=self.model,
            torsional_friction=None
            if self.torsional_friction is None
            else self.torsional_friction[k],
            center=self.center[k],
            torque_scale=float(self.torque_scale[k]),
            fmax=float(self.fmax[k]),
            tangents=self.frames[k, :, :, 0],
        )

    def __iter__(self) -> Iterator[ContactSet]:
        return (self[k] for k in range(len(self)))

    def __repr__(self) -> str:
        return f"ArrayBatch(b={len(self)}, m={self.m}, model={self.model!r})"


def grasp_arrays(batch: Any) -> tuple[Any, ...]:
    """``(positions, frames, friction, torsional_friction, center, torque_scale)`` of a batch.

    The arrays that the exact checks' array forms take, from a ContactBatch or an ArrayBatch.
    """
    return (
        batch.positions,
        batch.frames,
        batch.friction,
        batch.torsional_friction,
        batch.center,
        batch.torque_scale,
    )


__all__ = ["FIELDS", "ArrayBatch", "grasp_arrays"]
