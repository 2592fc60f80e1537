# Held out (twenty-sixth set): written before any result of it was seen; judged on, never tuned on.
# Drawn by make_heldout4.py (seed 30) from the distributions stated in its docstring.
name: 15_revolved_shelf097
robot: talos_hdh
object: {name: experiments/scenarios/heldout26/meshes/15_revolved.stl, mass: 0.31, xy: [0.463, -0.108], yaw: 3.131, max_regions: 3}
environment: {kind: fridge, shelf_height: 0.974, depth: 0.45, width: 0.6, clearance: 0.303, distance: 0.313}
method: ellipsoid
