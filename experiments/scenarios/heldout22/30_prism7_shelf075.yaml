# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 30_prism7_shelf075
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/30_prism7.stl, mass: 0.171, xy: [0.442, 0.075], yaw: 5.442, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.75, depth: 0.45, width: 0.6, clearance: 0.286, distance: 0.296}
method: ellipsoid
