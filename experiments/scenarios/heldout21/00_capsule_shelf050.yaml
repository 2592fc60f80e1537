# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 00_capsule_shelf050
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/00_capsule.stl, mass: 0.085, xy: [0.538, -0.141], yaw: 4.937, max_regions: 1}
environment: {kind: fridge, shelf_height: 0.497, depth: 0.45, width: 0.6, clearance: 0.289, distance: 0.357}
method: ellipsoid
