# Held out (twenty-first set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 25) from the distributions stated in its docstring.
name: 06_revolved_shelf053
robot: talos_hdh
object: {name: experiments/scenarios/heldout21/meshes/06_revolved.stl, mass: 0.522, xy: [0.411, 0.041], yaw: 4.634, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.533, depth: 0.45, width: 0.6, clearance: 0.314, distance: 0.319}
method: ellipsoid
