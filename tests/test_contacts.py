"""ContactSet and ContactBatch: construction, normalisation, immutability, round trips."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

import graspbench as gb
from graspbench.contacts import tangent_basis


def _random_set(seed: int, m: int = 4, **kwargs: object) -> gb.ContactSet:
    rng = np.random.default_rng(seed)
    p = rng.normal(size=(m, 3)) * 0.05
    n = -p + 0.01 * rng.normal(size=(m, 3))
    return gb.ContactSet(p, n, friction=rng.uniform(0.1, 1.0, m), **kwargs)  # type: ignore[arg-type]


def _assert_orthonormal_frames(cs: gb.ContactSet) -> None:
    for frame in cs.frames:
        np.testing.assert_allclose(frame.T @ frame, np.eye(3), atol=1e-12)
        assert np.linalg.det(frame) == pytest.approx(1.0, abs=1e-12)


def test_basic_construction_and_defaults() -> None:
    p = [[0.1, 0.0, 0.0], [0.0, -0.2, 0.0], [0.0, 0.0, 0.05]]
    n = [[-3.0, 0.0, 0.0], [0.0, 0.5, 0.0], [0.0, 0.0, -2.0]]
    cs = gb.ContactSet(p, n, friction=0.4)
    assert cs.m == 3 == len(cs)
    assert cs.model == "point"
    assert cs.torsional_friction is None
    np.testing.assert_allclose(np.linalg.norm(cs.normals, axis=1), 1.0)
    np.testing.assert_allclose(cs.normals, [[-1, 0, 0], [0, 1, 0], [0, 0, -1]])
    np.testing.assert_allclose(cs.friction, [0.4, 0.4, 0.4])
    np.testing.assert_allclose(cs.center, [0.0, 0.0, 0.0])
    assert cs.torque_scale == pytest.approx(1.0 / 0.2)  # 1 / max |p_i - c|
    assert cs.fmax == 1.0
    assert cs.frames.shape == (3, 3, 3)
    np.testing.assert_allclose(cs.frames[:, :, 2], cs.normals)
    np.testing.assert_allclose(cs.lever_arms, p)
    _assert_orthonormal_frames(cs)


def test_default_torque_scale_uses_center() -> None:
    p = [[1.0, 0.0, 0.0], [3.0, 0.0, 0.0]]
    cs = gb.ContactSet(p, [[1, 0, 0], [-1, 0, 0]], center=[2.0, 0.0, 0.0])
    assert cs.torque_scale == pytest.approx(1.0)
    cs2 = gb.ContactSet(p, [[1, 0, 0], [-1, 0, 0]])
    assert cs2.torque_scale == pytest.approx(1.0 / 3.0)
    cs3 = gb.ContactSet(p, [[1, 0, 0], [-1, 0, 0]], torque_scale=7.5)
    assert cs3.torque_scale == 7.5


def test_single_point_at_center_gets_unit_torque_scale() -> None:
    cs = gb.ContactSet([0.0, 0.0, 0.0], [0.0, 0.0, 1.0])
    assert cs.m == 1
    assert cs.torque_scale == 1.0


def test_per_contact_friction_and_soft_model() -> None:
    cs = gb.ContactSet(
        [[0, 0, 1], [0, 0, -1]],
        [[0, 0, -1], [0, 0, 1]],
        friction=[0.2, 0.7],
        model="soft",
        torsional_friction=0.01,
    )
    np.testing.assert_allclose(cs.friction, [0.2, 0.7])
    assert cs.torsional_friction is not None
    np.testing.assert_allclose(cs.torsional_friction, [0.01, 0.01])


def test_arrays_are_read_only_copies() -> None:
    p = np.array([[0.1, 0.0, 0.0], [-0.1, 0.0, 0.0]])
    n = np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]])
    cs = gb.ContactSet(p, n, friction=0.5, model="soft", torsional_friction=0.02)
    p[0, 0] = 99.0  # the caller's arrays are copied
    assert cs.positions[0, 0] == pytest.approx(0.1)
    arrays = ["positions", "normals", "friction", "center", "frames", "torsional_friction"]
    for name in arrays:
        arr = getattr(cs, name)
        assert not arr.flags.writeable, name
        with pytest.raises(ValueError):
            arr[...] = 0.0


def test_attributes_are_frozen() -> None:
    cs = _random_set(0)
    for name, value in [("friction", 0.1), ("model", "soft"), ("torque_scale", 2.0), ("m", 3)]:
        with pytest.raises((dataclasses.FrozenInstanceError, AttributeError)):
            setattr(cs, name, value)
    assert cs.model == "point"


def test_tangent_basis_is_right_handed() -> None:
    rng = np.random.default_rng(1)
    n = rng.normal(size=(50, 3))
    n /= np.linalg.norm(n, axis=1, keepdims=True)
    n[:3] = np.eye(3)  # axis-aligned normals too
    t1, t2 = tangent_basis(n)
    np.testing.assert_allclose(np.sum(t1 * n, axis=1), 0.0, atol=1e-12)
    np.testing.assert_allclose(np.sum(t2 * n, axis=1), 0.0, atol=1e-12)
    np.testing.assert_allclose(np.cross(t1, t2), n, atol=1e-12)


def test_tangents_option_projected_and_normalised() -> None:
    n = [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0]]
    t = [[2.0, 0.0, 5.0], [0.3, 0.0, -4.0]]  # off the tangent plane, not unit
    cs = gb.ContactSet([[0, 0, -1], [-1, 0, 0]], n, tangents=t)
    np.testing.assert_allclose(cs.tangents, [[1, 0, 0], [0, 0, -1]], atol=1e-12)
    np.testing.assert_allclose(cs.frames[:, :, 1], [[0, 1, 0], [0, 1, 0]], atol=1e-12)
    _assert_orthonormal_frames(cs)


def test_describe_is_json_and_round_trips() -> None:
    cs = _random_set(2, m=3, model="soft", torsional_friction=[0.01, 0.02, 0.0], fmax=5.0)
    data = json.loads(json.dumps(cs.describe()))
    back = gb.ContactSet.from_dict(data)
    for name in ["positions", "normals", "friction", "center", "frames", "torsional_friction"]:
        np.testing.assert_allclose(getattr(back, name), getattr(cs, name), atol=1e-15)
    assert back.model == "soft"
    assert back.torque_scale == cs.torque_scale
    assert back.fmax == 5.0


def test_from_dict_rejects_unknown_keys() -> None:
    data = _random_set(3).describe()
    data["colour"] = "red"
    with pytest.raises(gb.ContactSetError, match="colour"):
        gb.ContactSet.from_dict(data)


def test_replace() -> None:
    cs = _random_set(4)
    cs2 = cs.replace(friction=0.3)
    np.testing.assert_allclose(cs2.friction, 0.3)
    np.testing.assert_array_equal(cs2.positions, cs.positions)
    np.testing.assert_allclose(cs2.frames, cs.frames, atol=1e-15)
    assert cs2.torque_scale == cs.torque_scale
    cs3 = cs.replace(positions=2.0 * cs.positions, torque_scale=None)  # recomputed default
    assert cs3.torque_scale == pytest.approx(cs.torque_scale / 2.0)


@given(st.integers(0, 10_000))
def test_transformed_moves_everything(seed: int) -> None:
    cs = _random_set(seed, center=[0.01, -0.02, 0.03])
    rot = Rotation.random(random_state=seed).as_matrix()
    shift = np.random.default_rng(seed).normal(size=3)
    moved = cs.transformed(rot, shift)
    np.testing.assert_allclose(moved.positions, cs.positions @ rot.T + shift, atol=1e-12)
    np.testing.assert_allclose(moved.normals, cs.normals @ rot.T, atol=1e-12)
    np.testing.assert_allclose(moved.center, rot @ cs.center + shift, atol=1e-12)
    # frames rotate with the grasp: R @ frame_i
    np.testing.assert_allclose(moved.frames, np.einsum("ab,ibc->iac", rot, cs.frames), atol=1e-12)
    np.testing.assert_allclose(moved.lever_arms, cs.lever_arms @ rot.T, atol=1e-12)
    assert moved.torque_scale == pytest.approx(cs.torque_scale)


def test_permuted() -> None:
    cs = _random_set(5, m=4, model="soft", torsional_friction=[0.01, 0.02, 0.03, 0.04])
    order = [2, 0, 3, 1]
    out = cs.permuted(order)
    np.testing.assert_array_equal(out.positions, cs.positions[order])
    np.testing.assert_array_equal(out.friction, cs.friction[order])
    assert out.torsional_friction is not None and cs.torsional_friction is not None
    np.testing.assert_array_equal(out.torsional_friction, cs.torsional_friction[order])
    np.testing.assert_allclose(out.frames, cs.frames[order], atol=1e-15)
    assert out.torque_scale == cs.torque_scale
    with pytest.raises(gb.ContactSetError, match="permutation"):
        cs.permuted([0, 0, 1, 2])


def test_repr_mentions_size_and_model() -> None:
    text = repr(_random_set(6, m=3).replace(friction=0.5))
    assert "m=3" in text and "'point'" in text and "friction=0.5" in text


def test_contact_batch_stacks() -> None:
    sets = [_random_set(s, m=3) for s in range(5)]
    batch = gb.ContactBatch(sets)
    assert len(batch) == 5 and batch.m == 3 and batch.model == "point"
    assert batch.positions.shape == (5, 3, 3)
    assert batch.frames.shape == (5, 3, 3, 3)
    assert batch.friction.shape == (5, 3)
    assert batch.torque_scale.shape == (5,)
    assert batch.torsional_friction is None
    np.testing.assert_array_equal(batch.positions[2], sets[2].positions)
    assert batch[4] is sets[4]
    assert [cs.torque_scale for cs in batch] == [cs.torque_scale for cs in sets]
    assert not batch.positions.flags.writeable


def test_contact_batch_soft() -> None:
    sets = [_random_set(s, m=2, model="soft", torsional_friction=0.01) for s in range(3)]
    batch = gb.ContactBatch(sets)
    assert batch.torsional_friction is not None
    np.testing.assert_allclose(batch.torsional_friction, 0.01)


def test_contact_batch_rejects_mixed_or_empty() -> None:
    with pytest.raises(gb.ContactSetError, match="at least one"):
        gb.ContactBatch([])
    with pytest.raises(gb.ContactSetError, match="item 1 has m=4"):
        gb.ContactBatch([_random_set(0, m=3), _random_set(1, m=4)])
    soft = _random_set(2, m=3, model="soft", torsional_friction=0.01)
    with pytest.raises(gb.ContactSetError, match="model='soft'"):
        gb.ContactBatch([_random_set(0, m=3), soft])
    with pytest.raises(gb.ContactSetError, match="item 1 is str"):
        gb.ContactBatch([_random_set(0, m=3), "not a set"])  # type: ignore[list-item]


@pytest.mark.parametrize(
    ("field", "value"),
    [
        ("positions", np.array([[0.05, 0, 0], [-0.05, 0, 0], [0, 0.05, 1e-3j]])),
        ("normals", [[-1, 0, 0], [1, 0, 0], [0, -1 + 0j, 0]]),
        ("friction", 0.5 + 0.1j),
        ("torque_scale", np.complex128(10.0)),
        ("fmax", 1 + 0j),
    ],
)
def test_complex_input_is_refused_without_a_complex_warning(field: str, value: object) -> None:
    import warnings

    data: dict[str, object] = {
        "positions": [[0.05, 0, 0], [-0.05, 0, 0], [0, 0.05, 0]],
        "normals": [[-1, 0, 0], [1, 0, 0], [0, -1, 0]],
    }
    data[field] = value
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a ComplexWarning would fail here
        with pytest.raises(gb.ContactSetError, match=rf"^{field}: .*complex"):
            gb.ContactSet(**data)  # type: ignore[arg-type]
