# Held out (forty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 49) from the distributions stated in its docstring.
name: 30_capsule_lying_shelf081
robot: talos_hdh
object: {name: experiments/scenarios/heldout45/meshes/30_capsule_lying.stl, mass: 0.118, xy: [0.418, -0.05], yaw: 4.727, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.806, depth: 0.45, width: 0.6, clearance: 0.317, distance: 0.281}
method: ellipsoid
