# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 16_box_shelf117
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/16_box.obj, mass: 0.601, xy: [0.45, -0.076], yaw: 4.91, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.169, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.294}
method: ellipsoid
