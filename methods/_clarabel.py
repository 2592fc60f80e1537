"""Clarabel's Python API fed without scipy in the hot paths (not a check).

Clarabel reads a CSC matrix through six attributes; building a ``scipy.sparse.csc_matrix`` for
it (index-dtype checks, format checks, pruning) costs about 50 us per matrix, more than many of
the small solves here. :class:`Csc` carries the same attributes as plain lists, and
:func:`solve` falls back to scipy matrices, once and for the rest of the process, if an
installed Clarabel reads only scipy's.
"""

from __future__ import annotations

import threading
from collections.abc import Hashable, Sequence
from functools import lru_cache
from typing import Any

import clarabel
import numpy as np
from scipy import sparse


class Csc:
    """The attributes through which Clarabel reads a CSC matrix (no scipy overhead)."""

    __slots__ = ("data", "has_canonical_format", "indices", "indptr", "nnz", "shape")

    def __init__(
        self,
        data: Sequence[float],
        indices: Sequence[int],
        indptr: Sequence[int],
        shape: tuple[int, int],
    ) -> None:
        self.data = data
        self.indices = indices
        self.indptr = indptr
        self.nnz = len(data)
        self.shape = shape
        self.has_canonical_format = True

    @classmethod
    def zeros(cls, n: int) -> Csc:
        """The n x n zero matrix (a linear objective's P)."""
        return cls([], [], [0] * (n + 1), (n, n))

    def scipy(self) -> sparse.csc_matrix:
        """The same matrix as a scipy CSC matrix."""
        return sparse.csc_matrix(
            (np.asarray(self.data, dtype=float), self.indices, self.indptr), shape=self.shape
        )


@lru_cache(maxsize=32)
def settings(
    tol_gap_abs: float,
    tol_gap_rel: float,
    tol_feas: float,
    *,
    max_iter: int = 200,
    presolve: bool = True,
    refinement: bool = True,
    equilibrate: bool = True,
) -> Any:
    """Quiet Clarabel settings with these tolerances, built once per combination.

    The object is shared between calls: read it, never change it. A solver reused through
    :func:`solve_reusing` needs ``presolve=False``.
    """
    out = clarabel.DefaultSettings()
    out.verbose = False
    out.tol_gap_abs = tol_gap_abs
    out.tol_gap_rel = tol_gap_rel
    out.tol_feas = tol_feas
    out.max_iter = max_iter
    out.presolve_enable = presolve
    out.iterative_refinement_enable = refinement
    out.equilibrate_enable = equilibrate
    return out


_light_csc = [True]  # False once a Clarabel build refuses the scipy-free matrices


def _build(
    p: Csc, q: Sequence[float], a: Csc, b: Sequence[float], cones: list[Any], settings: Any
) -> Any:
    if _light_csc[0]:
        try:
            return clarabel.DefaultSolver(p, q, a, b, cones, settings)
        except (AttributeError, TypeError):
            _light_csc[0] = False
    return clarabel.DefaultSolver(p.scipy(), q, a.scipy(), b, cones, settings)


def solve(
    p: Csc, q: Sequence[float], a: Csc, b: Sequence[float], cones: list[Any], settings: Any
) -> Any:
    """Build and solve with Clarabel; scipy matrices if this Clarabel reads only scipy's."""
    return _build(p, q, a, b, cones, settings).solve()


_reused = threading.local()  # one cache of solvers per thread: a solver is not shared
_MAX_REUSED = 64


def solve_reusing(
    key: Hashable,
    p: Csc,
    q: Sequence[float],
    a: Csc,
    b: Sequence[float],
    cones: list[Any],
    settings: Any,
) -> Any:
    """Solve as :func:`solve`, reusing this thread's solver of an earlier problem with ``key``.

    Problems with one ``key`` must share P, q, b, the cones and the sparsity pattern of A; only
    A's values change, handed to the kept solver through Clarabel's data update (which skips
    building the KKT system's structure again). ``settings`` must have presolve off; with
    equilibration off the result does not depend on which problem built the solver.
    """
    cache: dict[Hashable, Any] | None = getattr(_reused, "solvers", None)
    if cache is None:
        cache = _reused.solvers = {}
    full = (clarabel.DefaultSolver, key, id(settings))
    solver = cache.get(full)
    if solver is not None:
        try:
            solver.update(A=a.data)
        except (AttributeError, TypeError, ValueError, RuntimeError):
            solver = None
        else:
            return solver.solve()
    solver = _build(p, q, a, b, cones, settings)
    if len(cache) >= _MAX_REUSED:
        cache.clear()
    cache[full] = solver
    return solver.solve()
