# Held out (twenty-third set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 27) from the distributions stated in its docstring.
name: 05_capsule_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout23/meshes/05_capsule.stl, mass: 0.062, xy: [0.479, -0.032], yaw: 1.085, max_regions: 1}
environment: {kind: fridge, shelf_height: 1.102, depth: 0.45, width: 0.6, clearance: 0.299, distance: 0.342}
method: ellipsoid
