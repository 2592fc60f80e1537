# Held out (fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 4) from the distributions stated in its docstring.
name: 33_box_shelf090
robot: talos_hdh
object: {name: experiments/scenarios/heldout4/meshes/33_box.stl, mass: 0.104, xy: [0.473, -0.057], yaw: 3.797, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.905, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.309}
method: ellipsoid
