"""The result that every force-closure check returns."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from graspbench.contacts import ContactSet

# Status vocabulary shared by every check (the harness groups failures by it).
OPTIMAL = "optimal"  #: solved; the verdict and margin are trustworthy
RANK_DEFICIENT = "rank_deficient"  #: rank G < 6: never force closure, margin <= 0
DEGENERATE = "degenerate"  #: the wrench set is flat or empty; a verdict without a solve
INFEASIBLE = "infeasible"  #: the solver proved its problem infeasible (reported as not FC)
SOLVER_FAILED = "solver_failed"  #: the solver stopped without an answer: force_closure=False
INACCURATE = "inaccurate"  #: solved to reduced accuracy; verdict kept, flagged
TIMEOUT = "timeout"  #: stopped at a time limit without an answer: force_closure=False
STATUSES = (OPTIMAL, RANK_DEFICIENT, DEGENERATE, INFEASIBLE, SOLVER_FAILED, INACCURATE, TIMEOUT)
#: the statuses that carry a verdict; under any other the check did not answer, and
#: ``evaluate`` / ``evaluate_batch`` report ``force_closure=False`` and ``margin=nan``
DECIDED_STATUSES = frozenset((OPTIMAL, RANK_DEFICIENT, DEGENERATE, INFEASIBLE, INACCURATE))


@dataclass(frozen=True)
class Residual:
    """How well a returned internal force satisfies equilibrium and the friction cones.

    Attributes
    ----------
    equilibrium : |G f - w| (inf norm), in the wrench units of G.
    cone : largest cone violation over contacts, in newtons of normal force (0 = inside).
    normal_sum : sum of the normal forces [N].
    """

    equilibrium: float
    cone: float
    normal_sum: float

    def ok(self, tol: float = 1e-6) -> bool:
        """True when both residuals are at most ``tol`` times the total normal force."""
        scale = max(abs(self.normal_sum), 1.0)
        return self.equilibrium <= tol * scale and self.cone <= tol * scale


@dataclass(frozen=True)
class Quality:
    """The answer of one force-closure check on one contact set.

    Only a decided status (:data:`DECIDED_STATUSES`: optimal, rank_deficient, degenerate,
    infeasible, inaccurate) carries a verdict. Under any other (solver_failed, timeout) the check
    did not answer: ``force_closure`` is False and ``margin`` is nan, so that no failed check
    reads as a "not force closure" answer; ``graspbench.evaluate`` and ``evaluate_batch``
    enforce this for every check.

    Attributes
    ----------
    force_closure : the verdict; ``margin > 0`` if and only if it is True.
    margin : signed score of the method (see ``graspbench methods`` for each meaning); nan when
        the status is not a decided one.
    method : the check's registered name.
    options : the options used (defaults filled in).
    status : one of :data:`STATUSES`.
    solve_time : wall time of the check [s] (perf_counter_ns around the call).
    extras : method-specific values (bounds, t*, rank, ...).
    force : (n,) local force coordinates of an internal force where the method returns one
        (ordering of :mod:`graspbench.wrench`), else None.
    contacts : the contact set checked (for :meth:`residual`).
    """

    force_closure: bool
    margin: float
    method: str = ""
    options: dict[str, Any] = field(default_factory=dict)
    status: str = OPTIMAL
    solve_time: float = 0.0
    extras: dict[str, Any] = field(default_factory=dict)
    force: NDArray[np.float64] | None = field(default=None, repr=False)
    contacts: ContactSet | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise ValueError(f"status {self.status!r} is not one of {STATUSES}")
        if bool(self.force_closure) != (self.margin > 0):
            raise ValueError(
                f"inconsistent Quality from {self.method!r}: force_closure={self.force_closure}"
                f" with margin={self.margin!r} (margin > 0 iff force closure)"
            )

    def residual(self, wrench: NDArray[np.float64] | None = None) -> Residual:
        """Recompute, independently of the solver, how well ``force`` satisfies G f = w.

        Parameters
        ----------
        wrench : (6,) the wrench f must produce (default zero: an internal force).

        Raises
        ------
        ValueError
            If this result carries no force or no contact set.
        """
        if self.force is None or self.contacts is None:
            raise ValueError(f"method {self.method!r} returned no force to check")
        return force_residual(self.contacts, self.force, wrench)


def force_residual(
    cs: ContactSet, force: NDArray[np.float64], wrench: NDArray[np.float64] | None = None
) -> Residual:
    """Equilibrium and cone residuals of local force coordinates ``force`` on ``cs``."""
    from graspbench.wrench import grasp_matrix

    gm = grasp_matrix(cs)
    f = np.asarray(force, dtype=float)
    if f.shape != (gm.n,):
        raise ValueError(f"force: expected shape ({gm.n},), got {f.shape}")
    target = np.zeros(6) if wrench is None else np.asarray(wrench, dtype=float)
    eq = float(np.max(np.abs(gm.matrix @ f - target)))
    worst = 0.0
    total = 0.0
    for i, block in enumerate(gm.blocks):
        fi = f[block]
        fn = fi[0]
        total += fn
        scaled = 0.0
        j = 1
        if gm.friction_columns[i]:
            scaled += float(np.sum(fi[1:3] ** 2)) / float(cs.friction[i]) ** 2
            j = 3
        if gm.torsion_columns[i]:
            assert cs.torsional_friction is not None
            scaled += float(fi[j] ** 2) / float(cs.torsional_friction[i]) ** 2
        worst = max(worst, float(np.sqrt(scaled)) - fn)
    return Residual(equilibrium=eq, cone=max(worst, 0.0), normal_sum=float(total))


__all__ = [
    "DECIDED_STATUSES",
    "DEGENERATE",
    "INACCURATE",
    "INFEASIBLE",
    "OPTIMAL",
    "RANK_DEFICIENT",
    "SOLVER_FAILED",
    "STATUSES",
    "TIMEOUT",
    "Quality",
    "Residual",
    "force_residual",
]
