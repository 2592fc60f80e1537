# Held out (forty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 48) from the distributions stated in its docstring.
name: 11_box_shelf086
robot: talos_hdh
object: {name: experiments/scenarios/heldout44/meshes/11_box.stl, mass: 0.041, xy: [0.463, -0.053], yaw: 5.16, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.864, depth: 0.45, width: 0.6, clearance: 0.282, distance: 0.305}
method: ellipsoid
