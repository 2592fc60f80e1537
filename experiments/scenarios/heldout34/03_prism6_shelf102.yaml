# Held out (thirty-fourth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 38) from the distributions stated in its docstring.
name: 03_prism6_shelf102
robot: talos_hdh
object: {name: experiments/scenarios/heldout34/meshes/03_prism6.obj, mass: 0.081, xy: [0.523, 0.131], yaw: 5.505, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.021, depth: 0.45, width: 0.6, clearance: 0.291, distance: 0.367}
method: ellipsoid
