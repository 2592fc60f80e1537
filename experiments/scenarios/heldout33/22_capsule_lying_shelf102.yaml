# Held out (thirty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 37) from the distributions stated in its docstring.
name: 22_capsule_lying_shelf102
robot: talos_hdh
object: {name: experiments/scenarios/heldout33/meshes/22_capsule_lying.stl, mass: 0.097, xy: [0.537, 0.116], yaw: 3.845, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.023, depth: 0.45, width: 0.6, clearance: 0.32, distance: 0.333}
method: ellipsoid
