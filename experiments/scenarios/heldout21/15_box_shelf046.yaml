# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 15_box_shelf046
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/15_box.obj, mass: 0.104, xy: [0.439, -0.08], yaw: 4.39, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.458, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.346}
method: ellipsoid
