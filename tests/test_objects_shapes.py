from __future__ import annotations

import numpy as np
import pytest
import trimesh

import graspbench as gb
import graspbench.objects as objects


@pytest.mark.parametrize("name", objects.available())
def test_builtin_objects_are_closed_with_origin_at_com(name):
    obj = objects.load(name)
    assert obj.mesh.is_watertight
    assert obj.mass > 0
    np.testing.assert_allclose(obj.mesh.center_mass, 0.0, atol=1e-9)
    assert 0.03 < obj.extents.max() < 0.3


def test_can_volumes_match_their_names():
    # 48-gon cylinders: within 0.3 % of the round volume
    for name, ml in (("can_200ml", 207), ("can_350ml", 417)):
        obj = objects.load(name)
        r, h = obj.dims["radius"], obj.dims["height"]
        assert obj.mesh.volume == pytest.approx(np.pi * r**2 * h, rel=3e-3)
        assert obj.mesh.volume * 1e6 == pytest.approx(ml, rel=0.01)


def test_capsule_volume_and_size():
    cap = objects.load("capsule", radius=0.02, length=0.1)
    r, length = 0.02, 0.1
    # 24 x 24 tessellation: within 2 % of the round solid (1.2 % below it)
    assert cap.mesh.volume == pytest.approx(np.pi * r**2 * length + 4 / 3 * np.pi * r**3, rel=0.02)
    assert cap.extents == pytest.approx([0.04, 0.04, 0.14], abs=1e-6)
    assert cap.dims["height"] == pytest.approx(0.14)
    with pytest.raises(gb.ModelError, match="length must be a positive"):
        objects.load("capsule", length=0.0)


def test_named_boxes_and_rod_have_their_sizes():
    assert objects.load("juice_box").extents == pytest.approx([0.04, 0.063, 0.105])
    assert objects.load("cube").extents == pytest.approx([0.065] * 3)
    rod = objects.load("thin_cylinder")
    assert rod.dims["radius"] == 0.012 and rod.extents[2] == pytest.approx(0.18)


def test_vase_has_three_radius_regions():
    vase = objects.load("vase")
    pts = vase.mesh.vertices - vase.mesh.bounds[0]  # z from the bottom
    radius = np.hypot(pts[:, 0] - vase.extents[0] / 2, pts[:, 1] - vase.extents[1] / 2)

    def r_at(z):
        return radius[np.abs(pts[:, 2] - z) < 1e-6].max()

    assert r_at(0.03) == pytest.approx(0.055, abs=1e-4)
    assert r_at(0.12) == pytest.approx(0.030, abs=1e-4)
    assert r_at(0.20) == pytest.approx(0.045, abs=1e-4)


def test_object_options_and_bad_options():
    assert objects.load("box", extents=(0.1, 0.2, 0.3), mass=1.0).extents == pytest.approx(
        [0.1, 0.2, 0.3]
    )
    with pytest.raises(gb.ModelError, match="radius must be a positive"):
        objects.load("can_200ml", radius=-1.0)
    with pytest.raises(gb.ModelError, match="bad option"):
        objects.load("vase", colour="red")


def test_unknown_object_lists_builtins():
    with pytest.raises(gb.ModelError, match=r"built-in objects: \['can_200ml'"):
        objects.load("teapot")


def test_user_mesh_in_millimetres_is_scaled_with_a_warning(tmp_path):
    path = tmp_path / "cube.stl"
    trimesh.creation.box(extents=(50.0, 60.0, 70.0)).export(path)
    with pytest.warns(UserWarning, match="looks like mm"):
        obj = objects.load(path, mass=0.2)
    assert obj.scale == 1e-3
    assert obj.extents == pytest.approx([0.05, 0.06, 0.07])
    np.testing.assert_allclose(obj.mesh.center_mass, 0.0, atol=1e-12)
    obj = objects.load(str(path), units="mm")
    assert obj.mass == pytest.approx(500.0 * 0.05 * 0.06 * 0.07)  # default density 500 kg/m^3


@pytest.mark.parametrize("suffix", [".obj", ".ply", ".off"])
def test_user_mesh_formats(tmp_path, suffix):
    path = tmp_path / f"ball{suffix}"
    trimesh.creation.icosphere(subdivisions=2, radius=0.04).export(path)
    obj = objects.load(path, units="m")
    assert obj.kind == "mesh" and obj.mesh.is_watertight
    assert obj.extents.max() == pytest.approx(0.08, rel=0.01)


def test_bad_mesh_files_give_clear_errors(tmp_path):
    empty = tmp_path / "empty.stl"
    empty.write_bytes(b"")
    with pytest.raises(gb.ModelError, match="empty.stl"):
        objects.load(empty)
    junk = tmp_path / "junk.obj"
    junk.write_text("this is not a mesh\n")
    with pytest.raises(gb.ModelError, match="junk.obj"):
        objects.load(junk)
    with pytest.raises(gb.ModelError, match="no such mesh file"):
        objects.load(tmp_path / "missing.ply")
    with pytest.raises(gb.ModelError, match="unsupported mesh type"):
        objects.load_mesh(tmp_path / "model.dae")
    open_mesh = trimesh.creation.box(extents=(0.1, 0.1, 0.1))
    open_mesh.update_faces(np.arange(len(open_mesh.faces)) > 1)  # drop one side
    path = tmp_path / "open.stl"
    open_mesh.export(path)
    with pytest.raises(gb.ModelError, match="not watertight"):
        objects.load(path, units="m", require_watertight=True)


def test_pose_on_table_puts_the_bottom_on_the_top():
    env = objects.table(height=0.7)
    can = objects.load("can_350ml")
    pose = can.pose_on(env.surface_height, xy=(0.6, 0.0))
    world = trimesh.transform_points(can.mesh.vertices, pose)
    assert world[:, 2].min() == pytest.approx(0.7)


def test_table_and_fridge_geometry():
    env = objects.table(height=0.65, size=(0.5, 0.8), distance=0.4)
    assert env.mesh.bounds[1, 2] == pytest.approx(0.65)
    assert env.mesh.bounds[0, 0] == pytest.approx(0.4)
    fr = objects.fridge(shelf_height=1.1, clearance=0.3)
    assert set(fr.parts) == {"shelf", "ceiling", "back", "left", "right"}
    top = fr.parts["shelf"]
    assert top.pose[2, 3] + top.extents[2] / 2 == pytest.approx(1.1)
    assert len(fr.scene().geometry) == 5
    with pytest.raises(gb.ModelError, match="shelf_height"):
        objects.fridge(shelf_height=-1)


def test_surface_points_have_outward_normals():
    can = objects.load("can_350ml")
    pts, normals = can.surface_points(200, seed=1)
    assert pts.shape == normals.shape == (200, 3)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0)
    side = np.abs(normals[:, 2]) < 0.5
    radial = pts[side, :2] / np.linalg.norm(pts[side, :2], axis=1, keepdims=True)
    assert np.all(np.einsum("ij,ij->i", radial, normals[side, :2]) > 0.99)  # out of the can
    top = normals[:, 2] > 0.5
    assert np.allclose(pts[top, 2], can.dims["height"] / 2)
