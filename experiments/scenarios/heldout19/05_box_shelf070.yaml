# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 05_box_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/05_box.obj, mass: 0.1, xy: [0.468, -0.01], yaw: 4.558, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.698, depth: 0.45, width: 0.6, clearance: 0.297, distance: 0.334}
method: ellipsoid
