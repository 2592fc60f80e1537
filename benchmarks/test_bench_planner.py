"""Plan times of the seed's scenes: `python -m pytest benchmarks/test_bench_planner.py`.

One warm plan per round (the models, meshes and compiled kernels loaded by a first, untimed
plan), each scene's own pose, with `ellipsoid` as its scenario file sets it. The issue's goals
(docs/planner.md): the cans under 0.3 s, every scene, the vase included, under 1 s. The
experiment (`graspbench plan --experiment experiments/planner_methods.yaml`) measures them over
five poses; this measures one pose with pytest-benchmark's statistics.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from graspbench.planner.planner import plan

SCENES = ["can_breast", "can_waist", "can_heavy", "fridge_bottle", "vase"]


@pytest.mark.parametrize("scene", SCENES)
def test_bench_plan(benchmark, scene):
    path = f"experiments/scenarios/{scene}.yaml"
    plan(path)  # untimed: loads what a first plan loads
    result = benchmark.pedantic(plan, args=(path,), rounds=5, iterations=1)
    # the grasp committed in results/planner/<scene>.json
    committed = json.loads(Path(f"results/planner/{scene}.json").read_text())
    assert result.success
    assert (result.style, result.fallback) == (committed["style"], committed["fallback"])
