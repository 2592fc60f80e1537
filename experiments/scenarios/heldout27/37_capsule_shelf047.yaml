# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 37_capsule_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/37_capsule.stl, mass: 0.133, xy: [0.518, 0.125], yaw: 1.992, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.468, depth: 0.45, width: 0.6, clearance: 0.312, distance: 0.368}
method: ellipsoid
