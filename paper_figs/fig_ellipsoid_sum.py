"""The seed's Fig. 8 in 2-D: two contact ellipses, their exact Minkowski sum, and eq. (10)'s
single ellipse that stands in for it, beside the friction cones.

Forces only, in the plane (G = [I I], no torque), fmax = 1 N, the default semi-axes (alpha =
c_t = 1/sqrt 2: each ellipse is inscribed in its cone). Eq. (10) with m = 2 contacts accepts a
wrench w iff ``(w - c)^T (A_1^-1 + A_2^-1)^-1 (w - c) < 2`` (c = fmax (n_1 + n_2)): the image of
``{x : x_1^T A_1 x_1 + x_2^T A_2 x_2 <= 2}``, which contains the product of the two ellipses, so
the stand-in always contains their Minkowski sum, and more. The exact answer is whether w lies
in the sum of the two cones.

(a) claims too much: a wrench inside the stand-in but outside the sum of the cones (no contact
    forces inside the cones produce it): a false positive.
(b) claims too little: a light wrench inside the sum of the cones (forces well under fmax
    produce it) but outside the stand-in, which sits around the centre fmax (n_1 + n_2): a false
    negative.

The title quotes the ellipsoid rows' measured false-positive and false-negative rates from the
results table given (``python paper_figs/fig_ellipsoid_sum.py results/fc_compare``).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import cli, load, save  # noqa: E402

SEMI = 1.0 / np.sqrt(2.0)  # alpha = c_t, the default (and the authors' E1)


def _rot(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True)
class Case:
    """Two planar contacts (inward normals, friction) and a test wrench [N]."""

    title: str
    normals: np.ndarray  # (2, 2)
    mu: tuple[float, float]
    wrench: np.ndarray  # (2,)

    def shapes(self) -> list[np.ndarray]:
        """A_i^-1 = U diag(a_t^2, a_n^2) U^T per contact, U = [t n]."""
        out = []
        for n, mu in zip(self.normals, self.mu, strict=True):
            u = np.c_[[n[1], -n[0]], n]
            out.append(u @ np.diag([(SEMI * mu) ** 2, SEMI**2]) @ u.T)
        return out

    def stand_in_value(self, w: np.ndarray) -> float:
        """Eq. (10)'s left-hand side f(w); the stand-in accepts w iff f(w) < m = 2."""
        d = w - self.normals.sum(axis=0)
        return float(d @ np.linalg.solve(sum(self.shapes()), d))

    def wedge(self) -> tuple[float, float] | None:
        """(start angle, span) [rad] of the sum of the two cones; None if it is the plane."""
        edges = []
        for n, mu in zip(self.normals, self.mu, strict=True):
            t = np.array([n[1], -n[0]])
            edges += [n + mu * t, n - mu * t]
        order = np.sort(np.mod([np.arctan2(e[1], e[0]) for e in edges], 2 * np.pi))
        gaps = np.diff(np.r_[order, order[0] + 2 * np.pi])
        if gaps.max() < np.pi:
            return None
        return float(order[(int(np.argmax(gaps)) + 1) % 4]), float(2 * np.pi - gaps.max())

    def outside_distance(self, w: np.ndarray) -> float:
        """Distance [N] from w to the sum of the cones (0 inside or on it); w = f_1 + f_2 with
        each f_i strictly inside its cone iff w is strictly inside that wedge."""
        return float(self.outside_distances(np.asarray(w, dtype=float)[None, :])[0])

    def outside_distances(self, w: np.ndarray) -> np.ndarray:
        """:meth:`outside_distance` of each row of ``w`` (n, 2), in one pass."""
        wedge = self.wedge()
        if wedge is None:
            return np.zeros(len(w))
        start, span = wedge
        a = np.mod(np.arctan2(w[:, 1], w[:, 0]) - start, 2 * np.pi)
        rays = np.array([[np.cos(t), np.sin(t)] for t in (start, start + span)])  # (2, 2)
        along = np.maximum(0.0, w @ rays.T)  # (n, 2): each ray's nearest point, as a length
        gaps = w[:, None, :] - along[:, :, None] * rays[None, :, :]
        return np.where(a <= span, 0.0, np.linalg.norm(gaps, axis=2).min(axis=1))

    def in_cone_sum(self, w: np.ndarray) -> bool:
        """w strictly inside the sum of the two cones."""
        wedge = self.wedge()
        if wedge is None:
            return True
        a = np.mod(np.arctan2(w[1], w[0]) - wedge[0], 2 * np.pi)
        return bool(0.0 < a < wedge[1])


def cases() -> tuple[Case, Case]:
    """The two drawn cases; their claims are checked in ``tests/test_ellipsoid.py``."""
    too_much = Case(
        "(a) claims too much",
        np.array([_rot(-0.436) @ [0.0, 1.0], _rot(np.pi / 2) @ [0.0, 1.0]]),
        (0.3, 1.0),
        np.zeros(2),
    )
    # the point of the stand-in farthest outside the cone sum, pulled 2 % towards its centre
    c = too_much.normals.sum(axis=0)
    chol = np.linalg.cholesky(sum(too_much.shapes()))
    th = np.linspace(0.0, 2 * np.pi, 4001)
    rim = c[:, None] + np.sqrt(2.0) * chol @ np.vstack([np.cos(th), np.sin(th)])
    far = rim.T[int(np.argmax(too_much.outside_distances(rim.T)))]
    too_much = Case(too_much.title, too_much.normals, too_much.mu, c + 0.98 * (far - c))
    too_little = Case(
        "(b) claims too little",
        np.array([_rot(0.35) @ [0.0, 1.0], _rot(-0.35) @ [0.0, 1.0]]),
        (0.5, 0.5),
        np.array([0.0, 0.35]),
    )
    return too_much, too_little


def _ellipse(centre: np.ndarray, shape: np.ndarray, scale: float = 1.0) -> np.ndarray:
    th = np.linspace(0.0, 2 * np.pi, 400)
    return centre[:, None] + scale * np.linalg.cholesky(shape) @ np.vstack([np.cos(th), np.sin(th)])


def _minkowski(case: Case) -> np.ndarray:
    """Boundary of E_1 + E_2: the sum of each ellipse's support point in every direction."""
    th = np.linspace(0.0, 2 * np.pi, 721)
    u = np.vstack([np.cos(th), np.sin(th)])
    out = np.repeat(case.normals.sum(axis=0)[:, None], u.shape[1], axis=1)
    for shape in case.shapes():
        su = shape @ u
        out += su / np.sqrt(np.sum(u * su, axis=0))
    return out


def _draw(ax: plt.Axes, case: Case, reach: float) -> None:
    for k, (n, mu) in enumerate(zip(case.normals, case.mu, strict=True)):
        t = np.array([n[1], -n[0]])
        wedge = np.array([[0.0, 0.0], reach * (n + mu * t), reach * (n - mu * t)])
        ax.fill(wedge[:, 0], wedge[:, 1], color=f"C{k}", alpha=0.10, lw=0)
        ax.plot(*wedge[[1, 0, 2]].T, color=f"C{k}", lw=0.8, ls="--",
                label=f"friction cone {k + 1} (mu = {mu:g})")  # fmt: skip
        ax.plot(*_ellipse(n, case.shapes()[k]), color=f"C{k}", lw=1.4,
                label=f"contact ellipse {k + 1}")  # fmt: skip
    wedge = case.wedge()
    if wedge is not None:
        th = np.linspace(wedge[0], wedge[0] + wedge[1], 60)
        poly = np.c_[np.r_[0.0, 2 * reach * np.cos(th)], np.r_[0.0, 2 * reach * np.sin(th)]]
        ax.fill(poly[:, 0], poly[:, 1], facecolor="none", edgecolor="C2", hatch="..", lw=0.0,
                alpha=0.35, label="sum of the cones (exact)")  # fmt: skip
    mink = _minkowski(case)
    ax.fill(mink[0], mink[1], color="0.5", alpha=0.25, lw=0)
    ax.plot(mink[0], mink[1], color="0.25", lw=1.4, label="exact Minkowski sum")
    stand = _ellipse(case.normals.sum(axis=0), sum(case.shapes()), np.sqrt(2.0))
    ax.plot(stand[0], stand[1], color="C3", lw=2.0, label="eq. (10) ellipse (stand-in)")
    accepted = case.stand_in_value(case.wrench) < 2.0
    exact = case.in_cone_sum(case.wrench)
    ax.plot(*case.wrench, marker="*", ms=13, color="k", zorder=5, ls="none",
            label=f"w: eq. (10) {'accepts' if accepted else 'rejects'},"
            f" exact {'accepts' if exact else 'rejects'}")  # fmt: skip
    ax.plot(0.0, 0.0, marker="o", ms=4, color="k")
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.3)
    ax.set_xlabel("f_x [N]")
    ax.set_ylabel("f_y [N]")
    ax.set_title(case.title, fontsize=10)
    ax.legend(fontsize=6.5, loc="lower left")


def _rates(results_dir: Path) -> str:
    _, summary, name = load(results_dir)
    rows = summary[summary["label"].str.startswith("ellipsoid")]
    parts = [
        f"{r.label}: FP {100 * r.fp_rate:.1f} %, FN {100 * r.fn_rate:.1f} %"
        for r in rows.itertuples()
        if np.isfinite(r.fp_rate) and np.isfinite(r.fn_rate)
    ]
    return f"{name}, against socp: " + "; ".join(parts) if parts else ""


def main(results_dir: Path, out_dir: Path | None = None) -> Path | None:
    rates = _rates(results_dir)
    too_much, too_little = cases()
    fig, axes = plt.subplots(1, 2, figsize=(12.0, 6.0))
    _draw(axes[0], too_much, 2.6)
    axes[0].set_xlim(-2.2, 1.6)
    axes[0].set_ylim(-1.0, 2.6)
    inset = axes[0].inset_axes((0.62, 0.62, 0.36, 0.36))
    _draw(inset, too_much, 2.6)
    w = too_much.wrench
    inset.set_xlim(w[0] - 0.15, w[0] + 0.15)
    inset.set_ylim(w[1] - 0.15, w[1] + 0.15)
    inset.set_title("")
    inset.set_xlabel("")
    inset.set_ylabel("")
    inset.tick_params(labelsize=6)
    inset.get_legend().remove()
    _draw(axes[1], too_little, 2.6)
    axes[1].set_xlim(-1.6, 1.6)
    axes[1].set_ylim(-0.3, 2.9)
    fig.suptitle("Seed Fig. 8 in 2-D: the eq. (10) ellipse contains the Minkowski sum of the"
                 " contact ellipses and can err both ways against the cones\n" + rates,
                 fontsize=9)  # fmt: skip
    return save(fig, out_dir or Path(results_dir) / "figures", "ellipsoid_sum")


if __name__ == "__main__":
    cli(main, __doc__)
