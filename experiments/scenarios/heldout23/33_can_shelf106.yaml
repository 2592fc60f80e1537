# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 33_can_shelf106
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/33_can.stl, mass: 0.083, xy: [0.543, 0.094], yaw: 1.472, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.065, depth: 0.45, width: 0.6, clearance: 0.319, distance: 0.368}
method: ellipsoid
