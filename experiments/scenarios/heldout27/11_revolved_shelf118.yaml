# Held out (twenty-seventh set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 31) from the distributions stated in its docstring.
name: 11_revolved_shelf118
robot: talos_hdh
object: {name: experiments/scenarios/heldout27/meshes/11_revolved.stl, mass: 0.714, xy: [0.546, 0.116], yaw: 3.288, max_regions: 3}
environment: {kind: fridge, shelf_height: 1.183, depth: 0.45, width: 0.6, clearance: 0.313, distance: 0.309}
method: ellipsoid
