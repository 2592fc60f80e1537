"""Helpers shared by the check modules (not a check itself: the leading underscore)."""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import blas, lapack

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


#: rank 6 is certified without an SVD when a Cholesky factorisation shows
#: ``sigma_min^2 > (RANK_CERTIFY^2 + EIG_SAFETY) |G|_F^2`` (see :func:`rank6_certified`)
EIG_SAFETY = 1e-12
RANK_CERTIFY = 1e3 * RANK_TOL
_SHIFT = RANK_CERTIFY * RANK_CERTIFY + EIG_SAFETY
_TWO_U = 2.0**-52  # twice the unit roundoff u = 2^-53
_EYE6 = np.eye(6)
_EYE6.setflags(write=False)


def rank6_certified(g: NDArray[np.float64]) -> bool:
    """True if G (6, n) certainly has numerical rank 6 as an SVD with ``RANK_TOL`` counts it.

    The test: LAPACK's Cholesky factorisation (dpotrf) succeeds on ``C = G G^T - sigma I``,
    formed by one BLAS dsyrk, with ``sigma = (RANK_CERTIFY^2 + EIG_SAFETY + (n + 8) 2u) t``, ``t``
    the computed ``|G|_F^2 = trace(G G^T)`` and u = 2^-53. It is tried only for n <= 10^6 and
    ``1e-150 < t < 1e150`` (no product overflows, and underflow costs at most ``(n + 2) 2^-1074``
    an entry, far below ``u t``). False means "not certified" (ill-conditioned, rank deficient
    or badly scaled): the caller decides by the SVD.

    Why a success proves ``sigma_min(G) / sigma_max(G) > RANK_CERTIFY = 1e3 RANK_TOL`` (Higham,
    *Accuracy and Stability of Numerical Algorithms*, 2nd ed., 2002, with gamma_k = k u / (1 -
    k u) and t now the exact ``|G|_F^2``):

    - the computed t (a sum of nonnegative products) is within ``gamma_{6n} t`` of the exact one,
      and forming sigma rounds once more, so ``sigma >= K t (1 - gamma_{6n}) (1 - u)`` with ``K =
      RANK_CERTIFY^2 + EIG_SAFETY + (n + 8) 2u``;
    - dsyrk returns ``C = G G^T - sigma I + E1``, ``|E1| <= gamma_{n+1} (|G| |G|^T + sigma I)``
      entrywise (inner products of length n + 1, in any order), so ``|E1|_2 <= |E1|_F <=
      gamma_{n+1} (t + sqrt(6) sigma)``;
    - a Cholesky factorisation that runs to completion (every pivot > 0: dpotrf's info is 0)
      gives ``R^T R = C + E2`` with ``|E2| <= gamma_7 |R|^T |R|`` entrywise (Thm 10.3, any order
      of the inner products; blocked and recursive variants over conventional BLAS obey the
      same bound), so ``|E2|_2 <= gamma_7 |R|_F^2 = gamma_7 trace(C + E2) <= gamma_7 (1 +
      gamma_{n+1}) t / (1 - gamma_7) < 7.1 u t``, and ``C + E2 = R^T R`` is positive definite:
      ``lambda_min(C) > -|E2|_2``;
    - so ``sigma_min(G)^2 = lambda_min(G G^T) > sigma - |E1|_2 - |E2|_2 >= (RANK_CERTIFY^2 +
      EIG_SAFETY + (0.9999 n + 7.9) u - K (8.5 n + 3.5) u) t``, and with ``K < 1e-9`` (n <=
      10^6) that is more than ``(RANK_CERTIFY^2 + EIG_SAFETY) sigma_max(G)^2``, as
      ``sigma_max^2 <= |G|_F^2 = t``.

    So sigma_min / sigma_max exceeds 1e3 RANK_TOL, and an SVD (backward stable: singular values
    within a modest multiple of ``u sigma_max``) counts six singular values above ``RANK_TOL
    sigma_max``. Compared with a test on the eigenvalues of ``G G^T`` (dsyev) it certifies
    slightly less often, as it bounds ``sigma_max^2`` by ``|G|_F^2`` (at most six times larger),
    and it is cheaper (figures in docs/benchmarks.md); an uncertified G costs an SVD, never
    another rank.
    """
    if g.shape[0] != 6 or g.shape[1] > 10**6:
        return False
    t = float(np.vdot(g, g))
    if not 1e-150 < t < 1e150:
        return False
    shift = (_SHIFT + (g.shape[1] + 8) * _TWO_U) * t
    # G G^T - shift I in the upper triangle (G^T is (n, 6) in Fortran order: no copy)
    c = blas.dsyrk(1.0, g.T, beta=-shift, c=_EYE6, trans=1)
    return int(lapack.dpotrf(c, overwrite_a=1, clean=0)[1]) == 0
