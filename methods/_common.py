"""Helpers shared by the check modules (not a check itself: the leading underscore)."""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lapack

from graspbench.exceptions import OptionError
from graspbench.wrench import RANK_TOL


def check_int(options: dict[str, Any], name: str, minimum: int) -> None:
    """Raise :class:`OptionError` unless ``options[name]`` is an integer >= ``minimum``.

    Python and numpy integers are accepted (a numpy integer is stored back as ``int``); bools
    and floats are refused.
    """
    value = options[name]
    if (
        isinstance(value, bool | np.bool_)
        or not isinstance(value, numbers.Integral)
        or value < minimum
    ):
        raise OptionError(f"{name}: {value!r} must be an integer >= {minimum}")
    options[name] = int(value)


def check_float(
    options: dict[str, Any],
    name: str,
    *,
    minimum: float | None = None,
    strict: bool = False,
    allow_none: bool = False,
) -> None:
    """Raise :class:`OptionError` unless ``options[name]`` is a real number in range.

    Python and numpy numbers are accepted (numpy ones are stored back as ``float`` / ``int``);
    bools, complex numbers and nan are refused.
    """
    value = options[name]
    if value is None and allow_none:
        return
    if isinstance(value, bool | np.bool_) or not isinstance(value, numbers.Real):
        raise OptionError(f"{name}: {value!r} must be a number")
    if value != value:  # nan
        raise OptionError(f"{name}: {value!r} must be a number, not nan")
    if minimum is not None and (value <= minimum if strict else value < minimum):
        raise OptionError(f"{name}: {value!r} must be {'>' if strict else '>='} {minimum}")
    options[name] = float(value) if not isinstance(value, numbers.Integral) else int(value)


def check_choice(options: dict[str, Any], name: str, choices: tuple[Any, ...]) -> None:
    """Raise :class:`OptionError` unless ``options[name]`` is one of ``choices``."""
    if options[name] not in choices:
        raise OptionError(f"{name}: {options[name]!r} is not one of {list(choices)}")


#: Margins at most this far above zero are numerical noise of an LP/SOCP/hull solve: such a
#: grasp is on the boundary (not force closure) and its margin is reported as 0.
DECISION_TOL = 1e-9


def decided(margin: float, tol: float = DECISION_TOL) -> tuple[bool, float]:
    """The verdict of a signed margin and the margin to report (``margin > tol`` is closure).

    A margin in ``(0, tol]`` cannot be told from zero by the solve that produced it; it is
    reported as ``0.0`` and not force closure, so that ``margin > 0`` iff force closure holds.
    """
    if margin > tol:
        return True, margin
    return False, min(margin, 0.0)


#: rank 6 is certified without an SVD when the eigenvalues of G G^T, widened by
#: ``EIG_SAFETY trace`` for rounding, put sigma_min / sigma_max above ``RANK_CERTIFY``
EIG_SAFETY = 1e-12
RANK_CERTIFY = 1e3 * RANK_TOL


def rank6_certified(g: NDArray[np.float64]) -> bool:
    """True if G (6, n) certainly has numerical rank 6 as an SVD with ``RANK_TOL`` counts it.

    From the eigenvalues of the 6 x 6 ``G G^T`` (LAPACK dsyev, cheaper than the SVD of G):
    ``lam_min - EIG_SAFETY trace > RANK_CERTIFY^2 (lam_max + EIG_SAFETY trace)`` puts
    sigma_min / sigma_max of G a thousand times clear of ``RANK_TOL`` even after the rounding
    of forming and solving ``G G^T`` (backward errors of order 1e-15 trace). False means
    "not certified" (ill-conditioned or rank deficient): the caller decides by the SVD.
    """
    if g.shape[0] != 6:
        return False
    lam, _, info = lapack.dsyev(g @ g.T, compute_v=0)
    if info != 0:
        return False
    pad = EIG_SAFETY * float(lam.sum())
    low = float(lam[0]) - pad
    return low > 0 and low > RANK_CERTIFY * RANK_CERTIFY * (float(lam[-1]) + pad)
