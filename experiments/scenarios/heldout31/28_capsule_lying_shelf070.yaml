# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 28_capsule_lying_shelf070
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/28_capsule_lying.stl, mass: 0.156, xy: [0.46, -0.002], yaw: 1.922, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.701, depth: 0.45, width: 0.6, clearance: 0.295, distance: 0.304}
method: ellipsoid
