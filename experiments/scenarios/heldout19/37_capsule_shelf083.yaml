# Held out (nineteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 23) from the distributions stated in its docstring.
name: 37_capsule_shelf083
robot: talos_hdh
object: {name: experiments/scenarios/heldout19/meshes/37_capsule.stl, mass: 0.373, xy: [0.429, -0.026], yaw: 2.316, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.829, depth: 0.45, width: 0.6, clearance: 0.288, distance: 0.334}
method: ellipsoid
