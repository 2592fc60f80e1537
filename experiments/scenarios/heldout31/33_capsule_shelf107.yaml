# Held out (thirty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 35) from the distributions stated in its docstring.
name: 33_capsule_shelf107
robot: talos_hdh
object: {name: experiments/scenarios/heldout31/meshes/33_capsule.stl, mass: 0.198, xy: [0.45, -0.001], yaw: 1.296, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.067, depth: 0.45, width: 0.6, clearance: 0.287, distance: 0.373}
method: ellipsoid
