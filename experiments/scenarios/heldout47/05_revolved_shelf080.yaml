# Held out (forty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 51) from the distributions stated in its docstring.
name: 05_revolved_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout47/meshes/05_revolved.stl, mass: 0.231, xy: [0.455, -0.038], yaw: 5.325, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.8, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.354}
method: ellipsoid
