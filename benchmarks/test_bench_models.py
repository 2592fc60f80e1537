"""Timings of the model layer: `python -m pytest benchmarks/test_bench_models.py`."""

from __future__ import annotations

import numpy as np
import pytest

import graspbench.objects as objects
import graspbench.robots as robots
from graspbench.robots import collision as col
from graspbench.robots import ik


@pytest.fixture(scope="module")
def talos():
    return robots.load("talos_hdh")


def test_bench_fk_and_palm_jacobian(benchmark, talos):
    q = talos.random_configuration(np.random.default_rng(0))

    def run():
        talos.frame_pose(q, talos.palm_frame)
        return talos.frame_jacobian(q, talos.palm_frame)

    assert benchmark(run).shape == (6, talos.nv)


def test_bench_arm_ik(benchmark, talos):
    rng = np.random.default_rng(1)
    targets = [
        talos.frame_pose(talos.random_configuration(rng, talos.arm_joints), talos.palm_frame)
        for _ in range(20)
    ]
    it = iter(range(10**9))

    def run():
        return ik.arm_ik(talos, talos.q0, targets[next(it) % len(targets)])

    assert benchmark(run).q.shape == (talos.nq,)


@pytest.mark.parametrize("method", ["ipopt", "dls"])
def test_bench_finger_ik(benchmark, method):
    hand = robots.load("hdh")
    q = hand.q0.copy()
    q[hand.q_index("index_mcp")] = 0.7
    q[hand.q_index("index_pip")] = 0.5
    target = hand.frame_pose(hand.apply_couplings(q), "index_tip")[:3, 3]
    res = benchmark(lambda: ik.finger_ik(hand, hand.q0, "index", None, target, method=method))
    assert res.success


def test_bench_link_object_distance(benchmark):
    hand = robots.load("hdh")
    pose = np.eye(4)
    pose[:3, 3] = [0.16, 0.0, 0.06]
    can = col.from_object(objects.load("can_200ml"), pose)
    link = hand.collision_geometries(hand.q0, ["index_distal"])[0].obj
    assert benchmark(col.distance, link, can).distance > 0


def test_bench_link_object_distance_with_fk(benchmark):
    hand = robots.load("hdh")
    pose = np.eye(4)
    pose[:3, 3] = [0.16, 0.0, 0.06]
    can = col.from_object(objects.load("can_200ml"), pose)
    res = benchmark(col.link_object_distance, hand, hand.q0, "index_distal", can)
    assert res.distance > 0


def test_bench_body_against_table(benchmark, talos):
    # the planner's environment test at a new configuration: every Talos link placed (one
    # forward-kinematics pass, the batched poses and boxes), box tests, fcl where boxes meet
    table = col.from_environment(objects.table(height=0.75, distance=0.3))
    shoulder = talos.q_index(talos.arm_joints[0])
    qs = []
    for k in range(8):  # small shoulder moves: a new configuration every call, none touching
        q = talos.q0.copy()
        q[shoulder] += 0.01 * k
        qs.append(q)
    it = iter(range(10**9))

    def run():
        return col.touching(talos, qs[next(it) % len(qs)], table)

    assert benchmark(run) is None
