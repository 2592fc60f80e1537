# Held out (forty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 47) from the distributions stated in its docstring.
name: 18_capsule_lying_shelf074
robot: talos_hdh
object: {name: experiments/scenarios/heldout43/meshes/18_capsule_lying.stl, mass: 0.169, xy: [0.529, -0.09], yaw: 6.133, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.743, depth: 0.45, width: 0.6, clearance: 0.31, distance: 0.373}
method: ellipsoid
