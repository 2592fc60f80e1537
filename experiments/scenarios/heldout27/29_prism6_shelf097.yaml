# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 29_prism6_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/29_prism6.obj, mass: 0.308, xy: [0.523, -0.073], yaw: 2.878, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.97, depth: 0.45, width: 0.6, clearance: 0.307, distance: 0.32}
method: ellipsoid
