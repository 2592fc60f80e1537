# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 03_box_shelf102
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/03_box.obj, mass: 0.169, xy: [0.457, -0.135], yaw: 2.695, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.025, depth: 0.45, width: 0.6, clearance: 0.293, distance: 0.355}
method: ellipsoid
