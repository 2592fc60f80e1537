# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 26_box_shelf054
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/26_box.obj, mass: 0.088, xy: [0.508, 0.059], yaw: 4.205, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.543, depth: 0.45, width: 0.6, clearance: 0.301, distance: 0.371}
method: ellipsoid
