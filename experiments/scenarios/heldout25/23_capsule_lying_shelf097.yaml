# Held out (twenty-fifth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 29) from the distributions stated in its docstring.
name: 23_capsule_lying_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout25/meshes/23_capsule_lying.stl, mass: 0.478, xy: [0.499, 0.007], yaw: 0.459, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.973, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.304}
method: ellipsoid
