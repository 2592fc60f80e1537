# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 30_prism7_shelf074
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/30_prism7.obj, mass: 0.167, xy: [0.492, 0.126], yaw: 2.233, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.743, depth: 0.45, width: 0.6, clearance: 0.3, distance: 0.356}
method: ellipsoid
