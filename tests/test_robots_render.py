from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh
from matplotlib.image import imread

import graspbench as gb
import graspbench.objects as objects
import graspbench.robots as robots
from graspbench.cli import main
from graspbench.robots import render


def _scene():
    r = robots.load("hdh")
    can = objects.load("can_200ml")
    pose = np.eye(4)
    pose[:3, 3] = [0.15, 0.0, 0.06]
    cs = gb.ContactSet([[0.0265, 0, 0], [-0.0265, 0, 0]], [[-1, 0, 0], [1, 0, 0]], friction=0.4)
    return r, can, pose, cs


def test_render_png_writes_an_image_with_contacts(tmp_path):
    r, can, pose, cs = _scene()
    out = render.render_png(r, r.q0, [(can, pose)], cs, tmp_path / "a.png", view="side",
                            contact_pose=pose)  # fmt: skip
    img = imread(out)
    assert img.shape[0] > 200 and img.shape[1] > 200
    red = (img[..., 0] > 0.7) & (img[..., 1] < 0.3) & (img[..., 2] < 0.3)
    assert red.sum() > 10  # the contact markers are drawn
    with pytest.raises(gb.ModelError, match="unknown view"):
        render.render_png(r, r.q0, [], None, tmp_path / "b.png", view="bottom")
    with pytest.raises(gb.ModelError, match="cannot draw"):
        render.render_png(r, r.q0, [42], None, tmp_path / "c.png")


def test_export_glb_holds_robot_object_contacts_and_cones(tmp_path):
    r, can, pose, cs = _scene()
    items = [(can, pose), objects.table(0.5, distance=0.3)]
    out = render.export_glb(r, r.q0, items, cs, tmp_path / "s.glb", contact_pose=pose)
    scene = trimesh.load(out)
    names = list(scene.graph.nodes_geometry)
    assert sum(n.startswith("robot/") for n in names) == len(r.geometry.geometryObjects)
    assert sum(n.startswith("cone/") for n in names) == 2
    assert sum(n.startswith("contact/") for n in names) == 2
    assert sum(n.startswith("object/") for n in names) == 2


def test_models_command_lists_robots_and_objects(capsys):
    assert main(["models", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    names = [r["name"] for r in data["robots"]]
    assert names == robots.available()
    hdh = data["robots"][0]
    assert hdh["fingers"] == {"thumb": 5, "index": 4, "middle": 4, "third": 4}
    assert hdh["hand_length_m"] == pytest.approx(0.228)
    assert [o["name"] for o in data["objects"]] == objects.available()
    assert main(["models"]) == 0
    assert "talos_hdh" in capsys.readouterr().out
