# Held out (seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 7) from the distributions stated in its docstring.
name: 27_revolved_shelf059
robot: talos_hdh
object: {name: experiments/scenarios/heldout7/meshes/27_revolved.stl, mass: 0.991, xy: [0.504, -0.071], yaw: 1.962, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.587, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.37}
method: ellipsoid
