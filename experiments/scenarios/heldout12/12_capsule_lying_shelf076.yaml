# Held out (twelfth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 15) from the distributions stated in its docstring.
name: 12_capsule_lying_shelf076
robot: talos_hdh
object: {name: experiments/scenarios/heldout12/meshes/12_capsule_lying.stl, mass: 0.15, xy: [0.511, -0.065], yaw: 0.901, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.756, depth: 0.45, width: 0.6, clearance: 0.308, distance: 0.291}
method: ellipsoid
