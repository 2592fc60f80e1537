# Held out (twenty-second set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 26) from the distributions stated in its docstring.
name: 28_revolved_shelf080
robot: talos_hdh
object: {name: experiments/scenarios/heldout22/meshes/28_revolved.stl, mass: 0.432, xy: [0.532, 0.094], yaw: 3.428, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.8, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.378}
method: ellipsoid
