# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 34_box_shelf043
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/34_box.stl, mass: 0.234, xy: [0.495, -0.019], yaw: 5.416, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.434, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.31}
method: ellipsoid
