# Held out (twenty-eighth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 32) from the distributions stated in its docstring.
name: 10_revolved_shelf110
robot: talos_hdh
object: {name: experiments/scenarios/heldout28/meshes/10_revolved.obj, mass: 0.231, xy: [0.465, -0.131], yaw: 4.045, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.105, depth: 0.45, width: 0.6, clearance: 0.305, distance: 0.339}
method: ellipsoid
