# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 38_prism3_shelf100
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/38_prism3.obj, mass: 0.253, xy: [0.504, -0.1], yaw: 0.057, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.004, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.363}
method: ellipsoid
