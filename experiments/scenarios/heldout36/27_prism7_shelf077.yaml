# Held out (thirty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 40) from the distributions stated in its docstring.
name: 27_prism7_shelf077
robot: talos_hdh
object: {name: experiments/scenarios/heldout36/meshes/27_prism7.stl, mass: 0.233, xy: [0.465, -0.052], yaw: 3.779, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.773, depth: 0.45, width: 0.6, clearance: 0.28, distance: 0.33}
method: ellipsoid
