"""Ellipsoidal approximation of the friction cones (the seed's eq. (9)-(10)).

Harada, Tsuji, Nagata, Yamanobe, Maruyama, Nakamura & Kawai, *Grasp Planning for a Humanoid
Hand*, in *The Future of Humanoid Robots* (InTech, 2012), section 3.3.2, eq. (9)-(10), read as
``DESIGN.md`` fixes it. Each contact's friction cone is replaced by one ellipsoid of forces

    (f_i - fmax n_i)^T A_i (f_i - fmax n_i) <= 1,   A_i = U_i diag(1/a_t^2, 1/a_t^2, 1/a_n^2) U_i^T

with ``U_i = [t1 t2 n_i]`` (the contact frame), tangential semi-axis ``a_t = c_t mu_i fmax``
(``tangential`` = c_t, 1/sqrt(2) in the seed) and normal semi-axis ``a_n = alpha fmax``. The
set ``{x : sum_i x_i^T A_i x_i <= m}``, mapped by the grasp matrix
``G = [I ... I; gamma [p_i - c]x ...]`` (6 x 3m), is the wrench ellipsoid

    f(w) = (w - fmax G N)^T (G A^-1 G^T)^-1 (w - fmax G N) <= m,     margin = m - f(w) - delta_f

(``delta_f`` = ``threshold``). ``w`` is the wrench the contacts must produce: zero for force
closure, ``-wrench`` to resist an external ``wrench``. Only ``A^-1 = U diag(a_t^2, a_t^2, a_n^2)
U^T`` is ever formed, so a frictionless contact (a_t = 0) is a flat ellipsoid along its normal.
``G A^-1 G^T = H H^T`` with ``H`` the grasp matrix over the contact frames with its columns scaled
by the semi-axes, and ``f = |L^-1 d|^2`` with ``L`` its Cholesky factor.

Options (``evaluate(cs, "ellipsoid", **options)``; the batch form takes the same):

- ``alpha`` (1/sqrt(2)): normal semi-axis over fmax. The seed leaves it open; the authors' code
  uses fmax/sqrt(2) (its E1 below). 0.5 is the other documented setting (an earlier default
  here). ``tangential`` (1/sqrt(2)): c_t;
- ``fmax`` [N] (None: the contact set's ``fmax``): the ellipsoid centres and scale;
- ``threshold`` (0.0): delta_f, so that by default the margin is positive iff ``w`` lies strictly
  inside the wrench ellipsoid;
- ``wrench`` (None = zero): (6,) external wrench on the object, force [N] and torque [N m] about
  ``center`` (torque rows are scaled by gamma here), e.g. gravity ``(0, 0, -m_obj g, 0, 0, 0)``;
- ``variant`` ("one"): "two" for the authors' plugin (below); ``rule`` ("all") only with
  variant two.

``extras``: ``f_value`` (f(w); nan when rank deficient) and ``rank6`` for variant one; for
variant two ``combination`` (the choice, 1 = E1 or 2 = E2 per contact, that decided the
verdict: the largest f under "all", the smallest under "any"), ``outside`` (how many of the 2^m
choices have the wrench outside) and ``rule``.

Facts worth knowing (measured, not assumed):

- The ellipsoid lies inside the exact cone iff ``alpha^2 + c_t^2 <= 1``, whatever mu
  (``tests/test_ellipsoid.py``): at alpha = 0.5 strictly inside (0.75); at the default 1/sqrt(2)
  exactly inscribed (1.0: it touches the cone along a circle). Either way the set
  ``sum_i x_i^T A_i x_i <= m`` contains more than the product of the ellipsoids, so the test can
  err both ways against the exact ``socp`` (``paper_figs/fig_ellipsoid_sum.py`` draws why).
  Measured against ``socp`` (false positives among the grasps that are not force closure, false
  negatives among those that are; 95 % Wilson intervals; ``results/*/report.md``):

  - alpha = 1/sqrt(2), the default: FP 3.5 % [1.5, 7.9] in fc_compare, 3.2 % [2.8, 3.6] in
    fc_large, 7.4 % [4.4, 12.0] in ellipsoid_params; FN 28.7 % [22.2, 36.2], 13.5 % [12.9,
    14.2], 28.5 % [23.5, 34.2];
  - alpha = 0.5: FP 0.0 % [0.0, 2.6] (fc_compare), 0.53 % [0.09, 2.9] (ellipsoid_params); FN
    52.2 % [44.5, 59.9], 56.3 % [50.3, 62.1];
  - variant two, rule "all" (the plugin): FP 2.1 % [0.7, 6.0], 3.0 % [2.6, 3.3], 6.3 % [3.6,
    10.7]; FN 29.9 % [23.3, 37.5], 15.9 % [15.2, 16.6], 30.4 % [25.2, 36.1] (same order);
  - variant two, rule "any": FP 84.6 % [77.8, 89.6] (fc_compare), 100 % [98.0, 100.0]
    (ellipsoid_params), FN 0.0 %: its all-E2 choice puts every ellipsoid through the cone's
    apex, so ``f_c(0) <= m`` for it on every grasp.

  fc_compare: 300 cases (60 of them either side of the exact boundary in mu); ellipsoid_params:
  460 (160 boundary); fc_large: 20,000 random grasps. Even inscribed ellipsoids claim closure
  that the exact test rejects on about 3 % of random grasps.
- Rank G < 6 (over the wrench basis of ``DESIGN.md``: the normal alone for mu = 0) is never force
  closure: status ``"rank_deficient"``, margin 0.0. The rank is certified from the Cholesky factor
  when G is well conditioned and decided by the SVD of G (as :func:`graspbench.wrench.grasp_rank`)
  otherwise; no pseudo-inverse is used. This holds for every m: one or two point contacts are
  always rank deficient, two soft fingers may pass.
- Soft finger: 4 x 4 ellipsoids over ``(f, tau_n)`` centred at ``(fmax n_i, 0)`` with a torsion
  semi-axis ``a_tau = c_t mu_t fmax`` [N m] (by analogy with the tangential one; the seed has no
  soft finger) and the torsion column ``gamma [0; n_i]`` in G. Inside the 4-D cone under the same
  condition ``alpha^2 + c_t^2 <= 1``.

``variant="two"`` is the authors' public plugin (kensuke-harada/graspPlugin,
Grasp/ForceClosureTest.cpp, ``forceClosureTestEllipsoid``; facts only, restated from its control
flow). Its matrices hold inverse squared semi-axes, ``diag(1/(mu fmax)^2/(1 - esize),
1/(mu fmax)^2/(1 - esize), 1/fmax^2/esize)`` with ``esize = 0.5`` and ``diag(1/fmax^2, 1/fmax^2,
1/(fmax/2)^2)``, so two ellipsoids per contact:

- E1: semi-axes ``(mu fmax/sqrt 2, mu fmax/sqrt 2, fmax/sqrt 2)`` centred at ``fmax n_i``
  (variant one at alpha = c_t = 1/sqrt 2);
- E2: semi-axes ``(fmax, fmax, fmax/2)`` centred at ``fmax n_i / 2``.

For each of the 2^m choices c of one ellipsoid per contact it evaluates eq. (10),
``f_c(w) = d_c^T (G A_c^-1 G^T)^+ d_c``, and compares it with m. Its running value starts at
1000; a choice with ``f_c >= m`` makes it negative, and once negative an inside choice can no
longer raise it (``if (ming < temp || ming > 0) ming = temp`` for outside choices, ``if (temp <
ming) ming = temp`` with ``temp > 0`` for inside ones). So a grasp passes only if EVERY choice
contains the wrench: ``rule="all"`` (the default) is the plugin as written, with margin
``min_c (m - f_c(w)) - threshold``. ``rule="any"`` (pass if one choice contains it, margin
``max_c (m - f_c(w)) - threshold``) is the union reading of the seed's "multiple ellipsoids"
(section 3.3.2), a reading and not the authors' code; it claims closure that the exact test
rejects far more often (``results/fc_compare/report.md``), so it is labelled unsafe.

Where this restatement and the plugin part ways, on purpose:

- The plugin's magnitude is a heuristic point-to-ellipse distance
  (``EvaluateEllipsePointDistance*``) and its planner accepts a value above 0.01; here the
  margin keeps eq. (10)'s unit, ``m - f_c``, and ``threshold`` applies to that. The verdict at
  ``threshold=0`` is the plugin's sign.
- The plugin inverts ``G A_c^-1 G^T`` by a pseudo-inverse (tolerance 1e-10), which would let a
  rank-deficient grasp pass; here rank G < 6 is never force closure (``DESIGN.md``).
- The plugin's planner accepts grasps of fewer than 3 contacts without any test (a shortcut for
  grippers). That is a planner rule (``graspbench.planner``), not this check's: here every grasp
  is tested, and m < 3 point contacts are rank deficient.

The plugin's soft-finger version (``forceClosureTestEllipsoidSoftFinger``) is ``model="soft"``
with variant two: 4 x 4 ellipsoids with the torsion column ``gamma [0; n_i]``, torsion semi-axes
``mu fmax en_i / sqrt 2`` (E1) and ``fmax en_i`` (E2), centred at zero torsion; ``en_i`` is the
contact set's ``torsional_friction`` [m]. The plugin's planner calls the point version with
mu = 0.5, fmax = 5 N, torque scale 5 [1/m] and threshold 0.01 (its 1000-grasp comparison used
torque scale 200): set those on the ContactSet (``friction``, ``fmax``, ``torque_scale``) and
here (``threshold``). E2 reaches the cone's apex (its normal extent is ``[0, fmax]``) with a
mu-independent tangential semi-axis ``fmax``, so on its own it leaves the cone near the apex for
every mu, and at its equator for every mu < 2; it also uses tangential force at frictionless
contacts. The 2^m choices limit it to m <= 20 contacts (:data:`MAX_COMBINATIONS`); beyond, it
raises :class:`graspbench.ProblemTooLarge`. The batch form works through its grasps in chunks
of at most 2^18 combinations where the rank is not certified; the others are evaluated by one
compiled kernel (:mod:`graspbench.methods._jit_ellipsoid_two`).
"""

from __future__ import annotations

import math
from functools import lru_cache
from itertools import product
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import blas, lapack

from graspbench.contacts import ContactBatch, ContactSet
from graspbench.exceptions import OptionError, ProblemTooLarge
from graspbench.methods import MethodSpec
from graspbench.methods._common import check_choice, check_float
from graspbench.methods._linalg import SKEW as _SKEW
from graspbench.quality import OPTIMAL, RANK_DEFICIENT, Quality
from graspbench.wrench import RANK_TOL

FloatArray = NDArray[np.float64]

_EYE3 = np.eye(3)
_EYE6 = np.eye(6)
#: a rank-6 certificate needs sigma_min / sigma_max of G above RANK_TOL with this safety factor
_CERTIFY = 1e3 * RANK_TOL
#: variant two evaluates all 2^m combinations of the two ellipsoids: at most this many per grasp
MAX_COMBINATIONS = 2**20
_BATCH_SYSTEMS = 2**18  # 6 x 6 systems held at once by the batch form of variant two
_TANGENTIAL = 1.0 / math.sqrt(2.0)
_ALPHA = 1.0 / math.sqrt(2.0)
#: the plugin's E1 and E2 per contact: (tangential over mu fmax, normal over fmax, centre over
#: fmax, torsion over mu fmax mu_t or fmax mu_t); E2's tangential axis does not scale with mu
_PLUGIN = ((_TANGENTIAL, _TANGENTIAL, 1.0, _TANGENTIAL), (1.0, 0.5, 0.5, 1.0))
RULES = ("all", "any")
_PLUGIN_ARRAY = np.array(_PLUGIN)
_PLUGIN_ARRAY.setflags(write=False)
_DEFAULTS = (_ALPHA, _TANGENTIAL, 0.0)  # alpha, tangential, threshold
# stand-ins of absent inputs for the compiled kernel, read-only like a batch's own arrays (one
# compiled signature for every call)
_NO_TORSION = np.zeros((0, 0))
_NO_WRENCH = np.zeros(6)
_NO_TORSION.setflags(write=False)
_NO_WRENCH.setflags(write=False)


def _frame_wrenches(
    positions: FloatArray, frames: FloatArray, center: FloatArray, gamma: FloatArray
) -> FloatArray:
    """(b, m, 6, 3) wrenches ``[u; gamma (p - c) x u]`` of the frame columns ``u = t1, t2, n``.

    Parameters
    ----------
    positions : (b, m, 3) [m]; frames : (b, m, 3, 3) columns t1 t2 n; center : (b, 3) [m];
    gamma : (b,) torque scale [1/m].
    """
    b, m = positions.shape[:2]
    arms = (positions - center[:, None, :]) * gamma[:, None, None]
    wmap = np.empty((b, m, 6, 3))
    wmap[:, :, :3, :] = _EYE3
    wmap[:, :, 3:, :] = (arms @ _SKEW).reshape(b, m, 3, 3)
    return wmap @ frames


def _torsion_wrenches(normals: FloatArray, gamma: FloatArray) -> FloatArray:
    """(b, m, 6) torsion columns ``gamma [0; n_i]`` of soft fingers."""
    out = np.zeros((*normals.shape[:2], 6))
    out[:, :, 3:] = normals * gamma[:, None, None]
    return out


def _exact_rank6(g_unit: FloatArray) -> bool:
    """Rank 6 as :func:`graspbench.wrench.matrix_rank` decides it (fewer than 6 columns: no)."""
    s = np.linalg.svd(g_unit, compute_uv=False)
    return bool(s.size >= 6 and s[0] > 0 and s[5] > RANK_TOL * s[0])


def _svd_value(h: FloatArray, d: FloatArray) -> float:
    """``d^T (H H^T)^-1 d`` through the SVD of H (for a rank-6 but ill-conditioned H)."""
    u, s, _ = np.linalg.svd(h, full_matrices=False)
    return float(np.sum((u.T @ d / s) ** 2))


class _Problem:
    """The stacked data of eq. (10) for b grasps of m contacts (one or two ellipsoids each)."""

    def __init__(
        self,
        positions: FloatArray,
        normals: FloatArray,
        frames: FloatArray,
        center: FloatArray,
        gamma: FloatArray,
        friction: FloatArray,
        torsion: FloatArray | None,
        fmax: FloatArray,
        wrench: FloatArray | None,
    ) -> None:
        self.m = positions.shape[1]
        self.gu = _frame_wrenches(positions, frames, center, gamma)  # (b, m, 6, 3)
        self.fmax = fmax
        self.friction = friction
        self.target = np.zeros((len(gamma), 6))
        if wrench is not None:  # the contacts produce -wrench; torques scaled by gamma
            self.target[:, :3] = -wrench[:3]
            self.target[:, 3:] = -wrench[3:] * gamma[:, None]
        self.tc = None if torsion is None else _torsion_wrenches(normals, gamma)
        self.torsion = torsion

    def rows(self, sl: slice) -> _Problem:
        """The same problem for the grasps ``sl`` only (views, no copies)."""
        out = object.__new__(_Problem)
        out.m = self.m
        out.gu, out.fmax, out.friction = self.gu[sl], self.fmax[sl], self.friction[sl]
        out.target = self.target[sl]
        out.tc = None if self.tc is None else self.tc[sl]
        out.torsion = None if self.torsion is None else self.torsion[sl]
        return out

    def g_unit(self, k: int) -> FloatArray:
        """(6, 3m [+ m]) grasp matrix over the wrench basis of grasp k (zero unused columns)."""
        mask = np.ones((self.m, 3))
        mask[:, :2] = self.friction[k, :, None] > 0
        cols = (self.gu[k] * mask[:, None, :]).transpose(1, 0, 2).reshape(6, -1)
        if self.tc is not None and self.torsion is not None:
            cols = np.hstack([cols, (self.tc[k] * (self.torsion[k] > 0)[:, None]).T])
        return np.asarray(cols)

    def one(self, alpha: float, tangential: float) -> tuple[FloatArray, FloatArray]:
        """H (b, 6, k) and d (b, 6) of eq. (10): ``f = d^T (H H^T)^-1 d``."""
        b, m = self.friction.shape
        at = tangential * self.friction * self.fmax[:, None]  # (b, m)
        axes = np.empty((b, m, 3))
        axes[:, :, 0] = at
        axes[:, :, 1] = at
        axes[:, :, 2] = alpha * self.fmax[:, None]
        h = (self.gu * axes[:, :, None, :]).transpose(0, 2, 1, 3).reshape(b, 6, 3 * m)
        if self.tc is not None and self.torsion is not None:
            atau = tangential * self.torsion * self.fmax[:, None]
            h = np.concatenate([h, (self.tc * atau[:, :, None]).transpose(0, 2, 1)], axis=2)
        d = self.target - self.fmax[:, None] * self.gu[:, :, :, 2].sum(axis=1)
        return h, d

    def two(self) -> tuple[FloatArray, FloatArray, tuple[tuple[int, ...], ...]]:
        """Per-combination M (b, c, 6, 6) and d (b, c, 6) of the plugin's E1 and E2.

        Columns per contact and ellipsoid: the frame wrenches scaled by the semi-axes, and for
        soft fingers the torsion column ``gamma [0; n_i]`` scaled by the torsion semi-axis.
        """
        b, m = self.friction.shape
        fm = self.fmax[:, None]
        mu_fm = self.friction * fm
        soft = self.tc is not None and self.torsion is not None
        axes = np.empty((b, m, 2, 4 if soft else 3))
        for e, (tang, normal, _, tors) in enumerate(_PLUGIN):
            axes[:, :, e, :2] = (tang * (mu_fm if e == 0 else fm))[:, :, None]
            axes[:, :, e, 2] = normal * fm
            if soft:
                en = self.torsion * fm  # type: ignore[operator]
                axes[:, :, e, 3] = tors * (self.friction * en if e == 0 else en)
        basis = self.gu
        if soft:
            basis = np.concatenate([self.gu, self.tc[:, :, :, None]], axis=3)  # type: ignore[index]
        # per contact and ellipsoid: W U diag(axes^2) U^T W^T, (b, m, 2, 6, 6)
        hs = basis[:, :, None, :, :] * axes[:, :, :, None, :]
        per = hs @ hs.transpose(0, 1, 2, 4, 3)
        heights = np.array([_PLUGIN[0][2], _PLUGIN[1][2]])
        nw = self.gu[:, :, :, 2]  # (b, m, 6) wrench of each normal
        combos = tuple(product((0, 1), repeat=m))
        idx = np.array(combos, dtype=int)  # (c, m)
        # summed contact by contact: gathering all m terms at once held (b, c, m, 6, 6) floats
        # (5.8 GB at m = 20)
        m_mat = np.zeros((b, len(combos), 6, 6))
        for i in range(m):
            m_mat += per[:, i, idx[:, i]]
        centre = np.einsum("cm,bmk->bck", heights[idx], nw)  # (b, c, 6)
        d = self.target[:, None, :] - fm[:, :, None] * centre
        return m_mat, d, combos


def _problem_single(cs: ContactSet, fmax: float | None, wrench: FloatArray | None) -> _Problem:
    return _Problem(
        cs.positions[None],
        cs.normals[None],
        cs.frames[None],
        cs.center[None],
        np.array([cs.torque_scale]),
        cs.friction[None],
        None if cs.torsional_friction is None else cs.torsional_friction[None],
        np.array([cs.fmax if fmax is None else float(fmax)]),
        wrench,
    )


def _problem_batch(
    batch: ContactBatch,
    fmax: float | None,
    wrench: FloatArray | None,
    rows: NDArray[np.intp] | None = None,
) -> _Problem:
    """The stacked problem of a batch, or of its grasps ``rows`` only."""
    sel: Any = slice(None) if rows is None else rows
    tors = batch.torsional_friction
    fm = batch.fmax[sel] if fmax is None else np.full(len(batch.fmax[sel]), float(fmax))
    return _Problem(
        batch.positions[sel],
        batch.normals[sel],
        batch.frames[sel],
        batch.center[sel],
        batch.torque_scale[sel],
        batch.friction[sel],
        None if tors is None else tors[sel],
        fm,
        wrench,
    )


def _as_wrench(wrench: Any) -> FloatArray | None:
    return None if wrench is None else np.asarray(wrench, dtype=float)


@lru_cache(maxsize=64)
def _normal_columns(m: int) -> FloatArray:
    """(3m,) selector of the normal columns (every third, from the third) of ``G_unit``."""
    out = np.zeros(3 * m)
    out[2::3] = 1.0
    out.setflags(write=False)
    return out


def _single_one(
    cs: ContactSet, alpha: float, tangential: float, fm: float, wrench: FloatArray | None
) -> tuple[bool, float]:
    """(rank G = 6, f(w)) of one grasp, variant one, with as few numpy calls as possible.

    The same numbers as the batch form (:func:`_frame_free_one`), computed in wrench coordinates
    with torque scale 1: with ``D = diag(1, 1, 1, gamma, gamma, gamma)`` both ``G`` and ``d``
    are multiplied by D, so ``f = d^T (G A^-1 G^T)^-1 d`` does not depend on gamma, while the
    rank certificate below carries the factor ``min(gamma, 1/gamma)`` (the rank itself is
    gamma's, as :func:`graspbench.wrench.grasp_rank` takes it). The 6 x 6 system is solved by
    BLAS/LAPACK directly: ``M = H H^T`` (syrk), Cholesky ``M = R^T R``, ``f = |R^-T d|^2``;
    ``|R^-1|_F^2 = trace(M^-1)`` and ``trace(M)`` bound the extreme eigenvalues. Without an
    external wrench ``d = -fmax G N`` and the factor ``fmax^2`` is applied to the scalar.
    """
    m = cs.positions.shape[0]
    frames = cs.frames
    skew = ((cs.positions - cs.center) @ _SKEW).reshape(m, 3, 3)
    cols = np.empty((6, m, 3))  # wrenches [u; (p - c) x u] of u = t1, t2, n per contact
    cols[:3] = frames.transpose(1, 0, 2)
    np.matmul(skew, frames, out=cols[3:].transpose(1, 0, 2))
    g_one = cols.reshape(6, 3 * m)
    a_t = tangential * fm
    a_n = alpha * fm
    axes = cs.friction.repeat(3) * a_t
    axes[2::3] = a_n
    positive = [a_t * mu for mu in cs.friction.tolist() if mu > 0]
    positive.append(a_n)
    d = g_one @ _normal_columns(m)  # G N
    scale = fm
    if cs.torsional_friction is not None:
        tors = np.zeros((6, m))
        tors[3:] = cs.normals.T
        g_one = np.hstack([g_one, tors])
        a_tau = a_t * cs.torsional_friction
        axes = np.concatenate([axes, a_tau])
        positive += [a for a in a_tau.tolist() if a > 0]
    if wrench is not None:  # d = w - fmax G N with w = -wrench
        d *= -fm
        d -= wrench
        scale = 1.0
    h = g_one * axes
    mat = blas.dsyrk(1.0, h)  # upper triangle of M = H H^T
    chol, info = lapack.dpotrf(mat, lower=0, clean=1)  # M = R^T R
    if info == 0:
        rinv, info = lapack.dtrtri(chol, lower=0)
        inv_flat = rinv.ravel(order="K")
        trace = mat[0, 0] + mat[1, 1] + mat[2, 2] + mat[3, 3] + mat[4, 4] + mat[5, 5]
        # sigma_min/sigma_max of G >= sqrt(lam_min/lam_max of M) * (smallest/largest semi-axis)
        # * min(gamma, 1/gamma)
        lam_ratio = 1.0 / (blas.ddot(inv_flat, inv_flat) * float(trace))
        gamma = cs.torque_scale
        bound = math.sqrt(lam_ratio) * min(positive) * min(gamma, 1.0 / gamma)
        if info == 0 and bound > _CERTIFY * max(positive):
            y = blas.dtrmv(rinv, d, trans=1)  # R^-T d
            return True, scale * scale * float(blas.ddot(y, y))
    g_unit = g_one * (axes > 0)
    g_unit[3:] *= cs.torque_scale
    if not _exact_rank6(g_unit):
        return False, math.nan
    return True, _svd_value(h, d * scale)


def _run(
    cs: ContactSet,
    *,
    alpha: float = _ALPHA,
    tangential: float = _TANGENTIAL,
    fmax: float | None = None,
    threshold: float = 0.0,
    wrench: Any = None,
    variant: str = "one",
    rule: str = "all",
) -> Quality:
    """Eq. (10) on one contact set; see the module docstring for every option."""
    m = cs.positions.shape[0]
    fm = cs.fmax if fmax is None else float(fmax)
    if variant == "one":
        rank6, value = _single_one(cs, alpha, tangential, fm, _as_wrench(wrench))
        extras: dict[str, Any] = {"f_value": value, "rank6": rank6}
    else:
        fc, margin, statuses, deciding, outside = _two(
            _problem_single(cs, fm, _as_wrench(wrench)), threshold, rule
        )
        if statuses[0] == RANK_DEFICIENT:
            return Quality(False, 0.0, status=RANK_DEFICIENT, extras={"rank6": False})
        extras = {
            "combination": tuple(1 + c for c in deciding[0]),
            "outside": int(outside[0]),
            "rule": rule,
        }
        return Quality(bool(fc[0]), float(margin[0]), extras=extras)
    if not rank6:
        return Quality(False, 0.0, status=RANK_DEFICIENT, extras=extras)
    margin = m - value - threshold
    return Quality(margin > 0.0, margin, status=OPTIMAL, extras=extras)


def _finish(
    m: int, rank6: NDArray[np.bool_], values: FloatArray, threshold: float
) -> tuple[NDArray[np.bool_], FloatArray, list[str]]:
    margin = np.where(rank6, m - values - threshold, 0.0)
    statuses = [OPTIMAL] * rank6.size  # one list, then the few rank-deficient grasps
    for k in np.flatnonzero(~rank6).tolist():
        statuses[k] = RANK_DEFICIENT
    return margin > 0.0, margin, statuses


def _solve_values(m_mat: FloatArray, d: FloatArray, ok: NDArray[np.bool_]) -> FloatArray:
    """``d^T M^-1 d`` over stacked (..., 6, 6) systems; entries where ``ok`` is False are nan."""
    safe = np.where(ok[..., None, None], m_mat, _EYE6)
    x = np.linalg.solve(safe, d[..., None])[..., 0]
    return np.where(ok, np.einsum("...i,...i->...", x, d), np.nan)


def _check_combinations(m: int) -> None:
    if 2**m > MAX_COMBINATIONS:
        raise ProblemTooLarge(
            f"ellipsoid variant='two': {m} contacts give 2^{m} = {2**m:,}"
            f" ellipsoid combinations per grasp, above {MAX_COMBINATIONS:,} (m <= 20; m = 20 takes"
            " about 6 s and 1 GB); use variant='one' (one ellipsoid per contact, no limit)"
        )


def _two_batch(
    batch: ContactBatch, fmax: float | None, wrench: FloatArray | None, threshold: float, rule: str
) -> tuple[NDArray[np.bool_], FloatArray, list[str]]:
    """Variant two of a batch: the compiled kernel, and the numpy form where rank 6 is unproved.

    :func:`graspbench.methods._jit_ellipsoid_two.ellipsoid_two` evaluates the 2^m choices of
    every grasp whose rank 6 it certifies; the others go to :func:`_two` (the SVD decides).
    """
    from graspbench.methods._jit_ellipsoid_two import ellipsoid_two

    m = batch.m
    _check_combinations(m)
    b = len(batch)
    fm = batch.fmax if fmax is None else np.full(b, float(fmax))
    tors = batch.torsional_friction
    rank6 = np.empty(b, dtype=bool)
    values = np.empty(b)
    pick = np.empty(b, dtype=np.int64)
    outside = np.empty(b, dtype=np.int64)
    ellipsoid_two(
        batch.positions,
        batch.frames,
        batch.center,
        batch.torque_scale,
        batch.friction,
        np.zeros((b, m)) if tors is None else np.array(tors),
        tors is not None,
        np.array(fm, dtype=float),
        _PLUGIN_ARRAY,
        _NO_WRENCH if wrench is None else _readonly(wrench),
        wrench is not None,
        rule == "all",
        _CERTIFY,
        rank6,
        values,
        pick,
        outside,
    )
    fc, margin, statuses = _finish(m, rank6, values, threshold)
    rest = np.flatnonzero(~rank6)
    if rest.size:
        fc_r, margin_r, statuses_r, _, _ = _two(
            _problem_batch(batch, fmax, wrench, rest), threshold, rule
        )
        fc[rest], margin[rest] = fc_r, margin_r
        for j, k in enumerate(rest.tolist()):
            statuses[k] = statuses_r[j]
    return fc, margin, statuses


def _two(
    prob: _Problem, threshold: float, rule: str
) -> tuple[NDArray[np.bool_], FloatArray, list[str], list[tuple[int, ...]], NDArray[np.int_]]:
    """Variant two over the stacked grasps: all (or, by ``rule``, one) of the 2^m combinations.

    Returns force closure, margin and status per grasp, the deciding combination (0 = E1,
    1 = E2 per contact) and how many combinations have the wrench outside (``f_c >= m``).
    """
    _check_combinations(prob.m)
    b = prob.friction.shape[0]
    per_chunk = max(1, _BATCH_SYSTEMS // 2**prob.m)
    if b > per_chunk:  # bounded memory: (chunk, 2^m, 6, 6) systems at a time
        starts = range(0, b, per_chunk)
        parts = [_two(prob.rows(slice(i, i + per_chunk)), threshold, rule) for i in starts]
        return (
            np.concatenate([p[0] for p in parts]),
            np.concatenate([p[1] for p in parts]),
            [x for p in parts for x in p[2]],
            [x for p in parts for x in p[3]],
            np.concatenate([p[4] for p in parts]),
        )
    m_mat, d, combos = prob.two()
    b = m_mat.shape[0]
    rank6 = np.array([_exact_rank6(prob.g_unit(k)) for k in range(b)], dtype=bool)
    # each combination's M is positive definite where rank G = 6 (E2 adds tangential columns)
    values = _solve_values(m_mat, d, np.broadcast_to(rank6[:, None], m_mat.shape[:2]))
    outside = np.sum(values >= prob.m, axis=1)
    if rule == "all":  # the plugin: the worst combination decides
        pick = np.argmax(np.where(np.isnan(values), -np.inf, values), axis=1)
    else:  # the union reading: the best combination decides
        pick = np.argmin(np.where(np.isnan(values), np.inf, values), axis=1)
    fc, margin, statuses = _finish(prob.m, rank6, values[np.arange(b), pick], threshold)
    return fc, margin, statuses, [combos[i] for i in pick.tolist()], outside


def _readonly(values: FloatArray) -> FloatArray:
    out = np.array(values, dtype=float)
    out.setflags(write=False)
    return out


def _frame_free_one(
    batch: Any,
    fm: FloatArray,
    alpha: float,
    tangential: float,
    wrench: FloatArray | None,
) -> tuple[NDArray[np.bool_], FloatArray]:
    """Rank-6 certificates and f(w) of variant one for a batch, without contact frames.

    ``A_i^-1 = a_t^2 I + (a_n^2 - a_t^2) n_i n_i^T``, so with the wrench map ``W_i = [I; S_i]``
    (``S_i = [r_i]x``, ``r_i = gamma (p_i - c)``) and ``u_i = W_i n_i = [n_i; r_i x n_i]``,

        M = sum_i a_t,i^2 W_i W_i^T + (a_n^2 - a_t,i^2) u_i u_i^T

    (soft fingers add ``a_tau,i^2 t_i t_i^T`` with ``t_i = [0; gamma n_i]``), with ``W_i W_i^T =
    [[I, -S_i], [S_i, |r_i|^2 I - r_i r_i^T]]``, solved by Cholesky per grasp in one compiled
    pass (:func:`graspbench.methods._jit_ellipsoid.ellipsoid_one`). The same numbers as the
    single form up to rounding (``tests/test_ellipsoid.py``: 1e-10). Rank certificate:
    ``1 / (trace(M) trace(M^-1))`` bounds lam_min / lam_max from below, and sigma_min /
    sigma_max of G_unit >= sqrt(lam_min / lam_max) times the ratio of the extreme positive
    semi-axes (an inaccurate inverse of a nearly singular M is large, so it never certifies);
    the caller decides the rest with the SVD of G.
    """
    from graspbench.methods._jit_ellipsoid import ellipsoid_one

    b = len(batch)
    tors = batch.torsional_friction
    rank6 = np.empty(b, dtype=bool)
    values = np.empty(b)
    ellipsoid_one(
        batch.positions,
        batch.normals,
        batch.center,
        batch.torque_scale,
        batch.friction,
        _NO_TORSION if tors is None else tors,
        tors is not None,
        np.array(fm, dtype=float),
        float(alpha),
        float(tangential),
        _NO_WRENCH if wrench is None else _readonly(wrench),
        wrench is not None,
        _CERTIFY,
        rank6,
        values,
    )
    return rank6, values


def _batch(
    batch: ContactBatch,
    *,
    alpha: float = _ALPHA,
    tangential: float = _TANGENTIAL,
    fmax: float | None = None,
    threshold: float = 0.0,
    wrench: Any = None,
    variant: str = "one",
    rule: str = "all",
) -> tuple[NDArray[np.bool_], FloatArray, list[str]]:
    """Vectorised eq. (10) over a :class:`ContactBatch` (same m and model throughout).

    Returns
    -------
    force_closure : (b,); margin : (b,); statuses : b status strings.
    """
    m = batch.m
    if variant == "two":
        return _two_batch(batch, fmax, _as_wrench(wrench), threshold, rule)
    fm = batch.fmax if fmax is None else np.full(len(batch), float(fmax))
    w = _as_wrench(wrench)
    rank6, values = _frame_free_one(batch, fm, alpha, tangential, w)
    rest = np.flatnonzero(~rank6)
    if rest.size:  # not certified (ill-conditioned or rank deficient): decide the rank exactly
        prob = _problem_batch(batch, fmax, _as_wrench(wrench), rest)
        h, d = prob.one(alpha, tangential)
        for j, k in enumerate(rest.tolist()):
            if _exact_rank6(prob.g_unit(j)):
                rank6[k] = True
                values[k] = _svd_value(h[j], d[j])
    return _finish(m, rank6, values, threshold)


def _check(options: dict[str, Any]) -> None:
    if (
        options["wrench"] is None
        and options["fmax"] is None
        and options["variant"] == "one"
        and options["rule"] == "all"
        and (options["alpha"], options["tangential"], options["threshold"]) == _DEFAULTS
    ):
        return  # the defaults themselves (the common call): nothing to check
    check_float(options, "alpha", minimum=0.0, strict=True)
    check_float(options, "tangential", minimum=0.0, strict=True)
    check_float(options, "fmax", minimum=0.0, strict=True, allow_none=True)
    check_float(options, "threshold", minimum=0.0)
    check_choice(options, "variant", ("one", "two"))
    for name in ("alpha", "tangential", "fmax", "threshold"):
        value = options[name]
        if value is not None and not math.isfinite(value):
            raise OptionError(f"{name}: {value!r} must be finite")
    wrench = options["wrench"]
    if wrench is not None:
        try:
            arr = np.asarray(wrench, dtype=float)
        except (TypeError, ValueError) as error:
            raise OptionError(f"wrench: {wrench!r} cannot be read as 6 numbers") from error
        if arr.shape != (6,) or not np.all(np.isfinite(arr)):
            raise OptionError(
                f"wrench: expected 6 finite numbers (force [N], torque [N m]), got {wrench!r}"
            )
    check_choice(options, "rule", RULES)
    if options["variant"] == "one":
        if options["rule"] != "all":
            raise OptionError(
                f"rule: {options['rule']!r} is only meaningful with variant='two' (the plugin's"
                " 2^m ellipsoid combinations)"
            )
    elif options["alpha"] != _ALPHA or options["tangential"] != _TANGENTIAL:
        raise OptionError(
            "alpha, tangential: variant='two' uses the plugin's fixed semi-axes; leave them"
            f" at their defaults (got alpha={options['alpha']!r},"
            f" tangential={options['tangential']!r})"
        )


SPEC = MethodSpec(
    name="ellipsoid",
    family="approximate",
    cones="ellipsoid",
    margin="m - f(w) - threshold: room left inside the seed's wrench ellipsoid, eq. (10), one"
    " ellipsoid per contact (alpha = normal axis / fmax). variant=two, the authors' plugin: E1"
    " (mu fmax/sqrt2, mu fmax/sqrt2, fmax/sqrt2) at fmax n and E2 (fmax, fmax, fmax/2) at"
    " fmax n/2 per contact; rule=all (the plugin as written): min over the 2^m choices, every"
    " choice must contain w; rule=any (a union reading, not the plugin; unsafe): max",
    reference="Harada et al. 2012, Grasp Planning for a Humanoid Hand, eq. (9)-(10);"
    " variant two: the authors' graspPlugin ForceClosureTest",
    run=_run,
    options={
        "alpha": _ALPHA,
        "tangential": _TANGENTIAL,
        "fmax": None,
        "threshold": 0.0,
        "wrench": None,
        "variant": "one",
        "rule": "all",
    },
    check_options=_check,
    batch=_batch,
)
