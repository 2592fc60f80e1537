# Held out (eleventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 14) from the distributions stated in its docstring.
name: 03_capsule_lying_shelf108
robot: talos_hdh
object: {name: experiments/scenarios/heldout11/meshes/03_capsule_lying.stl, mass: 0.331, xy: [0.464, -0.171], yaw: 3.151, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.083, depth: 0.45, width: 0.6, clearance: 0.283, distance: 0.315}
method: ellipsoid
