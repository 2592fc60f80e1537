# Held out (fifteenth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 19) from the distributions stated in its docstring.
name: 10_capsule_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout15/meshes/10_capsule.stl, mass: 0.074, xy: [0.438, -0.001], yaw: 3.275, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.973, depth: 0.45, width: 0.6, clearance: 0.298, distance: 0.311}
method: ellipsoid
