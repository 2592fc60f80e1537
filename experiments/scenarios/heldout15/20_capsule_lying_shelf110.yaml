# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 20_capsule_lying_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/20_capsule_lying.stl, mass: 0.347, xy: [0.454, 0.012], yaw: 1.654, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.105, depth: 0.45, width: 0.6, clearance: 0.318, distance: 0.282}
method: ellipsoid
