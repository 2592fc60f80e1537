# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 01_revolved_shelf047
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/01_revolved.stl, mass: 0.378, xy: [0.525, 0.086], yaw: 0.013, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.471, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.31}
method: ellipsoid
