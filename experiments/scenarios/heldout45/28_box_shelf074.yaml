# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 28_box_shelf074
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/28_box.stl, mass: 0.438, xy: [0.518, -0.019], yaw: 2.227, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.745, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.316}
method: ellipsoid
