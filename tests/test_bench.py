"""`graspbench bench` runs end to end on a tiny setting (no timing asserts: structure only)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import graspbench as gb
from graspbench.bench import (
    batch_throughput,
    run_bench,
    socp_comparison,
    socp_cvxpy_cached,
    socp_cvxpy_fresh,
    sphere_grasps,
    wilson,
)
from graspbench.cli import main


def test_sphere_grasps_are_seeded_and_on_the_sphere():
    a = sphere_grasps(4, 3, seed=2)
    b = sphere_grasps(4, 3, seed=2)
    assert all(np.array_equal(x.positions, y.positions) for x, y in zip(a, b, strict=True))
    assert np.allclose(np.linalg.norm(a[0].positions, axis=1), 0.05)


def test_cvxpy_formulations_match_clarabel_api():
    for cs in sphere_grasps(4, 5, seed=3):
        s = gb.evaluate(cs, "socp").extras["s_star"]
        if np.isfinite(s):
            assert socp_cvxpy_fresh(cs) == pytest.approx(s, abs=1e-6)
            assert socp_cvxpy_cached(cs) == pytest.approx(s, abs=1e-6)


def test_infeasible_grasps_agree_across_formulations():
    grasps = sphere_grasps(1, 3, seed=0)  # one contact: never an internal force
    out = socp_comparison(grasps, repeats=1, budget=0.05)
    assert out["infeasible"] == 3 and out["grasps"] == 3
    assert out["max_s_gap"] == 0.0
    assert socp_cvxpy_fresh(grasps[0]) == float("-inf")


def test_run_bench_structure():
    out = run_bench(
        methods=["ellipsoid", "socp"],
        sizes=[3],
        grasps=2,
        repeats=1,
        budget=0.05,
        min_time=0.0,
        batch_size=50,
        exact_batch_size=40,  # the exact checks' batch part too: structure, not throughput
    )
    cell = out["methods"]["ellipsoid"]["3"]
    assert cell["calls"] >= 1 and cell["median_us"] > 0
    assert out["ellipsoid_batch"]["batch"] == 50 and out["ellipsoid_batch"]["grasps_per_s"] > 0
    assert out["socp_vs_cvxpy"]["ratio_new"] > 0
    assert out["socp_vs_cvxpy"]["max_s_gap"] < 1e-6
    assert "l1_hull_vs_qhull" not in out
    floors = out["solver_floors"]
    assert floors["m"] == 3
    for key in ("clarabel_update_solve", "clarabel_solve", "highs_pass_run", "dense_simplex"):
        assert floors[key]["calls"] >= 1 and floors[key]["median_us"] > 0, key
    assert set(out["batches"]) == {"m", "ellipsoid", "socp", "socp_loop"}
    assert out["settings"]["exact_batch_size"] == 40 and out["batches"]["socp"]["batch"] == 40


def test_batch_figures_of_the_exact_checks():
    out = batch_throughput(["cascade", "socp", "lp"], 30, 40, repeats=1, m=4)
    assert "lp" not in out  # no batch form
    for name in ("cascade", "socp"):
        entry = out[name]
        assert entry["batch"] == 40 and entry["x_socp_loop"] > 0
        assert entry["contact_batch"]["grasps_per_s"] > 0 and entry["raw_arrays"]["median_s"] > 0
    split = out["cascade"]["split"]
    assert sum(v["count"] for v in split.values()) == 40
    assert set(split) <= {"rank", "certified_positive", "certified_negative", "ipm", "socp"}
    assert out["cascade"]["wrong_verdicts"] == 0 and out["cascade"]["compared"] > 30


def test_wilson_interval():
    lo, hi = wilson(0, 300)
    assert lo == 0.0 and hi == pytest.approx(0.01264, abs=1e-4)
    assert wilson(300, 300)[1] == 1.0
    lo, hi = wilson(50, 100)
    assert (lo, hi) == pytest.approx((0.4038, 0.5962), abs=1e-4)


def test_bench_command_writes_json(tmp_path, capsys):
    target = tmp_path / "new" / "folder" / "bench.json"  # folders made before the run
    code = main(
        ["bench", "--methods", "ellipsoid", "--sizes", "3", "--grasps", "2", "--repeats", "1",
         "--budget", "0.05", "--min-time", "0", "--batch-size", "20", "--json", str(target)]
    )  # fmt: skip
    assert code == 0
    data = json.loads(target.read_text())
    assert list(data["methods"]) == ["ellipsoid"]
    assert "ellipsoid" in capsys.readouterr().out
    assert not list(target.parent.glob("*.tmp"))


def test_bench_command_refuses_an_unwritable_json_path_before_measuring(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("")
    code = main(["bench", "--methods", "ellipsoid", "--json", str(blocker / "out.json")])
    assert code == 2
    err = capsys.readouterr().err
    assert "--json" in err and "cannot create its folder" in err
    assert main(["bench", "--methods", "ellipsoid", "--json", str(tmp_path)]) == 2
    assert "is a folder" in capsys.readouterr().err


def test_bench_command_rejects_unknown_method_and_bad_sizes(capsys):
    assert main(["bench", "--methods", "nope", "--sizes", "3"]) == 2
    assert "installed methods" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main(["bench", "--sizes", "three"])
