"""Metrics of the report and properties of the generated datasets."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from graspbench.harness.config import BoundaryDataset, RandomDataset, TimingConfig
from graspbench.harness.datasets import boundary_cases, random_cases, sample_surface
from graspbench.harness.report import add_labels, build_report, summarize
from graspbench.harness.results import normalise
from graspbench.methods import evaluate


def _frame() -> pd.DataFrame:
    exact = [True, True, False, False, False]
    s_star = [0.5, 0.1, -0.2, float("-inf"), -1.0]
    rows = []
    for i, (e, s) in enumerate(zip(exact, s_star, strict=True)):
        base = {"case": f"c{i}", "exact_force_closure": e, "exact_margin": s, "m": 3 + i % 2,
                "mu": 0.5, "model": "point", "source": "primitive"}  # fmt: skip
        rows.append({**base, "method": "fast", "settings": '{"k":4}', "status": "optimal",
                     "force_closure": [True, False, True, False, False][i],
                     "margin": [2.0, -0.1, 0.3, -5.0, -3.0][i], "time_s": 1e-4})  # fmt: skip
        rows.append({**base, "method": "fast", "settings": '{"k":8}', "status": "optimal",
                     "force_closure": e, "margin": s, "time_s": 2e-4})  # fmt: skip
        refused = i == 4
        rows.append({**base, "method": "slow", "settings": "{}",
                     "status": "refused" if refused else "optimal",
                     "force_closure": None if refused else e, "margin": np.nan if refused else s,
                     "time_s": np.nan if refused else 1e-2})  # fmt: skip
    return normalise(pd.DataFrame(rows))


def test_accuracy_fp_fn_and_failures() -> None:
    timing = TimingConfig(time_limit=1.0, shift=1e-5)
    table = summarize(_frame(), timing).set_index("label")
    assert list(table.index) == ["fast k=4", "fast k=8", "slow"]
    k4 = table.loc["fast k=4"]
    assert k4["accuracy"] == pytest.approx(3 / 5)
    assert k4["fp_rate"] == pytest.approx(1 / 3) and k4["fp"] == 1  # unsafe: c2
    assert k4["fn_rate"] == pytest.approx(1 / 2) and k4["fn"] == 1
    slow = table.loc["slow"]
    assert slow["answered"] == 4 and slow["failures"] == 1 and slow["accuracy"] == 1.0
    assert table.loc["fast k=8", "rho"] == pytest.approx(1.0)  # -inf ranks lowest
    # shifted geometric mean: the refused row is charged at the time limit
    expected = math.exp((4 * math.log(1e-2 + 1e-5) + math.log(1.0 + 1e-5)) / 5) - 1e-5
    assert slow["sgm_s"] == pytest.approx(expected)
    assert table.loc["fast k=4", "sgm_ratio"] == pytest.approx(1.0)
    assert slow["sgm_ratio"] == pytest.approx(expected / 1e-4, rel=1e-3)


def test_report_has_one_title_per_table() -> None:
    text = build_report(_frame(), TimingConfig(), "unit")
    assert text.count("## Summary") == 1 and "## Failures" in text
    assert "| slow | refused | 1 |" in text
    # every rate with its 95 % Wilson interval: 3 of 5, 1 of 3, 1 of 2
    assert "| fast k=4 | 60.0% [23.1, 88.2] | 33.3% [6.1, 79.2] | 50.0% [9.5, 90.5] |" in text


def test_wilson_interval_matches_the_textbook_values() -> None:
    from graspbench.harness.report import wilson

    lo, hi = wilson(0, 300)  # "0 %" from 300 cases: anything up to 1.26 %
    assert lo == pytest.approx(0.0, abs=1e-12) and hi == pytest.approx(0.012643, abs=1e-6)
    assert wilson(15, 300) == pytest.approx((0.030532, 0.080847), abs=1e-6)
    assert wilson(300, 300)[1] == 1.0 and wilson(300, 300)[0] == pytest.approx(
        1 - 0.012643, abs=1e-6
    )
    assert all(x != x for x in wilson(0, 0))


def test_labels_show_only_the_swept_options() -> None:
    labels = add_labels(_frame())["label"].unique().tolist()
    assert labels == ["fast k=4", "fast k=8", "slow"]


@pytest.mark.parametrize("shape", ["sphere", "box", "cylinder", "capsule", "torus", "annulus",
                                   "icosphere", "cone"])  # fmt: skip
def test_surface_samples_have_unit_inward_normals(shape: str) -> None:
    p, n = sample_surface(shape, 400, 0.05, np.random.default_rng(0))
    assert p.shape == n.shape == (400, 3)
    assert np.allclose(np.linalg.norm(n, axis=1), 1.0)
    # a step along the inward normal lands inside the shape: closer to the centroid on average
    inside = np.linalg.norm(p + 1e-3 * n, axis=1) < np.linalg.norm(p, axis=1)
    assert inside.mean() > 0.7
    if shape == "sphere":
        assert np.allclose(np.linalg.norm(p, axis=1), 0.05)
        assert np.allclose(n, -p / 0.05)


def test_random_cases_are_reproducible_and_prefix_stable() -> None:
    a = random_cases(RandomDataset(kind="random", n=5), seed=3)
    b = random_cases(RandomDataset(kind="random", n=8), seed=3)
    assert [c.fingerprint for c in a] == [c.fingerprint for c in b[:5]]
    c = random_cases(RandomDataset(kind="random", n=5), seed=4)
    assert a[0].fingerprint != c[0].fingerprint


def test_boundary_cases_straddle_the_exact_boundary() -> None:
    cases = boundary_cases(BoundaryDataset(kind="boundary", n=3, deltas=[0.02]), seed=1)
    assert len(cases) == 6
    for case in cases:
        mu_star = case.descriptors["mu_star"]
        above = case.descriptors["side"] == "above"
        assert float(case.contacts.friction[0]) == pytest.approx(
            mu_star * (1.02 if above else 0.98)
        )
        q = evaluate(case.contacts, "socp")
        assert q.force_closure is above
        assert abs(q.margin) >= 1e-4  # min_margin: a sharp boundary, not solver noise


def test_report_cli_needs_a_results_table(tmp_path: Path) -> None:
    from graspbench.cli import main

    assert main(["report", str(tmp_path)]) == 2


def test_results_round_trip_keeps_inf_and_missing_verdicts(tmp_path: Path) -> None:
    from graspbench.harness.results import ResultsStore, read_results

    store = ResultsStore(tmp_path, every_rows=1000)
    store.add({"case": "b", "method": "x", "settings": "{}", "force_closure": None,
               "margin": np.nan, "status": "refused", "exact_margin": float("-inf")})  # fmt: skip
    store.add({"case": "a", "method": "x", "settings": "{}", "force_closure": True,
               "margin": 0.5, "status": "optimal", "exact_margin": 0.25})  # fmt: skip
    assert not (tmp_path / "results.csv").exists()  # not yet checkpointed
    store.flush()
    for table in (read_results(tmp_path), read_results(tmp_path / "results.parquet")):
        assert list(table["case"]) == ["a", "b"]
        assert table["exact_margin"].iloc[1] == float("-inf")
        assert bool(table["force_closure"].iloc[0]) is True
        assert table["force_closure"].isna().iloc[1]
        assert table["status"].iloc[1] == "refused"
    assert not list(tmp_path.glob(".*.tmp"))  # no temporary file left behind


def test_small_rates_and_bounds_keep_their_digits() -> None:
    from graspbench.harness.report import rate_cell

    # 0 of 10,000: the upper bound is 0.038 %, which one decimal would print as a zero
    assert rate_cell(0, 10_000) == "0.0% [0.0, 0.038]"
    assert rate_cell(10_000, 10_000) == "100.0% [99.962, 100.0]"
    assert rate_cell(2, 10_000) == "0.02% [0.0055, 0.073]"
    assert rate_cell(0, 300) == "0.0% [0.0, 1.3]"
    assert rate_cell(0, 0) == "-"


def test_average_ranks_are_scipys_with_ties_and_infinities():
    from scipy.stats import rankdata

    from graspbench.harness.report import _average_ranks

    rng = np.random.default_rng(4)
    x = np.r_[rng.integers(0, 5, 30).astype(float), -np.inf, -np.inf, np.inf, 0.5]
    assert _average_ranks(x).tolist() == rankdata(x).tolist()
    assert _average_ranks(np.array([3.0, 1.0, 3.0])).tolist() == [2.5, 1.0, 2.5]
